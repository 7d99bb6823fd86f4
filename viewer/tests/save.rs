//! Nothing the user made is lost (issue 26, item 1): a save never replaces
//! a file without asking, in the Save window of a desktop without a file
//! dialog too; a new document proposes a new name, never a shipped one; a
//! file saved over keeps its comments; the title and the File menu say when
//! there are unsaved edits; and replacing an edited document is one Undo.
#![allow(clippy::unwrap_used, missing_docs)]

mod common;

use common::harness_at;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::ViewerApp;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::files::ScriptedDialogs;
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("motioncone-save-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The app with no file dialog (no desktop portal).
fn portal_less() -> Harness<'static, ViewerApp> {
    let mut h = harness_at([1500.0, 900.0]);
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        unavailable: true,
        ..ScriptedDialogs::default()
    });
    h
}

fn file_menu(h: &mut Harness<'_, ViewerApp>, item: &str) {
    let file = if h.state().unsaved() { "File •" } else { "File" };
    h.get_by_label(file).click();
    h.run();
    h.get_by_label(item).click();
    h.run();
}

fn set_grip(h: &mut Harness<'_, ViewerApp>, grip: f64) {
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(grip);
    h.run();
}

/// The user's own file: the T with a note of theirs.
const NOTE: &str = "# my notes: measured on the bench, 2026-12-01";

fn users_file(name: &str) -> (PathBuf, String) {
    let path = temp(name);
    let text = format!("{NOTE}\n{}", SCENARIOS[0].1);
    std::fs::write(&path, &text).unwrap();
    (path, text)
}

#[test]
fn without_a_dialog_saving_over_the_open_file_asks_first_and_keeps_its_comments() {
    let mut h = portal_less();
    let (path, text) = users_file("bracket.toml");
    h.state_mut().open_path(&path);
    h.run();
    assert!(!h.state().unsaved(), "just opened");
    assert_eq!(h.state().title(), "motioncone — bracket.toml");
    set_grip(&mut h, 9.0);
    assert!(h.state().unsaved());
    assert_eq!(h.state().title(), "motioncone — bracket.toml • unsaved edits");
    // The File menu says so too.
    h.get_by_label("File •").click();
    h.run();
    h.get_by_label("• bracket.toml: unsaved edits");
    h.get_by_label("Save as TOML…").click();
    h.run();
    // The Save window proposes the file itself, and asks before replacing it.
    assert_eq!(h.state().save_window.path, path.display().to_string());
    h.get_by_role_and_label(Role::Button, "Save").click();
    h.run();
    h.get_by_label(&format!(
        "{} already exists. Replace it? What it holds now will be lost.",
        path.display()
    ));
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        text,
        "nothing written yet"
    );
    h.get_by_label("Keep it").click();
    h.run();
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text, "kept");
    assert!(h.state().unsaved());
    h.get_by_role_and_label(Role::Button, "Save").click();
    h.run();
    h.get_by_label("Replace").click();
    h.run();
    let saved = std::fs::read_to_string(&path).unwrap();
    assert_eq!(
        h.state().status(),
        Some(format!("saved {}", path.display()).as_str())
    );
    assert!(saved.starts_with(NOTE), "the user's note is kept:\n{saved}");
    for l in text.lines().filter(|l| l.trim_start().starts_with('#')) {
        assert!(saved.contains(l), "lost the comment {l:?}");
    }
    let changed: Vec<_> = text.lines().zip(saved.lines()).filter(|(a, b)| a != b).collect();
    assert_eq!(changed.len(), 1, "only the grip's line changed: {changed:?}");
    assert!(changed[0].1.trim_start().starts_with("force = 9"), "{changed:?}");
    assert!(!h.state().unsaved(), "saved");
    assert_eq!(h.state().title(), "motioncone — bracket.toml");
    h.get_by_label("File");
}

#[test]
fn a_typed_path_that_exists_is_not_replaced_without_asking_and_a_bad_folder_says_why() {
    let mut h = portal_less();
    set_grip(&mut h, 12.0);
    file_menu(&mut h, "Save as TOML…");
    let (other, text) = users_file("other.toml");
    let field = |h: &mut Harness<'_, ViewerApp>, p: &str| {
        h.state_mut().save_window.path = p.to_string();
        h.run();
        h.get_by_role_and_label(Role::Button, "Save").click();
        h.run();
    };
    field(&mut h, &other.display().to_string());
    h.get_by_label("Replace");
    assert_eq!(std::fs::read_to_string(&other).unwrap(), text);
    // Cancel leaves it, and says so.
    h.get_by_label("Cancel").click();
    h.run();
    assert_eq!(std::fs::read_to_string(&other).unwrap(), text);
    assert_eq!(h.state().status(), Some("Save as TOML cancelled"));
    assert!(!h.state().save_window.is_open());
    // A folder that is not there: the window stays, with the reason.
    file_menu(&mut h, "Save as TOML…");
    let missing = temp("no/such/folder/x.toml");
    field(&mut h, &missing.display().to_string());
    assert!(h.state().save_window.is_open());
    let why = h.state().save_window.error.clone().unwrap();
    assert!(
        why.starts_with(&format!("could not write {}", missing.display())),
        "{why}"
    );
    // A new name is written at once.
    let fresh = temp("fresh.toml");
    let _ = std::fs::remove_file(&fresh);
    field(&mut h, &fresh.display().to_string());
    let back = motioncone_viewer::model::Settings::from_toml(&std::fs::read_to_string(&fresh).unwrap(), "f")
        .unwrap();
    assert!((back.grip - 12.0).abs() < 1e-12);
}

#[test]
fn new_documents_propose_new_names_never_a_shipped_one() {
    let mut h = portal_less();
    // A shipped scenario, edited.
    set_grip(&mut h, 11.0);
    file_menu(&mut h, "Save as TOML…");
    let proposed = PathBuf::from(&h.state().save_window.path);
    let name = proposed.file_name().unwrap().to_str().unwrap().to_string();
    assert!(name.starts_with("t-shape-regrasp-edited"), "{name}");
    assert!(SCENARIOS.iter().all(|(n, _)| *n != name), "{name}");
    assert_eq!(
        proposed.parent().unwrap(),
        std::env::current_dir().unwrap(),
        "in the working directory"
    );
    h.get_by_label("Cancel").click();
    h.run();
    // A template (an L): named after its shape.
    common::new_object_from_template(&mut h, "L");
    assert!(h.state().unsaved(), "a template is never saved yet");
    file_menu(&mut h, "Save as TOML…");
    let proposed = PathBuf::from(&h.state().save_window.path);
    let name = proposed.file_name().unwrap().to_str().unwrap();
    assert_eq!(name, "l-shape.toml");
}

#[test]
fn replacing_an_edited_document_is_one_undo_away_and_says_so() {
    let mut h = harness_at([1500.0, 900.0]);
    set_grip(&mut h, 8.0);
    assert!(h.state().unsaved());
    let (name, text) = SCENARIOS[3];
    h.state_mut().load(name, text);
    h.run();
    let status = h.state().status().unwrap().to_string();
    assert!(
        status.contains("your unsaved edits to t-shape-regrasp.toml are one Undo away (Ctrl+Z)"),
        "{status}"
    );
    assert!(!h.state().unsaved(), "the new scenario is as shipped");
    h.state_mut().undo();
    h.run();
    assert_eq!(h.state().doc.settings.source, SCENARIOS[0].0);
    assert!(
        (h.state().doc.settings.grip - 8.0).abs() < 1e-9,
        "the edit is back"
    );
    assert!(h.state().unsaved());
    // A document without edits is replaced without a word of it.
    h.state_mut().redo();
    h.run();
    let (name, text) = SCENARIOS[4];
    h.state_mut().load(name, text);
    h.run();
    assert!(!h.state().status().unwrap().contains("Undo away"));
}

#[test]
fn with_a_dialog_the_open_file_is_proposed_and_its_answer_is_written() {
    let mut h = harness_at([1500.0, 900.0]);
    let (path, _) = users_file("dialog.toml");
    let elsewhere = temp("elsewhere.toml");
    h.state_mut().dialogs = Box::new(ScriptedDialogs {
        saves: vec![Some(elsewhere.clone())],
        opens: vec![Some(path.clone())],
        ..ScriptedDialogs::default()
    });
    file_menu(&mut h, "Open…");
    set_grip(&mut h, 10.0);
    file_menu(&mut h, "Save as TOML…");
    let saved = std::fs::read_to_string(&elsewhere).unwrap();
    assert!(saved.starts_with(NOTE), "comments kept in a copy too");
    assert!(!h.state().unsaved());
    assert_eq!(
        h.state().title(),
        "motioncone — elsewhere.toml",
        "the copy is the document now"
    );
}
