//! A closed-loop run in the core's ideal world, printed as a run file (the
//! format `motioncone.mujoco` writes; `control::run_file`), for the viewer
//! to play: `cargo run -p motioncone-core --example ideal_run --
//! SCENARIO.toml [FRICTION,GRIP,MASS] [SEED] > run.json` (default: the weak
//! corner of ±30 %, 0.7,0.7,1.3, and seed 0; noise 0.05 mm / 0.05°). The
//! shipped `tests/fixtures/runs/ideal-square-low-weak-corner.json` is
//! `… --example ideal_run -- assets/scenarios/square-offset-low-friction.toml`.
#![allow(clippy::print_stdout, clippy::print_stderr)]

use motioncone_core::Scenario;
use motioncone_core::control::record_ideal;
use motioncone_core::control::run_file::RunFactors;
use std::path::Path;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some(file) = args.first() else {
        eprintln!("usage: ideal_run SCENARIO.toml [FRICTION,GRIP,MASS] [SEED]");
        return ExitCode::from(2);
    };
    let factors: Vec<f64> = args
        .get(1)
        .map_or("0.7,0.7,1.3", String::as_str)
        .split(',')
        .filter_map(|x| x.trim().parse().ok())
        .collect();
    let [friction, grip, mass] = factors[..] else {
        eprintln!("truth: give three factors, FRICTION,GRIP,MASS");
        return ExitCode::from(2);
    };
    let seed = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0);
    let run = Scenario::load(Path::new(file))
        .map_err(|e| e.to_string())
        .and_then(|s| {
            record_ideal(&s, file, RunFactors { friction, grip, mass }, 0.05, 0.05, seed)
                .map_err(|e| e.to_string())
        })
        .and_then(|run| serde_json::to_string(&run).map_err(|e| e.to_string()));
    match run {
        Ok(json) => {
            println!("{json}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("{e}");
            ExitCode::FAILURE
        }
    }
}
