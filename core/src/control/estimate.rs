//! The closed loop's estimate of the friction, grip and mass factors
//! (DESIGN §4.1 "Estimation"): a grid over the prior box, weighted by the
//! likelihood of what each push did, with the outcome enumeration of §3.8
//! as the model.
//!
//! **Why a grid.** The unknowns are three factors on the file's values,
//! bounded by a box, and the likelihood of one window of observations is
//! the outcome enumeration (a few µs per member of the box, no gradient):
//! 7 levels per factor are 343 cells, each updated exactly, with no
//! resampling noise, no degeneracy to repair and the same answer for the
//! same observations (a particle filter of that size would need all three).
//! The posterior's marginals give the estimate (their means) and its
//! credible box (their 5–95 % quantiles).
//!
//! **What can be learnt.** The outcome of a push depends on grip, finger
//! friction and mass only through `ρ = n_f μ_c N / (m g_∥)` (DESIGN §3.7,
//! the same scaling holds for every mode of §3.8), and on the pusher
//! friction. With one friction factor for fingers and pushers, the data
//! tell the friction factor `f` and the ratio `g / m` apart, never `g` from
//! `m`: the grid keeps all three, and its `g` and `m` marginals move
//! together.

use super::observe::ControlError;
use crate::friction_cone::FrictionCone;
use crate::gravity::SupportKind;
use crate::kinematics::Pose;
use crate::outcome::{Contact, Mode, Outcome, outcomes};
use crate::robust::{Factors, Uncertainty};
use crate::scenario::Scenario;
use crate::spatial::Twist;

/// How well the model and the sensor agree with the world: the spread the
/// likelihood allows around a predicted pose (DESIGN §4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseModel {
    /// One observation's standard deviation per component (m, m, rad).
    pub sigma: Pose,
    /// The outcome model's relative error: the predicted displacement's
    /// size (in the planner's metric) times this is one standard deviation
    /// more, per component.
    pub model_error: f64,
    /// The object's radius of gyration `L` (m), which turns an angle into a
    /// length in the metric.
    pub length: f64,
}

/// A floor under every standard deviation (1 µm, 0.001°), so that an
/// ideal sensor and a motionless prediction still give a finite density.
const FLOOR: [f64; 3] = [1e-6, 1e-6, 1.745_329_251_994_33e-5];

impl NoiseModel {
    /// The log density of observing `to` when the model predicts
    /// `predicted` and sticking would have given `stuck` (all from the same
    /// observed start): independent Gaussians per component with variance
    /// `2σ² + (ε s)² + floor²`, `s` the size in the metric of the
    /// prediction's departure from sticking (divided by `L` for `θ`). The
    /// gripper's motion is commanded, so the model's error is in what the
    /// object does in the world (`ξ`, DESIGN §3.8), not in the whole motion.
    /// Two noisy observations make one difference, hence `2σ²`.
    pub fn log_density(&self, predicted: &Pose, stuck: &Pose, to: &Pose) -> f64 {
        let d = [
            predicted.x - stuck.x,
            predicted.z - stuck.z,
            predicted.theta - stuck.theta,
        ];
        let size = (d[0] * d[0] + d[1] * d[1] + (self.length * d[2]).powi(2)).sqrt() * self.model_error;
        let model = [size, size, size / self.length.max(1e-9)];
        let sigma = [self.sigma.x, self.sigma.z, self.sigma.theta];
        let miss = [to.x - predicted.x, to.z - predicted.z, to.theta - predicted.theta];
        (0..3)
            .map(|k| {
                let var = 2.0 * sigma[k] * sigma[k] + model[k] * model[k] + FLOOR[k] * FLOOR[k];
                -0.5 * miss[k] * miss[k] / var - 0.5 * (std::f64::consts::TAU * var).ln()
            })
            .sum()
    }
}

/// The best fit among the outcomes of one push for one set of parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Fit {
    /// The outcome that explains the observation best.
    pub outcome: Outcome,
    /// Its log-likelihood ([`NoiseModel::log_density`]).
    pub log_likelihood: f64,
}

/// Every consistent outcome of the push `v` against `contact` at `grasp`
/// (DESIGN §3.8), each with the log-likelihood of having carried the
/// object from `from` to `to` in `dt` seconds, best first. The model says
/// which motions are possible, not how likely each is, so a parameter set's
/// likelihood is that of its best-fitting outcome.
pub fn fits(
    noise: &NoiseModel,
    grasp: &crate::Grasp,
    contact: &Contact<'_>,
    (from, to): (&Pose, &Pose),
    dt: f64,
    v: Twist,
    (at, com): (crate::spatial::Vec2, crate::spatial::Vec2),
) -> Vec<Fit> {
    let stuck = from.integrate(v, dt, at, com);
    let mut out: Vec<Fit> = outcomes(grasp, contact, v)
        .into_iter()
        .map(|outcome| {
            let predicted = from.integrate(outcome.twist, dt, at, com);
            Fit {
                outcome,
                log_likelihood: noise.log_density(&predicted, &stuck, to),
            }
        })
        .collect();
    out.sort_by(|a, b| b.log_likelihood.total_cmp(&a.log_likelihood));
    out
}

/// A parameter set with no consistent outcome (the model is silent) is
/// given the density of a miss of this many standard deviations.
const SILENT_SIGMAS: f64 = 6.0;

/// The estimate now: the posterior mean of each factor and its credible
/// box (the 5 % and 95 % quantiles of each marginal).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Posterior mean of the friction factor (fingers and pushers).
    pub friction: f64,
    /// Posterior mean of the grip factor.
    pub grip: f64,
    /// Posterior mean of the mass factor.
    pub mass: f64,
    /// Per factor (friction, grip, mass), the credible interval `(low, high)`.
    pub credible: [(f64, f64); 3],
}

impl Estimate {
    /// The mean as the factors a scenario is scaled by (one friction factor
    /// for fingers and pushers).
    pub fn factors(&self) -> Factors {
        Factors {
            finger_friction: self.friction,
            grip: self.grip,
            mass: self.mass,
            pusher_friction: self.friction,
        }
    }

    /// The credible box as relative half-widths around the mean (DESIGN
    /// §3.7): the larger side of each interval over the mean, capped at
    /// [`MAX_HALF_WIDTH`](crate::robust::MAX_HALF_WIDTH).
    pub fn credible_box(&self) -> Uncertainty {
        let half = |mean: f64, (lo, hi): (f64, f64)| {
            ((mean - lo).max(hi - mean) / mean).clamp(0.0, crate::robust::MAX_HALF_WIDTH)
        };
        Uncertainty {
            friction: half(self.friction, self.credible[0]),
            grip: half(self.grip, self.credible[1]),
            mass: half(self.mass, self.credible[2]),
        }
    }
}

/// What one window of observations said.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Verdict {
    /// The outcome's mode with the most posterior evidence.
    pub mode: Mode,
    /// Log of (evidence for `mode`) over (evidence for sticking); 0 when
    /// `mode` is stick, `+∞` when no member of the box can stick.
    pub against_stick: f64,
}

/// The grid posterior over (friction, grip, mass) factors.
#[derive(Debug, Clone)]
pub struct Estimator {
    /// Factor values per axis: friction, grip, mass.
    levels: [Vec<f64>; 3],
    /// Log weight per cell, `(i_f, i_g, i_m)` at `(i_f n_g + i_g) n_m + i_m`.
    log_w: Vec<f64>,
    /// Per friction level, every pusher's cone at that friction.
    cones: Vec<Vec<FrictionCone>>,
    noise: NoiseModel,
}

/// Evenly spaced levels over `1 ± half`: one at 1 for a zero half-width.
fn levels(half: f64, n: usize) -> Vec<f64> {
    if half <= 0.0 || n < 2 {
        return vec![1.0];
    }
    (0..n)
        .map(|i| 1.0 + half * (2.0 * i as f64 / (n - 1) as f64 - 1.0))
        .collect()
}

impl Estimator {
    /// A uniform prior over the box `prior` around `scenario`'s values, `n`
    /// levels per factor with a non-zero half-width (on a table the grip
    /// has none). Fails only on a degenerate pusher cone at some level.
    pub fn new(
        scenario: &Scenario,
        prior: &Uncertainty,
        n: usize,
        noise: NoiseModel,
    ) -> Result<Self, crate::cone_hull::HullError> {
        let grip = match scenario.gravity.support() {
            SupportKind::Fingers => prior.grip,
            SupportKind::Table => 0.0,
        };
        let levels = [levels(prior.friction, n), levels(grip, n), levels(prior.mass, n)];
        let cones = levels[0]
            .iter()
            .map(|f| {
                scenario
                    .pushers
                    .iter()
                    .map(|p| FrictionCone::new(p.shape, p.normal, p.friction * f, scenario.object.com))
                    .collect()
            })
            .collect::<Result<Vec<Vec<_>>, _>>()?;
        let cells = levels.iter().map(Vec::len).product();
        Ok(Self {
            levels,
            log_w: vec![0.0; cells],
            cones,
            noise,
        })
    }

    /// The number of cells.
    pub fn cells(&self) -> usize {
        self.log_w.len()
    }

    /// The factors of cell `c` and its friction level.
    fn cell(&self, c: usize) -> (Factors, usize) {
        let (ng, nm) = (self.levels[1].len(), self.levels[2].len());
        let (i_f, i_g, i_m) = (c / (ng * nm), (c / nm) % ng, c % nm);
        let f = self.levels[0][i_f];
        (
            Factors {
                finger_friction: f,
                grip: self.levels[1][i_g],
                mass: self.levels[2][i_m],
                pusher_friction: f,
            },
            i_f,
        )
    }

    /// Weigh every cell by the likelihood that the push `v` by `pusher`,
    /// followed for `dt` seconds with nominal grip `grip`, took the object
    /// from `from` to `to` (both observed), and say which outcome the
    /// evidence favours, judged with the weights before this update.
    #[allow(clippy::too_many_arguments)] // one window: where, how long, which push
    pub fn update(
        &mut self,
        scenario: &Scenario,
        grip: f64,
        from: &Pose,
        to: &Pose,
        dt: f64,
        pusher: usize,
        v: Twist,
    ) -> Result<Verdict, ControlError> {
        if !(dt > 0.0 && dt.is_finite()) || pusher >= scenario.pushers.len() {
            return Err(ControlError::NotFinite("the window's duration"));
        }
        let (at, com) = (scenario.grasp.at, scenario.object.com);
        let finger = from.finger_on_object(at);
        let p = &scenario.pushers[pusher];
        // A silent cell is scored as a miss of `SILENT_SIGMAS` σ of the stick.
        let stick_end = from.integrate(v, dt, at, com);
        let silent =
            self.noise.log_density(&stick_end, &stick_end, &stick_end) - 0.5 * SILENT_SIGMAS * SILENT_SIGMAS;
        let prior_max = self.log_w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let mut evidence: Vec<(Mode, f64)> = Vec::new();
        for c in 0..self.log_w.len() {
            let (factors, i_f) = self.cell(c);
            let grasp = scenario.grasp_with_factors(finger, grip, &factors);
            let contact = Contact::new(p, com).with_cone(&self.cones[i_f][pusher]);
            let fits = fits(&self.noise, &grasp, &contact, (from, to), dt, v, (at, com));
            let prior = self.log_w[c] - prior_max;
            // Per mode, this cell's best fit, weighted by its prior.
            for f in &fits {
                let e = (prior + f.log_likelihood - silent).exp();
                match evidence.iter_mut().find(|(m, _)| *m == f.outcome.mode) {
                    Some((_, sum)) => *sum += e,
                    None => evidence.push((f.outcome.mode, e)),
                }
            }
            self.log_w[c] += fits.first().map_or(silent, |f| f.log_likelihood);
        }
        let max = self.log_w.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if max.is_finite() {
            self.log_w.iter_mut().for_each(|w| *w -= max);
        }
        let stick = evidence
            .iter()
            .find(|(m, _)| *m == Mode::Stick)
            .map_or(0.0, |(_, e)| *e);
        let best = evidence
            .iter()
            .copied()
            .fold(None::<(Mode, f64)>, |b, x| match b {
                Some(b) if b.1 >= x.1 => Some(b),
                _ => Some(x),
            });
        Ok(match best {
            Some((mode, e)) if mode != Mode::Stick && e > 0.0 => Verdict {
                mode,
                against_stick: (e / stick).ln(),
            },
            _ => Verdict {
                mode: Mode::Stick,
                against_stick: 0.0,
            },
        })
    }

    /// The posterior's normalised weights, cell by cell.
    fn weights(&self) -> Vec<f64> {
        let w: Vec<f64> = self.log_w.iter().map(|l| l.exp()).collect();
        let sum: f64 = w.iter().sum();
        w.into_iter().map(|x| x / sum).collect()
    }

    /// The estimate now (the prior's centre before any update).
    pub fn estimate(&self) -> Estimate {
        let w = self.weights();
        let (ng, nm) = (self.levels[1].len(), self.levels[2].len());
        let index = |c: usize, axis: usize| match axis {
            0 => c / (ng * nm),
            1 => (c / nm) % ng,
            _ => c % nm,
        };
        let mut mean = [0.0; 3];
        let mut credible = [(1.0, 1.0); 3];
        for (axis, levels) in self.levels.iter().enumerate() {
            let mut marginal = vec![0.0; levels.len()];
            for (c, x) in w.iter().enumerate() {
                marginal[index(c, axis)] += x;
            }
            mean[axis] = marginal.iter().zip(levels).map(|(p, l)| p * l).sum();
            let quantile = |q: f64| {
                let mut cdf = 0.0;
                for (p, l) in marginal.iter().zip(levels) {
                    cdf += p;
                    if cdf >= q {
                        return *l;
                    }
                }
                levels[levels.len() - 1]
            };
            credible[axis] = (quantile(0.05), quantile(0.95));
        }
        Estimate {
            friction: mean[0],
            grip: mean[1],
            mass: mean[2],
            credible,
        }
    }
}
