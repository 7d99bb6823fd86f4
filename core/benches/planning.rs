//! Planning each paper example of Table II (DESIGN §7: ≤ 5 ms median) and
//! the routing tasks of issue 14 (the U channel, the Z bracket) with both
//! planners: the motion-cone planner and the rejection-check baseline, same
//! seeds, same iteration budget. One benchmark iteration plans a fixed
//! handful of seeds (0–4), so the figure is the time of five plans and the
//! ratio of the two planners is measured in the same run.
//! Run with `cargo bench -p motioncone-core --bench planning`; CI runs it
//! with `-- --test` (each benchmark once).
#![allow(missing_docs, clippy::unwrap_used)]

mod common;
use common::scenario;

use criterion::{Criterion, criterion_group, criterion_main};
use motioncone_core::Scenario;
use motioncone_core::planner::{PlannerConfig, Propagation, plan};
use std::hint::black_box;
use std::time::Duration;

/// Seeds planned per benchmark iteration.
const SEEDS: u64 = 5;

/// Plan seeds `0..SEEDS`; the number of plans found (so nothing is
/// optimised away and a lost plan would show).
fn plan_seeds(s: &Scenario, propagation: Propagation) -> usize {
    (0..SEEDS)
        .filter(|&seed| {
            let c = PlannerConfig {
                seed,
                propagation,
                ..PlannerConfig::for_scenario(s)
            };
            plan(s, &c, &mut |_| false).unwrap().found
        })
        .count()
}

fn planning(c: &mut Criterion) {
    let mut g = c.benchmark_group("plan 5 seeds");
    g.sample_size(20).measurement_time(Duration::from_secs(3));
    for name in [
        "square-offset-low-friction.toml",
        "rect-regrasp.toml",
        "t-shape-regrasp.toml",
        "u-channel-route.toml",
        "z-bracket-route.toml",
    ] {
        let s = scenario(name);
        let short = name.trim_end_matches(".toml");
        for (label, propagation) in [
            ("motion cone", Propagation::MotionCone),
            ("rejection check", Propagation::BASELINE),
        ] {
            assert_eq!(plan_seeds(&s, propagation), SEEDS as usize, "{short}, {label}");
            g.bench_function(format!("{short}, {label}"), |b| {
                b.iter(|| plan_seeds(black_box(&s), propagation))
            });
        }
    }
    g.finish();
}

criterion_group!(benches, planning);
criterion_main!(benches);
