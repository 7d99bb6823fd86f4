//! Command-line arguments of `mcone` (DESIGN §6). Units at this edge are the
//! paper's: mm, N, degrees; twists in mm/s, mm/s, deg/s.

use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// The command-line tool of motioncone: motion cones for prehensile pushing
/// (a gripper pushes the object it holds against fixed pushers). Cones, stick
/// checks, the 2000-push validation and regrasp plans; the scenario format,
/// units and signs are in docs/DESIGN.md.
#[derive(Debug, Parser)]
#[command(
    name = "mcone",
    version,
    about = "motion cones for prehensile pushing: cones, stick checks, validation and regrasp plans",
    long_about = None
)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Polyhedral and curved motion cones of every pusher at a pose.
    Cone(ConeArgs),
    /// Exact stick test, polyhedral membership and grip interval of twists.
    Check(CheckArgs),
    /// The in-silico 2000-push experiment: polyhedral (and refined) cone
    /// membership against the exact stick test.
    Validate(ValidateArgs),
    /// Plan an in-hand regrasp (T-RRT* over motion cones); exit 1 if none
    /// is found within the budget.
    Plan(PlanArgs),
    /// Run both planners over many seeds: the paper's Table II.
    Bench(BenchArgs),
    /// Check scenario files on their own, and warn of likely mistakes.
    ///
    /// Prints what was checked and warns about what is legal but likely a
    /// mistake: a pusher that never sticks, a goal no push heads toward, a
    /// grip far above the need. Exit 2 if any file is refused.
    Lint(LintArgs),
    /// Draw a figure as PNG or SVG: a cone slice at one ω, a plan in the
    /// grasp plane, or the validation scatter.
    #[command(subcommand)]
    Plot(PlotCommand),
    /// Make a scenario skeleton from a CAD drawing (SVG or DXF): its one
    /// closed outline in mm, three line pushers on its outer faces, the
    /// finger patch where there is most room.
    Import(crate::import::ImportArgs),
}

/// `mcone plot`: what to draw.
#[derive(Debug, Subcommand)]
pub enum PlotCommand {
    /// Every pusher's exact motion cone cut by the plane of one ω: the
    /// (Vx, Vz) twists that stick, and the polyhedral cone's boundary.
    Cone(PlotConeArgs),
    /// A regrasp plan in the grasp plane: the object's outline at the start,
    /// at each push's end and at the goal, the COM's path, the finger patch.
    Plan(PlotPlanArgs),
    /// The 2000-push experiment of `mcone validate` as a scatter: each push
    /// coloured by the exact test, filled when the polyhedral cone holds it.
    Validation(PlotValidationArgs),
}

/// Where a figure goes: `.png` or `.svg`, by the name's extension.
#[derive(Debug, Args)]
pub struct PlotOut {
    /// The figure to write: a `.png` or an `.svg` file.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: PathBuf,
}

/// `mcone plot cone`.
#[derive(Debug, Args)]
pub struct PlotConeArgs {
    #[command(flatten)]
    pub common: Common,
    /// The slice's ω, deg/s.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub omega: f64,
    /// Half the width of the (Vx, Vz) square drawn, mm/s.
    #[arg(long, default_value_t = 10.0, allow_negative_numbers = true)]
    pub range: f64,
    #[command(flatten)]
    pub out: PlotOut,
}

/// `mcone plot plan`.
#[derive(Debug, Args)]
pub struct PlotPlanArgs {
    /// Scenario file to plan (TOML); not with --plan.
    #[arg(required_unless_present = "plan", conflicts_with = "plan")]
    pub scenario: Option<PathBuf>,
    /// Draw a saved plan (`mcone plan --json`, the viewer's Export JSON),
    /// re-planned from what it records, instead of planning.
    #[arg(long, value_name = "PLAN_JSON", conflicts_with_all = ["grip", "seed", "iterations"])]
    pub plan: Option<PathBuf>,
    /// Grip force per finger in N (default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub grip: Option<f64>,
    /// Random seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub seed: u64,
    /// Iteration budget (the run is drawn whether or not it found a plan).
    #[arg(long, default_value_t = 20_000, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub iterations: usize,
    /// Print one JSON document on stdout: the file written, what it shows,
    /// and where its plot area is (pixels) and what it spans.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub out: PlotOut,
}

/// `mcone plot validation`.
#[derive(Debug, Args)]
pub struct PlotValidationArgs {
    #[command(flatten)]
    pub common: Common,
    /// Number of random pushes.
    #[arg(long, default_value_t = 2000, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub pushes: usize,
    /// Random seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub seed: u64,
    /// Pusher to validate (default: the first in the file).
    #[arg(long)]
    pub pusher: Option<String>,
    /// The plane of twist space to draw the pushes in.
    #[arg(long, value_enum, default_value_t = ScatterPlane::VxVz)]
    pub plane: ScatterPlane,
    #[command(flatten)]
    pub out: PlotOut,
}

/// Two axes of twist space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScatterPlane {
    /// Vx across, Vz up.
    VxVz,
    /// Vx across, ω up.
    VxW,
    /// Vz across, ω up.
    VzW,
}

/// `mcone lint`.
#[derive(Debug, Args)]
pub struct LintArgs {
    /// Scenario files (TOML; format in docs/DESIGN.md §5).
    #[arg(required = true)]
    pub scenarios: Vec<PathBuf>,
    /// Print one JSON document on stdout: every file with `error` (null when
    /// valid), `checked` and `warnings`.
    #[arg(long)]
    pub json: bool,
}

/// Options every subcommand shares.
#[derive(Debug, Args)]
pub struct Common {
    /// Scenario file (TOML; format in docs/DESIGN.md §5).
    pub scenario: PathBuf,
    /// Pose X,Z,TH in mm, mm, deg (default: the task's start). Write
    /// `--pose=-5,2,10` or `--pose -5,2,10`.
    #[arg(long, value_parser = triple, allow_hyphen_values = true)]
    pub pose: Option<[f64; 3]>,
    /// Grip force per finger in N (default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub grip: Option<f64>,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// `mcone cone`.
#[derive(Debug, Args)]
pub struct ConeArgs {
    #[command(flatten)]
    pub common: Common,
    /// Rays per curved face (the exact boundary), at least 2.
    #[arg(long, default_value_t = 16, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub samples: usize,
    /// Relative half-widths of the parameter box, as
    /// `friction=F,grip=G,mass=M` (each in [0, 0.9]; keys left out are 0):
    /// replaces the scenario's `[uncertainty]` table (docs/DESIGN.md §5.8)
    /// and adds the robust verdicts (§3.7).
    #[arg(long, value_name = "friction=F,grip=G,mass=M")]
    pub uncertainty: Option<String>,
}

/// `mcone check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    #[command(flatten)]
    pub common: Common,
    /// One twist VX,VZ,W in mm/s, mm/s, deg/s.
    #[arg(long, value_parser = triple, allow_hyphen_values = true, conflicts_with = "twists", required_unless_present = "twists")]
    pub twist: Option<[f64; 3]>,
    /// A file of twists, one `vx,vz,w` per line (mm/s, mm/s, deg/s),
    /// separated by commas or spaces (`np.savetxt` output reads); `#` starts
    /// a comment, and a first line of names (`vx,vz,w`) is a header.
    #[arg(long)]
    pub twists: Option<PathBuf>,
    /// Print CSV on stdout instead of a table: one row per pusher and
    /// twist, a header naming each column and its unit (DESIGN §6.2).
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// Relative half-widths of the parameter box, as
    /// `friction=F,grip=G,mass=M` (each in [0, 0.9]; keys left out are 0):
    /// replaces the scenario's `[uncertainty]` table (docs/DESIGN.md §5.8)
    /// and adds the robust verdicts (§3.7).
    #[arg(long, value_name = "friction=F,grip=G,mass=M")]
    pub uncertainty: Option<String>,
}

/// `mcone validate`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    #[command(flatten)]
    pub common: Common,
    /// Number of random pushes.
    #[arg(long, default_value_t = 2000, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub pushes: usize,
    /// Random seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub seed: u64,
    /// Pusher to validate (default: the first in the file).
    #[arg(long)]
    pub pusher: Option<String>,
    /// Also classify with the refined cone of K exact rays per facet; repeat
    /// or list (`--refine 1,2,4,8`).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub refine: Vec<usize>,
}

/// The planner's options of `mcone plan`.
#[derive(Debug, Args)]
pub struct PlannerArgs {
    /// Scenario file (TOML; format in docs/DESIGN.md §5); not with --replay,
    /// which takes the scenario recorded in the plan.
    #[arg(required_unless_present = "replay", conflicts_with = "replay")]
    pub scenario: Option<PathBuf>,
    /// Grip force per finger in N (default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub grip: Option<f64>,
    /// Wall-clock budget per plan, ms.
    #[arg(long, default_value_t = 1000, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub budget_ms: u64,
    /// Iteration budget per plan.
    #[arg(long, default_value_t = 20_000, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub iterations: usize,
    /// Use the rejection-check baseline instead of motion cones.
    #[arg(long)]
    pub baseline: bool,
    /// Random twists around the wanted one the baseline tries when the
    /// wanted twist slips, keeping the closest that sticks (default 32; 0 is
    /// the paper's rejection check). Recorded as settings.rejection_samples.
    #[arg(long, value_name = "N", requires = "baseline", allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub baseline_samples: Option<usize>,
    /// Keep improving until the plan costs at most this (0.1 per step with
    /// one pusher, 1 per switch); default: take the first plan.
    #[arg(long, allow_negative_numbers = true)]
    pub cost_threshold: Option<f64>,
}

/// `mcone plan`.
#[derive(Debug, Args)]
pub struct PlanArgs {
    #[command(flatten)]
    pub planner: PlannerArgs,
    /// Random seed.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub seed: u64,
    /// Include the whole tree (nodes and edges) in the JSON.
    #[arg(long)]
    pub tree: bool,
    /// Re-plan a plan saved with `mcone plan --json` (or the viewer's Export
    /// JSON) from the scenario and settings it records, and report whether
    /// the result is identical: exit 0 if it is, 1 if not.
    #[arg(long, value_name = "PLAN_JSON", conflicts_with_all = ["grip", "seed", "baseline", "baseline_samples", "iterations", "cost_threshold", "budget_ms"])]
    pub replay: Option<PathBuf>,
    /// Write the plan as timed waypoints to this CSV file: the gripper in the
    /// frame of the pusher it pushes against, and the object in the grasp,
    /// ten per plan edge unless --rate and --speed say otherwise
    /// (docs/DESIGN.md §6.6).
    #[arg(long, value_name = "FILE")]
    pub trajectory: Option<PathBuf>,
    /// The trajectory's rows per second of plan time, the robot's own
    /// controller rate: rows at t = k/HZ, plus each push's first and last
    /// pose. In (0, 10000]; default 10 (ten per edge when edges last 1 s).
    #[arg(long, value_name = "HZ", requires = "trajectory", allow_negative_numbers = true, value_parser = rate)]
    pub rate: Option<f64>,
    /// Drive the plan at this speed in the planner's metric, mm/s of
    /// (X, Z, θ·L) with L the characteristic length (docs/DESIGN.md §4):
    /// each edge lasts its length over the speed. In [0.001, 10000];
    /// without it every edge lasts 1 s.
    #[arg(long, value_name = "MM_PER_S", requires = "trajectory", allow_negative_numbers = true, value_parser = speed)]
    pub speed: Option<f64>,
    /// Relative half-widths of the parameter box, as
    /// `friction=F,grip=G,mass=M` (each in [0, 0.9]; keys left out are 0):
    /// replaces the scenario's `[uncertainty]` table (docs/DESIGN.md §5.8).
    /// Exit 2 if the box cannot hold the object at the start.
    #[arg(long, value_name = "friction=F,grip=G,mass=M", conflicts_with = "replay")]
    pub uncertainty: Option<String>,
    /// Plan robustly: every push sticks for every friction, grip and mass in
    /// the box (--uncertainty, or the scenario's `[uncertainty]` table) at
    /// every point the planner checks it (docs/DESIGN.md §3.7, §4).
    #[arg(long, conflicts_with = "replay")]
    pub robust: bool,
    /// Plan with certain pushes only: wherever the planner checks that a
    /// push sticks, sticking must also be its only consistent outcome (no
    /// riding along with the fingers, sliding or pivoting on the pusher;
    /// docs/DESIGN.md §3.8). Recorded in the report's settings.
    #[arg(long, conflicts_with = "replay")]
    pub certain: bool,
    /// Replay the plan's edges at their check points under N parameter sets
    /// drawn uniformly in the box (seeded by --seed) with the exact stick
    /// test, and report how many slip.
    #[arg(long, value_name = "N", conflicts_with = "replay", allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub monte_carlo: Option<usize>,
    /// Plan from this start instead of the file's task.start: X,Z,TH in mm,
    /// mm, deg (write `--start=-5,2,10` for a negative first value). The
    /// report records it, and `--replay` plans with it again.
    #[arg(long, value_name = "X,Z,TH", value_parser = triple, allow_hyphen_values = true, conflicts_with = "replay")]
    pub start: Option<[f64; 3]>,
    /// Plan to this goal instead of the file's task.goal: X,Z,TH in mm, mm,
    /// deg. Recorded and replayed like --start.
    #[arg(long, value_name = "X,Z,TH", value_parser = triple, allow_hyphen_values = true, conflicts_with = "replay")]
    pub goal: Option<[f64; 3]>,
    /// Say why the task may not be planned, in the cones' terms (which
    /// pushers stick at the start and the goal, which wanted directions no
    /// cone holds, whether the closest node is one push from the goal),
    /// also when a plan is found. Without it the diagnosis comes only with
    /// NO PLAN (exit 1).
    #[arg(long, conflicts_with = "replay")]
    pub diagnose: bool,
    /// Print one JSON document on stdout instead of a summary.
    #[arg(long)]
    pub json: bool,
}

/// `mcone bench`.
#[derive(Debug, Args)]
pub struct BenchArgs {
    /// Scenario files to plan.
    #[arg(required = true)]
    pub scenarios: Vec<PathBuf>,
    /// Seeds 0..N per planner.
    #[arg(long, default_value_t = 25, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub seeds: u64,
    /// Wall-clock budget per plan, ms.
    #[arg(long, default_value_t = 1000, allow_negative_numbers = true, value_parser = whole::<u64>)]
    pub budget_ms: u64,
    /// Random twists around the wanted one the rejection-check baseline
    /// tries when the wanted twist slips, keeping the closest that sticks.
    /// 0 is the paper's rejection check: a sample whose push slips is refused.
    #[arg(long, value_name = "N", default_value_t = 32, allow_negative_numbers = true, value_parser = whole::<usize>)]
    pub baseline_samples: usize,
    /// Print one JSON document on stdout instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Parse a whole number `≥ 0` (a seed, a count, a budget). A negative one
/// reaches this parser (`allow_negative_numbers`), so it is refused for what
/// it is instead of being taken for a flag; clap prints `invalid value '-1'
/// for '--seed <SEED>': …` and exits 2.
pub fn whole<T: std::str::FromStr>(s: &str) -> Result<T, String> {
    let t = s.trim();
    if t.starts_with('-') {
        return Err(format!(
            "a whole number 0 or greater is needed, not the negative {t}"
        ));
    }
    t.parse()
        .map_err(|_| format!("\"{t}\" is not a whole number 0 or greater (nor too large)"))
}

/// Parse a number and check it with `refusal` (the core's range check).
fn checked(s: &str, refusal: fn(f64) -> Option<String>) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("\"{}\" is not a number", s.trim()))?;
    refusal(x).map_or(Ok(x), Err)
}

/// `--rate`: a trajectory rate in Hz (`trajectory::rate_refusal`).
pub fn rate(s: &str) -> Result<f64, String> {
    checked(s, motioncone_core::trajectory::rate_refusal)
}

/// `--speed`: a speed in mm/s (`trajectory::speed_refusal`).
pub fn speed(s: &str) -> Result<f64, String> {
    checked(s, motioncone_core::trajectory::speed_refusal)
}

/// Parse `a,b,c` into three finite numbers.
pub fn triple(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("expected three comma-separated numbers, got \"{s}\""));
    }
    let mut out = [0.0; 3];
    for (o, p) in out.iter_mut().zip(&parts) {
        let x: f64 = p.parse().map_err(|_| format!("\"{p}\" is not a number"))?;
        if !x.is_finite() {
            return Err(format!("\"{p}\" is not finite"));
        }
        *o = x;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::triple;

    #[test]
    fn triples_parse_and_refuse() {
        assert_eq!(triple("-5, 2.5,1e1"), Ok([-5.0, 2.5, 10.0]));
        assert!(triple("1,2").is_err());
        assert!(triple("1,2,x").is_err());
        assert!(triple("1,2,nan").is_err());
    }

    #[test]
    fn whole_numbers_parse_and_negative_ones_are_named() {
        assert_eq!(super::whole::<u64>("7"), Ok(7));
        assert_eq!(
            super::whole::<u64>("-1"),
            Err("a whole number 0 or greater is needed, not the negative -1".to_string())
        );
        assert!(super::whole::<usize>("1.5").is_err());
    }
}
