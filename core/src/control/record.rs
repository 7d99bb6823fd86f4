//! A closed-loop run in the core's ideal world, recorded as a run file
//! ([`RunFile`], DESIGN §4.1): what the viewer's tests and the shipped
//! `tests/fixtures/runs/ideal-*.json` are made of, without MuJoCo. The
//! Python MuJoCo loop writes the same format from a real simulator.

use super::run_file::{
    KIND, RunFactors, RunFile, RunNoise, RunReplan, RunReplanReason, RunRow, RunUnits, VERSION,
};
use super::{ControlConfig, ControlError, Controller, IdealWorld, Observation, ReplanReason, StartError};
use crate::kinematics::Pose;
use crate::planner::within;
use crate::report::scenario_sha256;
use crate::robust::Factors;
use crate::scenario::{Scenario, ScenarioError};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Why a run could not be recorded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecordError {
    /// The truth's scenario is refused.
    #[error("truth: {0}")]
    Truth(#[from] ScenarioError),
    /// The controller could not start.
    #[error("{0}")]
    Start(#[from] StartError),
    /// An observation was refused.
    #[error("{0}")]
    Step(#[from] ControlError),
}

/// Observations before a run is cut off: far more than any shipped task
/// takes at 100 Hz (a few hundred), so only a runaway loop meets it.
const MAX_ROWS: usize = 100_000;

/// A standard normal draw (Box–Muller: two lines, where a distributions
/// crate would be a dependency for one call).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// Run the closed loop on `scenario` (read from `scenario_file`, which the
/// run names) in the [`IdealWorld`] at `truth` × the file's values, with
/// Gaussian observation noise of `noise_mm` / `noise_deg` (one σ) drawn from
/// `seed`, which also seeds the plans; the controller's other settings are
/// its defaults ([`ControlConfig::for_scenario`]).
pub fn record_ideal(
    scenario: &Scenario,
    scenario_file: &str,
    truth: RunFactors,
    noise_mm: f64,
    noise_deg: f64,
    seed: u64,
) -> Result<RunFile, RecordError> {
    let factors = Factors {
        finger_friction: truth.friction,
        grip: truth.grip,
        mass: truth.mass,
        pusher_friction: truth.friction,
    };
    let mut config = ControlConfig::for_scenario(scenario);
    config.noise = Pose::from_mm_deg(noise_mm, noise_mm, noise_deg);
    config.planner.seed = seed;
    let mut world = IdealWorld::new(scenario, &factors)?;
    let mut c = Controller::new(scenario.clone(), config)?;
    let poses = |steps: &[crate::planner::PlanStep]| steps.iter().map(|s| s.pose.to_display()).collect();
    let planned = poses(c.plan());
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (mut trace, mut replans) = (Vec::new(), Vec::new());
    let mut pushing: Option<usize> = None;
    let name = |k: usize| scenario.pushers.get(k).map(|p| p.name.clone());
    for _ in 0..MAX_ROWS {
        let q = world.pose;
        let seen = Pose::new(
            q.x + config.noise.x * normal(&mut rng),
            q.z + config.noise.z * normal(&mut rng),
            q.theta + config.noise.theta * normal(&mut rng),
        );
        let before = c.replans().len();
        let command = c.step(Observation {
            pose: seen,
            t: world.t,
        })?;
        let replanned = c.replans().len() > before;
        if let Some(r) = c.replans().last().filter(|_| replanned) {
            let point = pushing
                .and_then(|k| scenario.pushers.get(k))
                .is_some_and(|p| matches!(p.shape, crate::PusherShape::Point(_)));
            let (reason, mode) = match r.reason {
                ReplanReason::Deviation => (RunReplanReason::Deviation, None),
                ReplanReason::Outcome(m) => (RunReplanReason::Outcome, Some(m.name(point))),
                ReplanReason::Short => (RunReplanReason::Short, None),
            };
            replans.push(RunReplan {
                t: r.t,
                reason,
                mode,
                from: r.from.to_display(),
                robust: r.robust,
                found: r.found,
                repaired: r.repaired,
                path: poses(c.plan()),
            });
        }
        let e = c.estimate();
        trace.push(RunRow {
            t: world.t,
            observed: seen.to_display(),
            true_pose: q.to_display(),
            planned: c.predicted().map(|p| p.to_display()),
            pusher: command.pusher.and_then(name),
            twist: command.pusher.map(|_| command.twist_mm_deg()),
            replan: replanned,
            estimate: Some(RunFactors {
                friction: e.friction,
                grip: e.grip,
                mass: e.mass,
            }),
        });
        if command.pusher.is_none() {
            break;
        }
        pushing = command.pusher;
        world.follow(&command);
    }
    let task = &scenario.task;
    Ok(RunFile {
        kind: KIND.into(),
        version: VERSION,
        scenario_file: scenario_file.into(),
        scenario_hash: scenario_sha256(&scenario.file),
        simulator: "ideal".into(),
        closed_loop: true,
        truth,
        noise: RunNoise {
            mm: noise_mm,
            deg: noise_deg,
        },
        seed,
        rate_hz: 1.0 / config.period,
        units: RunUnits::v1(),
        start: task.start.to_display(),
        goal: task.goal.to_display(),
        tolerance: task.tolerance.to_display(),
        planned,
        final_pose: world.pose.to_display(),
        within_tolerance: within(&world.pose, &task.goal, &task.tolerance),
        replans,
        trace,
    })
}
