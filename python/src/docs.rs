//! The JSON documents of `mcone` that are not the core's own: the
//! `validate` table and the `units` object it carries (DESIGN §6.3), field
//! for field as `mcone validate --json` prints them.

use motioncone_core::experiment::Table;
use serde::Serialize;

/// The `units` object of `mcone`'s JSON documents (DESIGN §2).
#[derive(Serialize)]
pub(crate) struct Units {
    pose: [&'static str; 3],
    twist: [&'static str; 3],
    wrench: [&'static str; 3],
    force: &'static str,
    length: &'static str,
    edges: &'static str,
}

/// The units `mcone` reports in.
pub(crate) const UNITS: Units = Units {
    pose: ["mm", "mm", "deg"],
    twist: ["mm/s", "mm/s", "deg/s"],
    wrench: ["N", "N", "N*mm"],
    force: "N",
    length: "mm",
    edges: "directions in (mm/s, mm/s, deg/s) scaled to |(vx, vz, w*L)| = 1 mm/s, w in rad/s, L = characteristic_length",
};

/// `mcone validate --json`.
#[derive(Serialize)]
pub(crate) struct ValidateDoc {
    pub units: Units,
    pub scenario: String,
    pub pusher: String,
    pub pose: [f64; 3],
    pub grip_force: f64,
    pub pushes: usize,
    pub seed: u64,
    pub ranges: [[f64; 2]; 3],
    pub table: Table,
    pub refined: Vec<RefinedDoc>,
}

/// One refined cone's table.
#[derive(Serialize)]
pub(crate) struct RefinedDoc {
    pub k: usize,
    pub table: Table,
}
