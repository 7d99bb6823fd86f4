//! Things a valid scenario may say that are likely mistakes (`mcone lint`,
//! DESIGN §6.7): legal by every check of §5, but a regrasp planned on them
//! fails or needs forces no robot meant to use.
//!
//! Each warning is read off the diagnosis at the task's start (§4.9), so
//! it says what the cones say, in the same words.

use crate::diagnosis::{PoseDiagnosis, diagnose};
use crate::gravity::SupportKind;
use crate::scenario::Scenario;
use crate::units::show_number;

/// A grip this many times the least that holds the object at the start is
/// "far above" it: sticking then barely depends on the grip (the cone tends
/// to the gravity-free one, DESIGN §3.7), and every sliding push must
/// overcome a finger friction this many times the object's need. Two orders
/// of magnitude: the paper's own prism is gripped at 41× its need (45 N
/// against 1.1 N, `rect-regrasp.toml`), and that is no mistake.
pub const GRIP_EXCESS: f64 = 100.0;

/// A likely mistake in a valid scenario: the field to look at and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// The field, as a TOML path (`pusher[2]`, `task.goal`, `grasp.force`).
    pub field: String,
    /// What is likely wrong, in words.
    pub reason: String,
}

/// The warnings of `s` at its own grip, file order of the fields.
pub fn lint(s: &Scenario) -> Vec<Warning> {
    let d = diagnose(s, s.grasp.force, None);
    let mut out = Vec::new();
    if d.start.holds {
        never_stick(s, &d.start, &d.goal, &mut out);
        goal_out_of_reach(s, &d.start, &mut out);
    }
    grip_excess(s, &d.start, &mut out);
    out
}

/// A pusher that slips at every grip at the start and at the goal, or a
/// point pusher none of whose pushes sticks at the file's grip there (each
/// of its pushes sticks at one grip only, DESIGN §3.5, so in practice it
/// slips). One that does so only at the start may serve later on a route,
/// as the U-channel's top pusher does.
fn never_stick(s: &Scenario, start: &PoseDiagnosis, goal: &PoseDiagnosis, out: &mut Vec<Warning>) {
    // On a table the support's friction plays the grip's part (the table
    // presses with the weight; DESIGN §4 "Why no plan").
    let table = s.gravity.support() == SupportKind::Table;
    let (grip, grips, here) = if table {
        (
            "table friction",
            "frictions",
            format!("the table's friction {}", show_number(s.grasp.friction)),
        )
    } else {
        ("grip", "grips", format!("{} N", show_number(s.grasp.force)))
    };
    for (i, (p, q)) in start.pushers.iter().zip(&goal.pushers).enumerate() {
        let name = &s.pushers[i].name;
        let reason = if p.grips.is_none() && q.grips.is_none() {
            format!(
                "{name} slips at every {grip} that holds the object, at the start and at the goal: no push \
                 of it sticks there, so a plan can hardly use it"
            )
        } else if p.point && !p.sticks_at_grip && !q.sticks_at_grip {
            format!(
                "{name} is a point pusher, whose every push sticks at one {grip} only, and none does at \
                 {here} at the start or the goal: in practice it slips; a line pusher (a and b) holds a \
                 range of {grips}"
            )
        } else {
            continue;
        };
        out.push(Warning {
            field: format!("pusher[{i}]"),
            reason,
        });
    }
}

/// A goal no sticking push at the start heads toward: the task then needs
/// a detour, or a pusher the file does not have.
fn goal_out_of_reach(s: &Scenario, start: &PoseDiagnosis, out: &mut Vec<Warning>) {
    if s.task.start == s.task.goal || !start.pushers.iter().any(|p| p.sticks_at_grip) {
        return;
    }
    let missing: Vec<&str> = start.missing.iter().map(|m| m.name()).collect();
    let reason = if !missing.is_empty() {
        format!(
            "at the start no pusher's cone moves the object in {} (object axes), which the straight push to the \
             goal needs; the file may lack a pusher that pushes that way",
            missing.join(" or ")
        )
    } else if !start.toward {
        "at the start no pusher's sticking push heads toward the goal (each turns more than 60° away from the \
         straight push); a plan must go round, if it can"
            .to_string()
    } else {
        return;
    };
    out.push(Warning {
        field: "task.goal".into(),
        reason,
    });
}

/// A grip far above what holding the object needs.
fn grip_excess(s: &Scenario, start: &PoseDiagnosis, out: &mut Vec<Warning>) {
    let g = &s.grasp;
    if s.gravity.support() != SupportKind::Fingers || start.needs <= 0.0 {
        return;
    }
    let ratio = g.force / start.needs;
    if ratio >= GRIP_EXCESS {
        let resist = f64::from(g.fingers) * g.friction * g.force;
        out.push(Warning {
            field: "grasp.force".into(),
            reason: format!(
                "{} N is {}× the {} N that holds the object at the start: every push that slides the object \
                 in the grasp must overcome about {} N of finger friction, while the cones are nearly the \
                 gravity-free ones from a few times the need up (was it meant in N per finger?)",
                show_number(g.force),
                show_number(ratio.round()),
                show_number(start.needs),
                show_number(resist)
            ),
        });
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::scenario::shipped;

    #[test]
    fn no_shipped_scenario_warns() {
        for name in [
            "rect-regrasp.toml",
            "rect-validation.toml",
            "square-offset-high-friction.toml",
            "square-offset-low-friction.toml",
            "t-shape-regrasp.toml",
            "u-channel-route.toml",
            "z-bracket-route.toml",
        ] {
            assert_eq!(lint(&shipped(name)), [], "{name}");
        }
    }
}
