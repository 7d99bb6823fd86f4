//! The status line (`ui::top_bar::status_line`, `app/status.rs`): a long
//! message is never cut off — at 1280×800, at 2 pixels per point and on a
//! phone (390×844) it stays inside the window, on one row elided in the
//! wide top bar and wrapped onto up to three rows on the phone, and its
//! whole text shows on hover when it is elided — and a message belongs to
//! the action that made it: it stays while frames go by and goes at the
//! user's next action.

use egui::Rect;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::command::Command;
use motioncone_viewer::document::Tab;

mod common;

fn harness_at(size: [f32; 2], ppp: f32) -> Harness<'static, ViewerApp> {
    let mut h = Harness::builder()
        .with_size(size)
        .with_pixels_per_point(ppp)
        .build_eframe(|cc| ViewerApp::new(cc));
    h.run();
    h
}

/// Every node whose text is exactly `text`, with its rectangle (a label's
/// text runs, one per wrapped row, left out).
fn shown(h: &Harness<'_, ViewerApp>, text: &str) -> Vec<Rect> {
    h.query_all(By::new().include_labels())
        .filter(|n| {
            let a = n.accesskit_node();
            a.role() != Role::TextRun && a.label().or_else(|| a.value()).as_deref() == Some(text)
        })
        .map(|n| n.rect())
        .collect()
}

/// *Copy link*: the status line says the whole `--view` string, at length.
fn copy_link(h: &mut Harness<'static, ViewerApp>) -> String {
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, Command::CopyLink);
    h.run();
    h.state().status().expect("a message").to_string()
}

/// How many rows the label `text` is laid out on (accesskit gives each
/// row of a label a text run).
fn rows(h: &Harness<'_, ViewerApp>, text: &str) -> usize {
    h.get_by_label(text)
        .children()
        .filter(|c| c.accesskit_node().role() == Role::TextRun)
        .count()
}

#[test]
fn a_long_message_stays_in_the_window_and_shows_whole_on_hover() {
    for (size, ppp, most) in [
        ([1280.0, 800.0], 1.0, 1),
        ([1280.0, 800.0], 2.0, 1),
        ([390.0, 844.0], 1.0, 3),
        ([390.0, 844.0], 3.0, 3),
    ] {
        let what = format!("{size:?} at {ppp} px/pt");
        let mut h = harness_at(size, ppp);
        let message = copy_link(&mut h);
        assert!(message.len() > 150, "{what}: {message}");
        let at = shown(&h, &message);
        assert_eq!(at.len(), 1, "{what}: the status line once: {at:?}");
        let line = at[0];
        let window = Rect::from_min_size(egui::Pos2::ZERO, egui::Vec2::from(size)).expand(0.5);
        assert!(window.contains_rect(line), "{what}: {line:?} leaves the window");
        let top = h.state().panels().top;
        assert!(
            top.expand(0.5).contains_rect(line),
            "{what}: {line:?} outside the top bar {top:?}"
        );
        assert!(line.width() > 100.0, "{what}: {line:?} leaves no room to read");
        assert_eq!(rows(&h, &message), most, "{what}: {line:?}");
        // Too long even for its rows: elided, and the hover shows it all.
        h.get_by_label(&message).hover();
        h.run();
        assert_eq!(
            shown(&h, &message).len(),
            2,
            "{what}: the tooltip repeats the whole message"
        );
    }
}

/// On a phone a message that fits in three rows is shown whole, with
/// nothing to hover for.
#[test]
fn on_a_phone_a_message_of_three_rows_is_whole() {
    let mut h = harness_at([390.0, 844.0], 1.0);
    let name = "/home/someone/a-folder-with-a-rather-long-name/t-shape-regrasp.toml";
    h.state_mut()
        .open_bytes(name.into(), Ok(SCENARIOS[0].1.as_bytes().to_vec()));
    h.run();
    let message = h.state().status().expect("loaded").to_string();
    assert!(message.len() > 70, "{message}");
    let n = rows(&h, &message);
    assert!((2..=3).contains(&n), "{message}: {n} rows");
    let line = shown(&h, &message)[0];
    assert!(line.right() <= 390.5, "{line:?}");
    h.get_by_label(&message).hover();
    h.run();
    assert_eq!(shown(&h, &message).len(), 1, "no tooltip: the message is whole");
}

#[test]
fn a_message_goes_at_the_next_action_and_stays_until_then() {
    // Tall enough for the side panel's foot, where Copy link is.
    let mut h = common::harness_at([1500.0, 900.0]);
    h.get_by_label("Copy link").click();
    h.run();
    let copied = h.state().status().expect("Copy link says so").to_string();
    assert!(copied.starts_with("copied: motioncone --view '"), "{copied}");
    // Frames go by and the pointer moves: the message stays.
    h.get_by_label("Plan").hover();
    for _ in 0..5 {
        h.step();
    }
    assert_eq!(h.state().status(), Some(copied.as_str()));
    // The next action (a tab) says nothing of its own: the message goes.
    h.get_by_label("Wrench space").click();
    h.run();
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace);
    assert_eq!(h.state().status(), None, "the copy is no news after a tab change");

    // An action that says something replaces the message with its own,
    // and a key is an action too.
    h.get_by_label("Copy link").click();
    h.run();
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(30.0);
    h.run();
    assert_eq!(h.state().status(), None, "an edit makes the copy stale");
    h.get_by_label("Undo").click();
    h.run();
    assert_eq!(h.state().status(), Some("undid the last change"));
    h.key_press(egui::Key::Num3);
    h.run();
    assert_eq!(h.state().doc.tab, Tab::Plan);
    assert_eq!(h.state().status(), None, "key 3 is the next action");
}

/// A file opened from a deep folder is named by its path: the picker
/// elides it at its width, and the bar's buttons and the status line stay
/// in the window.
#[test]
fn a_long_file_name_leaves_the_bar_in_the_window() {
    let mut h = harness_at([1280.0, 800.0], 1.0);
    let dir = "a-folder-with-a-rather-long-name/".repeat(6);
    let name = format!("/home/someone/{dir}t-shape-regrasp.toml");
    h.state_mut()
        .open_bytes(name.clone(), Ok(SCENARIOS[0].1.as_bytes().to_vec()));
    h.run();
    let message = h.state().status().expect("loaded").to_string();
    assert!(message.contains(&name), "{message}");
    for label in [
        "File",
        "Undo",
        "Redo",
        "Glossary",
        "Learn",
        "Keys",
        message.as_str(),
    ] {
        let r = h.get_by_label(label).rect();
        assert!(r.right() <= 1280.5, "{label}: {r:?} off the window");
    }
    let line = h.get_by_label(&message).rect();
    assert!(line.width() > 150.0, "the status line has room: {line:?}");
}
