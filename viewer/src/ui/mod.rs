//! The app's panels. Each draws from a [`crate::model::Model`] and edits
//! [`crate::model::Settings`]; none computes mechanics.

pub mod controls;
pub mod grasp_view;
mod plan_job;
pub mod plan_view;
pub mod twist_view;
pub mod view3d;
pub mod wrench_view;
