//! Fuzz and fault tests of the scenario loader (DESIGN §5).
//!
//! The design promises that a bad scenario file is refused with a message
//! naming the file, the field and the reason, and never panics. The property
//! tests feed `Scenario::from_toml` arbitrary strings and structured
//! mutations of a valid scenario (lines deleted or duplicated, numbers
//! replaced by nan/inf/−1/1e300/0, unknown keys inserted, brackets dropped,
//! truncation) and check that it never panics, that every refusal reads
//! `fuzz.toml: <field>: <reason>` with both parts non-empty, and that
//! whatever it accepts is finite and in range. The plain tests check that
//! specific faults are refused *naming the right field*.

#![allow(clippy::unwrap_used)]

mod common;
use common::config;
use motioncone_core::{Scenario, ScenarioError};
use proptest::prelude::*;

/// A valid scenario (DESIGN §5).
const BASE: &str = r#"[object]
name = "rectangular prism (Delrin)"
polygon = [[-40, -19], [40, -19], [40, 19], [-40, 19]]
mass = 113
[grasp]
at = [0, 0]
force = 45
friction = 0.5
patch_radius = 5
[gravity]
g = 9.81
direction = [0, -1]
[[pusher]]
name = "left"
a = [-40, -12]
b = [-40, 12]
normal = [1, 0]
friction = 0.8
[task]
start = [0, 0, 0]
goal = [10, 0, 0]
"#;

const FILE: &str = "fuzz.toml";

/// Load `text` as `fuzz.toml` and check the loader's contract on the result:
/// a refusal names this file, a non-empty field and a non-empty reason, and
/// displays as `file: field: reason`; an acceptance holds only finite,
/// in-range values.
fn check_contract(text: &str) -> Result<(), TestCaseError> {
    match Scenario::from_toml(text, FILE) {
        Err(e) => {
            prop_assert_eq!(&e.file, FILE);
            prop_assert!(!e.field.trim().is_empty(), "empty field in {:?}", e);
            prop_assert!(!e.field.contains('\n'), "multi-line field in {:?}", e);
            prop_assert!(!e.reason.trim().is_empty(), "empty reason in {:?}", e);
            prop_assert_eq!(e.to_string(), format!("{FILE}: {}: {}", e.field, e.reason));
        }
        Ok(s) => {
            let o = &s.object;
            prop_assert!(o.mass.is_finite() && o.mass > 0.0, "accepted mass {}", o.mass);
            prop_assert!(o.com.iter().all(|x| x.is_finite()), "accepted com {:?}", o.com);
            prop_assert!(
                o.polygon
                    .vertices()
                    .iter()
                    .all(|v| v.iter().all(|x| x.is_finite()))
            );
            let g = &s.grasp;
            for (what, x) in [
                ("force", g.force),
                ("friction", g.friction),
                ("patch_radius", g.patch_radius),
                ("c", g.c),
            ] {
                prop_assert!(x.is_finite() && x > 0.0, "accepted grasp.{} = {}", what, x);
            }
            prop_assert!(s.gravity.g.is_finite() && s.gravity.g >= 0.0);
            prop_assert!(
                (s.gravity.direction.norm() - 1.0).abs() < 1e-9,
                "accepted gravity direction {:?} is not a unit vector",
                s.gravity.direction
            );
            prop_assert!(!s.pushers.is_empty());
            for p in &s.pushers {
                prop_assert!(!p.name.trim().is_empty());
                prop_assert!(
                    (p.normal.norm() - 1.0).abs() < 1e-9,
                    "pusher {} normal {:?}",
                    p.name,
                    p.normal
                );
                prop_assert!(p.friction.is_finite() && p.friction >= 0.0);
            }
            let t = &s.task;
            for q in [t.start, t.goal, t.tolerance] {
                prop_assert!(q.is_finite(), "accepted a non-finite pose {:?}", q);
            }
        }
    }
    Ok(())
}

/// One structured edit of a scenario text.
#[derive(Debug, Clone)]
enum Mutation {
    DeleteLine(usize),
    DuplicateLine(usize),
    /// Replace the `n`-th number by `with`.
    ReplaceNumber(usize, &'static str),
    /// Insert `key = value` after line `n`.
    InsertKey(usize, &'static str),
    /// Delete the `n`-th `[` or `]`.
    DropBracket(usize),
    /// Keep only the first `n` bytes (on a char boundary).
    Truncate(usize),
    /// Swap two lines.
    SwapLines(usize, usize),
}

const REPLACEMENTS: &[&str] = &[
    "nan", "+nan", "-nan", "inf", "+inf", "-inf", "-1", "1e300", "-1e300", "0", "-0", "0.0", "1e-300",
    "\"7\"", "[1, 2]", "true", "",
];

const KEYS: &[&str] = &[
    "colour = 1",
    "zzz = \"x\"",
    "mass = 1",
    "name = \"left\"",
    "com = [0, 0]",
    "com = [500, 0]",
    "fingers = 0",
    "fingers = -1",
    "c = 2",
    "plane = \"horizontal\"",
    "plane = \"tilted\"",
    "angle = 30",
    "at = [-40, 0]",
    "tolerance = [0, 0, 0]",
    "[extra]",
    "[[pusher]]",
    "[gravity]",
];

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (0usize..64).prop_map(Mutation::DeleteLine),
        (0usize..64).prop_map(Mutation::DuplicateLine),
        (0usize..64, prop::sample::select(REPLACEMENTS)).prop_map(|(n, w)| Mutation::ReplaceNumber(n, w)),
        (0usize..64, prop::sample::select(KEYS)).prop_map(|(n, k)| Mutation::InsertKey(n, k)),
        (0usize..64).prop_map(Mutation::DropBracket),
        (0usize..BASE.len()).prop_map(Mutation::Truncate),
        (0usize..64, 0usize..64).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

/// Byte ranges of the numbers in `text` (a digit run, with its sign,
/// fraction and exponent), outside quoted strings.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut quoted) = (0, false);
    while i < b.len() {
        let c = b[i];
        if c == b'"' {
            quoted = !quoted;
            i += 1;
            continue;
        }
        let starts = c.is_ascii_digit() || (c == b'-' && b.get(i + 1).is_some_and(u8::is_ascii_digit));
        let after_word = i > 0 && (b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_');
        if !quoted && starts && !after_word {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || matches!(b[i], b'.' | b'e' | b'E' | b'+' | b'-')) {
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn apply(text: &str, m: &Mutation) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let pick = |n: usize, len: usize| if len == 0 { 0 } else { n % len };
    match *m {
        Mutation::DeleteLine(n) => {
            if !lines.is_empty() {
                lines.remove(pick(n, lines.len()));
            }
        }
        Mutation::DuplicateLine(n) => {
            if !lines.is_empty() {
                let i = pick(n, lines.len());
                lines.insert(i, lines[i].clone());
            }
        }
        Mutation::SwapLines(a, b) => {
            if !lines.is_empty() {
                let (a, b) = (pick(a, lines.len()), pick(b, lines.len()));
                lines.swap(a, b);
            }
        }
        Mutation::InsertKey(n, k) => {
            let i = pick(n, lines.len() + 1);
            lines.insert(i, k.to_string());
        }
        Mutation::ReplaceNumber(n, with) => {
            let nums = numbers(text);
            if nums.is_empty() {
                return text.to_string();
            }
            let (s, e) = nums[pick(n, nums.len())];
            return format!("{}{with}{}", &text[..s], &text[e..]);
        }
        Mutation::DropBracket(n) => {
            let at: Vec<usize> = text.match_indices(['[', ']']).map(|(i, _)| i).collect();
            if at.is_empty() {
                return text.to_string();
            }
            let i = at[pick(n, at.len())];
            return format!("{}{}", &text[..i], &text[i + 1..]);
        }
        Mutation::Truncate(n) => {
            let mut n = n.min(text.len());
            while !text.is_char_boundary(n) {
                n -= 1;
            }
            return text[..n].to_string();
        }
    }
    let mut out = lines.join("\n");
    out.push('\n');
    out
}

/// `BASE` with `from` replaced by `to` (which must occur exactly once).
fn edit(from: &str, to: &str) -> String {
    assert_eq!(BASE.matches(from).count(), 1, "{from:?} must occur once in BASE");
    BASE.replace(from, to)
}

/// The refusal of `text`; panics with the scenario if it is accepted.
fn refused(text: &str) -> ScenarioError {
    match Scenario::from_toml(text, FILE) {
        Ok(s) => panic!("accepted a faulty scenario:\n{text}\n→ {s:?}"),
        Err(e) => e,
    }
}

/// `text` is refused naming exactly `field`, and the message shows it.
fn assert_refused_at(text: &str, field: &str) {
    let e = refused(text);
    assert_eq!(e.field, field, "wrong field in \"{e}\"");
    assert_eq!(e.file, FILE);
    assert!(!e.reason.trim().is_empty(), "empty reason in {e:?}");
    let shown = e.to_string();
    assert!(shown.contains(field), "\"{shown}\" does not name {field}");
    assert!(
        shown.starts_with("fuzz.toml: "),
        "\"{shown}\" does not name the file"
    );
}

proptest! {
    #![proptest_config(config(512))]

    /// Any string at all: never a panic, always a well-formed refusal (or a
    /// sound acceptance).
    #[test]
    fn arbitrary_strings_never_panic(text in any::<String>()) {
        check_contract(&text)?;
    }

    /// TOML-looking noise: printable ASCII with newlines, brackets, `=`.
    #[test]
    fn toml_like_noise_never_panics(text in "([a-z_\\[\\]=\", .0-9-]{0,30}\n){0,12}") {
        check_contract(&text)?;
    }

    /// One to four structured mutations of the valid scenario.
    #[test]
    fn mutated_scenarios_are_refused_cleanly_or_accepted_soundly(ms in prop::collection::vec(mutation(), 1..5)) {
        let mut text = BASE.to_string();
        for m in &ms {
            text = apply(&text, m);
        }
        check_contract(&text)?;
    }

    /// Every number of the scenario replaced in turn by a hostile value.
    #[test]
    fn every_number_replaced_by_a_hostile_value(n in 0usize..64, with in prop::sample::select(REPLACEMENTS)) {
        let text = apply(BASE, &Mutation::ReplaceNumber(n, with));
        check_contract(&text)?;
    }
}

#[test]
fn the_base_scenario_is_valid() {
    let s = Scenario::from_toml(BASE, FILE).unwrap();
    assert_eq!(s.pushers.len(), 1);
    assert!((s.object.mass - 0.113).abs() < 1e-12);
    // The number scanner sees every number of the file (4 vertices × 2, mass,
    // at × 2, force, friction, radius, g, direction × 2, a × 2, b × 2,
    // normal × 2, friction, start × 3, goal × 3).
    assert_eq!(numbers(BASE).len(), 8 + 1 + 2 + 3 + 1 + 2 + 2 + 2 + 2 + 1 + 3 + 3);
}

#[test]
fn unknown_key_is_refused_naming_its_section() {
    let e = refused(&edit("mass = 113\n", "mass = 113\ncolour = 1\n"));
    assert!(e.field.contains("object"), "field {:?} in \"{e}\"", e.field);
    assert!(e.to_string().contains(&e.field));
    assert!(
        e.reason.contains("colour"),
        "the reason should name the unknown key: \"{e}\""
    );
}

#[test]
fn nan_mass_is_refused() {
    assert_refused_at(&edit("mass = 113", "mass = nan"), "object.mass");
}

#[test]
fn infinite_mass_is_refused() {
    assert_refused_at(&edit("mass = 113", "mass = inf"), "object.mass");
}

#[test]
fn negative_mass_is_refused() {
    assert_refused_at(&edit("mass = 113", "mass = -113"), "object.mass");
}

#[test]
fn zero_mass_is_refused() {
    assert_refused_at(&edit("mass = 113", "mass = 0"), "object.mass");
}

#[test]
fn mistyped_mass_is_refused() {
    assert_refused_at(&edit("mass = 113", "mass = \"heavy\""), "object.mass");
}

#[test]
fn clockwise_polygon_is_refused() {
    assert_refused_at(
        &edit(
            "[[-40, -19], [40, -19], [40, 19], [-40, 19]]",
            "[[-40, -19], [-40, 19], [40, 19], [40, -19]]",
        ),
        "object.polygon",
    );
}

#[test]
fn self_intersecting_polygon_is_refused() {
    assert_refused_at(
        &edit(
            "[[-40, -19], [40, -19], [40, 19], [-40, 19]]",
            "[[-40, -19], [40, 19], [40, -19], [-40, 19]]",
        ),
        "object.polygon",
    );
}

#[test]
fn non_finite_vertex_is_refused() {
    let e = refused(&edit("[40, 19], [-40", "[40, nan], [-40"));
    assert!(
        e.field.starts_with("object.polygon"),
        "field {:?} in \"{e}\"",
        e.field
    );
}

#[test]
fn pusher_off_the_boundary_is_refused() {
    assert_refused_at(
        &edit("a = [-40, -12]\nb = [-40, 12]", "a = [-30, -12]\nb = [-30, 12]"),
        "pusher[0].a",
    );
}

#[test]
fn zero_pusher_normal_is_refused() {
    assert_refused_at(&edit("normal = [1, 0]", "normal = [0, 0]"), "pusher[0].normal");
}

#[test]
fn outward_pusher_normal_is_refused() {
    assert_refused_at(&edit("normal = [1, 0]", "normal = [-1, 0]"), "pusher[0].normal");
}

#[test]
fn negative_pusher_friction_is_refused() {
    assert_refused_at(&edit("friction = 0.8", "friction = -0.8"), "pusher[0].friction");
}

#[test]
fn grasp_patch_off_the_object_is_refused() {
    assert_refused_at(&edit("at = [0, 0]", "at = [39, 0]"), "grasp.at");
}

#[test]
fn grasp_patch_too_big_for_the_object_is_refused() {
    // A 25 mm radius cannot fit anywhere on a 38 mm tall object: the fault
    // is the radius, not where the patch is.
    assert_refused_at(
        &edit("patch_radius = 5", "patch_radius = 25"),
        "grasp.patch_radius",
    );
}

#[test]
fn duplicate_pusher_names_are_refused() {
    let second =
        "[[pusher]]\nname = \"left\"\na = [40, -12]\nb = [40, 12]\nnormal = [-1, 0]\nfriction = 0.8\n[task]";
    assert_refused_at(&edit("[task]", second), "pusher[1].name");
}

#[test]
fn goal_off_the_object_is_refused() {
    assert_refused_at(&edit("goal = [10, 0, 0]", "goal = [60, 0, 0]"), "task.goal");
}

#[test]
fn non_finite_goal_is_refused() {
    assert_refused_at(&edit("goal = [10, 0, 0]", "goal = [10, nan, 0]"), "task.goal");
}

#[test]
fn zero_gravity_direction_is_refused() {
    assert_refused_at(
        &edit("direction = [0, -1]", "direction = [0, 0]"),
        "gravity.direction",
    );
}

#[test]
fn missing_task_section_is_refused_naming_it() {
    assert_refused_at(
        &edit("[task]\nstart = [0, 0, 0]\ngoal = [10, 0, 0]\n", ""),
        "task",
    );
}

#[test]
fn missing_grasp_section_is_refused_naming_it() {
    assert_refused_at(
        &edit(
            "[grasp]\nat = [0, 0]\nforce = 45\nfriction = 0.5\npatch_radius = 5\n",
            "",
        ),
        "grasp",
    );
}

#[test]
fn missing_object_section_is_refused_naming_it() {
    let text = edit(
        "[object]\nname = \"rectangular prism (Delrin)\"\npolygon = [[-40, -19], [40, -19], [40, 19], [-40, 19]]\nmass = 113\n",
        "",
    );
    assert_refused_at(&text, "object");
}

#[test]
fn missing_pushers_are_refused() {
    let text = edit(
        "[[pusher]]\nname = \"left\"\na = [-40, -12]\nb = [-40, 12]\nnormal = [1, 0]\nfriction = 0.8\n",
        "",
    );
    assert_refused_at(&text, "pusher");
}

#[test]
fn missing_required_field_is_refused_naming_it() {
    assert_refused_at(&edit("mass = 113\n", ""), "object.mass");
}

#[test]
fn huge_gravity_direction_is_normalised_or_refused() {
    for d in ["[0, -1e200]", "[1e300, -1]"] {
        let text = edit("direction = [0, -1]", &format!("direction = {d}"));
        match Scenario::from_toml(&text, FILE) {
            Err(e) => assert_eq!(e.field, "gravity.direction", "wrong field in \"{e}\""),
            Ok(s) => assert!(
                (s.gravity.direction.norm() - 1.0).abs() < 1e-9,
                "direction = {d} accepted as {:?}",
                s.gravity.direction
            ),
        }
    }
}

#[test]
fn huge_pusher_normal_is_normalised_or_refused_naming_it() {
    // [1e300, 0] points straight into the object; if it is refused it must
    // at least be refused at the normal.
    let text = edit("normal = [1, 0]", "normal = [1e300, 0]");
    match Scenario::from_toml(&text, FILE) {
        Err(e) => assert_eq!(e.field, "pusher[0].normal", "wrong field in \"{e}\""),
        Ok(s) => assert!((s.pushers[0].normal.norm() - 1.0).abs() < 1e-9),
    }
}

#[test]
fn degenerate_grasp_constants_are_refused_with_their_range() {
    // c = 1e-308 once passed as positive and printed "needs at least NaN N".
    let e = refused(&edit("patch_radius = 5", "patch_radius = 5\nc = 1e-308"));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: grasp.c: 1e-308 is out of range [0.1, 1]"
    );
    assert_refused_at(&edit("force = 45", "force = 1e-300"), "grasp.force");
    assert_refused_at(&edit("friction = 0.5", "friction = 1e-300"), "grasp.friction");
    assert_refused_at(
        &edit("patch_radius = 5", "patch_radius = 1e-300"),
        "grasp.patch_radius",
    );
    assert_refused_at(&edit("mass = 113", "mass = 1e-300"), "object.mass");
    // The ends of each range are accepted.
    for ok in ["c = 0.1", "c = 1"] {
        Scenario::from_toml(
            &edit("patch_radius = 5", &format!("patch_radius = 5\n{ok}")),
            FILE,
        )
        .unwrap();
    }
    Scenario::from_toml(&edit("force = 45", "force = 0.001"), FILE).unwrap();
}

#[test]
fn huge_values_are_echoed_in_a_few_digits() {
    let e = refused(&edit("mass = 113", "mass = 1e300"));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: object.mass: 1e300 g is out of range [0.001, 1000000]"
    );
}

#[test]
fn a_closed_outline_is_refused_in_plain_words() {
    let e = refused(&edit("[40, 19], [-40, 19]]", "[40, 19], [-40, 19], [-40, -19]]"));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: object.polygon: the outline ends by repeating vertex 0 (leave the closing vertex out: the edge back to vertex 0 is implied)"
    );
}

#[test]
fn a_leaning_pusher_normal_is_told_the_limit_and_its_lean() {
    let a = 1.7_f64.to_radians();
    let e = refused(&edit(
        "normal = [1, 0]",
        &format!("normal = [{}, {}]", a.cos(), a.sin()),
    ));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: pusher[0].normal: must push into the object along its face's inward normal [1.000, 0.000], within 1°: it leans 1.70°"
    );
    // Just over the limit: enough digits to show it is over.
    let a = 1.0001_f64.to_radians();
    let e = refused(&edit(
        "normal = [1, 0]",
        &format!("normal = [{}, {}]", a.cos(), a.sin()),
    ));
    assert!(e.reason.ends_with("it leans 1.0001°"), "{e}");
    let e = refused(&edit("normal = [1, 0]", "normal = [-1, 0]"));
    assert!(e.reason.ends_with("it leans 180.00°"), "{e}");
}

#[test]
fn a_missing_key_is_named_without_a_useless_position() {
    let e = refused(&edit(
        "polygon = [[-40, -19], [40, -19], [40, 19], [-40, 19]]\n",
        "",
    ));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: object.polygon: missing field `polygon`"
    );
    // An unknown key keeps its position: that one helps.
    let e = refused(&format!("colour = 1\n{BASE}"));
    assert!(e.reason.ends_with("(at line 1, column 1)"), "{e}");
}

#[test]
fn a_table_that_barely_presses_is_refused() {
    // On a table the weight presses: with no weight there is no support.
    let table = edit("force = 45\n", "").replace(
        "[gravity]\ng = 9.81",
        "[gravity]\nplane = \"horizontal\"\ng = 9.81",
    );
    Scenario::from_toml(&table, FILE).unwrap();
    let e = refused(&table.replace("g = 9.81", "g = 0"));
    assert_eq!(
        e.to_string(),
        "fuzz.toml: gravity.g: the table presses with only 0 N (the weight's component normal to it); at least 0.001 N is needed"
    );
}
