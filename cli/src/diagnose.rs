//! `mcone plan`'s diagnosis (DESIGN §4.9, §6.4): why the task may not be
//! planned, in the cones' terms — printed after `NO PLAN` (exit 1) and
//! whenever `--diagnose` asks, and in `--json` as the `diagnosis` object.
//! On a table the sentences speak of the table's friction (the core's
//! words), while the document keeps its fields: there `grip`, `needs_grip`
//! and `grips` are the table's normal forces, as in `mcone check` (§6.2).

use motioncone_core::diagnosis::{Diagnosis, PoseDiagnosis};
use motioncone_core::units::{clean, twist_to_display};
use serde::Serialize;

/// A pusher's ability, in the document.
#[derive(Serialize)]
struct PusherDoc {
    name: String,
    sticks_at_grip: bool,
    /// `[min, max]` in N (`max` null: unbounded), or null: at no grip; on
    /// a table the normal forces.
    grips: Option<[Option<f64>; 2]>,
}

/// The cones at one pose, in the document.
#[derive(Serialize)]
struct PoseDoc {
    pose: [f64; 3],
    holds: bool,
    /// The least grip that holds the object there (N); on a table the
    /// least normal force.
    needs_grip: f64,
    pushers: Vec<PusherDoc>,
    /// The wanted motion's directions no pusher's cone holds (`"−Z"`, …).
    missing: Vec<&'static str>,
    /// Some pusher's sticking push heads within 60° of the straight push.
    toward: bool,
}

/// The closest node reached, in the document.
#[derive(Serialize)]
struct ClosestDoc {
    pose: [f64; 3],
    /// Pushers whose straight push from it to the goal sticks.
    one_push_by: Vec<String>,
}

/// The `diagnosis` object of `mcone plan --json`.
#[derive(Serialize)]
pub struct DiagnosisDoc {
    /// The grip (N per finger), or on a table its normal force.
    grip: f64,
    /// The straight push from start to goal (mm/s, mm/s, deg/s for 1 s).
    wanted_twist: [f64; 3],
    start: PoseDoc,
    goal: PoseDoc,
    closest: Option<ClosestDoc>,
    /// What the summary prints, one sentence each.
    sentences: Vec<String>,
}

fn pose_doc(p: &PoseDiagnosis) -> PoseDoc {
    PoseDoc {
        pose: p.pose.to_display().map(clean),
        holds: p.holds,
        needs_grip: clean(p.needs),
        pushers: p
            .pushers
            .iter()
            .map(|a| PusherDoc {
                name: a.name.clone(),
                sticks_at_grip: a.sticks_at_grip,
                grips: a.grips.map(|(lo, hi)| [Some(clean(lo)), hi.map(clean)]),
            })
            .collect(),
        missing: p.missing.iter().map(|d| d.name()).collect(),
        toward: p.toward,
    }
}

impl DiagnosisDoc {
    /// The document of `d`.
    pub fn new(d: &Diagnosis) -> Self {
        Self {
            grip: d.grip,
            wanted_twist: twist_to_display(d.wanted).map(clean),
            start: pose_doc(&d.start),
            goal: pose_doc(&d.goal),
            closest: d.closest.as_ref().map(|(p, names)| ClosestDoc {
                pose: p.to_display().map(clean),
                one_push_by: names.clone(),
            }),
            sentences: d.sentences(),
        }
    }
}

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
