//! In-hand regrasp planning: T-RRT* over configurations `(X, Z, θ)` with
//! motion-cone propagation (the paper's Algorithm 1, DESIGN §4), and the
//! rejection-check baseline it is compared against.
//!
//! Deterministic for a seed: randomness comes only from a seeded ChaCha
//! generator, and the time budget is the caller's `should_stop`, so a budget
//! in iterations reproduces exactly (and the core needs no clock on wasm).

mod boundary;
mod connect;
mod feasibility;
mod push;
pub mod route;
mod sample;
mod search;
mod shortcut;
mod slide;
mod support;
mod switch;
mod transition;
mod tree;

pub use feasibility::{FEASIBLE_MARGIN, FeasibilityMemo, Infeasible};
pub use push::{Propagation, Push, PushStats, StepContext};
pub use search::{Planner, plan};
pub use switch::SwitchAt;
pub use tree::{Metric, Node, NodeId, Reached, Tree};

use crate::kinematics::Pose;
use crate::robust::Uncertainty;
use crate::scenario::Scenario;
use crate::spatial::Twist;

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
    /// `Some(box)`: plan robustly (DESIGN §3.7, §4): every stick test the
    /// planner makes — the feasibility grid of every edge, the propagation's
    /// inside test and its candidate twists, the finish — asks that the push
    /// stick for every friction, grip and mass in the box, by the two-corner
    /// test. `None`: the nominal exact test (§3.4).
    pub robust: Option<Uncertainty>,
    /// Ask every push to be *certain* (DESIGN §3.8, §4): wherever the
    /// planner tests that a push sticks (the same places as `robust`), it
    /// also asks that sticking be the push's only consistent outcome — no
    /// riding along, sliding or pivoting. With `robust`, at both corners.
    pub certain: bool,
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
            robust: None,
            certain: false,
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
    /// Robust planning: the box's weak corner (DESIGN §3.7) does not hold
    /// the object at the start.
    #[error(
        "the box's weak corner does not hold the object at the start: it needs a nominal grip of at least {min_grip:.3} N, not {grip:.3} N"
    )]
    BoxSlips {
        /// Grip given (N).
        grip: f64,
        /// Nominal grip the weak corner needs (N).
        min_grip: f64,
    },
    /// Robust planning: a pusher's cone at its lowest friction is
    /// degenerate (not for a loaded scenario: it is a subset of a cone the
    /// loader accepted).
    #[error("a pusher's cone at its lowest friction is degenerate: {0}")]
    Degenerate(String),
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
    /// The scenario's pusher names, by index, so a plan names its pushers
    /// without the scenario at hand.
    pub pusher_names: Vec<String>,
}

/// One edge of a plan: a constant twist held for unit time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanStep {
    /// Configuration reached.
    pub pose: Pose,
    /// Pusher and twist of the edge into it; `None` for the start.
    pub push: Option<Push>,
}

/// How one step of a plan was found ([`PlanResult::origins`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepOrigin {
    /// As wanted, projected, sampled or straight.
    pub reached: Reached,
    /// The twist that was wanted for the step (SI, at the COM in object
    /// axes); the step's own twist unless it was projected or sampled.
    pub wanted: Twist,
}

/// One continuous push of a plan: consecutive edges with one pusher.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanPush {
    /// Pusher index.
    pub pusher: usize,
    /// Pusher name (`left`, `bottom`, …).
    pub name: String,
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

    /// Per step of the plan, how its push was found and what was wanted
    /// ([`StepOrigin`]); [`Reached::Start`] for the first. A step that is
    /// the tree's own edge into its pose (from the same pose, by the same
    /// pusher and twist) says how the tree found that edge; a step the
    /// shortcut made (one straight push over several tree edges, or from
    /// another pose) is [`Reached::Straight`], wanted as it was pushed.
    pub fn origins(&self) -> Vec<StepOrigin> {
        let start = StepOrigin {
            reached: Reached::Start,
            wanted: Twist::default(),
        };
        let mut out = vec![start; self.steps.len().min(1)];
        for w in self.steps.windows(2) {
            let Some(push) = w[1].push else {
                out.push(start);
                continue;
            };
            let own = self.tree.nodes.iter().find(|n| {
                n.pose == w[1].pose
                    && n.pusher == Some(push.pusher)
                    && n.twist == push.twist
                    && n.parent.is_some_and(|p| self.tree.nodes[p].pose == w[0].pose)
            });
            out.push(match own {
                Some(n) => StepOrigin {
                    reached: n.reached,
                    wanted: n.wanted,
                },
                None => StepOrigin {
                    reached: Reached::Straight,
                    wanted: push.twist,
                },
            });
        }
        out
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
                    name: self.pusher_names.get(push.pusher).cloned().unwrap_or_default(),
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
