//! Helpers shared by the core's integration tests.
#![allow(dead_code, clippy::unwrap_used)]

use motioncone_core::Scenario;
use proptest::test_runner::Config as ProptestConfig;
use std::path::Path;

/// A shipped scenario from `assets/scenarios/`.
pub fn load(name: &str) -> Scenario {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/scenarios")
        .join(name);
    Scenario::load(&p).unwrap()
}

/// `cases` cases (or `$PROPTEST_CASES` when set, for a longer soak), no
/// regression files (a failure prints its minimal input).
pub fn config(cases: u32) -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    ProptestConfig {
        failure_persistence: None,
        ..ProptestConfig::with_cases(cases)
    }
}
