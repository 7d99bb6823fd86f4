//! A scenario built around an outline (DESIGN §5.10, §6.10): three line
//! pushers on the outermost faces pushing right, left and up (`left`,
//! `right`, `bottom`, as on the shipped T), the finger patch where the
//! object gives it the most room, and the start at q = 0. The viewer's
//! templates put their outline into the file being edited with
//! [`fit_outline`]; `mcone import` (and the viewer's import of a drawing)
//! makes a whole new file with [`skeleton`]. One implementation, so a
//! template and an imported drawing of the same outline get the same
//! pushers and the same patch.
//!
//! Works on the file's own vertex list (mm), not the core's polygon, which
//! merges vertices on a straight run: the pushers' faces are the file's.

use super::file::{GraspFile, ObjectFile, PusherFile, ScenarioFile, TaskFile};
use super::validate::{MAX_GRIP, MIN_GRIP};
use super::{Scenario, ScenarioError};
use crate::geometry::Polygon;
use crate::kinematics::Pose;
use crate::planner::FEASIBLE_MARGIN;
use crate::spatial::{Twist, Vec2};
use crate::stick::stick_margin;

/// A point of the file, mm.
pub type Mm = [f64; 2];

/// The three pushers: name and the direction each pushes the object.
pub const OUTER_PUSHERS: [(&str, Mm); 3] = [
    ("left", [1.0, 0.0]),
    ("right", [-1.0, 0.0]),
    ("bottom", [0.0, 1.0]),
];

/// The pushers' friction when there is no file to take it from: rubber
/// coated, as on every shipped scenario.
pub const PUSHER_FRICTION: f64 = 0.8;
/// The finger pads' friction of a new file (rubber on a part).
pub const FINGER_FRICTION: f64 = 0.5;
/// The largest patch radius of a new file (mm): the shipped files' 4–5 mm.
pub const PATCH_RADIUS_MM: f64 = 5.0;
/// The grip of a new file (N per finger) where it holds the object twice over.
pub const GRIP_N: f64 = 20.0;
/// A new file's mass is its area times this (g/mm²): 10 mm thick at
/// 1.2 g/cm³, a printed or moulded plastic part. A placeholder the file's
/// comment asks to replace with the part's weight.
pub const MASS_PER_AREA: f64 = 10.0 * 1.2e-3;

/// `v` to a multiple of `step`, without a `-0`.
fn round_to(v: f64, step: f64) -> f64 {
    (v / step).round() * step + 0.0
}

/// `v` rounded down to two significant digits (a positive value).
fn two_digits_down(v: f64) -> f64 {
    let step = 10f64.powi(v.log10().floor() as i32 - 1);
    (v / step).floor() * step
}

/// `v` rounded up to two significant digits (a positive value).
fn two_digits_up(v: f64) -> f64 {
    let step = 10f64.powi(v.log10().floor() as i32 - 1);
    (v / step).ceil() * step
}

fn lerp(a: Mm, b: Mm, t: f64) -> Mm {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}

/// The inward normal of the counter-clockwise outline's face `a`–`b`.
fn inward(a: Mm, b: Mm) -> Vec2 {
    let d = Vec2::new(b[0] - a[0], b[1] - a[1]).normalize();
    Vec2::new(-d.y, d.x)
}

/// The file's edge `k`: from vertex `k` to the next one.
fn edge(outline: &[Mm], k: usize) -> (Mm, Mm) {
    (outline[k], outline[(k + 1) % outline.len()])
}

/// A point the file writes: a ten-thousandth of a millimetre, far inside
/// the format's tolerance of "on the outline" (10⁻³ mm, DESIGN §5.4).
fn tidy(p: Mm) -> Mm {
    p.map(|v| round_to(v, 1e-4))
}

/// The outline in metres, as the core's polygon, if it is a valid one.
fn polygon(outline: &[Mm]) -> Option<Polygon> {
    Polygon::new(outline.iter().map(|v| Vec2::new(v[0], v[1]) * 1e-3).collect()).ok()
}

/// A line pusher called `name` over the middle 60 % of the outermost face
/// that pushes along `push`: of the faces whose inward normal is nearest
/// `push`, the one farthest against it (the T's bar end, not its stem
/// side). The normal is written to four decimals (the format allows a lean
/// of 1°), exact for an axis-aligned face. `outline` has at least one edge.
pub fn outer_face_pusher(outline: &[Mm], name: &str, push: Mm, friction: f64) -> PusherFile {
    let dir = Vec2::new(push[0], push[1]);
    let score = |k: usize| {
        let (a, b) = edge(outline, k);
        let along = inward(a, b).dot(&dir);
        let mid = lerp(a, b, 0.5);
        // Normals within a degree tie; then the farthest face wins.
        ((along * 60.0).round(), -Vec2::new(mid[0], mid[1]).dot(&dir))
    };
    let k = (0..outline.len())
        .max_by(|&x, &y| {
            score(x)
                .partial_cmp(&score(y))
                .unwrap_or(std::cmp::Ordering::Equal)
        })
        .unwrap_or(0);
    let (a, b) = edge(outline, k);
    let n = inward(a, b);
    PusherFile {
        name: name.into(),
        a: Some(tidy(lerp(a, b, 0.2))),
        b: Some(tidy(lerp(a, b, 0.8))),
        at: None,
        normal: [n.x, n.y].map(|v| round_to(v, 1e-4)),
        friction,
    }
}

/// The point of `p` farthest from its outline, on a 40 × 40 grid over its
/// bounding box, with its distance to the outline (both m): the finger
/// patch of radius `r` fits there if anywhere on the grid. When the patch
/// fits at no grid point, the centroid, with no room.
pub fn roomiest(p: &Polygon, r: f64) -> (Vec2, Option<f64>) {
    let (lo, hi) = p.bounds();
    let n = 40;
    let mut best: (Vec2, Option<f64>) = (p.centroid(), None);
    for i in 0..=n {
        for j in 0..=n {
            let q = lo + (hi - lo).component_mul(&Vec2::new(f64::from(i), f64::from(j))) / f64::from(n);
            if let Some(room) = p.disc_clearance(q, r)
                && best.1.is_none_or(|b| room > b)
            {
                best = (q, Some(room));
            }
        }
    }
    (best.0, best.1.map(|room| room + r))
}

/// Put `outline` (mm, counter-clockwise) into `file` as a template does:
/// the outline, its centre of mass the centroid (`com` left out), the
/// three [`OUTER_PUSHERS`] over the middle 60 % of the outermost faces,
/// with the first pusher's friction (or [`PUSHER_FRICTION`]); the finger
/// patch, at the file's radius, where there is most room (0.1 mm); the
/// start at q = 0. The goal is kept where the file is valid with it, else
/// it is a slide one straight push makes (`slide_goal`), so that the
/// goal does not lie on the start (where the editor's goal handle would
/// sit on the start's), and the start only if no such slide exists. Name,
/// mass, grasp forces, gravity and the box are kept.
pub fn fit_outline(file: &mut ScenarioFile, outline: Vec<Mm>) {
    file.object.com = None;
    let friction = file.pusher.first().map_or(PUSHER_FRICTION, |p| p.friction);
    file.pusher = OUTER_PUSHERS
        .into_iter()
        .map(|(name, push)| outer_face_pusher(&outline, name, push, friction))
        .collect();
    if let Some(p) = polygon(&outline) {
        let (at, _) = roomiest(&p, file.grasp.patch_radius * 1e-3);
        file.grasp.at = [at.x, at.y].map(|v| round_to(v * 1e3, 0.1));
    }
    let size = polygon(&outline).map(|p| {
        let (lo, hi) = p.bounds();
        [(hi.x - lo.x) * 1e3, (hi.y - lo.y) * 1e3]
    });
    file.object.polygon = outline;
    file.task.start = Some([0.0; 3]);
    if Scenario::from_file(file, "").is_err() {
        file.task.goal = [0.0; 3];
        if let Some(size) = size {
            file.task.goal = slide_goal(file, size);
        }
    }
}

/// A new scenario file around `outline` (mm, counter-clockwise), named
/// `name`, that `mcone` loads: [`fit_outline`]'s object, pushers, patch
/// and start, with what no outline says set to stated placeholders (DESIGN
/// §6.10): the mass from the area ([`MASS_PER_AREA`], three significant
/// digits), the pads' friction [`FINGER_FRICTION`], the patch radius
/// [`PATCH_RADIUS_MM`] or, on a narrow part, half the room at the patch
/// (two digits, rounded down), a vertical grasp plane, the grip
/// [`GRIP_N`] or twice what holds the object at the start, if more (two
/// digits, rounded up); and a goal one straight push of one of its pushers
/// reaches, a slide of a quarter or an eighth of its size, checked by the
/// exact stick test (else the start).
///
/// Refused, as a scenario would be, when the outline itself is not a valid
/// one (fewer than 3 vertices, crossing edges, clockwise…) or the part is
/// too heavy for any grip to hold.
pub fn skeleton(name: &str, outline: Vec<Mm>) -> Result<ScenarioFile, ScenarioError> {
    let refused = |field: &str, reason: String| ScenarioError {
        file: name.to_string(),
        field: field.into(),
        reason,
    };
    let p = Polygon::new(outline.iter().map(|v| Vec2::new(v[0], v[1]) * 1e-3).collect())
        .map_err(|e| refused("object.polygon", format!("the outline {e}")))?;
    let area_mm2 = p.signed_area() * 1e6;
    let mass = significant(area_mm2 * MASS_PER_AREA, 3).clamp(1e-3, 1e6);
    let (_, room) = roomiest(&p, 0.0);
    let (lo, hi) = p.bounds();
    let narrowest = (hi - lo).min() * 1e3;
    let half_room = 0.5 * (room.unwrap_or(0.0) * 1e3).min(0.5 * narrowest);
    if !half_room.is_finite() || half_room < 1e-3 {
        return Err(refused(
            "object.polygon",
            "the outline has no room for a finger patch of 0.001 mm".into(),
        ));
    }
    let radius = PATCH_RADIUS_MM.min(two_digits_down(half_room));
    let mut file = ScenarioFile {
        object: ObjectFile {
            name: name.to_string(),
            polygon: Vec::new(),
            mass,
            com: None,
        },
        grasp: GraspFile {
            at: [0.0; 2],
            force: Some(GRIP_N),
            friction: FINGER_FRICTION,
            patch_radius: radius,
            c: None,
            fingers: None,
        },
        gravity: None,
        pusher: Vec::new(),
        task: TaskFile {
            start: None,
            goal: [0.0; 3],
            tolerance: None,
        },
        uncertainty: None,
    };
    fit_outline(&mut file, outline);
    let s = Scenario::from_file(&file, name)?;
    let need = s.grasp_at(&Pose::new(0.0, 0.0, 0.0), GRIP_N).min_grip_to_hold();
    if 2.0 * need > GRIP_N {
        let grip = two_digits_up(2.0 * need).max(MIN_GRIP);
        if !grip.is_finite() || grip > MAX_GRIP {
            return Err(refused(
                "object.mass",
                format!(
                    "{} g needs {} N per finger to hold; at most {MAX_GRIP} N is accepted",
                    mass,
                    crate::units::show_number(need)
                ),
            ));
        }
        file.grasp.force = Some(grip);
    }
    file.task.goal = slide_goal(&file, [(hi.x - lo.x) * 1e3, (hi.y - lo.y) * 1e3]);
    Ok(file)
}

/// What a [`skeleton`]'s file says of its placeholders, for its comment:
/// the numbers no outline gives, with the values it was given.
pub fn placeholders(file: &ScenarioFile) -> Vec<String> {
    let n = crate::units::show_number;
    let g = &file.grasp;
    let friction = file.pusher.first().map_or(PUSHER_FRICTION, |p| p.friction);
    vec![
        "Placeholders, to replace with the part's and the rig's own numbers:".into(),
        format!(
            "  mass {} g (the area at 10 mm thick and 1.2 g/cm³, within [0.001, 1000000] g: weigh the part),",
            n(file.object.mass)
        ),
        format!(
            "  grip {} N per finger, finger friction {}, patch radius {} mm,",
            g.force.map_or_else(|| "-".into(), n),
            n(g.friction),
            n(g.patch_radius)
        ),
        format!(
            "  the pushers' friction {} (their places are the templates': DESIGN §5.10),",
            n(friction)
        ),
        format!(
            "  and the goal [{}, {}, {}] (a slide one straight push makes, by the exact stick test).",
            n(file.task.goal[0]),
            n(file.task.goal[1]),
            n(file.task.goal[2])
        ),
    ]
}

/// The goal of a new file: the object slid relative to the fingers the
/// way one of its pushers pushes (+X for `left`, −X for `right`, +Z for
/// `bottom`), the pusher with the longest contact first, by a quarter, then
/// an eighth, of the object's `size` that way (mm, 0.5 mm steps): the first
/// slide that one straight push of that pusher makes, by the exact stick
/// test with the planner's margin (DESIGN §3.4, §4) and with the patch on
/// the object, each checked at the slide's eighths; the start if none does.
/// So `mcone plan` on a new file has a plan to find, one push long.
fn slide_goal(file: &ScenarioFile, size: [f64; 2]) -> [f64; 3] {
    let Ok(s) = Scenario::from_file(file, "") else {
        return [0.0; 3];
    };
    let length = |p: &PusherFile| match (p.a, p.b) {
        (Some(a), Some(b)) => (b[0] - a[0]).hypot(b[1] - a[1]),
        _ => 0.0,
    };
    let mut order: Vec<usize> = (0..file.pusher.len()).collect();
    // Stable: equal contacts keep the file's order (left, right, bottom).
    order.sort_by(|&p, &q| length(&file.pusher[q]).total_cmp(&length(&file.pusher[p])));
    let pushes = |k: usize, d: [f64; 2]| {
        let cone = &s.pushers[k].friction_cone;
        // The planner's edges hold one twist for a second (DESIGN §4).
        let v = Twist::from_mm_deg(d[0], d[1], 0.0);
        (0..=8).all(|i| {
            let t = f64::from(i) / 8.0;
            let pose = Pose::from_mm_deg(t * d[0], t * d[1], 0.0);
            s.grasp_maintained(&pose)
                && stick_margin(&s.grasp_at(&pose, s.grasp.force), cone, v) >= 2.0 * FEASIBLE_MARGIN
        })
    };
    for fraction in [0.25, 0.125] {
        for &k in &order {
            let n = file.pusher[k].normal;
            let d = [0, 1].map(|i| round_to(n[i] * fraction * size[i], 0.5));
            if (d[0] != 0.0 || d[1] != 0.0) && pushes(k, d) {
                return [d[0], d[1], 0.0];
            }
        }
    }
    [0.0; 3]
}

/// `v` to `digits` significant digits.
fn significant(v: f64, digits: i32) -> f64 {
    if v == 0.0 || !v.is_finite() {
        return v;
    }
    let step = 10f64.powi(v.abs().log10().floor() as i32 - digits + 1);
    (v / step).round() * step
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // the files' exact numbers are the point
mod tests {
    use super::*;

    /// A T of the template's default size: 70 × 50 mm, a 20 mm bar and a 20 mm stem.
    fn t_outline() -> Vec<Mm> {
        vec![
            [-10.0, -25.0],
            [10.0, -25.0],
            [10.0, 5.0],
            [35.0, 5.0],
            [35.0, 25.0],
            [-35.0, 25.0],
            [-35.0, 5.0],
            [-10.0, 5.0],
        ]
    }

    #[test]
    fn the_pushers_go_on_the_outermost_faces() {
        let o = t_outline();
        let left = outer_face_pusher(&o, "left", [1.0, 0.0], 0.8);
        // The bar's end face, x = -35, from z = 25 down to 5; not the stem's side.
        assert_eq!(
            (left.a, left.b, left.normal),
            (Some([-35.0, 21.0]), Some([-35.0, 9.0]), [1.0, 0.0])
        );
        let right = outer_face_pusher(&o, "right", [-1.0, 0.0], 0.8);
        assert_eq!(
            (right.a, right.b, right.normal),
            (Some([35.0, 9.0]), Some([35.0, 21.0]), [-1.0, 0.0])
        );
        let bottom = outer_face_pusher(&o, "bottom", [0.0, 1.0], 0.8);
        assert_eq!((bottom.a, bottom.b), (Some([-6.0, -25.0]), Some([6.0, -25.0])));
    }

    #[test]
    fn the_patch_goes_where_there_is_most_room() {
        // A 40 × 20 rectangle: the most room is on its middle line, 10 mm
        // from its long faces.
        let p = polygon(&[[-20.0, -10.0], [20.0, -10.0], [20.0, 10.0], [-20.0, 10.0]]).unwrap();
        let (at, room) = roomiest(&p, 0.004);
        assert!(at.y.abs() < 1e-12, "{at:?}");
        assert!((room.unwrap() - 0.010).abs() < 1e-12, "{room:?}");
        // No room for a disc wider than the part.
        assert_eq!(roomiest(&p, 0.011).1, None);
    }

    #[test]
    fn fitting_keeps_the_goal_only_where_the_patch_stays_on() {
        let text = include_str!("../../../assets/scenarios/t-shape-regrasp.toml");
        let mut file: ScenarioFile = toml::from_str(text).unwrap();
        let kept = file.clone();
        fit_outline(&mut file, t_outline());
        assert_eq!(file.object.mass, kept.object.mass);
        assert_eq!(file.grasp.force, kept.grasp.force);
        assert_eq!(file.object.com, None);
        assert_eq!(file.task.start, Some([0.0; 3]));
        assert!(Scenario::from_file(&file, "t").is_ok());
        let names: Vec<&str> = file.pusher.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["left", "right", "bottom"]);
        assert!(file.pusher.iter().all(|p| p.friction == 0.8));
        // A small square: the T's goal would take the patch off it, so the
        // goal is a slide apart from the start (issue 28: a goal on the
        // start hid its handle under the start's), still a valid file.
        let mut small = kept.clone();
        fit_outline(
            &mut small,
            vec![[-6.0, -6.0], [6.0, -6.0], [6.0, 6.0], [-6.0, 6.0]],
        );
        assert_ne!(small.task.goal, [0.0; 3]);
        assert_eq!(small.task.goal[2], 0.0);
        assert!(Scenario::from_file(&small, "small").is_ok());
        assert_eq!(small.grasp.at, [0.0, 0.0]);
    }

    #[test]
    fn a_skeleton_loads_and_asks_for_a_slide() {
        let file = skeleton("T", t_outline()).unwrap();
        let s = Scenario::from_file(&file, "T").unwrap();
        assert_eq!(file.object.mass, 24.0); // 2000 mm² × 0.012 g/mm²
        assert_eq!(file.grasp.patch_radius, 5.0);
        assert_eq!(file.gravity, None);
        assert_eq!(file.object.com, None);
        // A slide the way a pusher pushes, with the patch on the T all the way.
        let [x, z, theta] = file.task.goal;
        assert_eq!(theta, 0.0);
        assert!((x != 0.0) != (z > 0.0), "{:?}", file.task.goal);
        for k in 0..=8 {
            let t = f64::from(k) / 8.0;
            assert!(s.grasp_maintained(&Pose::from_mm_deg(t * x, t * z, 0.0)));
        }
        let g = s.grasp_at(&s.task.start, s.grasp.force);
        assert!(2.0 * g.min_grip_to_hold() <= s.grasp.force);
        // Written and read back, it is the same file.
        let back: ScenarioFile = toml::from_str(&file.to_toml()).unwrap();
        assert_eq!(back, file);
    }

    #[test]
    fn a_narrow_or_heavy_part_gets_a_patch_and_grip_that_fit() {
        // 200 × 3 mm: the patch shrinks to half the 1.5 mm room.
        let strip = vec![[-100.0, -1.5], [100.0, -1.5], [100.0, 1.5], [-100.0, 1.5]];
        let file = skeleton("strip", strip).unwrap();
        assert_eq!(file.grasp.patch_radius, 0.75);
        assert!(Scenario::from_file(&file, "strip").is_ok());
        // 2 m × 1 m: 24 kg of plastic needs more than 20 N per finger.
        let plate = vec![
            [-1000.0, -500.0],
            [1000.0, -500.0],
            [1000.0, 500.0],
            [-1000.0, 500.0],
        ];
        let file = skeleton("plate", plate).unwrap();
        assert_eq!(file.object.mass, 24_000.0);
        let s = Scenario::from_file(&file, "plate").unwrap();
        let need = s.grasp_at(&s.task.start, 1.0).min_grip_to_hold();
        assert!(
            s.grasp.force >= 2.0 * need && s.grasp.force < 2.2 * need,
            "{} {need}",
            s.grasp.force
        );
    }

    #[test]
    fn a_bad_outline_is_refused_as_a_scenario_would_be() {
        let bow_tie = vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
        let e = skeleton("bow.svg", bow_tie).unwrap_err();
        assert_eq!(e.field, "object.polygon");
        assert!(e.reason.contains("cross"), "{e}");
    }
}
