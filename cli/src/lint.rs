//! `mcone lint`: check scenario files on their own (DESIGN §6.7). Each file
//! is validated as every subcommand validates it; a valid one gets a summary
//! of what was checked and the warnings of `core::lint`, things that are
//! legal but likely mistakes.

use crate::args::LintArgs;
use crate::output::print_json;
use crate::{Invalid, Outcome};
use motioncone_core::gravity::{PlaneCase, SupportKind};
use motioncone_core::lint::{Warning, lint};
use motioncone_core::units::{round_to, show_number};
use motioncone_core::{PusherShape, Scenario};
use serde::Serialize;

/// One file's verdict, as `--json` prints it.
#[derive(Serialize)]
struct FileDoc {
    file: String,
    /// `file: field: reason` when refused, as the other subcommands say it.
    error: Option<String>,
    /// What was checked, one line per part (object, grasp, gravity, pushers, task).
    checked: Vec<(String, String)>,
    warnings: Vec<WarningDoc>,
}

#[derive(Serialize)]
struct WarningDoc {
    field: String,
    reason: String,
}

/// `[x, z]` (m) in mm, as messages show it.
fn mm2(p: motioncone_core::spatial::Vec2) -> String {
    let mm = |x: f64| show_number(round_to(x * 1e3, 3));
    format!("[{}, {}]", mm(p.x), mm(p.y))
}

/// The grasp in words: the fingers, or the table a table scenario rests on.
fn grasp(s: &Scenario) -> String {
    let g = &s.grasp;
    let (f, mu) = (show_number(g.force), show_number(g.friction));
    match s.gravity.support() {
        SupportKind::Table => {
            format!("the table under the COM, pressed by {f} N of the weight, friction {mu}")
        }
        SupportKind::Fingers => format!(
            "{} at {} mm, {f} N each, friction {mu}, patch radius {} mm",
            if g.fingers == 1 {
                "1 finger".to_string()
            } else {
                format!("{} fingers", g.fingers)
            },
            mm2(g.at),
            show_number(g.patch_radius * 1e3)
        ),
    }
}

/// What was checked in `s`, part by part.
fn checked(s: &Scenario) -> Vec<(String, String)> {
    let o = &s.object;
    let plane = match s.gravity.plane {
        PlaneCase::Horizontal => "on a horizontal table".to_string(),
        PlaneCase::Inclined(a) => format!("on a table inclined {}°", show_number(a.to_degrees())),
        PlaneCase::Vertical => "held in the vertical plane".to_string(),
        PlaneCase::Tilted(a) => format!(
            "held in a plane tilted {}° from vertical",
            show_number(a.to_degrees())
        ),
    };
    let pushers: Vec<String> = s
        .pushers
        .iter()
        .map(|p| {
            let kind = match p.shape {
                PusherShape::Line(..) => "line",
                PusherShape::Point(_) => "point",
            };
            format!("{} ({kind}, friction {})", p.name, show_number(p.friction))
        })
        .collect();
    let pose = |q: &motioncone_core::Pose| {
        let d = q.to_display();
        format!(
            "[{}, {}, {}]",
            show_number(d[0]),
            show_number(d[1]),
            show_number(d[2])
        )
    };
    vec![
        (
            "object".into(),
            format!(
                "{}: {} vertices, {} g, COM {} mm",
                o.name,
                o.polygon.vertices().len(),
                show_number(o.mass * 1e3),
                mm2(o.com)
            ),
        ),
        ("grasp".into(), grasp(s)),
        (
            "gravity".into(),
            format!("{} m/s², {plane}", show_number(s.gravity.g)),
        ),
        (
            "pushers".into(),
            format!("{}: {}", pushers.len(), pushers.join(", ")),
        ),
        (
            "task".into(),
            format!(
                "from {} to {} (mm, mm, deg), within {}",
                pose(&s.task.start),
                pose(&s.task.goal),
                pose(&s.task.tolerance)
            ),
        ),
    ]
}

/// Lint every file; exit 2 if any is refused (warnings leave it 0).
pub fn run(a: &LintArgs) -> Result<Outcome, Invalid> {
    let mut docs = Vec::new();
    for path in &a.scenarios {
        let file = path.display().to_string();
        docs.push(match Scenario::load(path) {
            Ok(s) => FileDoc {
                file,
                error: None,
                checked: checked(&s),
                warnings: lint(&s)
                    .into_iter()
                    .map(|Warning { field, reason }| WarningDoc { field, reason })
                    .collect(),
            },
            Err(e) => FileDoc {
                file,
                error: Some(e.to_string()),
                checked: Vec::new(),
                warnings: Vec::new(),
            },
        });
    }
    let refused = docs.iter().filter(|d| d.error.is_some()).count();
    if a.json {
        print_json(&serde_json::json!({ "files": docs }))?;
    } else {
        for d in &docs {
            match &d.error {
                Some(e) => eprintln!("mcone: {e}"),
                None => {
                    out!("{}: valid", d.file);
                    for (part, what) in &d.checked {
                        out!("  {part:<8} {what}");
                    }
                    for w in &d.warnings {
                        out!("  warning: {}: {}", w.field, w.reason);
                    }
                }
            }
        }
        let warnings: usize = docs.iter().map(|d| d.warnings.len()).sum();
        if docs.len() > 1 {
            out!(
                "{} files: {} valid, {refused} refused, {warnings} warning(s)",
                docs.len(),
                docs.len() - refused
            );
        }
    }
    Ok(if refused > 0 {
        Outcome::Refused
    } else {
        Outcome::Done
    })
}
