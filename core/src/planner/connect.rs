//! Reaching the goal from a node of the tree, and holding a push toward a
//! target ([`hold_best`], which the search's extension uses too: it holds
//! its push toward the sample the same way).
//!
//! From every new node the planner tries to finish in one push: first the
//! straight push to the goal, if it is feasible for some pusher (how the
//! high-friction square gets its one-push plan); else the twists the
//! planner's own propagation offers for the whole remaining twist (slid
//! along the outline, `slide.rs`). Each is
//! cut where it passes closest to the goal (estimated on a coarse grid) and
//! then held as long as it stays feasible, on the feasibility grid, stopping
//! where it passes closest to the goal before it first slips or the patch
//! leaves the object (`StepContext::reach`). A candidate that ends within
//! tolerance finishes; else the one that got closest is kept as a node if it
//! got closer by more than a step, and the finish is tried again from it.
//!
//! The motion cone offers the wanted twist where it sticks for some pusher;
//! else the twists of its chosen pusher (the one whose
//! projection is closest, as in `motionCone_push`) on the exact cone at each
//! pull toward the axis of `W_p` (`boundary::PULLS`): a long push slips where
//! the cone has moved under it, and a twist further inside the cone holds
//! for longer. The rejection check offers its best sample. Both planners use
//! this routine, so what differs is only what each propagation can offer.

use super::push::{Propagation, Push, PushStats, StepContext};
use super::tree::{Node, NodeId, Reached, Tree, closer};
use super::{edge_cost, within};
use crate::kinematics::Pose;
use crate::spatial::Twist;
use rand::Rng;
use std::cell::OnceCell;

/// Coarse grid on which a candidate's closest approach to its target is
/// estimated before it is walked: the walk ([`StepContext::reach`]) then
/// finds the closest point on the feasibility grid (a quarter step apart).
const FINISH_GRID: u32 = 8;

/// A candidate's closest approach to `target` on [`FINISH_GRID`] (with a
/// `tolerance`, points within it first: `tree::closer`): the fraction to
/// walk it to (one grid step past the closest grid point, so the walk can
/// find the closest point between), the distance at the closest grid point
/// (the candidate's rank) and that point.
fn coarse_closest(
    ctx: &StepContext,
    from: &Pose,
    twist: Twist,
    target: &Pose,
    tolerance: Option<&Pose>,
) -> (f64, f64, Pose) {
    let s = ctx.scenario;
    let (i, (_, d), q) = from
        .path(twist, FINISH_GRID, s.grasp.at, s.object.com)
        .enumerate()
        .skip(1)
        .map(|(i, q)| (i, ctx.metric.approach(&q, target, tolerance), q))
        .fold((0, (false, f64::INFINITY), *from), |a, b| {
            if closer(b.1, a.1) { b } else { a }
        });
    let k = (i as u32 + 1).min(FINISH_GRID);
    (f64::from(k) / f64::from(FINISH_GRID), d, q)
}

/// The outcome of holding the best of several candidate pushes toward a
/// target ([`hold_best`]).
#[derive(Debug, Clone, Copy)]
pub(super) enum Hold {
    /// This push ends within the tolerance of the target.
    Reaches(Push, u32),
    /// No push reaches it; this one ends closest, at this distance.
    Closest(Push, u32, f64),
    /// Every candidate ends where `fresh` refuses (a node of the tree is
    /// already there), or would not get a quarter step closer to the target
    /// than its start (a duplicate of the start), or is not feasible.
    Duplicate,
    /// No candidate is feasible even for its first grid step.
    Nothing,
}

/// Hold each candidate from `from` toward `target`: each is cut where it
/// passes closest to the target (cheap: poses only), then, best first, held
/// as long as it stays feasible up to there ([`StepContext::reach`]). The
/// first that ends within `tolerance` (if given) wins, else the one that
/// gets closest among those whose end `fresh` accepts (not a node the tree
/// already has: the motion cone's candidates are deterministic, so the best
/// one often ends where an earlier push from the same node ended, and the
/// next one is tried instead). A candidate whose unchecked closest point is
/// no better than a checked one, or not a quarter step better than the
/// start, is not walked (branch and bound). The pushes
/// returned carry the twist for unit time of the held push, and the pushers
/// (a mask) the walk found it feasible for.
#[allow(clippy::too_many_arguments)] // one call site each in search and finish
pub(super) fn hold_best(
    ctx: &StepContext,
    from: &Pose,
    incoming: Option<usize>,
    candidates: &[Push],
    target: &Pose,
    tolerance: Option<&Pose>,
    fresh: &dyn Fn(&Pose) -> bool,
    ranked: &mut Vec<(f64, f64, usize, Twist)>,
) -> Hold {
    let (at, com) = (ctx.scenario.grasp.at, ctx.scenario.object.com);
    ranked.clear();
    for c in candidates {
        let (t, bound, q) = coarse_closest(ctx, from, c.twist, target, tolerance);
        // Candidates that would end within tolerance come first, and among
        // them those that keep the pusher (no switch).
        let rank = match tolerance {
            Some(tol) if within(&q, target, tol) => -2.0 + 0.5 * edge_cost(incoming, c.pusher),
            _ => bound,
        };
        ranked.push((rank, bound, c.pusher, c.twist * t));
    }
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut best: Option<(f64, usize, Twist, u32)> = None;
    let mut duplicate = false;
    // The start itself is a "walked candidate" at its own distance: a push
    // whose coarse estimate does not get a quarter step (the feasibility
    // grid's spacing) closer than where it starts would end as a duplicate
    // of its start, so it is not walked (except a candidate ranked as
    // reaching the tolerance box).
    let bar = ctx.metric.distance(from, target) - ctx.step / 4.0;
    for &(rank, bound, p, twist) in ranked.iter() {
        if best.is_some_and(|(b, ..)| bound >= b) {
            continue;
        }
        if rank >= 0.0 && bound >= bar {
            duplicate = true;
            continue;
        }
        // Feasible up to `t` on a grid at least as fine as `feasible`'s for
        // the cut push: the same guarantee.
        let Some((t, dist, mask)) = ctx.reach(from, p, twist, target, tolerance) else {
            continue;
        };
        if best.is_some_and(|(b, ..)| dist >= b) {
            continue;
        }
        let twist = twist * t;
        let push = Push { pusher: p, twist };
        let end = from.integrate(twist, 1.0, at, com);
        if let Some(tol) = tolerance
            && within(&end, target, tol)
        {
            return Hold::Reaches(push, mask);
        }
        if !fresh(&end) {
            duplicate = true;
            continue;
        }
        best = Some((dist, p, twist, mask));
    }
    match best {
        Some((dist, pusher, twist, mask)) => Hold::Closest(Push { pusher, twist }, mask, dist),
        None if duplicate => Hold::Duplicate,
        None => Hold::Nothing,
    }
}

/// How many greedy pushes toward the goal one call may chain.
const GREEDY_CHAIN: usize = 2;

/// Try to finish from node `id` in one feasible push; add the goal node if
/// it works. When the push falls short of the tolerance but is feasible and
/// ends closer to the goal, its end is added as a node and the finish is
/// tried again from there (up to [`GREEDY_CHAIN`] pushes).
pub(super) fn connect_goal<R: Rng>(
    tree: &mut Tree,
    ctx: &StepContext,
    id: NodeId,
    propagation: Propagation,
    rng: &mut R,
    stats: &mut PushStats,
    goal_spent: &mut Vec<bool>,
) -> Option<NodeId> {
    let s = ctx.scenario;
    let (at, com) = (s.grasp.at, s.object.com);
    let goal = s.task.goal;
    let d = |q: &Pose| ctx.metric.distance(q, &goal);
    let mut candidates = Vec::new();
    let mut ranked: Vec<(f64, f64, usize, Twist)> = Vec::new();
    let mut id = id;
    for _ in 0..GREEDY_CHAIN {
        // A finish held toward the goal from `id`: a goal step (search.rs).
        goal_spent.resize(tree.nodes.len(), false);
        goal_spent[id] = true;
        let node = &tree.nodes[id];
        let from = node.pose;
        let mut short = None;
        let straight = ctx.edge(&from, &goal, node.pusher);
        let finish = straight
            .map(|(p, v)| (p, v, None, (Reached::Straight, v)))
            .or_else(|| {
                let wanted = ctx.slide(&from, from.twist_to(&goal, at, com));
                let how = |v: Twist| {
                    (
                        Reached::of(v, wanted, propagation == Propagation::MotionCone),
                        wanted,
                    )
                };
                match propagation {
                    Propagation::MotionCone => ctx.cone_candidates(node, wanted, &mut candidates),
                    Propagation::Rejection { .. } => {
                        candidates.clear();
                        candidates.extend(ctx.propagate(propagation, node, wanted, rng, stats));
                    }
                }
                let fresh = |q: &Pose| tree.nearest_distance(q) >= ctx.step / 4.0;
                let tol = Some(&s.task.tolerance);
                match hold_best(
                    ctx,
                    &from,
                    node.pusher,
                    &candidates,
                    &goal,
                    tol,
                    &fresh,
                    &mut ranked,
                ) {
                    Hold::Reaches(push, mask) => {
                        return Some((push.pusher, push.twist, Some(mask), how(push.twist)));
                    }
                    Hold::Closest(push, mask, dist) if dist < d(&from) - ctx.step => {
                        short = Some((push.pusher, push.twist, Some(mask), how(push.twist)));
                    }
                    Hold::Duplicate => stats.refused_duplicate += 1,
                    _ => {}
                }
                None
            });
        let reached = finish.is_some();
        let (p, v, mask, reached_by) = finish.or(short)?;
        let node = &tree.nodes[id];
        // The straight push ends at the goal (to rounding); the goal's own
        // bits let the shortcut find this edge's feasibility in the memo.
        let pose = if straight.is_some() {
            goal
        } else {
            from.integrate(v, 1.0, at, com)
        };
        // The walk decided every pusher for this edge: the shortcut asks.
        if let Some(mask) = mask {
            ctx.remember(&from, &pose, mask);
        }
        let next = Node {
            pose,
            parent: Some(id),
            pusher: Some(p),
            twist: v,
            cost: node.cost + edge_cost(node.pusher, p),
            reached: reached_by.0,
            wanted: reached_by.1,
            cones: OnceCell::new(),
        };
        id = tree.add(next);
        if reached {
            return Some(id);
        }
    }
    None
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use crate::kinematics::Pose;
    use crate::planner::{Planner, PlannerConfig, SwitchAt, within};
    use crate::scenario::Scenario;

    /// Near the U channel's goal, 1.02 mm low and 1.6° turned (where a
    /// MuJoCo run's last push ended, draw 18 of the closed-loop benchmark),
    /// every push that raises the part turns it further: each passes
    /// nearest the goal's centre at its start, and enters the tolerance box
    /// only past that. The finish takes such a push, with `top` still
    /// pressing; stopping at the nearest approach, it found no plan in 20 000
    /// iterations.
    #[test]
    fn a_finish_enters_the_tolerance_box_past_its_nearest_approach() {
        let text = include_str!("../../../assets/scenarios/u-channel-route.toml");
        let mut s = Scenario::from_toml(text, "u-channel-route.toml").unwrap();
        let from = Pose::new(-0.065_707, -0.001_021, (-1.606_f64).to_radians());
        assert!(!within(&from, &s.task.goal, &s.task.tolerance));
        s.task.start = from;
        let top = s.pushers.iter().position(|p| p.name == "top").unwrap();
        let config = PlannerConfig::for_scenario(&s);
        let mut p = Planner::new_while_pushed(s.clone(), config, Some(top), SwitchAt::Held).unwrap();
        p.run(&mut |_| false);
        let r = p.finish();
        assert!(r.found);
        assert_eq!(r.steps.len(), 2, "one push: {:?}", r.steps);
        assert_eq!(r.steps[1].push.map(|p| p.pusher), Some(top));
        assert!(within(&r.steps[1].pose, &s.task.goal, &s.task.tolerance));
    }
}
