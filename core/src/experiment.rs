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

/// One push of the experiment, classified against one cone ([`classify`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClassifiedPush {
    /// The constant body twist of the push (at the COM, object axes, SI:
    /// the displacement over one second).
    pub twist: Twist,
    /// The exact stick test's verdict (DESIGN §3.4).
    pub sticks: bool,
    /// The cone contains the twist.
    pub inside: bool,
}

impl Table {
    /// The table of classified pushes.
    pub fn of(pushes: &[ClassifiedPush]) -> Self {
        let mut t = Self::default();
        for p in pushes {
            t.add(p.inside, p.sticks);
        }
        t
    }
}

/// The twists of `pushes` displacements from the start toward where pusher
/// `pusher` pushes, deterministic for `seed`: uniform in [`PAPER_RANGES`]
/// taken along the pusher's normal `n` (the paper's X, for its `left`
/// pusher whose `n` is +X), across it (`perp(n)`, the paper's Z) and in θ.
/// So every pusher is sampled where it can push, and `left`'s samples are
/// the paper's. A zero displacement (no direction) is skipped.
fn sampled_twists(
    scenario: &Scenario,
    pusher: usize,
    pushes: usize,
    seed: u64,
) -> impl Iterator<Item = Twist> + '_ {
    let start = scenario.task.start;
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    let n = scenario.pushers[pusher].normal;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..pushes).filter_map(move |_| {
        let d = PAPER_RANGES.map(|[lo, hi]| rng.random_range(lo..=hi));
        // Along n, and across it: perp(n) = (−n_z, n_x).
        let (dx, dz) = (d[0] * n.x - d[1] * n.y, d[0] * n.y + d[1] * n.x);
        let goal = Pose::new(
            start.x + dx * 1e-3,
            start.z + dz * 1e-3,
            start.theta + d[2].to_radians(),
        );
        let v: Twist = start.twist_to(&goal, at, com);
        v.normalized().map(|_| v)
    })
}

/// The grasp at the start, pusher `pusher`'s cone, its polyhedral motion
/// cone and the wrench set: what every classification needs.
fn setup(
    scenario: &Scenario,
    pusher: usize,
    grip: f64,
) -> Result<
    (
        crate::grasp::Grasp,
        &crate::friction_cone::FrictionCone,
        MotionCone,
        WrenchSet,
    ),
    ConeError,
> {
    let grasp = scenario.grasp_at(&scenario.task.start, grip);
    let cone = &scenario.pushers[pusher].friction_cone;
    let poly = MotionCone::for_grasp(&grasp, cone)?;
    let set = WrenchSet::new(&grasp).ok_or(ConeError::Slips {
        min_grip: grasp.min_grip_to_hold(),
    })?;
    Ok((grasp, cone, poly, set))
}

/// The refined cone with `k` rays per facet.
fn refined_cone(
    set: &WrenchSet,
    cone: &crate::friction_cone::FrictionCone,
    k: usize,
) -> Result<RefinedCone, ConeError> {
    RefinedCone::new(set, cone, k).ok_or(ConeError::Degenerate(crate::cone_hull::HullError::NotPointed))
}

/// The pushes of [`validate`] one by one, each with its twist, the exact
/// verdict and whether one cone contains it: the polyhedral cone when
/// `refine` is `None`, else the refined cone with that many rays per facet.
/// The viewer draws these (the paper's Fig. 10); tallied by [`Table::of`]
/// they give `validate`'s table for that cone.
pub fn classify(
    scenario: &Scenario,
    pusher: usize,
    grip: f64,
    pushes: usize,
    seed: u64,
    refine: Option<usize>,
) -> Result<Vec<ClassifiedPush>, ConeError> {
    let (grasp, cone, poly, set) = setup(scenario, pusher, grip)?;
    let refined = refine.map(|k| refined_cone(&set, cone, k)).transpose()?;
    Ok(sampled_twists(scenario, pusher, pushes, seed)
        .map(|v| ClassifiedPush {
            twist: v,
            sticks: sticks(&grasp, cone, v),
            inside: refined
                .as_ref()
                .map_or_else(|| poly.contains(v), |r| r.contains(v)),
        })
        .collect())
}

/// Sample `pushes` displacements from the start toward where the pusher
/// pushes (uniform in [`PAPER_RANGES`] along and across its normal,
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
    let (grasp, cone, poly, set) = setup(scenario, pusher, grip)?;
    let refined: Vec<RefinedCone> = refine
        .iter()
        .map(|&k| refined_cone(&set, cone, k))
        .collect::<Result<_, _>>()?;
    let mut out = Validation {
        polyhedral: Table::default(),
        refined: refine.iter().map(|&k| (k, Table::default())).collect(),
    };
    for v in sampled_twists(scenario, pusher, pushes, seed) {
        let stick = sticks(&grasp, cone, v);
        out.polyhedral.add(poly.contains(v), stick);
        for (r, (_, t)) in refined.iter().zip(out.refined.iter_mut()) {
            t.add(r.contains(v), stick);
        }
    }
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::scenario::shipped as scenario;

    /// The pushes one by one tally to `validate`'s tables, for the
    /// polyhedral cone and a refined one, and they are the same pushes: the
    /// viewer's picture and `mcone validate` count one experiment.
    #[test]
    fn classified_pushes_tally_to_the_validation_tables() {
        let s = scenario("rect-validation.toml");
        for pusher in 0..s.pushers.len() {
            let v = validate(&s, pusher, 45.0, 500, 3, &[4]).unwrap();
            let poly = classify(&s, pusher, 45.0, 500, 3, None).unwrap();
            let refined = classify(&s, pusher, 45.0, 500, 3, Some(4)).unwrap();
            assert_eq!(Table::of(&poly), v.polyhedral);
            assert_eq!(Table::of(&refined), v.refined[0].1);
            assert_eq!(poly.len(), v.polyhedral.total());
            assert!(
                poly.iter()
                    .zip(&refined)
                    .all(|(a, b)| a.twist == b.twist && a.sticks == b.sticks)
            );
            // Sampled where each pusher pushes, some of its pushes stick.
            assert!(poly.iter().any(|p| p.sticks), "{}", s.pushers[pusher].name);
            // For `left`, the paper's pusher, both verdicts occur.
            if pusher == 0 {
                assert!(poly.iter().any(|p| !p.sticks));
            }
        }
    }
}
