//! `mcone plan` and `mcone bench`: in-hand regrasp plans (DESIGN §6), and
//! both planners over many seeds beside the paper's Table II.

use crate::args::{BenchArgs, PlanArgs, PlannerArgs};
use crate::output::{UNITS, Units, fmt3, grip_for, print_json};
use crate::{Invalid, Outcome};
use motioncone_core::Scenario;
use motioncone_core::planner::{PlanResult, PlannerConfig, Propagation, PushStats, plan};
use motioncone_core::units::twist_to_display;
use serde::Serialize;
use std::path::Path;
use std::time::{Duration, Instant};

fn load(path: &Path, grip: Option<f64>) -> Result<(Scenario, f64), Invalid> {
    let s = Scenario::load(path)?;
    let grip = grip_for(&s, grip)?;
    Ok((s, grip))
}

fn config(
    s: &Scenario,
    grip: f64,
    seed: u64,
    iterations: usize,
    baseline: bool,
    threshold: Option<f64>,
) -> PlannerConfig {
    PlannerConfig {
        seed,
        max_iterations: iterations,
        grip,
        cost_threshold: threshold.unwrap_or(f64::INFINITY),
        propagation: if baseline {
            Propagation::BASELINE
        } else {
            Propagation::MotionCone
        },
        ..PlannerConfig::for_scenario(s)
    }
}

/// Run one plan with a wall-clock budget; returns the result and its time.
fn timed(s: &Scenario, c: &PlannerConfig, budget: Duration) -> Result<(PlanResult, f64), Invalid> {
    let t0 = Instant::now();
    let mut stop = |i: usize| i.is_multiple_of(16) && t0.elapsed() > budget;
    let r = plan(s, c, &mut stop).map_err(|e| Invalid(format!("{}: {e}", s.source)))?;
    Ok((r, t0.elapsed().as_secs_f64() * 1e3))
}

#[derive(Serialize)]
struct PlanDoc {
    units: Units,
    scenario: String,
    planner: &'static str,
    seed: u64,
    found: bool,
    time_ms: f64,
    iterations: usize,
    nodes: usize,
    cost: f64,
    goal: [f64; 3],
    path: Vec<PathStep>,
    pushes: Vec<PushDoc>,
    propagation: PushStats,
    #[serde(skip_serializing_if = "Option::is_none")]
    tree: Option<TreeDoc>,
}

#[derive(Serialize)]
struct PathStep {
    pose: [f64; 3],
    pusher: Option<String>,
    twist: Option<[f64; 3]>,
}

#[derive(Serialize)]
struct PushDoc {
    pusher: String,
    from: [f64; 3],
    to: [f64; 3],
    /// The first edge's twist (mm/s, mm/s, deg/s, held for 1 s).
    twist: [f64; 3],
    /// Every edge's twist, in order.
    twists: Vec<[f64; 3]>,
}

#[derive(Serialize)]
struct TreeDoc {
    /// Poses in insertion order.
    nodes: Vec<[f64; 3]>,
    /// `[parent, child]` index pairs.
    edges: Vec<[usize; 2]>,
}

fn name(s: &Scenario, i: usize) -> String {
    s.pushers.get(i).map_or_else(|| "?".into(), |p| p.name.clone())
}

pub fn run(a: &PlanArgs) -> Result<Outcome, Invalid> {
    let p: &PlannerArgs = &a.planner;
    let (s, grip) = load(&p.scenario, p.grip)?;
    let c = config(&s, grip, a.seed, p.iterations, p.baseline, p.cost_threshold);
    let (r, ms) = timed(&s, &c, Duration::from_millis(p.budget_ms))?;
    let nodes = &r.tree.nodes;
    let path = r
        .steps
        .iter()
        .map(|st| PathStep {
            pose: st.pose.to_display(),
            pusher: st.push.map(|p| name(&s, p.pusher)),
            twist: st.push.map(|p| twist_to_display(p.twist)),
        })
        .collect();
    let pushes: Vec<PushDoc> = r
        .pushes()
        .iter()
        .map(|q| {
            let twists: Vec<[f64; 3]> = q.twists.iter().map(|t| twist_to_display(*t)).collect();
            PushDoc {
                pusher: name(&s, q.pusher),
                from: q.from.to_display(),
                to: q.to.to_display(),
                twist: twists.first().copied().unwrap_or([0.0; 3]),
                twists,
            }
        })
        .collect();
    let doc = PlanDoc {
        units: UNITS,
        scenario: s.source.clone(),
        planner: if p.baseline {
            "rejection-check"
        } else {
            "motion-cone"
        },
        seed: a.seed,
        found: r.found,
        time_ms: ms,
        iterations: r.iterations,
        nodes: nodes.len(),
        cost: r.cost(),
        goal: s.task.goal.to_display(),
        path,
        pushes,
        propagation: r.stats,
        tree: a.tree.then(|| TreeDoc {
            nodes: nodes.iter().map(|n| n.pose.to_display()).collect(),
            edges: nodes
                .iter()
                .enumerate()
                .filter_map(|(i, n)| n.parent.map(|p| [p, i]))
                .collect(),
        }),
    };
    let outcome = if r.found { Outcome::Done } else { Outcome::NotFound };
    if a.json {
        print_json(&doc)?;
        return Ok(outcome);
    }
    println!(
        "scenario  {}  ({} planner, seed {})",
        doc.scenario, doc.planner, doc.seed
    );
    println!(
        "goal      X {:.2} mm, Z {:.2} mm, θ {:.2}°",
        doc.goal[0], doc.goal[1], doc.goal[2]
    );
    if r.found {
        println!(
            "found a plan in {:.2} ms: {} iterations, {} nodes, cost {:.2}, {} push(es)",
            ms,
            doc.iterations,
            doc.nodes,
            doc.cost,
            doc.pushes.len()
        );
    } else {
        let end = nodes[r.end].pose.to_display();
        println!(
            "NO PLAN within the budget ({:.0} ms, {} iterations, {} nodes); closest node reached: [{}]",
            ms,
            doc.iterations,
            doc.nodes,
            fmt3(end)
        );
    }
    for (k, q) in doc.pushes.iter().enumerate() {
        println!(
            "  push {}: {:<7} from [{}] to [{}]  ({} step(s))",
            k + 1,
            q.pusher,
            fmt3(q.from),
            fmt3(q.to),
            q.twists.len()
        );
    }
    let st = r.stats;
    println!(
        "propagation: {} inside a cone, {} projected, {} repaired after the exact test, {} dropped",
        st.inside, st.projected, st.repaired, st.dropped
    );
    Ok(outcome)
}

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

pub fn bench(a: &BenchArgs) -> Result<Outcome, Invalid> {
    if a.seeds == 0 {
        return Err(Invalid("--seeds: need at least one seed".into()));
    }
    let mut rows = Vec::new();
    for path in &a.scenarios {
        let (s, grip) = load(path, None)?;
        for baseline in [false, true] {
            let label = if baseline {
                "rejection-check"
            } else {
                "motion-cone"
            };
            let (mut times, mut costs, mut pushes, mut found) = (Vec::new(), Vec::new(), Vec::new(), 0);
            for seed in 0..a.seeds {
                eprint!("\r{} {label}: seed {}/{}   ", s.source, seed + 1, a.seeds);
                let c = config(&s, grip, seed, usize::MAX, baseline, None);
                let (r, ms) = timed(&s, &c, Duration::from_millis(a.budget_ms))?;
                times.push(ms);
                if r.found {
                    found += 1;
                    costs.push(r.cost());
                    pushes.push(r.pushes().len() as f64);
                }
            }
            eprintln!();
            let paper = paper_times(path).map(|(m, b)| if baseline { b } else { m });
            rows.push(Summary {
                scenario: s.source.clone(),
                planner: label,
                runs: a.seeds as usize,
                success_rate: found as f64 / a.seeds as f64,
                time_ms: quartiles(times),
                cost: quartiles(costs),
                pushes: quartiles(pushes),
                paper_time_s: paper,
            });
        }
    }
    if a.json {
        print_json(
            &serde_json::json!({ "units": { "time": "ms", "paper_time": "s" }, "budget_ms": a.budget_ms, "rows": rows }),
        )?;
        return Ok(Outcome::Done);
    }
    println!(
        "{:<44} {:<16} {:>8} {:>22} {:>8} {:>7} {:>12}",
        "scenario", "planner", "success", "time ms: median [IQR]", "cost", "pushes", "paper (s)"
    );
    for r in &rows {
        println!(
            "{:<44} {:<16} {:>7.0}% {:>9.2} [{:.2}, {:.2}] {:>8.2} {:>7.0} {:>12}",
            r.scenario,
            r.planner,
            r.success_rate * 100.0,
            r.time_ms.median,
            r.time_ms.q1,
            r.time_ms.q3,
            r.cost.median,
            r.pushes.median,
            r.paper_time_s
                .map_or_else(|| "—".to_string(), |t| format!("{t:.2}"))
        );
    }
    println!("paper: MATLAB R2017a, Intel Core i7 2.8 GHz, median of 10 trials (its Table II)");
    Ok(Outcome::Done)
}
