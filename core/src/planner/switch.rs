//! Where a plan may switch pushers (DESIGN §4 "Switching pushers"): at a
//! switch the previous pusher is taken away before the next one touches, so
//! for that moment the fingers alone hold the object against its weight.
//! A pose where they cannot (at the nominal grasp; at the box's weak corner
//! when planning robustly) is one where the plan keeps its pusher.

use super::push::StepContext;
use crate::kinematics::Pose;
use crate::robust::Uncertainty;

/// Where a search started mid-task may switch pushers
/// ([`Planner::new_while_pushed`](super::Planner::new_while_pushed)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SwitchAt {
    /// Where the fingers hold at the values the stick tests use: the
    /// nominal grasp, or over the robust box (as every search from a start).
    Held,
    /// Where they hold over this box (the closed loop's credible box, for
    /// a nominal replan at the estimate).
    HeldOver(Uncertainty),
    /// Anywhere: the closed loop's last resort, when no plan holds at its
    /// switches (DESIGN §4.1).
    Anywhere,
}

impl StepContext<'_> {
    /// True when the fingers alone hold the object at `pose`: the nominal
    /// grasp's `Grasp::holds`, or `RobustGrasp::holds` (the weak corner)
    /// over the box when planning robustly, or over the box given by
    /// [`with_hold`](Self::with_hold).
    pub fn fingers_hold(&self, pose: &Pose) -> bool {
        match &self.hold {
            Some(r) => r.grasp_at(pose, self.grip).holds(),
            None => self.support_at(pose).grasps().0.holds(),
        }
    }

    /// The pushers (a bit mask, as `feasible_pushers`) an edge leaving
    /// `at` may use after an edge of pusher `incoming`: every one where
    /// the fingers hold the object or no pusher touches yet (`None`: the
    /// start, where holding is checked once); else only `incoming`.
    pub fn may_push(&self, at: &Pose, incoming: Option<usize>) -> u32 {
        match incoming {
            Some(q) if !self.switch_anywhere && !self.fingers_hold(at) => {
                if q < 32 {
                    1 << q
                } else {
                    0
                }
            }
            _ => self.every_pusher(),
        }
    }

    /// True when an edge of `pusher` may leave `at` after one of
    /// `incoming` ([`may_push`](Self::may_push)).
    pub fn may_switch(&self, at: &Pose, incoming: Option<usize>, pusher: usize) -> bool {
        incoming.is_none_or(|q| q == pusher)
            || (pusher < 32 && self.may_push(at, incoming) & (1 << pusher) != 0)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use crate::control::scaled;
    use crate::planner::{PlanResult, Planner, PlannerConfig, SwitchAt, plan};
    use crate::robust::Factors;
    use crate::scenario::{Scenario, shipped};

    /// The low-friction square at `f` on every friction, `g` on the grip
    /// and `m` on the mass (the closed loop's truths, issue 27).
    fn square(f: f64, g: f64, m: f64) -> Scenario {
        let s = shipped("square-offset-low-friction.toml");
        let factors = Factors {
            finger_friction: f,
            pusher_friction: f,
            grip: g,
            mass: m,
        };
        let start = s.task.start;
        scaled(&s, &factors, &start).unwrap()
    }

    /// The poses of `r` where it switches pushers, and whether the fingers
    /// alone hold the object at each (the nominal grasp at `grip`).
    fn switches(s: &Scenario, r: &PlanResult, grip: f64) -> Vec<bool> {
        r.steps
            .windows(3)
            .filter(|w| w[1].push.map(|p| p.pusher) != w[2].push.map(|p| p.pusher))
            .map(|w| s.grasp_at(&w[1].pose, grip).holds())
            .collect()
    }

    /// At the weak corner of ±30 % the square's goal, 20 mm off its centre,
    /// is beyond what the fingers hold (24.8 N needed, 10.5 N there), so
    /// the way there crosses poses where they cannot: the plan reaches the
    /// goal through such poses (they are reachable) and switches pushers
    /// only where they hold. Also mid-task, with a pusher pressing at a
    /// start the fingers do not hold.
    #[test]
    fn the_plan_switches_pushers_only_where_the_fingers_hold() {
        let s = square(0.7, 0.7, 1.3);
        let grip = s.grasp.force;
        let mut crossed = 0;
        for seed in 0..6 {
            let c = PlannerConfig {
                seed,
                ..PlannerConfig::for_scenario(&s)
            };
            let r = plan(&s, &c, &mut |_| false).unwrap();
            let held = switches(&s, &r, grip);
            assert!(
                held.iter().all(|&h| h),
                "seed {seed}: a switch where the fingers cannot hold: {held:?}"
            );
            crossed += r
                .steps
                .iter()
                .filter(|st| !s.grasp_at(&st.pose, grip).holds())
                .count();
        }
        assert!(
            crossed > 0,
            "no plan crossed a pose the fingers cannot hold: the test shows nothing"
        );
        // Replanning 15 mm along, where the fingers cannot hold, with the
        // left pusher pressing: the plan keeps it for its first push, the
        // tree never leaves the start by another pusher, and a plan that
        // gets there switches only where the fingers hold.
        let from = crate::kinematics::Pose::new(0.015, 0.0, 0.0);
        let s = scaled(&s, &Factors::NOMINAL, &from).unwrap();
        assert!(!s.grasp_at(&from, grip).holds());
        let left = 0;
        for seed in 0..4 {
            let c = PlannerConfig {
                seed,
                ..PlannerConfig::for_scenario(&s)
            };
            let mut p = Planner::new_while_pushed(s.clone(), c, Some(left), SwitchAt::Held).unwrap();
            p.run(&mut |_| false);
            let r = p.finish();
            let from_root = r.tree.nodes.iter().filter(|n| n.parent == Some(0));
            assert!(from_root.clone().count() > 0, "seed {seed}");
            assert!(
                from_root.into_iter().all(|n| n.pusher == Some(left)),
                "seed {seed}"
            );
            if r.steps.len() > 1 {
                assert_eq!(r.steps[1].push.map(|p| p.pusher), Some(left), "seed {seed}");
            }
            assert!(switches(&s, &r, grip).iter().all(|&h| h), "seed {seed}");
        }
    }

    /// A nominal search told to hold over a box (the closed loop's nominal
    /// replans at the estimate, over its credible box) switches only where
    /// the box's weak corner holds, though its pushes are planned at the
    /// nominal values: the square, nominal, with ±30 % for holding, against
    /// the same search holding at the nominal grasp.
    #[test]
    fn a_nominal_search_switches_only_where_its_hold_box_holds() {
        let nominal = square(1.0, 1.0, 1.0);
        let weak = square(0.7, 0.7, 1.3);
        let bx = crate::robust::Uncertainty {
            friction: 0.3,
            grip: 0.3,
            mass: 0.3,
        };
        let (mut weak_switches, mut unheld_without) = (0, 0);
        for seed in 0..6 {
            let c = PlannerConfig {
                seed,
                ..PlannerConfig::for_scenario(&nominal)
            };
            for hold in [Some(bx), None] {
                let switch = hold.map_or(SwitchAt::Held, SwitchAt::HeldOver);
                let mut p = Planner::new_while_pushed(nominal.clone(), c, None, switch).unwrap();
                p.run(&mut |_| false);
                let r = p.finish();
                let held = switches(&weak, &r, weak.grasp.force);
                weak_switches += held.len();
                if hold.is_some() {
                    assert!(held.iter().all(|&h| h), "seed {seed}: {held:?}");
                } else {
                    unheld_without += held.iter().filter(|&&h| !h).count();
                }
            }
        }
        assert!(weak_switches > 0);
        // Without the box some switch is where the weak corner cannot hold:
        // the box is what kept the others away from there.
        assert!(unheld_without > 0, "the test shows nothing");
    }
}
