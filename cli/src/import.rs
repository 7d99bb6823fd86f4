//! `mcone import DRAWING` (DESIGN §6.10): a scenario skeleton from a CAD
//! drawing. The core reads the drawing's one closed outline and builds the
//! scenario and its text around it (`import::skeleton_from_drawing`, with
//! the viewer's templates' pushers and patch), as the viewer does for a
//! dropped drawing; here are the flags and where the text goes: stdout, or
//! `-o FILE`, which is never overwritten without `--force`.

use crate::{Invalid, Outcome};
use clap::Args;
use motioncone_core::Scenario;
use motioncone_core::import::{DEFAULT_TOLERANCE_MM, skeleton_from_drawing, tolerance_refusal};
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// `mcone import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The drawing: an SVG (.svg) or DXF (.dxf) file holding the part's
    /// outline as one closed shape.
    pub drawing: PathBuf,
    /// Write the scenario to FILE instead of stdout. An existing FILE is
    /// kept (exit 2) unless --force.
    #[arg(long, short = 'o', value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Overwrite FILE (--out) if it exists.
    #[arg(long, requires = "out")]
    pub force: bool,
    /// Flatten curves to within this distance, mm, in [0.0001, 10].
    #[arg(long, value_name = "MM", default_value_t = DEFAULT_TOLERANCE_MM, allow_negative_numbers = true)]
    pub tolerance: f64,
    /// The object's name (default: the drawing's file name without its
    /// extension).
    #[arg(long)]
    pub name: Option<String>,
}

/// Run `mcone import`.
pub fn run(a: &ImportArgs) -> Result<Outcome, Invalid> {
    if let Some(r) = tolerance_refusal(a.tolerance) {
        return Err(Invalid(format!("--tolerance: {r}")));
    }
    // Refused before any work: nothing overwrites a user's file unasked.
    if let Some(out) = &a.out
        && !a.force
        && out.exists()
    {
        return Err(exists(out));
    }
    let file = a.drawing.display().to_string();
    let bytes = std::fs::read(&a.drawing).map_err(|e| Invalid(format!("{file}: cannot read: {e}")))?;
    let made = skeleton_from_drawing(&file, &bytes, a.name.as_deref(), a.tolerance)?;
    // The skeleton loads by construction; checked so that a file `mcone`
    // would refuse is never written.
    let target = a
        .out
        .as_ref()
        .map_or_else(|| "stdout".into(), |p| p.display().to_string());
    Scenario::from_file(&made.file, &target)?;
    let (text, part) = (&made.text, &made.part);

    match &a.out {
        None => {
            if let Err(e) = std::io::stdout().write_all(text.as_bytes()) {
                crate::output::stdout_failed(&e);
            }
        }
        Some(out) => {
            write(out, text, a.force)?;
            out!(
                "wrote {}: {:?}, {} vertices, {} × {} mm, from {file}",
                out.display(),
                made.file.object.name,
                part.outline.len(),
                mm(part.size[0]),
                mm(part.size[1])
            );
        }
    }
    Ok(Outcome::Done)
}

fn mm(v: f64) -> String {
    motioncone_core::units::show_number(motioncone_core::units::round_to(v, 3))
}

/// The refusal of an output file that exists.
fn exists(out: &Path) -> Invalid {
    Invalid(format!(
        "{}: already exists; pass --force to overwrite it, or choose another -o",
        out.display()
    ))
}

/// `text` into `out`: created new (so a file that appeared since the check
/// is not overwritten either) unless `force`.
fn write(out: &Path, text: &str, force: bool) -> Result<(), Invalid> {
    let mut options = std::fs::OpenOptions::new();
    options.write(true);
    if force {
        options.create(true).truncate(true);
    } else {
        options.create_new(true);
    }
    let mut f = options.open(out).map_err(|e| {
        if e.kind() == std::io::ErrorKind::AlreadyExists {
            exists(out)
        } else {
            Invalid(format!("{}: cannot write: {e}", out.display()))
        }
    })?;
    f.write_all(text.as_bytes())
        .map_err(|e| Invalid(format!("{}: cannot write: {e}", out.display())))
}
