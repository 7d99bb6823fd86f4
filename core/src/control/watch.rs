//! What the observations say (DESIGN §4.1 "One step"): the residual's
//! filter, the deviation test and the estimate window, whose closing
//! weighs the estimate and can find that a push did not stick.

use super::{ControlError, Controller, Observation, ReplanReason};
use crate::kinematics::Pose;
use crate::outcome::Mode;
use crate::spatial::Twist;

/// The estimate window: one command followed from an observed pose.
#[derive(Debug, Clone, Copy)]
pub(super) struct Window {
    pub(super) from: Pose,
    pub(super) t_from: f64,
    pub(super) to: Pose,
    pub(super) t_to: f64,
    pub(super) pusher: usize,
    pub(super) twist: Twist,
}

impl Controller {
    /// The plan's prediction corrected by the residual's straight-line
    /// fit over the window, evaluated now: unbiased when the object drifts
    /// from the plan at a steady rate (a slip), where the mean would lag by
    /// half a window. The observation itself until the window is full.
    pub(super) fn filtered(&self, predicted: &Pose, obs: &Observation) -> Pose {
        if self.residuals.len() < self.config.window {
            return obs.pose;
        }
        let n = self.residuals.len() as f64;
        let t_mean = self.residuals.iter().map(|r| r.0).sum::<f64>() / n;
        let spread: f64 = self.residuals.iter().map(|r| (r.0 - t_mean).powi(2)).sum();
        let at_now = |k: usize| {
            let mean = self.residuals.iter().map(|r| r.1[k]).sum::<f64>() / n;
            if spread <= 0.0 {
                return mean;
            }
            let slope = self
                .residuals
                .iter()
                .map(|r| (r.0 - t_mean) * (r.1[k] - mean))
                .sum::<f64>()
                / spread;
            mean + slope * (obs.t - t_mean)
        };
        Pose::new(
            predicted.x + at_now(0),
            predicted.z + at_now(1),
            predicted.theta + at_now(2),
        )
    }

    /// The deviation test on the averaged residual.
    pub(super) fn deviates(&self) -> bool {
        if self.residuals.len() < self.config.window {
            return false;
        }
        let tol = self.scenario.task.tolerance;
        let t = self
            .config
            .threshold
            .unwrap_or(Pose::new(tol.x / 2.0, tol.z / 2.0, tol.theta / 2.0));
        let floor = 4.0 / (self.config.window as f64).sqrt();
        let sigma = self.config.noise;
        let limit = [
            t.x.max(floor * sigma.x),
            t.z.max(floor * sigma.z),
            t.theta.max(floor * sigma.theta),
        ];
        let n = self.residuals.len() as f64;
        (0..3).any(|k| (self.residuals.iter().map(|r| r.1[k]).sum::<f64>() / n).abs() > limit[k])
    }

    /// Extend the estimate window to `obs` and close it when the next
    /// planned push (`planned`) differs from its own, it has moved `span`
    /// or `force` (a replan follows): weigh the estimate by it, and say
    /// whether a push planned to stick did something else.
    pub(super) fn close_window(
        &mut self,
        obs: &Observation,
        planned: Option<(usize, Twist)>,
        force: bool,
    ) -> Result<Option<ReplanReason>, ControlError> {
        let Some(w) = &mut self.window else {
            return Ok(None);
        };
        w.to = obs.pose;
        w.t_to = obs.t;
        let dt = w.t_to - w.t_from;
        let s = &self.scenario;
        let moved = {
            let end = w.from.integrate(w.twist, dt, s.grasp.at, s.object.com);
            let metric = crate::planner::Metric {
                length: s.object.characteristic_length(),
            };
            metric.distance(&w.from, &end)
        };
        let same = planned == Some((w.pusher, w.twist));
        if same && moved < self.config.span && !force {
            return Ok(None);
        }
        let w = *w;
        self.window = None;
        if dt <= 0.0 || !self.config.estimate {
            return Ok(None);
        }
        let verdict = self.estimator.update(
            &self.scenario,
            self.config.planner.grip,
            &w.from,
            &w.to,
            dt,
            w.pusher,
            w.twist,
        )?;
        self.verdicts.push((obs.t, verdict));
        if same {
            // The window goes on with the same command from here.
            self.window = Some(Window {
                from: obs.pose,
                t_from: obs.t,
                ..w
            });
        }
        Ok(
            (verdict.mode != Mode::Stick && verdict.against_stick > self.config.slip_evidence)
                .then_some(ReplanReason::Outcome(verdict.mode)),
        )
    }
}
