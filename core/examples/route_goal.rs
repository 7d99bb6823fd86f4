//! A routing task's goal, feasible by construction: walk the finger through
//! waypoints on the object with a chain of pushes (`planner::route`), each
//! checked by the exact stick test and with the finger patch on the object
//! at ten or more points along it, and print the pushes and the `goal` line
//! for the scenario file (the pose where the chain ends).
//!
//! `cargo run --release -p motioncone-core --example route_goal --
//! SCENARIO.toml PUSHER:X,Z [PUSHER:X,Z ...]` — each waypoint is the pusher
//! of that leg and where the finger centre must end on the object (mm,
//! object coordinates). The scenario's own grip and start pose are used;
//! its `goal` is ignored (and compared against the result).
//!
//! The shipped routing scenarios were made with
//! `... -- assets/scenarios/u-channel-route.toml bottom:-33,-18 right:33,-18 top:33,15`
//! and `... -- assets/scenarios/z-bracket-route.toml right:0,-18 top:0,18 right:33,18`.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use motioncone_core::Scenario;
use motioncone_core::planner::route::{Waypoint, route};
use motioncone_core::spatial::Vec2;
use std::path::Path;
use std::process::ExitCode;

/// `PUSHER:X,Z` (mm) as a waypoint.
fn waypoint(arg: &str) -> Option<Waypoint> {
    let (pusher, xz) = arg.split_once(':')?;
    let (x, z) = xz.split_once(',')?;
    Some(Waypoint {
        pusher: pusher.to_string(),
        finger: Vec2::new(x.trim().parse().ok()?, z.trim().parse().ok()?) * 1e-3,
    })
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((file, rest)) = args.split_first() else {
        eprintln!("usage: route_goal SCENARIO.toml PUSHER:X,Z [PUSHER:X,Z ...]");
        return ExitCode::from(2);
    };
    let s = match Scenario::load(Path::new(file)) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::from(2);
        }
    };
    let Some(waypoints) = rest.iter().map(|a| waypoint(a)).collect::<Option<Vec<_>>>() else {
        eprintln!("a waypoint is PUSHER:X,Z (mm), e.g. bottom:-33,-18");
        return ExitCode::from(2);
    };
    let r = match route(&s, s.grasp.force, &waypoints) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{file}: {e}");
            return ExitCode::from(1);
        }
    };
    let mm = |p: [f64; 3]| format!("[{:.3}, {:.3}, {:.3}]", p[0], p[1], p[2]);
    for (i, p) in r.pushes.iter().enumerate() {
        let f = p.to.finger_on_object(s.grasp.at) * 1e3;
        println!(
            "push {}: {:<8} {} -> {}  finger [{:.2}, {:.2}] mm",
            i + 1,
            s.pushers[p.pusher].name,
            mm(p.from.to_display()),
            mm(p.to.to_display()),
            f.x,
            f.y
        );
    }
    let g = r.goal.to_display();
    println!("goal = [{:.2}, {:.2}, {:.2}]", g[0], g[1], g[2]);
    let old = s.task.goal.to_display();
    println!("(the file's goal: {})", mm(old));
    ExitCode::SUCCESS
}
