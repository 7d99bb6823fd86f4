//! `mcone check`: for each twist and pusher, the exact stick test, polyhedral
//! membership and the grip-force interval that would make it stick.

use crate::Invalid;
use crate::args::{CheckArgs, triple};
use crate::output::{BoxDoc, Setup, describe_box, fmt3, name_width, print_json};
use motioncone_core::stick::{grip_interval, sticks};
use motioncone_core::units::twist_from_display;
use motioncone_core::validation_report::{UNITS, Units};
use motioncone_core::{MotionCone, RobustScenario, Twist};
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
}

fn read_twists(a: &CheckArgs) -> Result<Vec<[f64; 3]>, Invalid> {
    if let Some(t) = a.twist {
        return Ok(vec![t]);
    }
    let Some(path) = &a.twists else {
        return Err(Invalid("give --twist VX,VZ,W or --twists FILE".into()));
    };
    let text = std::fs::read_to_string(path)
        .map_err(|e| Invalid(format!("{}: cannot read the twist file: {e}", path.display())))?;
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let t = triple(line).map_err(|e| Invalid(format!("{}: line {}: {e}", path.display(), n + 1)))?;
        out.push(t);
    }
    if out.is_empty() {
        return Err(Invalid(format!("{}: no twists in the file", path.display())));
    }
    Ok(out)
}

pub fn run(a: &CheckArgs) -> Result<crate::Outcome, Invalid> {
    let s = Setup::new(&a.common)?.with_uncertainty(a.uncertainty.as_deref())?;
    let twists = read_twists(a)?;
    if let Some(t) = twists.iter().find(|t| t.iter().all(|x| *x == 0.0)) {
        return Err(Invalid(format!(
            "--twist: [{}] is the zero twist; it has no direction to test",
            fmt3(*t)
        )));
    }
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
        let results = twists
            .iter()
            .map(|t| {
                // Every verdict depends on the twist's direction only
                // (DESIGN §3.4): scale it to unit size before converting, so
                // 1e-300 or 1e300 mm/s neither underflow nor overflow.
                let size = t.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
                let v: Twist = twist_from_display(t.map(|x| x / size));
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
                }
            })
            .collect();
        pushers.push(PusherResults {
            name: p.name.clone(),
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
        return Ok(crate::Outcome::Done);
    }
    out!("scenario  {}", doc.scenario);
    out!(
        "pose      X {:.2} mm, Z {:.2} mm, θ {:.2}°; grip {:.2} N",
        doc.pose[0],
        doc.pose[1],
        doc.pose[2],
        doc.grip_force
    );
    if !doc.holds {
        out!(
            "          the grasp alone does not hold the object (needs {:.3} N): no polyhedral cone",
            doc.min_grip_to_hold
        );
    }
    if let (Some(u), Some(g)) = (&s.scenario.uncertainty, &robust_grasp) {
        out!("box       {}", describe_box(u));
        if !g.holds() {
            out!(
                "{}",
                doc.robust
                    .weak_corner_lines(u, g, "the robust cone", "          ")
            );
        }
    }
    out!();
    let w = name_width(doc.pushers.iter().map(|p| p.name.as_str()), 6);
    let robust_head = if robust.is_some() { "robust  " } else { "" };
    out!(
        "{:<w$} {:>29}  {:<7} {robust_head}{:<11} grip that sticks [N]",
        "pusher",
        "twist [mm/s, mm/s, deg/s]",
        "exact",
        "polyhedral"
    );
    for p in &doc.pushers {
        for r in &p.results {
            let exact = if r.sticks { "sticks" } else { "slips" };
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
            let interval = match r.grip_interval {
                None => "none".to_string(),
                Some((lo, hi)) => format!(
                    "{:.3} .. {}",
                    lo,
                    hi.map_or("∞".to_string(), |h| format!("{h:.3}"))
                ),
            };
            out!(
                "{:<w$} {}  {:<7} {robust}{:<11} {}",
                p.name,
                fmt3(r.twist),
                exact,
                poly,
                interval
            );
        }
    }
    Ok(crate::Outcome::Done)
}
