//! The side panel's part of sharing: the notes naming what the last link
//! could not set, and *Copy link*. Applying a link and keeping the
//! browser's address equal to the screen are the app's (`app/links.rs`);
//! parsing and writing links are [`crate::link`]'s.

use crate::command::{Command, Commands};

/// The notes of the last link, at the top of the side panel, with a
/// *dismiss* that asks the app to forget them.
pub fn link_notes(ui: &mut egui::Ui, notes: &[String], out: &mut Commands) {
    if notes.is_empty() {
        return;
    }
    for n in notes {
        ui.colored_label(crate::ui::twist_view::WARN, format!("Link: {n}"));
    }
    if ui.small_button("dismiss").clicked() {
        out.send(Command::DismissLinkNotes);
    }
    ui.separator();
}

/// The side panel's *Copy link* (at its foot): the app puts the page's
/// address (browser) or the `--view` string (desktop) on the clipboard,
/// and says so on the status line.
pub fn copy_link_button(ui: &mut egui::Ui, out: &mut Commands) {
    let tip = if cfg!(target_arch = "wasm32") {
        "Copy the address of this page: it opens exactly what is on screen."
    } else {
        "Copy the link to what is on screen: `motioncone --view '…'` opens it, and so does the web \
         page's address with it after #."
    };
    if ui.button("Copy link").on_hover_text(tip).clicked() {
        out.send(Command::CopyLink);
    }
}
