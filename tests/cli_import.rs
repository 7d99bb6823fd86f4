//! End-to-end tests of `mcone import` (DESIGN §6.10, issue 26): drawings as
//! Inkscape, FreeCAD, a web editor and CAD programs' DXF write them, in
//! `tests/fixtures/import/`, become scenarios `mcone` loads, checks and
//! plans; bad drawings are refused with the file and the reason; a file is
//! never overwritten without `--force`.
#![allow(clippy::unwrap_used, clippy::float_cmp, missing_docs)]

mod common;

use common::{mcone, refusal, scratch};
use std::path::PathBuf;

const DIR: &str = "tests/fixtures/import";

fn fixture(name: &str) -> String {
    format!("{DIR}/{name}")
}

/// A path in the scratch directory where no file is yet.
fn fresh(name: &str) -> PathBuf {
    let p = scratch(name, "");
    std::fs::remove_file(&p).unwrap();
    p
}

/// `mcone import ARGS…` succeeded: its stdout.
fn import(args: &[&str]) -> String {
    let mut all = vec!["import"];
    all.extend_from_slice(args);
    let out = mcone(&all);
    assert!(
        out.status.success(),
        "mcone {all:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// The scenario file a skeleton's text holds.
fn file(text: &str) -> toml::Value {
    toml::from_str(text).unwrap_or_else(|e| panic!("{e}\n{text}"))
}

/// The outline's bounding box size (mm).
fn size(scenario: &toml::Value) -> [f64; 2] {
    let poly = scenario["object"]["polygon"].as_array().unwrap();
    let xs = poly
        .iter()
        .map(|p| p[0].as_float().or(p[0].as_integer().map(|i| i as f64)).unwrap());
    let zs = poly
        .iter()
        .map(|p| p[1].as_float().or(p[1].as_integer().map(|i| i as f64)).unwrap());
    let span = |v: Vec<f64>| {
        v.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - v.iter().cloned().fold(f64::INFINITY, f64::min)
    };
    [span(xs.collect()), span(zs.collect())]
}

#[test]
fn an_inkscape_drawing_becomes_a_scenario_that_loads_checks_and_plans() {
    let out = fresh("l-bracket.toml");
    let said = import(&[&fixture("inkscape-l-bracket.svg"), "-o", out.to_str().unwrap()]);
    assert!(
        said.starts_with(&format!("wrote {}: \"inkscape-l-bracket\", ", out.display())),
        "{said}"
    );
    let text = std::fs::read_to_string(&out).unwrap();
    // The comment says where the outline came from and how it was read.
    assert!(
        text.contains("from inkscape-l-bracket.svg: <path id=\"bracket\"> (line 41)"),
        "{text}"
    );
    assert!(
        text.contains("Curves flattened to within 0.05 mm (--tolerance)"),
        "{text}"
    );
    assert!(
        text.contains("1 user unit = 1 mm (width=\"80mm\" height=\"60mm\" over viewBox=\"0 0 80 60\")"),
        "{text}"
    );
    let f = file(&text);
    // 60 × 40 mm; the hidden construction layer's 70 × 50 frame is not read.
    let s = size(&f);
    assert!((s[0] - 60.0).abs() < 1e-9 && (s[1] - 40.0).abs() < 1e-9, "{s:?}");
    // The fillet's arc is a run of short edges: more than the L's six corners.
    assert!(f["object"]["polygon"].as_array().unwrap().len() > 6);
    let names: Vec<&str> = f["pusher"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["left", "right", "bottom"]);
    // It loads everywhere: lint, check, plan (exit 0: a plan is found).
    let path = out.to_str().unwrap();
    let lint = mcone(&["lint", path]);
    assert!(lint.status.success(), "{}", String::from_utf8_lossy(&lint.stdout));
    let check = mcone(&["check", path, "--twist", "0,10,0"]);
    assert!(
        check.status.success(),
        "{}",
        String::from_utf8_lossy(&check.stderr)
    );
    let plan = mcone(&["plan", path]);
    assert_eq!(
        plan.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plan.stdout)
    );
    assert!(String::from_utf8_lossy(&plan.stdout).contains("found a plan"));
}

#[test]
fn freecad_s_flipped_group_and_beziers_at_two_tolerances_on_stdout() {
    let coarse = import(&[&fixture("freecad-plate.svg")]);
    let fine = import(&[&fixture("freecad-plate.svg"), "--tolerance", "0.005"]);
    assert!(
        fine.contains("Curves flattened to within 0.005 mm (--tolerance)"),
        "{fine}"
    );
    let (c, f) = (file(&coarse), file(&fine));
    for s in [size(&c), size(&f)] {
        assert!((s[0] - 70.0).abs() < 1e-9 && (s[1] - 30.0).abs() < 1e-3, "{s:?}");
    }
    let n = |v: &toml::Value| v["object"]["polygon"].as_array().unwrap().len();
    assert!(
        n(&f) > n(&c),
        "a finer tolerance, more vertices: {} vs {}",
        n(&f),
        n(&c)
    );
    // FreeCAD's scale(1,-1) turns the drawing's y up: the rounded corners
    // are at the top of the part, so its widest face is at the bottom.
    let bottom = &c["pusher"][2];
    assert_eq!(bottom["normal"].as_array().unwrap()[1].as_integer(), Some(1));
    assert_eq!(bottom["a"][1].as_integer(), Some(-15));
    // Saved and run: it plans.
    let path = scratch("plate.toml", &coarse);
    let plan = mcone(&["plan", path.to_str().unwrap()]);
    assert_eq!(
        plan.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plan.stdout)
    );
}

#[test]
fn pixels_are_96_per_inch_and_dxf_units_are_read() {
    let hex = import(&[&fixture("px-hexagon.svg")]);
    assert!(
        hex.contains("1 user unit = 1 px = 0.264583 mm (96 per inch)"),
        "{hex}"
    );
    let s = size(&file(&hex));
    assert!((s[0] - 50.8).abs() < 1e-3, "two inches across the corners: {s:?}");
    let plate = import(&[&fixture("plate-inches.dxf")]);
    assert!(
        plate.contains("1 drawing unit = 25.4 mm ($INSUNITS in)"),
        "{plate}"
    );
    let s = size(&file(&plate));
    assert!((s[0] - 76.2).abs() < 1e-9 && (s[1] - 38.1).abs() < 1e-9, "{s:?}");
    // Its goal is a slide one push makes: the plan is one push long.
    let path = scratch("plate-inches.toml", &plate);
    let plan = mcone(&["plan", path.to_str().unwrap(), "--json"]);
    assert_eq!(
        plan.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plan.stderr)
    );
    let doc: serde_json::Value = serde_json::from_slice(&plan.stdout).unwrap();
    assert_eq!(doc["found"], true);
    assert_eq!(doc["pushes"].as_array().unwrap().len(), 1, "{doc}");
}

#[test]
fn a_dxf_outline_of_separate_lines_and_arcs_is_chained_and_plans() {
    let out = fresh("slot.toml");
    import(&[
        &fixture("slot.dxf"),
        "-o",
        out.to_str().unwrap(),
        "--name",
        "slot 80 × 20",
    ]);
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.contains("ARC no. 4 + LINE no. 1 + ARC no. 3 + LINE no. 2"),
        "{text}"
    );
    let f = file(&text);
    assert_eq!(f["object"]["name"].as_str(), Some("slot 80 × 20"));
    let s = size(&f);
    assert!((s[0] - 80.0).abs() < 1e-9 && (s[1] - 20.0).abs() < 1e-9, "{s:?}");
    // No single push of the three slides it with the patch on (the ends'
    // pushers sit on one short facet of each arc, nearly points, and the
    // bottom one pushes 28 mm beside the finger): the goal is the start.
    assert!(text.contains("goal = [0, 0, 0]"), "{text}");
    let plan = mcone(&["plan", out.to_str().unwrap()]);
    assert_eq!(
        plan.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&plan.stdout)
    );
}

#[test]
fn bad_drawings_are_refused_with_the_file_and_the_reason() {
    let washer = refusal(&["import", &fixture("washer.svg")]);
    assert!(
        washer.starts_with(&format!(
            "mcone: {DIR}/washer.svg: 2 closed outlines, where one is needed: <circle id=\"outer\"> (line 4) (30 × 30 mm at [20, -20]), <circle id=\"hole\"> (line 5)"
        )),
        "{washer}"
    );
    assert!(
        washer.contains("1 of them lies inside another: a scenario's object has no holes"),
        "{washer}"
    );
    let open = refusal(&["import", &fixture("open-path.svg")]);
    assert_eq!(
        open.trim_end(),
        format!(
            "mcone: {DIR}/open-path.svg: no closed outline: 1 open path whose ends meet no other end within 0.05 mm (<path id=\"sides\"> (line 4)); close the outline (Z in SVG, a closed polyline in DXF) or join its ends"
        )
    );
    let html = refusal(&["import", &fixture("not-svg.svg")]);
    assert_eq!(
        html.trim_end(),
        format!("mcone: {DIR}/not-svg.svg: not an SVG file: its root element is <html>, not <svg>")
    );
    let missing = refusal(&["import", "nosuch.svg"]);
    assert!(
        missing.starts_with("mcone: nosuch.svg: cannot read: "),
        "{missing}"
    );
    let png = scratch("picture.svg", "");
    std::fs::write(&png, [0x89, b'P', b'N', b'G', 0, 1]).unwrap();
    let binary = refusal(&["import", png.to_str().unwrap()]);
    assert!(
        binary.contains("picture.svg: cannot read: not a text file (byte 0 is not UTF-8)"),
        "{binary}"
    );
    let junk = scratch("junk.dxf", "hello\n");
    let dxf = refusal(&["import", junk.to_str().unwrap()]);
    assert!(dxf.contains("junk.dxf: not a DXF file: "), "{dxf}");
    let tol = refusal(&["import", &fixture("slot.dxf"), "--tolerance", "0"]);
    assert_eq!(
        tol.trim_end(),
        "mcone: --tolerance: 0 mm is out of range [0.0001, 10]"
    );
}

#[test]
fn an_existing_file_is_never_overwritten_without_force() {
    let mine = scratch("mine.toml", "# my own scenario, with my comments\n");
    let args = ["import", &fixture("slot.dxf"), "-o", mine.to_str().unwrap()];
    let said = refusal(&args);
    assert_eq!(
        said.trim_end(),
        format!(
            "mcone: {}: already exists; pass --force to overwrite it, or choose another -o",
            mine.display()
        )
    );
    assert_eq!(
        std::fs::read_to_string(&mine).unwrap(),
        "# my own scenario, with my comments\n"
    );
    // Refused before the drawing is read: a bad drawing says nothing else.
    let said = refusal(&["import", &fixture("washer.svg"), "-o", mine.to_str().unwrap()]);
    assert!(said.contains("already exists"), "{said}");
    // With --force it is replaced by the skeleton.
    let mut forced = args.to_vec();
    forced.push("--force");
    let out = mcone(&forced);
    assert!(out.status.success());
    assert!(std::fs::read_to_string(&mine).unwrap().contains("[object]"));
    // --force means nothing without -o: stdout is never "overwritten".
    let usage = mcone(&["import", &fixture("slot.dxf"), "--force"]);
    assert_eq!(usage.status.code(), Some(2));
    assert!(usage.stdout.is_empty());
}
