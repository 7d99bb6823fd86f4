//! Scenarios: the object, grasp, gravity, pushers and task of one experiment,
//! loaded from TOML (DESIGN §5) and validated into SI.
//!
//! Loading never panics: every refusal is a [`ScenarioError`] naming the file,
//! the field and the reason.

pub mod file;
pub mod skeleton;
mod update;
mod validate;
mod write;

pub use file::{ScenarioFile, UncertaintyFile};
pub use update::update_toml;
pub use validate::{MAX_DEG, MAX_GRIP, MAX_MM, MIN_C, MIN_GRIP, grip_refusal};

use crate::friction_cone::{FrictionCone, PusherShape};
use crate::geometry::Polygon;
use crate::grasp::{ContactJacobian, Grasp};
use crate::gravity::{Gravity, SupportKind};
use crate::kinematics::Pose;
use crate::limit_surface::LimitSurface;
use crate::robust::{Factors, Uncertainty};
use crate::spatial::Vec2;
use std::path::Path;

/// A scenario refused: which file, which field, why.
/// Shown as `file: field: reason`, or `file: cannot read: reason` when the
/// file as a whole cannot be read ([`ScenarioError::unreadable`]). Its
/// `Display` is the one formatting of a refused file on every surface:
/// `mcone`, the viewer and Python print it as it is.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {}{reason}", if field.is_empty() { String::new() } else { format!("{field}: ") })]
pub struct ScenarioError {
    /// The file (or source name) being loaded.
    pub file: String,
    /// The offending field, as a TOML path (`pusher[1].normal`), or where a
    /// TOML syntax error is (`line 3, column 7`); empty only when the file
    /// cannot be read at all (then `reason` starts `cannot read: `).
    pub field: String,
    /// What is wrong, in words.
    pub reason: String,
}

impl ScenarioError {
    /// A file that cannot be read at all, so no field is to blame: shown as
    /// `file: cannot read: reason` (DESIGN §5.7), the one wording of every
    /// surface for a missing file, an unreadable one or one that is not text.
    pub fn unreadable(file: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Self {
            file: file.into(),
            field: String::new(),
            reason: format!("cannot read: {reason}"),
        }
    }
}

/// The text of file `file`'s bytes, or why they are not a text file: the
/// check of every surface that reads a scenario (a path, a dropped or
/// picked file, a link).
pub fn text_of(file: &str, bytes: Vec<u8>) -> Result<String, ScenarioError> {
    text_of_kind(file, bytes, SCENARIO_IS_TEXT)
}

/// What a scenario file should be, said when it is not text.
const SCENARIO_IS_TEXT: &str = "a scenario is a TOML text file";

/// [`text_of`] for a file of another kind (`mcone check --twists`): `note`
/// ends the refusal of bytes that are not UTF-8 and says what the file
/// should be (`a twist file is text, one vx, vz, w per line`).
pub fn text_of_kind(file: &str, bytes: Vec<u8>, note: &str) -> Result<String, ScenarioError> {
    String::from_utf8(bytes).map_err(|e| {
        ScenarioError::unreadable(
            file,
            format_args!(
                "not a text file (byte {} is not UTF-8); {note}",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// The text of the scenario file at `path` ([`text_of`] its bytes), named
/// by its path in errors.
pub fn read_text(path: &Path) -> Result<String, ScenarioError> {
    read_text_kind(path, SCENARIO_IS_TEXT)
}

/// [`read_text`] for a file of another kind, `note` as in [`text_of_kind`]:
/// `file: cannot read: reason` (DESIGN §5.7) for a file that is missing,
/// unreadable or not text.
pub fn read_text_kind(path: &Path, note: &str) -> Result<String, ScenarioError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| ScenarioError::unreadable(&file, e))?;
    text_of_kind(&file, bytes, note)
}

/// The object being regrasped.
#[derive(Debug, Clone, PartialEq)]
pub struct Object {
    /// Display name.
    pub name: String,
    /// Outline (m), counter-clockwise.
    pub polygon: Polygon,
    /// Mass (kg).
    pub mass: f64,
    /// Centre of mass (m), object coordinates.
    pub com: Vec2,
}

impl Object {
    /// Radius of gyration about the COM (m): the length that makes rotation
    /// rates and speeds comparable on this object (twist metrics, displays).
    pub fn characteristic_length(&self) -> f64 {
        self.polygon.radius_of_gyration(self.com)
    }
}

/// The grasp (on a table: the support contact under the COM).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GraspSpec {
    /// Finger-patch centre at `q = 0` (m), object coordinates.
    pub at: Vec2,
    /// Normal force of each finger (N); on a table, the weight component.
    pub force: f64,
    /// Coulomb coefficient at the support.
    pub friction: f64,
    /// Patch radius (m).
    pub patch_radius: f64,
    /// Limit-surface integration constant.
    pub c: f64,
    /// Number of fingers (1 on a table).
    pub fingers: u32,
}

/// A pusher: a fixed feature of the world the object is pushed against.
#[derive(Debug, Clone, PartialEq)]
pub struct Pusher {
    /// Unique name (`left`, `right`, `bottom`, …).
    pub name: String,
    /// Contact geometry (m), object coordinates.
    pub shape: PusherShape,
    /// Unit direction it pushes the object.
    pub normal: Vec2,
    /// Coulomb coefficient.
    pub friction: f64,
    /// Its generalized friction cone at the object's COM.
    pub friction_cone: FrictionCone,
}

/// The regrasp task.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Task {
    /// Start configuration.
    pub start: Pose,
    /// Goal configuration.
    pub goal: Pose,
    /// Per-axis tolerance on reaching the goal.
    pub tolerance: Pose,
}

/// A validated scenario: object, grasp, gravity, pushers and task
/// (DESIGN §5).
///
/// Units: files are in mm, g, N, deg; a `Scenario` is **SI throughout**
/// (m, kg, N, rad), geometry in object coordinates (m), the task's poses
/// in the gripper frame ([`Pose`]). Every refusal is a [`ScenarioError`]
/// naming the file, the field and the reason.
///
/// ```
/// use motioncone_core::Scenario;
///
/// let text = include_str!("../../../assets/scenarios/rect-validation.toml");
/// let scenario = Scenario::from_toml(text, "rect-validation.toml")?;
/// assert!((scenario.object.mass - 0.113).abs() < 1e-15); // 113 g, in kg
/// assert!((scenario.grasp.patch_radius - 0.005).abs() < 1e-15); // 5 mm, in m
/// assert_eq!(scenario.grasp.force, 45.0); // N per finger
/// let names: Vec<&str> = scenario.pushers.iter().map(|p| p.name.as_str()).collect();
/// assert_eq!(names, ["left", "right", "bottom"]);
/// assert_eq!(scenario.task.goal.to_mm_deg(), [10.0, 0.0, 0.0]);
///
/// // A faulty file is refused with the field that is wrong.
/// let bad = text.replace("mass = 113", "mass = -113");
/// let err = Scenario::from_toml(&bad, "bad.toml").unwrap_err();
/// assert_eq!((err.file.as_str(), err.field.as_str()), ("bad.toml", "object.mass"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Where it came from (file path or a source name).
    pub source: String,
    /// The file it was validated from, as given (file units): what a plan
    /// report embeds so the plan can be replayed.
    pub file: ScenarioFile,
    /// The object.
    pub object: Object,
    /// The grasp.
    pub grasp: GraspSpec,
    /// Gravity and the Fig. 3 setting.
    pub gravity: Gravity,
    /// Pushers, in file order.
    pub pushers: Vec<Pusher>,
    /// The task.
    pub task: Task,
    /// The parameter box of `[uncertainty]` (DESIGN §3.7, §5.8); `None` when
    /// the file has no such table (the parameters are taken as exact).
    pub uncertainty: Option<Uncertainty>,
}

/// A task given in place of the file's (`mcone plan --start/--goal`): X mm,
/// Z mm, θ deg; `None` keeps the file's.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize, serde::Deserialize)]
pub struct TaskOverride {
    /// The start pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub start: Option<[f64; 3]>,
    /// The goal pose.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal: Option<[f64; 3]>,
}

impl Scenario {
    /// Load and validate a scenario file.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let source = path.display().to_string();
        Self::from_toml(&read_text(path)?, &source)
    }

    /// Parse and validate scenario TOML; `source` names it in errors.
    pub fn from_toml(text: &str, source: &str) -> Result<Self, ScenarioError> {
        validate::from_toml(text, source)
    }

    /// Parse and validate a scenario given as JSON text of the same
    /// document (keys and units of the TOML file, DESIGN §5; Python's
    /// `Scenario.from_dict`); `source` names it in errors, which name the
    /// field as a TOML file's would.
    pub fn from_json(text: &str, source: &str) -> Result<Self, ScenarioError> {
        validate::from_json(text, source)
    }

    /// Validate a scenario already parsed (or edited, as the viewer does) in
    /// file units; `source` names it in errors.
    pub fn from_file(file: &ScenarioFile, source: &str) -> Result<Self, ScenarioError> {
        validate::from_file(file, source)
    }

    /// This scenario with its task's start and/or goal replaced (`mcone plan
    /// --start/--goal`; X mm, Z mm, θ deg), validated as the file's own
    /// would be (a refusal names `task.start` or `task.goal`). Its
    /// [`file`](Self::file) stays the file as read: a plan report records
    /// the override beside it ([`crate::report::PlanReport::task`]).
    pub fn with_task(&self, task: &TaskOverride) -> Result<Self, ScenarioError> {
        let mut edited = self.file.clone();
        if let Some(start) = task.start {
            edited.task.start = Some(start);
        }
        if let Some(goal) = task.goal {
            edited.task.goal = goal;
        }
        let mut s = Self::from_file(&edited, &self.source)?;
        s.file = self.file.clone();
        Ok(s)
    }

    /// The support at configuration `pose` with grip force `grip` (N per
    /// finger; ignored on a table, where the weight presses).
    pub fn grasp_at(&self, pose: &Pose, grip: f64) -> Grasp {
        self.grasp_with_finger_at(pose.finger_on_object(self.grasp.at), grip)
    }

    /// [`grasp_at`](Self::grasp_at) given the finger centre on the object
    /// (object coordinates, m) instead of the configuration.
    pub fn grasp_with_finger_at(&self, finger: Vec2, grip: f64) -> Grasp {
        self.grasp_with_factors(finger, grip, &Factors::NOMINAL)
    }

    /// [`grasp_with_finger_at`](Self::grasp_with_finger_at) for one member
    /// of a parameter box (DESIGN §3.7): the finger (or table) friction, the
    /// grip and the mass multiplied by `factors` (the pusher friction factor
    /// is not the grasp's: see [`Factors::pusher_friction`]). On a table the
    /// normal force is the weight component of the scaled mass, and the grip
    /// factor is ignored. [`Factors::NOMINAL`] gives the nominal grasp bit for
    /// bit (every factor is an exact 1).
    pub fn grasp_with_factors(&self, finger: Vec2, grip: f64, factors: &Factors) -> Grasp {
        let g = &self.grasp;
        let mass = self.object.mass * factors.mass;
        let (d, grip) = match self.gravity.support() {
            SupportKind::Fingers => (finger - self.object.com, grip * factors.grip),
            // The loader computed `g.force` by this same call at the nominal
            // mass, so the nominal factors reproduce it exactly.
            SupportKind::Table => (Vec2::zeros(), self.gravity.table_normal_force(mass)),
        };
        let friction = g.friction * factors.finger_friction;
        Grasp {
            surface: LimitSurface::from_contact(g.fingers, friction, grip, g.patch_radius, g.c),
            jacobian: ContactJacobian { d },
            gravity: self.gravity.wrench(mass),
            grip,
        }
    }

    /// True when the whole finger patch lies on the object at `pose`
    /// (always true on a table, where nothing holds the object but the table).
    pub fn grasp_maintained(&self, pose: &Pose) -> bool {
        self.patch_on_object(pose.finger_on_object(self.grasp.at))
    }

    /// [`grasp_maintained`](Self::grasp_maintained) given the finger centre
    /// on the object (object coordinates, m).
    pub fn patch_on_object(&self, finger: Vec2) -> bool {
        self.patch_room(finger).is_some()
    }

    /// [`patch_on_object`](Self::patch_on_object) with the room left
    /// (`Polygon::disc_clearance`, m): `Some(c)` when the patch is on the
    /// object, and then it stays on for any finger centre less than `c`
    /// away; infinite on a table, where nothing needs the patch.
    pub fn patch_room(&self, finger: Vec2) -> Option<f64> {
        match self.gravity.support() {
            SupportKind::Fingers => self
                .object
                .polygon
                .disc_clearance(finger, self.grasp.patch_radius),
            SupportKind::Table => Some(f64::INFINITY),
        }
    }

    /// The pusher called `name`.
    pub fn pusher(&self, name: &str) -> Option<&Pusher> {
        self.pushers.iter().find(|p| p.name == name)
    }
}

/// A scenario shipped in `assets/scenarios/`, for the crate's unit tests.
#[cfg(test)]
pub(crate) fn shipped(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/scenarios")
        .join(name);
    Scenario::load(&path).expect("a shipped scenario loads")
}
