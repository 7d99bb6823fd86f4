//! Reaching the goal from a node of the tree.
//!
//! From every new node the planner tries to finish in one push: first the
//! straight push to the goal, if it is feasible for some pusher (how the
//! high-friction square gets its one-push plan); else the push the planner's
//! own propagation gives for the whole remaining twist (a motion-cone
//! landing, or the rejection check's best sample), held until it passes
//! closest to the goal, kept if that is within tolerance. Both planners use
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
    let d = |t: f64| {
        let q = from.integrate(twist, t, s.grasp.at, s.object.com);
        ctx.metric.distance(&q, &s.task.goal)
    };
    (1..=k)
        .map(|i| f64::from(i) / f64::from(k))
        .min_by(|&a, &b| d(a).total_cmp(&d(b)))
        .unwrap_or(1.0)
}

/// Grid on which a finishing push is cut where it passes closest to the
/// goal: 1/32 of a push of ~30 mm is ~1 mm, the tolerance's size.
const FINISH_GRID: u32 = 32;

/// Try to finish from node `id` in one feasible push; add the goal node if
/// it works.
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
    let node = &tree.nodes[id];
    let from = node.pose;
    let finish = ctx.edge(&from, &s.task.goal, node.pusher).or_else(|| {
        let wanted = from.twist_to(&s.task.goal, at, com);
        let push = ctx.propagate(propagation, node, wanted, rng, stats)?;
        let twist = push.twist * closest_fraction(ctx, &from, push.twist, FINISH_GRID);
        let end = from.integrate(twist, 1.0, at, com);
        (within(&end, &s.task.goal, &s.task.tolerance) && ctx.feasible(&from, push.pusher, twist))
            .then_some((push.pusher, twist))
    });
    let (p, v) = finish?;
    let goal = Node {
        pose: from.integrate(v, 1.0, at, com),
        parent: Some(id),
        pusher: Some(p),
        twist: v,
        cost: node.cost + edge_cost(node.pusher, p),
        cones: OnceCell::new(),
    };
    Some(tree.add(goal))
}
