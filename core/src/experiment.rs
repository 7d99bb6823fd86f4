//! The in-silico version of the paper's 2000-push experiment (its Fig. 10):
//! random displacements from the start configuration, each classified by
//! polyhedral-cone membership against the exact stick test (DESIGN §6,
//! `mcone validate`), and the same for refined cones.

use crate::curved::RefinedCone;
use crate::kinematics::Pose;
use crate::motion_cone::{ConeError, MotionCone};
use crate::scenario::Scenario;
use crate::spatial::Twist;
use crate::stick::sticks;
use crate::wrench_set::WrenchSet;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Displacement ranges of the paper's experiment, (mm, mm, deg).
pub const PAPER_RANGES: [[f64; 2]; 3] = [[0.0, 10.0], [-5.0, 5.0], [-35.0, 35.0]];

/// A 2×2 table: cone membership × exact stick test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
pub struct Table {
    /// Inside the cone and the push sticks (agreement).
    pub inside_stick: usize,
    /// Inside the cone but the push slips (the cone is too generous here).
    pub inside_slip: usize,
    /// Outside the cone but the push sticks (the cone is too strict here).
    pub outside_stick: usize,
    /// Outside the cone and the push slips (agreement).
    pub outside_slip: usize,
}

impl Table {
    fn add(&mut self, inside: bool, stick: bool) {
        match (inside, stick) {
            (true, true) => self.inside_stick += 1,
            (true, false) => self.inside_slip += 1,
            (false, true) => self.outside_stick += 1,
            (false, false) => self.outside_slip += 1,
        }
    }

    /// Pushes the cone classifies differently from the exact test.
    pub fn disagreements(&self) -> usize {
        self.inside_slip + self.outside_stick
    }

    /// All pushes counted.
    pub fn total(&self) -> usize {
        self.inside_stick + self.inside_slip + self.outside_stick + self.outside_slip
    }
}

/// What [`validate`] measured.
#[derive(Debug, Clone, PartialEq)]
pub struct Validation {
    /// The polyhedral cone against the exact test.
    pub polyhedral: Table,
    /// For each requested `K`, the refined cone against the exact test.
    pub refined: Vec<(usize, Table)>,
}

/// Sample `pushes` displacements from the start (uniform in [`PAPER_RANGES`],
/// deterministic for `seed`), turn each into the constant body twist of that
/// push, and classify it for pusher `pusher` at grip `grip` (N).
pub fn validate(
    scenario: &Scenario,
    pusher: usize,
    grip: f64,
    pushes: usize,
    seed: u64,
    refine: &[usize],
) -> Result<Validation, ConeError> {
    let start = scenario.task.start;
    let grasp = scenario.grasp_at(&start, grip);
    let cone = &scenario.pushers[pusher].friction_cone;
    let poly = MotionCone::for_grasp(&grasp, cone)?;
    let set = WrenchSet::new(&grasp).ok_or(ConeError::Slips {
        min_grip: grasp.min_grip_to_hold(),
    })?;
    let refined: Vec<RefinedCone> = refine
        .iter()
        .map(|&k| {
            RefinedCone::new(&set, cone, k)
                .ok_or(ConeError::Degenerate(crate::cone_hull::HullError::NotPointed))
        })
        .collect::<Result<_, _>>()?;
    let mut out = Validation {
        polyhedral: Table::default(),
        refined: refine.iter().map(|&k| (k, Table::default())).collect(),
    };
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for _ in 0..pushes {
        let d = PAPER_RANGES.map(|[lo, hi]| rng.random_range(lo..=hi));
        let goal = Pose::new(
            start.x + d[0] * 1e-3,
            start.z + d[1] * 1e-3,
            start.theta + d[2].to_radians(),
        );
        let v: Twist = start.twist_to(&goal, at, com);
        if v.normalized().is_none() {
            continue;
        }
        let stick = sticks(&grasp, cone, v);
        out.polyhedral.add(poly.contains(v), stick);
        for (r, (_, t)) in refined.iter().zip(out.refined.iter_mut()) {
            t.add(r.contains(v), stick);
        }
    }
    Ok(out)
}
