//! The viewer's one typeface: egui's Ubuntu Light for all text, the
//! proportional and the monospace families alike, with egui's few icons
//! after it. Installed by hand rather than by eframe's `default_fonts`,
//! which adds Hack as the monospace face: 309 KB of the browser's module
//! (DESIGN §7 budgets it at 6 MB) for the Keys window's key names alone.
//! `viewer/tests/fonts.rs` checks that every character the screens show
//! has a glyph.

use egui::{FontData, FontDefinitions, FontFamily, FontTweak};
use std::sync::Arc;

/// Install the fonts into `ctx` (once, at start).
pub fn install(ctx: &egui::Context) {
    ctx.set_fonts(definitions());
}

/// Ubuntu Light, then egui's icons (as egui's defaults scale them), for
/// both families.
pub fn definitions() -> FontDefinitions {
    let mut fonts = FontDefinitions::empty();
    fonts.font_data.insert(
        "Ubuntu-Light".to_owned(),
        Arc::new(FontData::from_static(epaint_default_fonts::UBUNTU_LIGHT)),
    );
    fonts.font_data.insert(
        "egui-icons".to_owned(),
        Arc::new(
            FontData::from_static(epaint_default_fonts::EGUI_ICONS).tweak(FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    let family = vec!["Ubuntu-Light".to_owned(), "egui-icons".to_owned()];
    fonts.families.insert(FontFamily::Proportional, family.clone());
    fonts.families.insert(FontFamily::Monospace, family);
    fonts
}
