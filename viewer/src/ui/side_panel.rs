//! The side panel: the last link's notes, file refusals, the physical
//! controls and the object's (a refused edit's reason under its control),
//! the configuration, what holds the object — the same sentence the twist
//! view's banner shows (`verdict`) — and *Copy link*.
//!
//! A panel, not the app: it reads the model and what the app holds for it
//! ([`Side`]), its controls edit the document's settings in place, and it
//! asks the app to validate them ([`Command::Edited`]) and for the rest
//! with a [`Command`].

use super::twist_view::WARN;
use super::{controls, object_controls, share};
use crate::command::{Command, Commands};
use crate::document::{Document, Tab};
use crate::model::{GraspState, Model};
use crate::verdict::verdict;
use controls::Refusal;
use egui::{Color32, RichText};
use motioncone_core::gravity::SupportKind;

/// What the side panel shows of the app.
#[derive(Debug, Clone, Copy)]
pub struct Side<'a> {
    /// The model shown, if the settings have one.
    pub model: Option<&'a Model>,
    /// The last edit the core refused, until the next edit.
    pub refusal: Option<&'a Refusal>,
    /// Why the last file could not be loaded.
    pub load_error: Option<&'a str>,
    /// What the last link could not set.
    pub link_notes: &'a [String],
    /// The Plan tab plays a plan back, so the pictures do not show q.
    pub playing: bool,
}

/// The side panel, top to bottom.
pub fn show(ui: &mut egui::Ui, doc: &mut Document, side: &Side<'_>, out: &mut Commands) {
    share::link_notes(ui, side.link_notes, out);
    if let Some(e) = side.load_error {
        ui.colored_label(WARN, format!("Refused file: {e}"));
        ui.separator();
    }
    if let Some(r) = side.refusal.filter(|r| r.control.is_none()) {
        ui.colored_label(
            WARN,
            format!("Refused, kept the last valid settings: {}", r.error),
        );
        ui.separator();
    }
    let table_force = side
        .model
        .filter(|m| m.support == SupportKind::Table)
        .map(|m| m.grip);
    let mut control = controls::physics(ui, &mut doc.settings, side.refusal, table_force);
    ui.separator();
    if let Some(c) = object_controls::outline(ui, &mut doc.settings, side.refusal) {
        control = Some(c);
    }
    let mut changed = control.is_some();
    ui.separator();
    let task = side.model.map(|m| m.scenario.task);
    // On the Plan tab the pictures follow the playback, not q: the
    // controls say so rather than show a pose that is not displayed.
    let playing = doc.tab == Tab::Plan && side.playing;
    if let Some(t) = task {
        ui.add_enabled_ui(!playing, |ui| {
            changed |= controls::pose(ui, &mut doc.settings, t.start.to_display(), t.goal.to_display());
        });
        if playing {
            ui.label("The Plan tab shows the plan's playback; q applies on the other tabs.");
        }
    }
    if let Some(m) = side.model {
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
    share::copy_link_button(ui, out);
    if changed {
        // A refusal of this edit is shown under the control that made it.
        out.send(Command::Edited { control });
    }
}
