//! Which single pusher, if any, reaches a scenario's goal, and at which grip?
//!
//! For each pusher alone (the others removed) and each grip force, plans
//! seeds 0–3 with both planners (20 000 iterations each) and prints how many
//! found the goal and the closest any tree came to it (metric, mm). This is
//! how the rectangular prism's single-pusher plan was checked (docs/experiments.md,
//! Planning).
//!
//! `cargo run --release -p motioncone-core --example single_pusher --
//! assets/scenarios/rect-regrasp.toml 2.5,10,25,45 [goal θ in deg]`
#![allow(clippy::unwrap_used)]

use motioncone_core::Scenario;
use motioncone_core::planner::{Metric, PlannerConfig, Propagation, plan};
use std::path::Path;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let file = args
        .get(1)
        .map_or("assets/scenarios/rect-regrasp.toml", String::as_str);
    let mut base = Scenario::load(Path::new(file)).unwrap();
    let grips: Vec<f64> = args.get(2).map_or(vec![2.5, 10.0, 25.0, 45.0], |g| {
        g.split(',').map(|x| x.parse().unwrap()).collect()
    });
    if let Some(t) = args.get(3) {
        base.task.goal.theta = t.parse::<f64>().unwrap().to_radians();
    }
    let m = Metric {
        length: base.object.characteristic_length(),
    };
    for pusher in &base.pushers {
        let mut s = base.clone();
        s.pushers = vec![pusher.clone()];
        for &grip in &grips {
            let (mut found, mut runs, mut closest) = (0, 0, f64::INFINITY);
            for seed in 0..4 {
                for propagation in [Propagation::MotionCone, Propagation::BASELINE] {
                    let c = PlannerConfig {
                        seed,
                        grip,
                        propagation,
                        ..PlannerConfig::for_scenario(&s)
                    };
                    let Ok(r) = plan(&s, &c, &mut |_| false) else {
                        continue;
                    };
                    runs += 1;
                    found += usize::from(r.found);
                    let d = r.tree.nodes.iter().map(|n| m.distance(&n.pose, &s.task.goal));
                    closest = d.fold(closest, f64::min);
                }
            }
            println!(
                "{:<8} grip {grip:5.1} N: found {found}/{runs}, closest {:.2} mm",
                pusher.name,
                closest * 1e3
            );
        }
    }
}
