//! `mcone plan`'s diagnosis (DESIGN §4.9, §6.4): why the task may not be
//! planned, in the cones' terms — printed after `NO PLAN` (exit 1) and
//! whenever `--diagnose` asks; in `--json` it is the core's `DiagnosisDoc`
//! (`report::DiagnosisDoc`, shared with Python's `Scenario.plan`). On a
//! table the sentences speak of the table's friction (the core's words),
//! while the document keeps its fields: there `grip`, `needs_grip` and
//! `grips` are the table's normal forces, as in `mcone check` (§6.2).

use motioncone_core::diagnosis::Diagnosis;

/// The summary's lines: after NO PLAN `why:` and a sentence per line;
/// after a plan (`--diagnose`) `diagnosis:`; or that the cones show nothing
/// in the way.
pub fn print(d: &Diagnosis, found: bool) {
    let sentences = d.sentences();
    let head = if found { "diagnosis:" } else { "why:" };
    if sentences.is_empty() {
        let budget = if found {
            ""
        } else {
            "; a larger --budget-ms or --iterations may find a plan"
        };
        out!("{head} the cones show nothing in the way at the start and the goal{budget}");
        return;
    }
    out!("{head}");
    for s in sentences {
        out!("  - {s}");
    }
}
