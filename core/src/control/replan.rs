//! Planning again from the observed pose at the current estimate (DESIGN
//! §4.1 "Replanning"): robustly over the estimate's credible box where
//! such a plan is found, else nominally at the estimate; before each
//! search, the rest of the plan being followed is tried first — one
//! straight push from the observed pose onto a later pose of it, and its
//! remaining edges re-checked at the new parameters.

use super::{Controller, StartError, world::scaled};
use crate::kinematics::Pose;
use crate::planner::{
    FeasibilityMemo, Metric, PlanStep, Planner, PlannerConfig, Push, StepContext, SwitchAt, within,
};
use crate::robust::{Factors, Uncertainty, lowest_friction_cones};
use crate::scenario::Scenario;

/// A plan to follow.
pub(super) struct Planned {
    pub(super) steps: Vec<PlanStep>,
    pub(super) robust: bool,
    pub(super) found: bool,
    pub(super) repaired: bool,
}

impl Controller {
    /// Plan from `from`: at the file's values over the prior box for the
    /// first plan, at the estimate over its credible box afterwards.
    pub(super) fn plan_from(&self, from: &Pose, first: bool) -> Result<Planned, StartError> {
        let learnt = !first && self.config.estimate;
        let (factors, credible) = if learnt {
            let e = self.estimator.estimate();
            (e.factors(), e.credible_box())
        } else {
            (Factors::NOMINAL, self.config.prior)
        };
        let s = if first {
            self.scenario.clone()
        } else {
            scaled(&self.scenario, &factors, from)?
        };
        let grip = self.config.planner.grip * factors.grip;
        let seed = self.config.planner.seed.wrapping_add(self.replans.len() as u64);
        // Stages, each tried (the rest of the plan reused, then a search)
        // until one finds a plan: robust over the credible box; nominal at
        // the estimate, switching pushers only where the fingers hold over
        // the credible box, then where they hold at the estimate, then
        // anywhere (DESIGN §4.1: a switch where the fingers cannot hold
        // lets the object fall for a moment, a plan that never gets there
        // does worse). The first plan has no such stages: it is the file's.
        let mut stages: Vec<(Option<Uncertainty>, SwitchAt)> = Vec::new();
        if self.config.robust && !credible.is_zero() {
            stages.push((Some(credible), SwitchAt::Held));
        }
        if !first && !credible.is_zero() {
            stages.push((None, SwitchAt::HeldOver(credible)));
        }
        stages.push((None, SwitchAt::Held));
        if !first {
            stages.push((None, SwitchAt::Anywhere));
        }
        let last = stages.len() - 1;
        let mut closest = None;
        for (k, (robust, switch)) in stages.into_iter().enumerate() {
            if !first && let Some(steps) = self.repair(&s, grip, robust, switch, from) {
                return Ok(Planned {
                    steps,
                    robust: robust.is_some(),
                    found: true,
                    repaired: true,
                });
            }
            let config = PlannerConfig {
                seed,
                grip,
                robust,
                // The stricter stages get the robust attempts' budget.
                max_iterations: if k == last {
                    self.config.planner.max_iterations
                } else {
                    self.config.robust_iterations
                },
                ..self.config.planner
            };
            // Mid-task the object rests on a pusher: the fingers need not
            // hold it alone at the pose planned from, unless the new plan
            // leaves that pusher there (DESIGN §4 "Switching pushers").
            let result = if first {
                Planner::new(s.clone(), config)
            } else {
                Planner::new_while_pushed(s.clone(), config, self.pressing(), switch)
            }
            .map(|mut p| {
                p.run(&mut |_| false);
                p.finish()
            });
            match (result, k == last) {
                (Ok(r), _) if r.found => {
                    return Ok(Planned {
                        steps: r.steps,
                        robust: robust.is_some(),
                        found: true,
                        repaired: false,
                    });
                }
                (Ok(r), true) => closest = Some(r.steps),
                (Err(e), true) => return Err(e.into()),
                // An attempt that fails or cannot start falls back to the
                // next stage.
                (_, false) => {}
            }
        }
        Ok(Planned {
            steps: closest.unwrap_or_else(|| {
                vec![PlanStep {
                    pose: *from,
                    push: None,
                }]
            }),
            robust: false,
            found: false,
            repaired: false,
        })
    }

    /// The pusher pressing on the object now: the last command's.
    fn pressing(&self) -> Option<usize> {
        self.command.and_then(|c| c.pusher)
    }

    /// The rest of the plan being followed, reached from `from` by one
    /// straight push onto the latest of its poses that it can reach, if
    /// every remaining edge is still feasible on `s` (at the estimate,
    /// over `robust` when given; its switches as `switch` says) and the
    /// plan ends within tolerance.
    fn repair(
        &self,
        s: &Scenario,
        grip: f64,
        robust: Option<Uncertainty>,
        switch: SwitchAt,
        from: &Pose,
    ) -> Option<Vec<PlanStep>> {
        let steps = &self.plan.steps;
        let task = &s.task;
        if !within(&steps.last()?.pose, &task.goal, &task.tolerance) {
            return None;
        }
        let cones = match &robust {
            Some(u) => lowest_friction_cones(s, u).ok()?,
            None => Vec::new(),
        };
        let (hold, hold_cones) = match switch {
            SwitchAt::HeldOver(u) => (Some(u), lowest_friction_cones(s, &u).ok()?),
            SwitchAt::Held | SwitchAt::Anywhere => (None, Vec::new()),
        };
        let memo = FeasibilityMemo::default();
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        let ctx = StepContext::new(s, grip, metric, self.config.planner.step, &memo)
            .with_robust(robust.map(|u| (u, &cones[..])))
            .with_certain(self.config.planner.certain)
            .with_hold(hold.map(|u| (u, &hold_cones[..])))
            .with_switch_anywhere(switch == SwitchAt::Anywhere);
        let now = self
            .last
            .zip(self.plan.t0)
            .and_then(|(o, t0)| self.plan.edge_at(o.t - t0))
            .map_or(0, |(k, _)| k);
        let current = self.pressing();
        let pusher_into = |j: usize| steps.get(j).and_then(|st| st.push).map(|p| p.pusher);
        // The edges after pose `j` are still feasible, and their switches
        // at poses the fingers hold at the new parameters (DESIGN §4
        // "Switching pushers"), from `j` on.
        let mut rest_ok = true;
        for j in (now + 1..steps.len()).rev() {
            if let Some((pusher, v)) = steps
                .get(j + 1)
                .and_then(|st| st.push)
                .map(|p| (p.pusher, p.twist))
            {
                rest_ok = rest_ok && ctx.feasible(&steps[j].pose, pusher, v);
                // The switch at pose `j + 1` (if any) was checked above.
                if j + 2 < steps.len() {
                    rest_ok =
                        rest_ok && ctx.may_switch(&steps[j + 1].pose, Some(pusher), pusher_into(j + 2)?);
                }
            }
            if !rest_ok {
                return None;
            }
            // The joining push ends at pose `j`, where the plan's next edge
            // may switch from it.
            if let Some((pusher, twist)) = ctx.edge(from, &steps[j].pose, current)
                && pusher_into(j + 1).is_none_or(|next| ctx.may_switch(&steps[j].pose, Some(pusher), next))
            {
                let mut out = vec![
                    PlanStep {
                        pose: *from,
                        push: None,
                    },
                    PlanStep {
                        pose: steps[j].pose,
                        push: Some(Push { pusher, twist }),
                    },
                ];
                out.extend_from_slice(&steps[j + 1..]);
                return Some(out);
            }
        }
        None
    }
}
