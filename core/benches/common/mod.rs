//! What the benchmarks share: loading a shipped scenario.

use motioncone_core::Scenario;
use std::path::Path;

/// `assets/scenarios/<name>`, loaded and validated.
pub fn scenario(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../assets/scenarios")
        .join(name);
    Scenario::load(&path).unwrap()
}
