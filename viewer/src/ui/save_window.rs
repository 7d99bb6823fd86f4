//! *Save as TOML…* and the exports where the desktop has no file dialog (no
//! XDG desktop portal): a window with the proposed path, which the user may
//! change, and — when a file is already there — a question before anything
//! is replaced. The system's dialog asks that itself; this window must too,
//! since a save that silently wrote over a user's file once lost their
//! comments and their work. Desktop only: the browser saves as downloads,
//! which never replace a file.

use std::path::PathBuf;

/// The window's title (Escape closes it, `ui::keys`).
pub const TITLE: &str = "Save";

pub use crate::export::SaveKind;

/// The Save window's state.
#[derive(Debug, Default)]
pub struct SaveWindow {
    /// The save waiting for a path; the window shows while there is one.
    pub kind: Option<SaveKind>,
    /// The path field.
    pub path: String,
    /// A file already at this path, waiting for *Replace* or another name.
    pub existing: Option<PathBuf>,
    /// Why the last attempt failed (the folder is missing, say).
    pub error: Option<String>,
}

/// What the user did in the window this frame.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SaveAnswer {
    /// Save `kind` to this path: nothing was there, or the user said Replace.
    Save(SaveKind, PathBuf),
    /// Closed or cancelled.
    Cancelled(SaveKind),
}

impl SaveWindow {
    /// Ask where to save `kind`, proposing `path`.
    pub fn ask(&mut self, kind: SaveKind, path: PathBuf) {
        self.kind = Some(kind);
        self.path = path.display().to_string();
        self.existing = None;
        self.error = None;
    }

    /// Whether the window is shown.
    pub fn is_open(&self) -> bool {
        self.kind.is_some()
    }

    /// Close it (Escape).
    pub fn close(&mut self) {
        self.kind = None;
        self.existing = None;
    }

    /// Show the window (while a save waits); the user's answer this frame.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<SaveAnswer> {
        let kind = self.kind?;
        let mut answer = None;
        let mut open = true;
        egui::Window::new(TITLE)
            .open(&mut open)
            .collapsible(false)
            .default_width(480.0)
            .default_pos(ctx.content_rect().center_top() + egui::vec2(-240.0, 60.0))
            .show(ctx, |ui| {
                ui.label(format!(
                    "{}: there is no file dialog here (it needs the XDG desktop portal). Save to:",
                    kind.what()
                ));
                let mut save = false;
                ui.horizontal(|ui| {
                    let label = ui.label("path:");
                    let field = ui
                        .add(egui::TextEdit::singleline(&mut self.path).desired_width(320.0))
                        .labelled_by(label.id);
                    if field.changed() {
                        self.existing = None;
                    }
                    let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
                    save = ui.button("Save").clicked() || enter;
                });
                let path = PathBuf::from(self.path.trim());
                if save && !self.path.trim().is_empty() {
                    if path.exists() {
                        self.existing = Some(path.clone());
                    } else {
                        answer = Some(SaveAnswer::Save(kind, path.clone()));
                    }
                }
                if let Some(e) = &self.error {
                    ui.colored_label(crate::ui::twist_view::WARN, e);
                }
                if let Some(existing) = self.existing.clone() {
                    ui.colored_label(
                        crate::ui::twist_view::WARN,
                        format!(
                            "{} already exists. Replace it? What it holds now will be lost.",
                            existing.display()
                        ),
                    );
                    ui.horizontal(|ui| {
                        if ui.button("Replace").clicked() {
                            answer = Some(SaveAnswer::Save(kind, existing.clone()));
                        }
                        if ui
                            .button("Keep it")
                            .on_hover_text("Choose another name")
                            .clicked()
                        {
                            self.existing = None;
                        }
                    });
                }
                if ui.button("Cancel").clicked() {
                    answer = Some(SaveAnswer::Cancelled(kind));
                }
            });
        if !open {
            answer = Some(SaveAnswer::Cancelled(kind));
        }
        if answer.is_some() {
            self.close();
        }
        answer
    }
}
