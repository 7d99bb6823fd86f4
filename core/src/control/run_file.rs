//! The run file (issue 27, DESIGN §4.1 "A run on screen"): one execution of
//! a task, closed loop or open loop, in a simulator or the core's ideal
//! world, as JSON. The MuJoCo loop (`motioncone.mujoco.run(...).as_dict()`)
//! and [`record_ideal`](super::record_ideal) write it; the viewer reads it
//! through [`RunFile::from_json`] and never parses mechanics itself.
//!
//! The reader is strict: a wrong `kind` or `version`, a missing field (an
//! absent value is `null`, never a missing key), a non-finite number, wrong
//! units or rows out of time order are refused with the file, the field and
//! the reason. Fields a later writer adds are ignored, so version 1 can grow.
//! Units at the edge, as in plan files: mm, deg, s, mm/s, deg/s; poses are
//! `[X mm, Z mm, θ deg]` of the object in the grasp.

use crate::kinematics::Pose;
use serde::{Deserialize, Deserializer, Serialize};

/// The `kind` every run file carries.
pub const KIND: &str = "motioncone.run";
/// The one version this reader knows.
pub const VERSION: u32 = 1;

/// Why a run file was refused: the file, the field (a serde path such as
/// `trace[3].true`) and the reason.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{file}: {field}: {reason}")]
pub struct RunFileError {
    /// The file's name as given.
    pub file: String,
    /// The field at fault.
    pub field: String,
    /// Why.
    pub reason: String,
}

/// The factors on the file's values (friction on the fingers' and every
/// pusher's, grip, mass).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunFactors {
    /// Friction factor.
    pub friction: f64,
    /// Grip factor.
    pub grip: f64,
    /// Mass factor.
    pub mass: f64,
}

/// The observation noise, one standard deviation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunNoise {
    /// On X and Z (mm).
    pub mm: f64,
    /// On θ (deg).
    pub deg: f64,
}

/// The units the file states; only the ones below are accepted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunUnits {
    /// Time: `s`.
    pub t: String,
    /// Poses: `mm, mm, deg`.
    pub pose: String,
    /// Twists: `mm/s, mm/s, deg/s`.
    pub twist: String,
}

impl RunUnits {
    /// The units of version 1.
    pub fn v1() -> Self {
        Self {
            t: "s".into(),
            pose: "mm, mm, deg".into(),
            twist: "mm/s, mm/s, deg/s".into(),
        }
    }
}

/// Why the controller planned again, as the file words it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunReplanReason {
    /// The averaged observation left the plan's prediction.
    Deviation,
    /// A push predicted to stick did something else.
    Outcome,
    /// The plan ended outside the goal's tolerance.
    Short,
}

/// One replan of a closed-loop run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunReplan {
    /// When (s).
    pub t: f64,
    /// Why.
    pub reason: RunReplanReason,
    /// For `outcome`: the slip's name (`slide +t`, `pivot a`, …).
    #[serde(deserialize_with = "present")]
    pub mode: Option<String>,
    /// The pose planned from (mm, mm, deg).
    pub from: [f64; 3],
    /// The new plan is robust over the credible box.
    pub robust: bool,
    /// The new plan reaches the goal.
    pub found: bool,
    /// The rest of the previous plan was reused.
    pub repaired: bool,
    /// The new plan's poses from `from`.
    pub path: Vec<[f64; 3]>,
}

/// One row of the trace: an observation (closed loop) or 0.1 mm of motion
/// (open loop).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRow {
    /// Time (s).
    pub t: f64,
    /// What the controller saw (noisy).
    pub observed: [f64; 3],
    /// The simulator's pose.
    #[serde(rename = "true")]
    pub true_pose: [f64; 3],
    /// The current plan's predicted pose now, or `null`.
    #[serde(deserialize_with = "present")]
    pub planned: Option<[f64; 3]>,
    /// The pusher commanded, or `null` when done.
    #[serde(deserialize_with = "present")]
    pub pusher: Option<String>,
    /// The commanded twist (mm/s, mm/s, deg/s), or `null`.
    #[serde(deserialize_with = "present")]
    pub twist: Option<[f64; 3]>,
    /// A replan happened at this row.
    pub replan: bool,
    /// The estimate of the factors, `null` for open loop.
    #[serde(deserialize_with = "present")]
    pub estimate: Option<RunFactors>,
}

/// A run file, version 1 (see the module docs and `RUN-FORMAT`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunFile {
    /// Always [`KIND`].
    pub kind: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// The scenario's file: a path (relative to the run file or the working
    /// directory) or a shipped scenario's name.
    pub scenario_file: String,
    /// [`scenario_sha256`](crate::report::scenario_sha256) of that file.
    pub scenario_hash: String,
    /// `mujoco X.Y.Z` or `ideal` (the core's [`IdealWorld`](super::IdealWorld)).
    pub simulator: String,
    /// Closed loop (the controller) or open loop (a plan replayed blind).
    pub closed_loop: bool,
    /// The true factors on the file's values.
    pub truth: RunFactors,
    /// The observation noise.
    pub noise: RunNoise,
    /// The seed of the noise and the plans.
    pub seed: u64,
    /// Observations per second.
    pub rate_hz: f64,
    /// The units of the numbers.
    pub units: RunUnits,
    /// The task's start.
    pub start: [f64; 3],
    /// The task's goal.
    pub goal: [f64; 3],
    /// The goal's tolerance.
    pub tolerance: [f64; 3],
    /// The first plan's poses (open loop: the plan).
    pub planned: Vec<[f64; 3]>,
    /// The true final pose.
    #[serde(rename = "final")]
    pub final_pose: [f64; 3],
    /// The final pose is within tolerance of the goal.
    pub within_tolerance: bool,
    /// Every replan, in time order (empty for open loop).
    pub replans: Vec<RunReplan>,
    /// The trace, in time order.
    pub trace: Vec<RunRow>,
}

/// An `Option` whose key must be present (`null` where absent): serde's
/// derive would take a missing key for `None` otherwise.
fn present<'de, D: Deserializer<'de>, T: Deserialize<'de>>(d: D) -> Result<Option<T>, D::Error> {
    Option::<T>::deserialize(d)
}

/// A pose of the file in SI.
pub fn pose(p: &[f64; 3]) -> Pose {
    Pose::from_display(*p)
}

impl RunFile {
    /// Read and check a run file's JSON `text`; `file` names it in errors.
    pub fn from_json(text: &str, file: &str) -> Result<Self, RunFileError> {
        let err = |field: String, reason: String| RunFileError {
            file: file.to_string(),
            field,
            reason,
        };
        let mut de = serde_json::Deserializer::from_str(text);
        let run: Self = serde_path_to_error::deserialize(&mut de).map_err(|e| {
            let message = e.inner().to_string();
            let path = e.path().to_string();
            // A missing key is reported at its parent: name the key itself.
            let missing = message
                .strip_prefix("missing field `")
                .and_then(|m| m.split('`').next());
            let field = match (missing, path.as_str()) {
                (Some(k), "." | "") => k.to_string(),
                (Some(k), p) => format!("{p}.{k}"),
                (None, "." | "") => "(top level)".to_string(),
                (None, p) => p.to_string(),
            };
            err(field, message)
        })?;
        run.check().map_err(|(field, reason)| err(field, reason))?;
        Ok(run)
    }

    /// The checks serde cannot make: the kind and version first (a plan
    /// file or a later version is named as such), then the units, every
    /// number finite, and the rows and replans in time order.
    fn check(&self) -> Result<(), (String, String)> {
        let bad = |field: &str, reason: String| Err((field.to_string(), reason));
        if self.kind != KIND {
            return bad(
                "kind",
                format!("is \"{}\", not \"{KIND}\": not a run file", self.kind),
            );
        }
        if self.version != VERSION {
            return bad(
                "version",
                format!("is {}; this reader knows version {VERSION}", self.version),
            );
        }
        if self.units != RunUnits::v1() {
            return bad(
                "units",
                format!(
                    "must be t \"s\", pose \"mm, mm, deg\", twist \"mm/s, mm/s, deg/s\"; the file has {:?}",
                    self.units
                ),
            );
        }
        let mut f = Finite::default();
        f.factors("truth", &self.truth);
        f.num("noise.mm", self.noise.mm);
        f.num("noise.deg", self.noise.deg);
        f.num("rate_hz", self.rate_hz);
        f.triple("start", &self.start);
        f.triple("goal", &self.goal);
        f.triple("tolerance", &self.tolerance);
        f.path("planned", &self.planned);
        f.triple("final", &self.final_pose);
        for (k, r) in self.replans.iter().enumerate() {
            f.num(&format!("replans[{k}].t"), r.t);
            f.triple(&format!("replans[{k}].from"), &r.from);
            f.path(&format!("replans[{k}].path"), &r.path);
        }
        for (k, row) in self.trace.iter().enumerate() {
            f.num(&format!("trace[{k}].t"), row.t);
            f.triple(&format!("trace[{k}].observed"), &row.observed);
            f.triple(&format!("trace[{k}].true"), &row.true_pose);
            if let Some(p) = &row.planned {
                f.triple(&format!("trace[{k}].planned"), p);
            }
            if let Some(v) = &row.twist {
                f.triple(&format!("trace[{k}].twist"), v);
            }
            if let Some(e) = &row.estimate {
                f.factors(&format!("trace[{k}].estimate"), e);
            }
        }
        if let Some(field) = f.first {
            return bad(&field, "is not a finite number".into());
        }
        // Finite by now, so not NaN.
        if self.rate_hz <= 0.0 {
            return bad("rate_hz", format!("is {}; it must be positive", self.rate_hz));
        }
        if self.noise.mm < 0.0 || self.noise.deg < 0.0 {
            return bad("noise", "a standard deviation cannot be negative".into());
        }
        if self.trace.is_empty() {
            return bad("trace", "is empty: a run has at least one row".into());
        }
        if self.planned.is_empty() {
            return bad("planned", "is empty: a plan has at least its start pose".into());
        }
        if let Some(k) = (1..self.trace.len()).find(|&k| self.trace[k].t < self.trace[k - 1].t) {
            return bad(
                &format!("trace[{k}].t"),
                format!(
                    "{} s is before the row above's {} s: rows must be in time order",
                    self.trace[k].t,
                    self.trace[k - 1].t
                ),
            );
        }
        if let Some(k) = (1..self.replans.len()).find(|&k| self.replans[k].t < self.replans[k - 1].t) {
            return bad(
                &format!("replans[{k}].t"),
                format!(
                    "{} s is before the replan above's {} s: replans must be in time order",
                    self.replans[k].t,
                    self.replans[k - 1].t
                ),
            );
        }
        if let Some(k) = self.replans.iter().position(|r| r.path.is_empty()) {
            return bad(&format!("replans[{k}].path"), "is empty".into());
        }
        Ok(())
    }

    /// When the trace begins and ends (s).
    pub fn span(&self) -> (f64, f64) {
        let first = self.trace.first().map_or(0.0, |r| r.t);
        (first, self.trace.last().map_or(first, |r| r.t))
    }

    /// The last row at or before `t` (the first row before the trace
    /// begins).
    pub fn row_at(&self, t: f64) -> Option<&RunRow> {
        let k = self.trace.partition_point(|r| r.t <= t);
        self.trace.get(k.saturating_sub(1))
    }
}

/// The first non-finite number's field, checked in file order.
#[derive(Default)]
struct Finite {
    first: Option<String>,
}

impl Finite {
    fn num(&mut self, field: &str, x: f64) {
        if self.first.is_none() && !x.is_finite() {
            self.first = Some(field.to_string());
        }
    }

    fn triple(&mut self, field: &str, p: &[f64; 3]) {
        for (i, x) in p.iter().enumerate() {
            self.num(&format!("{field}[{i}]"), *x);
        }
    }

    fn path(&mut self, field: &str, path: &[[f64; 3]]) {
        for (k, p) in path.iter().enumerate() {
            self.triple(&format!("{field}[{k}]"), p);
        }
    }

    fn factors(&mut self, field: &str, f: &RunFactors) {
        self.num(&format!("{field}.friction"), f.friction);
        self.num(&format!("{field}.grip"), f.grip);
        self.num(&format!("{field}.mass"), f.mass);
    }
}
