//! Goals that are feasible by construction, for routing tasks: the finger is
//! walked through waypoints on the object by a chain of pushes, each checked
//! by the exact stick test and with the finger patch on the object, and the
//! pose where the chain ends is the goal. The chain is the witness that a
//! plan exists; `core/examples/route_goal.rs` prints it and the goal line of
//! a scenario file, and the tests regenerate it to check a shipped goal.
//!
//! Each leg aims the finger straight at its waypoint, keeping θ where it can:
//! the candidate pushes end with the finger on the waypoint at angles ever
//! further from the route's start angle (0, ±0.5°, … ±20°), and the first
//! that passes the checks is taken. When none passes for the whole leg, the
//! leg is split (half, quarter, … of the remaining way) and walked push by
//! push with the same pusher, as a closed-loop controller would.

use super::PlanStep;
use super::push::Push;
use crate::kinematics::{Pose, rotate};
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec2};
use crate::stick::stick_margin;

/// Exact-test margin each push of a route keeps at every checked point: the
/// planner's own ([`FEASIBLE_MARGIN`](super::FEASIBLE_MARGIN)).
const MARGIN: f64 = super::FEASIBLE_MARGIN;

/// Points each push is checked at, at least: ten intervals (eleven points,
/// both ends included), and finer for long pushes ([`CHECK_SPACING`]).
const CHECK_POINTS: u32 = 10;

/// Largest finger travel (m) between two checked points of a push: 0.5 mm,
/// the planner's quarter step, so a long push cannot skip over a notch.
const CHECK_SPACING: f64 = 0.5e-3;

/// How close (m) the finger must come to a waypoint.
const ARRIVE: f64 = 0.1e-3;

/// Sub-pushes a leg may take before the route gives up.
const MAX_PUSHES_PER_LEG: usize = 64;

/// One waypoint of a route: push with `pusher` until the finger centre is at
/// `finger` (object coordinates, m).
#[derive(Debug, Clone, PartialEq)]
pub struct Waypoint {
    /// Name of the pusher of this leg.
    pub pusher: String,
    /// Where the finger centre ends on the object (m).
    pub finger: Vec2,
}

/// One push of a route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoutePush {
    /// Pusher index.
    pub pusher: usize,
    /// Configuration where it starts.
    pub from: Pose,
    /// Constant body twist held for unit time (SI).
    pub twist: Twist,
    /// Configuration where it ends.
    pub to: Pose,
}

/// A route: its pushes in order and the pose they end at, the goal.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// The pushes, in order.
    pub pushes: Vec<RoutePush>,
    /// Where the last push ends.
    pub goal: Pose,
}

impl Route {
    /// The route as plan steps (the start, then one step per push), the
    /// form [`PlanResult::steps`](super::PlanResult::steps) takes.
    pub fn steps(&self, start: Pose) -> Vec<PlanStep> {
        std::iter::once(PlanStep {
            pose: start,
            push: None,
        })
        .chain(self.pushes.iter().map(|p| PlanStep {
            pose: p.to,
            push: Some(Push {
                pusher: p.pusher,
                twist: p.twist,
            }),
        }))
        .collect()
    }
}

/// Why a route could not be walked.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RouteError {
    /// A waypoint names a pusher the scenario does not have.
    #[error("waypoint {leg}: no pusher called {name:?}")]
    UnknownPusher {
        /// Waypoint index.
        leg: usize,
        /// The name given.
        name: String,
    },
    /// No checked push moves the finger further toward a waypoint.
    #[error("waypoint {leg}: no push by {pusher:?} gets the finger from [{x:.2}, {z:.2}] mm any closer")]
    Stuck {
        /// Waypoint index.
        leg: usize,
        /// Pusher name.
        pusher: String,
        /// Finger position where it stuck (mm).
        x: f64,
        /// Finger position where it stuck (mm).
        z: f64,
    },
}

/// The configuration at angle `theta` whose finger centre is at `finger`:
/// `p_f = at − R(θ)ᵀ (X, Z)` solved for `(X, Z)`.
pub fn pose_with_finger_at(at: Vec2, finger: Vec2, theta: f64) -> Pose {
    let xz = rotate(theta, at - finger);
    Pose::new(xz.x, xz.y, theta)
}

/// True when twist `v` held for unit time from `from` sticks for `pusher` by
/// the exact test (with the planner's margin) and keeps the finger patch on
/// the object at every checked point: at least ten intervals (eleven points,
/// both ends included), and no more than 0.5 mm of finger travel apart.
pub fn push_holds(s: &Scenario, grip: f64, from: &Pose, pusher: usize, v: Twist) -> bool {
    let (at, com) = (s.grasp.at, s.object.com);
    let end = from.integrate(v, 1.0, at, com);
    // The finger's travel is at most its chord plus the arc of the turn.
    let travel = (end.finger_on_object(at) - from.finger_on_object(at)).norm()
        + v.angular().abs() * (from.finger_on_object(at) - com).norm().max(1e-3) * 2.0;
    let n = ((travel / CHECK_SPACING).ceil() as u32).clamp(CHECK_POINTS, 10_000);
    let cone = &s.pushers[pusher].friction_cone;
    (0..=n).all(|k| {
        let q = from.integrate(v, f64::from(k) / f64::from(n), at, com);
        s.grasp_maintained(&q) && stick_margin(&s.grasp_at(&q, grip), cone, v) >= MARGIN
    })
}

/// Angle offsets (rad) tried for a leg's end, nearest the route's start
/// angle first: 0, ±0.5°, ±1°, … ±20°.
fn angle_offsets() -> impl Iterator<Item = f64> {
    std::iter::once(0.0).chain((1..=40).flat_map(|k| {
        let a = (0.5 * f64::from(k)).to_radians();
        [a, -a]
    }))
}

/// Walk the finger from the scenario's start pose through `waypoints` with
/// grip `grip` (N per finger). See the module docs.
pub fn route(s: &Scenario, grip: f64, waypoints: &[Waypoint]) -> Result<Route, RouteError> {
    let at = s.grasp.at;
    let start = s.task.start;
    let mut q = start;
    let mut pushes = Vec::new();
    for (leg, wp) in waypoints.iter().enumerate() {
        let pusher = s
            .pushers
            .iter()
            .position(|p| p.name == wp.pusher)
            .ok_or_else(|| RouteError::UnknownPusher {
                leg,
                name: wp.pusher.clone(),
            })?;
        let stuck = |q: &Pose| {
            let f = q.finger_on_object(at) * 1e3;
            RouteError::Stuck {
                leg,
                pusher: wp.pusher.clone(),
                x: f.x,
                z: f.y,
            }
        };
        for _ in 0..MAX_PUSHES_PER_LEG {
            let finger = q.finger_on_object(at);
            if (wp.finger - finger).norm() <= ARRIVE {
                break;
            }
            let next =
                leg_push(s, grip, &q, start.theta, pusher, finger, wp.finger).ok_or_else(|| stuck(&q))?;
            pushes.push(next);
            q = next.to;
        }
        if (wp.finger - q.finger_on_object(at)).norm() > ARRIVE {
            return Err(stuck(&q));
        }
    }
    Ok(Route { pushes, goal: q })
}

/// The longest checked push by `pusher` from `q` that moves the finger from
/// `finger` toward `target` (the whole way, else half, a quarter, … down to
/// 1/64), ending at the angle nearest `theta0` among [`angle_offsets`].
fn leg_push(
    s: &Scenario,
    grip: f64,
    q: &Pose,
    theta0: f64,
    pusher: usize,
    finger: Vec2,
    target: Vec2,
) -> Option<RoutePush> {
    let (at, com) = (s.grasp.at, s.object.com);
    for halvings in 0..7 {
        let aim = finger + (target - finger) / f64::from(1u32 << halvings);
        for d in angle_offsets() {
            let end = pose_with_finger_at(at, aim, theta0 + d);
            let twist = q.twist_to(&end, at, com);
            if push_holds(s, grip, q, pusher, twist) {
                return Some(RoutePush {
                    pusher,
                    from: *q,
                    twist,
                    to: q.integrate(twist, 1.0, at, com),
                });
            }
        }
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::scenario::shipped;

    /// On the T, the finger goes along the bar with `left` and down the stem
    /// with `bottom` (the paper's plan), and the route's end is the shipped
    /// goal to within its tolerance: the shipped goal is feasible.
    #[test]
    fn the_t_route_reaches_the_shipped_goal() {
        let s = shipped("t-shape-regrasp.toml");
        let wp = |pusher: &str, x: f64, z: f64| Waypoint {
            pusher: pusher.into(),
            finger: Vec2::new(x, z) * 1e-3,
        };
        let goal_finger = s.task.goal.finger_on_object(s.grasp.at);
        let r = route(
            &s,
            s.grasp.force,
            &[
                wp("left", goal_finger.x * 1e3, 15.0),
                wp("bottom", goal_finger.x * 1e3, goal_finger.y * 1e3),
            ],
        )
        .unwrap();
        let (g, t) = (s.task.goal, s.task.tolerance);
        assert!(
            (r.goal.x - g.x).abs() <= t.x && (r.goal.z - g.z).abs() <= t.z,
            "{:?}",
            r.goal
        );
        for p in &r.pushes {
            assert!(push_holds(&s, s.grasp.force, &p.from, p.pusher, p.twist));
        }
        // A route across the notch is refused: the patch would leave the T.
        let across = route(
            &s,
            s.grasp.force,
            &[wp("left", goal_finger.x * 1e3, goal_finger.y * 1e3)],
        );
        assert!(
            matches!(across, Err(RouteError::Stuck { leg: 0, .. })),
            "{across:?}"
        );
    }

    #[test]
    fn a_pose_with_the_finger_at_a_point_puts_it_there() {
        let at = Vec2::new(0.027, 0.015);
        let f = Vec2::new(-0.01, 0.002);
        let q = pose_with_finger_at(at, f, 0.3);
        assert!((q.finger_on_object(at) - f).norm() < 1e-12);
    }
}
