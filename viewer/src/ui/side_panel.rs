//! The side panel: file refusals, the physical controls and the object's
//! (a refused edit's reason under its control), the configuration, and what holds the object
//! — the same sentence the twist view's banner shows (`verdict`).

use super::twist_view::WARN;
use super::{controls, object_controls};
use crate::app::{Tab, ViewerApp};
use crate::model::GraspState;
use crate::verdict::verdict;
use egui::{Color32, RichText};
use motioncone_core::gravity::SupportKind;

impl ViewerApp {
    pub(crate) fn side_panel(&mut self, ui: &mut egui::Ui) {
        self.link_notes_ui(ui);
        if let Some(e) = &self.load_error {
            ui.colored_label(WARN, format!("Refused file: {e}"));
            ui.separator();
        }
        if let Some(r) = self.refusal.as_ref().filter(|r| r.control.is_none()) {
            ui.colored_label(
                WARN,
                format!("Refused, kept the last valid settings: {}", r.error),
            );
            ui.separator();
        }
        let table_force = self
            .model()
            .filter(|m| m.support == SupportKind::Table)
            .map(|m| m.grip);
        let mut control = controls::physics(ui, &mut self.doc.settings, self.refusal.as_ref(), table_force);
        ui.separator();
        if let Some(c) = object_controls::outline(ui, &mut self.doc.settings, self.refusal.as_ref()) {
            control = Some(c);
        }
        let mut changed = control.is_some();
        ui.separator();
        let task = self.model().map(|m| m.scenario.task);
        // On the Plan tab the pictures follow the playback, not q: the
        // controls say so rather than show a pose that is not displayed.
        let playing = self.doc.tab == Tab::Plan && self.plan.frame().is_some();
        if let Some(t) = task {
            ui.add_enabled_ui(!playing, |ui| {
                changed |= controls::pose(
                    ui,
                    &mut self.doc.settings,
                    t.start.to_display(),
                    t.goal.to_display(),
                );
            });
            if playing {
                ui.label("The Plan tab shows the plan's playback; q applies on the other tabs.");
            }
        }
        if let Some(m) = self.model() {
            ui.separator();
            let v = verdict(m);
            let color = if v.ok { Color32::from_gray(30) } else { WARN };
            ui.label(RichText::new(&v.headline).color(color).strong());
            if m.state != GraspState::Holds || m.support == SupportKind::Table {
                ui.label(RichText::new(&v.detail).color(color));
            }
        }
        // Last, so nothing above it moves (the top bar has no room at 1024 pt).
        ui.separator();
        self.copy_link_button(ui);
        if changed {
            self.edited();
            // A refusal of this edit is shown under the control that made it.
            if let Some(r) = &mut self.refusal {
                r.control = control;
            }
        }
    }
}
