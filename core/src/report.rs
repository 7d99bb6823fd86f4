//! A regrasp plan as a document in display units (mm, deg, mm/s, deg/s): the
//! one shape of `mcone plan --json` (DESIGN §6) and of the viewer's "Export
//! JSON", so the two can never drift apart.

use crate::Scenario;
use crate::planner::{PlanResult, Propagation, PushStats};
use crate::units::twist_to_display;
use serde::Serialize;

/// The units of a [`PlanReport`].
#[derive(Debug, Clone, Copy, Serialize)]
pub struct PlanUnits {
    /// `[X, Z, θ]` of every pose.
    pub pose: [&'static str; 3],
    /// `[vx, vz, ω]` of every twist, each held for 1 s.
    pub twist: [&'static str; 3],
    /// Planning time.
    pub time: &'static str,
}

/// The units every plan report uses.
pub const PLAN_UNITS: PlanUnits = PlanUnits {
    pose: ["mm", "mm", "deg"],
    twist: ["mm/s", "mm/s", "deg/s"],
    time: "ms",
};

/// A planning run, as `mcone plan --json` prints it (DESIGN §6).
#[derive(Debug, Clone, Serialize)]
pub struct PlanReport {
    /// Units of the numbers below.
    pub units: PlanUnits,
    /// The scenario's source (its file name).
    pub scenario: String,
    /// [`planner_name`] of the propagation used.
    pub planner: &'static str,
    /// Seed of the run.
    pub seed: u64,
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
    /// The report of `result`, planned on `scenario` with `propagation` and
    /// `seed` in `time_ms`; the tree included when `with_tree`.
    pub fn new(
        scenario: &Scenario,
        propagation: Propagation,
        seed: u64,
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
                pose: st.pose.to_display(),
                pusher: st.push.map(|p| name(p.pusher)),
                twist: st.push.map(|p| twist_to_display(p.twist)),
            })
            .collect();
        let pushes = result
            .pushes()
            .iter()
            .map(|q| {
                let twists: Vec<[f64; 3]> = q.twists.iter().map(|t| twist_to_display(*t)).collect();
                PushReport {
                    pusher: name(q.pusher),
                    from: q.from.to_display(),
                    to: q.to.to_display(),
                    twist: twists.first().copied().unwrap_or([0.0; 3]),
                    twists,
                }
            })
            .collect();
        Self {
            units: PLAN_UNITS,
            scenario: scenario.source.clone(),
            planner: planner_name(propagation),
            seed,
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
                nodes: nodes.iter().map(|n| n.pose.to_display()).collect(),
                edges: nodes
                    .iter()
                    .enumerate()
                    .filter_map(|(i, n)| n.parent.map(|p| [p, i]))
                    .collect(),
            }),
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
        let rep = PlanReport::new(&s, c.propagation, c.seed, &r, 1.5, true);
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
