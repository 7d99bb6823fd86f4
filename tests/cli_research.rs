//! End-to-end tests of what `mcone` offers for research use (issue 18):
//! trajectories at a robot's rate and speed, `mcone lint` and `mcone plot`.
#![allow(clippy::unwrap_used, clippy::float_cmp, missing_docs)]

mod common;

use common::{json, mcone, refusal, scratch};

const T: &str = "assets/scenarios/t-shape-regrasp.toml";

/// The rows of a trajectory CSV, header dropped.
fn rows(csv: &std::path::Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(csv).unwrap();
    assert!(!text.contains("-0.000000"), "no negative zero: {text}");
    text.lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .enumerate()
                .map(|(i, f)| if i == 2 { 0.0 } else { f.parse().unwrap() })
                .collect()
        })
        .collect()
}

#[test]
fn a_trajectory_at_a_robots_rate_has_a_row_every_tick() {
    let csv = scratch("rate.csv", "");
    let out = mcone(&["plan", T, "--trajectory", csv.to_str().unwrap(), "--rate", "125"]);
    assert!(out.status.success());
    let said = String::from_utf8_lossy(&out.stdout);
    let r = rows(&csv);
    // Edges last 1 s: the T's two-edge plan at 125 Hz is 251 ticks, plus the
    // second push's first row at the switch.
    assert!(
        said.contains(&format!("{} waypoints at 125 Hz over 2 s written to", r.len())),
        "{said}"
    );
    assert_eq!(r.len(), 252);
    for w in r.windows(2) {
        let dt = w[1][0] - w[0][0];
        assert!(
            (dt - 0.008).abs() < 1e-6 || (dt == 0.0 && w[1][3] == 1.0),
            "{w:?}"
        );
    }
    assert_eq!(r.last().unwrap()[0], 2.0);
}

#[test]
fn at_a_speed_each_edge_lasts_its_length_over_it() {
    let (slow, fast) = (scratch("slow.csv", ""), scratch("fast.csv", ""));
    for (csv, speed) in [(&slow, "2"), (&fast, "8")] {
        let out = mcone(&[
            "plan",
            T,
            "--trajectory",
            csv.to_str().unwrap(),
            "--rate",
            "50",
            "--speed",
            speed,
        ]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    }
    let (s, f) = (rows(&slow), rows(&fast));
    let (ts, tf) = (s.last().unwrap()[0], f.last().unwrap()[0]);
    // Four times the speed, a quarter of the time, over the same path.
    assert!((ts / tf - 4.0).abs() < 1e-4, "{ts} s against {tf} s");
    for k in 4..10 {
        assert!((s.last().unwrap()[k] - f.last().unwrap()[k]).abs() < 1e-9);
    }
    // The path's length in the planner's metric: the T's two pushes cover
    // more than their 25 mm of X.
    assert!(ts * 2.0 > 25.0, "{ts} s at 2 mm/s");
}

#[test]
fn rates_and_speeds_out_of_range_are_refused() {
    let csv = scratch("never.csv", "");
    let csv = csv.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--rate", "0"],
            "invalid value '0' for '--rate <HZ>': 0 Hz is out of range (0, 10000]",
        ),
        (vec!["--rate", "-5"], "-5 Hz is out of range (0, 10000]"),
        (vec!["--speed", "0"], "0 mm/s is out of range [0.001, 10000]"),
        (vec!["--rate", "fast"], "\"fast\" is not a number"),
        (
            vec!["--rate", "10000", "--speed", "0.001"],
            "--rate: 10000 Hz over the plan's",
        ),
    ] {
        let mut all = vec!["plan", T, "--trajectory", csv];
        all.extend(args);
        let err = refusal(&all);
        assert!(err.contains(says), "{all:?}: {err}");
    }
    let err = refusal(&["plan", T, "--rate", "5"]);
    assert!(err.contains("--trajectory <FILE>"), "{err}");
}

/// The T with `from` replaced by `to`, as `name`.
fn edited_t(name: &str, from: &str, to: &str) -> std::path::PathBuf {
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/",
        "assets/scenarios/t-shape-regrasp.toml"
    ))
    .unwrap();
    assert!(base.contains(from), "{from}");
    scratch(name, &base.replacen(from, to, 1))
}

/// `mcone lint FILE` that exits 0: its stdout.
fn lint_ok(file: &str) -> String {
    let out = mcone(&["lint", file]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn lint_says_what_it_checked_and_the_shipped_files_have_no_warnings() {
    let said = lint_ok(T);
    for part in [
        "t-shape-regrasp.toml: valid",
        "object   T-shape (ABS): 8 vertices, 62 g, COM [0, 5.217] mm",
        "grasp    2 fingers at [27, 15] mm, 25 N each, friction 0.5, patch radius 4 mm",
        "gravity  9.81 m/s², held in the vertical plane",
        "pushers  3: left (line, friction 0.8), right (line, friction 0.8), bottom (line, friction 0.8)",
        "task     from [0, 0, 0] to [25, 17.5, 0] (mm, mm, deg), within [1, 1, 2]",
    ] {
        assert!(said.contains(part), "{part:?} in {said}");
    }
    let all: Vec<String> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path().display().to_string())
        .collect();
    let mut args = vec!["lint"];
    args.extend(all.iter().map(String::as_str));
    let out = mcone(&args);
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(!said.contains("warning:"), "{said}");
    assert!(
        said.contains(&format!(
            "{} files: {} valid, 0 refused, 0 warning(s)",
            all.len(),
            all.len()
        )),
        "{said}"
    );
}

#[test]
fn lint_warns_of_a_point_pusher_that_slips_and_a_goal_no_push_heads_toward() {
    let said = lint_ok("tests/fixtures/l-bracket-point-top.toml");
    assert!(
        said.contains("warning: pusher[0]: top is a point pusher, whose every push sticks at one grip only, and none does at 20 N"),
        "{said}"
    );
    assert!(
        said.contains("warning: task.goal: at the start no pusher's sticking push heads toward the goal"),
        "{said}"
    );
}

#[test]
fn lint_warns_of_a_pusher_that_slips_at_every_grip_that_holds() {
    let slick = edited_t(
        "slick.toml",
        "b = [12, -25]\nnormal = [0, 1]\nfriction = 0.8",
        "b = [12, -25]\nnormal = [0, 1]\nfriction = 0.001",
    );
    let said = lint_ok(slick.to_str().unwrap());
    assert!(
        said.contains("warning: pusher[2]: bottom slips at every grip that holds the object, at the start and at the goal"),
        "{said}"
    );
    assert_eq!(said.matches("warning:").count(), 1, "{said}");
}

#[test]
fn lint_warns_of_a_goal_that_needs_a_direction_no_cone_holds() {
    // Only the left pusher (it pushes +X), and a goal 3 mm to −X.
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/",
        "assets/scenarios/t-shape-regrasp.toml"
    ))
    .unwrap();
    let (i, j) = (
        base.find("[[pusher]]\nname = \"right\"").unwrap(),
        base.find("[task]").unwrap(),
    );
    let text = format!("{}{}", &base[..i], &base[j..]).replace("goal = [25, 17.5, 0]", "goal = [-3, 0, 0]");
    let file = scratch("left-only.toml", &text);
    let said = lint_ok(file.to_str().unwrap());
    assert!(
        said.contains(
            "warning: task.goal: at the start no pusher's cone moves the object in −X (object axes)"
        ),
        "{said}"
    );
}

#[test]
fn lint_warns_of_a_grip_far_above_the_need() {
    let strong = edited_t("strong.toml", "force = 25", "force = 2000");
    let said = lint_ok(strong.to_str().unwrap());
    assert!(
        said.contains(
            "warning: grasp.force: 2000 N is 291× the 6.86945 N that holds the object at the start"
        ),
        "{said}"
    );
}

#[test]
fn lint_goes_on_past_a_refused_file_and_exits_2() {
    let bad = edited_t("bad-c.toml", "c = 0.6", "c = 1e-308");
    let out = mcone(&["lint", bad.to_str().unwrap(), T, "--json"]);
    assert_eq!(out.status.code(), Some(2));
    let d: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let files = d["files"].as_array().unwrap();
    assert_eq!(files.len(), 2);
    assert!(
        files[0]["error"]
            .as_str()
            .unwrap()
            .ends_with("bad-c.toml: grasp.c: 1e-308 is out of range [0.1, 1]")
    );
    assert!(files[1]["error"].is_null() && files[1]["warnings"].as_array().unwrap().is_empty());
    let out = mcone(&["lint", bad.to_str().unwrap(), T]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("grasp.c: 1e-308 is out of range"));
    assert!(String::from_utf8_lossy(&out.stdout).contains("t-shape-regrasp.toml: valid"));
}

/// `mcone plot ARGS… --json` into `file`: its document.
fn plot(args: &[&str], file: &std::path::Path) -> serde_json::Value {
    let mut all = vec!["plot"];
    all.extend(args);
    all.extend(["-o", file.to_str().unwrap(), "--json"]);
    json(&all)
}

/// The pixel (x, y) of data point `(u, v)` in a figure `doc` describes.
fn pixel(doc: &serde_json::Value, u: f64, v: f64) -> (u32, u32) {
    let f = |k: &str, i: usize| doc[k][i].as_f64().unwrap();
    let (x0, y0, x1, y1) = (
        f("plot_area", 0),
        f("plot_area", 1),
        f("plot_area", 2),
        f("plot_area", 3),
    );
    let x = x0 + (u - f("x_range", 0)) / (f("x_range", 1) - f("x_range", 0)) * (x1 - x0);
    let y = y1 - (v - f("y_range", 0)) / (f("y_range", 1) - f("y_range", 0)) * (y1 - y0);
    (x.round() as u32, y.round() as u32)
}

#[test]
fn plot_cone_fills_where_mcone_check_says_each_pusher_sticks() {
    let png = scratch("cone.png", "");
    let doc = plot(&["cone", T], &png);
    let shows = doc["shows"].as_str().unwrap();
    assert!(shows.starts_with("cone slice: left sticks in "), "{shows}");
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!((img.width(), img.height()), (1100, 720));
    // Twists deep inside one cone or none (ω = 0), each checked by `mcone
    // check` first: the figure is coloured there by that pusher's hue, or
    // left white.
    let twists = scratch("deep.csv", "-8,0,0\n8,-0.3,0\n3,6,0\n0,-8,0\n8,6,0\n");
    let check = json(&["check", T, "--twists", twists.to_str().unwrap(), "--json"]);
    let sticks = |pusher: usize, k: usize| {
        check["pushers"][pusher]["results"][k]["sticks"]
            .as_bool()
            .unwrap()
    };
    // Whose hue a colour has: the pusher whose palette colour points the
    // same way off grey (cosine of the chroma vectors), since the fill is
    // that colour lightened (and blended where cones overlap, which these
    // twists avoid).
    let chroma = |c: [f32; 3]| {
        let m = (c[0] + c[1] + c[2]) / 3.0;
        c.map(|x| x - m)
    };
    let cosine = |a: [f32; 3], b: [f32; 3]| {
        let dot: f32 = (0..3).map(|j| a[j] * b[j]).sum();
        let n = |v: [f32; 3]| v.iter().map(|x| x * x).sum::<f32>().sqrt();
        dot / (n(a) * n(b)).max(1e-6)
    };
    let hues = ["left", "right", "bottom"].map(|n| chroma(motioncone_core::palette::pusher_color(n)));
    for (k, (vx, vz)) in [(-8.0, 0.0), (8.0, -0.3), (3.0, 6.0), (0.0, -8.0), (8.0, 6.0)]
        .into_iter()
        .enumerate()
    {
        let (x, y) = pixel(&doc, vx, vz);
        let c = img.get_pixel(x, y).0;
        let who: Vec<usize> = (0..3).filter(|&i| sticks(i, k)).collect();
        match who.as_slice() {
            // No hue: the white background, or a grey grid line.
            [] => assert!(
                c.iter().max().unwrap() - c.iter().min().unwrap() < 12,
                "({vx}, {vz}) sticks for none, drawn {c:?}"
            ),
            [i] => {
                let drawn = chroma(c.map(|x| f32::from(x) / 255.0));
                let near: Vec<f32> = hues.iter().map(|h| cosine(drawn, *h)).collect();
                assert!(
                    near[*i] > 0.9 && (0..3).all(|j| j == *i || near[*i] > near[j]),
                    "({vx}, {vz}) sticks for pusher {i}, drawn {c:?} (cosines {near:?})"
                );
            }
            _ => panic!("the test's twists stick for one pusher at most: {who:?}"),
        }
    }
    assert!(
        [0, 1, 2].iter().all(|&i| (0..5).any(|k| sticks(i, k))),
        "every pusher is tried"
    );
}

/// The cone slice as vectors: one path per piece of each exact cut and
/// a polyline per polyhedral loop, no per-sample dot or cell; the shares
/// it prints (the cuts' areas) agree with `mcone check` counted over a
/// fine grid of the rectangle shown.
#[test]
fn plot_cone_draws_the_cuts_as_paths_and_its_shares_are_their_areas() {
    let svg = scratch("cone.svg", "");
    let doc = plot(&["cone", T], &svg);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(text.matches("<circle").count(), 0, "no dots");
    // The background, the legend's three swatches and the plot area (the
    // fills' clip).
    assert_eq!(text.matches("<rect").count(), 5, "no cells");
    assert_eq!(text.matches("<polygon").count(), 0, "the fills are paths");
    assert!(text.matches("<path").count() >= 3, "a filled path per cut");
    // Each path is one closed curve of many points at sub-pixel precision
    // (plotters' own SVG rounds to whole pixels), not a cell.
    let paths: Vec<&str> = text
        .split("<path")
        .skip(1)
        .map(|p| {
            p.split(" d=\"")
                .nth(1)
                .unwrap_or("")
                .split('"')
                .next()
                .unwrap_or("")
        })
        .collect();
    assert!(
        paths.iter().all(|d| d.starts_with('M') && d.ends_with('Z')),
        "{paths:?}"
    );
    let longest = paths.iter().map(|d| d.matches('L').count() + 1).max().unwrap();
    assert!(
        paths.iter().any(|d| d
            .split([' ', ','])
            .any(|n| !n.ends_with(".00") && n.contains('.'))),
        "sub-pixel points"
    );
    assert!(longest >= 4, "{longest}");
    let shows = doc["shows"].as_str().unwrap();
    let share = |name: &str| -> f64 {
        let at = shows.find(&format!("{name} sticks in ")).unwrap() + name.len() + 11;
        shows[at..].split(' ').next().unwrap().parse().unwrap()
    };
    // A 57 × 50 grid of cell centres over the rectangle, judged by `check`.
    let f = |k: &str, i: usize| doc[k][i].as_f64().unwrap();
    let (nx, nz) = (57, 50);
    let mut csv = String::new();
    for j in 0..nz {
        for i in 0..nx {
            let vx = f("x_range", 0) + (i as f64 + 0.5) / nx as f64 * (f("x_range", 1) - f("x_range", 0));
            let vz = f("y_range", 0) + (j as f64 + 0.5) / nz as f64 * (f("y_range", 1) - f("y_range", 0));
            csv += &format!("{vx},{vz},0\n");
        }
    }
    let twists = scratch("grid.csv", &csv);
    let check = json(&["check", T, "--twists", twists.to_str().unwrap(), "--json"]);
    for (k, name) in ["left", "right", "bottom"].iter().enumerate() {
        let results = check["pushers"][k]["results"].as_array().unwrap();
        let counted = results.iter().filter(|r| r["sticks"].as_bool().unwrap()).count() as f64;
        let counted = 100.0 * counted / (nx * nz) as f64;
        assert!(
            (share(name) - counted).abs() < 1.0,
            "{name}: {} % vs {counted} %",
            share(name)
        );
    }
    // The README's figures: the T at ω = 0.
    assert!(
        shows.contains("left sticks in 3.2 %, right sticks in 22.4 %, bottom sticks in 5.0 %"),
        "{shows}"
    );
}

#[test]
fn plot_validation_counts_what_mcone_validate_counts_and_svg_works() {
    let rect = "assets/scenarios/rect-validation.toml";
    let svg = scratch("validation.svg", "");
    let doc = plot(&["validation", rect], &svg);
    let v = json(&["validate", rect, "--json"]);
    let t = &v["table"];
    let disagree = t["inside_slip"].as_u64().unwrap() + t["outside_stick"].as_u64().unwrap();
    assert_eq!(
        doc["shows"],
        format!(
            "validation scatter: 2000 pushes, {disagree} where the polyhedral cone and the exact test disagree"
        )
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.contains("</svg>"));
    for n in ["inside_stick", "outside_stick", "inside_slip", "outside_slip"] {
        assert!(text.contains(&format!("{} ", t[n])), "the legend counts {n}");
    }
    assert_eq!(
        text.matches("<circle").count(),
        2000 + 4,
        "every push, and the legend's four marks"
    );
}

#[test]
fn plot_plan_draws_the_plan_mcone_plans_and_a_saved_one() {
    let png = scratch("plan.png", "");
    let doc = plot(&["plan", T], &png);
    let planned = json(&["plan", T, "--json"]);
    let names: Vec<&str> = planned["pushes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["pusher"].as_str().unwrap())
        .collect();
    let shows = doc["shows"].as_str().unwrap();
    assert!(
        shows.starts_with(&format!("plan: {} push(es) ({})", names.len(), names.join(", "))),
        "{shows}"
    );
    // The path starts at the start pose's COM: the T's (0, 5.217) mm less
    // the grasp point (27, 15), in the first pusher's colour (orange: red
    // dominates).
    let img = image::open(&png).unwrap().to_rgb8();
    assert_eq!(names[0], "left");
    let (x, y) = pixel(&doc, -27.0, 5.217 - 15.0);
    let c = img.get_pixel(x + 3, y).0;
    assert!(
        c[0] > c[1] + 40 && c[0] > c[2] + 60,
        "the left push's path at the start, drawn {c:?}"
    );
    let saved = scratch("t-plan.json", &planned.to_string());
    let again = plot(
        &["plan", "--plan", saved.to_str().unwrap()],
        &scratch("again.png", ""),
    );
    assert_eq!(again["shows"], doc["shows"]);
    assert_eq!(again["x_range"], doc["x_range"]);
}

#[test]
fn plot_refuses_what_it_cannot_draw() {
    let file = scratch("x.png", "");
    let f = file.to_str().unwrap();
    for (args, says) in [
        (
            vec!["plot", "cone", T, "-o", "figure.jpg"],
            "--out: figure.jpg: give a .png or an .svg file",
        ),
        (
            vec!["plot", "cone", T, "-o", f, "--range", "0"],
            "--range: 0 mm/s is out of range (0, 1000000]",
        ),
        (
            vec!["plot", "cone", T, "-o", f, "--omega", "nan"],
            "--omega: must be a finite number, got NaN",
        ),
        (
            vec!["plot", "validation", T, "-o", f, "--pusher", "top"],
            "--pusher: no pusher \"top\"",
        ),
        (
            vec!["plot", "plan", "-o", f, "--plan", "absent.json"],
            "absent.json: cannot read: ",
        ),
        (
            vec!["plot", "cone", T, "-o", "/no/such/dir/c.png"],
            "--out: cannot write /no/such/dir/c.png",
        ),
    ] {
        let err = refusal(&args);
        assert!(err.contains(says), "{args:?}: {err}");
    }
}
