//! The planner's tree of configurations, with nearest-neighbour queries.
//!
//! Neighbours are found by a linear scan over a flat array of scaled
//! coordinates `[X, Z, L·θ]`. At the sizes a regrasp tree reaches (hundreds
//! to a few thousand nodes) the scan is a few microseconds, allocation-free
//! for the nearest query, cache-friendly and immune to the degenerate inputs
//! that trouble bucketed k-d trees (many nodes sharing θ = 0 exactly, which
//! pure translations produce). It is written by hand because it is tiny and
//! hot; swap in a k-d tree if trees grow past ~10⁴ nodes.

use super::within;
use crate::kinematics::Pose;
use crate::motion_cone::MotionCone;
use crate::spatial::Twist;
use std::cell::OnceCell;

/// Index of a node in the tree.
pub type NodeId = usize;

/// How a node's incoming edge was found (DESIGN §4): what the viewer marks
/// on the tree and on the plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reached {
    /// The root: the start.
    Start,
    /// The wanted twist toward the sample (or the goal) stuck as it was: it
    /// lies in a pusher's motion cone.
    Inside,
    /// Motion cone: it did not, so the push is a twist on the chosen
    /// pusher's exact cone, the closest to the wanted one, pulled inside.
    Projected,
    /// Baseline: it did not, so the push is the random sample around it
    /// that passed the exact test.
    Sampled,
    /// A straight push between two poses: the finish's push to the goal, or
    /// RRT*'s cheaper parent or rewiring.
    Straight,
}

impl Reached {
    /// How a push of twist `held` was found by an offer toward `wanted`:
    /// along it, or else projected (motion cone) or sampled (baseline).
    pub(super) fn of(held: Twist, wanted: Twist, motion_cone: bool) -> Self {
        let along = held
            .normalized()
            .zip(wanted.normalized())
            .is_some_and(|(a, b)| (a - b).norm() < 1e-9);
        match (along, motion_cone) {
            (true, _) => Self::Inside,
            (false, true) => Self::Projected,
            (false, false) => Self::Sampled,
        }
    }
}

/// One configuration of the tree.
#[derive(Debug, Clone)]
pub struct Node {
    /// The configuration.
    pub pose: Pose,
    /// Parent node; `None` for the root.
    pub parent: Option<NodeId>,
    /// Pusher of the incoming edge; `None` for the root.
    pub pusher: Option<usize>,
    /// Constant body twist of the incoming edge, held for unit time (SI).
    pub twist: Twist,
    /// Path cost from the root (DESIGN §4: 0.1 same pusher, 1 on a switch).
    pub cost: f64,
    /// How the incoming edge was found.
    pub reached: Reached,
    /// The twist the extension wanted for the incoming edge (toward its
    /// sample or the goal, slid along the outline), before it was projected
    /// onto a cone or replaced by a sample; the edge's own twist when it
    /// was used as wanted or the edge is straight; zero for the root.
    pub wanted: Twist,
    /// Polyhedral cone of each pusher at this node; `None` where the grasp
    /// cannot hold the object. Filled on first use
    /// ([`StepContext::cones`](super::StepContext::cones)).
    pub cones: OnceCell<Vec<Option<MotionCone>>>,
}

/// The weighted configuration-space metric (DESIGN §4): Euclidean in
/// `(X, Z, L·θ)`, so that a rotation of θ rad weighs like a slide of `L·θ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Metric {
    /// Length (m) that converts radians to metres.
    pub length: f64,
}

impl Metric {
    /// Scaled coordinates of a pose.
    #[inline]
    pub fn point(&self, q: &Pose) -> [f64; 3] {
        [q.x, q.z, q.theta * self.length]
    }

    /// Distance between two poses (m).
    #[inline]
    pub fn distance(&self, a: &Pose, b: &Pose) -> f64 {
        let (p, q) = (self.point(a), self.point(b));
        ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
    }

    /// How near `q` comes to `target` for a finish: whether it is within
    /// `tolerance` of it (when one is given), and the distance. Compared
    /// by [`closer`].
    #[inline]
    pub(super) fn approach(&self, q: &Pose, target: &Pose, tolerance: Option<&Pose>) -> (bool, f64) {
        (
            tolerance.is_some_and(|t| within(q, target, t)),
            self.distance(q, target),
        )
    }
}

/// Whether approach `a` beats `b` ([`Metric::approach`]): a point within
/// the tolerance beats any point outside it, else the nearer wins. Without
/// this a finish stops where it passes nearest the goal's centre, and a
/// push that enters the tolerance box only past that point (a slide whose
/// turn grows, near the goal) is never taken: a replan then finds no plan
/// from a pose just outside the box (the U channel's draw 18, DESIGN §4.1).
#[inline]
pub(super) fn closer(a: (bool, f64), b: (bool, f64)) -> bool {
    (a.0 && !b.0) || (a.0 == b.0 && a.1 < b.1)
}

/// The tree: nodes in insertion order plus their scaled coordinates.
#[derive(Debug, Clone)]
pub struct Tree {
    /// Nodes in insertion order (the root first).
    pub nodes: Vec<Node>,
    points: Vec<[f64; 3]>,
    children: Vec<Vec<NodeId>>,
    metric: Metric,
}

fn dist2(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

impl Tree {
    /// A tree holding only `root`.
    pub fn new(root: Node, metric: Metric) -> Self {
        let points = vec![metric.point(&root.pose)];
        Self {
            nodes: vec![root],
            points,
            children: vec![Vec::new()],
            metric,
        }
    }

    /// Add a node (its `parent` must already be in the tree).
    pub fn add(&mut self, node: Node) -> NodeId {
        let id = self.nodes.len();
        if let Some(p) = node.parent {
            self.children[p].push(id);
        }
        self.points.push(self.metric.point(&node.pose));
        self.nodes.push(node);
        self.children.push(Vec::new());
        id
    }

    /// The node nearest to `q`.
    pub fn nearest(&self, q: &Pose) -> NodeId {
        let p = self.metric.point(q);
        let mut best = (f64::INFINITY, 0);
        for (i, x) in self.points.iter().enumerate() {
            let d = dist2(x, &p);
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    /// Distance (m) from `q` to the nearest node.
    pub fn nearest_distance(&self, q: &Pose) -> f64 {
        let p = self.metric.point(q);
        self.points
            .iter()
            .map(|x| dist2(x, &p))
            .fold(f64::INFINITY, f64::min)
            .sqrt()
    }

    /// The node nearest to `q` among those `keep` accepts; `None` when it
    /// accepts none.
    pub fn nearest_where(&self, q: &Pose, keep: impl Fn(NodeId) -> bool) -> Option<NodeId> {
        let p = self.metric.point(q);
        let mut best: Option<(f64, NodeId)> = None;
        for (i, x) in self.points.iter().enumerate() {
            let d = dist2(x, &p);
            if best.is_none_or(|(b, _)| d < b) && keep(i) {
                best = Some((d, i));
            }
        }
        best.map(|(_, i)| i)
    }

    /// Nodes within `radius` (m) of `q`, written to `out`.
    pub fn near(&self, q: &Pose, radius: f64, out: &mut Vec<NodeId>) {
        out.clear();
        let p = self.metric.point(q);
        let r2 = radius * radius;
        out.extend(
            self.points
                .iter()
                .enumerate()
                .filter(|(_, x)| dist2(x, &p) <= r2)
                .map(|(i, _)| i),
        );
    }

    /// Give `child` a new parent, pusher and twist; shift the cost of its
    /// whole subtree by the change. The caller keeps the pusher of `child`
    /// unchanged, so the edge costs below it stay valid.
    pub fn reparent(&mut self, child: NodeId, parent: NodeId, twist: Twist, cost: f64) {
        if let Some(old) = self.nodes[child].parent {
            self.children[old].retain(|&c| c != child);
        }
        self.children[parent].push(child);
        let delta = cost - self.nodes[child].cost;
        let node = &mut self.nodes[child];
        node.parent = Some(parent);
        node.twist = twist;
        node.reached = Reached::Straight;
        node.wanted = twist;
        let mut stack = vec![child];
        while let Some(n) = stack.pop() {
            self.nodes[n].cost += delta;
            stack.extend(self.children[n].iter().copied());
        }
    }

    /// True when `a` is `b` or one of its ancestors.
    pub fn is_ancestor(&self, a: NodeId, mut b: NodeId) -> bool {
        loop {
            if a == b {
                return true;
            }
            match self.nodes[b].parent {
                Some(p) => b = p,
                None => return false,
            }
        }
    }

    /// Node ids from the root to `id`.
    pub fn path_to(&self, id: NodeId) -> Vec<NodeId> {
        let mut path = vec![id];
        let mut cur = id;
        while let Some(p) = self.nodes[cur].parent {
            path.push(p);
            cur = p;
        }
        path.reverse();
        path
    }
}
