//! Edits of the scenario made on the picture and by the panels' buttons:
//! what each handle of the grasp view is, where it sits, and what dragging,
//! clicking or double-clicking one does to the scenario file of the
//! [`Settings`].
//!
//! Every edit here only changes the file; the app then validates the whole
//! file through the core (`ViewerApp::edited`) and reverts an edit the core
//! refuses, with its reason, as for a slider. The edits keep the file
//! valid where they can: a pusher stays on the outline (DESIGN §5.4), and
//! the pushers on the faces of a moved or deleted vertex go with their face.
//!
//! - [`pusher_end`]: a pusher's contact dragged along the outline;
//! - [`outline`]: the outline's vertices moved, inserted and deleted;
//! - [`task`]: the finger patch, and the start and goal poses;
//! - [`pushers`]: pushers added, removed, switched between point and line;
//! - [`template`]: a new outline from a template, with pushers to match.

pub mod outline;
pub mod pusher_end;
pub mod pushers;
pub mod task;
pub mod template;

use crate::model::Settings;
use motioncone_core::spatial::Vec2;
use motioncone_core::{Pose, Scenario};

pub use pusher_end::MIN_LINE_MM;

/// Which of the task's poses a handle moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TaskPose {
    /// `task.start`.
    Start,
    /// `task.goal`.
    Goal,
}

/// Something on the picture that can be dragged or clicked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Handle {
    /// A pusher's contact: `end` 0 is a point pusher's `at` or a line
    /// pusher's `a`, 1 a line pusher's `b`.
    PusherEnd {
        /// Index into the scenario's pushers.
        pusher: usize,
        /// Which end.
        end: usize,
    },
    /// Vertex `k` of the file's outline (`object.polygon[k]`): dragged, it
    /// moves; double-clicked, it is deleted.
    Vertex(usize),
    /// The place on the file's edge `k` (from vertex `k` to `k + 1`) where a
    /// click inserts a vertex: the middle of the edge's longest stretch
    /// free of pushers.
    NewVertex(usize),
    /// The finger patch (`grasp.at`).
    Patch,
    /// A task pose: its centre of mass moves it, its knob (`turn`) turns it
    /// about the centre of mass.
    Pose {
        /// Which pose.
        which: TaskPose,
        /// The knob rather than the centre.
        turn: bool,
    },
}

/// Where a handle is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Place {
    /// A point of the object (object coordinates, m), drawn at the pose shown.
    Object(Vec2),
    /// A point of the gripper frame (m).
    Gripper(Vec2),
    /// A turning knob: a fixed distance on the screen from `centre`
    /// (gripper frame, m), along the object's +Z axis turned by `theta` (rad).
    Knob {
        /// The centre it turns about.
        centre: Vec2,
        /// The pose's angle.
        theta: f64,
    },
}

/// Where the pointer is, in both frames of the picture (m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pointer {
    /// Object coordinates, at the pose shown.
    pub object: Vec2,
    /// Gripper coordinates.
    pub gripper: Vec2,
}

/// What the pointer did to a handle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Gesture {
    /// Dragged it to the pointer.
    Drag(Handle, Pointer),
    /// Clicked (tapped) it.
    Click(Handle),
    /// Double-clicked (double-tapped) it.
    DoubleClick(Handle),
}

/// Every handle of the scenario `s` the settings describe, with where it
/// is drawn; later ones lie on top (they take a press where two overlap):
/// the outline's, then the task's, then the pushers'.
pub fn handles(settings: &Settings, s: &Scenario) -> Vec<(Handle, Place)> {
    let mut out = outline::handles(&settings.file);
    out.extend(task::handles(s));
    out.extend(pusher_end::handles(s));
    out
}

/// Apply gesture `g` to the settings, whose scenario `s` is shown at `pose`.
/// A gesture that does nothing to its handle (a click on a vertex) changes
/// nothing.
pub fn apply(settings: &mut Settings, s: &Scenario, pose: &Pose, g: Gesture) {
    match g {
        Gesture::Drag(Handle::PusherEnd { pusher, end }, p) => {
            pusher_end::drag(settings, s, pusher, end, p.object);
        }
        Gesture::Drag(Handle::Vertex(k), p) => outline::move_vertex(&mut settings.file, k, p.object),
        Gesture::Click(Handle::NewVertex(k)) => outline::insert_vertex(&mut settings.file, k),
        Gesture::DoubleClick(Handle::Vertex(k)) => outline::delete_vertex(&mut settings.file, k),
        Gesture::Drag(Handle::Patch, p) => task::move_patch(settings, pose, p.object),
        Gesture::Drag(Handle::Pose { which, turn }, p) => {
            task::move_pose(settings, s, which, turn, p.gripper)
        }
        _ => {}
    }
}

/// `v` rounded to `step`, with no negative zero (the file reads `0`, not `-0`).
fn round_to(v: f64, step: f64) -> f64 {
    (v / step).round() * step + 0.0
}

/// Metres to the file's millimetres.
fn to_mm(p: Vec2) -> [f64; 2] {
    [p.x * 1e3, p.y * 1e3]
}

/// The file's millimetres to metres.
fn from_mm(p: [f64; 2]) -> Vec2 {
    Vec2::new(p[0], p[1]) * 1e-3
}

/// A unit normal as the file writes it: four decimals (the format allows a
/// lean of 1°), exact for an axis-aligned edge.
fn normal_file(n: Vec2) -> [f64; 2] {
    [n.x, n.y].map(|v| round_to(v, 1e-4))
}
