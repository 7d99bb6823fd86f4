//! *Open…* where the desktop has no file dialog (no XDG desktop portal): a
//! window with a path field, the working directory's `.toml` files and the
//! recent files, each a click away. The recent files are kept in a file the
//! viewer binary names ([`OpenWindow::remember_in`], beside the tour's
//! memory). Desktop only: the browser always has its file picker.

use egui::RichText;
use std::path::{Path, PathBuf};

/// The window's title (Escape closes it, `ui::keys`).
pub const TITLE: &str = "Open a scenario";

/// How many recent files are kept.
const RECENT: usize = 8;

/// How many of the working directory's files are listed.
const LISTED: usize = 40;

/// The Open window's state.
#[derive(Debug, Default)]
pub struct OpenWindow {
    /// The window is shown.
    pub open: bool,
    /// The path field.
    pub path: String,
    /// Why the last file chosen here could not be opened.
    pub error: Option<String>,
    /// The working directory and its `.toml` files, read when the window
    /// opens (not once a frame).
    here: Option<(PathBuf, Vec<PathBuf>)>,
    recent: Vec<PathBuf>,
    remembered_in: Option<PathBuf>,
}

impl OpenWindow {
    /// Keep the recent files in `file` (one path per line), reading the
    /// ones it holds.
    pub fn remember_in(&mut self, file: PathBuf) {
        if let Ok(text) = std::fs::read_to_string(&file) {
            self.recent = text
                .lines()
                .filter(|l| !l.is_empty())
                .map(PathBuf::from)
                .collect();
            self.recent.truncate(RECENT);
        }
        self.remembered_in = Some(file);
    }

    /// The recent files, the newest first.
    pub fn recent(&self) -> &[PathBuf] {
        &self.recent
    }

    /// `path` was opened: it goes first in the recent files (and their file).
    pub fn opened(&mut self, path: &Path) {
        let path = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
        self.recent.retain(|p| *p != path);
        self.recent.insert(0, path);
        self.recent.truncate(RECENT);
        if let Some(file) = &self.remembered_in {
            let text: String = self.recent.iter().map(|p| format!("{}\n", p.display())).collect();
            // Remembering is a convenience: a read-only config dir costs
            // nothing but the list.
            let _ = file.parent().map(std::fs::create_dir_all);
            let _ = std::fs::write(file, text);
        }
    }

    /// Show the window (when open); the file chosen in it this frame.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<PathBuf> {
        let mut chosen = None;
        let mut open = self.open;
        egui::Window::new(TITLE)
            .open(&mut open)
            .collapsible(false)
            .default_width(460.0)
            .default_pos(ctx.content_rect().center_top() + egui::vec2(-230.0, 60.0))
            .show(ctx, |ui| {
                ui.label(
                    "There is no file dialog here (it needs the XDG desktop portal). Type a path, or pick a \
                     file below; you can also drop a .toml (or an .svg or .dxf drawing, or a run's .json) on the window.",
                );
                ui.horizontal(|ui| {
                    let label = ui.label("path:");
                    let field = ui
                        .add(
                            egui::TextEdit::singleline(&mut self.path)
                                .hint_text("path/to/scenario.toml")
                                .desired_width(300.0),
                        )
                        .labelled_by(label.id);
                    let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                    if (ui.button("Open").clicked() || enter) && !self.path.trim().is_empty() {
                        chosen = Some(PathBuf::from(self.path.trim()));
                    }
                });
                if let Some(e) = &self.error {
                    ui.colored_label(crate::ui::twist_view::WARN, e);
                }
                let (cwd, here) = self.here.get_or_insert_with(|| {
                    let cwd = std::env::current_dir().unwrap_or_default();
                    let files = toml_files(&cwd);
                    (cwd, files)
                });
                egui::ScrollArea::vertical().max_height(320.0).show(ui, |ui| {
                    ui.label(RichText::new(format!("In {}", cwd.display())).strong());
                    if here.is_empty() {
                        ui.label("no .toml, .svg, .dxf or .json files");
                    }
                    for p in here.iter().cloned() {
                        let name = p
                            .file_name()
                            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
                        if ui.link(name).clicked() {
                            chosen = Some(p);
                        }
                    }
                    ui.label(RichText::new("Recent").strong());
                    if self.recent.is_empty() {
                        ui.label("none yet");
                    }
                    for p in &self.recent {
                        if ui.link(p.display().to_string()).clicked() {
                            chosen = Some(p.clone());
                        }
                    }
                });
            });
        self.open = open;
        if !self.open {
            // Read again next time: files come and go.
            self.here = None;
        }
        chosen
    }
}

/// The `.toml` files in `dir`, sorted by name (at most `LISTED`).
pub fn toml_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.is_file()
                        && p.extension()
                            .is_some_and(|e| ["toml", "svg", "dxf", "json"].iter().any(|x| e == *x))
                })
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files.truncate(LISTED);
    files
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    #[test]
    fn recent_files_are_kept_newest_first_without_repeats() {
        let dir = std::env::temp_dir().join(format!("motioncone-recent-{}", std::process::id()));
        let memory = dir.join("recent-files");
        let mut w = OpenWindow::default();
        w.remember_in(memory.clone());
        for k in 0..10 {
            w.opened(&dir.join(format!("{k}.toml")));
        }
        w.opened(&dir.join("3.toml"));
        assert_eq!(w.recent().len(), RECENT);
        assert_eq!(w.recent()[0], dir.join("3.toml"));
        assert_eq!(w.recent()[1], dir.join("9.toml"));
        let mut again = OpenWindow::default();
        again.remember_in(memory);
        assert_eq!(again.recent(), w.recent(), "read back from the file");
    }

    #[test]
    fn the_working_directory_s_toml_files_are_listed_by_name() {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../assets/scenarios");
        let files = toml_files(Path::new(dir));
        assert!(files.len() >= 7);
        assert!(files.windows(2).all(|w| w[0] < w[1]));
        assert!(files.iter().all(|p| p.extension().unwrap() == "toml"));
    }
}
