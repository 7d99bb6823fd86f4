//! Scenarios arriving: a file's text or bytes (named on the command line,
//! opened, dropped, picked in the browser) loaded into the document, the
//! plan of the last one dropped, and an uncertainty box set before carried
//! over when the new file has none. Each arrival is one undo step, and its
//! origin is noted (`crate::origin`: the file it came from, for saving);
//! replacing a document with unsaved edits says they are one Undo away.
//! Also the ways files arrive: a path (a dialog's or the Open window's
//! answer) and files dropped on the window.

use super::ViewerApp;
use crate::model::Settings;
use crate::ui::plan_view::PlanView;
use std::path::PathBuf;
#[cfg(target_arch = "wasm32")]
use std::sync::Arc;

impl ViewerApp {
    /// Switch to scenario `text` named `name`; keeps the old one and reports
    /// the core's error when it is refused.
    pub fn load(&mut self, name: &str, text: &str) {
        self.load_from(name, text, None);
    }

    /// [`Self::load`] of a file read from `path` on disk, if it was.
    fn load_from(&mut self, name: &str, text: &str, path: Option<PathBuf>) {
        match Settings::from_toml(text, name) {
            Ok(s) => self.show_settings(s, true, text, path),
            Err(e) => {
                self.load_error = Some(e.to_string());
                self.refresh();
            }
        }
    }

    /// Show settings `s` of a scenario just read from `text` (from `path` on
    /// disk, if it was), dropping the plan of the last one. `carry`: keep the
    /// uncertainty box set before, when `s` has none (a file picked; a link
    /// carries its own box or none).
    pub(crate) fn show_settings(&mut self, mut s: Settings, carry: bool, text: &str, path: Option<PathBuf>) {
        let replaced = self.unsaved().then(|| self.document_name());
        self.origins.arrived(&s.source, text, path, &s);
        let kept = if carry {
            carry_box(&self.doc.settings, &mut s)
        } else {
            String::new()
        };
        let undo = replaced.map_or_else(String::new, |old| {
            format!("; your unsaved edits to {old} are one Undo away (Ctrl+Z)")
        });
        self.status.say(format!("loaded {}{kept}{undo}", s.source));
        self.last_good = s.clone();
        self.doc.settings = s;
        self.plan = PlanView::default();
        self.refusal = None;
        self.load_error = None;
        self.refresh();
    }

    /// A file's bytes (dropped, picked or named on the command line): load it
    /// as a scenario and add it to the picker. A drawing (`.svg`, `.dxf`)
    /// becomes a new scenario around its outline, as `mcone import` makes it.
    pub fn open_bytes(&mut self, name: String, bytes: Result<Vec<u8>, String>) {
        if is_drawing(&name) {
            return self.open_drawing(&name, bytes);
        }
        if name.to_ascii_lowercase().ends_with(".json") {
            return self.open_run(&name, bytes);
        }
        let text = bytes
            .map_err(|e| motioncone_core::ScenarioError::unreadable(&name, e))
            .and_then(|b| motioncone_core::scenario::text_of(&name, b));
        match text {
            Ok(text) => {
                self.load_from(&name, &text, disk_path(&name));
                if self.load_error.is_none() {
                    self.scenarios.push((name, text));
                    self.doc.selected = self.scenarios.len() - 1;
                }
            }
            Err(e) => self.load_error = Some(e.to_string()),
        }
    }

    /// A drawing's bytes: the core's scenario skeleton of its one closed
    /// outline (DESIGN §6.10, curves flattened to 0.05 mm), a new document
    /// named after the drawing (saving proposes `NAME.toml`, never the
    /// drawing), or the core's reason it cannot be one.
    fn open_drawing(&mut self, name: &str, bytes: Result<Vec<u8>, String>) {
        use motioncone_core::import::{DEFAULT_TOLERANCE_MM, skeleton_from_drawing};
        let drawing = name.rsplit(['/', '\\']).next().unwrap_or(name);
        let skeleton = bytes
            .map_err(|e| motioncone_core::ScenarioError::unreadable(drawing, e).to_string())
            .and_then(|b| {
                skeleton_from_drawing(drawing, &b, None, DEFAULT_TOLERANCE_MM).map_err(|e| e.to_string())
            });
        match skeleton {
            Ok(sk) => {
                let stem = drawing.rsplit_once('.').map_or(drawing, |(s, _)| s);
                let source = format!("{stem}.toml");
                self.load(&source, &sk.text);
                if self.load_error.is_none() {
                    self.scenarios.push((source, sk.text));
                    self.doc.selected = self.scenarios.len() - 1;
                    // A skeleton has placeholders and no file yet: unsaved.
                    self.origins.unsave(&self.doc.settings.source);
                    self.status.say(format!(
                        "made a scenario around the outline of {drawing}: its mass, grip and frictions are \
                         placeholders; File, Save as TOML… keeps it"
                    ));
                }
            }
            Err(e) => self.load_error = Some(e),
        }
    }

    /// Open the scenario file at `path` (a dialog's answer, the Open
    /// window's choice): added to the picker and the recent files, or the
    /// core's `file: field: reason`, shown in the Open window too while it
    /// is open (it stays open then).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn open_path(&mut self, path: &std::path::Path) {
        match crate::files::read_scenario(path) {
            Ok((name, text)) => self.open_bytes(name, Ok(text.into_bytes())),
            Err(e) => self.load_error = Some(e.to_string()),
        }
        if self.load_error.is_none() {
            self.open_window.opened(path);
            self.open_window.open = false;
            self.open_window.error = None;
        } else {
            self.open_window.error.clone_from(&self.load_error);
        }
    }

    /// Files dropped on the window: read now on the desktop; in the browser
    /// the read is asynchronous, so it lands in `arrivals` a frame or two
    /// later (as do files from the browser's Open… picker).
    pub(crate) fn take_dropped_files(&mut self, ctx: &egui::Context) {
        for f in ctx.input(|i| i.raw.dropped_files.clone()) {
            // On the desktop a dropped file has a path: its name is that path,
            // so it saves back to where it came from (`crate::origin`).
            let name = if cfg!(target_arch = "wasm32") || f.path().as_os_str().is_empty() {
                f.path()
                    .file_name()
                    .map_or("dropped file".into(), |n| n.to_string_lossy().into_owned())
            } else {
                f.path().display().to_string()
            };
            #[cfg(not(target_arch = "wasm32"))]
            self.open_bytes(name, f.bytes());
            #[cfg(target_arch = "wasm32")]
            {
                let (arrivals, ctx) = (Arc::clone(&self.arrivals), ctx.clone());
                wasm_bindgen_futures::spawn_local(async move {
                    let bytes = f.bytes_async().await;
                    if let Ok(mut a) = arrivals.lock() {
                        a.push((name, bytes));
                    }
                    ctx.request_repaint();
                });
            }
        }
        let arrived = self
            .arrivals
            .lock()
            .map(|mut a| std::mem::take(&mut *a))
            .unwrap_or_default();
        for (name, bytes) in arrived {
            self.open_bytes(name, bytes);
        }
    }
}

impl ViewerApp {
    /// A run file's bytes (`.json`): read by the core's strict reader, its
    /// scenario loaded (found beside the run file, in the working
    /// directory, or by name among the scenarios in the picker, the shipped
    /// ones included), and played on the Plan tab. A scenario whose hash is
    /// not the run's is shown with a warning, as `--replay` warns of plans.
    fn open_run(&mut self, name: &str, bytes: Result<Vec<u8>, String>) {
        use motioncone_core::control::RunFile;
        let run = bytes
            .map_err(|e| format!("{name}: cannot read: {e}"))
            .and_then(|b| String::from_utf8(b).map_err(|_| format!("{name}: not UTF-8 text")))
            .and_then(|text| RunFile::from_json(&text, name).map_err(|e| e.to_string()));
        let run = match run {
            Ok(r) => r,
            Err(e) => {
                self.load_error = Some(e);
                return;
            }
        };
        let wanted = run.scenario_file.clone();
        let base = wanted.rsplit(['/', '\\']).next().unwrap_or(&wanted).to_string();
        let beside = std::path::Path::new(name).parent().map(|d| d.join(&wanted));
        let on_disk = (!cfg!(target_arch = "wasm32"))
            .then(|| {
                beside
                    .into_iter()
                    .chain([PathBuf::from(&wanted)])
                    .find(|p| p.is_file())
            })
            .flatten();
        if let Some(path) = on_disk {
            let bytes = std::fs::read(&path).map_err(|e| e.to_string());
            self.open_bytes(path.display().to_string(), bytes);
        } else if let Some(k) =
            (self.scenarios.iter()).position(|(n, _)| n.rsplit(['/', '\\']).next() == Some(&base))
        {
            let (n, text) = self.scenarios[k].clone();
            self.doc.selected = k;
            self.load(&n, &text);
        } else {
            self.load_error = Some(format!(
                "{name}: scenario_file: \"{wanted}\" is neither beside the run file nor a scenario in the picker; \
                 open it first, then the run"
            ));
            return;
        }
        if self.load_error.is_some() {
            return;
        }
        let hash = motioncone_core::report::scenario_sha256(&self.doc.settings.file);
        let warning = (hash != run.scenario_hash).then(|| {
            format!(
                "{name}: scenario_hash: {} on screen is not the file the run was made on (it records {}): \
                 the paths may not match the pushers and the object shown",
                self.doc.settings.source, run.scenario_hash
            )
        });
        let Ok(scenario) = self.doc.settings.scenario() else {
            return;
        };
        let view = crate::ui::run_view::RunView::new(run, name, &scenario, warning);
        // File names, not paths: where the files live is not news, and a
        // status line must not depend on the folder it was opened from.
        let short = |p: &str| p.rsplit(['/', '\\']).next().unwrap_or(p).to_string();
        self.status.say(format!(
            "playing run {} on {}{}",
            short(name),
            short(&self.doc.settings.source),
            if view.warning.is_some() {
                " (see the warning on the Plan tab)"
            } else {
                ""
            }
        ));
        self.plan.run = Some(view);
        self.doc.tab = super::Tab::Plan;
        self.refresh();
    }
}

/// Whether `name` is a drawing the core imports rather than a scenario.
fn is_drawing(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    lower.ends_with(".svg") || lower.ends_with(".dxf")
}

/// The file on disk a scenario named `name` was read from: the names of
/// files opened, dropped or given on the command line are their paths. The
/// browser has no paths.
fn disk_path(name: &str) -> Option<PathBuf> {
    let path = PathBuf::from(name);
    (!cfg!(target_arch = "wasm32") && path.is_file()).then(|| std::path::absolute(&path).unwrap_or(path))
}

/// A box set before a scenario is loaded goes on with the new one, unless
/// the new file has a box of its own; what happened, for the status line
/// (empty when there was no box). A grip half-width the new scenario
/// refuses (on a table the grip is the weight) is dropped, and said.
fn carry_box(old: &Settings, new: &mut Settings) -> String {
    let Some(u) = old.file.uncertainty else {
        return String::new();
    };
    let parts = [u.friction, u.grip, u.mass].map(|h| h.unwrap_or(0.0));
    if parts.iter().all(|h| *h == 0.0) {
        return String::new();
    }
    if new.file.uncertainty.is_some() {
        return "; it has its own uncertainty box, which replaced the one set before".into();
    }
    new.file.uncertainty = Some(u);
    let mut dropped = "";
    if new.scenario().is_err() && u.grip.is_some_and(|g| g > 0.0) {
        new.file.uncertainty = Some(motioncone_core::scenario::UncertaintyFile { grip: None, ..u });
        dropped = " but its grip (the new scenario lies on a table)";
    }
    if new.scenario().is_err() {
        new.file.uncertainty = None;
        return "; the uncertainty box set before does not apply to it and was dropped".into();
    }
    let pc = |h: f64| format!("{:.0} %", h * 100.0);
    format!(
        "; kept the uncertainty box set before (± {} friction, ± {} grip, ± {} mass){dropped}",
        pc(parts[0]),
        pc(parts[1]),
        pc(parts[2])
    )
}
