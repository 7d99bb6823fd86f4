//! One step of the planner: the push that carries a node toward a sample.
//!
//! `motionCone_push` (paper Sec. VI) uses the twist if it lies in a pusher's
//! cone — tested exactly (DESIGN §3.4), which is cheaper than a projection —
//! else the closest projection onto the pushers' polyhedral cones. The
//! polyhedral cone is neither an inner nor an outer bound, so a projected
//! push is checked with the exact stick test and, if it slips, repaired by
//! moving it toward a ray known to stick (the image of the pusher's central
//! wrench) until it sticks. The baseline instead samples
//! twists around the wanted one and keeps those that pass the exact test.

use super::tree::{Metric, Node};
use crate::curved::interior_rays;
use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::stick::{stick_margin, sticks};
use crate::wrench_set::WrenchSet;
use rand::Rng;

/// Stick margin (a cosine in wrench space) a planned push keeps everywhere
/// it is checked.
pub const FEASIBLE_MARGIN: f64 = 1e-4;

/// Cosine handicap a pusher switch must beat in `motionCone_push`.
const KEEP_BONUS: f64 = 0.3;

/// How the planner moves a node toward a sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Propagation {
    /// Motion-cone propagation (the paper's planner).
    MotionCone,
    /// Rejection check (the baseline): up to `samples` random twists around
    /// the wanted one, kept only if they pass the exact stick test.
    Rejection {
        /// Twists tried per step.
        samples: usize,
    },
}

/// Counts of what propagation did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct PushStats {
    /// Wanted twist already inside a cone (sticks by the exact test).
    pub inside: usize,
    /// Projected onto a cone and sticking as projected.
    pub projected: usize,
    /// Projected, slipped by the exact test, repaired toward a sticking ray.
    pub repaired: usize,
    /// Inside a polyhedral cone yet slipping by the exact test, repaired
    /// (the polyhedral cone is not an inner bound).
    pub repaired_inside: usize,
    /// No sticking push found (repair impossible or all samples rejected).
    pub dropped: usize,
    /// Samples refused by the transition test before propagation.
    pub refused_sample: usize,
    /// New configurations refused by the transition test.
    pub refused_uphill: usize,
    /// Pushes refused because they slip on the way or lose the grasp.
    pub refused_infeasible: usize,
}

/// A push found for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Push {
    /// Index of the pusher.
    pub pusher: usize,
    /// Body twist held for unit time (SI); passes the exact stick test.
    pub twist: Twist,
}

/// What the planner's steps share.
pub struct StepContext<'a> {
    /// The scenario.
    pub scenario: &'a Scenario,
    /// Grip force per finger (N).
    pub grip: f64,
    /// The configuration metric.
    pub metric: Metric,
    /// Unit step (m): how often long pushes are re-checked.
    pub step: f64,
}

impl StepContext<'_> {
    fn scale(&self) -> Vec3 {
        Vec3::new(1.0, 1.0, self.metric.length)
    }

    /// True when twist `v` held for unit time from `from` sticks for
    /// `pusher` all along and the finger patch stays on the object. The
    /// finger, and the cone with it, moves on the object during a push, so
    /// both are checked at the start, the end and every quarter step between,
    /// and sticking must hold with a small margin ([`FEASIBLE_MARGIN`]) so
    /// that it also holds between the checks.
    pub fn feasible(&self, from: &Pose, pusher: usize, v: Twist) -> bool {
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        let end = from.integrate(v, 1.0, at, com);
        let n = (4.0 * self.metric.distance(from, &end) / self.step)
            .ceil()
            .clamp(4.0, 256.0) as u32;
        let cone = &self.scenario.pushers[pusher].cone;
        (0..=n).all(|k| {
            let q = from.integrate(v, f64::from(k) / f64::from(n), at, com);
            self.scenario.grasp_maintained(&q)
                && stick_margin(&self.scenario.grasp_at(&q, self.grip), cone, v) >= FEASIBLE_MARGIN
        })
    }

    /// A pusher for which the straight push `from → to` (constant twist) is
    /// [`feasible`](Self::feasible), preferring `prefer`.
    pub fn edge(&self, from: &Pose, to: &Pose, prefer: Option<usize>) -> Option<(usize, Twist)> {
        let v = from.twist_to(to, self.scenario.grasp.at, self.scenario.object.com);
        let n = self.scenario.pushers.len();
        let mut order = prefer.into_iter().chain((0..n).filter(|&i| Some(i) != prefer));
        order.find(|&i| self.feasible(from, i, v)).map(|i| (i, v))
    }

    /// `motionCone_push`: the push from `node` toward twist `wanted`.
    pub fn cone_push(&self, node: &Node, wanted: Twist, stats: &mut PushStats) -> Option<Push> {
        let grasp = self.scenario.grasp_at(&node.pose, self.grip);
        let length = self.metric.length;
        // Inside a cone: the exact cone, i.e. the exact stick test, which
        // costs less than a projection (prefer the incoming pusher: no switch).
        let pushers = &self.scenario.pushers;
        let order = node
            .pusher
            .into_iter()
            .chain((0..pushers.len()).filter(|&i| Some(i) != node.pusher));
        for i in order {
            if sticks(&grasp, &pushers[i].cone, wanted) {
                stats.inside += 1;
                return Some(Push {
                    pusher: i,
                    twist: wanted,
                });
            }
        }
        // Else the closest projection onto the polyhedral cones.
        let mut best: Option<(f64, usize, Twist)> = None;
        for (i, cone) in node.cones.iter().enumerate() {
            let Some(cone) = cone else { continue };
            let Some(p) = cone.project(wanted, length) else {
                continue;
            };
            // Keeping the incoming pusher avoids a switch (cost 1 against
            // 0.1): it wins unless another pusher is clearly closer.
            let keep = |k: usize| if Some(k) == node.pusher { KEEP_BONUS } else { 0.0 };
            let better = match best {
                None => true,
                Some((c, j, _)) => p.cos_angle + keep(i) > c + keep(j) + 1e-12,
            };
            if better {
                best = Some((p.cos_angle, i, p.twist));
            }
        }
        let (cos, pusher, twist) = best?;
        let cone = &self.scenario.pushers[pusher].cone;
        if sticks(&grasp, cone, twist) {
            stats.projected += 1;
            return Some(Push { pusher, twist });
        }
        // Repair: bisect toward the ray of the pusher's central wrench, which
        // sticks by construction, for the first direction that sticks.
        let set = WrenchSet::new(&grasp)?;
        let scale = self.scale();
        let centre = interior_rays(&set, cone)?[0].component_mul(&scale).normalize();
        let size = twist.0.component_mul(&scale).norm();
        let start = twist.0.component_mul(&scale) / size;
        let at = |t: f64| Twist((start * (1.0 - t) + centre * t).component_div(&scale));
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..24 {
            let mid = 0.5 * (lo + hi);
            if sticks(&grasp, cone, at(mid)) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        // A little past the boundary, so the push still sticks a step later,
        // when the finger (and the cone with it) has moved.
        let dir = at(hi + 0.1 * (1.0 - hi)).0.component_mul(&scale);
        let Some(dir) = dir.try_normalize(1e-12) else {
            stats.dropped += 1;
            return None;
        };
        let repaired = Twist((dir * size).component_div(&scale));
        if !sticks(&grasp, cone, repaired) {
            stats.dropped += 1;
            return None;
        }
        if cos >= 1.0 {
            stats.repaired_inside += 1;
        } else {
            stats.repaired += 1;
        }
        Some(Push {
            pusher,
            twist: repaired,
        })
    }

    /// The baseline's rejection check: the wanted twist if it sticks for a
    /// pusher, else the closest of `samples` random twists around it that
    /// sticks.
    pub fn rejection_push<R: Rng>(
        &self,
        node: &Node,
        wanted: Twist,
        samples: usize,
        rng: &mut R,
        stats: &mut PushStats,
    ) -> Option<Push> {
        let grasp = self.scenario.grasp_at(&node.pose, self.grip);
        let pushers = &self.scenario.pushers;
        let scale = self.scale();
        let ws = wanted.0.component_mul(&scale);
        let size = ws.norm();
        let find = |v: Twist| (0..pushers.len()).find(|&i| sticks(&grasp, &pushers[i].cone, v));
        if let Some(pusher) = find(wanted) {
            stats.inside += 1;
            return Some(Push {
                pusher,
                twist: wanted,
            });
        }
        let mut best: Option<(f64, Push)> = None;
        for _ in 0..samples {
            let noise = Vec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            );
            let v = (ws + noise * size).normalize() * size;
            let twist = Twist(v.component_div(&scale));
            if let Some(pusher) = find(twist) {
                let c = v.dot(&ws);
                if best.is_none_or(|(b, _)| c > b) {
                    best = Some((c, Push { pusher, twist }));
                }
            }
        }
        match best {
            Some((_, p)) => {
                stats.projected += 1;
                Some(p)
            }
            None => {
                stats.dropped += 1;
                None
            }
        }
    }
}
