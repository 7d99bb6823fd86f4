//! The pusher in focus in the twist view: its cone drawn solid (opaque, lit
//! walls from the origin to the unit sphere, and the cap of directions on
//! the sphere), with the robust directions filled dark on the cap, the
//! not-certain ones hatched purple on it, and its polyhedral cone's edges
//! and faces; the same surfaces are what a click picks, and a picked
//! direction is moved just inside the cone until the core's stick test
//! says it sticks. Geometry only: every rim point comes from the core's
//! cones in [`crate::model`], every verdict from `motioncone_core::stick`.
//!
//! Why a cap: a cone is a set of directions, and on the unit sphere it is a
//! map of them, as the slice is a map of one plane. The robust and the
//! not-certain parts are drawn on that map (dark fill, purple hatching), so
//! nothing translucent overlaps anything else.

use crate::model::{GraspState, Model, PusherModel};
use crate::region::StickRegion;
use crate::render::Mesh;
use crate::scenes::{TwistLayers, UNCERTAIN, pusher_color, robust_color, twist_dir};
use glam::Vec3;
use motioncone_core::Twist;
use motioncone_core::stick::sticks;
use motioncone_core::units::{twist_from_display, twist_to_display};

/// One pusher's cone as triangles: what is drawn solid and what a click
/// can land on. View directions `[Vx, Vz, ωy·L]`, the cap on the unit sphere.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ConeSurface {
    /// Ruled walls from the origin to the rim.
    pub walls: Vec<[Vec3; 3]>,
    /// The directions inside the cone, on the unit sphere.
    pub cap: Vec<[Vec3; 3]>,
    /// The rim on the unit sphere, as segments.
    pub rim: Vec<[Vec3; 2]>,
    /// A direction well inside the cone: where a click is nudged toward.
    pub centre: Vec3,
}

/// The rim of a cone from the core's faces (each a run of rays, the end of
/// one the start of the next), as a closed loop of view directions.
fn rim_loop(faces: &[Vec<motioncone_core::wrench_set::Ray>], length: f64) -> Vec<Vec3> {
    let mut points: Vec<Vec3> = Vec::new();
    for face in faces {
        for r in face {
            if let Some(d) = twist_dir(r.twist, length)
                && points.last().is_none_or(|p| p.distance(d) > 1e-6)
            {
                points.push(d);
            }
        }
    }
    points
}

/// The directions of pusher `i`'s cone on the unit sphere: sampled with
/// the core's exact stick test where the support holds (a cone of any
/// width, unlike a fan from its middle), the model's sampled set where it
/// needs a pusher. `None` when no push by it sticks.
pub fn cap_region(model: &Model, i: usize) -> Option<StickRegion> {
    let p = model.pushers.get(i)?;
    if p.curved.is_some() {
        let cone = &model.scenario.pushers.get(i)?.friction_cone;
        let length = model.length;
        let region = StickRegion::sample(|d| sticks(&model.grasp, cone, crate::model::view_twist(d, length)));
        return Some(region).filter(|r| !r.is_empty());
    }
    p.region.clone().filter(|r| !r.is_empty())
}

/// Pusher `p`'s cone as a surface: walls from its exact boundary where the
/// support holds (from its sampled set where it needs a pusher), and the
/// cap `cap` ([`cap_region`]) if given; `None` when no push by it sticks.
pub fn surface(p: &PusherModel, length: f64, cap: Option<&StickRegion>) -> Option<ConeSurface> {
    let (walls, rim) = if let Some(curved) = &p.curved {
        let points = rim_loop(&curved.faces, length);
        let mut walls = Vec::new();
        for face in &curved.faces {
            let run: Vec<Vec3> = face.iter().filter_map(|r| twist_dir(r.twist, length)).collect();
            walls.extend(run.windows(2).map(|w| [Vec3::ZERO, w[0], w[1]]));
        }
        let rim: Vec<[Vec3; 2]> = (0..points.len())
            .map(|k| [points[k], points[(k + 1) % points.len()]])
            .collect();
        (walls, rim)
    } else {
        let region = p.region.as_ref().filter(|r| !r.is_empty())?;
        let walls = region.rim.iter().map(|[a, b]| [Vec3::ZERO, *a, *b]).collect();
        (walls, region.rim.clone())
    };
    let cap: Vec<[Vec3; 3]> = cap.map(|c| c.inside.clone()).unwrap_or_default();
    let centre = if cap.is_empty() {
        rim.iter().map(|s| s[0]).sum::<Vec3>()
    } else {
        cap.iter().map(|t| t[0] + t[1] + t[2]).sum::<Vec3>()
    }
    .normalize_or_zero();
    Some(ConeSurface {
        walls,
        cap,
        rim,
        centre,
    })
}

fn rgba(c: [f32; 3], a: f32) -> [f32; 4] {
    [c[0], c[1], c[2], a]
}

/// Lift a point of the unit sphere to radius `r`: what is drawn on the cap
/// sits just above it.
fn at(p: Vec3, r: f32) -> Vec3 {
    p.normalize_or_zero() * r
}

/// Radii of what is drawn on the cap, above it in this order.
const ROBUST_R: f32 = 1.003;
const RIM_R: f32 = 1.005;
const HATCH_R: f32 = 1.007;
const POLY_R: f32 = 1.009;

/// Width of the rim's band and of the hatching's stripes (view units).
const RIM_WIDTH: f32 = 0.014;
const HATCH_WIDTH: f32 = 0.007;
/// Distance between hatching stripes (view units).
const HATCH_STEP: f32 = 0.035;

/// The robust directions of pusher `p` on the sphere, sampled with the
/// core's robust test (`RobustCone::contains`, DESIGN §3.7); `None` without
/// a robust cone.
pub fn robust_region(p: &PusherModel, length: f64) -> Option<StickRegion> {
    let r = p.robust.as_ref()?;
    Some(StickRegion::sample(|d| {
        r.contains(crate::model::view_twist(d, length))
    }))
}

/// Draw pusher `i` in focus: solid walls and cap (`cap`, from
/// [`cap_region`]), the rim, its robust
/// directions (`robust`, from [`robust_region`]) filled dark on the cap,
/// the not-certain ones hatched purple, the polyhedral cone's edges (rods)
/// and faces (their great-circle arcs on the sphere, dashed), each as
/// `layers` asks.
pub fn draw(
    mesh: &mut Mesh,
    p: &PusherModel,
    length: f64,
    layers: &TwistLayers,
    cap: Option<&StickRegion>,
    robust: Option<&StickRegion>,
) {
    let c = pusher_color(&p.name);
    if let Some(s) = surface(p, length, cap).filter(|_| layers.curved) {
        let wall = rgba(c, 1.0);
        let cap = rgba(c.map(|x| x * 0.45 + 0.55), 1.0);
        for [o, a, b] in &s.walls {
            mesh.triangle(*o, *a, *b, wall);
        }
        for [a, b, d] in &s.cap {
            mesh.triangle(*a, *b, *d, cap);
        }
        let dark = rgba(c.map(|x| x * 0.55), 1.0);
        for [a, b] in &s.rim {
            mesh.band(at(*a, RIM_R), at(*b, RIM_R), *a, RIM_WIDTH, dark);
        }
    }
    if layers.robust
        && let Some(region) = robust
    {
        let fill = rgba(robust_color(c), 1.0);
        for [a, b, d] in &region.inside {
            mesh.triangle(at(*a, ROBUST_R), at(*b, ROBUST_R), at(*d, ROBUST_R), fill);
        }
        // Its walls lie inside the solid cone: they show through it, a
        // darker sector however the cone is turned (the T's cones are
        // nearly flat fans whose cap is seen edge on from most sides).
        inner_walls(mesh, region, fill);
    }
    if layers.uncertain
        && let Some(u) = p.uncertain.as_ref().filter(|u| !u.region.is_empty())
    {
        hatch(mesh, &u.region, rgba(UNCERTAIN, 1.0));
        inner_walls(mesh, &u.region, rgba(UNCERTAIN, 1.0));
    }
    if layers.polyhedral
        && let Some(cone) = &p.polyhedral
    {
        let ink = [0.08, 0.08, 0.1, 1.0];
        let edges: Vec<Option<Vec3>> = cone.edges().iter().map(|e| twist_dir(*e, length)).collect();
        for e in edges.iter().flatten() {
            mesh.stick(Vec3::ZERO, *e * POLY_R, crate::scenes::PROBE_RADIUS * 0.45, ink);
        }
        for &(a, b) in cone.facets() {
            if let (Some(Some(ea)), Some(Some(eb))) = (edges.get(a), edges.get(b)) {
                dashed_arc(mesh, *ea, *eb, ink);
            }
        }
    }
}

/// Walls from the origin to `region`'s rim, drawn where the solid cone
/// hides them, faintly ([`Mesh::show_through`]).
fn inner_walls(mesh: &mut Mesh, region: &StickRegion, color: [f32; 4]) {
    let from = mesh.opaque.len();
    for [a, b] in &region.rim {
        mesh.triangle(Vec3::ZERO, *a * 0.999, *b * 0.999, color);
    }
    mesh.show_through(from);
}

/// The great-circle arc from `a` to `b` on the sphere (a polyhedral face's
/// rim: the face is a plane through the origin), dashed so it reads apart
/// from the exact rim.
fn dashed_arc(mesh: &mut Mesh, a: Vec3, b: Vec3, color: [f32; 4]) {
    let angle = a.angle_between(b);
    let pieces = ((angle / 0.03).ceil() as usize).clamp(2, 200);
    let point = |t: f32| at(a.lerp(b, t), POLY_R);
    for k in (0..pieces).step_by(2) {
        let (s, t) = (k as f32 / pieces as f32, (k + 1) as f32 / pieces as f32);
        mesh.band(point(s), point(t), a.lerp(b, s), RIM_WIDTH * 0.7, color);
    }
}

/// Purple stripes over `region`'s directions on the sphere, and its rim:
/// legible over any fill, as the slice's hatching is.
fn hatch(mesh: &mut Mesh, region: &StickRegion, color: [f32; 4]) {
    let centre = region
        .inside
        .iter()
        .map(|t| t[0] + t[1] + t[2])
        .sum::<Vec3>()
        .normalize_or_zero();
    let across = centre.any_orthonormal_vector();
    let level = |p: Vec3| p.dot(across) / HATCH_STEP;
    for t in &region.inside {
        let l = t.map(level);
        let lo = l.iter().copied().fold(f32::INFINITY, f32::min).ceil() as i32;
        let hi = l.iter().copied().fold(f32::NEG_INFINITY, f32::max).floor() as i32;
        for k in lo..=hi {
            let k = k as f32;
            let mut ends = Vec::with_capacity(2);
            for e in 0..3 {
                let (p, q, lp, lq) = (t[e], t[(e + 1) % 3], l[e], l[(e + 1) % 3]);
                if (lp - k) * (lq - k) < 0.0 {
                    ends.push(p.lerp(q, (k - lp) / (lq - lp)));
                }
            }
            if let [a, b] = ends[..] {
                mesh.band(at(a, HATCH_R), at(b, HATCH_R), a, HATCH_WIDTH, color);
            }
        }
    }
    for [a, b] in &region.rim {
        mesh.band(at(*a, HATCH_R), at(*b, HATCH_R), *a, HATCH_WIDTH * 1.6, color);
    }
}

/// The ray from the eye through a screen point, as `(origin, direction)`.
pub type Ray3 = (Vec3, Vec3);

/// Where `ray` first meets triangle `t` (Möller–Trumbore), as the distance
/// along it.
fn hit(ray: Ray3, t: &[Vec3; 3]) -> Option<f32> {
    let (o, d) = ray;
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let p = d.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-9 {
        return None;
    }
    let s = o - t[0];
    let u = s.dot(p) / det;
    let q = s.cross(e1);
    let v = d.dot(q) / det;
    let dist = e2.dot(q) / det;
    (u >= 0.0 && v >= 0.0 && u + v <= 1.0 && dist > 0.0).then_some(dist)
}

/// The nearest point where `ray` meets `s` (walls or cap).
fn nearest(ray: Ray3, s: &ConeSurface) -> Option<f32> {
    s.walls
        .iter()
        .chain(&s.cap)
        .filter_map(|t| hit(ray, t))
        .min_by(f32::total_cmp)
}

/// What a click along `ray` picked: the pusher whose cone it meets (the
/// one in `focus`, drawn solid with its cap `cap`, when the ray meets it at
/// all; else the nearest faint one, whose walls alone are drawn), and the
/// direction there: on that cone's boundary for a wall, inside it for the
/// cap.
pub fn pick(
    model: &Model,
    ray: Ray3,
    focus: Option<usize>,
    cap: Option<&StickRegion>,
) -> Option<(usize, Vec3)> {
    if model.state == GraspState::Lost {
        return None;
    }
    let hits: Vec<(usize, f32)> = model
        .pushers
        .iter()
        .enumerate()
        .filter_map(|(i, p)| {
            let cap = cap.filter(|_| Some(i) == focus);
            Some((i, nearest(ray, &surface(p, model.length, cap)?)?))
        })
        .collect();
    let (i, dist) = hits
        .iter()
        .find(|(i, _)| Some(*i) == focus)
        .or_else(|| hits.iter().min_by(|a, b| a.1.total_cmp(&b.1)))
        .copied()?;
    let point = ray.0 + ray.1 * dist;
    Some((i, point.normalize_or_zero()))
}

/// The probe twist (display units) whose view direction is `d`, as long as
/// the current probe in that metric (10 mm/s for a zero probe), rounded to
/// 0.1 mm/s and 0.1 deg/s so that its fields read as what was set.
pub fn probe_at(d: Vec3, model: &Model) -> [f64; 3] {
    let scaled = |v: Twist| (v.0.x.powi(2) + v.0.y.powi(2) + (v.0.z * model.length).powi(2)).sqrt();
    let size = Some(scaled(model.probe)).filter(|s| *s > 0.0).unwrap_or(0.01);
    let p = d.as_dvec3().normalize() * size;
    let v = Twist::new(p.x, p.y, p.z / model.length);
    twist_to_display(v).map(|c| (c * 10.0).round() / 10.0)
}

/// The core's verdict: does pusher `i`'s push of `probe` (display units)
/// stick at the model's grasp?
pub fn sticks_for(model: &Model, i: usize, probe: [f64; 3]) -> bool {
    model
        .scenario
        .pushers
        .get(i)
        .is_some_and(|p| sticks(&model.grasp, &p.friction_cone, twist_from_display(probe)))
}

/// Fractions of the way from a picked direction to the cone's centre tried
/// in turn: the first whose rounded probe sticks is taken, so a direction
/// on the boundary moves in by as little as the core needs.
const NUDGES: [f32; 13] = [
    0.0, 0.01, 0.02, 0.03, 0.05, 0.08, 0.12, 0.18, 0.25, 0.35, 0.5, 0.7, 1.0,
];

/// A probe (display units, rounded as [`probe_at`]) in direction `d`, or
/// moved from it toward the inside of pusher `i`'s cone (the nearest
/// middle of a triangle of `cap`, from [`cap_region`]) just enough that the
/// core's stick test says pusher `i`'s push sticks; `None` when no
/// direction on the way sticks.
pub fn inside(model: &Model, i: usize, d: Vec3, cap: &StickRegion) -> Option<[f64; 3]> {
    let target = cap
        .inside
        .iter()
        .map(|t| ((t[0] + t[1] + t[2]) / 3.0).normalize_or_zero())
        .min_by(|a, b| a.distance(d).total_cmp(&b.distance(d)))?;
    NUDGES.iter().find_map(|&t| {
        let probe = probe_at(d.lerp(target, t).normalize_or_zero(), model);
        sticks_for(model, i, probe).then_some(probe)
    })
}

/// The rim point of pusher `i`'s cone `steps` rim samples on from the one
/// nearest the direction `d` (negative: back), moved inside as [`inside`]
/// moves a click: a walk along the cone's surface by keyboard.
pub fn along_rim(model: &Model, i: usize, d: Vec3, steps: i32, cap: &StickRegion) -> Option<[f64; 3]> {
    let s = surface(model.pushers.get(i)?, model.length, None)?;
    let n = s.rim.len();
    let near = (0..n).min_by(|&a, &b| s.rim[a][0].distance(d).total_cmp(&s.rim[b][0].distance(d)))?;
    let k = (near as i64 + i64::from(steps)).rem_euclid(n.max(1) as i64) as usize;
    inside(model, i, s.rim.get(k)?[0], cap)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::t_shape;

    #[test]
    fn every_cone_of_the_t_has_a_cap_on_the_sphere_around_its_centre() {
        let m = t_shape().model().expect("valid");
        for (i, p) in m.pushers.iter().enumerate() {
            let cap = cap_region(&m, i).expect("a cap");
            let s = surface(p, m.length, Some(&cap)).expect("a cone");
            assert!(!s.cap.is_empty() && !s.walls.is_empty(), "pusher {i}");
            for v in s.cap.iter().flatten() {
                assert!((v.length() - 1.0).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn a_rim_direction_is_moved_inside_and_the_core_says_it_sticks() {
        let m = t_shape().model().expect("valid");
        for i in 0..m.pushers.len() {
            let cap = cap_region(&m, i).expect("a cap");
            let s = surface(&m.pushers[i], m.length, Some(&cap)).expect("a cone");
            for seg in s.rim.iter().step_by(37) {
                let p = inside(&m, i, seg[0], &cap).expect("moved inside");
                assert!(sticks_for(&m, i, p), "pusher {i}: {p:?}");
                let d = twist_dir(twist_from_display(p), m.length).expect("a direction");
                assert!(d.angle_between(seg[0]) < 0.1, "moved by little: {p:?}");
            }
        }
    }

    #[test]
    fn the_focused_cone_is_solid_and_nothing_pokes_past_its_cap() {
        let mut s = t_shape();
        s.file.uncertainty = Some(motioncone_core::scenario::UncertaintyFile {
            friction: Some(0.1),
            grip: Some(0.1),
            mass: Some(0.1),
        });
        let m = s.model().expect("valid");
        let p = &m.pushers[1];
        let robust = robust_region(p, m.length).expect("a robust cone");
        assert!(!robust.inside.is_empty());
        let cap = cap_region(&m, 1).expect("a cap");
        let mut mesh = Mesh::default();
        draw(
            &mut mesh,
            p,
            m.length,
            &TwistLayers::default(),
            Some(&cap),
            Some(&robust),
        );
        assert!(mesh.translucent.is_empty(), "the focused cone is solid");
        assert!(mesh.opaque.len() > cap.inside.len() + robust.inside.len());
        let far = mesh
            .vertices
            .iter()
            .map(|v| Vec3::from(v.pos).length())
            .fold(0.0, f32::max);
        assert!(far < 1.02, "nothing pokes past the cap: {far}");
    }
}
