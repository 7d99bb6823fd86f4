//! How far each curved face of the exact motion cone bends away from the
//! flat face of the polyhedral cone through the same two edges (DESIGN
//! §3.5, "Curved faces"). This is the paper's central geometric claim made
//! measurable: with gravity in the plane the faces are curved, without it
//! (or on a horizontal table) they are flat.
//!
//! Angles are measured in the view's metric `[Vx, Vz, ωy·L]` (`L` the
//! object's radius of gyration), where the cones are drawn, so the number
//! beside a picture is the angle the picture shows.

use crate::curved::CurvedCone;
use crate::spatial::{Twist, Vec3};
use crate::wrench_set::Ray;

/// The step (rad) across a face at which [`FaceBend::of_cone_judged`] asks
/// the stick test which side is the cone's inside.
pub const SIDE_STEP: f64 = 1e-4;

/// One face of the exact cone against the flat face through its two edges.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceBend {
    /// Per sampled ray of the face, from its first edge to its last: the
    /// angle along the flat face from the first edge, and the signed angle
    /// out of the flat face's plane, positive away from the cone's inside
    /// (a bulge), both in rad.
    pub profile: Vec<[f64; 2]>,
    /// The largest angle out of the flat face (rad), `≥ 0`.
    pub max: f64,
    /// The angle between the face's two edges (rad), in `(0, π)`.
    pub span: f64,
}

/// A twist as a unit direction of the view's metric; `None` for zero.
fn view_dir(v: Twist, length: f64) -> Option<Vec3> {
    let d = Vec3::new(v.0.x, v.0.y, v.0.z * length);
    let n = d.norm();
    (n > 0.0 && n.is_finite()).then(|| d / n)
}

impl FaceBend {
    /// The bend of `face` (rays from one edge to the next, as
    /// [`CurvedCone::faces`] holds them) against the plane through its end
    /// rays, with `inside` a direction on the cone's inner side of that
    /// plane (it orients the sign). `None` when the face has fewer than two
    /// rays or its edges are (anti)parallel, where no flat face exists.
    pub fn new(face: &[Ray], inside: Vec3, length: f64) -> Option<Self> {
        let dirs: Vec<Vec3> = face.iter().filter_map(|r| view_dir(r.twist, length)).collect();
        let (&e0, &e1) = (dirs.first()?, dirs.last()?);
        let normal = e0.cross(&e1);
        if dirs.len() < 2 || normal.norm() < 1e-9 {
            return None;
        }
        // Orient the normal outward: the cone's inside is on its negative side.
        let mut n = normal.normalize();
        if n.dot(&inside) > 0.0 {
            n = -n;
        }
        // Along the flat face from e0 toward e1.
        let mut w = n.cross(&e0);
        if w.dot(&e1) < 0.0 {
            w = -w;
        }
        let profile: Vec<[f64; 2]> = dirs
            .iter()
            .map(|d| [d.dot(&w).atan2(d.dot(&e0)), d.dot(&n).clamp(-1.0, 1.0).asin()])
            .collect();
        let max = profile.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
        Some(Self {
            profile,
            max,
            span: e1.dot(&w).atan2(e1.dot(&e0)),
        })
    }

    /// Every face of `cone`, in order, oriented by the mean of all its rays
    /// (inside a cone narrower than a half-space).
    pub fn of_cone(cone: &CurvedCone, length: f64) -> Vec<Option<Self>> {
        let inside: Vec3 = cone
            .faces
            .iter()
            .flatten()
            .filter_map(|r| view_dir(r.twist, length))
            .sum();
        cone.faces.iter().map(|f| Self::new(f, inside, length)).collect()
    }

    /// Every face of `cone`, in order, each oriented by `sticks` (the exact
    /// stick test of the cone's pusher, DESIGN §3.4) where it matters: at
    /// the face's middle ray, a step of [`SIDE_STEP`] across the flat
    /// face's plane one way sticks and the other way slips, so the cone's
    /// inside is known there. The mean of all rays ([`Self::of_cone`]) is
    /// not inside a cone wider than a half-space (the T's cones sweep up
    /// to half a turn), and there it signed bends the wrong way. A face
    /// where both steps agree keeps the mean's orientation.
    pub fn of_cone_judged(
        cone: &CurvedCone,
        length: f64,
        sticks: impl Fn(Twist) -> bool,
    ) -> Vec<Option<Self>> {
        let mean: Vec3 = cone
            .faces
            .iter()
            .flatten()
            .filter_map(|r| view_dir(r.twist, length))
            .sum();
        let twist = |d: Vec3| Twist::new(d.x, d.y, d.z / length);
        cone.faces
            .iter()
            .map(|f| {
                let dirs: Vec<Vec3> = f.iter().filter_map(|r| view_dir(r.twist, length)).collect();
                let (&e0, &e1, &mid) = (dirs.first()?, dirs.last()?, dirs.get(dirs.len() / 2)?);
                let n = e0.cross(&e1).try_normalize(1e-12)?;
                let plus = sticks(twist((mid + SIDE_STEP * n).normalize()));
                let minus = sticks(twist((mid - SIDE_STEP * n).normalize()));
                let inside = match (plus, minus) {
                    (true, false) => n,
                    (false, true) => -n,
                    _ => mean,
                };
                Self::new(f, inside, length)
            })
            .collect()
    }

    /// The largest bend over all faces of `cone` (rad); 0 when none has a
    /// flat face to compare with.
    pub fn largest(cone: &CurvedCone, length: f64) -> f64 {
        Self::of_cone(cone, length)
            .iter()
            .flatten()
            .map(|b| b.max)
            .fold(0.0, f64::max)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;
    use crate::wrench_set::WrenchSet;

    fn scenario(text: &str) -> Scenario {
        Scenario::from_toml(text, "test.toml").unwrap()
    }

    const RECT: &str = include_str!("../../assets/scenarios/rect-validation.toml");

    /// The largest bend of every pusher's face at grip `grip`, in degrees.
    fn bends(s: &Scenario, grip: f64) -> Vec<f64> {
        let grasp = s.grasp_at(&s.task.start, grip);
        let set = WrenchSet::new(&grasp).unwrap();
        let length = s.object.characteristic_length();
        s.pushers
            .iter()
            .map(|p| FaceBend::largest(&CurvedCone::new(&set, &p.friction_cone, 64), length).to_degrees())
            .collect()
    }

    #[test]
    fn faces_are_flat_without_gravity_and_on_a_horizontal_table() {
        let s = scenario(RECT);
        let grasp = s.grasp_at(&s.task.start, 10.0).without_gravity();
        let set = WrenchSet::new(&grasp).unwrap();
        let length = s.object.characteristic_length();
        for p in &s.pushers {
            let bend = FaceBend::largest(&CurvedCone::new(&set, &p.friction_cone, 64), length);
            assert!(bend < 1e-9, "{}: {bend} rad without gravity", p.name);
        }
        let table = scenario(
            &RECT
                .replace("plane = \"vertical\"", "plane = \"horizontal\"")
                .replace("force = 45", "# force = 45")
                .replace("fingers = 2", "fingers = 1"),
        );
        assert!(table.gravity.support() != s.gravity.support());
        for (p, b) in table.pushers.iter().zip(bends(&table, table.grasp.force)) {
            assert!(b < 1e-7, "{}: {b} deg on a horizontal table", p.name);
        }
    }

    #[test]
    fn faces_bend_more_as_the_grip_drops() {
        let s = scenario(RECT);
        let strong = bends(&s, 45.0);
        let weak = bends(&s, 3.0);
        for ((p, a), b) in s.pushers.iter().zip(&strong).zip(&weak) {
            assert!(
                *a > 0.01 && b > a,
                "{}: {a:.3} deg at 45 N, {b:.3} deg at 3 N",
                p.name
            );
        }
    }

    const T: &str = include_str!("../../assets/scenarios/t-shape-regrasp.toml");

    /// The sign is the stick test's: at a face's furthest ray, the cone's
    /// inside is on the flat face's side when the face bulges outward
    /// (`out > 0`), on the far side when it bends inward. On the T's `left`
    /// (faces between nearly opposite edges, each half a turn) the mean of
    /// the rays oriented both big faces inward, which no thin cone can do;
    /// judged, one bends out and the other in, as a bent sheet does.
    #[test]
    fn a_judged_bend_is_outward_exactly_where_the_cone_lies_toward_the_flat_face() {
        let mut checked = 0;
        for (text, grips) in [(T, [25.0, 12.0, 8.0]), (RECT, [45.0, 10.0, 5.0])] {
            let s = scenario(text);
            let length = s.object.characteristic_length();
            for grip in grips {
                let grasp = s.grasp_at(&s.task.start, grip);
                let Some(set) = WrenchSet::new(&grasp) else {
                    continue;
                };
                for p in &s.pushers {
                    let cone = CurvedCone::new(&set, &p.friction_cone, 64);
                    let judge = |v: Twist| crate::stick::sticks(&grasp, &p.friction_cone, v);
                    for (bend, face) in FaceBend::of_cone_judged(&cone, length, judge)
                        .iter()
                        .zip(&cone.faces)
                    {
                        let Some(bend) = bend else { continue };
                        let k = (0..bend.profile.len())
                            .max_by(|&a, &b| bend.profile[a][1].abs().total_cmp(&bend.profile[b][1].abs()))
                            .unwrap();
                        let out = bend.profile[k][1];
                        if out.abs() < 0.05f64.to_radians() {
                            continue;
                        }
                        let d = |r: &Ray| view_dir(r.twist, length).unwrap();
                        let (e0, e1, ray) = (d(&face[0]), d(&face[face.len() - 1]), d(&face[k]));
                        // The flat face's normal, on the ray's side of it.
                        let mut n = e0.cross(&e1).normalize();
                        if n.dot(&ray) < 0.0 {
                            n = -n;
                        }
                        let at = |v: Vec3| {
                            let v = v.normalize();
                            judge(Twist::new(v.x, v.y, v.z / length))
                        };
                        let toward = at(ray - SIDE_STEP * n);
                        let away = at(ray + SIDE_STEP * n);
                        assert_ne!(
                            toward, away,
                            "{} at {grip} N: the ray is not on the boundary",
                            p.name
                        );
                        assert_eq!(
                            toward,
                            out > 0.0,
                            "{} at {grip} N: out {:.2}°, span {:.1}°",
                            p.name,
                            out.to_degrees(),
                            bend.span.to_degrees()
                        );
                        checked += 1;
                    }
                }
            }
        }
        assert!(checked > 10, "{checked}");
    }

    #[test]
    fn a_profile_runs_from_one_edge_to_the_other_on_the_flat_face() {
        let s = scenario(RECT);
        let grasp = s.grasp_at(&s.task.start, 5.0);
        let set = WrenchSet::new(&grasp).unwrap();
        let cone = CurvedCone::new(&set, &s.pushers[0].friction_cone, 32);
        for bend in FaceBend::of_cone(&cone, s.object.characteristic_length())
            .iter()
            .flatten()
        {
            let (first, last) = (bend.profile[0], bend.profile[bend.profile.len() - 1]);
            assert!(first[0].abs() < 1e-12 && first[1].abs() < 1e-12);
            assert!((last[0] - bend.span).abs() < 1e-9 && last[1].abs() < 1e-9);
            assert!(bend.span > 0.0 && bend.span < std::f64::consts::PI);
        }
    }
}
