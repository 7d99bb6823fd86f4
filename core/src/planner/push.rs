//! One step of the planner: the push that carries a node toward a sample.
//!
//! `motionCone_push` (paper Sec. VI) uses the twist if it lies in a pusher's
//! cone — tested exactly (DESIGN §3.4), which is cheaper than a projection —
//! else, per pusher, the closest projection onto its polyhedral cone,
//! *landed* on the exact cone: the polyhedral cone is neither an inner nor
//! an outer bound, so the projection is moved (by bisection with the 40 ns
//! exact test) first toward the pusher's central ray if it slips, then back
//! toward the wanted twist as far as it still sticks — with a margin, at the
//! start of the step and at its end, where the finger has moved. The pusher
//! whose landed twist is closest to the wanted one wins. The baseline
//! instead samples twists around the wanted one and keeps those that pass
//! the exact test.

use super::landing::Landing;
use super::tree::{Metric, Node};
use crate::kinematics::Pose;
use crate::motion_cone::MotionCone;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::stick::{stick_margin, sticks};
use rand::Rng;

/// Stick margin (a cosine in wrench space) a planned push keeps everywhere
/// it is checked.
pub const FEASIBLE_MARGIN: f64 = 1e-4;

/// Pushers `motionCone_push` ranks (scenarios have three; more are ignored
/// by the motion-cone propagation, which keeps it allocation-free).
const MAX_PUSHERS: usize = 8;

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

impl Propagation {
    /// The baseline every front end compares against: 32 twists per step
    /// (`mcone plan --baseline`, `mcone bench`, the viewer's checkbox).
    pub const BASELINE: Self = Self::Rejection { samples: 32 };
}

/// Counts of what propagation did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct PushStats {
    /// Wanted twist already inside a cone (sticks by the exact test).
    pub inside: usize,
    /// Motion cone: projected onto a polyhedral cone, the projection sticking
    /// by the exact test, then landed on the exact boundary toward the wanted
    /// twist. Baseline: a sampled twist kept.
    pub projected: usize,
    /// Motion cone: projected, the projection slipping by the exact test (the
    /// polyhedral cone is neither an inner nor an outer bound), so repaired
    /// toward the central ray before landing.
    pub repaired: usize,
    /// No sticking push found (no cone, or all samples rejected).
    pub dropped: usize,
    /// Samples refused by the transition test before propagation.
    pub refused_sample: usize,
    /// New configurations refused by the transition test.
    pub refused_uphill: usize,
    /// Pushes refused because they slip on the way.
    pub refused_slip: usize,
    /// Pushes refused because the finger patch leaves the object on the way.
    pub refused_grasp: usize,
}

/// Why a push is not feasible.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Infeasible {
    /// The pusher slips somewhere along the push.
    Slips,
    /// The finger patch leaves the object somewhere along the push.
    LosesGrasp,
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
    pub(super) fn scale(&self) -> Vec3 {
        Vec3::new(1.0, 1.0, self.metric.length)
    }

    /// True when twist `v` held for unit time from `from` sticks for
    /// `pusher` all along and the finger patch stays on the object. The
    /// finger, and the cone with it, moves on the object during a push, so
    /// both are checked at the start, the end and every quarter step between,
    /// and sticking must hold with a small margin ([`FEASIBLE_MARGIN`]) so
    /// that it also holds between the checks.
    pub fn feasible(&self, from: &Pose, pusher: usize, v: Twist) -> bool {
        self.feasibility(from, pusher, v).is_ok()
    }

    /// [`feasible`](Self::feasible), saying what fails first.
    pub fn feasibility(&self, from: &Pose, pusher: usize, v: Twist) -> Result<(), Infeasible> {
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        let end = from.integrate(v, 1.0, at, com);
        let n = (4.0 * self.metric.distance(from, &end) / self.step)
            .ceil()
            .clamp(4.0, 256.0) as u32;
        let cone = &self.scenario.pushers[pusher].cone;
        for k in 0..=n {
            let q = from.integrate(v, f64::from(k) / f64::from(n), at, com);
            if !self.scenario.grasp_maintained(&q) {
                return Err(Infeasible::LosesGrasp);
            }
            if stick_margin(&self.scenario.grasp_at(&q, self.grip), cone, v) < FEASIBLE_MARGIN {
                return Err(Infeasible::Slips);
            }
        }
        Ok(())
    }

    /// A pusher for which the straight push `from → to` (constant twist) is
    /// [`feasible`](Self::feasible), preferring `prefer`.
    pub fn edge(&self, from: &Pose, to: &Pose, prefer: Option<usize>) -> Option<(usize, Twist)> {
        let v = from.twist_to(to, self.scenario.grasp.at, self.scenario.object.com);
        let n = self.scenario.pushers.len();
        let mut order = prefer.into_iter().chain((0..n).filter(|&i| Some(i) != prefer));
        order.find(|&i| self.feasible(from, i, v)).map(|i| (i, v))
    }

    /// The push from `node` toward twist `wanted` by `propagation`.
    pub fn propagate<R: Rng>(
        &self,
        propagation: Propagation,
        node: &Node,
        wanted: Twist,
        rng: &mut R,
        stats: &mut PushStats,
    ) -> Option<Push> {
        match propagation {
            Propagation::MotionCone => self.cone_push(node, wanted, stats),
            Propagation::Rejection { samples } => self.rejection_push(node, wanted, samples, rng, stats),
        }
    }

    /// The polyhedral cones of every pusher at `node` (`None` where the
    /// grasp cannot hold), computed on first use and kept with the node
    /// (Algorithm 1's `generate_motionCones`, done lazily: a node whose
    /// wanted twists all stick by the exact test never needs them).
    pub fn cones<'n>(&self, node: &'n Node) -> &'n [Option<MotionCone>] {
        node.cones.get_or_init(|| {
            let g = self.scenario.grasp_at(&node.pose, self.grip);
            self.scenario
                .pushers
                .iter()
                .map(|p| MotionCone::for_grasp(&g, &p.cone).ok())
                .collect()
        })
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
        // Else, per pusher, the closest projection onto its polyhedral cone,
        // landed on the exact cone (`land`), and the pusher whose landed
        // twist is closest to the wanted one.
        let scale = self.scale();
        let ws = wanted.0.component_mul(&scale);
        let size = ws.norm();
        if !(size > 0.0 && size.is_finite()) {
            return None;
        }
        let w_hat = ws / size;
        // Keeping the incoming pusher avoids a switch (cost 1 against 0.1):
        // it wins unless another pusher is clearly closer.
        let keep = |k: usize| if Some(k) == node.pusher { KEEP_BONUS } else { 0.0 };
        // The polyhedral projections rank the pushers (cheap, cones cached
        // per node); landing costs ~20 exact tests, so only pushers whose
        // polyhedral score could still beat the best landed one are landed.
        let mut ranked = [(f64::NEG_INFINITY, 0usize, Twist::default()); MAX_PUSHERS];
        let mut n = 0;
        for (i, cone) in self.cones(node).iter().enumerate().take(MAX_PUSHERS) {
            if let Some(p) = cone.as_ref().and_then(|c| c.project(wanted, length)) {
                ranked[n] = (p.cos_angle + keep(i), i, p.twist);
                n += 1;
            }
        }
        let ranked = &mut ranked[..n];
        ranked.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut best: Option<(f64, usize, Vec3, Landing)> = None;
        for &(score, i, p) in ranked.iter() {
            if best.is_some_and(|(c, _, _, _)| score <= c + 1e-12) {
                break;
            }
            let Some((dir, how)) = self.land(&node.pose, &grasp, i, p, w_hat, size) else {
                continue;
            };
            let landed = dir.dot(&w_hat) + keep(i);
            if best.is_none_or(|(c, _, _, _)| landed > c + 1e-12) {
                best = Some((landed, i, dir, how));
            }
        }
        let Some((_, pusher, dir, how)) = best else {
            stats.dropped += 1;
            return None;
        };
        match how {
            Landing::Projected => stats.projected += 1,
            Landing::Repaired => stats.repaired += 1,
        }
        Some(Push {
            pusher,
            twist: Twist((dir * size).component_div(&scale)),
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
