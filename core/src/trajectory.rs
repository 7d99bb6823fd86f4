//! A plan as something a robot can execute: the gripper's motion in the
//! frame of the pusher it pushes against, and what to do at a switch-over
//! (DESIGN §6.6).
//!
//! During a sticking push the object does not move against the pusher, and
//! the pusher is fixed in the world, so the object is still in the world and
//! only the gripper moves. (For a line pusher sticking means exactly that.
//! A point pusher would let the object turn about the contact; the model
//! already assumes it does not — gravity is constant in object axes during a
//! push, DESIGN §3.3 — so the same choice is made here: the object keeps its
//! orientation in the world and the gripper turns.) The gripper's pose in
//! the pusher's frame is then the inverse of the object's pose in the
//! gripper, fixed up by where the pusher touches the object.
//!
//! The **pusher's frame**: origin at the middle of its contact on the object
//! (the midpoint of `a`–`b`, or `at`), `z` along its normal (out of the
//! pusher, into the object), `x` along its face so that `(x, z)` turn the
//! same way as the object's axes. For a pusher under the object pushing up
//! (`normal = [0, 1]`) these are the object's own axes. The **gripper's
//! frame**: origin at the finger centre, axes the object's at `q = 0`.

use crate::kinematics::{Pose, rotate};
use crate::planner::{Metric, PlanResult};
use crate::scenario::{Pusher, Scenario};
use crate::spatial::Vec2;
use crate::units::{range_refusal, show_number};

/// A pusher's frame in object coordinates: origin (m) and the angle (rad) of
/// its `x` axis from the object's `x` axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PusherFrame {
    /// The contact's middle, object coordinates (m).
    pub origin: Vec2,
    /// Angle of the frame's `x` axis, counter-clockwise from the object's (rad).
    pub angle: f64,
}

impl PusherFrame {
    /// The frame of `pusher` (see the module docs).
    pub fn of(pusher: &Pusher) -> Self {
        let origin = match pusher.shape {
            crate::PusherShape::Point(p) => p,
            crate::PusherShape::Line(a, b) => (a + b) * 0.5,
        };
        let n = pusher.normal;
        // z = n, so x is n turned by −90°.
        Self {
            origin,
            angle: n.y.atan2(n.x) - std::f64::consts::FRAC_PI_2,
        }
    }

    /// The gripper's pose in this frame when the object is at `q` in the
    /// grasp (`at`: the grasp point of the scenario): finger centre (m) and
    /// the angle of the gripper's `x` axis (rad).
    pub fn gripper_at(&self, q: &Pose, at: Vec2) -> GripperPose {
        let finger = q.finger_on_object(at);
        GripperPose {
            position: rotate(-self.angle, finger - self.origin),
            angle: -q.theta - self.angle,
        }
    }

    /// The object's pose in the grasp for a gripper pose in this frame: the
    /// inverse of [`gripper_at`](Self::gripper_at).
    pub fn object_at(&self, g: &GripperPose, at: Vec2) -> Pose {
        let theta = -(g.angle + self.angle);
        let finger = self.origin + rotate(self.angle, g.position);
        // finger = at − R(θ)ᵀ (X, Z)  ⇒  (X, Z) = R(θ) (at − finger).
        let xz = rotate(theta, at - finger);
        Pose::new(xz.x, xz.y, theta)
    }
}

/// A gripper pose in a pusher's frame, SI (m, rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct GripperPose {
    /// The finger centre (m).
    pub position: Vec2,
    /// The gripper's `x` axis, counter-clockwise from the frame's (rad).
    pub angle: f64,
}

/// One timed waypoint of an executable plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// Time from the start of the plan (s), as [`Timing`] sets it.
    pub t: f64,
    /// Index of the push (0-based) this waypoint belongs to.
    pub push: usize,
    /// Index of the pusher pushed against.
    pub pusher: usize,
    /// True for the first waypoint of a push after the first: before it the
    /// gripper moves, with the grasp unchanged, from the last pusher to this
    /// pose against the new one.
    pub switch: bool,
    /// The gripper in the pusher's frame.
    pub gripper: GripperPose,
    /// The object's pose in the grasp.
    pub object: Pose,
}

/// Most waypoints `mcone plan --trajectory` and Python's `trajectory` write:
/// a thousand seconds at 1 kHz.
pub const MAX_ROWS: f64 = 1e6;

/// How a plan's waypoints are timed (DESIGN §6.6): the rows' rate and how
/// long each plan edge lasts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Waypoints per second of plan time (Hz): rows at `t = k / rate_hz`,
    /// the robot controller's own rate.
    pub rate_hz: f64,
    /// The speed the plan is driven at, m/s in the planner's metric
    /// (`|(ΔX, ΔZ, Δθ·L)|` per second, DESIGN §4): each edge then lasts its
    /// length over this speed. `None`: every edge lasts 1 s.
    pub speed: Option<f64>,
}

impl Timing {
    /// `samples` waypoints per edge, every edge lasting 1 s (the plan
    /// document's `pushes[].gripper` is `per_edge(1)`).
    pub fn per_edge(samples: u32) -> Self {
        Self {
            rate_hz: f64::from(samples.max(1)),
            speed: None,
        }
    }

    /// How long the edge from `from` to `to` lasts (s).
    fn duration(&self, metric: &Metric, from: &Pose, to: &Pose) -> f64 {
        match self.speed {
            Some(v) => metric.distance(from, to) / v,
            None => 1.0,
        }
    }
}

/// Why `hz` is not an accepted rate (`mcone --rate`, Python's `rate_hz`):
/// a finite number in `(0, 10⁴]` Hz; `None` when it is.
pub fn rate_refusal(hz: f64) -> Option<String> {
    range_refusal(hz, 0.0, true, 1e4, "Hz")
}

/// Why `mm_per_s` is not an accepted speed (`--speed`, `speed`): a finite
/// number in `[10⁻³, 10⁴]` mm/s; `None` when it is.
pub fn speed_refusal(mm_per_s: f64) -> Option<String> {
    range_refusal(mm_per_s, 1e-3, false, 1e4, "mm/s")
}

/// Why the plan's waypoints at `timing` are too many to write (more than
/// [`MAX_ROWS`]); `None` when they are not. The caller names the rate.
pub fn rows_refusal(scenario: &Scenario, result: &PlanResult, timing: &Timing) -> Option<String> {
    let seconds = duration(scenario, result, timing);
    (seconds * timing.rate_hz > MAX_ROWS).then(|| {
        format!(
            "{} Hz over the plan's {} s is more than {} rows",
            show_number(timing.rate_hz),
            show_number(seconds),
            show_number(MAX_ROWS)
        )
    })
}

/// The plan's duration (s) under `timing`: the sum of its edges'.
pub fn duration(scenario: &Scenario, result: &PlanResult, timing: &Timing) -> f64 {
    let metric = Metric {
        length: scenario.object.characteristic_length(),
    };
    result
        .steps
        .windows(2)
        .filter(|w| w[1].push.is_some())
        .map(|w| timing.duration(&metric, &w[0].pose, &w[1].pose))
        .sum()
}

/// The plan's timed waypoints: one at every tick `t = k / rate_hz` of the
/// plan's time, plus each push's first and last pose (a switch-over takes
/// no time, so the last row of a push and the first of the next share their
/// `t`); the gripper in the active pusher's frame and the object's pose in
/// the grasp, by exact SE(2) integration of every edge's twist.
pub fn waypoints(scenario: &Scenario, result: &PlanResult, timing: &Timing) -> Vec<Waypoint> {
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    let metric = Metric {
        length: scenario.object.characteristic_length(),
    };
    let rate = timing.rate_hz;
    // A tick this close (s) to an edge's end is that end: edge times are
    // sums of quotients, and a tick must not appear twice for rounding.
    const SAME_TIME: f64 = 1e-9;
    let edges: Vec<_> = result
        .steps
        .windows(2)
        .filter_map(|w| w[1].push.map(|e| (w[0].pose, w[1].pose, e)))
        .collect();
    let mut out: Vec<Waypoint> = Vec::new();
    let mut push = 0;
    let mut t0 = 0.0;
    for (i, (from, to, edge)) in edges.iter().enumerate() {
        let frame = PusherFrame::of(&scenario.pushers[edge.pusher]);
        let prev = out.last().map(|p| p.pusher);
        let starts = prev != Some(edge.pusher);
        if starts && prev.is_some() {
            push += 1;
        }
        let d = timing.duration(&metric, from, to);
        let ends = edges.get(i + 1).is_none_or(|n| n.2.pusher != edge.pusher);
        let mut row = |t: f64, s: f64, switch: bool| {
            let q = from.integrate(edge.twist, s, at, com);
            out.push(Waypoint {
                t,
                push,
                pusher: edge.pusher,
                switch,
                gripper: frame.gripper_at(&q, at),
                object: q,
            });
        };
        if starts {
            row(t0, 0.0, push > 0);
        }
        let t1 = t0 + d;
        // Ticks strictly inside the edge; its ends are handled apart.
        let mut k = (t0 * rate).floor() + 1.0;
        while k / rate < t1 - SAME_TIME {
            let t = k / rate;
            if t > t0 + SAME_TIME {
                row(t, (t - t0) / d, false);
            }
            k += 1.0;
        }
        let on_tick = ((t1 * rate).round() / rate - t1).abs() <= SAME_TIME;
        if ends || on_tick {
            row(t1, 1.0, false);
        }
        t0 = t1;
    }
    out
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::planner::{PlannerConfig, plan};
    use crate::scenario::shipped;

    #[test]
    fn a_bottom_pushers_frame_is_the_objects_and_a_left_ones_is_turned() {
        let s = shipped("rect-validation.toml");
        let bottom = PusherFrame::of(s.pusher("bottom").unwrap());
        assert!(bottom.angle.abs() < 1e-12);
        assert!((bottom.origin - Vec2::new(0.0, -0.019)).norm() < 1e-12);
        let left = PusherFrame::of(s.pusher("left").unwrap());
        assert!((left.angle + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        // The finger at the centre, 40 mm from the left face along its
        // normal: z = 40 mm, x = 0, gripper turned +90° against the frame.
        let g = left.gripper_at(&Pose::default(), s.grasp.at);
        assert!((g.position - Vec2::new(0.0, 0.040)).norm() < 1e-12, "{g:?}");
        assert!((g.angle - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn gripper_and_object_poses_invert_each_other() {
        let s = shipped("t-shape-regrasp.toml");
        for p in &s.pushers {
            let f = PusherFrame::of(p);
            let q = Pose::new(0.012, -0.004, 0.3);
            let back = f.object_at(&f.gripper_at(&q, s.grasp.at), s.grasp.at);
            assert!((back.x - q.x).abs() < 1e-12 && (back.z - q.z).abs() < 1e-12);
            assert!((back.theta - q.theta).abs() < 1e-12);
        }
    }

    #[test]
    fn waypoints_follow_every_push_and_mark_the_switches() {
        let s = shipped("t-shape-regrasp.toml");
        let r = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| false).unwrap();
        let pushes = r.pushes();
        let w = waypoints(&s, &r, &Timing::per_edge(4));
        let edges = r.steps.len() - 1;
        assert_eq!(w.len(), 4 * edges + pushes.len());
        assert_eq!(w.iter().filter(|p| p.switch).count(), pushes.len() - 1);
        // Each push begins where it starts and the plan ends at its last pose.
        for (k, p) in pushes.iter().enumerate() {
            let first = w.iter().find(|x| x.push == k).unwrap();
            assert_eq!(first.object, p.from);
            assert_eq!(first.pusher, p.pusher);
        }
        let last = w.last().unwrap();
        let end = r.steps.last().unwrap().pose;
        assert!((last.object.x - end.x).abs() < 1e-9 && (last.object.theta - end.theta).abs() < 1e-9);
        assert!((last.t - edges as f64).abs() < 1e-12);
        // Within a push, time only grows.
        assert!(w.windows(2).all(|p| p[1].t >= p[0].t));
    }

    #[test]
    fn at_a_robots_rate_and_speed_every_tick_is_a_row_and_only_push_ends_are_off_the_ticks() {
        let s = shipped("t-shape-regrasp.toml");
        let r = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| false).unwrap();
        let timing = Timing {
            rate_hz: 125.0,
            speed: Some(0.005),
        };
        let w = waypoints(&s, &r, &timing);
        let total = duration(&s, &r, &timing);
        // 5 mm/s over the path's metric length.
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        let length: f64 = r
            .steps
            .windows(2)
            .map(|p| metric.distance(&p[0].pose, &p[1].pose))
            .sum();
        assert!((total - length / 0.005).abs() < 1e-9, "{total} s for {length} m");
        let ticks = (total * 125.0).floor() as usize + 1;
        let on_tick = |t: f64| ((t * 125.0).round() - t * 125.0).abs() < 1e-6;
        let hit: std::collections::BTreeSet<i64> = w
            .iter()
            .filter(|p| on_tick(p.t))
            .map(|p| (p.t * 125.0).round() as i64)
            .collect();
        assert_eq!(hit.len(), ticks, "a row at every tick");
        assert_eq!(hit.last().copied(), Some(ticks as i64 - 1));
        let pushes = r.pushes();
        // Off the ticks: at most each push's start and end.
        assert!(w.iter().filter(|p| !on_tick(p.t)).count() <= 2 * pushes.len());
        assert!(w.windows(2).all(|p| p[1].t > p[0].t || p[1].switch));
        let last = w.last().unwrap();
        assert!((last.t - total).abs() < 1e-12);
        let end = r.steps.last().unwrap().pose;
        assert!((last.object.x - end.x).abs() < 1e-9 && (last.object.theta - end.theta).abs() < 1e-9);
    }
}
