//! The T-RRT* search of Algorithm 1 (DESIGN §4) as a value that can be
//! advanced a slice at a time: [`Planner::run`] goes until the caller's
//! `should_stop` says so or the search ends, so the browser, which has no
//! threads, can plan a few milliseconds per frame and never freeze the page.
//! [`plan`] is the same search run to the end in one call.

use super::connect::Hold;
use super::feasibility::{FeasibilityMemo, Infeasible};
use super::push::{Propagation, Push, PushStats, StepContext};
use super::sample::Sampler;
use super::switch::SwitchAt;
use super::transition::Transition;
use super::tree::{Metric, Node, NodeId, Reached, Tree};
use super::{PlanError, PlanResult, PlannerConfig, connect, edge_cost, shortcut, within};
use crate::friction_cone::FrictionCone;
use crate::kinematics::Pose;
use crate::robust::{RobustScenario, Uncertainty, lowest_friction_cones};
use crate::scenario::Scenario;
use crate::spatial::Twist;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::cell::OnceCell;

/// A T-RRT* search in progress. It owns its scenario so it can live across
/// frames in an app whose settings change meanwhile.
#[derive(Debug, Clone)]
pub struct Planner {
    scenario: Scenario,
    config: PlannerConfig,
    metric: Metric,
    tree: Tree,
    rng: ChaCha8Rng,
    stats: PushStats,
    transition: Transition,
    best_goal: Option<NodeId>,
    goal_spent: Vec<bool>,
    near: Vec<NodeId>,
    memo: FeasibilityMemo,
    /// Every pusher's cone at its lowest friction in the box when planning
    /// robustly (`config.robust`), built once; empty otherwise.
    robust_cones: Vec<FrictionCone>,
    /// The box the fingers must hold over at a switch when it is not the
    /// robust one ([`Planner::new_while_pushed`]), and its lowest-friction
    /// cones.
    hold: Option<(Uncertainty, Vec<FrictionCone>)>,
    /// [`SwitchAt::Anywhere`].
    switch_anywhere: bool,
    iterations: usize,
    sampler: Sampler,
    candidates: Vec<Push>,
    ranked: Vec<(f64, f64, usize, Twist)>,
}

/// Plan the scenario's task. `should_stop(iteration)` is asked every
/// iteration (a time budget); the iteration budget is in `config`.
pub fn plan(
    scenario: &Scenario,
    config: &PlannerConfig,
    should_stop: &mut dyn FnMut(usize) -> bool,
) -> Result<PlanResult, PlanError> {
    let mut p = Planner::new(scenario.clone(), *config)?;
    p.run(should_stop);
    Ok(p.finish())
}

impl Planner {
    /// Start a search: refuse a grasp that cannot hold the object, and try
    /// to finish from the start at once (`connect.rs`: the paper's
    /// high-friction square is one straight push, the wanted twist being in
    /// the side pusher's cone; elsewhere the finish may leave nodes closer
    /// to the goal).
    pub fn new(scenario: Scenario, config: PlannerConfig) -> Result<Self, PlanError> {
        Self::start(scenario, config, None, SwitchAt::Held)
    }

    /// [`new`](Self::new) for a start where a pusher is already pressing on
    /// the object (the closed loop's replans, DESIGN §4.1): the fingers
    /// need not hold it alone there, as they need not anywhere along a
    /// sticking push. `pushing` is the pusher pressing (`None`: unknown,
    /// taken as none): the plan's first edge is a switch unless it uses
    /// that pusher, refused where the fingers cannot hold (DESIGN §4
    /// "Switching pushers"). `switch`: where the fingers must hold for a
    /// switch ([`SwitchAt`]).
    pub fn new_while_pushed(
        scenario: Scenario,
        config: PlannerConfig,
        pushing: Option<usize>,
        switch: SwitchAt,
    ) -> Result<Self, PlanError> {
        Self::start(scenario, config, Some(pushing), switch)
    }

    /// `pushed`: `None` at a start the fingers must hold; `Some(pusher)`
    /// mid-task, with the pusher pressing there.
    fn start(
        scenario: Scenario,
        config: PlannerConfig,
        pushed: Option<Option<usize>>,
        switch: SwitchAt,
    ) -> Result<Self, PlanError> {
        let held = pushed.is_none();
        let task = scenario.task;
        let start_grasp = scenario.grasp_at(&task.start, config.grip);
        if held && !start_grasp.holds() {
            return Err(PlanError::Slips {
                grip: config.grip,
                min_grip: start_grasp.min_grip_to_hold(),
            });
        }
        let robust_cones = match &config.robust {
            None => Vec::new(),
            Some(u) => {
                let cones =
                    lowest_friction_cones(&scenario, u).map_err(|e| PlanError::Degenerate(e.to_string()))?;
                // Holding is monotone in ρ: the weak corner decides (§3.7).
                let g = RobustScenario::with_cones(&scenario, *u, &cones).grasp_at(&task.start, config.grip);
                if held && !g.holds() {
                    return Err(PlanError::BoxSlips {
                        grip: config.grip,
                        min_grip: g.min_grip_to_hold(),
                    });
                }
                cones
            }
        };
        let hold = match switch {
            SwitchAt::Held | SwitchAt::Anywhere => None,
            SwitchAt::HeldOver(u) => Some((
                u,
                lowest_friction_cones(&scenario, &u).map_err(|e| PlanError::Degenerate(e.to_string()))?,
            )),
        };
        let metric = Metric {
            length: scenario.object.characteristic_length(),
        };
        let root = Node {
            pose: task.start,
            parent: None,
            // Mid-task, the pusher pressing at the start: keeping it is no
            // switch (§4's edge cost), leaving it one (`switch.rs`).
            pusher: pushed.flatten(),
            twist: Twist::default(),
            cost: 0.0,
            reached: Reached::Start,
            wanted: Twist::default(),
            cones: OnceCell::new(),
        };
        let mut p = Self {
            sampler: Sampler::new(&scenario),
            candidates: Vec::new(),
            ranked: Vec::new(),
            tree: Tree::new(root, metric),
            rng: ChaCha8Rng::seed_from_u64(config.seed),
            stats: PushStats::default(),
            transition: Transition {
                temperature: config.step,
                fails: 0,
            },
            best_goal: None,
            goal_spent: Vec::new(),
            near: Vec::new(),
            memo: FeasibilityMemo::default(),
            robust_cones,
            hold,
            switch_anywhere: switch == SwitchAt::Anywhere,
            iterations: 0,
            scenario,
            config,
            metric,
        };
        p.best_goal = if within(&task.start, &task.goal, &task.tolerance) {
            Some(0)
        } else {
            p.connect_goal(0)
        };
        Ok(p)
    }

    /// True when the search has ended by itself: a goal node within the cost
    /// threshold, or the iteration budget spent.
    pub fn done(&self) -> bool {
        self.iterations >= self.config.max_iterations
            || self
                .best_goal
                .is_some_and(|g| self.tree.nodes[g].cost <= self.config.cost_threshold)
    }

    /// Iterate until [`Planner::done`] or `should_stop(iteration)`; returns
    /// [`Planner::done`]. Call again to go on where it stopped.
    pub fn run(&mut self, should_stop: &mut dyn FnMut(usize) -> bool) -> bool {
        while !self.done() {
            if should_stop(self.iterations) {
                return false;
            }
            self.iterations += 1;
            self.iterate();
        }
        true
    }

    /// The scenario being planned on.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The settings of this search.
    pub fn config(&self) -> &PlannerConfig {
        &self.config
    }

    /// Iterations run so far.
    pub fn iterations(&self) -> usize {
        self.iterations
    }

    /// The tree so far, nodes in insertion order.
    pub fn tree(&self) -> &Tree {
        &self.tree
    }

    /// End the search: the plan to the cheapest goal node, or, when none was
    /// reached, to the node closest to the goal.
    pub fn finish(self) -> PlanResult {
        let goal = self.scenario.task.goal;
        let metric = self.metric;
        let found = self.best_goal.is_some();
        let end = self.best_goal.unwrap_or_else(|| {
            let d = |i: usize| metric.distance(&self.tree.nodes[i].pose, &goal);
            (0..self.tree.nodes.len())
                .min_by(|&a, &b| d(a).total_cmp(&d(b)))
                .unwrap_or(0)
        });
        let steps = shortcut::shortcut(
            &self.tree,
            &context(
                &self.scenario,
                &self.config,
                self.metric,
                &self.memo,
                &self.robust_cones,
                (&self.hold, self.switch_anywhere),
            ),
            end,
        );
        PlanResult {
            found,
            iterations: self.iterations,
            end,
            tree: self.tree,
            stats: self.stats,
            steps,
            pusher_names: self.scenario.pushers.iter().map(|p| p.name.clone()).collect(),
        }
    }

    /// The finishing push to the goal from `from`, if one gets there.
    fn connect_goal(&mut self, from: NodeId) -> Option<NodeId> {
        let ctx = context(
            &self.scenario,
            &self.config,
            self.metric,
            &self.memo,
            &self.robust_cones,
            (&self.hold, self.switch_anywhere),
        );
        let p = self.config.propagation;
        let spent = &mut self.goal_spent;
        connect::connect_goal(
            &mut self.tree,
            &ctx,
            from,
            p,
            &mut self.rng,
            &mut self.stats,
            spent,
        )
    }

    /// One iteration of Algorithm 1: sample, extend the nearest node by one
    /// propagated push, choose its parent and rewire (RRT*), try the goal.
    fn iterate(&mut self) {
        let Some(id) = self.extend() else { return };
        let task = self.scenario.task;
        // Reached the goal, or can one straight push take it there?
        let goal_id = if within(&self.tree.nodes[id].pose, &task.goal, &task.tolerance) {
            Some(id)
        } else {
            self.connect_goal(id)
        };
        if let Some(g) = goal_id
            && self
                .best_goal
                .is_none_or(|b| self.tree.nodes[g].cost < self.tree.nodes[b].cost)
        {
            self.best_goal = Some(g);
        }
    }

    /// Sample and extend the tree by one node; `None` when the sample is
    /// refused or no push is feasible.
    fn extend(&mut self) -> Option<NodeId> {
        let ctx = context(
            &self.scenario,
            &self.config,
            self.metric,
            &self.memo,
            &self.robust_cones,
            (&self.hold, self.switch_anywhere),
        );
        let (config, metric, task) = (&self.config, self.metric, self.scenario.task);
        let (tree, rng, stats) = (&mut self.tree, &mut self.rng, &mut self.stats);
        let goal_cost = |q: &Pose| metric.distance(q, &task.goal);
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        // Motion-cone propagation is deterministic: a goal step from a node
        // that has already taken one — or whose greedy finish, the same
        // candidates held toward the goal, has been tried — would only repeat
        // it (the same push, refused again or duplicating a node). So a goal
        // sample goes to the nearest node that has not yet stepped toward the
        // goal, and when every node has, the iteration samples the part
        // instead; the random rejection check gets a new draw each time and
        // keeps the plain nearest node.
        let goal_spent = &mut self.goal_spent;
        goal_spent.resize(tree.nodes.len(), false);
        let deterministic = config.propagation == Propagation::MotionCone;
        let goal_parent = if rng.random::<f64>() < config.goal_bias {
            if deterministic {
                tree.nearest_where(&task.goal, |i| !goal_spent[i])
            } else {
                Some(tree.nearest(&task.goal))
            }
        } else {
            None
        };
        let (q_rand, parent) = match goal_parent {
            Some(p) => {
                goal_spent[p] = true;
                (task.goal, p)
            }
            None => {
                let q = self.sampler.sample(&self.scenario, rng);
                (q, tree.nearest(&q))
            }
        };
        let q_parent = tree.nodes[parent].pose;
        let d = metric.distance(&q_parent, &q_rand);
        if d < 1e-9 {
            return None;
        }
        let f = (config.step / d).min(1.0);
        let q_sample = Pose::new(
            q_parent.x + (q_rand.x - q_parent.x) * f,
            q_parent.z + (q_rand.z - q_parent.z) * f,
            q_parent.theta + (q_rand.theta - q_parent.theta) * f,
        );
        let parent_cost = goal_cost(&q_parent);
        if !self.transition.test(parent_cost, goal_cost(&q_sample), rng) {
            stats.refused_sample += 1;
            return None;
        }
        // Each propagation offers what it can toward the sample — the motion
        // cone its twists on the exact cone (the wanted twist where it
        // sticks, else the chosen pusher's at several pulls toward the axis
        // of `W_p`), the rejection check its best sticking sample — and the
        // best is held toward the sample for as long as it stays feasible,
        // up to where it passes closest (`connect::hold_best`, the greedy
        // finish's walk). A unit step along a thin cone moves a millimetre;
        // held, one push slides the finger along an arm of the part, and a
        // twist deeper inside the cone holds for longer as the cone moves.
        // Steered along the outline where the straight twist would carry the
        // patch off the part at once (`slide.rs`).
        let wanted = ctx.slide(&q_parent, q_parent.twist_to(&q_rand, at, com));
        let node = &tree.nodes[parent];
        let candidates = &mut self.candidates;
        match config.propagation {
            Propagation::MotionCone => {
                ctx.cone_candidates(node, wanted, candidates);
                if candidates.is_empty() {
                    stats.dropped += 1;
                    return None;
                }
            }
            Propagation::Rejection { .. } => {
                candidates.clear();
                candidates.extend(ctx.propagate(config.propagation, node, wanted, rng, stats));
                if candidates.is_empty() {
                    return None;
                }
            }
        }
        // A node within the feasibility grid's spacing of another adds
        // nothing the tree has not got (and the cone's deterministic
        // projections land on the same twist for whole regions of samples).
        let fresh = |q: &Pose| tree.nearest_distance(q) >= config.step / 4.0;
        let held = connect::hold_best(
            &ctx,
            &q_parent,
            node.pusher,
            candidates,
            &q_rand,
            None,
            &fresh,
            &mut self.ranked,
        );
        let (push, mask) = match held {
            Hold::Reaches(push, mask) | Hold::Closest(push, mask, _) => (push, mask),
            Hold::Duplicate => {
                stats.refused_duplicate += 1;
                return None;
            }
            Hold::Nothing => {
                // Not even the walk's first grid point holds: say why.
                let c = candidates[0];
                match ctx.feasibility(&q_parent, c.pusher, c.twist * (config.step / d).min(1.0)) {
                    Err(Infeasible::LosesGrasp) => stats.refused_grasp += 1,
                    _ => stats.refused_slip += 1,
                }
                return None;
            }
        };
        // The held push is the wanted twist (cut shorter), or a twist on the
        // exact cone (motion cone) or a sample (baseline).
        let motion_cone = config.propagation == Propagation::MotionCone;
        let reached = Reached::of(push.twist, wanted, motion_cone);
        if motion_cone {
            if reached == Reached::Inside {
                stats.inside += 1;
            } else {
                stats.projected += 1;
            }
        }
        let q_new = q_parent.integrate(push.twist, 1.0, at, com);
        // The transition test judges the push's slope, as for a unit step: a
        // push held ten steps uphill is ten steps of the same slope, not one
        // step ten times as steep (which the adaptive temperature, tuned to
        // unit steps, would all but always refuse).
        let len = metric.distance(&q_parent, &q_new);
        let per_step = (goal_cost(&q_new) - parent_cost) * config.step / len.max(config.step);
        if !self.transition.test(parent_cost, parent_cost + per_step, rng) {
            stats.refused_uphill += 1;
            return None;
        }
        // The walk checked this edge for every pusher: the shortcut asks.
        ctx.remember(&q_parent, &q_new, mask);
        self.add_node(parent, push, q_new, (reached, wanted))
    }

    /// Add `q_new`, reached from `parent` by `push` (feasible), with RRT*'s
    /// choice of the cheapest feasible parent among its neighbours, and
    /// rewire the neighbours through it.
    /// `how`: how `push` was found and the twist that was wanted.
    fn add_node(&mut self, parent: NodeId, push: Push, q_new: Pose, how: (Reached, Twist)) -> Option<NodeId> {
        let ctx = context(
            &self.scenario,
            &self.config,
            self.metric,
            &self.memo,
            &self.robust_cones,
            (&self.hold, self.switch_anywhere),
        );
        let (config, tree) = (&self.config, &mut self.tree);
        let (at, com) = (self.scenario.grasp.at, self.scenario.object.com);
        // RRT*: the cheapest feasible parent among the neighbours.
        let mut best = (
            parent,
            push.pusher,
            push.twist,
            tree.nodes[parent].cost + edge_cost(tree.nodes[parent].pusher, push.pusher),
        );
        let near = &mut self.near;
        tree.near(&q_new, config.radius, near);
        for &n in near.iter() {
            let node = &tree.nodes[n];
            if n == parent || node.cost + 0.1 >= best.3 {
                continue;
            }
            if let Some((p, v)) = ctx.edge(&node.pose, &q_new, node.pusher) {
                let c = node.cost + edge_cost(node.pusher, p);
                if c < best.3 {
                    best = (n, p, v, c);
                }
            }
        }
        let id = tree.add(Node {
            pose: q_new,
            parent: Some(best.0),
            pusher: Some(best.1),
            twist: best.2,
            cost: best.3,
            // A cheaper neighbour reaches it by a straight push instead.
            reached: if best.0 == parent {
                how.0
            } else {
                Reached::Straight
            },
            wanted: if best.0 == parent { how.1 } else { best.2 },
            cones: OnceCell::new(),
        });
        // Rewire neighbours through the new node, keeping their pusher so the
        // edge costs below them stay valid.
        for &n in near.iter() {
            let node = &tree.nodes[n];
            let Some(p) = node.pusher else { continue };
            let c = tree.nodes[id].cost + edge_cost(Some(best.1), p);
            if c >= node.cost - 1e-12 || tree.is_ancestor(n, id) || !ctx.may_switch(&q_new, Some(best.1), p) {
                continue;
            }
            let v = q_new.twist_to(&node.pose, at, com);
            if ctx.feasible(&q_new, p, v) {
                tree.reparent(n, id, v, c);
            }
        }
        Some(id)
    }
}

/// A search's step context, from its parts: a function of the fields, not
/// of `&self`, so the tree and the generator can be borrowed mutably beside it.
/// With `config.robust`, every stick test of the steps is the box's
/// (`robust_cones` are its lowest-friction cones, built in [`Planner::new`]);
/// with `config.certain`, every push must also be certain (DESIGN §3.8).
fn context<'a>(
    scenario: &'a Scenario,
    config: &PlannerConfig,
    metric: Metric,
    memo: &'a FeasibilityMemo,
    robust_cones: &'a [FrictionCone],
    (hold, anywhere): (&'a Option<(Uncertainty, Vec<FrictionCone>)>, bool),
) -> StepContext<'a> {
    StepContext::new(scenario, config.grip, metric, config.step, memo)
        .with_robust(config.robust.map(|u| (u, robust_cones)))
        .with_certain(config.certain)
        .with_hold(hold.as_ref().map(|(u, cones)| (*u, &cones[..])))
        .with_switch_anywhere(anywhere)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // equal distances are the same computation
mod tests {
    use super::*;
    use crate::scenario::shipped as scenario;

    /// Stopping and resuming changes nothing: a search advanced one
    /// iteration per call ends with the plan of one uninterrupted call.
    #[test]
    fn a_search_run_in_slices_plans_what_one_call_plans() {
        // The U channel takes tens of iterations or more with both planners.
        let s = scenario("u-channel-route.toml");
        for propagation in [Propagation::MotionCone, Propagation::BASELINE] {
            let c = PlannerConfig {
                seed: 1,
                propagation,
                ..PlannerConfig::for_scenario(&s)
            };
            let whole = plan(&s, &c, &mut |_| false).unwrap();
            let mut p = Planner::new(s.clone(), c).unwrap();
            let mut calls = 0;
            loop {
                calls += 1;
                let start = p.iterations();
                if p.run(&mut |i| i > start) {
                    break;
                }
                assert_eq!(p.iterations(), start + 1);
            }
            assert!(
                calls > 2,
                "{propagation:?}: the search should need several slices"
            );
            let sliced = p.finish();
            assert!(whole.found && sliced.found);
            assert_eq!(sliced.iterations, whole.iterations);
            assert_eq!(sliced.steps, whole.steps);
            assert_eq!(sliced.tree.nodes.len(), whole.tree.nodes.len());
        }
    }

    /// Every node says how its incoming edge was found: the root is the
    /// start, the motion cone's trees hold projected pushes and no samples,
    /// the baseline's the other way round, and both have pushes that were
    /// wanted as they were and straight ones.
    #[test]
    fn every_node_says_how_it_was_reached() {
        let s = scenario("u-channel-route.toml");
        for propagation in [Propagation::MotionCone, Propagation::BASELINE] {
            let c = PlannerConfig {
                seed: 1,
                propagation,
                ..PlannerConfig::for_scenario(&s)
            };
            let r = plan(&s, &c, &mut |_| false).unwrap();
            let nodes = &r.tree.nodes;
            assert_eq!(nodes[0].reached, Reached::Start);
            let count = |k: Reached| nodes.iter().filter(|n| n.reached == k).count();
            assert_eq!(count(Reached::Start), 1);
            let (mine, other) = match propagation {
                Propagation::MotionCone => (Reached::Projected, Reached::Sampled),
                Propagation::Rejection { .. } => (Reached::Sampled, Reached::Projected),
            };
            assert!(count(mine) > 0, "{propagation:?}: none {mine:?}");
            assert_eq!(count(other), 0, "{propagation:?}");
            assert!(count(Reached::Inside) > 0 && count(Reached::Straight) > 0);
        }
    }

    /// A search that is stopped before its first iteration still ends with
    /// a plan from the start to the closest node reached (by the finishing
    /// push tried from the start, kept up to where it would fail).
    #[test]
    fn a_search_stopped_at_once_ends_at_the_closest_node() {
        let s = scenario("t-shape-regrasp.toml");
        let mut p = Planner::new(s.clone(), PlannerConfig::for_scenario(&s)).unwrap();
        assert!(!p.run(&mut |_| true));
        let r = p.finish();
        assert!(!r.found);
        assert_eq!(r.iterations, 0);
        assert_eq!(r.steps[0].pose, s.task.start);
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        let d = |q: &Pose| metric.distance(q, &s.task.goal);
        let closest = r
            .tree
            .nodes
            .iter()
            .map(|n| d(&n.pose))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(r.steps.last().map(|st| d(&st.pose)), Some(closest));
        assert!(closest < d(&s.task.start));
    }
}
