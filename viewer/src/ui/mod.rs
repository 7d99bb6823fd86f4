//! The app's panels. Each draws from a [`crate::model::Model`] and edits
//! [`crate::model::Settings`] (the document) in place; what else it wants
//! done it asks the app for with a [`crate::command::Command`]. None
//! computes mechanics, and none imports the app (`viewer/tests/imports.rs`).

pub mod axis_ticks;
pub mod bend_view;
pub mod controls;
pub mod glossary;
pub mod grasp_handles;
pub mod grasp_view;
pub mod keys;
pub mod labels;
pub mod narrow;
pub mod object_controls;
#[cfg(not(target_arch = "wasm32"))]
pub mod open_window;
pub mod plan_explain;
mod plan_job;
pub mod plan_tree;
pub mod plan_view;
pub mod probe_fields;
pub mod run_plot;
pub mod run_view;
pub mod save_window;
pub mod share;
pub mod side_panel;
pub mod slice_view;
pub mod top_bar;
pub mod twist_view;
pub mod validation_view;
pub mod view3d;
pub mod wrench_view;
