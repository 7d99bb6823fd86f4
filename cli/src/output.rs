//! What the subcommands share: resolving the scenario, pose and grip from the
//! arguments, the `units` object every JSON document carries, and number
//! formatting for the tables.

use crate::Invalid;
use crate::args::Common;
use motioncone_core::gravity::SupportKind;
use motioncone_core::robust::{BoxField, RobustGrasp, Uncertainty, largest_holding_half_width};
use motioncone_core::scenario::{UncertaintyFile, grip_refusal};
use motioncone_core::units::show_number;
use motioncone_core::{Pose, Scenario};
use serde::Serialize;

mod table;

pub use table::{describe_box_of, on_table, table_refusal, table_sentence, table_slips};

/// The scenario at the requested pose and grip, validated.
pub struct Setup {
    /// The loaded scenario.
    pub scenario: Scenario,
    /// The pose (SI).
    pub pose: Pose,
    /// Grip force per finger (N); on a table the weight component.
    pub grip: f64,
}

impl Setup {
    /// Load the scenario and check the pose and grip overrides.
    pub fn new(c: &Common) -> Result<Self, Invalid> {
        let scenario = Scenario::load(&c.scenario)?;
        let pose = match c.pose {
            Some(p) => pose_arg(p)?,
            None => scenario.task.start,
        };
        if c.pose.is_some() && !scenario.grasp_maintained(&pose) {
            return Err(Invalid(format!(
                "--pose: the finger patch is not wholly on the object at [{}] (mm, mm, deg)",
                fmt3(pose.to_display())
            )));
        }
        let grip = grip_for(&scenario, c.grip)?;
        Ok(Self { scenario, pose, grip })
    }

    /// Apply `--uncertainty` (when given) over the file's `[uncertainty]`.
    pub fn with_uncertainty(mut self, flag: Option<&str>) -> Result<Self, Invalid> {
        apply_uncertainty(&mut self.scenario, flag)?;
        Ok(self)
    }
}

/// `--uncertainty friction=F,grip=G,mass=M`: replaces the scenario's
/// `[uncertainty]` table (keys left out are 0), validated by the same code
/// as the file's (DESIGN §5.8), so the two refuse alike.
pub fn apply_uncertainty(scenario: &mut Scenario, flag: Option<&str>) -> Result<(), Invalid> {
    let Some(flag) = flag else { return Ok(()) };
    let bad = |m: String| Invalid(format!("--uncertainty: {m}"));
    let mut u = UncertaintyFile::default();
    for part in flag.split(',').map(str::trim) {
        let Some((key, value)) = part.split_once('=') else {
            return Err(bad(format!(
                "\"{part}\" is not key=value; write e.g. friction=0.15,grip=0.1,mass=0.1"
            )));
        };
        let (key, value) = (key.trim(), value.trim());
        let slot = match key {
            "friction" => &mut u.friction,
            "grip" => &mut u.grip,
            "mass" => &mut u.mass,
            _ => {
                return Err(bad(format!(
                    "unknown key \"{key}\"; the keys are friction, grip and mass"
                )));
            }
        };
        if slot.is_some() {
            return Err(bad(format!("{key}: given twice")));
        }
        let x: f64 = value
            .parse()
            .map_err(|_| bad(format!("{key}: \"{value}\" is not a number")))?;
        *slot = Some(x);
    }
    let u = Uncertainty::from_file(&u, scenario.gravity.support()).map_err(|e| bad(e.to_string()))?;
    scenario.uncertainty = Some(u);
    Ok(())
}

/// The box as JSON: relative half-widths (`null` until one is set).
#[derive(Serialize)]
pub struct UncertaintyDoc {
    /// Every friction coefficient.
    pub friction: f64,
    /// The grip per finger.
    pub grip: f64,
    /// The mass.
    pub mass: f64,
}

impl From<&Uncertainty> for UncertaintyDoc {
    fn from(u: &Uncertainty) -> Self {
        Self {
            friction: u.friction,
            grip: u.grip,
            mass: u.mass,
        }
    }
}

/// Per field, the largest half-width (others as given) for which the box
/// holds at `pose` (DESIGN §3.7); `null` where none does.
#[derive(Serialize)]
pub struct LargestDoc {
    friction: Option<f64>,
    grip: Option<f64>,
    mass: Option<f64>,
}

impl LargestDoc {
    /// Solve each field at `pose` with nominal `grip`.
    pub fn new(s: &Scenario, pose: &Pose, grip: f64, u: &Uncertainty) -> Self {
        let f = |field| largest_holding_half_width(s, pose, grip, u, field);
        Self {
            friction: f(BoxField::Friction),
            grip: f(BoxField::Grip),
            mass: f(BoxField::Mass),
        }
    }

    /// "friction ≤ 0.123, grip ≤ 0.05, mass: none" for the fields set in
    /// `u` (every field when none is).
    pub fn describe(&self, u: &Uncertainty) -> String {
        let all = [
            (BoxField::Friction, self.friction),
            (BoxField::Grip, self.grip),
            (BoxField::Mass, self.mass),
        ];
        let parts: Vec<String> = all
            .iter()
            .filter(|(f, _)| u.is_zero() || u.get(*f) > 0.0)
            .map(|(f, x)| match x {
                Some(x) => format!("{} ≤ {x:.3}", f.name()),
                None => format!("{}: none", f.name()),
            })
            .collect();
        parts.join(", ")
    }
}

/// "friction ±15 %, grip ±10 %, mass ±10 %".
pub fn describe_box(u: &Uncertainty) -> String {
    format!(
        "friction ±{} %, grip ±{} %, mass ±{} %",
        pct(u.friction),
        pct(u.grip),
        pct(u.mass)
    )
}

/// A half-width in percent, without trailing zeros.
pub(crate) fn pct(x: f64) -> String {
    let p = (x * 1e3).round() / 10.0 + 0.0;
    format!("{p}")
}

/// `--pose` checked against the limits a scenario file's poses have
/// (`|X|, |Z| ≤ MAX_MM`, `|θ| ≤ MAX_DEG`), so the two refuse alike.
fn pose_arg(p: [f64; 3]) -> Result<Pose, Invalid> {
    use motioncone_core::scenario::{MAX_DEG, MAX_MM};
    let names = ["X", "Z", "θ"];
    for (k, (&x, name)) in p.iter().zip(names).enumerate() {
        let (max, unit) = if k == 2 { (MAX_DEG, "deg") } else { (MAX_MM, "mm") };
        if x.abs() > max {
            return Err(Invalid(format!(
                "--pose: {name} = {} {unit} is out of range [-{max}, {max}]",
                show_number(x)
            )));
        }
    }
    Ok(Pose::from_display(p))
}

/// The grip force (N per finger) to use: `--grip` if given and sensible,
/// else the scenario's. On a table the weight presses, so `--grip` is refused.
pub fn grip_for(scenario: &Scenario, grip: Option<f64>) -> Result<f64, Invalid> {
    match (grip, scenario.gravity.support()) {
        (Some(_), SupportKind::Table) => Err(Invalid(
            "--grip: this scenario pushes on a table, whose normal force is the object's weight".into(),
        )),
        (Some(g), SupportKind::Fingers) => match grip_refusal(g) {
            Some(reason) => Err(Invalid(format!("--grip: {reason}"))),
            None => Ok(g),
        },
        (None, _) => Ok(scenario.grasp.force),
    }
}

/// What a parameter box adds to the `cone` and `check` documents (DESIGN
/// §3.7); every field absent when no box is set.
#[derive(Serialize)]
pub struct BoxDoc {
    /// The parameter box, when one is set (DESIGN §3.7).
    #[serde(skip_serializing_if = "Option::is_none")]
    uncertainty: Option<UncertaintyDoc>,
    /// Whether the box holds the object (its weak corner does).
    #[serde(skip_serializing_if = "Option::is_none")]
    robust_holds: Option<bool>,
    /// The smallest nominal grip (N) at which the whole box holds.
    #[serde(skip_serializing_if = "Option::is_none")]
    robust_min_grip_to_hold: Option<f64>,
    /// When the box does not hold: per field the largest half-width that would.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub largest_holding_half_width: Option<LargestDoc>,
}

impl BoxDoc {
    /// The box of `s`'s scenario judged at its pose and grip by `robust`
    /// (the two corner grasps there), if a box is set.
    pub fn new(s: &Setup, robust: Option<&RobustGrasp>) -> Self {
        let u = s.scenario.uncertainty;
        Self {
            uncertainty: u.as_ref().map(UncertaintyDoc::from),
            robust_holds: robust.map(RobustGrasp::holds),
            robust_min_grip_to_hold: robust.map(RobustGrasp::min_grip_to_hold),
            largest_holding_half_width: match (u, robust) {
                (Some(u), Some(g)) if !g.holds() => Some(LargestDoc::new(&s.scenario, &s.pose, s.grip, &u)),
                _ => None,
            },
        }
    }

    /// The lines saying that the box's weak corner `g` cannot hold the
    /// object, so `what` (the robust cone, every robust cone) is empty, and
    /// the largest half-widths that would hold; each line after `indent`.
    /// On a `table` the weak corner (the lowest friction, the mass cancels)
    /// slides down the slope: no grip could help.
    pub fn weak_corner_lines(
        &self,
        u: &Uncertainty,
        g: &RobustGrasp,
        table: bool,
        what: &str,
        indent: &str,
    ) -> String {
        let largest = self.largest_holding_half_width.as_ref().map(|l| l.describe(u));
        let head = if table {
            "the box's weak corner (its lowest friction) lets the object slide down the slope".to_string()
        } else {
            format!(
                "the box's weak corner does not hold the object (it needs {:.3} N nominal)",
                g.min_grip_to_hold()
            )
        };
        format!(
            "{indent}{head}: {what} is empty;\n{indent}largest half-widths that hold: {}",
            largest.unwrap_or_default()
        )
    }
}

/// Print a serializable document as pretty JSON on stdout.
pub fn print_json<T: Serialize>(doc: &T) -> Result<(), Invalid> {
    let s = serde_json::to_string_pretty(doc)?;
    out!("{s}");
    Ok(())
}

/// Stdout could not be written. A closed pipe (`mcone … | head`) ends the
/// program quietly with success, as Unix tools do; any other failure is
/// reported.
pub fn stdout_failed(e: &std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    eprintln!("mcone: cannot write the output: {e}");
    std::process::exit(2);
}

/// A force in N as the summaries print it: two decimals from 1 N up (`45.00`),
/// and below that the six significant digits of messages (`0.001`), so a
/// small `--grip` never shows as `0.00`.
pub fn fmt_force(x: f64) -> String {
    if x.abs() >= 1.0 || x == 0.0 {
        format!("{x:.2}")
    } else {
        show_number(x)
    }
}

/// Three numbers, fixed width, for the tables.
pub fn fmt3(v: [f64; 3]) -> String {
    format!("{} {} {}", fmt_num(v[0]), fmt_num(v[1]), fmt_num(v[2]))
}

/// One number in nine characters: three decimals in the everyday range,
/// scientific notation for huge or tiny magnitudes (so `1e300` does not print
/// 300 digits), and never a negative zero.
pub fn fmt_num(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1e-3..1e6).contains(&a) {
        format!("{:>9.3}", (x * 1e3).round() / 1e3 + 0.0)
    } else {
        format!("{x:>9.2e}")
    }
}

/// Width of the name column of a table: the longest name, at least `min`.
pub fn name_width<'a>(names: impl IntoIterator<Item = &'a str>, min: usize) -> usize {
    names
        .into_iter()
        .map(|n| n.chars().count())
        .max()
        .unwrap_or(0)
        .max(min)
}

/// The index of `--pusher NAME` (the first pusher when not given), or a
/// refusal naming the pushers the file has.
pub fn pusher_index(s: &Scenario, name: Option<&str>) -> Result<usize, Invalid> {
    let Some(name) = name else { return Ok(0) };
    s.pushers.iter().position(|p| p.name == name).ok_or_else(|| {
        let names: Vec<&str> = s.pushers.iter().map(|p| p.name.as_str()).collect();
        Invalid(format!(
            "--pusher: no pusher \"{name}\" in {}; it has {}",
            s.source,
            names.join(", ")
        ))
    })
}
