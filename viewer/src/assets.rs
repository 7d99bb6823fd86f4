//! The shipped scenario files, embedded so the browser build has them too.

/// `(file name, TOML text)` of every scenario in `assets/scenarios/`, the
/// default (the T-shape regrasp) first.
pub const SCENARIOS: &[(&str, &str)] = &[
    (
        "t-shape-regrasp.toml",
        include_str!("../../assets/scenarios/t-shape-regrasp.toml"),
    ),
    (
        "square-offset-high-friction.toml",
        include_str!("../../assets/scenarios/square-offset-high-friction.toml"),
    ),
    (
        "square-offset-low-friction.toml",
        include_str!("../../assets/scenarios/square-offset-low-friction.toml"),
    ),
    (
        "rect-regrasp.toml",
        include_str!("../../assets/scenarios/rect-regrasp.toml"),
    ),
    (
        "rect-validation.toml",
        include_str!("../../assets/scenarios/rect-validation.toml"),
    ),
    (
        "u-channel-route.toml",
        include_str!("../../assets/scenarios/u-channel-route.toml"),
    ),
    (
        "z-bracket-route.toml",
        include_str!("../../assets/scenarios/z-bracket-route.toml"),
    ),
];

#[cfg(test)]
mod tests {
    use super::SCENARIOS;

    #[test]
    fn every_embedded_scenario_loads() {
        for (name, text) in SCENARIOS {
            if let Err(e) = motioncone_core::Scenario::from_toml(text, name) {
                panic!("{e}");
            }
        }
    }

    #[test]
    fn every_scenario_file_is_embedded() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scenarios");
        let mut on_disk: Vec<String> = std::fs::read_dir(dir)
            .expect("assets/scenarios")
            .filter_map(|e| e.ok()?.file_name().into_string().ok())
            .filter(|n| n.ends_with(".toml"))
            .collect();
        on_disk.sort();
        let mut embedded: Vec<String> = SCENARIOS.iter().map(|(n, _)| (*n).to_string()).collect();
        embedded.sort();
        assert_eq!(on_disk, embedded);
    }
}
