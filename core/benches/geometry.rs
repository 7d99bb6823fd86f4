//! `Polygon::new` on big outlines (issue 9): 1k, 20k and 100k vertices of a
//! wobbling circle, and — for the "before" figure in the same run — the
//! all-pairs self-intersection test it replaced, at 1k and 20k (100k would
//! take over a minute per iteration).
//! Run with `cargo bench -p motioncone-core --bench geometry`.
#![allow(missing_docs, clippy::unwrap_used)]

// The sweep's module and the all-pairs reference, compiled here from the
// core's own files (the reference is test-only in the library).
#[allow(dead_code)]
#[path = "../src/geometry/intersect.rs"]
mod intersect;
#[path = "../src/geometry/reference.rs"]
mod reference;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use motioncone_core::geometry::{Point, Polygon};
use std::hint::black_box;
use std::time::Duration;

/// `n` vertices counter-clockwise on a circle of radius 40 mm (in metres)
/// whose radius wobbles by 2 %: simple, nothing to merge.
fn circle(n: usize) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            let r = 0.04 * (1.0 + 0.02 * (5.0 * t).cos());
            Point::new(r * t.cos(), r * t.sin())
        })
        .collect()
}

fn big_outlines(c: &mut Criterion) {
    let mut g = c.benchmark_group("Polygon::new");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for n in [1_000, 20_000, 100_000] {
        let v = circle(n);
        assert_eq!(Polygon::new(v.clone()).unwrap().edge_count(), n);
        g.bench_with_input(BenchmarkId::from_parameter(n), &v, |b, v| {
            b.iter(|| Polygon::new(black_box(v.clone())).unwrap())
        });
    }
    g.finish();

    // The old test on the same outline in the coordinates `Polygon::new`
    // validates in (the unit circle's size), with its tolerance.
    let mut g = c.benchmark_group("all-pairs self-intersection (before)");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for n in [1_000, 20_000] {
        let unit: Vec<Point> = circle(n).iter().map(|p| p / 0.0408).collect();
        let tol = 1e-12 * 2.0 * 2f64.sqrt();
        assert_eq!(reference::first_self_intersection(&unit, tol), None);
        g.bench_with_input(BenchmarkId::from_parameter(n), &unit, |b, u| {
            b.iter(|| reference::first_self_intersection(black_box(u), tol))
        });
    }
    g.finish();
}

criterion_group!(benches, big_outlines);
criterion_main!(benches);
