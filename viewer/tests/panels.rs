//! The panels alone, without the app: the top bar, the side panel and the
//! keyboard drawn in a bare egui harness on a document of their own. A
//! widget that edits a value edits the document in place; everything else
//! comes out as a `Command` in the queue, which nothing applies here — so
//! these panels cannot be reaching into a `ViewerApp`.

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use motioncone_viewer::assets::SCENARIOS;
use motioncone_viewer::command::{Command, Commands, SaveKind, Window};
use motioncone_viewer::document::{Document, Tab};
use motioncone_viewer::model::Settings;
use motioncone_viewer::ui::keys::{Keyboard, Open};
use motioncone_viewer::ui::side_panel::{self, Side};
use motioncone_viewer::ui::top_bar::{self, Bar};

/// What a panel reads and writes here: a document and the queue.
struct Desk {
    doc: Document,
    out: Commands,
    scenarios: Vec<(String, String)>,
    notes: Vec<String>,
    keys: Keyboard,
}

fn desk() -> Desk {
    let (name, text) = SCENARIOS[0];
    let settings = Settings::from_toml(text, name).expect("the shipped file loads");
    Desk {
        doc: Document::new(settings, 0),
        out: Commands::default(),
        scenarios: (SCENARIOS.iter())
            .map(|(n, t)| (n.to_string(), t.to_string()))
            .collect(),
        notes: vec!["ignored `grip`: \"x\" is not a number".into()],
        keys: Keyboard::default(),
    }
}

fn top_bar() -> Harness<'static, Desk> {
    Harness::builder()
        .with_size([1280.0, 400.0])
        .with_context_setup(motioncone_viewer::fonts::install)
        .build_ui_state(
            |ui, d: &mut Desk| {
                let bar = Bar {
                    scenarios: &d.scenarios,
                    unsaved: Some("t-shape-regrasp.toml"),
                    undo_redo: (true, false),
                    has_plan: false,
                    touring: false,
                    glossary: false,
                    keys_help: false,
                    controls_open: false,
                    status: Some("saved /tmp/x.toml"),
                };
                top_bar::wide(ui, &mut d.doc, &bar, &mut d.out);
            },
            desk(),
        )
}

#[test]
fn the_top_bar_edits_the_tab_and_asks_for_the_rest() {
    let mut h = top_bar();
    h.get_by_label("Wrench space").click();
    h.run();
    assert_eq!(h.state().doc.tab, Tab::WrenchSpace, "the tab is the document's");
    assert_eq!(h.state().out.queued(), &[], "and needs no command");
    h.get_by_label("Undo").click();
    h.run();
    h.get_by_label("Glossary").click();
    h.run();
    h.get_by_label("Learn").click();
    h.run();
    assert_eq!(
        h.state_mut().out.take(),
        vec![
            Command::Undo,
            Command::Show(Window::Glossary, true),
            Command::StartTour
        ]
    );
    // The File menu: an unsaved document's name, and each item a command.
    h.get_by_label("File •").click();
    h.run();
    h.get_by_label("• t-shape-regrasp.toml: unsaved edits");
    h.get_by_label("Save as TOML…").click();
    h.run();
    assert_eq!(h.state_mut().out.take(), vec![Command::Save(SaveKind::Toml)]);
    // Picking a scenario asks the app to load it: the document is not
    // changed behind the app's back.
    h.get_by_label("The scenario: the shipped files, and any you opened or dropped on the window.")
        .click();
    h.run();
    h.get_by_label(SCENARIOS[3].0).click();
    h.run();
    assert_eq!(h.state().doc.selected, 0);
    assert_eq!(h.state_mut().out.take(), vec![Command::PickScenario(3)]);
    // The status line shows what the bar was given.
    h.get_by_label("saved /tmp/x.toml");
}

#[test]
fn the_side_panel_edits_the_settings_and_asks_to_check_them() {
    let mut h = Harness::builder()
        .with_size([300.0, 1400.0])
        .with_context_setup(motioncone_viewer::fonts::install)
        .build_ui_state(
            |ui, d: &mut Desk| {
                let side = Side {
                    model: None,
                    refusal: None,
                    load_error: None,
                    link_notes: &d.notes,
                    playing: false,
                };
                side_panel::show(ui, &mut d.doc, &side, &mut d.out);
            },
            desk(),
        );
    h.get_by_label("Link: ignored `grip`: \"x\" is not a number");
    h.get_by_role_and_label(Role::Slider, "grip force")
        .set_value_accesskit(30.0);
    h.run();
    assert!(
        (h.state().doc.settings.grip - 30.0).abs() < 1e-9,
        "edited in place"
    );
    assert_eq!(
        h.state_mut().out.take().first(),
        Some(&Command::Edited {
            control: Some("grip force".into())
        }),
        "the app validates it, and a refusal goes under the grip slider"
    );
    h.get_by_label("dismiss").click();
    h.run();
    h.get_by_label("Copy link").click();
    h.run();
    assert_eq!(
        h.state_mut().out.take(),
        vec![Command::DismissLinkNotes, Command::CopyLink]
    );
}

#[test]
fn the_keyboard_switches_tabs_in_place_and_asks_for_the_rest() {
    let mut h = Harness::builder()
        .with_size([400.0, 100.0])
        .with_context_setup(motioncone_viewer::fonts::install)
        .build_ui_state(
            |ui, d: &mut Desk| {
                let open = Open {
                    glossary: true,
                    ..Open::default()
                };
                d.keys.read(ui.ctx(), &mut d.doc, open, &mut d.out);
                ui.label("keys");
            },
            desk(),
        );
    h.key_press(egui::Key::Num3);
    h.run();
    assert_eq!(h.state().doc.tab, Tab::Plan);
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    h.key_press(egui::Key::G);
    h.key_press(egui::Key::Period);
    h.key_press(egui::Key::Escape);
    h.run();
    assert_eq!(
        h.state_mut().out.take(),
        vec![
            Command::Undo,
            Command::Show(Window::Glossary, false),
            Command::StepPush(true),
            Command::Show(Window::Glossary, false),
        ],
        "G toggles the open glossary shut; Escape closes it"
    );
    h.key_press(egui::Key::P);
    h.run();
    assert_eq!(h.state_mut().out.take(), vec![Command::PlanRegrasp]);
}
