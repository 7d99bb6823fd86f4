//! The exact motion cone as a *set* of twist directions, for the grasps where
//! the core has no ray-by-ray boundary to sweep.
//!
//! When the fingers alone hold the object (`γ < 0`, DESIGN §3.5) each pusher
//! wrench direction gives exactly one ray and the core's `CurvedCone` draws
//! the cone. When they cannot, a pusher may still carry the rest of the
//! weight: the exact stick test (§3.4) then accepts some twists, but a wrench
//! direction meets the limit surface twice or not at all, so there is no
//! one-ray-per-direction boundary. The cone still exists as a set, and this
//! module draws it: it asks a verdict (the core's `sticks`, passed in) at the
//! vertices of a fine geodesic sphere of display directions, fills the
//! triangles that stick, and finds the rim by bisection along the sphere
//! between a sticking and a slipping vertex, so every rim point is on the
//! exact boundary to within [`RIM_TOL`] rad. Only the sampling lives here;
//! every verdict is the core's.

use glam::{DVec3, Vec3};
use std::collections::HashMap;
use std::sync::OnceLock;

/// Subdivisions of the icosahedron: level 4 has 2562 vertices, about 3.6°
/// apart — fine enough for the cones of the shipped scenarios, cheap enough
/// (a few ms for three pushers) to recompute on every slider move.
const LEVEL: u32 = 4;
/// Angular accuracy of the rim (rad).
pub const RIM_TOL: f64 = 1e-6;

/// The sampled set of directions that stick, in view directions
/// `[Vx, Vz, ωy·L]` (unit length).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StickRegion {
    /// Pieces of the unit sphere inside the set (triangles, clipped at the rim).
    pub inside: Vec<[Vec3; 3]>,
    /// The set's boundary as segments on the unit sphere.
    pub rim: Vec<[Vec3; 2]>,
    /// Fraction of the sphere's sample directions that stick.
    pub fraction: f64,
}

impl StickRegion {
    /// True when no sampled direction sticks.
    pub fn is_empty(&self) -> bool {
        self.inside.is_empty() && self.rim.is_empty()
    }

    /// Sample `sticks` (a verdict on a view direction) over the sphere.
    pub fn sample(sticks: impl Fn(DVec3) -> bool) -> Self {
        let sphere = sphere();
        let inside: Vec<bool> = sphere.vertices.iter().map(|&d| sticks(d)).collect();
        let mut crossings: HashMap<(u32, u32), DVec3> = HashMap::new();
        let mut cross = |a: u32, b: u32| -> DVec3 {
            let key = (a.min(b), a.max(b));
            *crossings.entry(key).or_insert_with(|| {
                // Bisect from the sticking end toward the slipping one.
                let (lo, hi) = if inside[a as usize] { (a, b) } else { (b, a) };
                let (p, q) = (sphere.vertices[lo as usize], sphere.vertices[hi as usize]);
                let (mut s, mut t) = (0.0_f64, 1.0_f64);
                let at = |u: f64| (p * (1.0 - u) + q * u).normalize();
                while (t - s) * p.angle_between(q) > RIM_TOL {
                    let m = 0.5 * (s + t);
                    if sticks(at(m)) { s = m } else { t = m }
                }
                at(s)
            })
        };
        let mut region = Self {
            fraction: inside.iter().filter(|&&x| x).count() as f64 / inside.len() as f64,
            ..Self::default()
        };
        let f = |d: DVec3| d.as_vec3();
        for t in &sphere.triangles {
            let n = t.iter().filter(|&&i| inside[i as usize]).count();
            let v = |k: usize| sphere.vertices[t[k] as usize];
            match n {
                3 => region.inside.push([f(v(0)), f(v(1)), f(v(2))]),
                1 | 2 => {
                    // Rotate so corner 0 is the odd one out (the lone inside
                    // corner when n = 1, the lone outside one when n = 2).
                    let odd = (0..3).find(|&k| inside[t[k] as usize] == (n == 1)).unwrap_or(0);
                    let (i0, i1, i2) = (t[odd], t[(odd + 1) % 3], t[(odd + 2) % 3]);
                    let (c1, c2) = (cross(i0, i1), cross(i0, i2));
                    let (p0, p1, p2) = (
                        sphere.vertices[i0 as usize],
                        sphere.vertices[i1 as usize],
                        sphere.vertices[i2 as usize],
                    );
                    region.rim.push([f(c1), f(c2)]);
                    if n == 1 {
                        region.inside.push([f(p0), f(c1), f(c2)]);
                    } else {
                        region.inside.push([f(c1), f(p1), f(p2)]);
                        region.inside.push([f(c1), f(p2), f(c2)]);
                    }
                }
                _ => {}
            }
        }
        region
    }
}

/// A geodesic sphere: unit vertices and counter-clockwise triangles.
struct Sphere {
    vertices: Vec<DVec3>,
    triangles: Vec<[u32; 3]>,
}

/// The subdivided icosahedron, built once.
fn sphere() -> &'static Sphere {
    static SPHERE: OnceLock<Sphere> = OnceLock::new();
    SPHERE.get_or_init(|| {
        let p = (1.0 + 5f64.sqrt()) / 2.0;
        let mut vertices: Vec<DVec3> = [
            (-1.0, p, 0.0),
            (1.0, p, 0.0),
            (-1.0, -p, 0.0),
            (1.0, -p, 0.0),
            (0.0, -1.0, p),
            (0.0, 1.0, p),
            (0.0, -1.0, -p),
            (0.0, 1.0, -p),
            (p, 0.0, -1.0),
            (p, 0.0, 1.0),
            (-p, 0.0, -1.0),
            (-p, 0.0, 1.0),
        ]
        .iter()
        .map(|&(x, y, z)| DVec3::new(x, y, z).normalize())
        .collect();
        let mut triangles: Vec<[u32; 3]> = vec![
            [0, 11, 5],
            [0, 5, 1],
            [0, 1, 7],
            [0, 7, 10],
            [0, 10, 11],
            [1, 5, 9],
            [5, 11, 4],
            [11, 10, 2],
            [10, 7, 6],
            [7, 1, 8],
            [3, 9, 4],
            [3, 4, 2],
            [3, 2, 6],
            [3, 6, 8],
            [3, 8, 9],
            [4, 9, 5],
            [2, 4, 11],
            [6, 2, 10],
            [8, 6, 7],
            [9, 8, 1],
        ];
        for _ in 0..LEVEL {
            let mut mid: HashMap<(u32, u32), u32> = HashMap::new();
            let mut half = |a: u32, b: u32, v: &mut Vec<DVec3>| -> u32 {
                *mid.entry((a.min(b), a.max(b))).or_insert_with(|| {
                    v.push((v[a as usize] + v[b as usize]).normalize());
                    (v.len() - 1) as u32
                })
            };
            let mut next = Vec::with_capacity(triangles.len() * 4);
            for [a, b, c] in triangles {
                let (ab, bc, ca) = (
                    half(a, b, &mut vertices),
                    half(b, c, &mut vertices),
                    half(c, a, &mut vertices),
                );
                next.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
            }
            triangles = next;
        }
        Sphere { vertices, triangles }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cap of half-angle `a` around `axis`.
    fn cap(axis: DVec3, a: f64) -> impl Fn(DVec3) -> bool {
        move |d: DVec3| d.angle_between(axis) <= a
    }

    #[test]
    fn the_sphere_is_closed_and_fine() {
        let s = sphere();
        assert_eq!(s.vertices.len(), 10 * 4usize.pow(LEVEL) + 2);
        assert_eq!(s.triangles.len(), 20 * 4usize.pow(LEVEL));
        assert!(s.vertices.iter().all(|v| (v.length() - 1.0).abs() < 1e-12));
    }

    #[test]
    fn a_cap_s_rim_lies_on_its_boundary_and_its_area_matches() {
        let axis = DVec3::new(0.3, -0.5, 0.8).normalize();
        let a = 0.6;
        let r = StickRegion::sample(cap(axis, a));
        assert!(!r.rim.is_empty());
        for p in r.rim.iter().flatten() {
            let err = (p.as_dvec3().normalize().angle_between(axis) - a).abs();
            assert!(err < 1e-5, "rim point {err} rad off the boundary");
        }
        // A cap covers (1 − cos a)/2 of the sphere.
        let expect = (1.0 - a.cos()) / 2.0;
        assert!((r.fraction - expect).abs() < 0.01, "{} vs {expect}", r.fraction);
        // Every filled piece is inside the cap.
        for t in &r.inside {
            let c = (t[0] + t[1] + t[2]).as_dvec3().normalize();
            assert!(c.angle_between(axis) <= a + 1e-3);
        }
    }

    #[test]
    fn nothing_sticks_gives_an_empty_region_and_everything_no_rim() {
        assert!(StickRegion::sample(|_| false).is_empty());
        let all = StickRegion::sample(|_| true);
        assert!(all.rim.is_empty() && !all.inside.is_empty());
        assert!((all.fraction - 1.0).abs() < 1e-12);
    }
}
