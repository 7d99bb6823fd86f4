//! Per-seed iteration counts and times of both planners on scenarios.
//!
//! For each scenario and each planner (motion cone, rejection-check
//! baseline), plans seeds `0..n` with the default configuration and prints
//! the iterations of each seed, their median and maximum, the median and
//! mean planning time, the tree size and the propagation counts summed over
//! the seeds. This is how the per-seed figures in docs/BENCHMARKS.md
//! (Planning) were taken.
//!
//! Then, as a check on the criterion figures that is less sensitive to a
//! shared machine's load drifting, the time to plan seeds 0–4 (what one
//! criterion iteration does) with each planner, the two interleaved over
//! `rounds` rounds: the median of each and the median of the per-round
//! ratios.
//!
//! `cargo run --release -p motioncone-core --example seed_iterations --
//! [n] [rounds] [scenario.toml ...]` (default: 25 seeds, 101 rounds, the
//! three Table II examples).
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use motioncone_core::Scenario;
use motioncone_core::planner::{PlannerConfig, Propagation, PushStats, plan};
use std::path::Path;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: u64 = args.get(1).map_or(25, |x| x.parse().unwrap());
    let rounds: usize = args.get(2).map_or(101, |x| x.parse().unwrap());
    let files: Vec<String> = if args.len() > 3 {
        args[3..].to_vec()
    } else {
        [
            "assets/scenarios/square-offset-low-friction.toml",
            "assets/scenarios/rect-regrasp.toml",
            "assets/scenarios/t-shape-regrasp.toml",
        ]
        .map(String::from)
        .to_vec()
    };
    for file in &files {
        let s = Scenario::load(Path::new(file)).unwrap();
        println!("{file}");
        for (label, propagation) in [
            ("motion cone", Propagation::MotionCone),
            ("rejection check", Propagation::BASELINE),
        ] {
            let (mut its, mut times, mut nodes, mut found) = (Vec::new(), Vec::new(), 0, 0);
            let (mut costs, mut pushes) = (Vec::new(), Vec::new());
            let mut stats = PushStats::default();
            for seed in 0..n {
                let c = PlannerConfig {
                    seed,
                    propagation,
                    ..PlannerConfig::for_scenario(&s)
                };
                let t = Instant::now();
                let r = plan(&s, &c, &mut |_| false).unwrap();
                times.push(t.elapsed().as_secs_f64() * 1e3);
                its.push(r.iterations);
                costs.push(r.cost());
                pushes.push(r.pushes().len());
                nodes += r.tree.nodes.len();
                found += usize::from(r.found);
                add(&mut stats, &r.stats);
            }
            let list: Vec<String> = its.iter().map(ToString::to_string).collect();
            let mut sorted = its.clone();
            sorted.sort_unstable();
            let mut t = times.clone();
            t.sort_by(f64::total_cmp);
            println!(
                "  {label:>15}: found {found}/{n}; iterations median {} max {} sum {}; time median {:.3} ms mean {:.3} ms; nodes {nodes}",
                sorted[sorted.len() / 2],
                sorted[sorted.len() - 1],
                its.iter().sum::<usize>(),
                t[t.len() / 2],
                times.iter().sum::<f64>() / times.len() as f64,
            );
            println!("  {:>15}  per seed: {}", "", list.join(" "));
            costs.sort_by(f64::total_cmp);
            pushes.sort_unstable();
            println!(
                "  {:>15}  plan cost median {:.1} (max {:.1}), pushes median {} (max {})",
                "",
                costs[costs.len() / 2],
                costs[costs.len() - 1],
                pushes[pushes.len() / 2],
                pushes[pushes.len() - 1]
            );
            println!("  {:>15}  {stats:?}", "");
        }
    }
    if rounds == 0 {
        return;
    }
    println!("seeds 0–4 per round, {rounds} rounds interleaved (µs): motion cone, baseline, ratio");
    for file in &files {
        let s = Scenario::load(Path::new(file)).unwrap();
        let five = |propagation: Propagation| {
            let t = Instant::now();
            for seed in 0..5 {
                let c = PlannerConfig {
                    seed,
                    propagation,
                    ..PlannerConfig::for_scenario(&s)
                };
                std::hint::black_box(plan(&s, &c, &mut |_| false).unwrap());
            }
            t.elapsed().as_secs_f64() * 1e6
        };
        let (mut mc, mut base, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
        for _ in 0..rounds {
            let a = five(Propagation::MotionCone);
            let b = five(Propagation::BASELINE);
            mc.push(a);
            base.push(b);
            ratio.push(a / b);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        println!(
            "  {file}: {:.1} {:.1} {:.2}×",
            median(&mut mc),
            median(&mut base),
            median(&mut ratio)
        );
    }
}

fn add(a: &mut PushStats, b: &PushStats) {
    a.inside += b.inside;
    a.projected += b.projected;
    a.repaired += b.repaired;
    a.dropped += b.dropped;
    a.refused_sample += b.refused_sample;
    a.refused_uphill += b.refused_uphill;
    a.refused_slip += b.refused_slip;
    a.refused_grasp += b.refused_grasp;
}
