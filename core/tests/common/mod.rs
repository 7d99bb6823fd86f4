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
/// regression files (a failure prints its minimal input), from a fixed seed
/// (`$MOTIONCONE_PROPTEST_SEED`, default 0) so that a run is reproducible
/// and CI judges the change, not the dice; a soak sets another seed to
/// explore further.
pub fn config(cases: u32) -> ProptestConfig {
    let env = |name: &str| std::env::var(name).ok();
    let cases = env("PROPTEST_CASES")
        .and_then(|s| s.parse().ok())
        .unwrap_or(cases);
    let seed = env("MOTIONCONE_PROPTEST_SEED")
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    ProptestConfig {
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed),
        ..ProptestConfig::with_cases(cases)
    }
}
