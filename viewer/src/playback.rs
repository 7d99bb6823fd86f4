//! Playing a plan back: where the object is in the grasp at any time along
//! the plan, by the core's exact SE(2) integration of each edge's twist.
//! Edges last unit time, so time runs from 0 to the number of edges.

use motioncone_core::planner::PlanStep;
use motioncone_core::{Pose, Scenario, Twist};

/// The state of the regrasp at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Configuration in the grasp.
    pub pose: Pose,
    /// Pusher and twist of the edge being executed; `None` at the start.
    pub push: Option<(usize, Twist)>,
    /// Index of the edge (1-based step index into the plan).
    pub step: usize,
}

/// Total playback time: one unit per edge.
pub fn duration(steps: &[PlanStep]) -> f64 {
    steps.len().saturating_sub(1) as f64
}

/// The regrasp at time `t` (clamped to the plan).
pub fn frame_at(scenario: &Scenario, steps: &[PlanStep], t: f64) -> Option<Frame> {
    let first = steps.first()?;
    let t = if t.is_finite() {
        t.clamp(0.0, duration(steps))
    } else {
        0.0
    };
    if t <= 0.0 || steps.len() < 2 {
        return Some(Frame {
            pose: first.pose,
            push: None,
            step: 0,
        });
    }
    // Edge k runs over times (k − 1, k].
    let k = (t.ceil() as usize).clamp(1, steps.len() - 1);
    let from = steps[k - 1].pose;
    let push = steps[k].push?;
    let frac = (t - (k - 1) as f64).clamp(0.0, 1.0);
    let pose = from.integrate(push.twist, frac, scenario.grasp.at, scenario.object.com);
    Some(Frame {
        pose,
        push: Some((push.pusher, push.twist)),
        step: k,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assets::SCENARIOS;
    use motioncone_core::planner::{PlannerConfig, plan};

    #[test]
    fn playback_starts_at_the_start_and_ends_on_the_plan_s_last_pose() {
        let (name, text) = SCENARIOS[0];
        let scenario = Scenario::from_toml(text, name).expect("loads");
        let config = PlannerConfig::for_scenario(&scenario);
        let result = plan(&scenario, &config, &mut |_| false).expect("plans");
        let steps = &result.steps;
        assert!(steps.len() >= 2);
        let start = frame_at(&scenario, steps, 0.0).expect("frame");
        assert_eq!(start.pose, steps[0].pose);
        let end = frame_at(&scenario, steps, duration(steps)).expect("frame");
        let last = steps[steps.len() - 1].pose;
        assert!((end.pose.x - last.x).abs() < 1e-9 && (end.pose.z - last.z).abs() < 1e-9);
        // Halfway through an edge the pose lies between its ends.
        let mid = frame_at(&scenario, steps, 0.5).expect("frame");
        assert_eq!(mid.step, 1);
        assert!(mid.push.is_some());
        let (a, b) = (steps[0].pose, steps[1].pose);
        let d = |p: Pose, q: Pose| ((p.x - q.x).powi(2) + (p.z - q.z).powi(2)).sqrt();
        assert!(d(mid.pose, a) < d(a, b) && d(mid.pose, b) < d(a, b));
        // Out-of-range and non-finite times clamp.
        assert_eq!(frame_at(&scenario, steps, f64::NAN).map(|f| f.step), Some(0));
        assert_eq!(
            frame_at(&scenario, steps, 1e9).map(|f| f.step),
            Some(steps.len() - 1)
        );
    }
}
