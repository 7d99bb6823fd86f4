//! End-to-end tests of what `mcone` says on a table (issue 26, "Tables"):
//! nothing grips the object there, the weight presses it onto the table,
//! so the cone figure (`plot cone`) and the diagnosis of a plan (`plan`,
//! `--diagnose`) speak of the table and its friction, never of a grip.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::{json, mcone, scratch};
use std::path::{Path, PathBuf};

const RECT: &str = "assets/scenarios/rect-validation.toml";

/// The validation prism lying on a table (`plane`: `plane = "horizontal"`,
/// or inclined with its angle), its file edited further by `edits`.
fn on_a_table(name: &str, plane: &str, edits: &[(&str, &str)]) -> PathBuf {
    let mut text = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(RECT)).unwrap();
    for (from, to) in [
        ("force = 45 ", "# force = 45"),
        ("fingers = 2", ""),
        ("plane = \"vertical\"", plane),
    ]
    .iter()
    .chain(edits)
    {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    scratch(name, &text)
}

/// The lines of text an SVG figure draws, in order, entities read back.
fn svg_lines(svg: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(svg).unwrap();
    text.split("<text")
        .skip(1)
        .map(|t| {
            let body = &t[t.find('>').unwrap() + 1..t.find("</text>").unwrap()];
            body.trim().replace("&apos;", "'").replace("&amp;", "&")
        })
        .collect()
}

/// `mcone plot cone FILE -o SVG --json`: its document and the figure's
/// lines of text.
fn plot_cone(file: &Path, args: &[&str]) -> (serde_json::Value, Vec<String>) {
    let svg = file.with_extension("svg");
    let mut all = vec![
        "plot",
        "cone",
        file.to_str().unwrap(),
        "-o",
        svg.to_str().unwrap(),
        "--json",
    ];
    all.extend(args);
    let doc = json(&all);
    (doc, svg_lines(&svg))
}

/// `mcone ARGS…`'s exit code and stdout.
fn run(args: &[&str]) -> (Option<i32>, String) {
    let out = mcone(args);
    (out.status.code(), String::from_utf8(out.stdout).unwrap())
}

#[test]
fn the_cone_figure_on_a_table_says_what_presses_not_a_grip() {
    let flat = on_a_table("flat.toml", "plane = \"horizontal\"", &[]);
    let slope = on_a_table("slope.toml", "plane = \"inclined\"\nangle = 20", &[]);
    let steep = on_a_table("steep.toml", "plane = \"inclined\"\nangle = 40", &[]);
    for (file, presses) in [(&flat, "1.11"), (&slope, "1.04"), (&steep, "0.849183")] {
        let (doc, lines) = plot_cone(file, &[]);
        let shows = doc["shows"].as_str().unwrap();
        assert!(!shows.contains("grip"), "{shows}");
        assert!(lines.iter().all(|l| !l.contains("grip")), "{lines:?}");
        assert_eq!(
            lines[0],
            format!(
                "rectangular prism (Delrin): motion cones cut at ω = 0 deg/s (the table presses with {presses} N, pose [0, 0, 0] mm, mm, deg)"
            )
        );
        // The legend's column says what presses and whether the table's
        // friction holds the object, in the words of `mcone cone`.
        let table = lines
            .iter()
            .skip_while(|l| !l.starts_with("The table presses with"))
            .take_while(|l| !l.starts_with("the table's friction"))
            .cloned()
            .collect::<Vec<_>>()
            .join(" ");
        let (code, cone) = run(&["cone", file.to_str().unwrap()]);
        assert_eq!(code, Some(0));
        let said = cone.lines().find_map(|l| l.strip_prefix("table     ")).unwrap();
        assert_eq!(table, format!("The table {said}."), "{lines:?}");
    }
    let (_, lines) = plot_cone(&slope, &[]);
    assert!(
        lines.join(" ").contains(
            "The table presses with 1.04 N, the weight's part across the 20° slope; its friction 0.5 holds the object there: yes (it needs at least 0.364)."
        ),
        "{lines:?}"
    );
    let (_, lines) = plot_cone(&flat, &[]);
    assert!(
        lines
            .join(" ")
            .contains("the object's weight; no weight acts in the plane of the push."),
        "{lines:?}"
    );
    // Too steep for its friction (tan 40° = 0.839): the figure's note and
    // the printed sentence name the table's friction and what it needs.
    let (doc, lines) = plot_cone(&steep, &[]);
    let note = "the table's friction 0.5 cannot hold the object on the slope (it needs at least 0.839): no push sticks";
    assert_eq!(doc["shows"], format!("cone slice: {note}"));
    let drawn = lines
        .iter()
        .position(|l| l.starts_with("the table's friction"))
        .unwrap();
    assert_eq!(lines[drawn..].join(" "), note, "the note, wrapped");
    let png = scratch("steep.png", "");
    let (code, said) = run(&[
        "plot",
        "cone",
        steep.to_str().unwrap(),
        "-o",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0));
    assert_eq!(
        said.trim_end(),
        format!("cone slice: {note}; written to {}", png.display())
    );
}

#[test]
fn the_cone_figure_of_a_grasp_keeps_the_grips_words() {
    let file = scratch("rect.toml", &std::fs::read_to_string(RECT).unwrap());
    let (doc, lines) = plot_cone(&file, &["--grip", "0.5"]);
    assert_eq!(
        doc["shows"],
        "cone slice: the grasp does not hold the object at 0.5 N (it needs 1.10853 N): no push sticks"
    );
    assert!(
        lines[0].ends_with("(grip 0.5 N, pose [0, 0, 0] mm, mm, deg)"),
        "{lines:?}"
    );
    assert!(lines.iter().all(|l| !l.contains("table")), "{lines:?}");
}

#[test]
fn no_plan_on_a_table_is_explained_by_the_tables_friction() {
    // One frictionless pusher on the left of a 20° slope: it presses along
    // +X only, so no sampled push of it sticks, and the task fails.
    let mut edits = vec![("friction = 0.8", "friction = 0")];
    let text = std::fs::read_to_string(RECT).unwrap();
    let (right, task) = (
        text.find("[[pusher]]\nname = \"right\"").unwrap(),
        text.find("[task]").unwrap(),
    );
    edits.push((&text[right..task], ""));
    let file = on_a_table("alone.toml", "plane = \"inclined\"\nangle = 20", &edits);
    let f = file.to_str().unwrap();
    let (code, said) = run(&["plan", f, "--iterations", "300"]);
    assert_eq!(code, Some(1), "{said}");
    let why: Vec<&str> = said
        .lines()
        .skip_while(|l| *l != "why:")
        .skip(1)
        .filter_map(|l| l.strip_prefix("  - "))
        .collect();
    assert_eq!(
        why[0],
        format!(
            "at the start, no push of left sticks with the table's friction 0.5; some would with a table friction from 0.364 to {}",
            why[0].rsplit(' ').next().unwrap()
        )
    );
    assert!(why.contains(&"at the start, no pusher can move the object in +X (object axes): no pusher's cone has a push that way"), "{why:?}");
    for line in &why {
        assert!(!line.contains("grip") && !line.contains("finger"), "{line}");
    }
    // The document's sentences are the summary's; its numbers stay forces
    // (the table's normal force, as `mcone check`'s grip_force).
    let out = mcone(&["plan", f, "--iterations", "300", "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = &doc["diagnosis"];
    let sentences: Vec<&str> = d["sentences"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_str().unwrap())
        .collect();
    assert_eq!(sentences, why);
    let check = json(&["check", f, "--twist=1,0,0", "--json"]);
    assert_eq!(d["grip"], check["grip_force"]);
    // The low end of the friction range is what holds the object at all:
    // μ times the least normal force over the table's.
    let (needs, grip) = (
        d["start"]["needs_grip"].as_f64().unwrap(),
        d["grip"].as_f64().unwrap(),
    );
    assert!((0.5 * needs / grip - 20f64.to_radians().tan()).abs() < 5e-4);
}

#[test]
fn a_point_pusher_on_a_table_sticks_at_one_table_friction() {
    let text = std::fs::read_to_string(RECT).unwrap();
    let task = text.find("[task]").unwrap();
    let tip = "[[pusher]]\nname = \"tip\"\nat = [-40, 0]\nnormal = [1, 0]\nfriction = 0.3\n\n[task]";
    let file = on_a_table(
        "tip.toml",
        "plane = \"inclined\"\nangle = 20",
        &[(&text[task..task + 6], tip)],
    );
    let (code, said) = run(&["plan", file.to_str().unwrap(), "--diagnose"]);
    assert_eq!(code, Some(0), "{said}");
    assert!(
        said.contains(
            "  - at the start, no push of tip sticks with the table's friction 0.5: a point pusher's push sticks at one table friction only (here from 0.364 to "
        ),
        "{said}"
    );
    let diagnosis = &said[said.find("diagnosis:").unwrap()..];
    assert!(!diagnosis.contains("grip"), "{diagnosis}");
}

#[test]
fn a_box_the_table_cannot_hold_is_refused_by_its_friction() {
    // tan 20° = 0.364: a 0.5 table friction holds, but not at −30 % (0.35).
    let file = on_a_table("boxed.toml", "plane = \"inclined\"\nangle = 20", &[]);
    let out = mcone(&[
        "plan",
        file.to_str().unwrap(),
        "--uncertainty",
        "friction=0.3,mass=0.1",
    ]);
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--uncertainty: the box (friction ±30 %, mass ±10 %) cannot hold the object on the slope at the start: at its weak corner the table's friction 0.350 is below the 0.364 the slope needs"),
        "{err}"
    );
    assert!(!err.contains("grip") && !err.contains("finger"), "{err}");
}

/// Riding along is worded for the support (DESIGN §3.8, §6.2): in a grasp
/// the object rides along in the fingers; on a table nothing grips it, so
/// the same outcome is staying put on the table while the pusher moves off.
/// The viewer says it in the core's words too (`outcome::ride_along_words`).
#[test]
fn on_a_table_riding_along_is_staying_put() {
    let flat = on_a_table("ride.toml", "plane = \"horizontal\"", &[]);
    let (code, text) = run(&["check", flat.to_str().unwrap(), "--twist=10,0,0"]);
    assert_eq!(code, Some(0), "{text}");
    assert!(text.contains("slips: stays put on the table"), "{text}");
    assert!(!text.contains("rides along"), "{text}");
    // The JSON keeps the mode's name.
    let doc = json(&["check", flat.to_str().unwrap(), "--twist=10,0,0", "--json"]);
    let modes: Vec<String> = doc["pushers"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|p| p["results"][0]["outcomes"].as_array().unwrap().clone())
        .map(|o| o["mode"].as_str().unwrap().to_string())
        .collect();
    assert!(modes.iter().any(|m| m == "ride-along"), "{modes:?}");
    // In the fingers it still rides along.
    let (_, grasp) = run(&["check", RECT, "--twist=10,0,0"]);
    assert!(grasp.contains("slips: rides along"), "{grasp}");
}
