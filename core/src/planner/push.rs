//! One step of the planner: the push that carries a node toward a sample.
//!
//! `motionCone_push` (paper Sec. VI) uses the twist if it lies in a pusher's
//! cone — tested exactly (DESIGN §3.4): `w_push(v)` is computed once and
//! tested against every pusher's `W_p` — else, per pusher, the twist on its
//! exact cone whose pusher wrench is the closest direction of `W_p` to
//! `w_push(v)` (`boundary.rs`: one `WrenchSet::ray`, exact by construction),
//! pulled slightly inside for a margin and further if the end of the step
//! would slip. The pusher whose twist is closest to the wanted one wins. The
//! baseline instead samples twists around the wanted one and keeps those
//! that pass the exact test.

use super::boundary::{PULLS, sphere_map};
use super::feasibility::FeasibilityMemo;
use super::support::{Required, Support, Wrenches};
use super::tree::{Metric, Node};
use crate::cone_hull::Mat3;
use crate::friction_cone::FrictionCone;
use crate::motion_cone::MotionCone;
use crate::robust::{RobustScenario, Uncertainty};
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::stick::STICK_TOL;
use crate::wrench_set::WrenchSet;
use rand::Rng;

/// Pushers `motionCone_push` ranks (scenarios have three; more are ignored
/// by the motion-cone propagation, which keeps it allocation-free).
const MAX_PUSHERS: usize = 8;

/// Extra pulls the greedy finish tries, closer to the boundary than the
/// unit step's first.
const FINISH_PULLS: [f64; 1] = [0.03];

/// Cosine handicap a pusher switch must beat in `motionCone_push`.
const KEEP_BONUS: f64 = 0.3;

/// The pushers' projections of one wanted twist, best first
/// ([`StepContext::projections`]).
struct Projections {
    /// The wrench sets of the node's grasps ([`Support::grasps`]: the
    /// nominal one, or the weak and the strong corner), for further pulls.
    sets: [Option<WrenchSet>; 2],
    /// The metric's axis scale and the wanted twist's size in it: a
    /// direction back to a twist.
    scale: Vec3,
    size: f64,
    /// `(pusher, closest wrench direction, twist direction, grasp)`: the
    /// grasp (an index into `sets`) whose exact cone was projected on.
    best: [(usize, Vec3, Vec3, usize); MAX_PUSHERS],
    n: usize,
}

/// True when pusher `i` is in the mask `allowed` (`StepContext::may_push`).
fn may(allowed: u32, i: usize) -> bool {
    i < 32 && allowed & (1 << i) != 0
}

/// Pusher indices `0..n`, the one that pushed into `node` first (keeping it
/// costs no switch).
fn incoming_first(node: &Node, n: usize) -> impl Iterator<Item = usize> + '_ {
    node.pusher
        .into_iter()
        .chain((0..n).filter(move |&i| Some(i) != node.pusher))
}

impl Projections {
    fn best_first(&self) -> &[(usize, Vec3, Vec3, usize)] {
        &self.best[..self.n]
    }

    /// The wrench set of grasp `corner`.
    fn set(&self, corner: usize) -> Option<&WrenchSet> {
        self.sets[corner].as_ref()
    }

    /// The twist of a scaled direction, as long as the wanted one.
    fn twist(&self, dir: Vec3) -> Twist {
        Twist((dir * self.size).component_div(&self.scale))
    }
}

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
    /// Motion cone: the push held is one of the chosen pusher's twists on
    /// its exact cone (pulled toward the axis of `W_p`). Baseline: a sampled
    /// twist kept.
    pub projected: usize,
    /// [`StepContext::cone_push`] (the unit-step `motionCone_push`; the
    /// search holds its pushes instead, `connect::hold_best`): the closest
    /// twist would slip at the end of the step (the cone moves with the
    /// finger), so it was repaired further toward the axis of the pusher's
    /// wrench cone.
    pub repaired: usize,
    /// No sticking push found (no cone, or all samples rejected).
    pub dropped: usize,
    /// Samples refused by the transition test before propagation.
    pub refused_sample: usize,
    /// New configurations refused by the transition test.
    pub refused_uphill: usize,
    /// Pushes refused because they slip at once (before the first point
    /// the walk checks).
    pub refused_slip: usize,
    /// Pushes refused because the finger patch would leave the object at
    /// once.
    pub refused_grasp: usize,
    /// Pushes refused because they would end within the feasibility grid's
    /// spacing (a quarter step) of a node — their start included, when they
    /// do not get that much closer to the sample: at the planner's
    /// resolution they are that node.
    pub refused_duplicate: usize,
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
    /// [`feasible_pushers`](Self::feasible_pushers) answers so far.
    pub(super) memo: &'a FeasibilityMemo,
    /// The box when planning robustly: every stick test goes through
    /// `support.rs`, which asks it when set.
    pub(super) robust: Option<RobustScenario<'a>>,
    /// Each pusher's cone at its lowest friction in the box (those of
    /// `robust`); empty when nominal.
    pub(super) low_cones: &'a [FrictionCone],
    /// Ask every push to be certain (DESIGN §3.8): `support.rs`.
    pub(super) certain: bool,
    /// The box over which the fingers must hold the object at a switch of
    /// pushers when it is not `robust`'s (`switch.rs`).
    pub(super) hold: Option<RobustScenario<'a>>,
    /// Switch pushers anywhere (`switch.rs`, `SwitchAt::Anywhere`).
    pub(super) switch_anywhere: bool,
}

impl<'a> StepContext<'a> {
    /// A context for the planning run that owns `memo`.
    pub fn new(
        scenario: &'a Scenario,
        grip: f64,
        metric: Metric,
        step: f64,
        memo: &'a FeasibilityMemo,
    ) -> Self {
        Self {
            scenario,
            grip,
            metric,
            step,
            memo,
            robust: None,
            low_cones: &[],
            certain: false,
            hold: None,
            switch_anywhere: false,
        }
    }

    /// This context letting a plan switch pushers at any pose
    /// (`SwitchAt::Anywhere`) when `anywhere`.
    pub fn with_switch_anywhere(self, anywhere: bool) -> Self {
        Self {
            switch_anywhere: anywhere,
            ..self
        }
    }

    /// This context asking the fingers to hold the object over the box
    /// `hold` at every switch of pushers (`switch.rs`), given its
    /// lowest-friction cones, whatever the stick tests ask: the closed
    /// loop's nominal replans at the estimate, which switch only where the
    /// fingers hold over its credible box (DESIGN §4.1). `None`: over
    /// `robust`'s box when robust, else at the nominal grasp.
    pub fn with_hold(self, hold: Option<(Uncertainty, &'a [FrictionCone])>) -> Self {
        Self {
            hold: hold.map(|(u, cones)| RobustScenario::with_cones(self.scenario, u, cones)),
            ..self
        }
    }

    /// This context asking every push to be certain (DESIGN §3.8): sticking
    /// must be its only consistent outcome wherever a stick test is made.
    pub fn with_certain(self, certain: bool) -> Self {
        Self { certain, ..self }
    }

    /// This context planning robustly for the box `uncertainty` (DESIGN
    /// §3.7), given its lowest-friction cones
    /// ([`lowest_friction_cones`](crate::robust::lowest_friction_cones) of
    /// the same scenario and box): every stick test the steps make is the
    /// two-corner test. `None`: nominal.
    pub fn with_robust(self, robust: Option<(Uncertainty, &'a [FrictionCone])>) -> Self {
        match robust {
            None => Self {
                robust: None,
                low_cones: &[],
                ..self
            },
            Some((u, cones)) => Self {
                robust: Some(RobustScenario::with_cones(self.scenario, u, cones)),
                low_cones: cones,
                ..self
            },
        }
    }
}

impl StepContext<'_> {
    pub(super) fn scale(&self) -> Vec3 {
        Vec3::new(1.0, 1.0, self.metric.length)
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
                .map(|p| MotionCone::for_grasp(&g, &p.friction_cone).ok())
                .collect()
        })
    }

    /// `motionCone_push`: the push from `node` toward twist `wanted`.
    pub fn cone_push(&self, node: &Node, wanted: Twist, stats: &mut PushStats) -> Option<Push> {
        let support = self.support_at(&node.pose);
        let pushers = &self.scenario.pushers;
        // The wrench the pusher must supply; the same for every pusher.
        let Some(w) = self.required(&support, wanted) else {
            stats.dropped += 1;
            return None;
        };
        // Inside a cone: the exact stick test (prefer the incoming pusher: no
        // switch; and no switch where the fingers cannot hold, `switch.rs`).
        let allowed = self.may_push(&node.pose, node.pusher);
        for i in incoming_first(node, pushers.len()).filter(|&i| may(allowed, i)) {
            if self.margin(&w, i) >= -STICK_TOL {
                stats.inside += 1;
                return Some(Push {
                    pusher: i,
                    twist: wanted,
                });
            }
        }
        // Else, per pusher, the twist on its exact cone whose pusher wrench is
        // closest to `w` (`boundary.rs`), and the pusher whose twist is
        // closest to the wanted one.
        let Some(pr) = self.projections(&support, node, &w, wanted, allowed) else {
            stats.dropped += 1;
            return None;
        };
        for &(i, e, dir, corner) in pr.best_first() {
            // The end of the step may slip where the start does not: pull
            // further in (a repair) before giving the pusher up.
            for (k, &pull) in PULLS.iter().enumerate() {
                let dir = if k == 0 {
                    dir
                } else {
                    match pr
                        .set(corner)
                        .and_then(|set| self.pulled_direction(set, self.cone(i), &e, pull))
                    {
                        Some(d) => d,
                        None => break,
                    }
                };
                let v = pr.twist(dir);
                if self.sticks_at_end(&node.pose, i, v) {
                    if k == 0 {
                        stats.projected += 1;
                    } else {
                        stats.repaired += 1;
                    }
                    return Some(Push { pusher: i, twist: v });
                }
            }
        }
        stats.dropped += 1;
        None
    }

    /// The projections of `motionCone_push`: for each pusher (the first
    /// [`MAX_PUSHERS`]) that `w = w_push(wanted)` does not already stick for,
    /// the closest wrench direction of its `W_p` to `w` and the twist
    /// direction it gives, pulled [`PULLS`]`[0]` inside; ranked by closeness
    /// to `wanted`, the incoming pusher favoured. `None` for a zero twist or
    /// a grasp that cannot hold. Only the pushers of `allowed` (a mask,
    /// [`may_push`](Self::may_push)) are ranked.
    ///
    /// Robust: the robust cone is the intersection of the two corners'
    /// exact cones (DESIGN §3.7), so its boundary near `wanted` is the
    /// boundary of the corner that rejects `wanted` more (the smaller
    /// margin): that corner's exact cone against the lowest-friction `W_p`
    /// is projected on. The other corner is then checked like the end of
    /// the step (`sticks_at_end`, the walks), and a pull further in repairs
    /// it.
    fn projections(
        &self,
        support: &Support,
        node: &Node,
        w: &Required,
        wanted: Twist,
        allowed: u32,
    ) -> Option<Projections> {
        let scale = self.scale();
        let ws = wanted.0.component_mul(&scale);
        let size = ws.norm();
        let (first, second) = support.grasps();
        let (Some(set), true) = (WrenchSet::new(first), size > 0.0 && size.is_finite()) else {
            return None;
        };
        let sets = [Some(set), second.and_then(WrenchSet::new)];
        let w_hat = ws / size;
        let maps: [Option<Mat3>; 2] = [Some(sphere_map(first)), second.map(sphere_map)];
        // Keeping the incoming pusher avoids a switch (cost 1 against 0.1):
        // it wins unless another pusher is clearly closer.
        let keep = |k: usize| if Some(k) == node.pusher { KEEP_BONUS } else { 0.0 };
        let mut ranked = [(f64::NEG_INFINITY, (0usize, Vec3::zeros(), Vec3::zeros(), 0usize)); MAX_PUSHERS];
        let mut n = 0;
        for i in 0..self.scenario.pushers.len().min(MAX_PUSHERS) {
            let cone = self.cone(i);
            // The grasp whose cone `wanted` is furthest outside of.
            let corner = match &w.wrenches {
                Wrenches::Nominal(_) => 0,
                Wrenches::Robust([a, b]) => usize::from(cone.margin(*b) < cone.margin(*a)),
            };
            if !may(allowed, i) || self.margin(w, i) >= -STICK_TOL {
                continue;
            }
            let (Some(set), Some(map)) = (&sets[corner], &maps[corner]) else {
                continue;
            };
            let Some(e) = Self::closest_wrench(cone, &w.corner(corner).0, map) else {
                continue;
            };
            if let Some(dir) = self.pulled_direction(set, cone, &e, PULLS[0]) {
                ranked[n] = (dir.dot(&w_hat) + keep(i), (i, e, dir, corner));
                n += 1;
            }
        }
        ranked[..n].sort_by(|a, b| b.0.total_cmp(&a.0));
        Some(Projections {
            sets,
            scale,
            size,
            best: ranked.map(|r| r.1),
            n,
        })
    }

    /// The twists `motionCone_push` offers toward `wanted` from `node` for a
    /// push that is not a unit step (the greedy finish): the wanted twist for
    /// each pusher it sticks for; only when it sticks for none, for the
    /// pusher whose projection is closest (the same ranking as
    /// [`cone_push`](Self::cone_push)), its twist on the exact cone at each
    /// pull of [`PULLS`]. A wanted twist inside a cone is what
    /// `motionCone_push` returns (DESIGN §4), and the projections' extra walks
    /// made the finish slower, not better (over 100 seeds the Z bracket went
    /// from 1.16× the baseline's median to 1.04×, the U channel from 1.00× to
    /// 0.89×: docs/BENCHMARKS.md). None is checked beyond the start; the
    /// caller walks each ([`reach`](Self::reach)).
    pub(super) fn cone_candidates(&self, node: &Node, wanted: Twist, out: &mut Vec<Push>) {
        out.clear();
        let support = self.support_at(&node.pose);
        let pushers = &self.scenario.pushers;
        let Some(w) = self.required(&support, wanted) else {
            return;
        };
        let allowed = self.may_push(&node.pose, node.pusher);
        for i in incoming_first(node, pushers.len()).filter(|&i| may(allowed, i)) {
            if self.margin(&w, i) >= -STICK_TOL {
                out.push(Push {
                    pusher: i,
                    twist: wanted,
                });
            }
        }
        if !out.is_empty() {
            return;
        }
        let Some(pr) = self.projections(&support, node, &w, wanted, allowed) else {
            return;
        };
        // The paper's rule picks the pusher whose projection is closest; only
        // its twists are candidates (the others' never won a finish on the
        // paper's examples, and each costs a walk).
        if let Some(&(i, e, dir, corner)) = pr.best_first().first() {
            out.push(Push {
                pusher: i,
                twist: pr.twist(dir),
            });
            let Some(set) = pr.set(corner) else { return };
            for &pull in FINISH_PULLS.iter().chain(&PULLS[1..]) {
                if let Some(dir) = self.pulled_direction(set, self.cone(i), &e, pull) {
                    out.push(Push {
                        pusher: i,
                        twist: pr.twist(dir),
                    });
                }
            }
        }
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
        let support = self.support_at(&node.pose);
        let pushers = &self.scenario.pushers;
        let scale = self.scale();
        let ws = wanted.0.component_mul(&scale);
        let size = ws.norm();
        let allowed = self.may_push(&node.pose, node.pusher);
        // `w_push(v)` does not depend on the pusher: once per twist, then a
        // margin per pusher (the verdicts of a stick test per pusher).
        let find = |v: Twist| {
            let w = self.required(&support, v)?;
            (0..pushers.len()).find(|&i| may(allowed, i) && self.margin(&w, i) >= -STICK_TOL)
        };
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
