//! The plan being followed (DESIGN §4.1): which edge is under way at a
//! time of the plan, its command, and the pose the plan predicts.

use crate::kinematics::Pose;
use crate::planner::PlanStep;
use crate::scenario::Scenario;
use crate::spatial::Twist;

/// The plan being followed, from its start time.
#[derive(Debug, Clone)]
pub(super) struct Active {
    pub(super) steps: Vec<PlanStep>,
    /// Plan time 0 (s, on the observations' clock); set by the first
    /// observation for the first plan.
    pub(super) t0: Option<f64>,
    pub(super) robust: bool,
}

/// Edges start at whole seconds of plan time; a time this close before one
/// is taken as the edge's start (the caller's clock sums durations).
const EDGE_SLACK: f64 = 1e-9;

impl Active {
    pub(super) fn edges(&self) -> usize {
        self.steps.len().saturating_sub(1)
    }

    /// The edge at plan time `tau` and the time into it; `None` after the end.
    pub(super) fn edge_at(&self, tau: f64) -> Option<(usize, f64)> {
        let k = (tau + EDGE_SLACK).floor().max(0.0) as usize;
        (k < self.edges()).then(|| (k, (tau - k as f64).max(0.0)))
    }

    /// The pusher and twist of edge `k`.
    pub(super) fn push(&self, k: usize) -> Option<(usize, Twist)> {
        self.steps.get(k + 1)?.push.map(|p| (p.pusher, p.twist))
    }

    /// Where the plan says the object is at plan time `tau`.
    pub(super) fn predicted(&self, tau: f64, s: &Scenario) -> Pose {
        match self.edge_at(tau) {
            Some((k, into)) => match self.push(k) {
                Some((_, v)) => self.steps[k].pose.integrate(v, into, s.grasp.at, s.object.com),
                None => self.steps[k].pose,
            },
            None => self.steps.last().map_or(s.task.start, |st| st.pose),
        }
    }
}
