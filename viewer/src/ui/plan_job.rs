//! Where a planning run from the Plan tab executes: a slice per frame of the
//! core's resumable `Planner`, on the desktop as in the browser (which has
//! no threads), so the window never freezes while a hard task spends its
//! budget, and the tree can be drawn as it grows. The slices give the plan
//! one uninterrupted call gives for the seed.

use super::plan_view::Outcome;
use motioncone_core::planner::Planner;
use web_time::{Duration, Instant};

/// A finished search as the Plan tab keeps it; `spent` is the planning
/// time, `budget` what it was allowed.
fn outcome(planner: Planner, spent: Duration, budget: Duration) -> Outcome {
    let (scenario, config) = (planner.scenario().clone(), *planner.config());
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    Outcome::new(planner.finish(), scenario, ms(spent), ms(budget), config)
}

/// Longest one frame spends planning: half a 60 Hz frame.
pub const SLICE: Duration = Duration::from_millis(8);

/// A run in progress, advanced one slice per frame.
pub struct Job {
    /// `None` once handed over as an outcome.
    planner: Option<Planner>,
    /// Planning time allowed, summed over slices.
    budget: Duration,
    /// Planning time spent so far.
    spent: Duration,
    /// Planning time per [`Job::poll`] ([`SLICE`] in the app).
    slice: Duration,
}

impl Job {
    /// Search a `slice` per [`Job::poll`] (checked every 8 iterations)
    /// until `budget` runs out or the search ends.
    pub fn start(planner: Planner, budget: Duration, slice: Duration) -> Self {
        Self {
            planner: Some(planner),
            budget,
            spent: Duration::ZERO,
            slice,
        }
    }

    /// Plan one slice; the outcome once the run has ended.
    pub fn poll(&mut self) -> Option<Result<Outcome, String>> {
        let planner = self.planner.as_mut()?;
        let (t0, spent, budget, slice) = (Instant::now(), self.spent, self.budget, self.slice);
        // Every poll makes progress: the first check it may stop at is the
        // next multiple of 8 after where the last poll stopped.
        let first = planner.iterations();
        let done = planner.run(&mut |i| {
            i > first && i.is_multiple_of(8) && {
                let e = t0.elapsed();
                e > slice || spent + e > budget
            }
        });
        self.spent += t0.elapsed();
        if !(done || self.spent >= self.budget) {
            return None;
        }
        let planner = self.planner.take()?;
        Some(Ok(outcome(planner, self.spent, self.budget)))
    }

    /// The search in progress (its tree so far).
    pub fn planner(&self) -> Option<&Planner> {
        self.planner.as_ref()
    }

    /// What the run is doing, for the status line.
    pub fn progress(&self) -> String {
        let Some(p) = &self.planner else {
            return String::new();
        };
        format!(
            "planning… {} iterations, {} nodes, {:.0} of {} ms",
            p.iterations(),
            p.tree().nodes.len(),
            self.spent.as_secs_f64() * 1e3,
            self.budget.as_millis()
        )
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use motioncone_core::Scenario;
    use motioncone_core::planner::{PlannerConfig, plan};

    /// Polled with an empty slice the search advances 8 iterations a poll,
    /// so the tree the Plan tab draws grows poll by poll; it ends with the
    /// plan of one uninterrupted call.
    #[test]
    fn the_tree_grows_poll_by_poll_and_ends_as_one_call_ends() {
        let text = crate::assets::SCENARIOS
            .iter()
            .find(|(n, _)| n.starts_with("u-channel"))
            .unwrap()
            .1;
        let s = Scenario::from_toml(text, "u-channel-route.toml").unwrap();
        let c = PlannerConfig {
            seed: 3,
            ..PlannerConfig::for_scenario(&s)
        };
        let whole = plan(&s, &c, &mut |_| false).unwrap();
        let mut job = Job::start(
            Planner::new(s, c).unwrap(),
            Duration::from_secs(60),
            Duration::ZERO,
        );
        let mut sizes = Vec::new();
        let outcome = loop {
            if let Some(p) = job.planner() {
                sizes.push(p.tree().nodes.len());
            }
            if let Some(o) = job.poll() {
                break o.unwrap();
            }
        };
        assert!(sizes.len() > 2, "{} polls", sizes.len());
        assert!(
            sizes.windows(2).all(|w| w[0] <= w[1]) && sizes.last() > sizes.first(),
            "{sizes:?}"
        );
        assert_eq!(outcome.result.steps, whole.steps);
        assert_eq!(outcome.result.tree.nodes.len(), whole.tree.nodes.len());
    }
}
