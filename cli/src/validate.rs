//! `mcone validate`: the in-silico version of the paper's 2000-push
//! experiment — polyhedral (and refined) cone membership against the exact
//! stick test, as 2×2 tables.

use crate::Invalid;
use crate::args::ValidateArgs;
use crate::output::{Setup, fmt_force, on_table, print_json, pusher_index, table_refusal};
use motioncone_core::experiment::{PAPER_RANGES, Table, validate};
use motioncone_core::motion_cone::ConeError;
use motioncone_core::validation_report::ValidationReport;

pub fn run(a: &ValidateArgs) -> Result<crate::Outcome, Invalid> {
    if a.pushes == 0 || a.pushes > 10_000_000 {
        return Err(Invalid(format!(
            "--pushes: {} is out of range [1, 10000000]",
            a.pushes
        )));
    }
    if let Some(k) = a.refine.iter().find(|&&k| k == 0 || k > 4096) {
        return Err(Invalid(format!(
            "--refine: {k} rays per facet is out of range [1, 4096]"
        )));
    }
    let mut s = Setup::new(&a.common)?;
    let index = pusher_index(&s.scenario, a.pusher.as_deref())?;
    // The experiment starts from the requested pose.
    s.scenario.task.start = s.pose;
    let v = validate(&s.scenario, index, s.grip, a.pushes, a.seed, &a.refine).map_err(|e| {
        // Named as `mcone plan` names it: the flag when the grip came from
        // `--grip`, else the file's field.
        let at = if a.common.pose.is_some() {
            "the pose"
        } else {
            "the start"
        };
        let reason = match e {
            // On a table no grip can help: its friction is what falls short.
            ConeError::Slips { .. } if on_table(&s.scenario) => return table_refusal(&s.scenario, &s.pose, at),
            ConeError::Slips { min_grip } => format!(
                "the grasp does not hold the object at {at}: it needs at least {min_grip:.3} N of grip, not {:.3} N",
                s.grip
            ),
            other => other.to_string(),
        };
        if a.common.grip.is_some() {
            Invalid(format!("--grip: {reason}"))
        } else {
            Invalid(format!("{}: grasp.force: {reason}", s.scenario.source))
        }
    })?;
    let doc = ValidationReport::new(&s.scenario, index, &s.pose, s.grip, a.pushes, a.seed, &v);
    if a.common.json {
        print_json(&doc)?;
        return Ok(crate::Outcome::Done);
    }
    let pressed = if on_table(&s.scenario) {
        format!("on the table, pressed with {} N", fmt_force(doc.grip_force))
    } else {
        format!("at {} N grip", fmt_force(doc.grip_force))
    };
    out!(
        "{} pushes against pusher \"{}\" of {} {pressed}",
        doc.pushes,
        doc.pusher,
        doc.scenario,
    );
    out!(
        "displacements along the pusher's normal ∈ [{}, {}] mm, across it ∈ [{}, {}] mm, θ ∈ [{}, {}]°, seed {}",
        PAPER_RANGES[0][0],
        PAPER_RANGES[0][1],
        PAPER_RANGES[1][0],
        PAPER_RANGES[1][1],
        PAPER_RANGES[2][0],
        PAPER_RANGES[2][1],
        doc.seed
    );
    out!();
    print_table("polyhedral cone (paper)", &doc.table);
    for r in &doc.refined {
        print_table(&format!("refined cone, K = {}", r.k), &r.table);
    }
    Ok(crate::Outcome::Done)
}

fn print_table(title: &str, t: &Table) {
    out!("{title}");
    out!("  {:<18} {:>8} {:>8}", "", "sticks", "slips");
    out!(
        "  {:<18} {:>8} {:>8}",
        "inside the cone",
        t.inside_stick,
        t.inside_slip
    );
    out!(
        "  {:<18} {:>8} {:>8}",
        "outside the cone",
        t.outside_stick,
        t.outside_slip
    );
    let pct = 100.0 * t.disagreements() as f64 / t.total().max(1) as f64;
    out!(
        "  disagreements with the exact test: {} of {} ({pct:.2} %)",
        t.disagreements(),
        t.total()
    );
    out!();
}
