//! How close the wrench-space projection of `motionCone_push` comes to the
//! closest twist of the exact motion cone, for a choice of wrench metric.
//!
//! At random configurations of a scenario (finger patch on the object) and
//! for random wanted twists that stick for no pusher, compares per pusher the
//! angle (planner's scaled twist metric) between the wanted twist and
//! (a) the ray of the closest direction of `W_p` to `w_push` under the chosen
//! metric, and (b) the best of a dense sweep of the exact cone's boundary
//! (513 rays per facet of `W_p`), a reference for the true closest twist.
//! Prints the median, 90th percentile and maximum of (a) − (b) in degrees,
//! and how often the best pusher differs from the sweep's.
//!
//! `cargo run --release -p motioncone-core --example projection_angle --
//! assets/scenarios/t-shape-regrasp.toml [k] [mode] [coarse] [fine]`, with
//! `mode` one of: `w` (default; COM wrench coordinates `(f_x, f_z, k·m/L)`),
//! `z` (what the planner uses: normalised limit-surface coordinates at the
//! finger, `H^{-1/2} J^{-T} w`), `loop` (no projection: a search along the
//! boundary loop of `W_p`, `coarse` points per facet then `fine`
//! golden-section steps). Recorded in docs/BENCHMARKS.md.
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use motioncone_core::cone_hull::Mat3;
use motioncone_core::friction_cone::FrictionCone;
use motioncone_core::spatial::{Vec3, Wrench};
use motioncone_core::stick::sticks;
use motioncone_core::{Pose, Scenario, Twist, WrenchSet};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let file = args
        .get(1)
        .map_or("assets/scenarios/t-shape-regrasp.toml", String::as_str);
    let k: f64 = args.get(2).map_or(1.0, |x| x.parse().unwrap());
    let mode = args.get(3).cloned().unwrap_or_default();
    let coarse: usize = args.get(4).map_or(4, |x| x.parse().unwrap());
    let fine: usize = args.get(5).map_or(8, |x| x.parse().unwrap());
    let s = Scenario::load(Path::new(file)).unwrap();
    let l = s.object.characteristic_length();
    let scale = Vec3::new(1.0, 1.0, l);
    let wscale = Vec3::new(1.0, 1.0, k / l);
    let unit = |v: Vec3| v.component_mul(&scale).normalize();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let (mut diffs, mut best_diffs, mut switched, mut trials) = (Vec::new(), Vec::new(), 0, 0);
    while trials < 2000 {
        let q = Pose::new(
            rng.random_range(-0.03..0.03),
            rng.random_range(-0.03..0.03),
            rng.random_range(-0.5..0.5),
        );
        if !s.grasp_maintained(&q) {
            continue;
        }
        let g = s.grasp_at(&q, s.grasp.force);
        let Some(set) = WrenchSet::new(&g) else { continue };
        let wanted = Twist(
            Vec3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
            )
            .component_div(&scale),
        );
        if s.pushers.iter().any(|p| sticks(&g, &p.friction_cone, wanted)) {
            continue;
        }
        trials += 1;
        let w = g.required_wrench(wanted).unwrap().0;
        let wh = unit(wanted.0);
        let (mut best_a, mut best_b, mut arg_a, mut arg_b) = (-2.0, -2.0, 0, 0);
        let d = g.jacobian.d;
        let jt_inv = Mat3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, d.y, -d.x, 1.0);
        let h = g.surface.h_inv();
        let zmap = Mat3::from_diagonal(&h.map(f64::sqrt)) * jt_inv;
        let map = match mode.as_str() {
            "z" => zmap,
            _ => Mat3::from_diagonal(&wscale),
        };
        for (i, p) in s.pushers.iter().enumerate() {
            let hull = p.friction_cone.hull();
            let a = if mode == "loop" {
                loop_search(
                    &set,
                    &p.friction_cone,
                    &|e: Vec3| unit(set.ray(Wrench(e)).unwrap().twist.0).dot(&wh),
                    coarse,
                    fine,
                )
            } else {
                let e = hull.closest_direction(&w, &map).unwrap();
                unit(set.ray(Wrench(e)).unwrap().twist.0).dot(&wh)
            };
            let gens = p.friction_cone.generators();
            let mut b: f64 = -2.0;
            for &(fi, fj) in p.friction_cone.facets() {
                for n in 0..=512 {
                    let t = f64::from(n) / 512.0;
                    let e = gens[fi].0 * (1.0 - t) + gens[fj].0 * t;
                    b = b.max(unit(set.ray(Wrench(e)).unwrap().twist.0).dot(&wh));
                }
            }
            let (da, db) = (
                a.clamp(-1.0, 1.0).acos().to_degrees(),
                b.clamp(-1.0, 1.0).acos().to_degrees(),
            );
            diffs.push(da - db);
            if a > best_a {
                (best_a, arg_a) = (a, i);
            }
            if b > best_b {
                (best_b, arg_b) = (b, i);
            }
        }
        best_diffs
            .push(best_a.clamp(-1.0, 1.0).acos().to_degrees() - best_b.clamp(-1.0, 1.0).acos().to_degrees());
        switched += usize::from(arg_a != arg_b);
    }
    let pct = |v: &mut Vec<f64>, p: f64| {
        v.sort_by(f64::total_cmp);
        v[((v.len() - 1) as f64 * p) as usize]
    };
    println!(
        "{file} (moment weight ×{k}): per pusher, angle excess over the dense-sweep best: median {:.2}°, p90 {:.2}°, max {:.2}°",
        pct(&mut diffs, 0.5),
        pct(&mut diffs, 0.9),
        pct(&mut diffs, 1.0)
    );
    println!(
        "  best pusher: excess median {:.2}°, p90 {:.2}°; a different pusher than the sweep's in {:.1} % of {trials}",
        pct(&mut best_diffs, 0.5),
        pct(&mut best_diffs, 0.9),
        100.0 * switched as f64 / trials as f64
    );
}

/// Best cosine over the boundary loop of `W_p`: `coarse` points per facet,
/// then golden-section refinement (`fine` steps) on the two segments around
/// the best.
fn loop_search(
    _set: &WrenchSet,
    cone: &FrictionCone,
    f: &dyn Fn(Vec3) -> f64,
    coarse: usize,
    fine: usize,
) -> f64 {
    let g = cone.generators();
    let facets = cone.facets();
    let nf = facets.len();
    let at = |x: f64| {
        // x in [0, nf): facet floor(x), parameter frac(x).
        let x = x.rem_euclid(nf as f64);
        let i = (x.floor() as usize).min(nf - 1);
        let t = x - i as f64;
        let (a, b) = facets[i];
        g[a].0 * (1.0 - t) + g[b].0 * t
    };
    let n = nf * coarse;
    let (mut bx, mut bf) = (0.0, f64::NEG_INFINITY);
    for k in 0..n {
        let x = k as f64 / coarse as f64;
        let v = f(at(x));
        if v > bf {
            (bx, bf) = (x, v);
        }
    }
    let h = 1.0 / coarse as f64;
    let (mut lo, mut hi) = (bx - h, bx + h);
    let r = 0.618_033_988_75;
    let (mut x1, mut x2) = (hi - r * (hi - lo), lo + r * (hi - lo));
    let (mut f1, mut f2) = (f(at(x1)), f(at(x2)));
    for _ in 0..fine {
        if f1 < f2 {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + r * (hi - lo);
            f2 = f(at(x2));
        } else {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - r * (hi - lo);
            f1 = f(at(x1));
        }
    }
    bf.max(f1).max(f2)
}
