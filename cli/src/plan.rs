//! `mcone plan`: in-hand regrasp plans (DESIGN §6), their replay from a
//! saved report and their waypoints for a robot (DESIGN §6.6).

use crate::args::{PlanArgs, PlannerArgs};
use crate::output::{
    LargestDoc, UncertaintyDoc, apply_uncertainty, describe_box, fmt3, grip_for, name_width, print_json,
};
use crate::replay;
use crate::{Invalid, Outcome};
use motioncone_core::diagnosis;
use motioncone_core::planner::{PlanError, PlanResult, PlannerConfig, Propagation, PushStats, plan};
use motioncone_core::report::{DiagnosisDoc, MonteCarloDoc, PlanReport, planner_name};
use motioncone_core::robust::{MonteCarlo, monte_carlo};
use motioncone_core::scenario::TaskOverride;
use motioncone_core::trajectory::{Timing, duration, rows_refusal, waypoints};
use motioncone_core::units::{round_to, show_number};
use motioncone_core::{RobustScenario, Scenario, Uncertainty};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;
use std::time::{Duration, Instant};

pub(crate) fn load(path: &Path, grip: Option<f64>) -> Result<(Scenario, f64), Invalid> {
    let s = Scenario::load(path)?;
    let grip = grip_for(&s, grip)?;
    Ok((s, grip))
}

pub(crate) fn config(
    s: &Scenario,
    grip: f64,
    seed: u64,
    iterations: usize,
    propagation: Propagation,
    threshold: Option<f64>,
) -> PlannerConfig {
    PlannerConfig {
        seed,
        max_iterations: iterations,
        grip,
        cost_threshold: threshold.unwrap_or(f64::INFINITY),
        propagation,
        ..PlannerConfig::for_scenario(s)
    }
}

/// The baseline (`--baseline`, with `--baseline-samples`) or the paper's
/// motion-cone propagation.
fn propagation(p: &PlannerArgs) -> Propagation {
    match (p.baseline, p.baseline_samples) {
        (false, _) => Propagation::MotionCone,
        (true, None) => Propagation::BASELINE,
        (true, Some(samples)) => Propagation::Rejection { samples },
    }
}

/// Run one plan with a wall-clock budget; returns the result and its time.
/// A refusal is [`refusal`]'s.
pub(crate) fn timed(
    s: &Scenario,
    c: &PlannerConfig,
    budget: Duration,
    grip_given: bool,
) -> Result<(PlanResult, f64), Invalid> {
    let t0 = Instant::now();
    let mut stop = |i: usize| i.is_multiple_of(16) && t0.elapsed() > budget;
    let r = plan(s, c, &mut stop).map_err(|e| refusal(s, &e, grip_given))?;
    Ok((r, t0.elapsed().as_secs_f64() * 1e3))
}

/// Why a plan could not start, naming where the grip came from: `--grip`
/// or the file's `grasp.force`; on a table, which has no grip, the table's
/// friction that cannot hold the object (`grasp.friction`), as `validate`
/// says it. `plan`, `bench` and `plot plan` refuse alike.
pub(crate) fn refusal(s: &Scenario, e: &PlanError, grip_given: bool) -> Invalid {
    if crate::output::on_table(s) && matches!(e, PlanError::Slips { .. }) {
        crate::output::table_refusal(s, &s.task.start, "the start")
    } else if grip_given {
        Invalid(format!("--grip: {e}"))
    } else {
        Invalid(format!("{}: grasp.force: {e}", s.source))
    }
}

/// Largest `--monte-carlo` sample count.
const MAX_MONTE_CARLO: usize = 10_000_000;

/// The plan document with what an uncertainty adds; identical to the plain
/// report when neither is set (both are left out).
#[derive(Serialize)]
struct PlanDoc<'a> {
    #[serde(flatten)]
    report: &'a PlanReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<UncertaintyDoc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    monte_carlo: Option<MonteCarloDoc>,
    #[serde(skip_serializing_if = "Option::is_none")]
    diagnosis: Option<DiagnosisDoc>,
}

/// Refuse a box that cannot hold the object where the plan starts, naming
/// where the box came from, and per field the largest half-width that holds.
fn check_box_holds(s: &Scenario, grip: f64, u: &Uncertainty, flag: bool) -> Result<(), Invalid> {
    let robust = RobustScenario::new(s, *u)?;
    let g = robust.grasp_at(&s.task.start, grip);
    if g.holds() {
        return Ok(());
    }
    let source = if flag {
        "--uncertainty".to_string()
    } else {
        format!("{}: uncertainty", s.source)
    };
    let largest = LargestDoc::new(s, &s.task.start, grip, u).describe(u);
    if crate::output::on_table(s) {
        // Nothing grips on a table (DESIGN §3.3): what falls short at the
        // weak corner is the table's friction, so say that, not a grip.
        // The weak corner's table friction, and what the slope needs: the
        // hold level scales as 1/μ², so μ √level (`min_grip_to_hold / grip`).
        let mu = s.grasp.friction * (1.0 - u.friction);
        let needs = mu * g.weak.min_grip_to_hold() / g.weak.grip;
        return Err(Invalid(format!(
            "{source}: the box ({}) cannot hold the object on the slope at the start: at its weak corner the table's friction {mu:.3} is below the {needs:.3} the slope needs; the largest half-widths that hold (the others as given): {largest}",
            crate::output::describe_box_of(s, u),
        )));
    }
    Err(Invalid(format!(
        "{source}: the box ({}) cannot hold the object at the start: its weak corner needs a nominal grip of {:.3} N, not {grip:.3} N; the largest half-widths that hold (the others as given): {largest}",
        describe_box(u),
        g.min_grip_to_hold()
    )))
}

/// `s` with the task `t` of `--start`/`--goal`; a refusal names the flag
/// (`--goal: the finger patch … is not wholly on the object at the goal`).
pub(crate) fn with_task(s: &Scenario, t: &TaskOverride) -> Result<Scenario, Invalid> {
    s.with_task(t).map_err(|e| {
        let flag = match e.field.as_str() {
            f if f.starts_with("task.start") => "--start",
            f if f.starts_with("task.goal") => "--goal",
            _ => return Invalid(e.to_string()),
        };
        Invalid(format!("{flag}: {}", e.reason))
    })
}

pub fn run(a: &PlanArgs) -> Result<Outcome, Invalid> {
    if let Some(path) = &a.replay {
        return replay::run(path, a);
    }
    let p: &PlannerArgs = &a.planner;
    let Some(scenario) = &p.scenario else {
        return Err(Invalid("give a scenario file, or --replay PLAN_JSON".into()));
    };
    let (s, grip) = load(scenario, p.grip)?;
    let task = (a.start.is_some() || a.goal.is_some()).then_some(TaskOverride {
        start: a.start,
        goal: a.goal,
    });
    let mut s = match &task {
        Some(t) => with_task(&s, t)?,
        None => s,
    };
    apply_uncertainty(&mut s, a.uncertainty.as_deref())?;
    // A grip that cannot hold even nominally is the planner's refusal
    // (naming --grip or grasp.force); only then is the box's weak corner asked.
    if let Some(u) = &s.uncertainty
        && s.grasp_at(&s.task.start, grip).holds()
    {
        check_box_holds(&s, grip, u, a.uncertainty.is_some())?;
    }
    if let Some(n) = a.monte_carlo
        && !(1..=MAX_MONTE_CARLO).contains(&n)
    {
        return Err(Invalid(format!(
            "--monte-carlo: {n} is out of range [1, {MAX_MONTE_CARLO}]"
        )));
    }
    if let Some(t) = p.cost_threshold
        && !(t.is_finite() && t >= 0.0)
    {
        return Err(Invalid(format!(
            "--cost-threshold: {} is not a cost; give a number ≥ 0 (0.1 per step with one pusher, 1 per switch)",
            show_number(t)
        )));
    }
    let mut c = config(&s, grip, a.seed, p.iterations, propagation(p), p.cost_threshold);
    if a.robust {
        let Some(u) = s.uncertainty else {
            return Err(Invalid(format!(
                "--robust: {} has no [uncertainty] table; give the box with --uncertainty friction=F,grip=G,mass=M",
                s.source
            )));
        };
        c.robust = Some(u);
    }
    c.certain = a.certain;
    let (r, ms) = timed(&s, &c, Duration::from_millis(p.budget_ms), p.grip.is_some())?;
    let mut doc = PlanReport::new(&s, &c, Some(p.budget_ms as f64), &r, ms, a.tree);
    doc.task = task;
    let written = write_trajectory(a, &s, &r)?;
    let u = s.uncertainty.unwrap_or_default();
    let mc = match a.monte_carlo {
        Some(n) => Some(monte_carlo(&s, &r, &c, &u, n, a.seed)?),
        None => None,
    };
    let outcome = if r.found { Outcome::Done } else { Outcome::NotFound };
    let diagnosis = (a.diagnose || !r.found).then(|| {
        let closest = (!r.found).then(|| r.tree.nodes[r.end].pose);
        diagnosis::diagnose(&s, grip, closest.as_ref())
    });
    if a.json {
        print_json(&PlanDoc {
            report: &doc,
            uncertainty: s.uncertainty.as_ref().map(UncertaintyDoc::from),
            monte_carlo: mc.as_ref().map(|m| MonteCarloDoc::new(&s, &r, m)),
            diagnosis: diagnosis.as_ref().map(DiagnosisDoc::new),
        })?;
        return Ok(outcome);
    }
    print_summary(&doc, &r);
    if let Some(d) = &diagnosis {
        crate::diagnose::print(d, r.found);
    }
    if let Some(m) = &mc {
        print_monte_carlo(&s, &r, &u, m);
    }
    if let Some(w) = written {
        out!("{w}");
    }
    Ok(outcome)
}

/// The summary's Monte-Carlo line.
fn print_monte_carlo(s: &Scenario, r: &PlanResult, u: &Uncertainty, m: &MonteCarlo) {
    let share = 100.0 * m.slipping_samples as f64 / m.samples.max(1) as f64;
    let worst = MonteCarloDoc::new(s, r, m).worst_edge.map_or_else(
        || "no edge slips".to_string(),
        |w| {
            format!(
                "worst edge {} ({}): slips in {} sample(s)",
                w.edge, w.pusher, w.slipping_samples
            )
        },
    );
    // Without a plan the path is the one to the closest node: say so, so the
    // line cannot be read as a robust plan's verdict.
    let over = if r.found {
        ""
    } else {
        " over the partial path to the closest node (no plan was found)"
    };
    out!(
        "monte carlo{over}: {} sample(s) in the box ({}), exact test at every check point: {} slip somewhere ({share:.2} %); {worst}",
        m.samples,
        describe_box(u),
        m.slipping_samples
    );
}

/// The timing of `--trajectory`'s rows: `--rate` (default 10 Hz) and
/// `--speed` (mm/s; default every edge lasting 1 s).
fn timing(a: &PlanArgs) -> Timing {
    Timing {
        rate_hz: a.rate.unwrap_or(10.0),
        speed: a.speed.map(|v| v * 1e-3),
    }
}

/// `--trajectory FILE`: the plan's timed waypoints as CSV (DESIGN §6.6), at
/// `--rate` and `--speed`. Returns what was written, for the summary.
pub(crate) fn write_trajectory(
    a: &PlanArgs,
    s: &Scenario,
    r: &PlanResult,
) -> Result<Option<String>, Invalid> {
    let Some(file) = &a.trajectory else {
        return Ok(None);
    };
    let timing = timing(a);
    if let Some(why) = rows_refusal(s, r, &timing) {
        return Err(Invalid(format!("--rate: {why}; lower --rate or raise --speed")));
    }
    let seconds = duration(s, r, &timing);
    let mut csv = String::from(
        "t_s,push,pusher,switch,gripper_x_mm,gripper_z_mm,gripper_theta_deg,object_x_mm,object_z_mm,object_theta_deg\n",
    );
    let rows = waypoints(s, r, &timing);
    for w in &rows {
        let o = w.object.to_display();
        // Writing to a String cannot fail.
        let _ = writeln!(
            csv,
            "{:.6},{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
            round_to(w.t, 6),
            w.push + 1,
            csv_field(&s.pushers[w.pusher].name),
            u8::from(w.switch),
            round_to(w.gripper.position.x * 1e3, 6),
            round_to(w.gripper.position.y * 1e3, 6),
            round_to(w.gripper.angle.to_degrees(), 6),
            round_to(o[0], 6),
            round_to(o[1], 6),
            round_to(o[2], 6)
        );
    }
    std::fs::write(file, csv)
        .map_err(|e| Invalid(format!("--trajectory: cannot write {}: {e}", file.display())))?;
    Ok(Some(format!(
        "{} waypoints at {} Hz over {} s written to {}",
        rows.len(),
        show_number(timing.rate_hz),
        show_number(round_to(seconds, 3)),
        file.display()
    )))
}

/// A CSV field: quoted when it holds a comma, a quote or a line break.
fn csv_field(x: &str) -> String {
    if x.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", x.replace('"', "\"\""))
    } else {
        x.to_string()
    }
}

/// The readable summary of a plan.
pub(crate) fn print_summary(doc: &PlanReport, r: &PlanResult) {
    let ms = doc.time_ms;
    out!(
        "scenario  {}  ({} planner, seed {}{})",
        doc.scenario,
        doc.planner,
        doc.seed,
        if doc.settings.certain {
            ", certain pushes only"
        } else {
            ""
        }
    );
    out!(
        "goal      X {:.2} mm, Z {:.2} mm, θ {:.2}°{}",
        doc.goal[0],
        doc.goal[1],
        doc.goal[2],
        if doc.task.is_some_and(|t| t.goal.is_some()) {
            "  (--goal, not the file's)"
        } else {
            ""
        }
    );
    if let Some(start) = doc.task.and_then(|t| t.start) {
        out!(
            "start     X {:.2} mm, Z {:.2} mm, θ {:.2}°  (--start, not the file's)",
            start[0],
            start[1],
            start[2]
        );
    }
    if r.found {
        out!(
            "found a plan in {:.2} ms: {} iterations, {} nodes, cost {:.2}, {} push(es)",
            ms,
            doc.iterations,
            doc.nodes,
            doc.cost,
            doc.pushes.len()
        );
    } else {
        let end = r.tree.nodes[r.end].pose.to_display();
        out!(
            "NO PLAN within the budget ({:.0} ms, {} iterations, {} nodes); closest node reached: [{}]",
            ms,
            doc.iterations,
            doc.nodes,
            fmt3(end)
        );
    }
    let w = name_width(doc.pushes.iter().map(|q| q.pusher.as_str()), 6);
    for (k, q) in doc.pushes.iter().enumerate() {
        out!(
            "  push {}: {:<w$} from [{}] to [{}]  ({} step(s))",
            k + 1,
            q.pusher,
            fmt3(q.from),
            fmt3(q.to),
            q.twists.len()
        );
    }
    let baseline = doc.planner != planner_name(Propagation::MotionCone);
    out!("{}", propagation_line(baseline, &r.stats));
}

/// The summary's count of propagations in the Plan tab's words (as wanted,
/// projected, sampled; `viewer/src/ui/plan_explain.rs`): `projected` counts
/// the motion-cone planner's pushes onto the exact cone, but the baseline's
/// kept random twists, which are *sampled*; only the motion cone repairs.
fn propagation_line(baseline: bool, st: &PushStats) -> String {
    if !baseline {
        format!(
            "propagation: {} as wanted (inside a cone), {} projected onto the exact cone, {} repaired after the exact test, {} dropped",
            st.inside, st.projected, st.repaired, st.dropped
        )
    } else {
        format!(
            "propagation: {} as wanted (stuck as it was), {} sampled (a random twist that stuck), {} dropped",
            st.inside, st.projected, st.dropped
        )
    }
}
