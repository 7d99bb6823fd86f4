//! The JSON documents of the cone tools that are not plans (DESIGN §6.1–6.3):
//! the `units` object `mcone cone|check|validate --json` carry, and the
//! validation report, field for field as `mcone validate --json` prints it.
//! One definition here serves `mcone` and the Python bindings alike.

use crate::Scenario;
use crate::experiment::{PAPER_RANGES, Table, Validation};
use crate::kinematics::Pose;
use serde::Serialize;

/// The `units` object of the cone tools' JSON documents (DESIGN §2).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Units {
    /// `[X, Z, θ]` of a pose.
    pub pose: [&'static str; 3],
    /// `[vx, vz, ω]` of a twist.
    pub twist: [&'static str; 3],
    /// `[fx, fz, m]` of a wrench.
    pub wrench: [&'static str; 3],
    /// Grip and other forces.
    pub force: &'static str,
    /// Lengths (patch radius, characteristic length).
    pub length: &'static str,
    /// How a cone's edges are scaled.
    pub edges: &'static str,
}

/// The units the cone tools report in.
pub const UNITS: Units = Units {
    pose: ["mm", "mm", "deg"],
    twist: ["mm/s", "mm/s", "deg/s"],
    wrench: ["N", "N", "N*mm"],
    force: "N",
    length: "mm",
    edges: "directions in (mm/s, mm/s, deg/s) scaled to |(vx, vz, w*L)| = 1 mm/s, w in rad/s, L = characteristic_length",
};

/// The report of one validation experiment (`mcone validate --json`).
#[derive(Debug, Clone, Serialize)]
pub struct ValidationReport {
    /// Always [`UNITS`].
    pub units: Units,
    /// Where the scenario came from.
    pub scenario: String,
    /// The pusher whose cones were judged.
    pub pusher: String,
    /// The configuration the pushes start from (mm, mm, deg).
    pub pose: [f64; 3],
    /// Grip force per finger (N).
    pub grip_force: f64,
    /// How many random pushes were judged.
    pub pushes: usize,
    /// The experiment's seed.
    pub seed: u64,
    /// The displacement ranges of the pushes (mm, mm, deg; the paper's).
    pub ranges: [[f64; 2]; 3],
    /// The polyhedral cone against the exact test.
    pub table: Table,
    /// Each refined cone against the exact test.
    pub refined: Vec<RefinedTable>,
}

/// One refined cone's table in a [`ValidationReport`].
#[derive(Debug, Clone, Copy, Serialize)]
pub struct RefinedTable {
    /// Rays per facet.
    pub k: usize,
    /// Its table.
    pub table: Table,
}

impl ValidationReport {
    /// The report of `validation`, run on `scenario` against pusher
    /// `pusher` from `pose` at `grip` (N per finger) with `pushes` pushes
    /// and `seed`.
    pub fn new(
        scenario: &Scenario,
        pusher: usize,
        pose: &Pose,
        grip: f64,
        pushes: usize,
        seed: u64,
        validation: &Validation,
    ) -> Self {
        Self {
            units: UNITS,
            scenario: scenario.source.clone(),
            pusher: scenario.pushers[pusher].name.clone(),
            pose: pose.to_display(),
            grip_force: grip,
            pushes,
            seed,
            ranges: PAPER_RANGES,
            table: validation.polyhedral,
            refined: validation
                .refined
                .iter()
                .map(|&(k, table)| RefinedTable { k, table })
                .collect(),
        }
    }
}
