//! The motioncone viewer: an eframe app that shows a scenario's motion cones
//! in 3D twist space, the wrench-space construction behind them, the grasp in
//! 2D, and animated regrasp plans.
//!
//! Data flows one way: every number comes from `motioncone_core` (through
//! [`model::Model`]); this crate only turns those numbers into pictures and
//! controls. The same [`ViewerApp`] runs on the desktop and, through the `web`
//! crate, in the browser.

pub mod app;
pub mod assets;
pub mod export;
pub mod model;
pub mod playback;
pub mod render;
pub mod scenes;
pub mod ui;

pub use app::ViewerApp;
