//! The closed loop (DESIGN §4.1): watch the object in the grasp, learn the
//! friction, grip and mass factors from what each push did, and plan again
//! from where the object really is when the plan's prediction fails.
//!
//! [`Controller::new`] plans once at the file's values (robustly over the
//! prior box where a robust plan exists); [`Controller::step`] takes an
//! [`Observation`] and answers a [`Command`]: follow this pusher's edge
//! twist for this long. The core has no clock: the caller's observations
//! carry the time, so the loop runs on any simulator or robot, and is
//! deterministic for a seed and a sequence of observations.
//!
//! ```
//! use motioncone_core::Scenario;
//! use motioncone_core::control::{ControlConfig, Controller, IdealWorld, Observation};
//! use motioncone_core::robust::Factors;
//!
//! let scenario = Scenario::from_toml(
//!     include_str!("../../../assets/scenarios/square-offset-low-friction.toml"),
//!     "square-offset-low-friction.toml",
//! )?;
//! let mut controller = Controller::new(scenario.clone(), ControlConfig::for_scenario(&scenario))?;
//! // A world whose frictions are all 0.7 × the file's: the file's plan misses there.
//! let truth = Factors { finger_friction: 0.7, pusher_friction: 0.7, ..Factors::NOMINAL };
//! let mut world = IdealWorld::new(&scenario, &truth)?;
//! loop {
//!     let command = controller.step(Observation { pose: world.pose, t: world.t })?;
//!     if command.pusher.is_none() {
//!         assert!(command.done);
//!         break;
//!     }
//!     world.follow(&command);
//! }
//! assert!(!controller.replans().is_empty());
//! assert!(controller.estimate().friction < 1.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! - `observe.rs`: the observation and the command; `config.rs`: the
//!   settings; `following.rs`: the plan being followed; `watch.rs`: the
//!   residual's filter, the deviation test, the estimate window;
//! - `estimate.rs`: the grid posterior over the factors, the outcome model
//!   of §3.8 as its likelihood;
//! - `world.rs`: scaled scenarios and the ideal world the tests run in;
//! - `replan.rs`: planning again at the estimate, reusing the plan's rest;
//! - `run_file.rs`: the run file a closed or open loop writes and the viewer
//!   reads (strictly); `record.rs`: a run in the ideal world, recorded as one.

mod config;
mod estimate;
mod following;
mod observe;
mod record;
mod replan;
pub mod run_file;
mod watch;
mod world;

pub use config::ControlConfig;
pub use estimate::{Estimate, Estimator, Fit, NoiseModel, Verdict, fits};
pub use observe::{Command, ControlError, Observation};
pub use record::{RecordError, record_ideal};
pub use run_file::{RunFile, RunFileError};
pub use world::{IdealWorld, scaled};

use crate::kinematics::Pose;
use crate::outcome::Mode;
use crate::planner::{PlanError, PlanStep, within};
use crate::scenario::{Scenario, ScenarioError};
use following::Active;
use std::collections::VecDeque;
use watch::Window;

/// Why the controller planned again.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReplanReason {
    /// The averaged observation left the plan's prediction by more than the
    /// threshold.
    Deviation,
    /// A push predicted to stick did something else (its mode).
    Outcome(Mode),
    /// The plan ended outside the goal's tolerance.
    Short,
}

/// One replan, for the trace.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Replan {
    /// When (s, the observation's time).
    pub t: f64,
    /// Why.
    pub reason: ReplanReason,
    /// The pose planned from (the filtered observation).
    pub from: Pose,
    /// The plan is robust over the credible box.
    pub robust: bool,
    /// The plan reaches the goal (else it ends at the closest pose found).
    pub found: bool,
    /// The rest of the previous plan was reused (one straight push onto it).
    pub repaired: bool,
}

/// The closed-loop controller (DESIGN §4.1).
#[derive(Debug, Clone)]
pub struct Controller {
    scenario: Scenario,
    config: ControlConfig,
    estimator: Estimator,
    plan: Active,
    /// The last `window` residuals `q_obs − q̂`, with their times.
    residuals: VecDeque<(f64, [f64; 3])>,
    window: Option<Window>,
    last: Option<Observation>,
    command: Option<Command>,
    replans: Vec<Replan>,
    verdicts: Vec<(f64, Verdict)>,
    gave_up: Option<String>,
    predicted: Option<Pose>,
}

/// Why a controller could not start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StartError {
    /// A plan could not start (the grasp does not hold, …).
    #[error("{0}")]
    Plan(#[from] PlanError),
    /// The scenario at the estimate, from the observed pose, is refused
    /// (the finger patch off the object, …).
    #[error("{0}")]
    Scenario(#[from] ScenarioError),
    /// A pusher's cone at some level of the prior box is degenerate.
    #[error("prior: a pusher's cone is degenerate at some friction in the box: {0}")]
    Degenerate(String),
    /// A setting is out of range.
    #[error("{field}: {reason}")]
    Setting {
        /// The field of [`ControlConfig`].
        field: &'static str,
        /// Why.
        reason: String,
    },
}

impl Controller {
    /// A controller for `scenario`'s task: its first plan is made at the
    /// file's values (robustly over `config.prior` when `config.robust` and
    /// such a plan is found), from the task's start.
    pub fn new(scenario: Scenario, config: ControlConfig) -> Result<Self, StartError> {
        let setting = |field, reason: &str| StartError::Setting {
            field,
            reason: reason.into(),
        };
        if !(config.period > 0.0 && config.period.is_finite()) {
            return Err(setting("period", "must be a positive number of seconds"));
        }
        if !config.noise.is_finite()
            || config.noise.x < 0.0
            || config.noise.z < 0.0
            || config.noise.theta < 0.0
        {
            return Err(setting("noise", "must be finite and not negative"));
        }
        if config.window == 0 || config.levels == 0 {
            return Err(setting("window", "the window and the levels must be at least 1"));
        }
        let noise = NoiseModel {
            sigma: config.noise,
            model_error: config.model_error,
            length: scenario.object.characteristic_length(),
        };
        let estimator = Estimator::new(&scenario, &config.prior, config.levels, noise)
            .map_err(|e| StartError::Degenerate(e.to_string()))?;
        let mut c = Self {
            plan: Active {
                steps: Vec::new(),
                t0: None,
                robust: false,
            },
            scenario,
            config,
            estimator,
            residuals: VecDeque::new(),
            window: None,
            last: None,
            command: None,
            replans: Vec::new(),
            verdicts: Vec::new(),
            gave_up: None,
            predicted: None,
        };
        let start = c.scenario.task.start;
        let planned = c.plan_from(&start, true)?;
        c.plan = Active {
            steps: planned.steps,
            t0: None,
            robust: planned.robust,
        };
        Ok(c)
    }

    /// The scenario (at the file's values).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The settings.
    pub fn config(&self) -> &ControlConfig {
        &self.config
    }

    /// The plan being followed: its poses and edges (DESIGN §4), from the
    /// pose it was planned from.
    pub fn plan(&self) -> &[PlanStep] {
        &self.plan.steps
    }

    /// True when the plan being followed is robust over a credible box.
    pub fn plan_is_robust(&self) -> bool {
        self.plan.robust
    }

    /// Every replan so far.
    pub fn replans(&self) -> &[Replan] {
        &self.replans
    }

    /// What each closed estimate window said, with its end time.
    pub fn verdicts(&self) -> &[(f64, Verdict)] {
        &self.verdicts
    }

    /// The estimate now.
    pub fn estimate(&self) -> Estimate {
        self.estimator.estimate()
    }

    /// Why the controller stopped without reaching the goal, if it did.
    pub fn gave_up(&self) -> Option<&str> {
        self.gave_up.as_deref()
    }

    /// Where the plan predicted the object at the last observation (before
    /// any replan at it).
    pub fn predicted(&self) -> Option<Pose> {
        self.predicted
    }

    /// One turn of the loop (DESIGN §4.1): take the observation, update the
    /// estimate, plan again if the plan's prediction failed, and say what
    /// to do until the next observation.
    pub fn step(&mut self, obs: Observation) -> Result<Command, ControlError> {
        obs.check()?;
        if let Some(last) = self.last
            && obs.t < last.t
        {
            return Err(ControlError::Backwards {
                t: obs.t,
                previous: last.t,
            });
        }
        if let Some(c) = self.command
            && c.pusher.is_none()
        {
            self.last = Some(obs);
            return Ok(c);
        }
        let t0 = *self.plan.t0.get_or_insert(obs.t);
        let tau = obs.t - t0;
        let predicted = self.plan.predicted(tau, &self.scenario);
        self.predicted = Some(predicted);
        let miss = [
            obs.pose.x - predicted.x,
            obs.pose.z - predicted.z,
            obs.pose.theta - predicted.theta,
        ];
        self.residuals.push_back((obs.t, miss));
        while self.residuals.len() > self.config.window {
            self.residuals.pop_front();
        }
        let filtered = self.filtered(&predicted, &obs);
        let planned = self.plan.edge_at(tau).and_then(|(k, _)| self.plan.push(k));
        // The window closes when the command changes, it has moved enough
        // or a replan is coming, which then uses what it saw.
        let deviates = self.deviates();
        let mut trigger = self.close_window(&obs, planned, deviates)?;
        if trigger.is_none() && deviates {
            trigger = Some(ReplanReason::Deviation);
        }
        if trigger.is_none() && planned.is_none() {
            let task = &self.scenario.task;
            if within(&filtered, &task.goal, &task.tolerance) {
                let done = Command::stop(true);
                self.finish(obs, done);
                return Ok(done);
            }
            trigger = Some(ReplanReason::Short);
        }
        if let Some(reason) = trigger {
            if self.replans.len() >= self.config.max_replans {
                self.gave_up = Some(format!(
                    "{} replans and the object is not within tolerance of the goal",
                    self.replans.len()
                ));
                let stop = Command::stop(false);
                self.finish(obs, stop);
                return Ok(stop);
            }
            match self.plan_from(&filtered, false) {
                Ok(p)
                    if p.steps.len() < 2
                        && !within(&filtered, &self.scenario.task.goal, &self.scenario.task.tolerance) =>
                {
                    self.gave_up = Some("no push from the observed pose gets closer to the goal".into());
                    let stop = Command::stop(false);
                    self.finish(obs, stop);
                    return Ok(stop);
                }
                Ok(p) => {
                    self.replans.push(Replan {
                        t: obs.t,
                        reason,
                        from: filtered,
                        robust: p.robust,
                        found: p.found,
                        repaired: p.repaired,
                    });
                    self.plan = Active {
                        steps: p.steps,
                        t0: Some(obs.t),
                        robust: p.robust,
                    };
                    self.residuals.clear();
                    self.window = None;
                }
                Err(e) => {
                    self.gave_up = Some(format!("no plan from the observed pose: {e}"));
                    let stop = Command::stop(false);
                    self.finish(obs, stop);
                    return Ok(stop);
                }
            }
        }
        let command = self.command_at(obs.t);
        if command.pusher.is_none() {
            // A replan from within the tolerance: nothing to push.
            let done = Command::stop(true);
            self.finish(obs, done);
            return Ok(done);
        }
        if let (Some(p), None) = (command.pusher, self.window) {
            self.window = Some(Window {
                from: obs.pose,
                t_from: obs.t,
                to: obs.pose,
                t_to: obs.t,
                pusher: p,
                twist: command.twist,
            });
        }
        self.finish(obs, command);
        Ok(command)
    }

    /// Remember the observation and the command answered.
    fn finish(&mut self, obs: Observation, command: Command) {
        self.last = Some(obs);
        self.command = Some(command);
    }

    /// The plan's command at time `t`: the edge's pusher and twist until
    /// the next observation, or the edge's end, whichever is sooner.
    fn command_at(&self, t: f64) -> Command {
        let tau = t - self.plan.t0.unwrap_or(t);
        match self
            .plan
            .edge_at(tau)
            .and_then(|(k, into)| Some((k, into, self.plan.push(k)?)))
        {
            Some((_, into, (pusher, twist))) => {
                let left = 1.0 - into;
                Command {
                    pusher: Some(pusher),
                    twist,
                    duration: left.min(self.config.period),
                    done: false,
                }
            }
            None => Command::stop(false),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod run_tests;
#[cfg(test)]
mod tests;
