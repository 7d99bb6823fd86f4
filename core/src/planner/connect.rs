//! Reaching the goal from a node of the tree.
//!
//! From every new node the planner tries to finish in one push: first the
//! straight push to the goal, if it is feasible for some pusher (how the
//! high-friction square gets its one-push plan); else the push the planner's
//! own propagation gives for the whole remaining twist (a motion-cone
//! twist on the exact cone, or the rejection check's best sample), held until
//! it passes closest to the goal, kept if that is within tolerance. A
//! feasible finish that falls short but ends closer to the goal by more than
//! a step is kept as a node, and the finish is tried again from it. Both planners use
//! the same routine with their own propagation, so the comparison stays
//! fair: what differs is only how well each finds a sticking twist near the
//! wanted one.

use super::push::{Propagation, PushStats, StepContext};
use super::tree::{Node, NodeId, Tree};
use super::{edge_cost, within};
use crate::kinematics::Pose;
use crate::spatial::Twist;
use rand::Rng;
use std::cell::OnceCell;

/// The fraction `t ∈ (0, 1]` (on a grid of `k`) at which the push `twist`
/// from `from` passes closest to the goal, in the planner's metric.
pub(super) fn closest_fraction(ctx: &StepContext, from: &Pose, twist: Twist, k: u32) -> f64 {
    let s = ctx.scenario;
    // The grid's poses by `Pose::path` (one constant SE(2) step each).
    from.path(twist, k, s.grasp.at, s.object.com)
        .enumerate()
        .skip(1)
        .map(|(i, q)| (i, ctx.metric.distance(&q, &s.task.goal)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(1.0, |(i, _)| i as f64 / f64::from(k))
}

/// Grid on which a finishing push is cut where it passes closest to the
/// goal: 1/32 of a push of ~30 mm is ~1 mm, the tolerance's size.
const FINISH_GRID: u32 = 32;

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
) -> Option<NodeId> {
    let s = ctx.scenario;
    let (at, com) = (s.grasp.at, s.object.com);
    let mut id = id;
    for _ in 0..GREEDY_CHAIN {
        let node = &tree.nodes[id];
        let from = node.pose;
        let mut short = None;
        let finish = ctx.edge(&from, &s.task.goal, node.pusher).or_else(|| {
            let wanted = from.twist_to(&s.task.goal, at, com);
            let push = ctx.propagate(propagation, node, wanted, rng, stats)?;
            let twist = push.twist * closest_fraction(ctx, &from, push.twist, FINISH_GRID);
            if !ctx.feasible(&from, push.pusher, twist) {
                return None;
            }
            let end = from.integrate(twist, 1.0, at, com);
            if within(&end, &s.task.goal, &s.task.tolerance) {
                return Some((push.pusher, twist));
            }
            let d = |q: &Pose| ctx.metric.distance(q, &s.task.goal);
            if d(&end) < d(&from) - ctx.step {
                short = Some((push.pusher, twist));
            }
            None
        });
        let reached = finish.is_some();
        let (p, v) = finish.or(short)?;
        let node = &tree.nodes[id];
        let next = Node {
            pose: from.integrate(v, 1.0, at, com),
            parent: Some(id),
            pusher: Some(p),
            twist: v,
            cost: node.cost + edge_cost(node.pusher, p),
            cones: OnceCell::new(),
        };
        id = tree.add(next);
        if reached {
            return Some(id);
        }
    }
    None
}
