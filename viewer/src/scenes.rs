//! From the core's numbers to 3D meshes: the twist-space view of every
//! pusher's cones and the wrench-space construction of one pusher. Only
//! display transforms happen here (unit directions, axis scales); every cone,
//! ray and normal comes from [`crate::model::Model`].

use crate::model::{Model, PusherModel};
use crate::render::Mesh;
use glam::{DVec3, Vec3};
use motioncone_core::construction::Construction;
use motioncone_core::wrench_set::Ray;
use motioncone_core::{Twist, Wrench};

use motioncone_core::Scenario;
/// Colour of the pusher of a name: the core's palette, which `mcone plot`
/// draws in too.
pub use motioncone_core::palette::pusher_color;

/// Colour of pusher `i` of scenario `s`, by its name (so it keeps its
/// colour when others are added, removed or reordered); grey past the end.
pub fn color_of(s: &Scenario, i: usize) -> [f32; 3] {
    s.pushers.get(i).map_or([0.5; 3], |p| pusher_color(&p.name))
}

fn rgba(c: [f32; 3], a: f32) -> [f32; 4] {
    [c[0], c[1], c[2], a]
}

fn darker(c: [f32; 3]) -> [f32; 4] {
    [c[0] * 0.6, c[1] * 0.6, c[2] * 0.6, 1.0]
}

/// Axis colour (dark grey) and length.
const AXIS: [f32; 4] = [0.25, 0.25, 0.28, 1.0];
/// Half-length of the drawn axes, in view units.
pub const AXIS_LENGTH: f32 = 1.35;

/// What the twist view draws.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwistLayers {
    /// Exact (curved) cones as translucent surfaces.
    pub curved: bool,
    /// The paper's polyhedral cones as edges.
    pub polyhedral: bool,
    /// Gravity-free cones as wireframes.
    pub gravity_free: bool,
    /// Robust cones (the box's, DESIGN §3.7) as darker surfaces inside the
    /// exact ones, when the scenario has a box.
    pub robust: bool,
    /// Where a push may stick but need not (the model's
    /// [`Uncertain`](crate::model::Uncertain) directions), in [`UNCERTAIN`].
    pub uncertain: bool,
    /// The pusher in focus: drawn solid by `crate::focus` (the Twist tab's
    /// choice, or the pusher of the push playing); others faint.
    pub highlight: Option<usize>,
    /// The probe (or planned push) rod.
    pub rod: bool,
}

impl Default for TwistLayers {
    fn default() -> Self {
        Self {
            curved: true,
            polyhedral: true,
            gravity_free: false,
            robust: true,
            uncertain: true,
            highlight: None,
            rod: true,
        }
    }
}

/// A twist as a unit direction in the view: `[Vx, Vz, ωy·L]` normalised, with
/// `L` the characteristic length, so rotation and translation compare.
pub fn twist_dir(v: Twist, length: f64) -> Option<Vec3> {
    let d = DVec3::new(v.0.x, v.0.y, v.0.z * length);
    let n = d.length();
    (n > 0.0 && n.is_finite()).then(|| (d / n).as_vec3())
}

fn axes(mesh: &mut Mesh) {
    for axis in [Vec3::X, Vec3::Y, Vec3::Z] {
        mesh.arrow(-axis * AXIS_LENGTH, axis * AXIS_LENGTH, AXIS);
    }
}

fn rim(rays: &[Ray], length: f64) -> Vec<Vec3> {
    rays.iter().filter_map(|r| twist_dir(r.twist, length)).collect()
}

/// The colour of the pushes that may stick but need not (more than one
/// outcome): the core's purple, which no pusher colour is near.
pub const UNCERTAIN: [f32; 3] = motioncone_core::palette::AMBIGUOUS;

/// Shade of pusher colour `c` for its robust cone: darker than the exact
/// cone's, so the inner surface reads as a separate, smaller set.
pub fn robust_color(c: [f32; 3]) -> [f32; 3] {
    c.map(|x| x * 0.5)
}

/// Split a face's rim where neighbouring rays are much further apart than
/// the rays on either side: there the other corner's test removed rays
/// (`RobustCone::faces` may be broken), and a fan across the gap would
/// cover twists outside the robust cone. The rays' spacing varies along a
/// face, but smoothly, so a gap shows against its neighbours.
fn runs(points: &[Vec3]) -> Vec<&[Vec3]> {
    let gaps: Vec<f32> = points.windows(2).map(|w| w[0].distance(w[1])).collect();
    let mut out = Vec::new();
    let mut start = 0;
    for (k, g) in gaps.iter().enumerate() {
        let before = k.checked_sub(1).and_then(|j| gaps.get(j)).copied().unwrap_or(0.0);
        let after = gaps.get(k + 1).copied().unwrap_or(0.0);
        let local = before.max(after);
        if local > 0.0 && *g > 2.5 * local {
            out.push(&points[start..=k]);
            start = k + 1;
        }
    }
    out.push(&points[start..]);
    out.retain(|r| r.len() >= 2);
    out
}

fn twist_cones(mesh: &mut Mesh, i: usize, p: &PusherModel, length: f64, layers: &TwistLayers) {
    // The pusher in focus is drawn solid by `crate::focus` (its robust and
    // not-certain parts on its cap); the others faintly, without them.
    if layers.highlight == Some(i) {
        return;
    }
    let faint = layers.highlight.is_some();
    let c = pusher_color(&p.name);
    if layers.curved
        && let Some(curved) = &p.curved
    {
        for face in &curved.faces {
            let points = rim(face, length);
            mesh.fan(Vec3::ZERO, &points, rgba(c, if faint { 0.08 } else { 0.30 }));
            mesh.polyline(&points, if faint { rgba(c, 0.3) } else { darker(c) });
        }
    }
    if layers.robust
        && !faint
        && let Some(robust) = &p.robust
    {
        // Inside the exact cone, darker and more opaque: what sticks for
        // every member of the box.
        let r = robust_color(c);
        for face in &robust.faces {
            let points = rim(face, length);
            for run in runs(&points) {
                mesh.fan(Vec3::ZERO, run, rgba(r, if faint { 0.10 } else { 0.55 }));
                mesh.polyline(run, rgba(r, if faint { 0.3 } else { 1.0 }));
            }
        }
    }
    if layers.curved
        && let Some(region) = &p.region
    {
        // The sampled exact set (the support alone cannot hold the object):
        // its rim on the unit sphere, walls from the origin to the rim like
        // the curved faces above, and the sphere inside it, faintly.
        let (wall, cap) = if faint { (0.08, 0.04) } else { (0.30, 0.14) };
        for [a, b] in &region.rim {
            mesh.triangle(Vec3::ZERO, *a, *b, rgba(c, wall));
            mesh.line(*a, *b, if faint { rgba(c, 0.3) } else { darker(c) });
        }
        for [a, b, d] in &region.inside {
            mesh.triangle(*a, *b, *d, rgba(c, cap));
        }
    }
    if layers.uncertain
        && faint
        && let Some(u) = &p.uncertain
    {
        // Out of focus, only its outline on the sphere: purple is never
        // missing where it exists, and nothing translucent piles up.
        for [a, b] in &u.region.rim {
            mesh.band(*a * 1.002, *b * 1.002, *a, 0.01, rgba(UNCERTAIN, 1.0));
        }
    }
    if layers.uncertain
        && !faint
        && let Some(u) = &p.uncertain
    {
        // Opaque, on top of the translucent cone: walls from the origin to
        // the rim and the sphere inside it, as the sampled set above.
        let color = rgba(UNCERTAIN, 0.75);
        for [a, b] in &u.region.rim {
            mesh.triangle(Vec3::ZERO, *a, *b, rgba(UNCERTAIN, 0.35));
            mesh.line(*a, *b, rgba(UNCERTAIN, 1.0));
        }
        for [a, b, d] in &u.region.inside {
            mesh.triangle(*a, *b, *d, color);
        }
    }
    if layers.polyhedral
        && !faint
        && let Some(cone) = &p.polyhedral
    {
        let edges: Vec<Option<Vec3>> = cone.edges().iter().map(|e| twist_dir(*e, length)).collect();
        for e in edges.iter().flatten() {
            mesh.line(Vec3::ZERO, *e, darker(c));
        }
        // The polyhedral faces are planar: their rim is the chord between
        // neighbouring edges.
        for &(a, b) in cone.facets() {
            if let (Some(Some(ea)), Some(Some(eb))) = (edges.get(a), edges.get(b)) {
                mesh.line(*ea, *eb, darker(c));
            }
        }
    }
    if layers.gravity_free
        && !faint
        && let Some(free) = &p.gravity_free
    {
        let light = rgba([c[0] * 0.5 + 0.5, c[1] * 0.5 + 0.5, c[2] * 0.5 + 0.5], 1.0);
        for face in &free.faces {
            let points = rim(face, length);
            mesh.polyline(&points, light);
            if let Some(first) = points.first() {
                mesh.line(Vec3::ZERO, *first, light);
            }
        }
    }
}

/// Radius of the probe rod, in view units.
pub const PROBE_RADIUS: f32 = 0.012;

/// Where the probe's tip is drawn: on the unit sphere, where every cone's
/// rim is, so whether it is inside a cone can be judged by eye.
pub fn probe_tip(model: &Model) -> Option<Vec3> {
    twist_dir(model.probe, model.length)
}

/// The twist-space scene: axes, every pusher's cones but the one in focus
/// (`layers.highlight`, which `crate::focus` draws solid), and the probe
/// twist (drawn when it is non-zero) as a rod from the origin to the unit
/// sphere, which shows faintly through a solid cone.
pub fn twist_mesh(model: &Model, layers: &TwistLayers) -> Mesh {
    let mut mesh = Mesh::default();
    axes(&mut mesh);
    for (i, p) in model.pushers.iter().enumerate() {
        twist_cones(&mut mesh, i, p, model.length, layers);
    }
    if let Some(d) = probe_tip(model).filter(|_| layers.rod) {
        let from = mesh.opaque.len();
        mesh.rod(Vec3::ZERO, d, PROBE_RADIUS, [0.05, 0.05, 0.05, 1.0]);
        mesh.show_through(from);
    }
    mesh
}

/// Steps of the wrench-space lesson, in order.
pub const LESSON_STEPS: usize = 5;

/// How the wrench view maps contact-frame wrenches to view units: forces by
/// the limit surface's force semi-axis, moments so that the ellipsoid is
/// [`MOMENT_HEIGHT`] tall. Normals transform with the inverse scale, so they
/// stay perpendicular to the surface as drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrenchScale {
    /// View units per N of force.
    pub force: f64,
    /// View units per N·m of moment.
    pub moment: f64,
}

/// Height of the drawn ellipsoid's moment semi-axis (force semi-axes are 1).
pub const MOMENT_HEIGHT: f64 = 0.6;

impl WrenchScale {
    /// The scale for a limit surface with these semi-axes.
    pub fn new(force_axis: f64, moment_axis: f64) -> Self {
        Self {
            force: 1.0 / force_axis,
            moment: MOMENT_HEIGHT / moment_axis,
        }
    }

    /// A wrench as a view point `[fx, fz, m]`.
    pub fn point(&self, w: Wrench) -> Vec3 {
        DVec3::new(w.0.x * self.force, w.0.y * self.force, w.0.z * self.moment).as_vec3()
    }

    /// A surface normal (a contact twist) as a view direction.
    pub fn normal(&self, n: Twist) -> Vec3 {
        DVec3::new(n.0.x / self.force, n.0.y / self.force, n.0.z / self.moment)
            .normalize_or_zero()
            .as_vec3()
    }
}

/// The shortest the weight's shift is drawn in step 3 (view units; the
/// ellipsoid's force semi-axes are 1).
pub const MIN_SHIFT: f32 = 0.35;

/// How many times step 3 magnifies the weight's shift so it can be seen: a
/// firm grip makes the ellipsoid so large that the true shift is a few
/// pixels. 1 when the true shift is already visible; otherwise a whole
/// number, so the text can say "drawn ×k".
pub fn shift_magnification(c: &Construction) -> f32 {
    let s = WrenchScale::new(c.surface.force, c.surface.moment);
    let len = s.point(c.apex).length();
    if len >= MIN_SHIFT || len <= 0.0 || !len.is_finite() {
        1.0
    } else {
        (MIN_SHIFT / len).ceil()
    }
}

/// The wrench-space scene for pusher `i` at lesson `step` (1-based): 1 the
/// limit surface; 2 the pusher's cone; 3 shifted by the weight; 4 the cut,
/// i.e. the wrench set; 5 the surface normals there, which are the twists.
/// Step 3 draws the shift [`shift_magnification`] times longer.
pub fn wrench_mesh(model: &Model, i: usize, step: usize) -> Mesh {
    let mut mesh = Mesh::default();
    axes(&mut mesh);
    let Some(c) = model.pushers.get(i).and_then(|p| p.construction.as_ref()) else {
        return mesh;
    };
    let s = WrenchScale::new(c.surface.force, c.surface.moment);
    let col = color_of(&model.scenario, i);
    let ellipsoid_alpha = if step >= 4 { 0.18 } else { 0.35 };
    mesh.ellipsoid(
        Vec3::new(1.0, 1.0, MOMENT_HEIGHT as f32),
        16,
        32,
        [0.55, 0.55, 0.6, ellipsoid_alpha],
    );
    if step >= 2 {
        let apex = match step {
            3 => s.point(c.apex) * shift_magnification(c),
            4.. => s.point(c.apex),
            _ => Vec3::ZERO,
        };
        if step >= 3 {
            mesh.arrow(Vec3::ZERO, apex, [0.1, 0.1, 0.1, 1.0]);
        }
        let dirs: Vec<Vec3> = c
            .generators
            .iter()
            .map(|g| s.point(*g).normalize_or_zero() * 2.2)
            .collect();
        for &(a, b) in &c.facets {
            if let (Some(da), Some(db)) = (dirs.get(a), dirs.get(b)) {
                let alpha = if step >= 4 { 0.12 } else { 0.28 };
                mesh.triangle(apex, apex + *da, apex + *db, rgba(col, alpha));
            }
        }
        for d in &dirs {
            mesh.line(apex, apex + *d, darker(col));
        }
    }
    if step >= 4 {
        for face in &c.boundary {
            let points: Vec<Vec3> = face.iter().map(|r| s.point(r.support)).collect();
            mesh.polyline(&points, [0.05, 0.05, 0.05, 1.0]);
        }
    }
    if step >= 5 {
        for face in &c.boundary {
            for ray in face.iter().step_by(6) {
                if let Some(n) = c.normal(ray) {
                    let at = s.point(ray.support);
                    mesh.arrow(at, at + s.normal(n) * 0.45, darker(col));
                }
            }
        }
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assets::SCENARIOS;
    use crate::model::Settings;

    fn model() -> Model {
        let (name, text) = SCENARIOS[0];
        Settings::from_toml(text, name)
            .expect("loads")
            .model()
            .expect("valid")
    }

    #[test]
    fn twist_scene_has_a_translucent_surface_per_curved_face() {
        let m = model();
        let mesh = twist_mesh(&m, &TwistLayers::default());
        let faces: usize = m
            .pushers
            .iter()
            .map(|p| p.curved.as_ref().map_or(0, |c| c.faces.len()))
            .sum();
        assert!(mesh.translucent.len() >= faces * (crate::model::CURVED_SAMPLES - 1));
        let without = twist_mesh(
            &m,
            &TwistLayers {
                curved: false,
                uncertain: false,
                ..TwistLayers::default()
            },
        );
        assert!(without.translucent.is_empty());
    }

    #[test]
    fn wrench_set_points_lie_on_the_drawn_ellipsoid_and_normals_are_perpendicular() {
        let m = model();
        let c = m.pushers[0].construction.as_ref().expect("construction");
        let s = WrenchScale::new(c.surface.force, c.surface.moment);
        let h = MOMENT_HEIGHT as f32;
        for ray in c.boundary.iter().flatten() {
            let p = s.point(ray.support);
            let level = p.x * p.x + p.y * p.y + (p.z / h) * (p.z / h);
            assert!((level - 1.0).abs() < 1e-4, "{level}");
            // The drawn ellipsoid's gradient at p is (x, y, z/h²).
            let grad = Vec3::new(p.x, p.y, p.z / (h * h)).normalize();
            let n = s.normal(c.normal(ray).expect("normal"));
            assert!(n.dot(grad) > 0.9999, "{n} vs {grad}");
        }
    }

    #[test]
    fn the_probe_rod_ends_on_the_unit_sphere_where_the_cones_end() {
        let m = model();
        let mesh = twist_mesh(&m, &TwistLayers::default());
        let tip = probe_tip(&m).expect("a probe");
        let mut reached = 0.0f32;
        for v in &mesh.vertices {
            let p = Vec3::from(v.pos);
            let on_axis = [p.x, p.y, p.z].iter().filter(|c| c.abs() < 0.05).count() >= 2;
            if !on_axis {
                assert!(
                    p.length() <= 1.0 + PROBE_RADIUS + 1e-4,
                    "{p} pokes past the unit sphere"
                );
            }
            if (p.normalize_or_zero() - tip).length() < 0.05 {
                reached = reached.max(p.length());
            }
        }
        assert!(reached > 0.99, "the rod reaches the sphere ({reached})");
    }

    #[test]
    fn step_3_magnifies_a_weight_too_small_to_see_and_step_4_is_true_scale() {
        let m = model();
        let c = m.pushers[0].construction.as_ref().expect("construction");
        let s = WrenchScale::new(c.surface.force, c.surface.moment);
        let true_shift = s.point(c.apex);
        assert!(
            true_shift.length() < MIN_SHIFT,
            "at 25 N the weight is a few pixels"
        );
        let k = shift_magnification(c);
        assert!(k > 1.0 && (true_shift * k).length() >= MIN_SHIFT);
        let has = |mesh: &Mesh, at: Vec3| {
            mesh.vertices
                .iter()
                .any(|v| (Vec3::from(v.pos) - at).length() < 1e-4)
        };
        assert!(
            has(&wrench_mesh(&m, 0, 3), true_shift * k),
            "step 3 draws the magnified tip"
        );
        assert!(has(&wrench_mesh(&m, 0, 4), true_shift), "step 4 is at true scale");
    }

    #[test]
    fn lesson_steps_add_geometry() {
        let m = model();
        let sizes: Vec<usize> = (1..=LESSON_STEPS)
            .map(|k| {
                let mesh = wrench_mesh(&m, 0, k);
                mesh.triangle_count() + mesh.lines.len()
            })
            .collect();
        assert!(sizes.windows(2).all(|w| w[1] >= w[0]), "{sizes:?}");
        assert!(sizes[LESSON_STEPS - 1] > sizes[0]);
    }

    #[test]
    fn a_face_broken_by_the_other_corner_is_drawn_as_separate_runs() {
        let arc = |a: f32| Vec3::new(a.cos(), a.sin(), 0.0);
        // Spacing growing smoothly, then a gap where rays were removed.
        let mut points: Vec<Vec3> = (0..10).map(|k| arc(0.01 * (k * k) as f32)).collect();
        points.extend((0..5).map(|k| arc(1.5 + 0.2 * k as f32)));
        let r = runs(&points);
        assert_eq!(r.iter().map(|r| r.len()).collect::<Vec<_>>(), [10, 5]);
        assert_eq!(runs(&points[..10]).len(), 1, "smoothly growing spacing is no gap");
    }

    #[test]
    fn a_box_adds_the_robust_surfaces_and_their_layer_hides_them() {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        crate::ui::controls::set_uncertainty(&mut s, 0.1, 0.1, 0.1);
        let m = s.model().expect("valid");
        assert!(m.pushers.iter().all(|p| p.robust.is_some()));
        let with = twist_mesh(&m, &TwistLayers::default());
        let without = twist_mesh(
            &m,
            &TwistLayers {
                robust: false,
                ..TwistLayers::default()
            },
        );
        assert!(with.translucent.len() > without.translucent.len() + 100);
        assert_eq!(
            without.translucent.len(),
            twist_mesh(&model(), &TwistLayers::default()).translucent.len()
        );
    }
}
