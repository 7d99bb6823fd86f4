//! `mcone check`: for each twist and pusher, the exact stick test, polyhedral
//! membership, the grip-force interval that would make it stick, and every
//! consistent outcome of the push (DESIGN §3.8).

mod csv;
mod twists;

use crate::Invalid;
use crate::args::CheckArgs;
use crate::output::{
    BoxDoc, Setup, describe_box_of, fmt_force, fmt3, name_width, on_table, print_json, table_slips,
};
use motioncone_core::gravity::SupportKind;
use motioncone_core::outcome::{Contact, Mode, outcomes, ride_along_words};
use motioncone_core::robust::RobustGrasp;
use motioncone_core::stick::{grip_interval, sticks};
use motioncone_core::units::show_number;
use motioncone_core::units::twist_from_display;
use motioncone_core::validation_report::{UNITS, Units};
use motioncone_core::{Grasp, MotionCone, RobustScenario, Twist};
use serde::Serialize;

#[derive(Serialize)]
struct CheckDoc {
    units: Units,
    scenario: String,
    pose: [f64; 3],
    grip_force: f64,
    holds: bool,
    min_grip_to_hold: f64,
    /// What a parameter box adds, when one is set (DESIGN §3.7).
    #[serde(flatten)]
    robust: BoxDoc,
    pushers: Vec<PusherResults>,
}

#[derive(Serialize)]
struct PusherResults {
    name: String,
    /// Not in the document: how to word a pivot.
    #[serde(skip)]
    point: bool,
    results: Vec<TwistResult>,
}

#[derive(Serialize)]
struct TwistResult {
    twist: [f64; 3],
    sticks: bool,
    /// `null` when the grasp slips and there is no polyhedral cone.
    in_polyhedral: Option<bool>,
    /// `[min, max]` in N, `max` null when unbounded; `null` when no grip works.
    grip_interval: Option<(f64, Option<f64>)>,
    /// Sticks for every member of the box (two exact tests, DESIGN §3.7);
    /// present whenever an uncertainty is set.
    #[serde(skip_serializing_if = "Option::is_none")]
    robust_sticks: Option<bool>,
    /// Nominal grips (N) for which the whole box sticks, as `grip_interval`;
    /// `null` when none; absent without an uncertainty.
    #[serde(skip_serializing_if = "Option::is_none")]
    robust_grip_interval: Option<Option<(f64, Option<f64>)>>,
    /// Every consistent outcome of the push (DESIGN §3.8), stick first.
    outcomes: Vec<OutcomeDoc>,
    /// Stick is the only outcome (DESIGN §3.8).
    certain: bool,
    /// Not in the document: the outcomes' modes, for the table.
    #[serde(skip)]
    modes: Vec<Mode>,
}

/// One outcome in display units.
#[derive(Serialize)]
struct OutcomeDoc {
    /// `stick`, `ride-along`, `slide +t`, `pivot a`, … (`Mode::name`).
    mode: String,
    /// The object's twist relative to the gripper at the given twist's
    /// speed (mm/s, mm/s, deg/s).
    twist: [f64; 3],
    /// The pusher's wrench on the object at the COM (N, N, N·mm).
    force: [f64; 3],
}

/// What the object does, in words: `sticks (certain)`, `sticks (or rides
/// along)`, `slips: slides toward +t or pivots about a`. On a table
/// (`table`) riding along is staying put on the table, in the core's words
/// that the viewer says too (`outcome::ride_along_words`): nothing grips
/// the object there.
fn verdict(modes: &[Mode], point: bool, table: bool) -> String {
    let mut words: Vec<String> = Vec::new();
    for m in modes.iter().filter(|m| **m != Mode::Stick) {
        let w = match m {
            Mode::Stick => continue,
            Mode::RideAlong if table => ride_along_words(SupportKind::Table).to_string(),
            Mode::RideAlong => "rides along".to_string(),
            Mode::Slide(s) => format!("slides toward {}", s.name()),
            Mode::Pivot { slide: None, .. } if point => "turns about the point".to_string(),
            Mode::Pivot { end, slide } => {
                let end = if *end == 0 { "a" } else { "b" };
                match slide {
                    None => format!("pivots about {end}"),
                    Some(s) => format!("pivots about {end}, sliding toward {}", s.name()),
                }
            }
        };
        if !words.contains(&w) {
            words.push(w);
        }
    }
    match (modes.contains(&Mode::Stick), words.is_empty()) {
        (true, true) => "sticks (certain)".into(),
        (true, false) => format!("sticks (or {})", words.join(" or ")),
        (false, true) => "slips: no consistent outcome found".into(),
        (false, false) => format!("slips: {}", words.join(" or ")),
    }
}

pub fn run(a: &CheckArgs) -> Result<crate::Outcome, Invalid> {
    let s = Setup::new(&a.common)?.with_uncertainty(a.uncertainty.as_deref())?;
    let twists = twists::read(a.twist, a.twists.as_deref())?;
    let grasp = s.scenario.grasp_at(&s.pose, s.grip);
    let robust = match s.scenario.uncertainty {
        Some(u) => Some(RobustScenario::new(&s.scenario, u)?),
        None => None,
    };
    let robust_grasp = robust.as_ref().map(|r| r.grasp_at(&s.pose, s.grip));
    let mut pushers = Vec::new();
    for (i, p) in s.scenario.pushers.iter().enumerate() {
        let low = robust.as_ref().map(|r| r.pusher_cone(i));
        let cone = MotionCone::for_grasp(&grasp, &p.friction_cone).ok();
        let contact = Contact::new(p, s.scenario.object.com);
        let results = twists
            .iter()
            .map(|t| {
                // Every verdict depends on the twist's direction only
                // (DESIGN §3.4): scale it to unit size before converting, so
                // 1e-300 or 1e300 mm/s neither underflow nor overflow.
                let size = t.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                let v: Twist = twist_from_display(t.map(|x| x / size));
                let found = outcomes(&grasp, &contact, v);
                let certain = found.len() == 1 && found[0].mode == Mode::Stick;
                TwistResult {
                    twist: *t,
                    sticks: sticks(&grasp, &p.friction_cone, v),
                    in_polyhedral: cone.as_ref().map(|c| c.contains(v)),
                    grip_interval: grip_interval(&grasp, &p.friction_cone, v).map(|i| (i.min, i.max)),
                    robust_sticks: robust_grasp.as_ref().zip(low).map(|(g, low)| g.sticks(low, v)),
                    robust_grip_interval: robust_grasp
                        .as_ref()
                        .zip(low)
                        .map(|(g, low)| g.grip_interval(low, v).map(|i| (i.min, i.max))),
                    outcomes: found
                        .iter()
                        .map(|o| OutcomeDoc {
                            mode: o.mode.name(contact.is_point()),
                            twist: o.twist.to_mm_deg().map(|x| x * size),
                            force: o.force.to_n_nmm(),
                        })
                        .collect(),
                    certain,
                    modes: found.iter().map(|o| o.mode).collect(),
                }
            })
            .collect();
        pushers.push(PusherResults {
            name: p.name.clone(),
            point: contact.is_point(),
            results,
        });
    }
    let doc = CheckDoc {
        units: UNITS,
        scenario: s.scenario.source.clone(),
        pose: s.pose.to_display(),
        grip_force: s.grip,
        holds: grasp.holds(),
        min_grip_to_hold: grasp.min_grip_to_hold(),
        robust: BoxDoc::new(&s, robust_grasp.as_ref()),
        pushers,
    };
    if a.common.json {
        print_json(&doc)?;
    } else if a.csv {
        csv::write(&doc, robust.is_some(), on_table(&s.scenario))?;
    } else {
        print_table(&doc, &s, &grasp, robust_grasp.as_ref());
    }
    Ok(crate::Outcome::Done)
}

/// A grip in N for the table's interval column: three decimals, and the
/// six significant digits of messages below 0.001 N, so that a small but
/// real bound never prints as `0.000`.
fn fmt_grip(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x) {
        format!("{x:.3}")
    } else {
        show_number(x)
    }
}

/// The interval column: `none`, `1.871 .. 51.767`, `3.695 .. ∞`, or
/// `only 2.400` where a point pusher pins the grip to one value.
fn fmt_interval(i: Option<(f64, Option<f64>)>) -> String {
    match i {
        None => "none".to_string(),
        // The core pins both ends to the same value (lo ≤ hi always).
        Some((lo, Some(hi))) if hi <= lo => format!("only {}", fmt_grip(lo)),
        Some((lo, hi)) => format!("{} .. {}", fmt_grip(lo), hi.map_or("∞".to_string(), fmt_grip)),
    }
}

/// The readable table: what holds the object (the fingers, or on a table
/// the weight, DESIGN §3.3), then one row per pusher and twist.
fn print_table(doc: &CheckDoc, s: &Setup, grasp: &Grasp, robust: Option<&RobustGrasp>) {
    let table = on_table(&s.scenario);
    out!("scenario  {}", doc.scenario);
    let pressed = if table {
        format!("on the table, pressed with {} N", fmt_force(doc.grip_force))
    } else {
        format!("grip {} N", fmt_force(doc.grip_force))
    };
    out!(
        "pose      X {:.2} mm, Z {:.2} mm, θ {:.2}°; {pressed}",
        doc.pose[0],
        doc.pose[1],
        doc.pose[2],
    );
    if !doc.holds {
        if table {
            out!(
                "          {}: no polyhedral cone",
                table_slips(&s.scenario, grasp)
            );
        } else {
            out!(
                "          the grasp alone does not hold the object (needs {:.3} N): no polyhedral cone",
                doc.min_grip_to_hold
            );
        }
    }
    if let (Some(u), Some(g)) = (&s.scenario.uncertainty, robust) {
        out!("box       {}", describe_box_of(&s.scenario, u));
        if !g.holds() {
            out!(
                "{}",
                doc.robust
                    .weak_corner_lines(u, g, table, "the robust cone", "          ")
            );
        }
    }
    out!();
    let w = name_width(doc.pushers.iter().map(|p| p.name.as_str()), 6);
    let robust_head = if robust.is_some() { "robust  " } else { "" };
    // On a table nothing grips: the weight presses, so there is no grip
    // interval to show (`--json` keeps the field, DESIGN §6.2).
    let grip_head = if table {
        String::new()
    } else {
        format!("{:<21} ", "grip that sticks [N]")
    };
    out!(
        "{:<w$} {:>29}  {robust_head}{:<11} {grip_head}exact test and outcome",
        "pusher",
        "twist [mm/s, mm/s, deg/s]",
        "polyhedral",
    );
    for p in &doc.pushers {
        for r in &p.results {
            let exact = verdict(&r.modes, p.point, table);
            let robust = match r.robust_sticks {
                Some(true) => "sticks  ",
                Some(false) => "slips   ",
                None => "",
            };
            let poly = match r.in_polyhedral {
                Some(true) => "inside",
                Some(false) => "outside",
                None => "no cone",
            };
            let interval = if table {
                String::new()
            } else {
                format!("{:<21} ", fmt_interval(r.grip_interval))
            };
            out!(
                "{:<w$} {}  {robust}{:<11} {interval}{}",
                p.name,
                fmt3(r.twist),
                poly,
                exact
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fmt_interval;

    #[test]
    fn grip_intervals_print_what_they_are() {
        assert_eq!(fmt_interval(None), "none");
        assert_eq!(fmt_interval(Some((3.6951, None))), "3.695 .. ∞");
        assert_eq!(fmt_interval(Some((0.0, Some(0.886824)))), "0.000 .. 0.887");
        assert_eq!(fmt_interval(Some((2.7771, Some(2.7771)))), "only 2.777");
        // A real but small bound keeps its digits instead of showing 0.000.
        assert_eq!(fmt_interval(Some((0.0, Some(0.00025)))), "0.000 .. 0.00025");
    }
}
