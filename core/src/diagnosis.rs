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
//!
//! On a table (DESIGN §3.3) nothing grips the object: the weight presses it
//! onto the table, so the sentences speak of the table's friction where
//! they would speak of a grip.

use crate::gravity::SupportKind;
use crate::kinematics::Pose;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::stick::{grip_interval, sticks};
use crate::units::show_number;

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
    /// The least grip that holds it there (N per finger); on a table the
    /// least normal force that would.
    pub needs: f64,
    /// Per pusher, file order.
    pub pushers: Vec<PusherAbility>,
    /// Components of the wanted motion no pusher's cone holds here.
    pub missing: Vec<Direction>,
    /// Some pusher's sticking push heads toward the goal (within 60° of
    /// the straight push, in the scaled twist space).
    pub toward: bool,
}

/// What holds the object, for the sentences' words (DESIGN §3.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Support {
    /// Fingers grip it: the sentences speak of the grip.
    Fingers,
    /// It lies on a table, pressed onto it by its weight, and nothing grips
    /// it: the sentences speak of the table's friction coefficient.
    Table {
        /// The table's friction coefficient (the file's `grasp.friction`).
        friction: f64,
    },
}

/// Why the task may not be planned.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnosis {
    /// The grip asked about (N per finger); on a table the normal force
    /// its weight presses with, which no flag sets.
    pub grip: f64,
    /// Fingers or a table: what the sentences speak of.
    pub support: Support,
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

/// The diagnosis of `s`'s task at grip `grip` (N per finger; ignored on a
/// table, which presses with the weight), with the closest node a search
/// reached, if any.
pub fn diagnose(s: &Scenario, grip: f64, closest: Option<&Pose>) -> Diagnosis {
    let (support, grip) = match s.gravity.support() {
        SupportKind::Fingers => (Support::Fingers, grip),
        // The normal force is the weight's part across the table wherever
        // the object lies (`Scenario::grasp_with_factors`).
        SupportKind::Table => (
            Support::Table {
                friction: s.grasp.friction,
            },
            s.grasp_at(&s.task.start, grip).grip,
        ),
    };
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
        support,
        wanted,
        start: at_pose(s, grip, &s.task.start, want),
        goal: at_pose(s, grip, &s.task.goal, want),
        closest: closest.map(one_push),
    }
}

/// A range of grips (`"N"`) or of table frictions (`""`) in words: `from
/// 3.200 N`, `from 3.200 to 9.800 N`, `from 0.620`.
fn range((lo, hi): (f64, Option<f64>), unit: &str) -> String {
    match hi {
        None => format!("from {lo:.3}{unit}"),
        Some(hi) => format!("from {lo:.3} to {hi:.3}{unit}"),
    }
}

/// How the sentences speak of what holds the object: the grip the fingers
/// squeeze with, or the table's friction.
struct Words {
    grip: f64,
    support: Support,
}

impl Words {
    /// A grip (N) as what the sentences name: itself with fingers; on a
    /// table the friction coefficient that acts as it would. The table's
    /// limit surface scales with `μ N` (DESIGN §3.1) and nothing else
    /// there depends on `N` or `μ`, so a normal force `x` is the friction
    /// `μ x / N` at the table's own `N`.
    fn lever(&self, x: f64) -> f64 {
        match self.support {
            Support::Fingers => x,
            // The loader refuses a table pressing with less than 1 mN; an
            // unpressed one would need an unbounded friction.
            Support::Table { friction } if self.grip > 0.0 => friction * x / self.grip,
            Support::Table { .. } => f64::INFINITY,
        }
    }

    /// A range of grips (N) in the sentences' terms.
    fn range(&self, (lo, hi): (f64, Option<f64>)) -> String {
        let g = (self.lever(lo), hi.map(|h| self.lever(h)));
        match self.support {
            Support::Fingers => range(g, " N"),
            Support::Table { .. } => range(g, ""),
        }
    }
}

impl PoseDiagnosis {
    /// What the cones say here, as sentences (`where_`: "at the start").
    fn sentences(&self, where_: &str, w: &Words) -> Vec<String> {
        let mut out = Vec::new();
        let grip = w.grip;
        // What the pushes are judged at: `at 3.000 N`, or `with the table's
        // friction 0.5`.
        let (at, by, noun) = match w.support {
            Support::Fingers => (format!("at {grip:.3} N"), "at", "grip"),
            Support::Table { friction } => (
                format!("with the table's friction {}", show_number(friction)),
                "with",
                "table friction",
            ),
        };
        if !self.holds {
            out.push(match w.support {
                Support::Fingers => format!(
                    "{where_}, the fingers cannot hold the object at {grip:.3} N: it needs {:.3} N there",
                    self.needs
                ),
                Support::Table { friction } => format!(
                    "{where_}, the table's friction {} cannot hold the object on the slope: it needs at least {:.3}",
                    show_number(friction),
                    w.lever(self.needs)
                ),
            });
            return out;
        }
        let none: Vec<&PusherAbility> = self.pushers.iter().filter(|p| !p.sticks_at_grip).collect();
        for p in &none {
            out.push(match p.grips {
                Some(g) if p.point => format!(
                    "{where_}, no push of {} sticks {at}: a point pusher's push sticks at one {noun} \
                     only (here {}), so nearly every push slips; a line pusher (a and b) holds a range",
                    p.name,
                    w.range(g)
                ),
                Some(g) => format!(
                    "{where_}, no push of {} sticks {at}; some would {by} a {noun} {}",
                    p.name,
                    w.range(g)
                ),
                None => format!(
                    "{where_}, {} slips at every {noun} that holds the object: no push of it ever sticks",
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
        let w = Words {
            grip: self.grip,
            support: self.support,
        };
        let mut out = self.start.sentences("at the start", &w);
        out.extend(self.goal.sentences("at the goal", &w));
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

    /// The Delrin prism of the validation experiment lying on a table
    /// (`plane`: `horizontal`, or `inclined` with `angle = …`), its file
    /// edited by `edits`.
    fn on_a_table(plane: &str, edits: &[(&str, &str)]) -> Scenario {
        let path = format!(
            "{}/../assets/scenarios/rect-validation.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        let mut text = std::fs::read_to_string(path).unwrap();
        for (from, to) in [
            ("force = 45 ", "# force = 45"),
            ("fingers = 2", ""),
            ("plane = \"vertical\"", plane),
        ]
        .iter()
        .chain(edits)
        {
            assert!(text.contains(from), "{from}");
            text = text.replacen(from, to, 1);
        }
        Scenario::from_toml(&text, "table.toml").unwrap()
    }

    /// No sentence speaks of a grip, fingers or a force in N.
    fn no_grip(sentences: &[String]) {
        for s in sentences {
            for word in ["grip", "finger", " N"] {
                assert!(!s.contains(word), "{word:?} in {s:?}");
            }
        }
    }

    #[test]
    fn on_a_slope_a_pusher_that_cannot_stick_is_told_the_tables_friction_it_needs() {
        // A frictionless left pusher on a 20° slope: it presses along +X
        // only, so its pushes stick on a set of no volume, none sampled.
        let s = on_a_table(
            "plane = \"inclined\"\nangle = 20",
            &[("friction = 0.8", "friction = 0")],
        );
        let d = diagnose(&s, 45.0, None);
        // The grip asked for is ignored: the table presses with the
        // weight's part across the slope.
        let normal = 0.113 * 9.81 * 20f64.to_radians().cos();
        assert!((d.grip - normal).abs() < 1e-12, "{}", d.grip);
        assert_eq!(d.support, Support::Table { friction: 0.5 });
        assert!(d.start.holds);
        let left = &d.start.pushers[0];
        assert!(!left.sticks_at_grip && !left.point && left.grips.is_some());
        let said = d.sentences();
        // The least friction of the range is what holds the object on the
        // slope at all: tan 20° = 0.364 under the COM.
        assert!(
            said[0].starts_with(
                "at the start, no push of left sticks with the table's friction 0.5; some would with a \
                 table friction from 0.364 to "
            ),
            "{said:?}"
        );
        no_grip(&said);
    }

    #[test]
    fn a_table_that_cannot_hold_the_object_is_told_the_friction_the_slope_needs() {
        let s = on_a_table("plane = \"inclined\"\nangle = 40", &[]);
        let d = diagnose(&s, s.grasp.force, None);
        assert!(!d.start.holds && !d.goal.holds);
        let said = d.sentences();
        // tan 40° = 0.839: what the slope asks of the table's friction,
        // the words `mcone` refuses such a table with (output/table.rs).
        assert_eq!(
            said,
            [
                "at the start, the table's friction 0.5 cannot hold the object on the slope: it needs at least 0.839",
                "at the goal, the table's friction 0.5 cannot hold the object on the slope: it needs at least 0.839",
            ]
        );
        assert!((40f64.to_radians().tan() - 0.839).abs() < 5e-4);
    }

    #[test]
    fn on_a_flat_table_the_cones_need_no_friction_to_hold() {
        let s = on_a_table("plane = \"horizontal\"", &[]);
        let d = diagnose(&s, s.grasp.force, None);
        assert!(d.start.holds && d.start.needs == 0.0);
        assert!(d.start.pushers.iter().all(|p| p.sticks_at_grip));
        assert!(d.sentences().is_empty(), "{:?}", d.sentences());
    }

    #[test]
    fn every_pusher_sentence_on_a_table_names_a_friction_not_a_grip() {
        // By hand, one pusher of each kind: a normal force of 2 N, so the
        // grips 1 to 4 N are the frictions 0.25 to 1 of a μ = 0.5 table.
        let ability = |name: &str, point, grips| PusherAbility {
            name: name.into(),
            point,
            sticks_at_grip: false,
            grips,
        };
        let pose = PoseDiagnosis {
            pose: Pose::new(0.0, 0.0, 0.0),
            holds: true,
            needs: 1.0,
            pushers: vec![
                ability("line", false, Some((1.0, Some(4.0)))),
                ability("tip", true, Some((1.0, None))),
                ability("never", false, None),
            ],
            missing: Vec::new(),
            toward: true,
        };
        let d = Diagnosis {
            grip: 2.0,
            support: Support::Table { friction: 0.5 },
            wanted: Twist::new(1.0, 0.0, 0.0),
            start: pose.clone(),
            goal: pose,
            closest: None,
        };
        let said = d.sentences();
        assert_eq!(
            said[..3],
            [
                "at the start, no push of line sticks with the table's friction 0.5; some would with a table \
                 friction from 0.250 to 1.000",
                "at the start, no push of tip sticks with the table's friction 0.5: a point pusher's push \
                 sticks at one table friction only (here from 0.250), so nearly every push slips; a line \
                 pusher (a and b) holds a range",
                "at the start, never slips at every table friction that holds the object: no push of it ever \
                 sticks",
            ]
        );
        no_grip(&said);
        // The same abilities held by fingers keep the grip's words.
        let fingers = Diagnosis {
            support: Support::Fingers,
            ..d
        };
        assert_eq!(
            fingers.sentences()[0],
            "at the start, no push of line sticks at 2.000 N; some would at a grip from 1.000 to 4.000 N"
        );
        assert!(fingers.sentences()[2].contains("slips at every grip that holds the object"));
    }
}
