//! Tests of the cuts: analytic shapes (a disc, an annulus) and the shipped
//! T-shape against the stick test the viewer's slice samples today.

use super::*;
use crate::Scenario;
use crate::wrench_set::WrenchSet;

const T: &str = include_str!("../../../assets/scenarios/t-shape-regrasp.toml");

/// mm/s → m/s.
const MM: f64 = 1e-3;

fn plane(omega_deg: f64) -> Plane {
    Plane {
        omega: omega_deg.to_radians(),
        length: 0.02,
    }
}

/// The plane point of twist `v` (m/s).
fn at(v: Twist) -> [f64; 2] {
    [v.0.x, v.0.y]
}

#[test]
fn a_round_set_is_one_counter_clockwise_loop_on_its_circle() {
    let (c, r) = ([3.0 * MM, -2.0 * MM], 7.0 * MM);
    let window = Window::Disc { radius: 25.0 * MM };
    let cut = Cut::trace(&plane(20.0), &window, GRID, &[], |v| {
        let p = at(v);
        (p[0] - c[0]).hypot(p[1] - c[1]) <= r
    });
    assert_eq!(cut.loops.len(), 1);
    let l = &cut.loops[0];
    assert!(twice_area(l) > 0.0, "counter-clockwise");
    for p in l {
        let err = ((p[0] - c[0]).hypot(p[1] - c[1]) - r).abs();
        // The direction tolerance at |v| ≈ 25 mm/s is ~2e-6 m/s.
        assert!(err < 1e-5 * r + 4e-6, "{err}");
    }
    let area = std::f64::consts::PI * r * r;
    assert!(
        (cut.area() - area).abs() < 5e-3 * area,
        "{} vs {area}",
        cut.area()
    );
    // Smooth: every chord's midpoint is within the bend tolerance of the
    // circle, and no stretch of it is longer than a few degrees of arc.
    let n = l.len();
    for k in 0..n {
        let (a, b) = (l[k], l[(k + 1) % n]);
        let m = [0.5 * (a[0] + b[0]) - c[0], 0.5 * (a[1] + b[1]) - c[1]];
        assert!(
            r - m[0].hypot(m[1]) <= BEND_TOL * window.width() + 1e-9,
            "chord {k}"
        );
        assert!((a[0] - b[0]).hypot(a[1] - b[1]) < 0.1 * r, "chord {k}");
    }
}

#[test]
fn an_annulus_has_a_clockwise_hole_inside_its_outer_loop() {
    let (r0, r1) = (6.0 * MM, 15.0 * MM);
    let window = Window::Rect {
        min: [-20.0 * MM, -20.0 * MM],
        max: [20.0 * MM, 20.0 * MM],
    };
    let cut = Cut::trace(&plane(10.0), &window, GRID, &[], |v| {
        let d = at(v)[0].hypot(at(v)[1]);
        (r0..=r1).contains(&d)
    });
    assert_eq!(cut.loops.len(), 2);
    let pieces = cut.pieces();
    assert_eq!(pieces.len(), 1);
    assert_eq!(pieces[0].holes.len(), 1);
    assert!(twice_area(&pieces[0].holes[0]) < 0.0);
    let area = std::f64::consts::PI * (r1 * r1 - r0 * r0);
    assert!((cut.area() - area).abs() < 5e-3 * area);
    assert!(cut.contains([10.0 * MM, 0.0]) && !cut.contains([0.0, 0.0]) && !cut.contains([19.0 * MM, 0.0]));
    // A line through the centre crosses the ring twice on either side.
    let spans = cut.spans([-20.0 * MM, 0.0], [1.0, 0.0]);
    assert_eq!(spans.len(), 2);
    assert!(
        (spans[0][0] - 5.0 * MM).abs() < 1e-5 && (spans[1][1] - 35.0 * MM).abs() < 1e-5,
        "{spans:?}"
    );
    // Against nothing, the disagreement is the ring's area.
    let area = disagreement_area(&cut, &Cut::default(), &window, 2000);
    assert!((area - cut.area()).abs() < 1e-3 * cut.area(), "{area}");
}

#[test]
fn the_window_clips_exactly() {
    // Everything: the cut is the window itself.
    let disc = Window::Disc { radius: 25.0 * MM };
    let all = Cut::trace(&plane(5.0), &disc, GRID, &[], |_| true);
    assert_eq!(all.loops.len(), 1);
    for p in &all.loops[0] {
        assert!((p[0].hypot(p[1]) - 25.0 * MM).abs() < 1e-12, "{p:?}");
    }
    assert!(
        (all.area() - disc.area()).abs() < 1e-3 * disc.area(),
        "{}",
        all.area()
    );
    let rect = Window::Rect {
        min: [-10.0 * MM, -5.0 * MM],
        max: [30.0 * MM, 5.0 * MM],
    };
    let all = Cut::trace(&plane(5.0), &rect, GRID, &[], |_| true);
    assert!(
        (all.area() - rect.area()).abs() < 1e-4 * rect.area(),
        "{}",
        all.area()
    );
    assert!(Cut::trace(&plane(5.0), &rect, GRID, &[], |_| false).is_empty());
}

/// The T at its start pose and file grip, in SI.
fn t_shape() -> (Scenario, Grasp) {
    let s = Scenario::from_toml(T, "t.toml").expect("the T loads");
    let g = s.grasp_at(&s.task.start, s.grasp.force);
    (s, g)
}

/// The viewer's slice today: a 61×61 grid over the 25 mm/s disc.
fn grid(omega: f64) -> Vec<[f64; 2]> {
    let c = 50.0 / 60.0;
    let mut out = Vec::new();
    for row in 0..61 {
        for col in 0..61 {
            let p = [col as f64 * c - 25.0, 25.0 - row as f64 * c];
            if p[0].hypot(p[1]) <= 25.0 + 1e-9 && !(p == [0.0, 0.0] && omega == 0.0) {
                out.push([p[0] * MM, p[1] * MM]);
            }
        }
    }
    out
}

/// Distance from `p` to the nearest edge of any loop.
fn distance(cut: &Cut, p: [f64; 2]) -> f64 {
    let mut best = f64::INFINITY;
    for l in &cut.loops {
        for k in 0..l.len() {
            let (a, b) = (l[k], l[(k + 1) % l.len()]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / (d[0] * d[0] + d[1] * d[1]).max(1e-30))
                .clamp(0.0, 1.0);
            best = best.min((p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1]));
        }
    }
    best
}

#[test]
fn the_t_s_exact_cuts_agree_with_the_slice_s_grid() {
    let (s, g) = t_shape();
    let window = Window::Disc { radius: 25.0 * MM };
    for omega in [0.0_f64, 30.0, -45.0] {
        let pl = Plane {
            omega: omega.to_radians(),
            length: s.object.characteristic_length(),
        };
        for p in &s.pushers {
            let cut = exact(&g, &p.friction_cone, &pl, &window);
            let mut wrong = 0;
            let points = grid(omega);
            for q in &points {
                let truth = sticks(&g, &p.friction_cone, pl.twist(*q));
                // Only samples next to the polyline may differ: within its
                // tolerance, or by the very tip of a spike thinner than the
                // rings are apart (the T's `left` at ω 30: 0.04 mm/s short).
                if truth != cut.contains(*q) && distance(&cut, *q) > 0.05 * MM {
                    eprintln!(
                        "{} ω {omega}: {q:?} sticks {truth}, {} from the cut",
                        p.name,
                        distance(&cut, *q)
                    );
                    wrong += 1;
                }
            }
            assert_eq!(wrong, 0, "{} at ω {omega}", p.name);
            // The area's share agrees with the grid's count.
            let count = points
                .iter()
                .filter(|q| sticks(&g, &p.friction_cone, pl.twist(**q)))
                .count();
            let share = cut.area() / window.area();
            let counted = count as f64 / points.len() as f64;
            assert!((share - counted).abs() < 0.01, "{}: {share} vs {counted}", p.name);
        }
    }
}

#[test]
fn every_vertex_of_an_exact_cut_is_within_a_hundredth_of_a_degree_of_the_boundary() {
    let (s, g) = t_shape();
    let window = Window::Disc { radius: 25.0 * MM };
    let pl = Plane {
        omega: 30f64.to_radians(),
        length: s.object.characteristic_length(),
    };
    let tol = 0.01f64.to_radians();
    for p in &s.pushers {
        let cut = exact(&g, &p.friction_cone, &pl, &window);
        assert!(!cut.is_empty(), "{}", p.name);
        for l in &cut.loops {
            for &v in l {
                if (v[0].hypot(v[1]) - 25.0 * MM).abs() < 1e-12 {
                    continue; // on the window's rim
                }
                // A circle of plane points that all lie within 0.01° of v's
                // direction holds both a sticking and a slipping twist.
                let t = pl.twist(v);
                let size = (t.0.x.powi(2) + t.0.y.powi(2) + (t.0.z * pl.length).powi(2)).sqrt();
                let r = 0.9 * tol * size;
                let verdicts: Vec<bool> = (0..32)
                    .map(|k| {
                        let a = k as f64 * TAU / 32.0;
                        let q = [v[0] + r * a.cos(), v[1] + r * a.sin()];
                        assert!(pl.angle(v, q) <= tol);
                        sticks(&g, &p.friction_cone, pl.twist(q))
                    })
                    .collect();
                assert!(
                    verdicts.iter().any(|&x| x) && verdicts.iter().any(|&x| !x),
                    "{}: {v:?} is not on the boundary",
                    p.name
                );
            }
        }
    }
}

#[test]
fn the_t_s_polyhedral_cuts_are_its_cones_and_the_disagreement_is_their_difference() {
    let (s, g) = t_shape();
    let set = WrenchSet::new(&g).expect("held at 25 N");
    let window = Window::Disc { radius: 25.0 * MM };
    let pl = Plane {
        omega: 0.0,
        length: s.object.characteristic_length(),
    };
    for p in &s.pushers {
        let cone = MotionCone::polyhedral(&set, &p.friction_cone).expect("a cone");
        let poly = polyhedral(&cone, &pl, &window);
        let exact = exact(&g, &p.friction_cone, &pl, &window);
        let gap = disagreement(&g, &p.friction_cone, &cone, &pl, &window);
        let tol = BEND_TOL * window.width();
        for q in grid(0.0) {
            let v = pl.twist(q);
            if [&poly, &exact, &gap].iter().any(|c| distance(c, q) <= tol) {
                continue;
            }
            assert_eq!(poly.contains(q), cone.contains(v), "{} at {q:?}", p.name);
            let differ = sticks(&g, &p.friction_cone, v) != cone.contains(v);
            assert_eq!(gap.contains(q), differ, "{} at {q:?}", p.name);
        }
        // |A xor B| = |A| + |B| − 2|A ∩ B| ≥ ||A| − |B||, and the scanlines
        // over the two cuts measure the traced difference.
        assert!(gap.area() + 1e-3 * window.area() >= (exact.area() - poly.area()).abs());
        let scanned = disagreement_area(&exact, &poly, &window, 2000);
        assert!(
            (scanned - gap.area()).abs() < 2e-3 * window.area(),
            "{}: {scanned} vs {}",
            p.name,
            gap.area()
        );
    }
}

#[test]
fn a_cut_at_omega_zero_is_sectors_from_the_apex() {
    // At ω = 0 a direction is the angle of (Vx, Vz): each boundary is a
    // straight ray from the origin.
    let (s, g) = t_shape();
    let window = Window::Disc { radius: 25.0 * MM };
    let pl = Plane {
        omega: 0.0,
        length: s.object.characteristic_length(),
    };
    let right = s.pushers.iter().find(|p| p.name == "right").expect("right");
    let cut = exact(&g, &right.friction_cone, &pl, &window);
    for l in &cut.loops {
        for &v in l {
            let r = v[0].hypot(v[1]);
            if r < 1e-6 || (r - 25.0 * MM).abs() < 1e-12 {
                continue;
            }
            // Scaled in or out along its ray, a vertex stays on the boundary.
            for f in [0.5, 0.9] {
                let q = [v[0] * f, v[1] * f];
                let side = |t: f64| {
                    let n = [-q[1] / r, q[0] / r];
                    sticks(
                        &g,
                        &right.friction_cone,
                        pl.twist([q[0] + t * n[0], q[1] + t * n[1]]),
                    )
                };
                let h = 1e-3 * r;
                assert_ne!(side(h), side(-h), "{v:?} ×{f}");
            }
        }
    }
}
