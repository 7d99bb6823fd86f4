//! A regrasp plan as a document in display units (mm, deg, mm/s, deg/s): the
//! one shape of `mcone plan --json` (DESIGN §6) and of the viewer's "Export
//! JSON", so the two can never drift apart. It carries everything a re-run
//! needs (the scenario as loaded, its hash, every planner setting), so
//! `mcone plan --replay` can reproduce it, and per push what a robot needs to
//! execute it (DESIGN §6.6). What `mcone plan` adds beside it when asked
//! (a Monte-Carlo replay, a diagnosis) is in analyses.rs.

use crate::Scenario;
use crate::planner::{PlanResult, PlannerConfig, Propagation, PushStats};
use crate::robust::{MAX_HALF_WIDTH, Uncertainty};
use crate::scenario::{ScenarioFile, TaskOverride};
use crate::trajectory::{PusherFrame, Timing, waypoints};
use crate::units::{clean, to_mm, twist_to_display};
use crate::{PusherShape, kinematics::rotate};
use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

mod analyses;
pub use analyses::{DiagnosisDoc, MonteCarloDoc, WorstEdge};

/// The units of a [`PlanReport`].
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PlanUnits {
    /// `[X, Z, θ]` of every pose.
    pub pose: [&'static str; 3],
    /// `[vx, vz, ω]` of every twist, each held for 1 s.
    pub twist: [&'static str; 3],
    /// Planning time.
    pub time: &'static str,
    /// `[t, x, z, θ]` of the gripper's waypoints in a pusher's frame.
    pub gripper: [&'static str; 4],
}

/// The units every plan report uses.
pub const PLAN_UNITS: PlanUnits = PlanUnits {
    pose: ["mm", "mm", "deg"],
    twist: ["mm/s", "mm/s", "deg/s"],
    time: "ms",
    gripper: ["s", "mm", "mm", "deg"],
};

/// Every setting of a planning run, in display units: with the scenario it
/// determines the plan bit for bit (the planner is deterministic per seed).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlanSettings {
    /// `"motion-cone"` or `"rejection-check"`.
    pub planner: String,
    /// Twists tried per step by the rejection check; absent for motion cones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rejection_samples: Option<usize>,
    /// Random seed.
    pub seed: u64,
    /// Grip force per finger (N); on a table the weight component.
    pub grip: f64,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Wall-clock budget (ms), if one was set. A run the clock cut short is
    /// replayed by its iteration count, which the clock does not affect.
    pub budget_ms: Option<f64>,
    /// Probability of sampling the goal.
    pub goal_bias: f64,
    /// Unit step in the planner's metric (mm).
    pub step_mm: f64,
    /// RRT* rewiring radius (mm).
    pub radius_mm: f64,
    /// Stop once a goal node costs at most this; absent: the first plan.
    pub cost_threshold: Option<f64>,
    /// The box a robust plan (`mcone plan --robust`, DESIGN §3.7, §6.4) was
    /// planned for; absent for a nominal plan, so nominal reports are
    /// unchanged and replay as before.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<BoxSettings>,
    /// True for a plan of certain pushes only (`mcone plan --certain`,
    /// DESIGN §3.8, §6.4); absent (false) otherwise, so other reports are
    /// unchanged and replay as before.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub certain: bool,
}

/// Relative half-widths of a robust plan's box (DESIGN §5.8), as recorded in
/// [`PlanSettings::uncertainty`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoxSettings {
    /// Every friction coefficient.
    pub friction: f64,
    /// The grip per finger.
    pub grip: f64,
    /// The mass.
    pub mass: f64,
}

impl From<&Uncertainty> for BoxSettings {
    fn from(u: &Uncertainty) -> Self {
        Self {
            friction: u.friction,
            grip: u.grip,
            mass: u.mass,
        }
    }
}

impl BoxSettings {
    /// The box, or why these half-widths are not one (each in
    /// `[0, MAX_HALF_WIDTH]`).
    pub fn uncertainty(&self) -> Result<Uncertainty, String> {
        for (key, x) in [
            ("friction", self.friction),
            ("grip", self.grip),
            ("mass", self.mass),
        ] {
            if !(0.0..=MAX_HALF_WIDTH).contains(&x) {
                return Err(format!(
                    "settings.uncertainty.{key}: {x} must be in [0, {MAX_HALF_WIDTH}]"
                ));
            }
        }
        Ok(Uncertainty {
            friction: self.friction,
            grip: self.grip,
            mass: self.mass,
        })
    }
}

impl PlanSettings {
    /// The settings of `config`, with the wall-clock budget it ran under.
    pub fn new(config: &PlannerConfig, budget_ms: Option<f64>) -> Self {
        let rejection_samples = match config.propagation {
            Propagation::MotionCone => None,
            Propagation::Rejection { samples } => Some(samples),
        };
        Self {
            planner: planner_name(config.propagation).to_string(),
            rejection_samples,
            seed: config.seed,
            grip: config.grip,
            max_iterations: config.max_iterations,
            budget_ms,
            goal_bias: config.goal_bias,
            step_mm: to_mm(config.step),
            radius_mm: to_mm(config.radius),
            cost_threshold: config.cost_threshold.is_finite().then_some(config.cost_threshold),
            uncertainty: config.robust.as_ref().map(BoxSettings::from),
            certain: config.certain,
        }
    }

    /// The planner configuration these settings describe, or why not.
    pub fn config(&self) -> Result<PlannerConfig, String> {
        let propagation = match (self.planner.as_str(), self.rejection_samples) {
            ("motion-cone", None) => Propagation::MotionCone,
            ("rejection-check", Some(samples)) if samples > 0 => Propagation::Rejection { samples },
            (p, n) => {
                return Err(format!(
                    "settings.planner: \"{p}\" with rejection_samples {n:?} is not a planner"
                ));
            }
        };
        let finite = [self.grip, self.goal_bias, self.step_mm, self.radius_mm];
        if finite.iter().any(|x| !x.is_finite() || *x < 0.0) {
            return Err("settings: grip, goal_bias, step_mm and radius_mm must be finite and ≥ 0".into());
        }
        let robust = self
            .uncertainty
            .as_ref()
            .map(BoxSettings::uncertainty)
            .transpose()?;
        Ok(PlannerConfig {
            robust,
            seed: self.seed,
            max_iterations: self.max_iterations,
            goal_bias: self.goal_bias,
            step: crate::units::mm(self.step_mm),
            radius: crate::units::mm(self.radius_mm),
            cost_threshold: self.cost_threshold.unwrap_or(f64::INFINITY),
            propagation,
            grip: self.grip,
            certain: self.certain,
        })
    }
}

/// SHA-256 (hex) of the scenario as loaded: of its file form printed as
/// compact JSON, so an edited scenario in the viewer has a hash as well as a
/// file on disk, and two files that differ only in comments or layout hash
/// alike.
pub fn scenario_sha256(file: &ScenarioFile) -> String {
    let json = serde_json::to_vec(file).unwrap_or_default();
    Sha256::digest(&json).iter().map(|b| format!("{b:02x}")).collect()
}

/// A planning run, as `mcone plan --json` prints it (DESIGN §6).
#[derive(Debug, Clone, Serialize)]
pub struct PlanReport {
    /// Units of the numbers below.
    pub units: PlanUnits,
    /// The scenario's source (its file name).
    pub scenario: String,
    /// [`scenario_sha256`] of [`PlanReport::scenario_file`].
    pub scenario_sha256: String,
    /// [`planner_name`] of the propagation used.
    pub planner: &'static str,
    /// Seed of the run.
    pub seed: u64,
    /// Everything else the run was given.
    pub settings: PlanSettings,
    /// True for a robust plan (every edge sticks for the whole box of
    /// `settings.uncertainty`, DESIGN §3.7); absent (false) for a nominal
    /// plan, so nominal reports are unchanged.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub robust: bool,
    /// True when the goal was reached within tolerance.
    pub found: bool,
    /// Wall-clock planning time (ms).
    pub time_ms: f64,
    /// Planner iterations.
    pub iterations: usize,
    /// Tree size.
    pub nodes: usize,
    /// Plan cost (DESIGN §4 edge costs).
    pub cost: f64,
    /// The task's goal pose.
    pub goal: [f64; 3],
    /// Every edge of the plan, from the start pose.
    pub path: Vec<PathStep>,
    /// Consecutive edges with one pusher, merged.
    pub pushes: Vec<PushReport>,
    /// How propagation went (inside, projected, repaired, dropped).
    pub propagation: PushStats,
    /// The search tree, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tree: Option<TreeReport>,
    /// The scenario as loaded, in file units (mass, frictions, gravity,
    /// pushers, task): a replay needs no other file.
    pub scenario_file: ScenarioFile,
    /// The start and goal given on the command line in place of the file's
    /// task (`--start`, `--goal`); absent when the file's task was planned.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub task: Option<TaskOverride>,
}

/// One pose of the plan and the edge into it.
#[derive(Debug, Clone, Serialize)]
pub struct PathStep {
    /// Pose reached.
    pub pose: [f64; 3],
    /// Pusher of the edge into it; `None` at the start.
    pub pusher: Option<String>,
    /// Twist of the edge into it; `None` at the start.
    pub twist: Option<[f64; 3]>,
}

/// One continuous push.
#[derive(Debug, Clone, Serialize)]
pub struct PushReport {
    /// Pusher name.
    pub pusher: String,
    /// Pose where the push starts.
    pub from: [f64; 3],
    /// Pose where it ends.
    pub to: [f64; 3],
    /// The first edge's twist.
    pub twist: [f64; 3],
    /// Every edge's twist, in order.
    pub twists: Vec<[f64; 3]>,
    /// Where the pusher touches the object (object coordinates, mm).
    pub contact: Contact,
    /// The pusher's frame on the object, in which `gripper` is given.
    pub frame: FrameReport,
    /// The gripper's pose in the pusher's frame at the push's start and at
    /// the end of each of its edges: `[t s, x mm, z mm, θ deg]` (DESIGN
    /// §6.6; the object stays still against the pusher, the gripper moves).
    pub gripper: Vec<[f64; 4]>,
    /// For every push after the first: where the new pusher must be in the
    /// gripper's frame before this push starts.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub switch: Option<SwitchReport>,
}

/// A pusher's contact on the object (mm, object coordinates).
#[derive(Debug, Clone, Serialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Contact {
    /// A flat contact from `a` to `b`.
    Line {
        /// One end.
        a: [f64; 2],
        /// The other end.
        b: [f64; 2],
    },
    /// A point contact.
    Point {
        /// The point.
        at: [f64; 2],
    },
}

/// A pusher's frame (DESIGN §6.6): origin on the object (mm), angle of its
/// `x` axis from the object's (deg).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrameReport {
    /// The contact's middle, object coordinates (mm).
    pub origin: [f64; 2],
    /// Its `x` axis, counter-clockwise from the object's `x` axis (deg).
    pub angle: f64,
}

/// A switch-over between pushers: with the grasp unchanged, the robot moves
/// the gripper until the new pusher's contact and normal are here in the
/// gripper's frame (origin the finger centre, axes the object's at `q = 0`).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct SwitchReport {
    /// The pusher left.
    pub from: usize,
    /// The middle of the new pusher's contact in the gripper's frame (mm).
    pub contact_in_gripper: [f64; 2],
    /// The new pusher's normal (into the object) in the gripper's frame.
    pub normal_in_gripper: [f64; 2],
}

/// The search tree.
#[derive(Debug, Clone, Serialize)]
pub struct TreeReport {
    /// Poses in insertion order.
    pub nodes: Vec<[f64; 3]>,
    /// `[parent, child]` index pairs.
    pub edges: Vec<[usize; 2]>,
}

/// The planner's name in reports: `"motion-cone"` or `"rejection-check"`.
pub fn planner_name(p: Propagation) -> &'static str {
    match p {
        Propagation::MotionCone => "motion-cone",
        Propagation::Rejection { .. } => "rejection-check",
    }
}

impl PlanReport {
    /// The report of `result`, planned on `scenario` with `config` in
    /// `time_ms` under a wall-clock budget of `budget_ms` (if any); the tree
    /// included when `with_tree`.
    pub fn new(
        scenario: &Scenario,
        config: &PlannerConfig,
        budget_ms: Option<f64>,
        result: &PlanResult,
        time_ms: f64,
        with_tree: bool,
    ) -> Self {
        let name = |i: usize| {
            scenario
                .pushers
                .get(i)
                .map_or_else(|| "?".into(), |p| p.name.clone())
        };
        let nodes = &result.tree.nodes;
        let path = result
            .steps
            .iter()
            .map(|st| PathStep {
                pose: st.pose.to_display().map(clean),
                pusher: st.push.map(|p| name(p.pusher)),
                twist: st.push.map(|p| twist_to_display(p.twist).map(clean)),
            })
            .collect();
        let at = scenario.grasp.at;
        let mm2 = |p: crate::spatial::Vec2| [clean(to_mm(p.x)), clean(to_mm(p.y))];
        let ways = waypoints(scenario, result, &Timing::per_edge(1));
        let pushes = result
            .pushes()
            .iter()
            .enumerate()
            .map(|(k, q)| {
                let twists: Vec<[f64; 3]> =
                    q.twists.iter().map(|t| twist_to_display(*t).map(clean)).collect();
                let p = &scenario.pushers[q.pusher];
                let frame = PusherFrame::of(p);
                let switch = (k > 0).then(|| SwitchReport {
                    from: k - 1,
                    contact_in_gripper: mm2(rotate(q.from.theta, frame.origin - at)
                        + crate::spatial::Vec2::new(q.from.x, q.from.z)),
                    normal_in_gripper: {
                        let n = rotate(q.from.theta, p.normal);
                        [clean(n.x), clean(n.y)]
                    },
                });
                PushReport {
                    pusher: q.name.clone(),
                    from: q.from.to_display().map(clean),
                    to: q.to.to_display().map(clean),
                    twist: twists.first().copied().unwrap_or([0.0; 3]),
                    twists,
                    contact: match p.shape {
                        PusherShape::Line(a, b) => Contact::Line { a: mm2(a), b: mm2(b) },
                        PusherShape::Point(a) => Contact::Point { at: mm2(a) },
                    },
                    frame: FrameReport {
                        origin: mm2(frame.origin),
                        angle: clean(frame.angle.to_degrees()),
                    },
                    gripper: ways
                        .iter()
                        .filter(|w| w.push == k)
                        .map(|w| {
                            let [x, z] = mm2(w.gripper.position);
                            [clean(w.t), x, z, clean(w.gripper.angle.to_degrees())]
                        })
                        .collect(),
                    switch,
                }
            })
            .collect();
        Self {
            units: PLAN_UNITS,
            scenario: scenario.source.clone(),
            scenario_sha256: scenario_sha256(&scenario.file),
            planner: planner_name(config.propagation),
            seed: config.seed,
            settings: PlanSettings::new(config, budget_ms),
            robust: config.robust.is_some(),
            found: result.found,
            time_ms,
            iterations: result.iterations,
            nodes: nodes.len(),
            cost: result.cost(),
            goal: scenario.task.goal.to_display(),
            path,
            pushes,
            propagation: result.stats,
            tree: with_tree.then(|| TreeReport {
                nodes: nodes.iter().map(|n| n.pose.to_display().map(clean)).collect(),
                edges: nodes
                    .iter()
                    .enumerate()
                    .filter_map(|(i, n)| n.parent.map(|p| [p, i]))
                    .collect(),
            }),
            scenario_file: scenario.file.clone(),
            task: None,
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::planner::{PlannerConfig, plan};
    use crate::scenario::shipped;

    #[test]
    fn a_report_names_pushers_merges_pushes_and_uses_display_units() {
        let s = shipped("t-shape-regrasp.toml");
        let c = PlannerConfig::for_scenario(&s);
        let r = plan(&s, &c, &mut |_| false).unwrap();
        let rep = PlanReport::new(&s, &c, None, &r, 1.5, true);
        assert!(rep.found);
        assert_eq!(rep.planner, "motion-cone");
        assert_eq!(rep.path.len(), r.steps.len());
        assert_eq!(rep.path[0].pusher, None);
        // The last pose is the goal, within tolerance, in mm and degrees.
        let last = rep.path.last().unwrap().pose;
        let goal = s.task.goal.to_display();
        let tol = s.task.tolerance.to_display();
        for k in 0..3 {
            assert!(
                (last[k] - goal[k]).abs() <= tol[k] + 1e-9,
                "axis {k}: {last:?} vs {goal:?}"
            );
        }
        // Pushes merge edges: their twists add up to the path's edges, and
        // neighbouring pushes use different pushers.
        let edges: usize = rep.pushes.iter().map(|p| p.twists.len()).sum();
        assert_eq!(edges, rep.path.len() - 1);
        for w in rep.pushes.windows(2) {
            assert_ne!(w[0].pusher, w[1].pusher);
        }
        assert!(
            rep.pushes
                .iter()
                .all(|p| s.pushers.iter().any(|q| q.name == p.pusher))
        );
        let tree = rep.tree.as_ref().unwrap();
        assert_eq!(tree.nodes.len(), rep.nodes);
        assert_eq!(tree.edges.len(), rep.nodes - 1);
        let j = serde_json::to_value(&rep).unwrap();
        assert_eq!(j["units"]["pose"][2], "deg");
        assert_eq!(j["pushes"][0]["twist"], j["pushes"][0]["twists"][0]);
    }
}
