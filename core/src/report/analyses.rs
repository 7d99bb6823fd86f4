//! What `mcone plan` adds beside a plan report when asked (DESIGN §4.9,
//! §6.4): the Monte-Carlo replay of the plan under the parameter box
//! (`monte_carlo`) and the diagnosis in the cones' terms (`diagnosis`), as
//! documents in display units. Here, beside [`PlanReport`](super::PlanReport),
//! so `mcone plan --json` and Python's `Scenario.plan` print them alike.

use crate::Scenario;
use crate::diagnosis::{Diagnosis, PoseDiagnosis};
use crate::planner::PlanResult;
use crate::robust::MonteCarlo;
use crate::units::{clean, twist_to_display};
use serde::Serialize;

/// `monte_carlo` of the plan document (DESIGN §6.4).
#[derive(Debug, Clone, Serialize)]
pub struct MonteCarloDoc {
    /// What was replayed: `"plan"`, or `"closest_node_path"` when no plan
    /// was found and the path runs to the node closest to the goal.
    pub over: &'static str,
    /// Parameter sets drawn (seeded by the plan's `seed`).
    pub samples: usize,
    /// Those under which some edge slips at some check point.
    pub slipping_samples: usize,
    /// The edge that slips most often, or `null`.
    pub worst_edge: Option<WorstEdge>,
}

/// The edge of the plan that slips in the most samples.
#[derive(Debug, Clone, Serialize)]
pub struct WorstEdge {
    /// Index into `path` of the pose the edge reaches (1 is the first edge).
    pub edge: usize,
    /// Its pusher.
    pub pusher: String,
    /// Samples in which it slips.
    pub slipping_samples: usize,
}

impl MonteCarloDoc {
    /// The document of `m`, a Monte-Carlo replay of `r` planned on `s`.
    pub fn new(s: &Scenario, r: &PlanResult, m: &MonteCarlo) -> Self {
        let worst_edge = m.worst_edge.map(|k| WorstEdge {
            edge: k,
            pusher: r
                .steps
                .get(k)
                .and_then(|step| step.push)
                .map_or_else(String::new, |p| s.pushers[p.pusher].name.clone()),
            slipping_samples: m.slips_per_edge.get(k).copied().unwrap_or(0),
        });
        Self {
            over: if r.found { "plan" } else { "closest_node_path" },
            samples: m.samples,
            slipping_samples: m.slipping_samples,
            worst_edge,
        }
    }
}

/// A pusher's ability, in the document.
#[derive(Debug, Clone, Serialize)]
struct PusherDoc {
    name: String,
    sticks_at_grip: bool,
    /// `[min, max]` in N (`max` null: unbounded), or null: at no grip; on
    /// a table the normal forces.
    grips: Option<[Option<f64>; 2]>,
}

/// The cones at one pose, in the document.
#[derive(Debug, Clone, Serialize)]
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
#[derive(Debug, Clone, Serialize)]
struct ClosestDoc {
    pose: [f64; 3],
    /// Pushers whose straight push from it to the goal sticks.
    one_push_by: Vec<String>,
}

/// The `diagnosis` object of `mcone plan --json`.
#[derive(Debug, Clone, Serialize)]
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
