//! The closed loop's cost per step (DESIGN §4.1, issue 27): a step that
//! only follows the plan, one that also closes an estimate window (343
//! cells, an outcome enumeration each), and one that replans, on the
//! low-friction square at the weak corner of ±30 % and the T, observed
//! in the core's ideal world with 0.05 mm / 0.05° of noise. Each step is
//! timed from a clone of the controller just before it (the clone is not
//! timed). Run with `cargo bench -p motioncone-core --bench control`.
#![allow(missing_docs, clippy::unwrap_used)]

mod common;
use common::scenario;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use motioncone_core::Pose;
use motioncone_core::control::{ControlConfig, Controller, IdealWorld, Observation};
use motioncone_core::robust::{Factors, Uncertainty};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

/// What a step did.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    Follow,
    Estimate,
    Replan,
}

/// The controller just before the first step of each kind, and its
/// observation: found by running the loop.
fn states(file: &str, truth: &Factors) -> Vec<(Kind, Controller, Observation)> {
    let s = scenario(file);
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    let config = ControlConfig {
        noise: sigma,
        ..ControlConfig::for_scenario(&s)
    };
    let mut c = Controller::new(s.clone(), config).unwrap();
    let mut world = IdealWorld::new(&s, truth).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut noisy = |x: f64, sd: f64| x + sd * (rng.random::<f64>() - 0.5) * 12f64.sqrt();
    let mut found: Vec<(Kind, Controller, Observation)> = Vec::new();
    for _ in 0..20_000 {
        let q = world.pose;
        let obs = Observation {
            pose: Pose::new(
                noisy(q.x, sigma.x),
                noisy(q.z, sigma.z),
                noisy(q.theta, sigma.theta),
            ),
            t: world.t,
        };
        let before = c.clone();
        let command = c.step(obs).unwrap();
        let kind = if c.replans().len() > before.replans().len() {
            Kind::Replan
        } else if c.verdicts().len() > before.verdicts().len() {
            Kind::Estimate
        } else {
            Kind::Follow
        };
        if command.pusher.is_some() && !found.iter().any(|(k, _, _)| *k == kind) {
            found.push((kind, before, obs));
        }
        if command.pusher.is_none() {
            break;
        }
        world.follow(&command);
    }
    found
}

fn control(c: &mut Criterion) {
    let mut g = c.benchmark_group("closed loop step");
    g.sample_size(20).measurement_time(Duration::from_secs(3));
    let weak = Uncertainty {
        friction: 0.3,
        grip: 0.3,
        mass: 0.3,
    }
    .weak_corner();
    let weak = Factors {
        pusher_friction: weak.finger_friction,
        ..weak
    };
    for (file, truth, label) in [
        (
            "square-offset-low-friction.toml",
            weak,
            "square low friction, weak corner",
        ),
        ("t-shape-regrasp.toml", weak, "T, weak corner"),
    ] {
        for (kind, controller, obs) in states(file, &truth) {
            g.bench_function(format!("{label}, {kind:?}"), |b| {
                b.iter_batched(
                    || controller.clone(),
                    |mut c| c.step(black_box(obs)).unwrap(),
                    BatchSize::SmallInput,
                )
            });
        }
    }
    g.finish();
}

criterion_group!(benches, control);
criterion_main!(benches);
