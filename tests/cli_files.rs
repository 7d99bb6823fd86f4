//! End-to-end tests of the files and outputs people bring to `mcone` (issue
//! 26): twist files as NumPy and spreadsheets write them, `check --csv`,
//! the centre of mass of a notched part, the words on a table, and a grasp
//! tilted 90°.
#![allow(clippy::unwrap_used, clippy::float_cmp, missing_docs)]

mod common;

use common::{json, mcone, refusal, scratch};
use serde_json::Value;

const RECT: &str = "assets/scenarios/rect-validation.toml";
const L: &str = "tests/fixtures/l-bracket-point-top.toml";

/// The rectangle with `from` replaced by `to` (each pair in turn), as `name`.
fn edited(name: &str, edits: &[(&str, &str)]) -> std::path::PathBuf {
    let mut text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/rect-validation.toml"
    ))
    .unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    scratch(name, &text)
}

/// `mcone ARGS…` that succeeds: its stdout.
fn says(args: &[&str]) -> String {
    let out = mcone(args);
    assert!(
        out.status.success(),
        "mcone {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Every pusher's results of `check --json` for a twist file.
fn results(file: &std::path::Path) -> Vec<Value> {
    let d = json(&["check", RECT, "--twists", file.to_str().unwrap(), "--json"]);
    d["pushers"].as_array().unwrap().clone()
}

#[test]
fn twist_files_as_numpy_and_spreadsheets_write_them_read_alike() {
    let plain = scratch("plain.csv", "10,0,0\n0,5,0\n-1,-1,3\n");
    let want = results(&plain);
    for (name, text) in [
        // np.savetxt(f, a): spaces, %.18e, no header.
        (
            "savetxt.txt",
            "1.000000000000000000e+01 0.000000000000000000e+00 0.000000000000000000e+00\n\
             0.000000000000000000e+00 5.000000000000000000e+00 0.000000000000000000e+00\n\
             -1.000000000000000000e+00 -1.000000000000000000e+00 3.000000000000000000e+00\n",
        ),
        // np.savetxt(f, a, header="vx vz w"): the header after '# '.
        ("savetxt-header.txt", "# vx vz w\n10 0 0\n0 5 0\n-1 -1 3\n"),
        // np.savetxt(f, a, delimiter=",", header="vx,vz,w").
        (
            "savetxt-comma.csv",
            "# vx,vz,w\n10.0,0.0,0.0\n0.0,5.0,0.0\n-1.0,-1.0,3.0\n",
        ),
        // A spreadsheet's CSV: a byte-order mark, a plain header, CRLF.
        (
            "sheet.csv",
            "\u{feff}vx,vz,omega\r\n10, 0, 0\r\n0, 5, 0\r\n-1, -1, 3\r\n",
        ),
        // Tabs, comments and blank lines.
        (
            "tabs.tsv",
            "vx\tvz\tw\n# lifting next\n10\t0\t0\n\n0\t5\t0  # up\n-1\t-1\t3\n",
        ),
    ] {
        let file = scratch(name, text);
        assert_eq!(results(&file), want, "{name}");
    }
}

#[test]
fn bad_twist_files_name_the_line_or_say_they_cannot_be_read() {
    for (text, line, reason) in [
        (
            "vx vz w\n10 0\n",
            2,
            "expected three numbers vx, vz, w separated by commas or spaces, got \"10 0\"",
        ),
        (
            "10 0 0\nvx vz w\n",
            2,
            "a line of names (\"vx vz w\") can only be the header, before the first twist",
        ),
        ("# h\n10,zero,0\n", 2, "\"zero\" is not a number"),
        ("10 0 inf\n", 1, "\"inf\" is not finite"),
        (
            "1 0 0\n0 0 0\n",
            2,
            "[0, 0, 0] is the zero twist; it has no direction to test",
        ),
    ] {
        let file = scratch("bad-twists.txt", text);
        let path = file.to_str().unwrap();
        let err = refusal(&["check", RECT, "--twists", path]);
        assert_eq!(
            err.trim_end(),
            format!("mcone: {path}: line {line}: {reason}"),
            "{text:?}"
        );
    }
    let file = scratch("header-only.txt", "vx,vz,w\n# nothing yet\n");
    let path = file.to_str().unwrap();
    let err = refusal(&["check", RECT, "--twists", path]);
    assert_eq!(err.trim_end(), format!("mcone: {path}: no twists in the file"));
    // Bytes that are not text: the core's wording for a file that cannot
    // be read (DESIGN §5.7), not Rust's "stream did not contain valid UTF-8".
    let bin = scratch("twists.npy", "");
    std::fs::write(&bin, b"\x93NUMPY\x01\x00v\x00").unwrap();
    let path = bin.to_str().unwrap();
    let err = refusal(&["check", RECT, "--twists", path]);
    assert_eq!(
        err.trim_end(),
        format!(
            "mcone: {path}: cannot read: not a text file (byte 0 is not UTF-8); a twist file is text, one vx, vz, w per line"
        )
    );
    let err = refusal(&["check", RECT, "--twists", "no/such/twists.txt"]);
    assert_eq!(
        err.trim_end(),
        "mcone: no/such/twists.txt: cannot read: No such file or directory (os error 2)"
    );
}

/// The cells of a CSV line (no quoted commas but in the last column).
fn cells(line: &str) -> Vec<String> {
    let (head, last) = match line.find('"') {
        Some(q) => (&line[..q], Some(line[q..].trim_matches('"').to_string())),
        None => (line, None),
    };
    let mut c: Vec<String> = head.split(',').map(str::to_string).collect();
    if let Some(last) = last {
        c.pop();
        c.push(last);
    }
    c
}

/// `Value` as the CSV writes it: `""` for null, `inf` for an unbounded
/// grip, 0/1 for booleans.
fn as_cell(v: &Value) -> String {
    match v {
        Value::Null => String::new(),
        Value::Bool(b) => u8::from(*b).to_string(),
        Value::Number(n) => n.as_f64().unwrap().to_string(),
        other => panic!("{other}"),
    }
}

#[test]
fn check_csv_has_a_row_per_pusher_and_twist_that_says_what_the_json_says() {
    let file = scratch(
        "csv-twists.txt",
        "# vx vz w\n10 0 0\n0 5 0\n-1 -1 3\n3 -4 1e-300\n",
    );
    let path = file.to_str().unwrap();
    for extra in [&[][..], &["--uncertainty", "friction=0.1,grip=0.1"][..]] {
        let mut args = vec!["check", RECT, "--twists", path];
        args.extend_from_slice(extra);
        let csv = says(&[args.as_slice(), &["--csv"]].concat());
        let doc = json(&[args.as_slice(), &["--json"]].concat());
        let robust = !extra.is_empty();
        let mut lines = csv.lines();
        let head = lines.next().unwrap();
        let mut want_head =
            "pusher,vx_mm_s,vz_mm_s,w_deg_s,sticks,in_polyhedral,grip_min_n,grip_max_n".to_string();
        if robust {
            want_head += ",robust_sticks,robust_grip_min_n,robust_grip_max_n";
        }
        want_head += ",certain,outcomes";
        assert_eq!(head, want_head);
        let rows: Vec<Vec<String>> = lines.map(cells).collect();
        let pushers = doc["pushers"].as_array().unwrap();
        assert_eq!(rows.len(), 3 * 4, "three pushers, four twists");
        let mut k = 0;
        for p in pushers {
            for r in p["results"].as_array().unwrap() {
                let row = &rows[k];
                k += 1;
                assert_eq!(row.len(), head.split(',').count(), "{row:?}");
                assert_eq!(row[0], p["name"].as_str().unwrap());
                for i in 0..3 {
                    assert_eq!(
                        row[1 + i].parse::<f64>().unwrap(),
                        r["twist"][i].as_f64().unwrap()
                    );
                }
                assert_eq!(row[4], as_cell(&r["sticks"]));
                assert_eq!(row[5], as_cell(&r["in_polyhedral"]));
                let interval = |i: &Value| match i {
                    Value::Null => [String::new(), String::new()],
                    i if i[1].is_null() => [as_cell(&i[0]), "inf".to_string()],
                    i => [as_cell(&i[0]), as_cell(&i[1])],
                };
                let grips: Vec<f64> = row[6..8].iter().filter_map(|c| c.parse().ok()).collect();
                let want: Vec<f64> = interval(&r["grip_interval"])
                    .iter()
                    .filter_map(|c| c.parse().ok())
                    .collect();
                assert_eq!(grips, want, "exact values, {row:?}");
                let mut at = 8;
                if robust {
                    assert_eq!(row[8], as_cell(&r["robust_sticks"]));
                    let grips: Vec<f64> = row[9..11].iter().filter_map(|c| c.parse().ok()).collect();
                    let want: Vec<f64> = interval(&r["robust_grip_interval"])
                        .iter()
                        .filter_map(|c| c.parse().ok())
                        .collect();
                    assert_eq!(grips, want);
                    at = 11;
                }
                assert_eq!(row[at], as_cell(&r["certain"]));
                let modes: Vec<&str> = r["outcomes"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|o| o["mode"].as_str().unwrap())
                    .collect();
                assert_eq!(row[at + 1], modes.join("; "));
            }
        }
    }
    // A tiny rate keeps its digits and prints compactly.
    let csv = says(&["check", RECT, "--twists", path, "--csv"]);
    assert!(csv.contains(",3,-4,1e-300,"), "{csv}");
    assert!(!csv.contains("-0,") && !csv.contains("NaN"), "{csv}");
    // CSV or JSON, not both on one stdout.
    let err = refusal(&["check", RECT, "--twists", path, "--csv", "--json"]);
    assert!(err.contains("'--csv' cannot be used with '--json'"), "{err}");
}

/// Equal documents, numbers within 1e-9 (relative): a centre of mass
/// written in decimal is the computed centroid to the last few bits.
fn close(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Number(x), Value::Number(y)) => {
            let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
            (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1.0)
        }
        (Value::Array(x), Value::Array(y)) => x.len() == y.len() && x.iter().zip(y).all(|(x, y)| close(x, y)),
        (Value::Object(x), Value::Object(y)) => {
            x.len() == y.len() && x.iter().all(|(k, v)| y.get(k).is_some_and(|w| close(v, w)))
        }
        _ => a == b,
    }
}

/// The L bracket with `com` given.
fn l_with_com(name: &str, com: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/l-bracket-point-top.toml"
    ))
    .unwrap();
    scratch(
        name,
        &text.replacen("mass = 40", &format!("mass = 40\ncom = {com}"), 1),
    )
}

#[test]
fn an_explicit_centre_of_mass_is_checked_as_the_default_one() {
    // The L's centroid, (1237.5/57, 952.5/57) mm, lies in its notch, off
    // the outline: the default passes, and so must the same point given.
    let default = json(&["cone", L, "--json"]);
    let given = l_with_com("l-com.toml", "[21.710526315789473, 16.710526315789473]");
    let explicit = json(&["cone", given.to_str().unwrap(), "--json"]);
    let (mut a, mut b) = (default.clone(), explicit.clone());
    a["scenario"] = Value::Null;
    b["scenario"] = Value::Null;
    assert!(close(&a, &b), "the same centre of mass, the same cones");
    // Any point of the convex hull is a possible centre of mass (a part
    // with a heavy insert); past the hull none is.
    let inside = l_with_com("l-hull.toml", "[37, 32]");
    assert!(mcone(&["cone", inside.to_str().unwrap()]).status.success());
    for (com, shown) in [
        ("[38, 33]", "[38, 33]"),
        ("[-0.5, 10]", "[-0.5, 10]"),
        ("[30, 60.25]", "[30, 60.25]"),
    ] {
        let outside = l_with_com("l-out.toml", com);
        let path = outside.to_str().unwrap();
        let err = refusal(&["cone", path]);
        assert_eq!(
            err.trim_end(),
            format!(
                "mcone: {path}: object.com: {shown} mm lies outside the outline's convex hull, where no part's centre of mass can be"
            )
        );
    }
    // The shipped U's centroid, in its opening, given explicitly.
    let u = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/scenarios/u-channel-route.toml"
    ))
    .unwrap();
    let d = json(&["cone", "assets/scenarios/u-channel-route.toml", "--json"]);
    assert!(d["holds"].as_bool().unwrap());
    let u = scratch(
        "u-com.toml",
        &u.replacen("mass = 56", "mass = 56\ncom = [0, -6.157894736842105]", 1),
    );
    assert!(mcone(&["cone", u.to_str().unwrap()]).status.success());
}

#[test]
fn on_a_table_every_summary_speaks_of_the_table_not_a_grip() {
    let table = [("force = 45 ", ""), ("fingers = 2", "")];
    let flat = edited(
        "flat.toml",
        &[
            table[0],
            table[1],
            ("plane = \"vertical\"", "plane = \"horizontal\""),
        ],
    );
    let slope = edited(
        "slope.toml",
        &[
            table[0],
            table[1],
            ("plane = \"vertical\"", "plane = \"inclined\"\nangle = 20"),
        ],
    );
    let steep = edited(
        "steep.toml",
        &[
            table[0],
            table[1],
            ("plane = \"vertical\"", "plane = \"inclined\"\nangle = 40"),
        ],
    );
    let twists = scratch("table-twists.txt", "10 0 0\n0 5 0\n");
    let t = twists.to_str().unwrap();
    for file in [&flat, &slope, &steep] {
        let f = file.to_str().unwrap();
        for out in [
            says(&["cone", f]),
            says(&["check", f, "--twists", t]),
            says(&["check", f, "--twists", t, "--uncertainty", "friction=0.5"]),
            says(&["check", f, "--twists", t, "--csv"]),
        ] {
            assert!(!out.contains("grip"), "{f}: {out}");
            assert!(!out.contains("needs at least 1.109 N"), "{out}");
        }
    }
    let cone = says(&["cone", flat.to_str().unwrap()]);
    assert!(
        cone.contains(
            "table     presses with 1.11 N, the object's weight; no weight acts in the plane of the push"
        ),
        "{cone}"
    );
    // tan 20° = 0.364 and tan 40° = 0.839: what the slope asks of μ = 0.5.
    let cone = says(&["cone", slope.to_str().unwrap()]);
    assert!(
        cone.contains(
            "the weight's part across the 20° slope; its friction 0.5 holds the object there: yes (it needs at least 0.364)"
        ),
        "{cone}"
    );
    let steep = steep.to_str().unwrap();
    let cone = says(&["cone", steep]);
    assert!(
        cone.contains("holds the object there: NO (it needs at least 0.839)"),
        "{cone}"
    );
    assert!(
        cone.contains("the object slides down the slope: no motion cone exists on this table"),
        "{cone}"
    );
    let check = says(&["check", steep, "--twists", t]);
    assert!(
        check.contains("; on the table, pressed with 0.849183 N"),
        "{check}"
    );
    assert!(
        check.contains(
            "the table's friction 0.5 cannot hold the object on the slope (it needs at least 0.839): no polyhedral cone"
        ),
        "{check}"
    );
    let robust = says(&[
        "check",
        slope.to_str().unwrap(),
        "--twists",
        t,
        "--uncertainty",
        "friction=0.5",
    ]);
    assert!(
        robust.contains("the box's weak corner (its lowest friction) lets the object slide down the slope"),
        "{robust}"
    );
    let validate = says(&["validate", flat.to_str().unwrap(), "--pushes", "20"]);
    assert!(
        validate.contains("on the table, pressed with 1.11 N"),
        "{validate}"
    );
    let err = refusal(&["validate", steep, "--pushes", "20"]);
    assert_eq!(
        err.trim_end(),
        format!(
            "mcone: {steep}: grasp.friction: at the start, the table's friction 0.5 cannot hold the object on the slope (it needs at least 0.839)"
        )
    );
    // The grasp's wording is unchanged where fingers hold the object.
    assert!(says(&["cone", RECT]).contains("holds the object: yes (needs at least 1.109 N)"));
}

#[test]
fn a_grasp_tilted_90_degrees_feels_no_weight_in_its_plane() {
    // Tilted 90° from vertical the grasp plane is horizontal: the weight
    // lies along the fingers, none of it in the plane, so the case is the
    // gravity-free one. A push that sticks sticks at every grip, [0, ∞),
    // and one that slips slips at every grip; cos(90°) rounding to 6e-17
    // once made that [2e-16, ∞) and [0, 5e-17], printed `0.000 .. 0.000`.
    let tilted = edited(
        "tilted-90.toml",
        &[("plane = \"vertical\"", "plane = \"tilted\"\nangle = 90")],
    );
    let f = tilted.to_str().unwrap();
    let free = edited("free.toml", &[("g = 9.81", "g = 0")]);
    let twists = scratch("tilt-twists.txt", "10 0 0\n0 5 0\n-1 -1 3\n");
    let t = twists.to_str().unwrap();
    let d = json(&["check", f, "--twists", t, "--json"]);
    assert_eq!(d["min_grip_to_hold"], 0.0);
    let g0 = json(&["check", free.to_str().unwrap(), "--twists", t, "--json"]);
    for (p, q) in d["pushers"]
        .as_array()
        .unwrap()
        .iter()
        .zip(g0["pushers"].as_array().unwrap())
    {
        for (r, s) in p["results"]
            .as_array()
            .unwrap()
            .iter()
            .zip(q["results"].as_array().unwrap())
        {
            assert_eq!(r["grip_interval"], s["grip_interval"], "{}", p["name"]);
            assert_eq!(r["sticks"], s["sticks"]);
            if r["sticks"] == true {
                assert_eq!(r["grip_interval"], serde_json::json!([0.0, null]));
            } else {
                assert!(r["grip_interval"].is_null());
            }
        }
    }
    let table = says(&["check", f, "--twists", t]);
    assert!(table.contains("0.000 .. ∞"), "{table}");
    assert!(
        !table.contains("0.000 .. 0.000") && !table.contains("e-1"),
        "{table}"
    );
}
