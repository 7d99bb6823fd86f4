//! The closed loop's settings and their defaults (DESIGN §4.1).

use crate::kinematics::Pose;
use crate::planner::PlannerConfig;
use crate::robust::Uncertainty;
use crate::scenario::Scenario;

/// Closed-loop settings (DESIGN §4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlConfig {
    /// The planner's settings for every plan (the seed of replan `k` is
    /// `seed + k`; the grip is the estimate's).
    pub planner: PlannerConfig,
    /// The box the estimate lives in, as relative half-widths around the
    /// file's values (default: the file's `[uncertainty]`, else ±30 % each;
    /// on a table the grip has none).
    pub prior: Uncertainty,
    /// Observation noise, one standard deviation per component (m, m, rad).
    pub noise: Pose,
    /// Time between observations the commands ask for (s).
    pub period: f64,
    /// Learn the factors (`false`: plan at the file's values throughout).
    pub estimate: bool,
    /// Plan robustly over the estimate's credible box when such a plan is
    /// found within `robust_iterations`; else nominally at the estimate.
    pub robust: bool,
    /// Iteration budget of each robust attempt.
    pub robust_iterations: usize,
    /// Observations whose residuals are averaged before the deviation test.
    pub window: usize,
    /// Replan when the averaged residual exceeds this in some component
    /// (m, m, rad); `None`: half the task's tolerance. Never below
    /// `4 σ / √window`, so noise alone does not replan.
    pub threshold: Option<Pose>,
    /// The outcome model's relative error in the likelihood.
    pub model_error: f64,
    /// Estimate windows close after this much predicted motion (m, metric).
    pub span: f64,
    /// Levels per factor of the estimate's grid.
    pub levels: usize,
    /// Log evidence ratio above which a slip, not the planned stick, is
    /// taken to have happened (and the controller replans).
    pub slip_evidence: f64,
    /// Give up after this many replans.
    pub max_replans: usize,
}

impl ControlConfig {
    /// Defaults for `scenario`: its planner defaults, the file's
    /// `[uncertainty]` as the prior box or else ±30 %,
    /// 0.05 mm / 0.05° noise, 100 Hz, estimation and robust attempts on
    /// (2000 iterations), a window of 4, half the tolerance, 15 % model
    /// error, 1 mm windows, 7 levels (343 cells), evidence ratio e³, 30
    /// replans.
    pub fn for_scenario(scenario: &Scenario) -> Self {
        let grip = match scenario.gravity.support() {
            crate::gravity::SupportKind::Fingers => 0.3,
            crate::gravity::SupportKind::Table => 0.0,
        };
        Self {
            planner: PlannerConfig::for_scenario(scenario),
            prior: scenario.uncertainty.unwrap_or(Uncertainty {
                friction: 0.3,
                grip,
                mass: 0.3,
            }),
            noise: Pose::from_mm_deg(0.05, 0.05, 0.05),
            period: 0.01,
            estimate: true,
            robust: true,
            robust_iterations: 2000,
            window: 4,
            threshold: None,
            model_error: 0.15,
            span: 1e-3,
            levels: 7,
            slip_evidence: 3.0,
            max_replans: 30,
        }
    }
}
