//! The table of refused inputs (`tests/fixtures/refusals.toml`) through
//! `mcone` and the viewer's command line: each says the table's message,
//! word for word. The viewer's panels and Python read the same table
//! (`viewer/tests/refusals.rs`, `python/tests/test_refusals.py`).
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::scratch;
use std::path::PathBuf;
use std::process::Command;
use toml::Value;

/// The table's cases.
fn cases() -> Vec<toml::Table> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/refusals.toml"
    ))
    .unwrap();
    let table: toml::Table = toml::from_str(&text).unwrap();
    table["case"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_table().unwrap().clone())
        .collect()
}

fn text(case: &toml::Table, key: &str) -> String {
    case.get(key)
        .and_then(Value::as_str)
        .unwrap_or_default()
        .to_string()
}

/// The file a file case reads, made as the table says (case `k`).
fn file_of(case: &toml::Table, k: usize) -> PathBuf {
    let name = format!("refusal-{k}.toml");
    match text(case, "input").as_str() {
        "missing" => scratch("present.toml", "").with_file_name(name),
        "bytes" => {
            let hex = text(case, "bytes");
            let bytes: Vec<u8> = (0..hex.len())
                .step_by(2)
                .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap())
                .collect();
            let p = scratch(&name, "");
            std::fs::write(&p, bytes).unwrap();
            p
        }
        "edit" => {
            let base = std::fs::read_to_string(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/assets/scenarios/rect-validation.toml"
            ))
            .unwrap();
            let from = text(case, "from");
            assert!(base.contains(&from), "{from}");
            scratch(&name, &base.replacen(&from, &text(case, "to"), 1))
        }
        other => panic!("case {k}: input {other:?}"),
    }
}

/// The first line `program ARGS…` prints on stderr, asserting exit 2 and
/// nothing on stdout.
fn says(program: &str, args: &[String]) -> String {
    let out = Command::new(program)
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{program} {args:?}: {err}");
    assert!(out.stdout.is_empty(), "{program} {args:?} printed on stdout");
    err.lines().next().unwrap_or_default().to_string()
}

#[test]
fn every_refusal_reads_as_the_table_says_in_mcone_and_the_viewers_command_line() {
    let cases = cases();
    assert!(cases.len() >= 15, "{} cases", cases.len());
    for (k, case) in cases.iter().enumerate() {
        let what = text(case, "what");
        if case.contains_key("input") {
            let file = file_of(case, k);
            let path = file.to_str().unwrap().to_string();
            let message = text(case, "message").replace("{file}", &path);
            let mcone = says(env!("CARGO_BIN_EXE_mcone"), &["cone".into(), path.clone()]);
            assert_eq!(mcone, format!("mcone: {message}"), "{what}");
            let viewer = says(env!("CARGO_BIN_EXE_motioncone"), std::slice::from_ref(&path));
            assert_eq!(viewer, format!("motioncone: {message}"), "{what}");
        } else {
            let rect = format!(
                "{}/assets/scenarios/rect-validation.toml",
                env!("CARGO_MANIFEST_DIR")
            );
            let twists = scratch(&format!("twists-{k}.csv"), &text(case, "twists"));
            let fill = |s: &str| {
                s.replace("{file}", &rect)
                    .replace("{twists}", twists.to_str().unwrap())
            };
            let args: Vec<String> = case["mcone"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| fill(a.as_str().unwrap()))
                .collect();
            assert_eq!(
                says(env!("CARGO_BIN_EXE_mcone"), &args),
                fill(&text(case, "mcone_says")),
                "{what}"
            );
        }
    }
}
