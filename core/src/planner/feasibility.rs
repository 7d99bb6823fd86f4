//! Whether a push is feasible: it sticks by the exact test (with a margin;
//! for every member of the box when planning robustly, `support.rs`)
//! and keeps the finger patch on the object all along, checked on a grid a
//! quarter step apart as the finger, and the cone with it, moves on the
//! object. One pass over the finger's path decides every pusher; verdicts
//! are memoised for the run.

use super::push::StepContext;
use super::tree::closer;
use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec2};
use std::cell::RefCell;
use std::collections::HashMap;

/// Stick margin (a cosine in wrench space) a planned push keeps everywhere
/// it is checked.
pub const FEASIBLE_MARGIN: f64 = 1e-4;

/// Why a push is not feasible.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Infeasible {
    /// The pusher slips somewhere along the push.
    Slips,
    /// The finger patch leaves the object somewhere along the push.
    LosesGrasp,
}

/// Feasibility verdicts of one planning run, kept by exact bits of
/// `(from, v)`: the greedy finish asks for the straight push from a node to
/// the goal, and the shortcut asks again for the same pairs of poses (and so
/// for the same twist, bit for bit). Owned by the run, lent to each
/// [`StepContext`], so it lives as long as a resumable search.
#[derive(Debug, Clone, Default)]
pub struct FeasibilityMemo(RefCell<HashMap<[u64; 6], u32>>);

/// The memo's key: the exact bits of `(from, v)`.
fn memo_key(from: &Pose, v: Twist) -> [u64; 6] {
    [from.x, from.z, from.theta, v.0.x, v.0.y, v.0.z].map(f64::to_bits)
}

/// The patch check along one walk: a finger centre closer to the last one
/// tested than that test's room (`Scenario::patch_room`) is on the object
/// without testing it again. Written by hand because it is the walks' hot
/// spot: testing the patch at every grid point was about 40 % of planning
/// time (docs/BENCHMARKS.md), and most points of a push are well inside.
struct PatchWatch<'s> {
    scenario: &'s Scenario,
    /// The last centre tested, and its room.
    tested: Option<(Vec2, f64)>,
}

impl<'s> PatchWatch<'s> {
    fn new(scenario: &'s Scenario) -> Self {
        Self {
            scenario,
            tested: None,
        }
    }

    /// `Scenario::patch_on_object(finger)`, tested only when needed.
    fn on(&mut self, finger: Vec2) -> bool {
        if let Some((c, room)) = self.tested
            && (finger - c).norm() < room
        {
            return true;
        }
        match self.scenario.patch_room(finger) {
            Some(room) => {
                self.tested = Some((finger, room));
                true
            }
            None => false,
        }
    }
}

impl StepContext<'_> {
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
        let n = self.grid(from, v);
        // Only the finger's place on the object matters here (for the patch
        // and for the cone), and along a constant twist it follows a cheap
        // affine recursion (`Pose::finger_path`).
        let mut patch = PatchWatch::new(self.scenario);
        for finger in from.finger_path(v, n, at, com) {
            if !patch.on(finger) {
                return Err(Infeasible::LosesGrasp);
            }
            let margin = self
                .required_at_finger(finger, v)
                .map_or(-1.0, |w| self.margin(&w, pusher));
            if margin < FEASIBLE_MARGIN {
                return Err(Infeasible::Slips);
            }
        }
        Ok(())
    }

    /// The pushers (a bit mask, bit `i` for pusher `i`; at most 32 pushers
    /// are considered) for which twist `v` from `from` is
    /// [`feasible`](Self::feasible). The finger's path, the patch check and
    /// the required wrench `w_push(v)` do not depend on the pusher, so one
    /// pass over the path decides every pusher: a margin per pusher and
    /// sample.
    pub fn feasible_pushers(&self, from: &Pose, v: Twist) -> u32 {
        let key = memo_key(from, v);
        if let Some(&mask) = self.memo.0.borrow().get(&key) {
            return mask;
        }
        let mask = self.walk_pushers(from, v);
        self.memo.0.borrow_mut().insert(key, mask);
        mask
    }

    /// [`feasible_pushers`](Self::feasible_pushers) without the memo.
    fn walk_pushers(&self, from: &Pose, v: Twist) -> u32 {
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        let pushers = self.scenario.pushers.len().min(32);
        let mut alive = self.every_pusher();
        let n = self.grid(from, v);
        let mut patch = PatchWatch::new(self.scenario);
        for finger in from.finger_path(v, n, at, com) {
            if !patch.on(finger) {
                return 0;
            }
            let Some(w) = self.required_at_finger(finger, v) else {
                return 0;
            };
            for i in 0..pushers {
                if alive & (1 << i) != 0 && self.margin(&w, i) < FEASIBLE_MARGIN {
                    alive &= !(1 << i);
                }
            }
            if alive == 0 {
                return 0;
            }
        }
        alive
    }

    /// A pusher for which the straight push `from → to` (constant twist) is
    /// [`feasible`](Self::feasible), preferring `prefer` (the pusher of the
    /// edge into `from`), else the first — and only `prefer` where the
    /// fingers cannot hold the object at `from` ([`may_push`](Self::may_push)).
    pub fn edge(&self, from: &Pose, to: &Pose, prefer: Option<usize>) -> Option<(usize, Twist)> {
        let v = from.twist_to(to, self.scenario.grasp.at, self.scenario.object.com);
        // A switch is refused where the fingers cannot hold (`switch.rs`).
        let mask = self.feasible_pushers(from, v) & self.may_push(from, prefer);
        match prefer {
            Some(p) if p < 32 && mask & (1 << p) != 0 => Some((p, v)),
            _ => (mask != 0).then(|| (mask.trailing_zeros() as usize, v)),
        }
    }

    /// How far the push `v` by `pusher` from `from` gets toward `goal`: on
    /// the grid [`feasibility`](Self::feasibility) checks, the fraction
    /// `t ∈ (0, 1]` at which it passes closest to `goal` among the points
    /// reached before it first slips or loses the patch, that distance, and
    /// the pushers (a mask, as [`feasible_pushers`](Self::feasible_pushers))
    /// for which the push cut there is feasible too. With a `tolerance`,
    /// a point within it of `goal` beats any point outside ([`closer`]).
    /// `None` when it is not feasible even for the first grid step.
    pub(super) fn reach(
        &self,
        from: &Pose,
        pusher: usize,
        v: Twist,
        goal: &Pose,
        tolerance: Option<&Pose>,
    ) -> Option<(f64, f64, u32)> {
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        let pushers = self.scenario.pushers.len().min(32);
        let n = self.grid(from, v);
        let mut alive = self.every_pusher();
        let mut best: Option<(u32, (bool, f64), u32)> = None;
        let mut patch = PatchWatch::new(self.scenario);
        for (k, (finger, q)) in from
            .finger_path(v, n, at, com)
            .zip(from.path(v, n, at, com))
            .enumerate()
        {
            if !patch.on(finger) {
                break;
            }
            let Some(w) = self.required_at_finger(finger, v) else {
                break;
            };
            if self.margin(&w, pusher) < FEASIBLE_MARGIN {
                break;
            }
            for i in 0..pushers {
                if alive & (1 << i) != 0 && i != pusher && self.margin(&w, i) < FEASIBLE_MARGIN {
                    alive &= !(1 << i);
                }
            }
            if k > 0 {
                let d = self.metric.approach(&q, goal, tolerance);
                if best.is_none_or(|(_, b, _)| closer(d, b)) {
                    best = Some((k as u32, d, alive));
                }
            }
        }
        // Every grid point up to the best one passed, at the spacing
        // `feasibility` would use for the whole push (no coarser than it
        // would use for the push cut there).
        best.map(|(k, (_, d), mask)| (f64::from(k) / f64::from(n), d, mask))
    }

    /// Record that the straight push `from → to` is feasible for the pushers
    /// of `mask` (from a walk that checked it, [`reach`](Self::reach)), so
    /// that [`feasible_pushers`](Self::feasible_pushers) need not walk it
    /// again.
    pub(super) fn remember(&self, from: &Pose, to: &Pose, mask: u32) {
        let v = from.twist_to(to, self.scenario.grasp.at, self.scenario.object.com);
        let key = memo_key(from, v);
        self.memo.0.borrow_mut().insert(key, mask);
    }

    /// Points [`feasibility`](Self::feasibility) checks along the push `v`
    /// from `from`: a quarter step apart, at least 4, at most 256.
    fn grid(&self, from: &Pose, v: Twist) -> u32 {
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        let end = from.integrate(v, 1.0, at, com);
        (4.0 * self.metric.distance(from, &end) / self.step)
            .ceil()
            .clamp(4.0, 256.0) as u32
    }

    /// The mask of every pusher considered (the first 32).
    pub(super) fn every_pusher(&self) -> u32 {
        match self.scenario.pushers.len() {
            n if n >= 32 => u32::MAX,
            n => (1u32 << n) - 1,
        }
    }
}
