//! The top bar: the tabs first, so they never move; the scenario picker at a
//! fixed width; the File menu (Open…, Save as TOML…, the exports, each
//! confirmed on the status line); Undo and Redo; Glossary, Learn and Keys;
//! the status line. In the narrow layout (`app::is_narrow`) the drawer's
//! *Controls* comes first and the picker, files, glossary and tour fold
//! into *Menu*.
//!
//! A panel, not the app: it reads the document and what the app shows
//! ([`Bar`]), edits the document's tab in place, and asks for everything
//! else with a [`Command`].

use super::narrow::is_narrow;
use crate::command::{Command, Commands, SaveKind, Window};
use crate::document::{Document, Tab};
use egui::RichText;

/// The wide top bar shows the app's name from this window width (points) up.
pub const TITLE_FROM: f32 = 1100.0;

/// Width of the scenario picker (points): fixed, so nothing after it moves
/// when the scenario's name changes length.
pub const PICKER_WIDTH: f32 = 190.0;

/// The narrow layout's status line wraps onto at most this many rows, so
/// that a phone, where nothing hovers, shows a message whole; a longer one
/// is elided, its whole text on hover.
pub const STATUS_ROWS: usize = 3;

/// What the top bar shows of the app.
#[derive(Debug, Clone, Copy)]
pub struct Bar<'a> {
    /// The scenario picker's entries, `(name, TOML)`.
    pub scenarios: &'a [(String, String)],
    /// The document's name while it holds edits that no file has.
    pub unsaved: Option<&'a str>,
    /// Whether Undo and Redo have a step to go to.
    pub undo_redo: (bool, bool),
    /// There is a plan to export.
    pub has_plan: bool,
    /// The tour runs.
    pub touring: bool,
    /// The glossary is open.
    pub glossary: bool,
    /// The Keys window is open.
    pub keys_help: bool,
    /// The controls drawer is open (narrow layout).
    pub controls_open: bool,
    /// The status line's message.
    pub status: Option<&'a str>,
}

/// The top bar of the wide layout: one row (the app's name first from
/// [`TITLE_FROM`] points wide), the status line last in it.
pub fn wide(ui: &mut egui::Ui, doc: &mut Document, bar: &Bar<'_>, out: &mut Commands) {
    ui.horizontal(|ui| {
        // Below 1100 points the name makes room for Keys (1024 points
        // is the narrowest wide layout).
        if ui.ctx().content_rect().width() >= TITLE_FROM {
            ui.label(RichText::new("motioncone").strong().size(18.0));
        }
        tab_buttons(ui, doc);
        ui.separator();
        scenario_picker(ui, doc.selected, bar, out);
        let file = if bar.unsaved.is_some() { "File •" } else { "File" };
        ui.menu_button(file, |ui| file_items(ui, bar, out))
            .response
            .on_hover_text("Open a scenario, save it as TOML, export the view or the plan.");
        undo_buttons(ui, bar, out);
        ui.separator();
        help_buttons(ui, bar, out);
        if let Some(s) = bar.status {
            status_line(ui, s, 1);
        }
    });
}

/// The top bar of the narrow layout (`app::is_narrow`): the drawer's
/// *Controls*, the tabs, *Menu* (scenario, files, glossary, tour) and
/// *Keys*, wrapped onto a second row when the window is too narrow for
/// one. The app puts the tour's invitation and [`narrow_status`] below it.
pub fn narrow(ui: &mut egui::Ui, doc: &mut Document, bar: &Bar<'_>, out: &mut Commands) {
    ui.horizontal_wrapped(|ui| {
        let mut open = bar.controls_open;
        if ui
            .toggle_value(&mut open, "Controls")
            .on_hover_text("Show or hide the controls and the grasp (key C).")
            .changed()
        {
            out.send(Command::Show(Window::Controls, open));
        }
        tab_buttons(ui, doc);
        ui.menu_button("Menu", |ui| {
            ui.label(RichText::new("Scenario").strong());
            let mut pick = doc.selected;
            for (i, (name, _)) in bar.scenarios.iter().enumerate() {
                ui.selectable_value(&mut pick, i, name);
            }
            if pick != doc.selected {
                out.send(Command::PickScenario(pick));
            }
            ui.separator();
            ui.horizontal(|ui| undo_buttons(ui, bar, out));
            file_items(ui, bar, out);
            ui.separator();
            help_buttons(ui, bar, out);
        })
        .response
        .on_hover_text("The scenario, Undo and Redo, the files, the glossary and the tour.");
        keys_toggle(ui, bar, out);
    });
}

/// The narrow layout's status line, under the bar: always at least one
/// row, so nothing below moves when a message appears; a long message
/// wraps onto up to [`STATUS_ROWS`] rows.
pub fn narrow_status(ui: &mut egui::Ui, status: Option<&str>) {
    status_line(ui, status.unwrap_or(" "), STATUS_ROWS);
}

/// `text` on at most `rows` rows of the width left in `ui`, elided past the
/// last row, with the whole text on hover when it is elided.
pub fn status_line(ui: &mut egui::Ui, text: &str, rows: usize) -> egui::Response {
    let mut job = egui::text::LayoutJob::single_section(
        text.to_string(),
        egui::TextFormat::simple(
            egui::TextStyle::Body.resolve(ui.style()),
            ui.visuals().text_color(),
        ),
    );
    // One row is elided at the last character that fits; more rows break
    // at spaces, else at punctuation (a path's `/`), else anywhere.
    job.wrap = egui::text::TextWrapping {
        max_width: ui.available_width(),
        max_rows: rows,
        break_anywhere: rows == 1,
        overflow_character: Some('…'),
    };
    let galley = ui.fonts_mut(|f| f.layout_job(job));
    // An elided label shows its whole text on hover (egui's `Label`).
    ui.add(egui::Label::new(galley))
}

/// The three tabs, first in the bar so they never move.
fn tab_buttons(ui: &mut egui::Ui, doc: &mut Document) {
    ui.selectable_value(&mut doc.tab, Tab::TwistSpace, "Twist space")
        .on_hover_text("The motion cones: every twist each pusher can cause while it sticks.");
    ui.selectable_value(&mut doc.tab, Tab::WrenchSpace, "Wrench space")
        .on_hover_text("How a motion cone is built, step by step, from forces and friction.");
    ui.selectable_value(&mut doc.tab, Tab::Plan, "Plan")
        .on_hover_text("Plan a regrasp with T-RRT* over motion cones and play it back.");
}

/// The scenario picker, at a fixed width.
fn scenario_picker(ui: &mut egui::Ui, selected: usize, bar: &Bar<'_>, out: &mut Commands) {
    let mut pick = selected;
    // `width` is the box's least width: a long name (a file dropped from a
    // deep folder is named by its path) would widen it and push the rest
    // of the bar, the status line first, off the window. At most as wide,
    // the name is elided.
    ui.scope(|ui| {
        ui.set_max_width(PICKER_WIDTH);
        egui::ComboBox::from_id_salt("scenario")
            .width(PICKER_WIDTH)
            .truncate()
            .selected_text(bar.scenarios.get(pick).map_or("—", |s| s.0.as_str()))
            .show_ui(ui, |ui| {
                for (i, (name, _)) in bar.scenarios.iter().enumerate() {
                    ui.selectable_value(&mut pick, i, name);
                }
            })
            .response
            .on_hover_text("The scenario: the shipped files, and any you opened or dropped on the window.");
    });
    if pick != selected {
        out.send(Command::PickScenario(pick));
    }
}

/// Undo and Redo, each enabled when it has a step to go to.
fn undo_buttons(ui: &mut egui::Ui, bar: &Bar<'_>, out: &mut Commands) {
    let (undo, redo) = bar.undo_redo;
    if ui
        .add_enabled(undo, egui::Button::new("Undo"))
        .on_hover_text("Undo the last change (Ctrl+Z)")
        .clicked()
    {
        out.send(Command::Undo);
    }
    if ui
        .add_enabled(redo, egui::Button::new("Redo"))
        .on_hover_text("Redo what Undo undid (Ctrl+Shift+Z)")
        .clicked()
    {
        out.send(Command::Redo);
    }
}

/// The File menu's items: Open…, Save as TOML…, the exports.
fn file_items(ui: &mut egui::Ui, bar: &Bar<'_>, out: &mut Commands) {
    if let Some(name) = bar.unsaved {
        ui.label(RichText::new(format!("• {name}: unsaved edits")).color(crate::ui::twist_view::WARN));
    }
    if ui
        .button("Open…")
        .on_hover_text("Open a scenario file (.toml); you can also drop one on the window.")
        .clicked()
    {
        out.send(Command::OpenFile);
    }
    if ui
        .button("Save as TOML…")
        .on_hover_text(
            "Save the scenario as edited, at the grip shown, as a file mcone reads. A file you opened \
             keeps its comments; nothing is replaced without asking.",
        )
        .clicked()
    {
        out.send(Command::Save(SaveKind::Toml));
    }
    ui.separator();
    if ui
        .button("Export PNG")
        .on_hover_text("Save the window as a PNG image")
        .clicked()
    {
        out.send(Command::Save(SaveKind::Png));
    }
    if ui
        .add_enabled(bar.has_plan, egui::Button::new("Export plan JSON"))
        .on_hover_text("Save the plan in mcone plan --json's format")
        .on_disabled_hover_text("Plan a regrasp first (the Plan tab).")
        .clicked()
    {
        out.send(Command::Save(SaveKind::PlanJson));
    }
}

/// Glossary and Learn; in the wide bar also Keys.
fn help_buttons(ui: &mut egui::Ui, bar: &Bar<'_>, out: &mut Commands) {
    let mut glossary = bar.glossary;
    if ui
        .toggle_value(&mut glossary, "Glossary")
        .on_hover_text("What the words on screen mean: twist, wrench, motion cone, … (key G)")
        .changed()
    {
        out.send(Command::Show(Window::Glossary, glossary));
    }
    if ui
        .selectable_label(bar.touring, "Learn")
        .on_hover_text("A guided tour: what a motion cone is, in seven steps with one thing to try each.")
        .clicked()
    {
        out.send(if bar.touring {
            Command::LeaveTour
        } else {
            Command::StartTour
        });
    }
    if !is_narrow(ui.ctx().content_rect().width()) {
        keys_toggle(ui, bar, out);
    }
}

/// *Keys*: the shortcuts' window.
fn keys_toggle(ui: &mut egui::Ui, bar: &Bar<'_>, out: &mut Commands) {
    let mut keys = bar.keys_help;
    if ui
        .toggle_value(&mut keys, "Keys")
        .on_hover_text("The keyboard shortcuts (key ?).")
        .changed()
    {
        out.send(Command::Show(Window::Keys, keys));
    }
}
