//! What the planner's trees look like: for each scenario and planner, over
//! seeds `0..n`, the tree size, how many nodes are near-duplicates (within
//! a quarter step of a node added before them, in the planner's metric), how
//! long the edges are (unit-step extensions against longer finishing
//! pushes), and what propagation and the transition test did. This is how
//! the routing trace of docs/BENCHMARKS.md was taken.
//!
//! `cargo run --release -p motioncone-core --example tree_trace -- [n]
//! scenario.toml ...` (`TRACE_ONLY=motion` or `TRACE_ONLY=rejection` traces
//! one planner, for a profiler).
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use motioncone_core::Scenario;
use motioncone_core::planner::{Metric, PlannerConfig, Propagation, plan};
use std::path::Path;
use std::time::Instant;

/// The value at fraction `f` of the sorted `v` (0 for an empty `v`).
fn quantile(v: &mut [f64], f: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * f).round() as usize]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: u64 = args.get(1).map_or(25, |x| x.parse().unwrap());
    for file in &args[2..] {
        let s = Scenario::load(Path::new(file)).unwrap();
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        println!("{file}");
        for (label, propagation) in [
            ("motion cone", Propagation::MotionCone),
            ("rejection check", Propagation::BASELINE),
        ]
        .into_iter()
        .filter(|(l, _)| std::env::var("TRACE_ONLY").map_or(true, |o| l.starts_with(&o)))
        {
            let c0 = PlannerConfig {
                propagation,
                ..PlannerConfig::for_scenario(&s)
            };
            let (mut nodes, mut dups, mut found, mut its) = (Vec::new(), 0usize, 0, Vec::new());
            let (mut short, mut long) = (Vec::new(), Vec::new());
            let mut stats = Vec::new();
            let mut times = Vec::new();
            for seed in 0..n {
                let c = PlannerConfig { seed, ..c0 };
                let t0 = Instant::now();
                let r = plan(&s, &c, &mut |_| false).unwrap();
                times.push(t0.elapsed().as_secs_f64() * 1e3);
                found += usize::from(r.found);
                its.push(r.iterations as f64);
                let t = &r.tree.nodes;
                nodes.push(t.len() as f64);
                for (i, node) in t.iter().enumerate().skip(1) {
                    let near = t[..i]
                        .iter()
                        .map(|m| metric.distance(&m.pose, &node.pose))
                        .fold(f64::INFINITY, f64::min);
                    if near < c.step / 4.0 {
                        dups += 1;
                    }
                    if let Some(p) = node.parent {
                        let len = metric.distance(&t[p].pose, &node.pose) * 1e3;
                        if len <= c.step * 1e3 * 1.001 {
                            short.push(len);
                        } else {
                            long.push(len);
                        }
                    }
                }
                stats.push(r.stats);
            }
            let total: f64 = nodes.iter().sum();
            println!(
                "  {label:>15}: found {found}/{n}; iterations median {:.0}; nodes median {:.0} (sum {total:.0}); near-duplicates {dups} ({:.0} %); time median {:.3} ms",
                quantile(&mut its, 0.5),
                quantile(&mut nodes, 0.5),
                100.0 * dups as f64 / total.max(1.0),
                quantile(&mut times, 0.5),
            );
            println!(
                "  {:>15}  edges ≤ a step: {} (median {:.2} mm); longer: {} (median {:.1} mm, p90 {:.1} mm)",
                "",
                short.len(),
                quantile(&mut short, 0.5),
                long.len(),
                quantile(&mut long, 0.5),
                quantile(&mut long, 0.9),
            );
            let sum =
                |f: fn(&motioncone_core::planner::PushStats) -> usize| stats.iter().map(f).sum::<usize>();
            println!(
                "  {:>15}  inside {} projected {} repaired {} dropped {}; refused: sample {} uphill {} slip {} grasp {} duplicate {}",
                "",
                sum(|s| s.inside),
                sum(|s| s.projected),
                sum(|s| s.repaired),
                sum(|s| s.dropped),
                sum(|s| s.refused_sample),
                sum(|s| s.refused_uphill),
                sum(|s| s.refused_slip),
                sum(|s| s.refused_grasp),
                sum(|s| s.refused_duplicate),
            );
        }
    }
}
