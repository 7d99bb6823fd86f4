//! The viewer's *Save as TOML* round trip (DESIGN §5.9): every shipped
//! scenario, loaded as the viewer loads it and saved as it saves it, is a
//! file `mcone` accepts, reads back to the same scenario file, and gives the
//! same cones and the same plan as the original.
#![allow(clippy::unwrap_used, missing_docs)]

use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::model::Settings;
use serde_json::Value;
use std::process::Command;

fn mcone_json(args: &[&str]) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_mcone"))
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "mcone {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn a_saved_scenario_gives_mcone_the_same_cones_and_plans() {
    let dir = std::env::temp_dir().join(format!("mcone-save-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in SCENARIOS {
        let original = dir.join(format!("original-{name}"));
        std::fs::write(&original, text).unwrap();
        let settings = Settings::from_toml(text, name).unwrap();
        let saved_text = settings.to_file().to_toml();
        let saved = dir.join(format!("saved-{name}"));
        std::fs::write(&saved, &saved_text).unwrap();

        let back = Settings::from_toml(&saved_text, name).unwrap();
        assert_eq!(
            back.file, settings.file,
            "{name}: load, save, load gives the same file"
        );

        let (a, b) = (original.to_str().unwrap(), saved.to_str().unwrap());
        let cone = |f: &str| mcone_json(&["cone", f, "--json"]);
        let (ca, cb) = (cone(a), cone(b));
        for key in ["pushers", "min_grip_to_hold", "holds", "grip_force"] {
            assert_eq!(ca[key], cb[key], "{name}: cone {key}");
        }
        // The planner stops at its first plan: the same seed and iteration
        // cap give the same plan whatever the clock does.
        let plan = |f: &str| mcone_json(&["plan", f, "--seed", "3", "--iterations", "3000", "--json"]);
        let (pa, pb) = (plan(a), plan(b));
        for key in ["found", "iterations", "path", "pushes", "scenario_file"] {
            assert_eq!(pa[key], pb[key], "{name}: plan {key}");
        }
    }
}
