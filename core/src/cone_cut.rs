//! A motion cone cut by a plane of constant ω, as closed polylines
//! (DESIGN §3.9 "Cuts at one ω").
//!
//! A cone is a set of twist *directions*; the plane `ω = W` of twist space
//! meets each direction with `ω/W > 0` once, so the cut is a region of the
//! `(v_x, v_z)` plane — at `W = 0` the sectors through the apex, elsewhere a
//! conic-section-like region, neither necessarily convex nor connected. Its
//! boundary is known only implicitly, as the place where a verdict (the
//! exact stick test, the polyhedral cone's membership, the robust or the
//! certainty test) changes, so [`Cut::trace`] finds it by root-finding:
//!
//! 1. the verdict at the vertices of a square grid over the window (a disc
//!    or a rectangle of the plane), with the window's outside counted as
//!    "no", so every boundary closes;
//! 2. on each grid edge whose two ends disagree, bisection along the edge
//!    until the two bracketing twists are within [`DIRECTION_TOL`] of each
//!    other in direction (the view's metric `(v_x, v_z, ω L)`, DESIGN §2);
//!    where the edge leaves the window, the window's border point is exact;
//! 3. the crossings joined cell by cell (marching squares, a saddle decided
//!    by the verdict at the cell's centre) into closed loops with the inside
//!    on the left: outer boundaries counter-clockwise, holes clockwise;
//! 4. each chord refined where the curve bends: the boundary is found again
//!    by bisection along the chord's normal through its midpoint, and kept
//!    when it lies further than [`BEND_TOL`] of the window from the chord.
//!
//! Every vertex is thus on the boundary to within [`DIRECTION_TOL`] of
//! direction (or on the window's border), and the polyline follows the
//! curve to [`BEND_TOL`]. The polyhedral cone's cut is a polygon and comes
//! out the same way: its straight edges need no refinement, its corners are
//! approached by it. Features thinner than a grid cell can be missed; the
//! grid is the caller's choice.

use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::motion_cone::MotionCone;
use crate::outcome::{self, Contact};
use crate::robust::RobustGrasp;
use crate::spatial::Twist;
use crate::stick::sticks;
use std::collections::{HashMap, HashSet};
use std::f64::consts::TAU;

/// Largest angle (rad) between a boundary vertex and a direction on the
/// other side of the boundary: 0.005°, half the 0.01° DESIGN §3.9 promises.
pub const DIRECTION_TOL: f64 = 0.005 * std::f64::consts::PI / 180.0;
/// Largest distance of the exact boundary from a chord of the polyline, as
/// a share of the window's width (0.1 px on a 1000 px picture).
pub const BEND_TOL: f64 = 1e-4;
/// Angle (rad) either side of a seed direction at which a ray is added.
const SEED_SPREAD: f64 = 0.01 * std::f64::consts::PI / 180.0;

/// The polar grid a trace starts from: rays from the plane's origin (the
/// twist `(0, 0, ω)`, or the apex at ω = 0) and rings around it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Grid {
    /// Rays, evenly in angle.
    pub rays: usize,
    /// Rings out to the window's furthest point.
    pub rings: usize,
}

/// The default grid: a ray every ⅔°, 64 rings (some 35 000 verdicts; a
/// cut costs a few ms, docs/BENCHMARKS.md).
pub const GRID: Grid = Grid { rays: 540, rings: 64 };
/// The not-certain test's grid: a ray every degree, 48 rings (it costs
/// some 80 stick tests a point inside the cone).
pub const CERTAIN_GRID: Grid = Grid { rays: 360, rings: 48 };
/// Deepest halving of one chord.
const MAX_DEPTH: u32 = 12;

/// The plane `ω = omega` of twist space (SI: rad/s), with the length `L`
/// (m) that weighs rotation in the direction metric (DESIGN §2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    /// ω of the plane (rad/s).
    pub omega: f64,
    /// The object's radius of gyration (m), `Object::characteristic_length`.
    pub length: f64,
}

impl Plane {
    /// The twist at plane point `p = (v_x, v_z)` (m/s).
    pub fn twist(&self, p: [f64; 2]) -> Twist {
        Twist::new(p[0], p[1], self.omega)
    }

    /// Angle (rad) between the directions of plane points `a` and `b` in
    /// the view's metric; 0 when either is the zero twist.
    pub fn angle(&self, a: [f64; 2], b: [f64; 2]) -> f64 {
        let w = self.omega * self.length;
        let (u, v) = ([a[0], a[1], w], [b[0], b[1], w]);
        let dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
        let cross = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let sin = (cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]).sqrt();
        if sin == 0.0 && dot == 0.0 {
            0.0
        } else {
            sin.atan2(dot)
        }
    }
}

/// The part of the plane a cut is taken over (m/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Window {
    /// The disc `|(v_x, v_z)| ≤ radius` (the viewer's slice).
    Disc {
        /// Radius (m/s), positive.
        radius: f64,
    },
    /// The rectangle `min ≤ (v_x, v_z) ≤ max` (`mcone plot cone`).
    Rect {
        /// Lower-left corner (m/s).
        min: [f64; 2],
        /// Upper-right corner (m/s).
        max: [f64; 2],
    },
}

impl Window {
    /// Bounding box `(min, max)`.
    fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        match *self {
            Self::Disc { radius } => ([-radius, -radius], [radius, radius]),
            Self::Rect { min, max } => (min, max),
        }
    }

    /// Width of the bounding box (m/s).
    pub fn width(&self) -> f64 {
        let (a, b) = self.bounds();
        (b[0] - a[0]).max(b[1] - a[1])
    }

    /// Distance of the window's furthest point from the origin (m/s).
    fn reach(&self) -> f64 {
        let (a, b) = self.bounds();
        a[0].abs().max(b[0].abs()).hypot(a[1].abs().max(b[1].abs()))
    }

    /// Area of the window (m²/s²).
    pub fn area(&self) -> f64 {
        match *self {
            Self::Disc { radius } => std::f64::consts::PI * radius * radius,
            Self::Rect { min, max } => (max[0] - min[0]) * (max[1] - min[1]),
        }
    }

    /// Whether `p` is in the (closed) window, up to rounding.
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let eps = 1e-12 * self.width();
        match *self {
            Self::Disc { radius } => p[0].hypot(p[1]) <= radius + eps,
            Self::Rect { min, max } => {
                (min[0] - eps..=max[0] + eps).contains(&p[0]) && (min[1] - eps..=max[1] + eps).contains(&p[1])
            }
        }
    }

    /// Where the segment from `a` (inside) to `b` (outside) leaves the
    /// window: exact, since the window is convex.
    fn exit(&self, a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
        let d = [b[0] - a[0], b[1] - a[1]];
        let s = match *self {
            Self::Disc { radius } => {
                // |a + s d| = radius, the root in [0, 1].
                let (qa, qb) = (d[0] * d[0] + d[1] * d[1], a[0] * d[0] + a[1] * d[1]);
                let qc = a[0] * a[0] + a[1] * a[1] - radius * radius;
                let disc = (qb * qb - qa * qc).max(0.0);
                if qa > 0.0 { (-qb + disc.sqrt()) / qa } else { 0.0 }
            }
            Self::Rect { min, max } => {
                let mut s: f64 = 1.0;
                for k in 0..2 {
                    if d[k] > 0.0 {
                        s = s.min((max[k] - a[k]) / d[k]);
                    } else if d[k] < 0.0 {
                        s = s.min((min[k] - a[k]) / d[k]);
                    }
                }
                s
            }
        }
        .clamp(0.0, 1.0);
        let mut p = [a[0] + s * d[0], a[1] + s * d[1]];
        if let Self::Rect { min, max } = *self {
            p = [p[0].clamp(min[0], max[0]), p[1].clamp(min[1], max[1])];
        }
        p
    }
}

/// One connected piece of a cut: an outer boundary and its holes.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Piece {
    /// Counter-clockwise, not repeating its first point.
    pub outer: Vec<[f64; 2]>,
    /// Clockwise, each inside `outer`.
    pub holes: Vec<Vec<[f64; 2]>>,
}

/// A region of the plane `ω = const` bounded by closed polylines (m/s).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cut {
    /// Closed loops (the last point joins the first), the inside on the
    /// left: outer boundaries counter-clockwise, holes clockwise.
    pub loops: Vec<Vec<[f64; 2]>>,
}

/// Twice the signed area of a closed loop (shoelace).
fn twice_area(l: &[[f64; 2]]) -> f64 {
    let n = l.len();
    (0..n)
        .map(|i| {
            let (a, b) = (l[i], l[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

/// Whether `p` is inside the closed loop `l` (crossing parity).
fn in_loop(l: &[[f64; 2]], p: [f64; 2]) -> bool {
    let n = l.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (l[i], l[(i + 1) % n]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

impl Cut {
    /// True when nothing of the window is inside.
    pub fn is_empty(&self) -> bool {
        self.loops.is_empty()
    }

    /// Area inside (m²/s²): the loops' signed areas summed, so holes count
    /// against their outer boundary.
    pub fn area(&self) -> f64 {
        self.loops
            .iter()
            .map(|l| twice_area(l) / 2.0)
            .sum::<f64>()
            .max(0.0)
    }

    /// Whether plane point `p` is inside the polylines (crossing parity).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        self.loops.iter().filter(|l| in_loop(l, p)).count() % 2 == 1
    }

    /// The stretches of the line `p + t d` inside the cut, as parameter
    /// intervals `[t0, t1]` in increasing order (crossing parity along the
    /// line): what a picture hatches along, and what areas are summed from.
    pub fn spans(&self, p: [f64; 2], d: [f64; 2]) -> Vec<[f64; 2]> {
        let mut ts = Vec::new();
        // Each edge a → b meets the line where cross(d, x − p) changes sign;
        // the half-open test counts a vertex on the line once.
        let side = |x: [f64; 2]| d[0] * (x[1] - p[1]) - d[1] * (x[0] - p[0]);
        let dd = d[0] * d[0] + d[1] * d[1];
        for l in &self.loops {
            for k in 0..l.len() {
                let (a, b) = (l[k], l[(k + 1) % l.len()]);
                let (sa, sb) = (side(a), side(b));
                if (sa > 0.0) != (sb > 0.0) {
                    let u = sa / (sa - sb);
                    let x = [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])];
                    ts.push(((x[0] - p[0]) * d[0] + (x[1] - p[1]) * d[1]) / dd);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
    }

    /// The loops grouped into pieces: each clockwise loop (a hole) under the
    /// smallest counter-clockwise loop around it, for a filler that wants
    /// outer rings with their holes (earcut, a path with `evenodd`).
    pub fn pieces(&self) -> Vec<Piece> {
        let mut outers: Vec<(f64, Piece)> = Vec::new();
        let mut holes = Vec::new();
        for l in &self.loops {
            let a = twice_area(l);
            if a >= 0.0 {
                outers.push((
                    a,
                    Piece {
                        outer: l.clone(),
                        holes: Vec::new(),
                    },
                ));
            } else {
                holes.push(l);
            }
        }
        for h in holes {
            let home = outers
                .iter_mut()
                .filter(|(_, p)| in_loop(&p.outer, h[0]))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((_, p)) = home {
                p.holes.push(h.clone());
            }
        }
        outers.into_iter().map(|(_, p)| p).collect()
    }

    /// The cut of the set `inside` (a verdict on a twist) by `plane` over
    /// `window`, starting from `grid` (module docs). `seeds` are twist
    /// directions near which thin parts may lie (a cone's edges): a ray is
    /// added either side of each one's angle in the plane. The zero twist
    /// counts as outside.
    pub fn trace(
        plane: &Plane,
        window: &Window,
        grid: Grid,
        seeds: &[Twist],
        inside: impl Fn(Twist) -> bool,
    ) -> Self {
        // A direction's angle in the plane: where it meets the plane (ω of
        // its sign), or, at the opposite sign, half a turn round.
        let angles: Vec<f64> = seeds
            .iter()
            .flat_map(|e| {
                let a = e.0.y.atan2(e.0.x);
                [a, a + std::f64::consts::PI]
            })
            .collect();
        Tracer {
            plane: *plane,
            window: *window,
            inside: &inside,
            tol: BEND_TOL * window.width(),
            spike: 2.0 * window.reach() / grid.rings.max(2) as f64,
        }
        .run(grid, &angles)
    }
}

/// The state of one trace.
struct Tracer<'a> {
    plane: Plane,
    window: Window,
    inside: &'a dyn Fn(Twist) -> bool,
    /// Chord tolerance (m/s).
    tol: f64,
    /// How far beyond a chord the boundary is looked for (m/s): two rings'
    /// spacing, so that the tip of a spike the rings cut across is
    /// followed out.
    spike: f64,
}

/// A grid edge: its first end (ray, ring) and whether it runs outward
/// along the ray (else to the next ray on the ring).
type Edge = (usize, usize, bool);

impl Tracer<'_> {
    /// The verdict at plane point `p`: in the window, not the zero twist,
    /// and inside the set.
    fn at(&self, p: [f64; 2]) -> bool {
        let zero = p[0] == 0.0 && p[1] == 0.0 && self.plane.omega == 0.0;
        self.window.contains(p) && !zero && (self.inside)(self.plane.twist(p))
    }

    /// The boundary point between `a` (inside) and `b` (outside).
    fn crossing(&self, a: [f64; 2], mut b: [f64; 2]) -> [f64; 2] {
        // At ω = 0 the direction is constant along a ray from the apex, so a
        // change toward the apex is the apex itself.
        if self.plane.omega == 0.0 && b == [0.0, 0.0] {
            return b;
        }
        if !self.window.contains(b) {
            let c = self.window.exit(a, b);
            if self.at(c) {
                return c;
            }
            b = c;
        }
        let mut a = a;
        // Stop at the direction tolerance, or where the plane points are
        // closer than rounding lets bisection go (next to the apex at ω = 0).
        let floor = 1e-12 * self.window.width();
        for _ in 0..200 {
            let gap = (a[0] - b[0]).hypot(a[1] - b[1]);
            if self.plane.angle(a, b) <= DIRECTION_TOL || gap <= floor {
                break;
            }
            let m = [0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1])];
            if self.at(m) {
                a = m;
            } else {
                b = m;
            }
        }
        a
    }

    fn run(&self, grid: Grid, seeds: &[f64]) -> Cut {
        // Rays evenly in angle, plus a ray either side of each seed (not on
        // it: on an edge both cones share, the two verdicts are rounding).
        let mut angles: Vec<f64> = (0..grid.rays.max(8))
            .map(|k| k as f64 * TAU / grid.rays.max(8) as f64)
            .collect();
        for &s in seeds.iter().filter(|s| s.is_finite()) {
            for d in [-SEED_SPREAD, SEED_SPREAD] {
                angles.push((s + d).rem_euclid(TAU));
            }
        }
        angles.sort_by(f64::total_cmp);
        angles.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let directions: Vec<[f64; 2]> = angles.iter().map(|a| [a.cos(), a.sin()]).collect();
        let nr = directions.len();
        let rings = grid.rings.max(2);
        let dt = self.window.reach() / rings as f64;
        // Ring `rings + 1` lies beyond the window: all outside, so every
        // loop closes inside the grid.
        let nt = rings + 1;
        let point = |i: usize, j: usize| {
            let d = directions[i % nr];
            [d[0] * j as f64 * dt, d[1] * j as f64 * dt]
        };
        let mut value = vec![false; nr * (nt + 1)];
        for j in 0..=nt {
            for i in 0..nr {
                value[j * nr + i] = self.at(point(i, j));
            }
        }
        // `i` is at most `nr` (the ray after the last is the first).
        let v = |i: usize, j: usize| value[j * nr + if i == nr { 0 } else { i }];
        let mut crossings: HashMap<Edge, [f64; 2]> = HashMap::new();
        let mut cross = |e: Edge| -> [f64; 2] {
            *crossings.entry(e).or_insert_with(|| {
                let (i, j, radial) = e;
                let (p, q) = if radial {
                    ((i, j), (i, j + 1))
                } else {
                    ((i, j), (i + 1, j))
                };
                let (a, b) = if v(p.0, p.1) { (p, q) } else { (q, p) };
                self.crossing(point(a.0, a.1), point(b.0, b.1))
            })
        };
        // Each segment runs from an exit (inside → outside, going round the
        // cell counter-clockwise in (angle, radius)) to an entry, so the
        // inside is on its left in (angle, radius). The map to the plane
        // turns orientation over (its Jacobian is −radius): each loop is
        // reversed below.
        let mut next: HashMap<Edge, Edge> = HashMap::new();
        for j in 0..nt {
            for i in 0..nr {
                let i1 = if i + 1 == nr { 0 } else { i + 1 };
                let corner = [v(i, j), v(i1, j), v(i1, j + 1), v(i, j + 1)];
                let side: [Edge; 4] = [(i, j, false), (i1, j, true), (i, j + 1, false), (i, j, true)];
                if corner.iter().all(|&c| c == corner[0]) {
                    continue;
                }
                // At most two exits and two entries (no allocation: this
                // runs for every cell of the grid).
                let (mut exits, mut n_exits) = ([0usize; 2], 0);
                let mut entry = 0;
                for k in 0..4 {
                    let (a, b) = (corner[k], corner[(k + 1) % 4]);
                    if a && !b {
                        exits[n_exits] = k;
                        n_exits += 1;
                    } else if !a && b {
                        entry = k;
                    }
                }
                match n_exits {
                    1 => {
                        next.insert(side[exits[0]], side[entry]);
                    }
                    2 => {
                        let (p, q) = (point(i, j), point(i1, j + 1));
                        let centre = self.at([0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])]);
                        for &k in &exits {
                            // A saddle: the centre joins the inside corners
                            // (each exit meets the next entry) or parts them.
                            let to = if centre { (k + 1) % 4 } else { (k + 3) % 4 };
                            next.insert(side[k], side[to]);
                        }
                    }
                    _ => {}
                }
            }
        }
        let mut starts: Vec<Edge> = next.keys().copied().collect();
        starts.sort_unstable();
        let mut seen = HashSet::new();
        let mut loops = Vec::new();
        for s in starts {
            if seen.contains(&s) {
                continue;
            }
            let mut edges = Vec::new();
            let mut e = s;
            while seen.insert(e) {
                edges.push(e);
                match next.get(&e) {
                    Some(&n) => e = n,
                    None => break,
                }
            }
            let points: Vec<[f64; 2]> = edges.into_iter().rev().map(&mut cross).collect();
            let l = self.refine(points);
            if l.len() >= 3 && twice_area(&l).abs() > 0.0 {
                loops.push(l);
            }
        }
        Cut { loops }
    }

    /// The closed loop `points` with points added where the boundary bends
    /// away from a chord.
    fn refine(&self, points: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
        let n = points.len();
        let mut out = Vec::with_capacity(2 * n);
        for k in 0..n {
            let (p, q) = (points[k], points[(k + 1) % n]);
            out.push(p);
            self.split(p, q, 0, &mut out);
        }
        // Bisection can land two crossings on one point (a corner of the
        // window, the apex): drop the repeats.
        out.dedup_by(|a, b| dist2(*a, *b) == 0.0);
        while out.len() > 1 && dist2(out[0], out[out.len() - 1]) == 0.0 {
            out.pop();
        }
        simplify(&out, self.tol / 2.0)
    }

    /// Points strictly between `p` and `q` where the boundary lies further
    /// than the tolerance from the chord, pushed onto `out` in order.
    fn split(&self, p: [f64; 2], q: [f64; 2], depth: u32, out: &mut Vec<[f64; 2]>) {
        let d = [q[0] - p[0], q[1] - p[1]];
        let len = d[0].hypot(d[1]);
        if depth >= MAX_DEPTH || len <= self.tol {
            return;
        }
        let m = [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])];
        // The inside is on the left, so the outward normal is on the right.
        let n = [d[1] / len, -d[0] / len];
        let Some(r) = self.boundary_near(m, n, len) else {
            return;
        };
        let off = ((r[0] - p[0]) * d[1] - (r[1] - p[1]) * d[0]).abs() / len;
        if off <= self.tol {
            return;
        }
        self.split(p, r, depth + 1, out);
        out.push(r);
        self.split(r, q, depth + 1, out);
    }

    /// The boundary crossed along the normal `n` through `m`, within `reach`.
    fn boundary_near(&self, m: [f64; 2], n: [f64; 2], reach: f64) -> Option<[f64; 2]> {
        let step = |t: f64| [m[0] + t * n[0], m[1] + t * n[1]];
        let here = self.at(m);
        let sign = if here { 1.0 } else { -1.0 };
        // Nearest first, doubling out to the chord's length: where boundaries
        // crowd (toward the apex at ω = 0) the first change of verdict is the
        // boundary the chord follows, not the next one.
        let mut t = self.tol / 4.0;
        while t <= reach.max(self.spike) {
            let there = step(sign * t);
            t *= 2.0;
            if self.at(there) != here {
                return Some(if here {
                    self.crossing(m, there)
                } else {
                    self.crossing(there, m)
                });
            }
        }
        None
    }
}

/// Closed loop `l` without the vertices that lie within `tol` of the chord
/// their kept neighbours make (Douglas–Peucker): the rays and rings put
/// many vertices on straight and gently curved stretches. The vertices kept
/// are the loop's own, so each is still on the boundary.
fn simplify(l: &[[f64; 2]], tol: f64) -> Vec<[f64; 2]> {
    let n = l.len();
    if n < 4 {
        return l.to_vec();
    }
    // Split the loop at vertex 0 and the vertex furthest from it.
    let far = (1..n)
        .max_by(|&a, &b| dist2(l[0], l[a]).total_cmp(&dist2(l[0], l[b])))
        .unwrap_or(n / 2);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    let mut stack = vec![(0, far), (far, n)];
    while let Some((a, b)) = stack.pop() {
        let (p, q) = (l[a], l[b % n]);
        let d = [q[0] - p[0], q[1] - p[1]];
        let len = d[0].hypot(d[1]);
        let off = |k: usize| {
            let r = l[k];
            if len == 0.0 {
                dist2(p, r).sqrt()
            } else {
                ((r[0] - p[0]) * d[1] - (r[1] - p[1]) * d[0]).abs() / len
            }
        };
        if let Some(k) = (a + 1..b).max_by(|&x, &y| off(x).total_cmp(&off(y)))
            && off(k) > tol
        {
            keep[k] = true;
            stack.push((a, k));
            stack.push((k, b));
        }
    }
    l.iter().zip(keep).filter(|(_, k)| *k).map(|(p, _)| *p).collect()
}

/// Squared distance of two plane points.
fn dist2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// The area (m²/s²) where cuts `a` and `b` disagree (in one, not the
/// other), summed over `lines` horizontal scanlines across `window`: each
/// line's inside stretches are exact, so this is the midpoint rule over
/// `v_z` of exact lengths (the two cuts' polygons need no overlay).
pub fn disagreement_area(a: &Cut, b: &Cut, window: &Window, lines: usize) -> f64 {
    let (lo, hi) = window.bounds();
    let lines = lines.max(1);
    let dz = (hi[1] - lo[1]) / lines as f64;
    (0..lines)
        .map(|k| {
            let z = lo[1] + (k as f64 + 0.5) * dz;
            let p = [lo[0], z];
            xor_length(&a.spans(p, [1.0, 0.0]), &b.spans(p, [1.0, 0.0])) * dz
        })
        .sum()
}

/// Total length covered by exactly one of two interval lists.
fn xor_length(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    xor_spans(a, b).iter().map(|i| i[1] - i[0]).sum()
}

/// The stretches covered by exactly one of two lists of intervals (each as
/// [`Cut::spans`] gives them), in increasing order and merged: along a
/// line, where two cuts disagree.
pub fn xor_spans(a: &[[f64; 2]], b: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut ends: Vec<f64> = a.iter().chain(b).flatten().copied().collect();
    ends.sort_by(f64::total_cmp);
    let inside = |s: &[[f64; 2]], t: f64| s.iter().any(|i| i[0] <= t && t < i[1]);
    let mut out: Vec<[f64; 2]> = Vec::new();
    // Whether the previous stretch was kept, so a kept one joins it.
    let mut joined = false;
    for w in ends.windows(2) {
        let m = 0.5 * (w[0] + w[1]);
        let keep = w[1] > w[0] && inside(a, m) != inside(b, m);
        match out.last_mut() {
            Some(last) if keep && joined => last[1] = w[1],
            _ if keep => out.push([w[0], w[1]]),
            _ => {}
        }
        // A zero-length window (a repeated end) neither breaks nor joins.
        if w[1] > w[0] {
            joined = keep;
        }
    }
    out
}

/// The edges of the polyhedral cone of `pusher` at `grasp`, which the exact
/// cone shares (DESIGN §3.5): seeds for a trace. None where the support
/// cannot hold the object alone (there is no polyhedral cone).
pub fn edge_seeds(grasp: &Grasp, pusher: &FrictionCone) -> Vec<Twist> {
    MotionCone::for_grasp(grasp, pusher).map_or_else(|_| Vec::new(), |c| c.edges().to_vec())
}

/// A pusher's exact cone (DESIGN §3.4: `w_push(v) ∈ W_p`) cut by `plane`.
pub fn exact(grasp: &Grasp, pusher: &FrictionCone, plane: &Plane, window: &Window) -> Cut {
    Cut::trace(plane, window, GRID, &edge_seeds(grasp, pusher), |v| {
        sticks(grasp, pusher, v)
    })
}

/// The polyhedral cone (DESIGN §3.5) cut by `plane`: a polygon.
pub fn polyhedral(cone: &MotionCone, plane: &Plane, window: &Window) -> Cut {
    Cut::trace(plane, window, GRID, cone.edges(), |v| cone.contains(v))
}

/// The robust cone (DESIGN §3.7: both corners of the box stick against the
/// lowest-friction `W_p`) cut by `plane`.
pub fn robust(grasp: &RobustGrasp, low: &FrictionCone, plane: &Plane, window: &Window) -> Cut {
    let seeds: Vec<Twist> = [grasp.weak, grasp.strong]
        .iter()
        .flat_map(|g| edge_seeds(g, low))
        .collect();
    Cut::trace(plane, window, GRID, &seeds, |v| grasp.sticks(low, v))
}

/// The pushes that stick but are not certain (DESIGN §3.8: another outcome
/// is consistent too) cut by `plane`. The stick test goes first, so the
/// outcome enumeration (some 80 stick tests' worth) runs only inside the
/// cone, and on the coarser [`CERTAIN_GRID`].
pub fn not_certain(grasp: &Grasp, contact: &Contact<'_>, plane: &Plane, window: &Window) -> Cut {
    Cut::trace(
        plane,
        window,
        CERTAIN_GRID,
        &edge_seeds(grasp, contact.cone),
        |v| sticks(grasp, contact.cone, v) && !outcome::is_certain(grasp, contact, v),
    )
}

/// Where the exact cone and the polyhedral cone disagree (either way) on
/// `plane`, traced as a region of its own on a grid four times finer in
/// angle (its slivers between two nearly equal boundaries are thin): the
/// reference [`disagreement_area`] of the two cuts is checked against.
pub fn disagreement(
    grasp: &Grasp,
    pusher: &FrictionCone,
    cone: &MotionCone,
    plane: &Plane,
    window: &Window,
) -> Cut {
    let fine = Grid {
        rays: 4 * GRID.rays,
        ..GRID
    };
    Cut::trace(plane, window, fine, cone.edges(), |v| {
        sticks(grasp, pusher, v) != cone.contains(v)
    })
}

#[cfg(test)]
mod tests;
