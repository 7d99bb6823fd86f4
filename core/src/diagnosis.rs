//! Why a regrasp cannot be planned, in the cones' terms (DESIGN §4.9): at
//! the start and at the goal, which pushers can stick at all at the grip
//! (and at which grips they could), which directions of the wanted motion
//! no pusher's cone holds, and whether one push from the closest node the
//! search reached would reach the goal.
//!
//! Each pusher's exact cone (§3.4) is read off a fixed set of directions on
//! the unit sphere of twist space, ω scaled by the object's characteristic
//! length as in the twist view: enough to say "no push of `left` sticks" or
//! "no pusher moves the object in −Z", which is what a person needs to fix
//! the file (a grip, a pusher, a goal), for about a millisecond (docs/BENCHMARKS.md).

use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::stick::{grip_interval, sticks};

/// Directions sampled on the sphere (a Fibonacci lattice: even, no seed).
const SAMPLES: usize = 2000;

/// A wanted component counts from this share of the wanted direction up; a
/// cone "moves the object that way" when one of its pushes has at least
/// this share along it.
const SHARE: f64 = 0.05;

/// A push heads toward the goal when it is within 60° of the straight push
/// (the cosine): one that turns further away makes the search wander.
const TOWARD: f64 = 0.5;

/// What one pusher can do at a pose.
#[derive(Debug, Clone, PartialEq)]
pub struct PusherAbility {
    /// Its name, from the file.
    pub name: String,
    /// A point pusher: it pins the grip of each push that sticks to one
    /// value (DESIGN §3.5), so its pushes stick on a set of no volume.
    pub point: bool,
    /// Some sampled push sticks at the grip asked about.
    pub sticks_at_grip: bool,
    /// The grips (N per finger) that hold the object and at which some
    /// sampled push sticks: the smallest, and the largest (`None`: no upper
    /// bound); `None` when none does at any grip that holds. A point pusher sticks for each push at one grip
    /// only, so this is a range of such grips.
    pub grips: Option<(f64, Option<f64>)>,
}

/// One axis of twist space and a sense along it: what the wanted motion
/// needs and no cone holds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Direction {
    /// 0: Vx, 1: Vz, 2: ωy (object axes).
    pub axis: usize,
    /// `true` for the positive sense.
    pub positive: bool,
}

impl Direction {
    /// `+X`, `−Z`, `+θ` (counter-clockwise), … as the summary writes it.
    pub fn name(&self) -> &'static str {
        match (self.axis, self.positive) {
            (0, true) => "+X",
            (0, false) => "−X",
            (1, true) => "+Z",
            (1, false) => "−Z",
            (_, true) => "+θ (counter-clockwise)",
            (_, false) => "−θ (clockwise)",
        }
    }
}

/// The cones at one pose.
#[derive(Debug, Clone, PartialEq)]
pub struct PoseDiagnosis {
    /// The pose (SI).
    pub pose: Pose,
    /// The fingers hold the object there at the grip.
    pub holds: bool,
    /// The least grip that holds it there (N per finger).
    pub needs: f64,
    /// Per pusher, file order.
    pub pushers: Vec<PusherAbility>,
    /// Components of the wanted motion no pusher's cone holds here.
    pub missing: Vec<Direction>,
    /// Some pusher's sticking push heads toward the goal (within 60° of
    /// the straight push, in the scaled twist space).
    pub toward: bool,
}

/// Why the task may not be planned.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnosis {
    /// The grip asked about (N per finger).
    pub grip: f64,
    /// The straight push from the start to the goal (object axes, SI, unit
    /// time): the wanted motion.
    pub wanted: Twist,
    /// At the task's start.
    pub start: PoseDiagnosis,
    /// At the task's goal.
    pub goal: PoseDiagnosis,
    /// The closest node reached and the pushers for which the straight push
    /// from it to the goal sticks (none: not in one push).
    pub closest: Option<(Pose, Vec<String>)>,
}

/// Unit directions of the Fibonacci lattice on the sphere.
fn sphere() -> impl Iterator<Item = Vec3> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..SAMPLES).map(move |k| {
        let z = 1.0 - 2.0 * (k as f64 + 0.5) / SAMPLES as f64;
        let r = (1.0 - z * z).sqrt();
        let a = golden * k as f64;
        Vec3::new(r * a.cos(), r * a.sin(), z)
    })
}

/// `u` scaled (ω times `length`) as a twist: `(vx, vz, ω·L)` → `(vx, vz, ω)`.
fn twist(u: Vec3, length: f64) -> Twist {
    Twist::new(u.x, u.y, u.z / length)
}

/// The cones at `pose` for the wanted scaled direction `want` (unit).
fn at_pose(s: &Scenario, grip: f64, pose: &Pose, want: Vec3) -> PoseDiagnosis {
    let grasp = s.grasp_at(pose, grip);
    let needs = grasp.min_grip_to_hold();
    let length = s.object.characteristic_length();
    let mut reach = [[false; 2]; 3];
    let mut toward = false;
    let pushers = s
        .pushers
        .iter()
        .map(|p| {
            let mut sticks_at_grip = false;
            let (mut lo, mut hi, mut any) = (f64::INFINITY, Some(0.0f64), false);
            for u in sphere() {
                let v = twist(u, length);
                if grasp.holds() && sticks(&grasp, &p.friction_cone, v) {
                    sticks_at_grip = true;
                    toward |= u.dot(&want) >= TOWARD;
                    for (axis, r) in reach.iter_mut().enumerate() {
                        r[0] |= u[axis] <= -SHARE;
                        r[1] |= u[axis] >= SHARE;
                    }
                }
                if let Some(g) = grip_interval(&grasp, &p.friction_cone, v) {
                    any = true;
                    lo = lo.min(g.min);
                    hi = match (hi, g.max) {
                        (Some(h), Some(m)) => Some(h.max(m)),
                        _ => None,
                    };
                }
            }
            PusherAbility {
                name: p.name.clone(),
                point: matches!(p.shape, crate::friction_cone::PusherShape::Point(_)),
                sticks_at_grip,
                // Grips too weak to hold the object are no use: clip to
                // the least that holds it here.
                grips: (any && hi.is_none_or(|h| h >= needs)).then_some((lo.max(needs), hi)),
            }
        })
        .collect();
    let missing = (0..3)
        .filter(|&axis| want[axis].abs() >= SHARE)
        .map(|axis| Direction {
            axis,
            positive: want[axis] > 0.0,
        })
        .filter(|d| !reach[d.axis][usize::from(d.positive)])
        .collect();
    PoseDiagnosis {
        pose: *pose,
        holds: grasp.holds(),
        needs,
        pushers,
        missing,
        toward,
    }
}

/// The diagnosis of `s`'s task at grip `grip` (N per finger), with the
/// closest node a search reached, if any.
pub fn diagnose(s: &Scenario, grip: f64, closest: Option<&Pose>) -> Diagnosis {
    let (at, com) = (s.grasp.at, s.object.com);
    let wanted = s.task.start.twist_to(&s.task.goal, at, com);
    let length = s.object.characteristic_length();
    let scaled = Vec3::new(wanted.0.x, wanted.0.y, wanted.0.z * length);
    let want = if scaled.norm() > 0.0 {
        scaled.normalize()
    } else {
        scaled
    };
    let one_push = |from: &Pose| {
        let v = from.twist_to(&s.task.goal, at, com);
        let grasp = s.grasp_at(from, grip);
        let names = s
            .pushers
            .iter()
            .filter(|p| v.0.norm() > 0.0 && grasp.holds() && sticks(&grasp, &p.friction_cone, v))
            .map(|p| p.name.clone())
            .collect();
        (*from, names)
    };
    Diagnosis {
        grip,
        wanted,
        start: at_pose(s, grip, &s.task.start, want),
        goal: at_pose(s, grip, &s.task.goal, want),
        closest: closest.map(one_push),
    }
}

/// A grip range in words: `from 3.2 N`, `from 3.2 to 9.8 N`.
fn grips(g: (f64, Option<f64>)) -> String {
    match g {
        (lo, None) => format!("from {lo:.3} N"),
        (lo, Some(hi)) => format!("from {lo:.3} to {hi:.3} N"),
    }
}

impl PoseDiagnosis {
    /// What the cones say here, as sentences (`where_`: "at the start").
    fn sentences(&self, where_: &str, grip: f64) -> Vec<String> {
        let mut out = Vec::new();
        if !self.holds {
            out.push(format!(
                "{where_}, the fingers cannot hold the object at {grip:.3} N: it needs {:.3} N there",
                self.needs
            ));
            return out;
        }
        let none: Vec<&PusherAbility> = self.pushers.iter().filter(|p| !p.sticks_at_grip).collect();
        for p in &none {
            out.push(match p.grips {
                Some(g) if p.point => format!(
                    "{where_}, no push of {} sticks at {grip:.3} N: a point pusher's push sticks at one grip \
                     only (here {}), so nearly every push slips; a line pusher (a and b) holds a range",
                    p.name,
                    grips(g)
                ),
                Some(g) => format!(
                    "{where_}, no push of {} sticks at {grip:.3} N; some would at a grip {}",
                    p.name,
                    grips(g)
                ),
                None => format!(
                    "{where_}, {} slips at every grip that holds the object: no push of it ever sticks",
                    p.name
                ),
            });
        }
        if self.missing.is_empty() && !self.toward && self.pushers.iter().any(|p| p.sticks_at_grip) {
            out.push(format!(
                "{where_}, no pusher's sticking push heads toward the goal: each turns more than 60° away \
                 from the straight push"
            ));
        }
        for d in &self.missing {
            out.push(format!(
                "{where_}, no pusher can move the object in {} (object axes): no pusher's cone has a push that way",
                d.name()
            ));
        }
        out
    }
}

impl Diagnosis {
    /// The diagnosis as sentences, most telling first; empty when the cones
    /// show nothing in the way (then the budget was the limit).
    pub fn sentences(&self) -> Vec<String> {
        let mut out = self.start.sentences("at the start", self.grip);
        out.extend(self.goal.sentences("at the goal", self.grip));
        if let Some((_, names)) = &self.closest {
            out.push(if names.is_empty() {
                "from the closest node reached, no pusher's straight push reaches the goal in one push".into()
            } else {
                format!(
                    "from the closest node reached, one straight push by {} would reach the goal",
                    names.join(" or ")
                )
            });
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn scenario(name: &str) -> Scenario {
        let path = format!("{}/../assets/scenarios/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        Scenario::load(std::path::Path::new(&path)).unwrap()
    }

    #[test]
    fn the_lattice_is_unit_and_even() {
        let mean = sphere().fold(Vec3::zeros(), |a, u| a + u) / SAMPLES as f64;
        assert!(sphere().all(|u| (u.norm() - 1.0).abs() < 1e-12));
        assert!(mean.norm() < 1e-3, "{mean:?}");
    }

    #[test]
    fn on_the_t_at_its_grip_every_pusher_sticks_somewhere() {
        let s = scenario("t-shape-regrasp");
        let d = diagnose(&s, 25.0, None);
        assert!(d.start.holds && d.goal.holds);
        assert!(
            d.start.pushers.iter().all(|p| p.sticks_at_grip),
            "{:?}",
            d.start.pushers
        );
        assert!(d.sentences().is_empty(), "{:?}", d.sentences());
    }

    #[test]
    fn a_grip_that_cannot_hold_the_object_is_all_that_is_said_of_its_pose() {
        let s = scenario("t-shape-regrasp");
        // The T needs 6.87 N to be held at its start.
        let d = diagnose(&s, 2.0, None);
        assert!(!d.start.holds);
        assert!(
            d.sentences()[0]
                .starts_with("at the start, the fingers cannot hold the object at 2.000 N: it needs 6.8"),
            "{:?}",
            d.sentences()
        );
        assert!(d.start.pushers.iter().all(|p| !p.sticks_at_grip));
    }
}
