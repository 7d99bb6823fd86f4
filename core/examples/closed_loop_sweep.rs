//! The closed loop (DESIGN §4.1) against the open-loop plan in the core's
//! ideal world (`control::IdealWorld`: the object does what the outcome
//! model of §3.8 says at the true parameters), the issue 27 benchmark's
//! draws without MuJoCo: for each task, both corners of a ±30 % box and
//! `n` uniform draws of (friction, grip, mass) factors, observation noise
//! 0.05 mm / 0.05°. Prints per task the share within tolerance of the
//! open-loop nominal plan and of the closed loop, the replans per run, and
//! the final estimate's mean error against the truth's friction factor and
//! grip/mass ratio (what the observations can tell, DESIGN §4.1).
//!
//! `cargo run -p motioncone-core --example closed_loop_sweep -- [n]
//! [scenario.toml ...]` (default: 20 draws, every shipped task).
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use motioncone_core::control::{Command, ControlConfig, Controller, IdealWorld, Observation};
use motioncone_core::planner::plan;
use motioncone_core::robust::{Factors, Uncertainty};
use motioncone_core::{Pose, Scenario};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;

/// A standard normal draw (Box–Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

fn within(s: &Scenario, q: &Pose) -> bool {
    let (g, t) = (s.task.goal, s.task.tolerance);
    (q.x - g.x).abs() <= t.x && (q.z - g.z).abs() <= t.z && (q.theta - g.theta).abs() <= t.theta
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(20);
    let mut files: Vec<String> = args.iter().filter(|a| a.ends_with(".toml")).cloned().collect();
    if files.is_empty() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../assets/scenarios");
        let mut all: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        all.sort();
        files = all.into_iter().map(|p| p.display().to_string()).collect();
    }
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    let half = Uncertainty {
        friction: 0.3,
        grip: 0.3,
        mass: 0.3,
    };
    println!(
        "task | first plan robust | draws | open loop within | closed loop within | replans (mean, max) | |f̂ − f| | |ĝ/m̂ − g/m| | ms per run"
    );
    for file in files {
        let s = Scenario::load(Path::new(&file)).unwrap();
        let config = ControlConfig {
            noise: sigma,
            ..ControlConfig::for_scenario(&s)
        };
        let open = plan(&s, &config.planner, &mut |_| false).unwrap();
        let robust_first = Controller::new(s.clone(), config).unwrap().plan_is_robust();
        let mut rng = ChaCha8Rng::seed_from_u64(27);
        let mut truths = vec![half.weak_corner(), half.strong_corner()];
        for _ in 0..n {
            let f = rng.random_range(0.7..1.3);
            truths.push(Factors {
                finger_friction: f,
                grip: rng.random_range(0.7..1.3),
                mass: rng.random_range(0.7..1.3),
                pusher_friction: f,
            });
        }
        let (mut open_ok, mut closed_ok, mut replans, mut max_replans) = (0, 0, 0, 0);
        let (mut f_err, mut ratio_err, mut ms) = (0.0, 0.0, 0.0);
        for (k, truth) in truths.iter().enumerate() {
            let truth = Factors {
                pusher_friction: truth.finger_friction,
                ..*truth
            };
            let mut world = IdealWorld::new(&s, &truth).unwrap();
            for p in open.steps.iter().filter_map(|st| st.push) {
                world.follow(&Command {
                    pusher: Some(p.pusher),
                    twist: p.twist,
                    duration: 1.0,
                    done: false,
                });
            }
            open_ok += usize::from(within(&s, &world.pose));
            let t0 = std::time::Instant::now();
            let mut c = Controller::new(s.clone(), config).unwrap();
            let mut world = IdealWorld::new(&s, &truth).unwrap();
            let mut noise = ChaCha8Rng::seed_from_u64(k as u64);
            for _ in 0..100_000 {
                let q = world.pose;
                let pose = Pose::new(
                    q.x + sigma.x * normal(&mut noise),
                    q.z + sigma.z * normal(&mut noise),
                    q.theta + sigma.theta * normal(&mut noise),
                );
                let command = c.step(Observation { pose, t: world.t }).unwrap();
                if command.pusher.is_none() {
                    break;
                }
                world.follow(&command);
            }
            ms += t0.elapsed().as_secs_f64() * 1e3;
            closed_ok += usize::from(within(&s, &world.pose));
            replans += c.replans().len();
            max_replans = max_replans.max(c.replans().len());
            let e = c.estimate();
            f_err += (e.friction - truth.finger_friction).abs();
            ratio_err += (e.grip / e.mass - truth.grip / truth.mass).abs();
        }
        let runs = truths.len() as f64;
        let name = Path::new(&file)
            .file_stem()
            .unwrap()
            .to_string_lossy()
            .to_string();
        println!(
            "{name} | {robust_first} | {} | {open_ok} | {closed_ok} | {:.1}, {max_replans} | {:.3} | {:.3} | {:.0}",
            truths.len(),
            replans as f64 / runs,
            f_err / runs,
            ratio_err / runs,
            ms / runs
        );
    }
}
