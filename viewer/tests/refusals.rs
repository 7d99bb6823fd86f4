//! The table of refused inputs (`tests/fixtures/refusals.toml`, at the
//! repository root) through the viewer's panels: each file case opened as
//! the Open window opens a path, and as a dropped file's bytes, shows the
//! table's message on screen after "Refused file: ", word for word. The
//! table's calls are `mcone` and Python arguments the viewer's controls
//! cannot make; `mcone` and the viewer's command line are checked by the
//! root's `tests/refusals.rs`.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::{harness_at, texts};
use std::path::PathBuf;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/..");

fn text(case: &toml::Table, key: &str) -> String {
    case.get(key)
        .and_then(toml::Value::as_str)
        .unwrap_or_default()
        .to_string()
}

/// The bytes of a file case (`None`: no file), as the table says.
fn bytes_of(case: &toml::Table) -> Option<Vec<u8>> {
    match text(case, "input").as_str() {
        "missing" => None,
        "bytes" => {
            let hex = text(case, "bytes");
            Some(
                (0..hex.len())
                    .step_by(2)
                    .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).unwrap())
                    .collect(),
            )
        }
        _ => {
            let base =
                std::fs::read_to_string(format!("{ROOT}/assets/scenarios/rect-validation.toml")).unwrap();
            let from = text(case, "from");
            assert!(base.contains(&from), "{from}");
            Some(base.replacen(&from, &text(case, "to"), 1).into_bytes())
        }
    }
}

#[test]
fn every_refused_file_reads_on_screen_as_the_table_says() {
    let table: toml::Table =
        toml::from_str(&std::fs::read_to_string(format!("{ROOT}/tests/fixtures/refusals.toml")).unwrap())
            .unwrap();
    let dir = std::env::temp_dir().join(format!("viewer-refusals-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut checked = 0;
    for (k, case) in table["case"].as_array().unwrap().iter().enumerate() {
        let case = case.as_table().unwrap();
        if !case.contains_key("input") {
            continue;
        }
        let path: PathBuf = dir.join(format!("refusal-{k}.toml"));
        let bytes = bytes_of(case);
        if let Some(b) = &bytes {
            std::fs::write(&path, b).unwrap();
        }
        let name = path.display().to_string();
        let want = format!("Refused file: {}", text(case, "message").replace("{file}", &name));
        let mut h = harness_at([1500.0, 900.0]);
        h.state_mut().open_path(&path);
        h.run();
        assert!(
            texts(&h).contains(&want),
            "{}: {want:?} not on screen",
            text(case, "what")
        );
        if let Some(b) = bytes {
            let mut h = harness_at([1500.0, 900.0]);
            h.state_mut().open_bytes(name.clone(), Ok(b));
            h.run();
            assert!(
                texts(&h).contains(&want),
                "{} (dropped): {want:?} not on screen",
                text(case, "what")
            );
        }
        checked += 1;
    }
    assert!(checked >= 9, "{checked} file cases");
    std::fs::remove_dir_all(&dir).ok();
}
