//! Shortcutting a tree path into the cheapest chain of straight pushes.

use super::push::{Push, StepContext};
use super::tree::{NodeId, Tree};
use super::{PlanStep, edge_cost};
use crate::spatial::Twist;

/// The tree path to `end`, shortcut: the cheapest sequence of straight,
/// feasible pushes between poses of the path (the tree's own edges always
/// qualify), switching pushers only where the fingers hold, found by dynamic programming over (pose, last pusher). Jumps
/// span at most [`SHORTCUT_SPAN`] poses, which bounds the work.
pub(super) fn shortcut(tree: &Tree, ctx: &StepContext, end: NodeId) -> Vec<PlanStep> {
    let path = tree.path_to(end);
    let nodes = &tree.nodes;
    let n = path.len();
    let k = ctx.scenario.pushers.len();
    // best[j * k + p]: the cheapest way to reach path[j] with pusher p last.
    let mut best: Vec<Option<Reach>> = vec![None; n * k];
    for j in 1..n {
        let to = nodes[path[j]].pose;
        for i in j.saturating_sub(SHORTCUT_SPAN)..j {
            let from = nodes[path[i]].pose;
            let tree_edge = i + 1 == j;
            let v = from.twist_to(&to, ctx.scenario.grasp.at, ctx.scenario.object.com);
            // One pass over the push decides every pusher.
            let mask = ctx.feasible_pushers(&from, v);
            for p in 0..k {
                let twist = if tree_edge && nodes[path[j]].pusher == Some(p) {
                    nodes[path[j]].twist
                } else {
                    if p >= 32 || mask & (1 << p) == 0 {
                        continue;
                    }
                    v
                };
                // The root's pusher: none at a start, the one pressing at a
                // replan's (`Planner::new_while_pushed`).
                let prev: Vec<(f64, Option<usize>)> = if i == 0 {
                    vec![(0.0, nodes[path[0]].pusher)]
                } else {
                    (0..k)
                        .filter_map(|q| best[i * k + q].map(|b| (b.cost, Some(q))))
                        .collect()
                };
                for (c0, q) in prev {
                    // No switch where the fingers cannot hold (`switch.rs`);
                    // the tree's own edges obey it already.
                    if !ctx.may_switch(&from, q, p) {
                        continue;
                    }
                    let cost = c0 + edge_cost(q, p);
                    if best[j * k + p].is_none_or(|b| cost < b.cost - 1e-12) {
                        best[j * k + p] = Some(Reach {
                            cost,
                            from: i,
                            prev: q,
                            twist,
                        });
                    }
                }
            }
        }
    }
    let mut steps = Vec::new();
    let last = (0..k)
        .filter_map(|p| best[(n - 1) * k + p].map(|b| (b.cost, p)))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let (mut j, mut p) = match last {
        Some((_, p)) if n > 1 => (n - 1, Some(p)),
        _ => (0, None),
    };
    while let Some(pp) = p {
        let Some(r) = best[j * k + pp] else {
            break;
        };
        steps.push(PlanStep {
            pose: nodes[path[j]].pose,
            push: Some(Push {
                pusher: pp,
                twist: r.twist,
            }),
        });
        (j, p) = (r.from, r.prev);
    }
    steps.push(PlanStep {
        pose: nodes[path[0]].pose,
        push: None,
    });
    steps.reverse();
    steps
}

/// How the shortcut reaches a pose: at what cost, from which path index,
/// after which pusher, with which twist.
#[derive(Debug, Clone, Copy)]
struct Reach {
    cost: f64,
    from: usize,
    prev: Option<usize>,
    twist: Twist,
}

/// Longest jump (in path poses) the shortcut tries.
const SHORTCUT_SPAN: usize = 24;
