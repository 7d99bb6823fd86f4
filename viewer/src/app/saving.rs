//! Saving without losing anything (the File menu's *Save as TOML…*,
//! *Export PNG*, *Export plan JSON*): each asks where — the system's dialog,
//! which asks before it replaces a file, or where the desktop has none the
//! Save window (`ui::save_window`), which asks too — proposing the file the
//! document came from or a new name (`crate::origin`); a scenario saved over
//! the text it was read from keeps that text's comments and layout
//! (`motioncone_core::scenario::update_toml`). The window's title and the
//! File menu say while the document has unsaved edits.

use super::ViewerApp;
use crate::ui::save_window::SaveKind;
use std::sync::Arc;

impl ViewerApp {
    /// Whether the document holds edits that no file has.
    pub fn unsaved(&self) -> bool {
        self.origins.unsaved(&self.doc.settings)
    }

    /// The path *Save as TOML…* would propose, in `dir` unless the document
    /// has a file of its own (`crate::origin`).
    pub fn origins_proposal(&self, dir: &std::path::Path) -> std::path::PathBuf {
        self.origins.proposal(&self.doc.settings, dir)
    }

    /// What messages call the document: its file's name, else its source.
    pub(crate) fn document_name(&self) -> String {
        self.origins.name(&self.doc.settings)
    }

    /// The window's title: the document's file, and whether it has unsaved edits.
    pub fn title(&self) -> String {
        self.origins.title(&self.doc.settings)
    }

    /// Put the title on the window (or the browser's tab) when it changed.
    pub(crate) fn sync_title(&mut self, ctx: &egui::Context) {
        let title = self.title();
        if self.shown_title.as_deref() == Some(title.as_str()) {
            return;
        }
        #[cfg(not(target_arch = "wasm32"))]
        ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
        #[cfg(target_arch = "wasm32")]
        {
            let _ = ctx;
            if let Some(d) = web_sys::window().and_then(|w| w.document()) {
                d.set_title(&title);
            }
        }
        self.shown_title = Some(title);
    }

    /// The File menu's *Save as TOML…* / *Export PNG* / *Export plan JSON*:
    /// ask where, then save.
    pub(crate) fn save(&mut self, ctx: &egui::Context, kind: SaveKind) {
        if kind == SaveKind::PlanJson && self.plan.report().is_none() {
            return;
        }
        let dir = std::env::current_dir().unwrap_or_default();
        let proposal = match kind {
            SaveKind::Toml => self.origins.proposal(&self.doc.settings, &dir),
            SaveKind::Png => dir.join("motioncone-view.png"),
            SaveKind::PlanJson => dir.join("motioncone-plan.json"),
        };
        #[cfg(not(target_arch = "wasm32"))]
        match self.dialogs.save_path(&proposal, kind.extension()) {
            Some(path) => {
                self.save_to(ctx, kind, path);
            }
            None if self.dialogs.unavailable() => {
                self.save_window.ask(kind, proposal);
                self.status
                    .say(format!("{}: choose where in the Save window", kind.what()));
            }
            None => self.status.say(format!("{} cancelled", kind.what())),
        }
        #[cfg(target_arch = "wasm32")]
        {
            let name = proposal
                .file_name()
                .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
            self.save_to(ctx, kind, name);
        }
    }

    /// The Save window's answer (desktop without a portal).
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) fn save_window_ui(&mut self, ctx: &egui::Context) {
        use crate::ui::save_window::SaveAnswer;
        match self.save_window.show(ctx) {
            Some(SaveAnswer::Save(kind, path)) => {
                // A write that failed (no such folder) asks again, saying why.
                if let Some(why) = self.save_to(ctx, kind, path.clone()) {
                    self.save_window.ask(kind, path);
                    self.save_window.error = Some(why);
                }
            }
            Some(SaveAnswer::Cancelled(kind)) => self.status.say(format!("{} cancelled", kind.what())),
            None => {}
        }
    }

    /// Save `kind` at `target`, a path the user chose (desktop) or a
    /// download's name (browser); the status line says where, or why not,
    /// which is also returned.
    #[cfg(not(target_arch = "wasm32"))]
    fn save_to(&mut self, ctx: &egui::Context, kind: SaveKind, target: std::path::PathBuf) -> Option<String> {
        let written = match kind {
            SaveKind::Toml => {
                let (text, file) = self.toml_text();
                let written = crate::export::write_file(&target, Ok(text.clone().into_bytes()));
                if written.is_ok() {
                    self.saved_as(&target, text, file);
                }
                written
            }
            SaveKind::Png => {
                self.take_png(ctx, target);
                return None;
            }
            SaveKind::PlanJson => {
                let bytes = self.plan.report().map_or_else(
                    || Err("there is no plan".to_string()),
                    |r| crate::export::json_bytes(&r),
                );
                crate::export::write_file(&target, bytes)
            }
        };
        let failed = written.as_ref().err().cloned();
        self.status.say(written.unwrap_or_else(|why| why));
        failed
    }

    #[cfg(target_arch = "wasm32")]
    fn save_to(&mut self, ctx: &egui::Context, kind: SaveKind, target: String) {
        match kind {
            SaveKind::Toml => {
                let (text, _) = self.toml_text();
                self.status
                    .say(crate::export::download(&target, Ok(text.into_bytes())));
            }
            SaveKind::Png => self.take_png(ctx, target),
            SaveKind::PlanJson => {
                let bytes = self.plan.report().map_or_else(
                    || Err("there is no plan".to_string()),
                    |r| crate::export::json_bytes(&r),
                );
                self.status.say(crate::export::download(&target, bytes));
            }
        }
    }

    /// The scenario as edited, as TOML: written over the text it came from
    /// (its comments kept) when it has one, else fresh.
    fn toml_text(&self) -> (String, motioncone_core::scenario::ScenarioFile) {
        let file = self.doc.settings.to_file();
        let text = match self
            .origins
            .get(&self.doc.settings.source)
            .and_then(|o| o.text.as_deref())
        {
            Some(original) => motioncone_core::scenario::update_toml(original, &file),
            None => file.to_toml(),
        };
        (text, file)
    }

    /// The document was saved to `path` as `text`: that file is now its own,
    /// and the picker's entry for it reads the new text.
    #[cfg(not(target_arch = "wasm32"))]
    fn saved_as(
        &mut self,
        path: &std::path::Path,
        text: String,
        file: motioncone_core::scenario::ScenarioFile,
    ) {
        let source = self.doc.settings.source.clone();
        if let Some(entry) = self.scenarios.iter_mut().find(|(n, _)| *n == source)
            && !crate::assets::SCENARIOS.iter().any(|(n, _)| *n == source)
        {
            entry.1.clone_from(&text);
        }
        self.origins.saved(&source, path, text, file);
    }

    /// Export PNG once its place is known: take the screenshot, written when
    /// it arrives ([`ViewerApp::screenshot_arrived`]).
    #[cfg(not(target_arch = "wasm32"))]
    fn take_png(&mut self, ctx: &egui::Context, target: std::path::PathBuf) {
        self.png_target = Some(target);
        self.request_screenshot(ctx);
    }

    #[cfg(target_arch = "wasm32")]
    fn take_png(&mut self, ctx: &egui::Context, target: String) {
        self.png_target = Some(target);
        self.request_screenshot(ctx);
    }

    fn request_screenshot(&mut self, ctx: &egui::Context) {
        self.status.say("Export PNG: taking the screenshot…");
        let slot = Arc::clone(&self.screenshot);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
        // The screenshot is taken at the end of the next frame: ask for it
        // now, not at the next mouse move.
        ctx.request_repaint();
    }

    /// A screenshot has arrived: write it where Export PNG was told to, and
    /// say so on the status line.
    pub fn screenshot_arrived(&mut self, image: &egui::ColorImage) {
        let Some(target) = self.png_target.take() else {
            return;
        };
        let bytes = crate::export::png_bytes(image);
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.status
                .say(crate::export::write_file(&target, bytes).unwrap_or_else(|why| why));
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.status.say(crate::export::download(&target, bytes));
        }
    }

    /// A screenshot the last frame asked for (Export PNG) has arrived: save it.
    pub(crate) fn take_screenshot(&mut self) {
        let image = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = image {
            self.screenshot_arrived(&image);
        }
    }
}
