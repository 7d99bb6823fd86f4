//! The scenario file as written (DESIGN §5): mm, g, N, degrees, with every
//! optional field an `Option` so that validation can tell "absent" from
//! "given". Unknown keys are refused by serde.

use serde::{Deserialize, Serialize};

/// A whole scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// The object.
    pub object: ObjectFile,
    /// The grasp (or, on a table, the support contact).
    pub grasp: GraspFile,
    /// Gravity; absent means the vertical gravity plane at 9.81 m/s², down.
    pub gravity: Option<GravityFile>,
    /// Pushers, at least one.
    #[serde(default)]
    pub pusher: Vec<PusherFile>,
    /// The regrasp task.
    pub task: TaskFile,
    /// How uncertain the frictions, the grip and the mass are (DESIGN §5.8);
    /// absent means exactly known. Left out of the serialized form when
    /// absent, so the hash of a plan report's `scenario_file` (DESIGN §6.6)
    /// is what it was before the table existed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<UncertaintyFile>,
}

/// `[object]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectFile {
    /// Display name.
    pub name: String,
    /// Outline, mm, counter-clockwise.
    pub polygon: Vec<[f64; 2]>,
    /// Mass, g.
    pub mass: f64,
    /// Centre of mass, mm; default the polygon's centroid.
    pub com: Option<[f64; 2]>,
}

/// `[grasp]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GraspFile {
    /// Finger-patch centre at `q = 0`, mm, object coordinates.
    pub at: [f64; 2],
    /// Normal force of each finger, N (absent on a table: the weight).
    pub force: Option<f64>,
    /// Finger/object Coulomb coefficient.
    pub friction: f64,
    /// Patch radius, mm.
    pub patch_radius: f64,
    /// Limit-surface integration constant (default 0.6).
    pub c: Option<f64>,
    /// Number of fingers (default 2).
    pub fingers: Option<u32>,
}

/// `[gravity]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct GravityFile {
    /// m/s² (default 9.81).
    pub g: Option<f64>,
    /// In-plane direction in object axes (default `[0, -1]`).
    pub direction: Option<[f64; 2]>,
    /// `"vertical"` (default), `"tilted"`, `"inclined"` or `"horizontal"`.
    pub plane: Option<String>,
    /// Degrees: tilt from vertical (`tilted`) or incline from horizontal (`inclined`).
    pub angle: Option<f64>,
}

/// One `[[pusher]]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PusherFile {
    /// Unique name.
    pub name: String,
    /// Line pusher end point, mm.
    pub a: Option<[f64; 2]>,
    /// Line pusher end point, mm.
    pub b: Option<[f64; 2]>,
    /// Point pusher location, mm.
    pub at: Option<[f64; 2]>,
    /// Direction it pushes the object (into the object).
    pub normal: [f64; 2],
    /// Pusher/object Coulomb coefficient.
    pub friction: f64,
}

/// `[task]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct TaskFile {
    /// X mm, Z mm, θ deg (default `[0, 0, 0]`).
    pub start: Option<[f64; 3]>,
    /// X mm, Z mm, θ deg.
    pub goal: [f64; 3],
    /// X mm, Z mm, θ deg (default `[1, 1, 2]`).
    pub tolerance: Option<[f64; 3]>,
}

/// `[uncertainty]`: relative half-widths of the parameter box (DESIGN §3.7,
/// §5.8), each in `[0, 0.9]`, default 0.
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintyFile {
    /// Every friction coefficient (fingers or table, and each pusher) lies
    /// within `μ (1 ± friction)`.
    pub friction: Option<f64>,
    /// The grip force per finger lies within `N (1 ± grip)`; fingers only.
    pub grip: Option<f64>,
    /// The mass lies within `m (1 ± mass)`.
    pub mass: Option<f64>,
}
