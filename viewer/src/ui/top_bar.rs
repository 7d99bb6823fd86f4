//! The top bar: the tabs first, so they never move; the scenario picker at a
//! fixed width; Open…; the exports, each confirmed on the status line. Also
//! the other way files arrive: dropped on the window.

use crate::app::{Tab, ViewerApp};
use egui::RichText;
use std::sync::Arc;

/// Width of the scenario picker (points): fixed, so nothing after it moves
/// when the scenario's name changes length.
pub const PICKER_WIDTH: f32 = 190.0;

impl ViewerApp {
    pub(crate) fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("motioncone").strong().size(18.0));
            ui.selectable_value(&mut self.tab, Tab::TwistSpace, "Twist space")
                .on_hover_text("The motion cones: every twist each pusher can cause while it sticks.");
            ui.selectable_value(&mut self.tab, Tab::WrenchSpace, "Wrench space")
                .on_hover_text("How a motion cone is built, step by step, from forces and friction.");
            ui.selectable_value(&mut self.tab, Tab::Plan, "Plan")
                .on_hover_text("Plan a regrasp with T-RRT* over motion cones and play it back.");
            ui.separator();
            let mut pick = self.selected;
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
                .on_hover_text(
                    "The scenario: the shipped files, and any you opened or dropped on the window.",
                );
            if pick != self.selected
                && let Some((name, text)) = self.scenarios.get(pick).cloned()
            {
                self.selected = pick;
                self.load(&name, &text);
            }
            if ui
                .button("Open…")
                .on_hover_text("Open a scenario file (.toml); you can also drop one on the window.")
                .clicked()
            {
                self.open_dialog(ui.ctx());
            }
            ui.separator();
            if ui
                .button("Export PNG")
                .on_hover_text("Save the window as a PNG image")
                .clicked()
            {
                self.export_png(ui.ctx());
            }
            if ui
                .add_enabled(self.plan.outcome.is_some(), egui::Button::new("Export plan JSON"))
                .on_hover_text("Save the plan in mcone plan --json's format")
                .on_disabled_hover_text("Plan a regrasp first (the Plan tab).")
                .clicked()
            {
                self.export_json();
            }
            ui.separator();
            ui.toggle_value(&mut self.glossary, "Glossary")
                .on_hover_text("What the words on screen mean: twist, wrench, motion cone, …");
            if ui
                .selectable_label(self.tour.step.is_some(), "Learn")
                .on_hover_text(
                    "A guided tour: what a motion cone is, in seven steps with one thing to try each.",
                )
                .clicked()
            {
                if self.tour.step.is_some() {
                    self.leave_tour();
                } else {
                    self.start_tour();
                }
            }
            if let Some(s) = &self.status {
                ui.add(egui::Label::new(s.as_str()).truncate());
            }
        });
    }

    /// Open…: the system's dialog, or the browser's file picker.
    fn open_dialog(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            match self.dialogs.open_path() {
                Some(path) => match crate::files::read_scenario(&path) {
                    Ok((name, text)) => self.open_bytes(name, Ok(text.into_bytes())),
                    Err(e) => self.load_error = Some(e.to_string()),
                },
                None if self.dialogs.unavailable() => {
                    self.status = Some(
                        "no file dialog here (it needs xdg-desktop-portal): drop a .toml on the window, or \
                         name it on the command line"
                            .into(),
                    );
                }
                None => {}
            }
        }
        #[cfg(target_arch = "wasm32")]
        if let Err(e) = crate::files::pick_in_browser(Arc::clone(&self.arrivals), ctx.clone()) {
            self.status = Some(format!("could not open the file picker: {e:?}"));
        }
    }

    /// Export PNG: ask where (desktop), then take the screenshot; it is
    /// written when it arrives ([`ViewerApp::screenshot_arrived`]).
    fn export_png(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        let target = self.dialogs.save_path("motioncone-view.png", "png");
        #[cfg(target_arch = "wasm32")]
        let target = Some("motioncone-view.png".to_string());
        let Some(target) = target else {
            self.status = Some("Export PNG cancelled".into());
            return;
        };
        self.png_target = Some(target);
        self.status = Some("Export PNG: taking the screenshot…".into());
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

    /// Export plan JSON: ask where (desktop) and write, or download.
    fn export_json(&mut self) {
        let Some(report) = self.plan.report() else { return };
        let bytes = crate::export::json_bytes(&report);
        #[cfg(not(target_arch = "wasm32"))]
        {
            self.status = Some(match self.dialogs.save_path("motioncone-plan.json", "json") {
                Some(path) => crate::export::write_file(&path, bytes),
                None => "Export plan JSON cancelled".into(),
            });
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.status = Some(crate::export::download("motioncone-plan.json", bytes));
        }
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
            self.status = Some(crate::export::write_file(&target, bytes));
        }
        #[cfg(target_arch = "wasm32")]
        {
            self.status = Some(crate::export::download(&target, bytes));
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
            let name = f
                .path()
                .file_name()
                .map_or("dropped file".into(), |n| n.to_string_lossy().into_owned());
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
