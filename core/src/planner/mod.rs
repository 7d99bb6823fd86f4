//! In-hand regrasp planning: T-RRT* over configurations `(X, Z, θ)` with
//! motion-cone propagation (the paper's Algorithm 1, DESIGN §4), and the
//! rejection-check baseline it is compared against.
//!
//! Deterministic for a seed: randomness comes only from a seeded ChaCha
//! generator, and the time budget is the caller's `should_stop`, so a budget
//! in iterations reproduces exactly (and the core needs no clock on wasm).

mod boundary;
mod connect;
mod push;
mod shortcut;
mod tree;

pub use push::{Infeasible, Propagation, Push, PushStats, StepContext};
pub use tree::{Metric, Node, NodeId, Tree};

use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::Twist;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::cell::OnceCell;

/// Planner settings. Lengths in m, angles in rad.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlannerConfig {
    /// Random seed.
    pub seed: u64,
    /// Iteration budget.
    pub max_iterations: usize,
    /// Probability of sampling the goal.
    pub goal_bias: f64,
    /// Unit step in the metric (m).
    pub step: f64,
    /// RRT* neighbourhood radius (m).
    pub radius: f64,
    /// Stop once a goal node costs at most this.
    pub cost_threshold: f64,
    /// How nodes are propagated.
    pub propagation: Propagation,
    /// Grip force per finger (N).
    pub grip: f64,
}

impl PlannerConfig {
    /// Defaults for `scenario`: 2 mm steps, 6 mm rewiring radius, 20 % goal
    /// bias, the first plan found accepted, motion-cone propagation.
    pub fn for_scenario(scenario: &Scenario) -> Self {
        Self {
            seed: 0,
            max_iterations: 20_000,
            goal_bias: 0.2,
            step: 0.002,
            radius: 0.006,
            cost_threshold: f64::INFINITY,
            propagation: Propagation::MotionCone,
            grip: scenario.grasp.force,
        }
    }
}

/// Why planning could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The grasp does not hold the object at the start.
    #[error(
        "the grasp does not hold the object at the start: it needs at least {min_grip:.3} N of grip, not {grip:.3} N"
    )]
    Slips {
        /// Grip given (N).
        grip: f64,
        /// Grip needed (N).
        min_grip: f64,
    },
}

/// What a planning run produced.
#[derive(Debug, Clone)]
pub struct PlanResult {
    /// True when a node within tolerance of the goal was reached.
    pub found: bool,
    /// Iterations run.
    pub iterations: usize,
    /// The goal node, or the node closest to the goal when not found.
    pub end: NodeId,
    /// The whole tree, nodes in insertion order.
    pub tree: Tree,
    /// What propagation did.
    pub stats: PushStats,
    /// The plan: the tree path to [`PlanResult::end`], shortcut where one
    /// straight push reaches further along it. Starts at the start pose.
    pub steps: Vec<PlanStep>,
}

/// One edge of a plan: a constant twist held for unit time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanStep {
    /// Configuration reached.
    pub pose: Pose,
    /// Pusher and twist of the edge into it; `None` for the start.
    pub push: Option<Push>,
}

/// One continuous push of a plan: consecutive edges with one pusher.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanPush {
    /// Pusher index.
    pub pusher: usize,
    /// Configuration where the push starts.
    pub from: Pose,
    /// Configuration where it ends.
    pub to: Pose,
    /// Body twist of each unit-time edge of the push, in order.
    pub twists: Vec<Twist>,
}

impl PlanResult {
    /// Cost of the plan (DESIGN §4 edge costs over [`PlanResult::steps`]).
    pub fn cost(&self) -> f64 {
        let mut prev = None;
        let mut cost = 0.0;
        for p in self.steps.iter().filter_map(|s| s.push) {
            cost += edge_cost(prev, p.pusher);
            prev = Some(p.pusher);
        }
        cost
    }

    /// The plan as continuous pushes (consecutive edges with one pusher).
    pub fn pushes(&self) -> Vec<PlanPush> {
        let mut out: Vec<PlanPush> = Vec::new();
        for w in self.steps.windows(2) {
            let Some(push) = w[1].push else { continue };
            match out.last_mut() {
                Some(p) if p.pusher == push.pusher => {
                    p.to = w[1].pose;
                    p.twists.push(push.twist);
                }
                _ => out.push(PlanPush {
                    pusher: push.pusher,
                    from: w[0].pose,
                    to: w[1].pose,
                    twists: vec![push.twist],
                }),
            }
        }
        out
    }
}

/// Edge cost (DESIGN §4): 0.1 when the pusher stays the same, 1 on a switch
/// (the first push counts as a switch).
pub(crate) fn edge_cost(incoming: Option<usize>, pusher: usize) -> f64 {
    if incoming == Some(pusher) { 0.1 } else { 1.0 }
}

pub(crate) fn within(q: &Pose, goal: &Pose, tol: &Pose) -> bool {
    (q.x - goal.x).abs() <= tol.x
        && (q.z - goal.z).abs() <= tol.z
        && (q.theta - goal.theta).abs() <= tol.theta
}

/// T-RRT's transition test with adaptive temperature.
struct Transition {
    temperature: f64,
    fails: u32,
}

impl Transition {
    const MAX_FAILS: u32 = 10;
    const RATE: f64 = 2.0;

    fn test<R: Rng>(&mut self, from_cost: f64, to_cost: f64, rng: &mut R) -> bool {
        if to_cost <= from_cost {
            return true;
        }
        if rng.random::<f64>() < (-(to_cost - from_cost) / self.temperature).exp() {
            self.temperature /= Self::RATE;
            self.fails = 0;
            true
        } else {
            self.fails += 1;
            if self.fails > Self::MAX_FAILS {
                self.temperature *= Self::RATE;
                self.fails = 0;
            }
            false
        }
    }
}

/// Plan the scenario's task. `should_stop(iteration)` is asked every
/// iteration (a time budget); the iteration budget is in `config`.
pub fn plan(
    scenario: &Scenario,
    config: &PlannerConfig,
    should_stop: &mut dyn FnMut(usize) -> bool,
) -> Result<PlanResult, PlanError> {
    let task = scenario.task;
    let start_grasp = scenario.grasp_at(&task.start, config.grip);
    if !start_grasp.holds() {
        return Err(PlanError::Slips {
            grip: config.grip,
            min_grip: start_grasp.min_grip_to_hold(),
        });
    }
    let metric = Metric {
        length: scenario.object.characteristic_length(),
    };
    let ctx = StepContext::new(scenario, config.grip, metric, config.step);
    let root = Node {
        pose: task.start,
        parent: None,
        pusher: None,
        twist: Twist::default(),
        cost: 0.0,
        cones: OnceCell::new(),
    };
    let mut tree = Tree::new(root, metric);
    let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
    let mut stats = PushStats::default();
    let mut transition = Transition {
        temperature: config.step,
        fails: 0,
    };
    let goal_cost = |q: &Pose| metric.distance(q, &task.goal);
    let (lo, hi) = sample_box(scenario);
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    // The start may already be there, or one straight push away (the paper's
    // high-friction square: the wanted twist is in the side pusher's cone).
    let propagation = config.propagation;
    let mut best_goal: Option<NodeId> = within(&task.start, &task.goal, &task.tolerance)
        .then_some(0)
        .or_else(|| connect::connect_goal(&mut tree, &ctx, 0, propagation, &mut rng, &mut stats));
    let mut near = Vec::new();
    let deterministic = config.propagation == Propagation::MotionCone;
    let mut goal_spent: Vec<bool> = Vec::new();
    let mut iterations = 0;
    while iterations < config.max_iterations
        && best_goal.is_none_or(|g| tree.nodes[g].cost > config.cost_threshold)
    {
        if should_stop(iterations) {
            break;
        }
        iterations += 1;
        let q_rand = if rng.random::<f64>() < config.goal_bias {
            task.goal
        } else {
            Pose::new(
                rng.random_range(lo.x..=hi.x),
                rng.random_range(lo.z..=hi.z),
                rng.random_range(lo.theta..=hi.theta),
            )
        };
        let to_goal = q_rand == task.goal;
        // Motion-cone propagation is deterministic: a goal step from a node
        // that has already taken one would only repeat it (the same push,
        // refused again or duplicating a node). So a goal sample goes to the
        // nearest node that has not yet stepped toward the goal; the random
        // rejection check gets a new draw each time and keeps the plain
        // nearest node.
        goal_spent.resize(tree.nodes.len(), false);
        let parent = if to_goal && deterministic {
            match tree.nearest_where(&q_rand, |i| !goal_spent[i]) {
                Some(p) => p,
                None => continue,
            }
        } else {
            tree.nearest(&q_rand)
        };
        if to_goal {
            goal_spent[parent] = true;
        }
        let q_parent = tree.nodes[parent].pose;
        let d = metric.distance(&q_parent, &q_rand);
        if d < 1e-9 {
            continue;
        }
        let f = (config.step / d).min(1.0);
        let q_sample = Pose::new(
            q_parent.x + (q_rand.x - q_parent.x) * f,
            q_parent.z + (q_rand.z - q_parent.z) * f,
            q_parent.theta + (q_rand.theta - q_parent.theta) * f,
        );
        let parent_cost = goal_cost(&q_parent);
        if !transition.test(parent_cost, goal_cost(&q_sample), &mut rng) {
            stats.refused_sample += 1;
            continue;
        }
        let wanted = q_parent.twist_to(&q_sample, at, com);
        let propagation = config.propagation;
        let push = ctx.propagate(propagation, &tree.nodes[parent], wanted, &mut rng, &mut stats);
        let Some(mut push) = push else { continue };
        if to_goal {
            // Toward the goal, stop where the push passes closest to it: a
            // unit step is the most a step may move, and overshooting the
            // tolerance box would waste the goal sample.
            push.twist = push.twist * connect::closest_fraction(&ctx, &q_parent, push.twist, 8);
        }
        let q_new = q_parent.integrate(push.twist, 1.0, at, com);
        if !transition.test(parent_cost, goal_cost(&q_new), &mut rng) {
            stats.refused_uphill += 1;
            continue;
        }
        match ctx.feasibility(&q_parent, push.pusher, push.twist) {
            Ok(()) => {}
            Err(Infeasible::Slips) => {
                stats.refused_slip += 1;
                continue;
            }
            Err(Infeasible::LosesGrasp) => {
                stats.refused_grasp += 1;
                continue;
            }
        }
        // RRT*: the cheapest feasible parent among the neighbours.
        let mut best = (
            parent,
            push.pusher,
            push.twist,
            tree.nodes[parent].cost + edge_cost(tree.nodes[parent].pusher, push.pusher),
        );
        tree.near(&q_new, config.radius, &mut near);
        for &n in &near {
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
            cones: OnceCell::new(),
        });
        // Rewire neighbours through the new node, keeping their pusher so the
        // edge costs below them stay valid.
        for &n in &near {
            let node = &tree.nodes[n];
            let Some(p) = node.pusher else { continue };
            let c = tree.nodes[id].cost + edge_cost(Some(best.1), p);
            if c >= node.cost - 1e-12 || tree.is_ancestor(n, id) {
                continue;
            }
            let v = q_new.twist_to(&node.pose, at, com);
            if ctx.feasible(&q_new, p, v) {
                tree.reparent(n, id, v, c);
            }
        }
        // Reached the goal, or can one straight push take it there?
        let goal_id = within(&q_new, &task.goal, &task.tolerance)
            .then_some(id)
            .or_else(|| connect::connect_goal(&mut tree, &ctx, id, propagation, &mut rng, &mut stats));
        if let Some(g) = goal_id
            && best_goal.is_none_or(|b| tree.nodes[g].cost < tree.nodes[b].cost)
        {
            best_goal = Some(g);
        }
    }
    let found = best_goal.is_some();
    let end = match best_goal {
        Some(g) => g,
        None => (0..tree.nodes.len())
            .min_by(|&a, &b| goal_cost(&tree.nodes[a].pose).total_cmp(&goal_cost(&tree.nodes[b].pose)))
            .unwrap_or(0),
    };
    let steps = shortcut::shortcut(&tree, &ctx, end);
    Ok(PlanResult {
        found,
        iterations,
        end,
        tree,
        stats,
        steps,
    })
}

/// Where to sample configurations: every `(X, Z)` that can put the finger
/// centre on the object at some angle (a box of the object's reach around
/// the grasp point), and θ within 60° beyond the start–goal range.
fn sample_box(s: &Scenario) -> (Pose, Pose) {
    let reach = s
        .object
        .polygon
        .vertices()
        .iter()
        .map(|v| (v - s.grasp.at).norm())
        .fold(0.0, f64::max);
    let (a, b) = (s.task.start.theta, s.task.goal.theta);
    let margin = 60f64.to_radians();
    (
        Pose::new(-reach, -reach, a.min(b) - margin),
        Pose::new(reach, reach, a.max(b) + margin),
    )
}
