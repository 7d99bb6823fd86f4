//! Fuzz tests of the link reader (DESIGN §5.7, issue 18): a link is
//! untrusted input, so `link::parse` and the `toml=` decoder must never
//! panic on anything, whatever they accept must be sound, and a scenario
//! carried by a link is refused as a file named `link` is, naming a field
//! and a reason with no NaN in it. Proptest over arbitrary strings,
//! link-like noise, corrupted DEFLATE streams of a real scenario and
//! line-level edits of its TOML, from a fixed seed and a bounded number of
//! cases (`$PROPTEST_CASES` for a longer soak).
#![allow(clippy::unwrap_used, missing_docs)]

use base64::Engine as _;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;
use motioncone_viewer::link::parse;
use motioncone_viewer::link_toml::{MAX_INFLATED, decode, encode};
use motioncone_viewer::model::Settings;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

const T: &str = include_str!("../../assets/scenarios/t-shape-regrasp.toml");

/// `cases` cases from a fixed seed (`$PROPTEST_CASES` overrides), no
/// regression files: CI judges the change, not the dice.
fn config(cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    Config {
        failure_persistence: None,
        rng_seed: RngSeed::Fixed(0),
        ..Config::with_cases(cases)
    }
}

/// What a scenario carried by a link must be: accepted with finite
/// settings, or refused as the file `link` with a field and a reason.
fn sound(text: &str) -> Result<(), TestCaseError> {
    match Settings::from_toml(text, "link") {
        Ok(s) => {
            prop_assert!(s.grip.is_finite() && s.grip > 0.0, "grip {}", s.grip);
            prop_assert!(s.pose.iter().all(|x| x.is_finite()), "pose {:?}", s.pose);
        }
        Err(e) => {
            prop_assert_eq!(e.file.as_str(), "link");
            prop_assert!(!e.reason.is_empty(), "{e}");
            let shown = e.to_string();
            prop_assert!(!shown.contains("NaN") || text.contains("nan"), "{shown}");
        }
    }
    Ok(())
}

/// The value `toml=` carries for the raw DEFLATE bytes `packed`.
fn value_of(packed: &[u8]) -> String {
    URL_SAFE_NO_PAD.encode(packed)
}

proptest! {
    #![proptest_config(config(512))]

    #[test]
    fn any_string_is_read_without_panicking(s in any::<String>()) {
        let (_, notes) = parse(&s);
        for n in &notes {
            prop_assert!(n.starts_with("ignored `"), "{n}");
        }
    }

    #[test]
    fn link_like_noise_is_read_or_named(parts in prop::collection::vec(
        (prop::sample::select(&["scenario", "toml", "tab", "step", "grip", "probe", "pose", "frictions",
            "gravity", "mass", "patch", "omega", "tour", "uncertainty", "plan", "colour"][..]),
         "[a-z0-9.,:%=+-]{0,24}"), 0..8)) {
        let link: Vec<String> = parts.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let (state, notes) = parse(&link.join("&"));
        // Every number the reader kept is finite: nothing else is drawn from.
        for x in state.grip.iter().chain(&state.mass).chain(&state.patch).chain(&state.omega) {
            prop_assert!(x.is_finite(), "{x}");
        }
        for v in state.probe.iter().chain(&state.pose) {
            prop_assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
        }
        prop_assert!(state.frictions.iter().flatten().all(|x| x.is_finite() && *x >= 0.0));
        if let Some(Ok(text)) = &state.toml {
            sound(text)?;
        }
        prop_assert!(notes.len() <= parts.len());
    }

    #[test]
    fn any_toml_value_decodes_or_says_why(v in "[A-Za-z0-9_-]{0,300}") {
        if let Ok(text) = decode(&v) {
            prop_assert!(text.len() <= MAX_INFLATED);
            sound(&text)?;
        }
    }

    #[test]
    fn a_corrupted_deflate_stream_of_a_real_scenario_is_refused_cleanly(
        flips in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..6),
        cut in any::<prop::sample::Index>(),
        truncate in any::<bool>(),
    ) {
        let mut packed = URL_SAFE_NO_PAD.decode(encode(T)).unwrap();
        for (at, byte) in &flips {
            let i = at.index(packed.len());
            packed[i] ^= byte;
        }
        if truncate {
            packed.truncate(cut.index(packed.len()));
        }
        match decode(&value_of(&packed)) {
            Ok(text) => {
                prop_assert!(text.len() <= MAX_INFLATED);
                sound(&text)?;
            }
            Err(why) => prop_assert!(!why.is_empty()),
        }
    }

    #[test]
    fn an_edited_scenario_through_a_link_is_accepted_soundly_or_refused_as_the_file_link(
        edits in prop::collection::vec((0u8..4, any::<prop::sample::Index>(), any::<prop::sample::Index>()), 1..4),
        number in prop::sample::select(&["nan", "inf", "-1", "0", "1e300", "1e-308", "-0", "3.5", "[1, 2]", "\"x\""][..]),
    ) {
        let mut lines: Vec<String> = T.lines().map(str::to_string).collect();
        for (kind, a, b) in &edits {
            let (i, j) = (a.index(lines.len()), b.index(lines.len()));
            match kind {
                0 => { lines.remove(i); }
                1 => { let l = lines[i].clone(); lines.insert(j, l); }
                2 => lines.swap(i, j),
                _ => {
                    // The line's value, if it has one, replaced.
                    if let Some((key, _)) = lines[i].split_once(" = ") {
                        lines[i] = format!("{key} = {number}");
                    }
                }
            }
            if lines.is_empty() {
                lines.push(String::new());
            }
        }
        let text = lines.join("\n");
        let (state, _) = parse(&format!("toml={}&tab=twist", encode(&text)));
        match state.toml {
            Some(Ok(carried)) => {
                prop_assert_eq!(&carried, &text);
                sound(&carried)?;
            }
            other => prop_assert!(false, "the link lost its scenario: {other:?}"),
        }
    }
}

#[test]
fn a_deflate_bomb_is_refused_at_the_cap() {
    let bomb = miniz_oxide::deflate::compress_to_vec(&vec![b'#'; 8 * MAX_INFLATED], 9);
    let value = value_of(&bomb);
    assert!(value.len() < 2000, "{} characters", value.len());
    let why = decode(&value).unwrap_err();
    assert!(why.starts_with("inflates to more than 64 KiB"), "{why}");
}
