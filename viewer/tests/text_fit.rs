//! Text that fits (issue 28, item 11): every tooltip inside the window at
//! a phone's, a tablet's and a laptop's size (egui wraps them at 500
//! points, wider than a phone); the tour's card beside, not over, a window
//! that is open; the Keys window inside a phone's screen. Each checks the
//! rectangles egui laid out, not a picture. No rendering needed.

use egui::accesskit::Role;
use egui::{Order, Rect};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT as _, Queryable as _};
use motioncone_viewer::ViewerApp;
use motioncone_viewer::command::Command;
use motioncone_viewer::tour::{card_rect, place_card};

mod common;

/// The rectangles of the areas egui shows on layer `order` now.
fn areas(h: &Harness<'_, ViewerApp>, order: Order) -> Vec<Rect> {
    h.ctx.memory(|m| {
        (m.areas().visible_layer_ids().into_iter())
            .filter(|l| l.order == order)
            .filter_map(|l| m.area_rect(l.id))
            .collect()
    })
}

/// The widgets a person can point at (their role and name, and rect),
/// wholly on screen.
fn widgets(h: &Harness<'_, ViewerApp>) -> Vec<(String, Rect)> {
    let screen = h.ctx.content_rect();
    h.query_all(By::new())
        .filter(|n| {
            matches!(
                n.accesskit_node().role(),
                Role::Button
                    | Role::Slider
                    | Role::CheckBox
                    | Role::Label
                    | Role::SpinButton
                    | Role::ComboBox
            )
        })
        .map(|n| {
            let a = n.accesskit_node();
            (
                format!("{:?} {:?}", a.role(), a.label().or_else(|| a.value())),
                n.rect(),
            )
        })
        .filter(|(_, r)| screen.contains_rect(*r))
        .collect()
}

/// Hover every widget on screen (the drawer opened on a narrow window)
/// until its tooltip shows; every tooltip must lie inside the window.
fn every_tooltip_fits(size: [f32; 2]) {
    let mut h = common::harness_at(size);
    if motioncone_viewer::app::is_narrow(size[0]) {
        h.get_by_label("Controls").click();
        h.run();
    }
    let screen = h.ctx.content_rect();
    let (mut shown, mut outside) = (0, Vec::new());
    for (name, r) in widgets(&h) {
        h.hover_at(r.center());
        // egui waits half a second of stillness before a tooltip (4 × 0.25 s).
        for _ in 0..4 {
            h.step();
        }
        for t in areas(&h, Order::Tooltip) {
            shown += 1;
            // Half a point over the edge is the frame's antialiased stroke,
            // not text cut off.
            if !screen.expand(0.5).contains_rect(t) {
                outside.push(format!("{name}: {t:?}"));
            }
        }
    }
    assert!(shown > 10, "{size:?}: only {shown} tooltips were shown");
    assert!(
        outside.is_empty(),
        "{size:?}: tooltips outside {screen:?}:\n{}",
        outside.join("\n")
    );
}

#[test]
fn on_a_phone_every_tooltip_is_inside_the_window() {
    every_tooltip_fits([390.0, 844.0]);
}

#[test]
fn on_a_tablet_and_a_laptop_every_tooltip_is_inside_the_window() {
    every_tooltip_fits([768.0, 1024.0]);
    every_tooltip_fits([1280.0, 800.0]);
}

/// Tour step 4 (the curved cones) with the *Curved faces* window open:
/// the window sits over the grasp panel, where the card goes otherwise,
/// so the card moves off it, and (almost) off the step's framed parts:
/// there is no place that covers none of them at this size.
#[test]
fn the_tour_card_moves_off_an_open_window() {
    let mut h = common::harness_at([1280.0, 800.0]);
    let ctx = h.ctx.clone();
    h.state_mut().apply(&ctx, Command::TourGo(4));
    h.run();
    let alone = card_rect(&h.ctx).expect("the card");
    let right = h.state().panels().right;
    assert!(
        right.contains_rect(alone),
        "without a window, the card {alone:?} is in the grasp panel {right:?}"
    );
    h.state_mut().twist.bend.open = true;
    h.run();
    let windows = areas(&h, Order::Middle);
    assert_eq!(windows.len(), 1, "the curved faces window: {windows:?}");
    assert!(
        windows[0].intersects(alone),
        "the window {:?} lies where the card was",
        windows[0]
    );
    let card = card_rect(&h.ctx).expect("the card");
    assert!(
        !card.intersects(windows[0]),
        "the card {card:?} covers the window {:?}",
        windows[0]
    );
    for spot in motioncone_viewer::tour::STEPS[3].spots {
        let framed = motioncone_viewer::tour::marked(&h.ctx, *spot).expect("the framed spot");
        let covered = card.intersect(framed);
        let share = if covered.is_positive() {
            covered.area() / framed.area()
        } else {
            0.0
        };
        assert!(
            share < 0.1,
            "the card {card:?} covers {:.0} % of {spot:?} at {framed:?}",
            100.0 * share
        );
    }
    assert!(h.ctx.content_rect().contains_rect(card));
    // The step's buttons are on the card, and it still works.
    h.get_by_label("Next step").click();
    h.run();
    assert_eq!(h.state().tour_step(), Some(5));
}

/// The choice itself: the first place that covers nothing, else the one
/// that covers least, a window weighing more than a framed spot.
#[test]
fn the_card_goes_where_it_covers_least() {
    let size = egui::vec2(100.0, 50.0);
    let places = [
        egui::pos2(0.0, 0.0),
        egui::pos2(200.0, 0.0),
        egui::pos2(400.0, 0.0),
    ];
    let window = Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(150.0, 60.0));
    let spot = Rect::from_min_size(egui::pos2(200.0, 0.0), egui::vec2(150.0, 60.0));
    assert_eq!(place_card(size, &places, &[], &[]), places[0]);
    assert_eq!(place_card(size, &places, &[window], &[spot]), places[2]);
    // Nowhere free: a spot covered rather than a window.
    assert_eq!(place_card(size, &places[..2], &[window], &[spot]), places[1]);
}

/// The Keys window on a phone: inside the screen, its descriptions
/// wrapped rather than cut at the edge.
#[test]
fn the_keys_window_fits_a_phone() {
    let mut h = common::harness_at([390.0, 844.0]);
    h.state_mut().keys_help = true;
    h.run();
    let screen = h.ctx.content_rect();
    let windows = areas(&h, Order::Middle);
    assert_eq!(windows.len(), 1, "{windows:?}");
    assert!(
        screen.contains_rect(windows[0]),
        "Keys {:?} on a {screen:?} screen",
        windows[0]
    );
    let long = h.get_by_label("close the topmost window or the controls drawer, else drop the focus");
    assert!(
        windows[0].contains_rect(long.rect()),
        "{:?} cut by the window {:?}",
        long.rect(),
        windows[0]
    );
}

/// The help windows (Keys, the glossary) are read as pages: their text is
/// set at `READING_SIZE`, above egui's 12.5-point body: a one-line label's
/// row is about 1.15 times its font size (15 points at 12.5, 16 at 14), so
/// more than 1.1 times `READING_SIZE`. The glossary, too, stays inside a
/// phone's screen.
#[test]
fn the_help_windows_text_is_reading_size() {
    use motioncone_viewer::ui::glossary::READING_SIZE;
    let mut h = common::harness_at([390.0, 844.0]);
    h.state_mut().keys_help = true;
    h.run();
    let row = h.get_by_label("undo the last change").rect().height();
    assert!(row >= 1.1 * READING_SIZE, "Keys: a line {row} points high");
    h.state_mut().keys_help = false;
    h.state_mut().glossary = true;
    h.run();
    let screen = h.ctx.content_rect();
    let windows = areas(&h, Order::Middle);
    assert_eq!(windows.len(), 1, "{windows:?}");
    assert!(screen.contains_rect(windows[0]), "the glossary {:?}", windows[0]);
    let title = h.get_by_label("Twist").rect().height();
    assert!(
        title >= 1.1 * READING_SIZE,
        "the glossary's term: {title} points high"
    );
}
