//! How many pushes of today's plans are not *certain* (DESIGN §3.8), and
//! what planning with `PlannerConfig::certain` costs.
//!
//! For each task scenario, plans seeds `0..n` with the default settings
//! and, for every push of each plan (consecutive edges with one pusher),
//! tests at each edge's start, end and 15 points between whether sticking
//! is its only consistent outcome (`outcome::is_certain`). A push counts as
//! uncertain when some point is not certain; the first other outcome seen is
//! tallied by mode. Then plans the same seeds with `certain = true`: how
//! many are found, whether they are the nominal plans, and the median
//! planning time of both, timed in the same
//! run (plans of one seed alternate between the two settings). Each task
//! runs as shipped and again without gravity (`g = 0`, where riding along
//! with the fingers competes with sticking, DESIGN §3.8).
//!
//! `cargo run --release -p motioncone-core --example certain_pushes --
//! [n] [scenario.toml ...]` (default: 25 seeds, every shipped task).
#![allow(clippy::unwrap_used, clippy::print_stdout)]

use motioncone_core::Scenario;
use motioncone_core::outcome::{Contact, Mode, outcomes};
use motioncone_core::planner::{PlanResult, PlannerConfig, plan};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

/// Points tested per edge beyond its start.
const GRID: u32 = 16;

/// `(pushes, uncertain pushes)` of a plan, and the first other outcome of
/// each uncertain one, by mode name.
fn uncertain(s: &Scenario, r: &PlanResult, grip: f64, modes: &mut BTreeMap<String, usize>) -> (usize, usize) {
    let pushes = r.pushes();
    let mut bad = 0;
    for push in &pushes {
        let p = &s.pushers[push.pusher];
        let contact = Contact::new(p, s.object.com);
        let mut pose = push.from;
        let mut first: Option<Mode> = None;
        for &v in &push.twists {
            for finger in pose.finger_path(v, GRID, s.grasp.at, s.object.com) {
                let g = s.grasp_with_finger_at(finger, grip);
                if let Some(o) = outcomes(&g, &contact, v).iter().find(|o| o.mode != Mode::Stick) {
                    first.get_or_insert(o.mode);
                }
            }
            pose = pose.integrate(v, 1.0, s.grasp.at, s.object.com);
        }
        if let Some(m) = first {
            bad += 1;
            *modes.entry(m.name(contact.is_point())).or_default() += 1;
        }
    }
    (pushes.len(), bad)
}

fn median(mut x: Vec<f64>) -> f64 {
    x.sort_by(f64::total_cmp);
    if x.is_empty() { f64::NAN } else { x[x.len() / 2] }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: u64 = args.get(1).map_or(25, |x| x.parse().unwrap());
    let files: Vec<String> = if args.len() > 2 {
        args[2..].to_vec()
    } else {
        [
            "square-offset-low-friction",
            "square-offset-high-friction",
            "rect-regrasp",
            "rect-validation",
            "t-shape-regrasp",
            "u-channel-route",
            "z-bracket-route",
        ]
        .map(|f| format!("assets/scenarios/{f}.toml"))
        .to_vec()
    };
    println!(
        "| task | plans found (nominal) | pushes | not certain | first other outcome | plans found (--certain) | same plan | median ms nominal | median ms --certain |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for (f, g0) in files.iter().flat_map(|f| [(f, false), (f, true)]) {
        let text = std::fs::read_to_string(f).unwrap();
        let text = if g0 {
            text.replace("g = 9.81", "g = 0")
        } else {
            text
        };
        let s = Scenario::from_toml(&text, f).unwrap();
        let (mut found, mut found_certain, mut pushes, mut bad, mut same) = (0, 0, 0, 0, 0);
        let mut modes = BTreeMap::new();
        let (mut t_nominal, mut t_certain) = (Vec::new(), Vec::new());
        for seed in 0..n {
            let c = PlannerConfig {
                seed,
                ..PlannerConfig::for_scenario(&s)
            };
            let t0 = Instant::now();
            let r = plan(&s, &c, &mut |_| false).unwrap();
            t_nominal.push(t0.elapsed().as_secs_f64() * 1e3);
            let nominal_steps = r.steps.clone();
            if r.found {
                found += 1;
                let (p, b) = uncertain(&s, &r, c.grip, &mut modes);
                pushes += p;
                bad += b;
            }
            let cc = PlannerConfig { certain: true, ..c };
            let t0 = Instant::now();
            let r = plan(&s, &cc, &mut |_| false).unwrap();
            t_certain.push(t0.elapsed().as_secs_f64() * 1e3);
            found_certain += usize::from(r.found);
            same += usize::from(r.steps == nominal_steps);
        }
        let modes: Vec<String> = modes.iter().map(|(m, k)| format!("{m} ×{k}")).collect();
        let name = Path::new(f).file_stem().unwrap().to_string_lossy();
        let name = if g0 {
            format!("{name}, g = 0")
        } else {
            name.to_string()
        };
        println!(
            "| {name} | {found}/{n} | {pushes} | {bad} | {} | {found_certain}/{n} | {same}/{n} | {:.2} | {:.2} |",
            if modes.is_empty() {
                "—".to_string()
            } else {
                modes.join(", ")
            },
            median(t_nominal),
            median(t_certain)
        );
    }
}
