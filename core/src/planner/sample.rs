//! Where the planner samples configurations.
//!
//! A configuration is only admissible when the finger patch lies on the
//! object (DESIGN §3.6), so the planner samples where the finger can be —
//! the finger centre uniformly in the object's outline eroded by the patch
//! radius (rejection in the outline's bounding box), θ uniformly in its
//! range — and turns that into the pose that puts the finger there. On a
//! part whose admissible finger region is a set of narrow arms (a U channel,
//! a Z bracket) most of a box of poses pulls the tree into the walls; a
//! sample in the region pulls it along the arms. On a table nothing holds
//! the finger to the object, so the box of every reachable `(X, Z)` is kept.

use super::route::pose_with_finger_at;
use crate::gravity::SupportKind;
use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::Vec2;
use rand::Rng;

/// Draws of the finger centre in the bounding box before a sample gives up
/// on the eroded outline and takes the last draw (the region contains the
/// start's finger, so this is a guard, not a path taken on a valid part).
const MAX_DRAWS: usize = 64;

/// θ sampled this far beyond the start–goal range (rad): 60°.
const THETA_MARGIN_DEG: f64 = 60.0;

/// The sampling region of a scenario.
#[derive(Debug, Clone, Copy)]
pub(super) enum Sampler {
    /// The finger centre in the eroded outline, inside this bounding box of
    /// the outline (object coordinates, m), and θ in a range (rad).
    Finger { lo: Vec2, hi: Vec2, theta: (f64, f64) },
    /// Poses in a box (on a table).
    Box { lo: Pose, hi: Pose },
}

impl Sampler {
    /// The region for `s` (see the module docs).
    pub(super) fn new(s: &Scenario) -> Self {
        let (a, b) = (s.task.start.theta, s.task.goal.theta);
        let margin = THETA_MARGIN_DEG.to_radians();
        let theta = (a.min(b) - margin, a.max(b) + margin);
        match s.gravity.support() {
            SupportKind::Fingers => {
                let (lo, hi) = s.object.polygon.bounds();
                Self::Finger { lo, hi, theta }
            }
            SupportKind::Table => {
                // Every (X, Z) that can put the finger centre on the object
                // at some angle: a box of the object's reach around the grasp
                // point.
                let reach = s
                    .object
                    .polygon
                    .vertices()
                    .iter()
                    .map(|v| (v - s.grasp.at).norm())
                    .fold(0.0, f64::max);
                Self::Box {
                    lo: Pose::new(-reach, -reach, theta.0),
                    hi: Pose::new(reach, reach, theta.1),
                }
            }
        }
    }

    /// One sample (deterministic for the generator's state).
    pub(super) fn sample<R: Rng>(&self, s: &Scenario, rng: &mut R) -> Pose {
        match *self {
            Self::Finger { lo, hi, theta } => {
                let th = rng.random_range(theta.0..=theta.1);
                let mut p = lo;
                for _ in 0..MAX_DRAWS {
                    p = Vec2::new(rng.random_range(lo.x..=hi.x), rng.random_range(lo.y..=hi.y));
                    if s.patch_on_object(p) {
                        break;
                    }
                }
                pose_with_finger_at(s.grasp.at, p, th)
            }
            Self::Box { lo, hi } => Pose::new(
                rng.random_range(lo.x..=hi.x),
                rng.random_range(lo.z..=hi.z),
                rng.random_range(lo.theta..=hi.theta),
            ),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::scenario::shipped;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// On the T (held by the fingers) every sample puts the finger patch on
    /// the object, and the samples cover both the bar and the stem.
    #[test]
    fn samples_put_the_finger_on_the_part() {
        let s = shipped("t-shape-regrasp.toml");
        let sampler = Sampler::new(&s);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let (mut bar, mut stem) = (0, 0);
        for _ in 0..500 {
            let q = sampler.sample(&s, &mut rng);
            assert!(s.grasp_maintained(&q), "{q:?}");
            let f = q.finger_on_object(s.grasp.at);
            if f.y > 0.005 { bar += 1 } else { stem += 1 }
        }
        assert!(bar > 100 && stem > 100, "bar {bar}, stem {stem}");
    }
}
