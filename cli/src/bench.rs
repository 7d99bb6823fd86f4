//! `mcone bench`: both planners over many seeds, beside the paper's Table II.

use crate::args::BenchArgs;
use crate::output::print_json;
use crate::plan::{config, load, timed};
use crate::{Invalid, Outcome};
use motioncone_core::planner::{PlannerConfig, Propagation};
use motioncone_core::report::planner_name;
use serde::Serialize;
use std::path::Path;
use std::time::Duration;

/// Paper Table II: median planning time (s) for the motion-cone planner and
/// the stable-check planner, MATLAB on a 2.8 GHz i7.
fn paper_times(path: &Path) -> Option<(f64, f64)> {
    let n = path.file_name()?.to_str()?;
    match n {
        "square-offset-low-friction.toml" => Some((0.45, 2.83)),
        "rect-regrasp.toml" => Some((0.67, 2.54)),
        "t-shape-regrasp.toml" => Some((0.54, 0.82)),
        _ => None,
    }
}

#[derive(Serialize, Clone)]
struct Summary {
    scenario: String,
    planner: &'static str,
    runs: usize,
    success_rate: f64,
    time_ms: Quartiles,
    cost: Quartiles,
    pushes: Quartiles,
    /// The baseline's random twists per slipping push (`None`: motion cone).
    rejection_samples: Option<usize>,
    paper_time_s: Option<f64>,
}

#[derive(Serialize, Clone, Copy)]
struct Quartiles {
    median: f64,
    q1: f64,
    q3: f64,
}

fn quartiles(mut v: Vec<f64>) -> Quartiles {
    if v.is_empty() {
        return Quartiles {
            median: f64::NAN,
            q1: f64::NAN,
            q3: f64::NAN,
        };
    }
    v.sort_by(f64::total_cmp);
    let at = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
    Quartiles {
        median: at(0.5),
        q1: at(0.25),
        q3: at(0.75),
    }
}

/// One planner's runs over the seeds of one scenario.
#[derive(Default)]
struct Runs {
    times: Vec<f64>,
    costs: Vec<f64>,
    pushes: Vec<f64>,
}

impl Runs {
    /// The row of the table for `propagation` (the motion cone or the
    /// baseline).
    fn summary(
        self,
        scenario: &str,
        seeds: u64,
        propagation: Propagation,
        paper: Option<(f64, f64)>,
    ) -> Summary {
        let baseline = propagation != Propagation::MotionCone;
        Summary {
            scenario: scenario.to_string(),
            planner: planner_name(propagation),
            runs: seeds as usize,
            success_rate: self.costs.len() as f64 / seeds as f64,
            time_ms: quartiles(self.times),
            cost: quartiles(self.costs),
            pushes: quartiles(self.pushes),
            rejection_samples: match propagation {
                Propagation::MotionCone => None,
                Propagation::Rejection { samples } => Some(samples),
            },
            paper_time_s: paper.map(|(mc, base)| if baseline { base } else { mc }),
        }
    }
}

/// A number with `decimals`, or "—" where there is none (no plan found).
fn or_dash(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}")
    } else {
        "—".into()
    }
}

pub fn bench(a: &BenchArgs) -> Result<Outcome, Invalid> {
    if a.seeds == 0 {
        return Err(Invalid("--seeds: need at least one seed".into()));
    }
    let baseline = Propagation::Rejection {
        samples: a.baseline_samples,
    };
    let planners = [Propagation::MotionCone, baseline];
    let mut rows = Vec::new();
    let mut ratios = Vec::new();
    for path in &a.scenarios {
        let (s, grip) = load(path, None)?;
        // Seeds interleave the two planners, so load on this shared machine
        // falls on both alike and their ratio is fair.
        let mut runs: [Runs; 2] = Default::default();
        for seed in 0..a.seeds {
            eprint!("\r{}: seed {}/{}   ", s.source, seed + 1, a.seeds);
            for (&propagation, run) in planners.iter().zip(&mut runs) {
                let c = PlannerConfig {
                    propagation,
                    ..config(&s, grip, seed, usize::MAX, Propagation::MotionCone, None)
                };
                let (r, ms) = timed(&s, &c, Duration::from_millis(a.budget_ms), false)?;
                run.times.push(ms);
                if r.found {
                    run.costs.push(r.cost());
                    run.pushes.push(r.pushes().len() as f64);
                }
            }
        }
        eprintln!();
        let [mc, base] = runs;
        let paper = paper_times(path);
        let (mc, base) = (
            mc.summary(&s.source, a.seeds, planners[0], paper),
            base.summary(&s.source, a.seeds, planners[1], paper),
        );
        ratios.push((s.source.clone(), mc.time_ms.median / base.time_ms.median));
        rows.extend([mc, base]);
    }
    if a.json {
        print_json(
            &serde_json::json!({ "units": { "time": "ms", "paper_time": "s" }, "budget_ms": a.budget_ms, "rows": rows }),
        )?;
        return Ok(Outcome::Done);
    }
    out!(
        "{:<48} {:<16} {:>8} {:>25} {:>8} {:>7} {:>12}",
        "scenario",
        "planner",
        "success",
        "time ms: median [IQR]",
        "cost",
        "pushes",
        "paper (s)"
    );
    for r in &rows {
        out!(
            "{:<48} {:<16} {:>7.0}% {:>9.3} [{:.3}, {:.3}] {:>8} {:>7} {:>12}",
            r.scenario,
            r.planner,
            r.success_rate * 100.0,
            r.time_ms.median,
            r.time_ms.q1,
            r.time_ms.q3,
            or_dash(r.cost.median, 2),
            or_dash(r.pushes.median, 0),
            r.paper_time_s
                .map_or_else(|| "—".to_string(), |t| format!("{t:.2}"))
        );
    }
    for (scenario, ratio) in &ratios {
        out!(
            "{scenario}: motion-cone / rejection-check median time = {}×",
            or_dash(*ratio, 2)
        );
    }
    out!(
        "rejection-check: {}",
        match a.baseline_samples {
            0 => "the paper's: a sample whose push slips is refused (--baseline-samples 0)".to_string(),
            n => format!(
                "the closest sticking one of {n} random twists around a push that slips (--baseline-samples)"
            ),
        }
    );
    out!("paper: MATLAB R2017a, Intel Core i7 2.8 GHz, median of 10 trials (its Table II)");
    Ok(Outcome::Done)
}
