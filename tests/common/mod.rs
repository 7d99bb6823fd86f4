//! What the end-to-end tests of `mcone` share: running it from the
//! repository root, its JSON, its refusals, and scratch files.
#![allow(clippy::unwrap_used, dead_code)]

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// `mcone ARGS…` run from the repository root.
pub fn mcone(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_mcone"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap()
}

/// The JSON document `mcone ARGS…` prints, asserting it succeeded.
pub fn json(args: &[&str]) -> Value {
    let out = mcone(args);
    assert!(
        out.status.success(),
        "mcone {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// A file holding `text` in this test run's scratch directory.
pub fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mcone-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Assert `mcone ARGS…` exits 2 with `field` in its message and nothing on
/// stdout.
pub fn refused(args: &[&str], field: &str) {
    let out = mcone(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "mcone {args:?}: {err}");
    assert!(
        err.contains(field),
        "mcone {args:?}: expected {field:?} in {err:?}"
    );
    assert!(out.stdout.is_empty());
}

/// The message of `mcone ARGS…`, asserting it exits 2 with nothing on
/// stdout.
pub fn refusal(args: &[&str]) -> String {
    let out = mcone(args);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "mcone {args:?}: {err}");
    assert!(out.stdout.is_empty(), "mcone {args:?} printed on stdout");
    err
}
