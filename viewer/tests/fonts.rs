//! The viewer's one face (`viewer/src/fonts.rs`, Ubuntu Light without
//! eframe's default Hack) has a glyph for every character the screens
//! show: each tab, the Plan tab with a plan, the windows (Glossary, Keys,
//! Curved faces, Validation), the tour's steps and a played run. A missing
//! glyph would draw as a box.

use egui::FontId;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;

mod common;

/// Every character of the labels and values on screen that the
/// proportional face cannot draw, with a text it is in.
fn missing(h: &Harness<'_, ViewerApp>, seen: &mut Vec<(char, String)>) {
    let font = FontId::proportional(14.0);
    for text in common::texts(h) {
        for c in text.chars().filter(|c| !c.is_whitespace()) {
            if !h.ctx.fonts_mut(|f| f.has_glyph(&font, c)) && !seen.iter().any(|(s, _)| *s == c) {
                seen.push((c, text.clone()));
            }
        }
    }
}

#[test]
fn every_character_on_screen_has_a_glyph() {
    let mut h = common::harness_at([1280.0, 800.0]);
    let mut seen = Vec::new();
    let mut texts = 0;
    // Steps, not `run`: the Plan tab's tree keeps growing in after a plan.
    let mut look = |h: &mut Harness<'_, ViewerApp>, seen: &mut Vec<(char, String)>| {
        h.run_steps(6);
        texts += common::texts(h).len();
        missing(h, seen);
    };
    look(&mut h, &mut seen);
    // The Plan tab first: a search with the windows below open would run
    // a frame at a time behind them.
    h.get_by_label("Plan").click();
    look(&mut h, &mut seen);
    h.get_by_label("Plan regrasp").click();
    common::step_until_planned(&mut h);
    h.state_mut().plan.playing = false;
    look(&mut h, &mut seen);
    h.get_by_label("Wrench space").click();
    look(&mut h, &mut seen);
    h.get_by_label("Twist space").click();
    look(&mut h, &mut seen);
    for window in ["Curved faces", "Validation: 2000 pushes", "Glossary", "Keys"] {
        h.get_by_label(window).click();
        look(&mut h, &mut seen);
    }
    // The tour, step by step.
    h.get_by_label("Learn").click();
    look(&mut h, &mut seen);
    for _ in 0..6 {
        h.get_by_label("Next step").click();
        look(&mut h, &mut seen);
    }
    // A run (the ideal world's fixture) on the Plan tab.
    let run = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/fixtures/runs/ideal-square-low-weak-corner.json"
    );
    let bytes = std::fs::read(run).expect("the fixture");
    h.state_mut().open_bytes(run.to_string(), Ok(bytes));
    if let Some(r) = h.state_mut().plan.run.as_mut() {
        r.playing = false;
    }
    look(&mut h, &mut seen);
    assert!(texts > 500, "only {texts} texts looked at");
    assert!(seen.is_empty(), "no glyph for {seen:?}");
    // The check can fail: the arrow → was only in Hack, which is gone.
    assert!(!h.ctx.fonts_mut(|f| f.has_glyph(&FontId::proportional(14.0), '→')));
}
