//! `motioncone`: the interactive viewer (what `cargo run --release` opens),
//! on the T-shape regrasp by default or on the scenario file named on the
//! command line. `--help` and `--version` print and exit without opening a
//! window; a scenario the core refuses is reported as `file: field: reason`
//! on stderr with exit code 2 (as `mcone` does), also without a window.
//! `--view LINK` opens the state a shared link describes (the browser's URL
//! fragment; the viewer's *Copy link* gives it); with a file too, the link's
//! view applies to the file, unless the link carries its own scenario, which
//! then replaces the file (and the side panel says so).

use clap::Parser;
use std::path::PathBuf;
use std::process::ExitCode;

/// The motioncone viewer: motion cones in 3D, the wrench-space construction,
/// the grasp, and regrasp plans.
#[derive(Debug, Parser)]
#[command(name = "motioncone", version)]
struct Args {
    /// A scenario file (TOML, see assets/scenarios/) to open instead of the
    /// T-shape regrasp, or a run (JSON, as motioncone.mujoco writes it) to
    /// play on the Plan tab.
    scenario: Option<PathBuf>,
    /// Open this view: the web page's link after `#`, e.g.
    /// 'scenario=square-offset-low-friction&tab=wrench&step=3&grip=12'
    /// (keys the viewer cannot use are named in its side panel). With a
    /// SCENARIO, the view applies to it; a link that carries a scenario
    /// (scenario= or toml=) replaces it, and the side panel says so.
    #[arg(long, value_name = "LINK")]
    view: Option<String>,
}

/// The scenario (or run) named on the command line: its name and text once
/// the core has accepted it, or the core's `file: field: reason`.
fn scenario(path: &std::path::Path) -> Result<(String, String), String> {
    let (name, text) = motioncone_viewer::files::read_scenario(path).map_err(|e| e.to_string())?;
    if name.to_ascii_lowercase().ends_with(".json") {
        motioncone_core::control::RunFile::from_json(&text, &name).map_err(|e| e.to_string())?;
    } else {
        motioncone_core::Scenario::from_toml(&text, &name).map_err(|e| e.to_string())?;
    }
    Ok((name, text))
}

/// Where the desktop remembers that the tour's first-visit invitation was
/// dismissed, and the recent files of the Open window: `motioncone/` in the
/// user's configuration directory (`$XDG_CONFIG_HOME`, else `~/.config`;
/// `%APPDATA%` on Windows). `None` where there is none.
fn config_dir() -> Option<PathBuf> {
    let var = |k: &str| std::env::var_os(k).filter(|v| !v.is_empty()).map(PathBuf::from);
    let config = if cfg!(windows) {
        var("APPDATA")
    } else {
        var("XDG_CONFIG_HOME").or_else(|| var("HOME").map(|h| h.join(".config")))
    }?;
    Some(config.join("motioncone"))
}

fn main() -> ExitCode {
    let args = Args::parse();
    let start = match args.scenario.as_deref().map(scenario).transpose() {
        Ok(s) => s,
        Err(e) => {
            eprintln!("motioncone: {e}");
            return ExitCode::from(2);
        }
    };
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("motioncone")
            .with_inner_size([1500.0, 900.0])
            .with_drag_and_drop(true),
        ..Default::default()
    };
    let view = args.view;
    let run = eframe::run_native(
        "motioncone",
        options,
        Box::new(move |cc| {
            let mut app = motioncone_viewer::ViewerApp::new(cc);
            if let Some(dir) = config_dir() {
                app.tour.remember_in(dir.join("tour-invitation-dismissed"));
                app.open_window.remember_in(dir.join("recent-files"));
            }
            match (start, &view) {
                (Some((name, text)), Some(link)) => app.open_file_with_view(name, text, link),
                (Some((name, text)), None) => app.open_bytes(name, Ok(text.into_bytes())),
                (None, Some(link)) => app.open_link(link),
                (None, None) => {}
            }
            Ok(Box::new(app))
        }),
    );
    match run {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("motioncone: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::error::ErrorKind;

    #[test]
    fn help_and_version_are_printed_not_a_window() {
        // clap answers both before `main` would open a window.
        for (flag, kind) in [
            ("--help", ErrorKind::DisplayHelp),
            ("--version", ErrorKind::DisplayVersion),
        ] {
            let e = Args::try_parse_from(["motioncone", flag]).expect_err(flag);
            assert_eq!(e.kind(), kind, "{flag}");
        }
        let help = Args::try_parse_from(["motioncone", "--help"])
            .expect_err("help")
            .to_string();
        assert!(
            help.contains("[SCENARIO]") && help.contains("--view <LINK>"),
            "{help}"
        );
        let args = Args::try_parse_from(["motioncone", "--view", "tab=wrench&grip=12"]).expect("parses");
        assert_eq!(args.view.as_deref(), Some("tab=wrench&grip=12"));
    }

    #[test]
    fn a_scenario_argument_is_read_and_checked_by_the_core() {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios");
        let args = Args::try_parse_from(["motioncone", "rect.toml"]).expect("parses");
        assert_eq!(args.scenario, Some(PathBuf::from("rect.toml")));
        let (name, text) = scenario(&dir.join("rect-regrasp.toml")).expect("a shipped file loads");
        assert!(name.ends_with("rect-regrasp.toml") && text.contains("[object]"));
        let missing = scenario(&dir.join("no-such.toml")).expect_err("missing");
        assert!(missing.contains("no-such.toml: cannot read: "), "{missing}");
        let bad = std::env::temp_dir().join(format!("motioncone-bin-{}.toml", std::process::id()));
        let broken = text.replace("mass = 113", "mass = -1");
        assert_ne!(broken, text, "the test edits the mass");
        std::fs::write(&bad, broken).expect("write");
        let e = scenario(&bad).expect_err("negative mass");
        assert!(e.starts_with(&format!("{}: object.mass: ", bad.display())), "{e}");
    }

    /// A run (`.json`) is checked by the core's run reader, not as TOML.
    #[test]
    fn a_run_argument_is_checked_by_the_core_s_run_reader() {
        let runs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/runs");
        let (name, text) = scenario(&runs.join("ideal-square-low-weak-corner.json")).expect("a shipped run");
        assert!(name.ends_with(".json") && text.contains("\"motioncone.run\""));
        let bad = std::env::temp_dir().join(format!("motioncone-bin-{}.json", std::process::id()));
        std::fs::write(&bad, text.replace("\"version\":1", "\"version\":9")).expect("write");
        let e = scenario(&bad).expect_err("version 9");
        assert!(e.starts_with(&format!("{}: version: is 9", bad.display())), "{e}");
    }
}
