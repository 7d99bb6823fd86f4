//! What the summaries say on a table (DESIGN §3.3, §6.2): nothing grips
//! the object there, the weight presses it onto the table, and what can
//! fall short is the table's friction, not a grip. `mcone cone`, `check`
//! and `validate` word it here, as the viewer's `verdict.rs` does.

use super::{describe_box, fmt_force, pct};
use crate::Invalid;
use motioncone_core::gravity::{PlaneCase, SupportKind};
use motioncone_core::robust::Uncertainty;
use motioncone_core::units::show_number;
use motioncone_core::{Grasp, Pose, Scenario};

/// The object lies on a table: the weight presses it onto the table and
/// nothing grips it (DESIGN §3.3), so the summaries speak of the table.
pub fn on_table(s: &Scenario) -> bool {
    s.gravity.support() == SupportKind::Table
}

/// What presses the object onto the table, for a sentence: `the object's
/// weight` flat, `the weight's part across the 20° slope` inclined.
fn what_presses(s: &Scenario) -> String {
    match s.gravity.plane {
        PlaneCase::Inclined(phi) => format!(
            "the weight's part across the {}° slope",
            show_number((phi.to_degrees() * 1e3).round() / 1e3)
        ),
        _ => "the object's weight".to_string(),
    }
}

/// The table's friction coefficient that just holds the object on its
/// slope. The support's limit surface scales with `μ N` (DESIGN §3.1) and
/// the hold level `bᵀH⁻¹b` with its inverse square, so this is the
/// friction times the hold need over the normal force (`tan φ` under the
/// COM).
fn friction_to_hold(s: &Scenario, g: &Grasp) -> f64 {
    s.grasp.friction * g.min_grip_to_hold() / g.grip
}

/// The summary's sentence about the table (`mcone cone`): with how much it
/// presses, and whether its friction holds the object on the slope.
pub fn table_sentence(s: &Scenario, g: &Grasp) -> String {
    let presses = format!("presses with {} N, {}", fmt_force(g.grip), what_presses(s));
    if s.gravity.in_plane() == 0.0 {
        return format!("{presses}; no weight acts in the plane of the push");
    }
    format!(
        "{presses}; its friction {} holds the object there: {} (it needs at least {:.3})",
        show_number(s.grasp.friction),
        if g.holds() { "yes" } else { "NO" },
        friction_to_hold(s, g)
    )
}

/// The refusal of a task on a table that cannot hold the object at `pose`
/// (`at`: "the start", "the pose"): not a grip, which a table does not
/// have, but its friction, named as the file's `grasp.friction`.
pub fn table_refusal(s: &Scenario, pose: &Pose, at: &str) -> Invalid {
    let grasp = s.grasp_at(pose, s.grasp.force);
    Invalid(format!(
        "{}: grasp.friction: at {at}, {}",
        s.source,
        table_slips(s, &grasp)
    ))
}

/// Why the table does not hold the object: its friction is below what the
/// slope needs (`mcone check`, `cone`, `validate`).
pub fn table_slips(s: &Scenario, g: &Grasp) -> String {
    format!(
        "the table's friction {} cannot hold the object on the slope (it needs at least {:.3})",
        show_number(s.grasp.friction),
        friction_to_hold(s, g)
    )
}

/// [`describe_box`] for scenario `s`: on a table without the grip, which
/// does not exist there (its half-width is refused, DESIGN §5.8).
pub fn describe_box_of(s: &Scenario, u: &Uncertainty) -> String {
    if on_table(s) {
        format!("friction ±{} %, mass ±{} %", pct(u.friction), pct(u.mass))
    } else {
        describe_box(u)
    }
}
