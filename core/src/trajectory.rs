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
use crate::planner::PlanResult;
use crate::scenario::{Pusher, Scenario};
use crate::spatial::Vec2;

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
    /// Time from the start of the plan (s); every plan edge lasts 1 s.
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

/// The plan's waypoints, `samples` per edge (at least 1) plus each push's
/// start: the gripper in the active pusher's frame, and the object's pose in
/// the grasp, by exact SE(2) integration of every edge's twist.
pub fn waypoints(scenario: &Scenario, result: &PlanResult, samples: u32) -> Vec<Waypoint> {
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    let samples = samples.max(1);
    let mut out: Vec<Waypoint> = Vec::new();
    let mut push = 0;
    let mut t = 0.0;
    for w in result.steps.windows(2) {
        let Some(edge) = w[1].push else { continue };
        let frame = PusherFrame::of(&scenario.pushers[edge.pusher]);
        let prev = out.last().map(|p| p.pusher);
        let new_push = prev != Some(edge.pusher);
        if new_push && prev.is_some() {
            push += 1;
        }
        for (k, q) in w[0].pose.path(edge.twist, samples, at, com).enumerate() {
            // The first point of an edge is the last of the one before,
            // except where a push starts.
            if k == 0 && !new_push {
                continue;
            }
            out.push(Waypoint {
                t: t + k as f64 / f64::from(samples),
                push,
                pusher: edge.pusher,
                switch: k == 0 && push > 0,
                gripper: frame.gripper_at(&q, at),
                object: q,
            });
        }
        t += 1.0;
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
        let w = waypoints(&s, &r, 4);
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
}
