//! Where a planning run from the Plan tab executes: on a worker thread on the
//! desktop, so the UI thread only draws; in the browser, which has no
//! threads, a slice per frame of the core's resumable `Planner`, so the page
//! never freezes while a hard task spends its budget. Both give the same
//! plan for a seed.

use super::plan_view::Outcome;
use motioncone_core::planner::Planner;
use web_time::{Duration, Instant};

/// A finished search as the Plan tab keeps it; `spent` is the planning time.
fn outcome(planner: Planner, spent: Duration) -> Outcome {
    let (scenario, config) = (planner.scenario().clone(), *planner.config());
    Outcome {
        result: planner.finish(),
        scenario,
        ms: spent.as_secs_f64() * 1e3,
        config,
    }
}

/// A run in progress on a worker thread.
#[cfg(not(target_arch = "wasm32"))]
pub struct Job(std::sync::mpsc::Receiver<Outcome>);

#[cfg(not(target_arch = "wasm32"))]
impl Job {
    /// Search until `budget` runs out or the search ends.
    pub fn start(mut planner: Planner, budget: Duration, ctx: &egui::Context) -> Self {
        let (tx, rx) = std::sync::mpsc::channel();
        let ctx = ctx.clone();
        std::thread::spawn(move || {
            let t0 = Instant::now();
            planner.run(&mut |i| i.is_multiple_of(16) && t0.elapsed() > budget);
            drop(tx.send(outcome(planner, t0.elapsed())));
            ctx.request_repaint();
        });
        Self(rx)
    }

    /// The outcome once the run has ended.
    pub fn poll(&mut self) -> Option<Result<Outcome, String>> {
        match self.0.try_recv() {
            Ok(o) => Some(Ok(o)),
            Err(std::sync::mpsc::TryRecvError::Empty) => None,
            Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                Some(Err("the planner thread stopped without a result".into()))
            }
        }
    }

    /// What the run is doing, for the status line.
    pub fn progress(&self) -> String {
        "planning on a worker thread…".into()
    }
}

/// Longest one frame spends planning in the browser: half a 60 Hz frame.
#[cfg(target_arch = "wasm32")]
const SLICE: Duration = Duration::from_millis(8);

/// A run in progress, advanced one slice per frame.
#[cfg(target_arch = "wasm32")]
pub struct Job {
    /// `None` once handed over as an outcome.
    planner: Option<Planner>,
    /// Planning time allowed, summed over slices.
    budget: Duration,
    /// Planning time spent so far.
    spent: Duration,
}

#[cfg(target_arch = "wasm32")]
impl Job {
    /// Search a slice per [`Job::poll`] until `budget` runs out or the
    /// search ends.
    pub fn start(planner: Planner, budget: Duration, _ctx: &egui::Context) -> Self {
        Self {
            planner: Some(planner),
            budget,
            spent: Duration::ZERO,
        }
    }

    /// Plan one slice; the outcome once the run has ended.
    pub fn poll(&mut self) -> Option<Result<Outcome, String>> {
        let planner = self.planner.as_mut()?;
        let (t0, spent, budget) = (Instant::now(), self.spent, self.budget);
        let done = planner.run(&mut |i| {
            i.is_multiple_of(8) && {
                let e = t0.elapsed();
                e > SLICE || spent + e > budget
            }
        });
        self.spent += t0.elapsed();
        if !(done || self.spent >= self.budget) {
            return None;
        }
        let planner = self.planner.take()?;
        Some(Ok(outcome(planner, self.spent)))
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
