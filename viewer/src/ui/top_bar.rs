//! The top bar: the tabs first, so they never move; the scenario picker at a
//! fixed width; the File menu (Open…, Save as TOML…, the exports, each
//! confirmed on the status line); Undo and Redo; Glossary, Learn and Keys. In the narrow layout (`app::is_narrow`) the
//! drawer's *Controls* comes first and the picker, files, glossary and tour
//! fold into *Menu*. Also the other way files arrive: dropped on the window.

use crate::app::{Tab, ViewerApp};
use crate::command::Command;
use crate::ui::save_window::SaveKind;
use egui::RichText;
#[cfg(target_arch = "wasm32")]
use std::sync::Arc;

/// The wide top bar shows the app's name from this window width (points) up.
pub const TITLE_FROM: f32 = 1100.0;

/// Width of the scenario picker (points): fixed, so nothing after it moves
/// when the scenario's name changes length.
pub const PICKER_WIDTH: f32 = 190.0;

impl ViewerApp {
    /// The top bar of the wide layout: one row (the app's name first from
    /// [`TITLE_FROM`] points wide).
    pub(crate) fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            // Below 1100 points the name makes room for Keys (1024 points
            // is the narrowest wide layout).
            if ui.ctx().content_rect().width() >= TITLE_FROM {
                ui.label(RichText::new("motioncone").strong().size(18.0));
            }
            self.tab_buttons(ui);
            ui.separator();
            self.scenario_picker(ui);
            let file = if self.unsaved() { "File •" } else { "File" };
            ui.menu_button(file, |ui| self.file_items(ui))
                .response
                .on_hover_text("Open a scenario, save it as TOML, export the view or the plan.");
            self.undo_buttons(ui);
            ui.separator();
            self.help_buttons(ui);
            if let Some(s) = &self.status {
                ui.add(egui::Label::new(s.as_str()).truncate());
            }
        });
    }

    /// The top bar of the narrow layout (`app::is_narrow`): the drawer's
    /// *Controls*, the tabs, *Menu* (scenario, files, glossary, tour) and
    /// *Keys*, wrapped onto a second row when the window is too narrow for
    /// one; the status line below (always there, empty or not).
    pub(crate) fn top_bar_narrow(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.toggle_value(&mut self.controls_open, "Controls")
                .on_hover_text("Show or hide the controls and the grasp (key C).");
            self.tab_buttons(ui);
            ui.menu_button("Menu", |ui| {
                ui.label(RichText::new("Scenario").strong());
                let mut pick = self.doc.selected;
                for (i, (name, _)) in self.scenarios.iter().enumerate() {
                    ui.selectable_value(&mut pick, i, name);
                }
                self.pick_scenario(pick);
                ui.separator();
                ui.horizontal(|ui| self.undo_buttons(ui));
                self.file_items(ui);
                ui.separator();
                self.help_buttons(ui);
            })
            .response
            .on_hover_text("The scenario, Undo and Redo, the files, the glossary and the tour.");
            ui.toggle_value(&mut self.keys_help, "Keys")
                .on_hover_text("The keyboard shortcuts (key ?).");
        });
        if self.tour.invitation_due() {
            crate::tour::Tour::invitation_row(ui, &mut self.commands);
        }
        // Always a line, so nothing below moves when a status appears.
        ui.add(egui::Label::new(self.status.as_deref().unwrap_or(" ")).truncate());
    }

    /// The three tabs, first in the bar so they never move.
    fn tab_buttons(&mut self, ui: &mut egui::Ui) {
        ui.selectable_value(&mut self.doc.tab, Tab::TwistSpace, "Twist space")
            .on_hover_text("The motion cones: every twist each pusher can cause while it sticks.");
        ui.selectable_value(&mut self.doc.tab, Tab::WrenchSpace, "Wrench space")
            .on_hover_text("How a motion cone is built, step by step, from forces and friction.");
        ui.selectable_value(&mut self.doc.tab, Tab::Plan, "Plan")
            .on_hover_text("Plan a regrasp with T-RRT* over motion cones and play it back.");
    }

    /// The scenario picker, at a fixed width.
    fn scenario_picker(&mut self, ui: &mut egui::Ui) {
        let mut pick = self.doc.selected;
        egui::ComboBox::from_id_salt("scenario")
            .width(PICKER_WIDTH)
            .truncate()
            .selected_text(self.scenarios.get(pick).map_or("—", |s| s.0.as_str()))
            .show_ui(ui, |ui| {
                for (i, (name, _)) in self.scenarios.iter().enumerate() {
                    ui.selectable_value(&mut pick, i, name);
                }
            })
            .response
            .on_hover_text("The scenario: the shipped files, and any you opened or dropped on the window.");
        self.pick_scenario(pick);
    }

    /// Load the picker's scenario `pick` if it is not the one shown.
    fn pick_scenario(&mut self, pick: usize) {
        if pick != self.doc.selected
            && let Some((name, text)) = self.scenarios.get(pick).cloned()
        {
            self.doc.selected = pick;
            self.load(&name, &text);
        }
    }

    /// Undo and Redo, each enabled when it has a step to go to.
    fn undo_buttons(&mut self, ui: &mut egui::Ui) {
        let (undo, redo) = self.can_undo_redo();
        if ui
            .add_enabled(undo, egui::Button::new("Undo"))
            .on_hover_text("Undo the last change (Ctrl+Z)")
            .clicked()
        {
            self.undo();
        }
        if ui
            .add_enabled(redo, egui::Button::new("Redo"))
            .on_hover_text("Redo what Undo undid (Ctrl+Shift+Z)")
            .clicked()
        {
            self.redo();
        }
    }

    /// The File menu's items: Open…, Save as TOML…, the exports.
    fn file_items(&mut self, ui: &mut egui::Ui) {
        if self.unsaved() {
            ui.label(
                RichText::new(format!("• {}: unsaved edits", self.document_name()))
                    .color(crate::ui::twist_view::WARN),
            );
        }
        if ui
            .button("Open…")
            .on_hover_text("Open a scenario file (.toml); you can also drop one on the window.")
            .clicked()
        {
            self.open_dialog(ui.ctx());
        }
        if ui
            .button("Save as TOML…")
            .on_hover_text(
                "Save the scenario as edited, at the grip shown, as a file mcone reads. A file you opened \
                 keeps its comments; nothing is replaced without asking.",
            )
            .clicked()
        {
            self.save(ui.ctx(), SaveKind::Toml);
        }
        ui.separator();
        if ui
            .button("Export PNG")
            .on_hover_text("Save the window as a PNG image")
            .clicked()
        {
            self.save(ui.ctx(), SaveKind::Png);
        }
        if ui
            .add_enabled(self.plan.outcome.is_some(), egui::Button::new("Export plan JSON"))
            .on_hover_text("Save the plan in mcone plan --json's format")
            .on_disabled_hover_text("Plan a regrasp first (the Plan tab).")
            .clicked()
        {
            self.save(ui.ctx(), SaveKind::PlanJson);
        }
    }

    /// Glossary and Learn; in the wide bar also Keys.
    fn help_buttons(&mut self, ui: &mut egui::Ui) {
        ui.toggle_value(&mut self.glossary, "Glossary")
            .on_hover_text("What the words on screen mean: twist, wrench, motion cone, … (key G)");
        if ui
            .selectable_label(self.tour.step.is_some(), "Learn")
            .on_hover_text("A guided tour: what a motion cone is, in seven steps with one thing to try each.")
            .clicked()
        {
            let c = if self.tour.step.is_some() {
                Command::LeaveTour
            } else {
                Command::StartTour
            };
            self.commands.send(c);
        }
        if !crate::app::is_narrow(ui.ctx().content_rect().width()) {
            ui.toggle_value(&mut self.keys_help, "Keys")
                .on_hover_text("The keyboard shortcuts (key ?).");
        }
    }

    /// Open…: the system's dialog, or the browser's file picker.
    fn open_dialog(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            match self.dialogs.open_path() {
                Some(path) => self.open_path(&path),
                None if self.dialogs.unavailable() => {
                    self.open_window.open = true;
                    self.status = Some("no file dialog here: choose in the Open window".into());
                }
                None => {}
            }
        }
        // The browser's picker may open behind or after this frame, and a
        // cancelled one says nothing: say what is awaited.
        #[cfg(target_arch = "wasm32")]
        match crate::files::pick_in_browser(Arc::clone(&self.arrivals), ctx.clone()) {
            Ok(()) => {
                self.status = Some("Open…: choose a scenario .toml in the browser's file picker".into())
            }
            Err(e) => self.status = Some(format!("could not open the file picker: {e:?}")),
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

    pub(crate) fn take_screenshot(&mut self) {
        let image = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = image {
            self.screenshot_arrived(&image);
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
