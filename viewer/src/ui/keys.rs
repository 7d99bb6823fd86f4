//! The keyboard: shortcuts (listed in the *Keys* window, [`SHORTCUTS`]),
//! Escape, and the focus ring.
//!
//! Shortcuts are read at the start of each frame, before any widget, and
//! consumed, so a widget never sees them; none fires while a text field
//! (a number being typed, say) has the focus, and Space only while no
//! widget has it (a focused button takes Space itself). Escape closes the
//! topmost of the Keys window, the glossary, the validation window and the
//! controls drawer; with none open it only clears the focus, as egui does
//! anyway — it never moves the focus anywhere else. The focus ring is
//! drawn on top of everything around the focused widget, only while the
//! focus is moved by the keyboard (as a browser's `:focus-visible`).
//!
//! A panel, not the app: [`Keyboard::read`] switches the document's tab in
//! place and asks for everything else with a [`Command`], which the app
//! applies at the end of the frame.

use super::narrow::is_narrow;
use crate::command::{Command, Commands, Window};
use crate::document::{Document, Tab};
use egui::{Color32, Event, Id, Key, LayerId, Modifiers, Order, Stroke};

/// Every shortcut, as the Keys window lists it: `(keys, what they do)`.
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("Ctrl+Z", "undo the last change"),
    ("Ctrl+Shift+Z or Ctrl+Y", "redo what Undo undid"),
    ("1  2  3", "Twist space, Wrench space, Plan tab"),
    ("T / Shift+T", "next / previous tab"),
    ("P", "plan a regrasp (opens the Plan tab)"),
    (
        "Space or K",
        "play / pause the plan (Space: when no button has the focus)",
    ),
    (",  .", "previous / next push of the plan"),
    ("C", "show / hide the controls (narrow windows)"),
    ("G", "glossary"),
    ("?", "this list"),
    (
        "Tab / Shift+Tab",
        "move the focus; Space or Enter presses what has it",
    ),
    (
        "Esc",
        "close the topmost window or the controls drawer, else drop the focus",
    ),
];

/// The focus ring's colour: dark blue, clear on the light theme's panels
/// and on the pictures' white backgrounds.
pub const FOCUS_RING: Color32 = Color32::from_rgb(0, 84, 200);

/// The tab after (or before) `tab`, wrapping around.
pub fn next_tab(tab: Tab, forward: bool) -> Tab {
    const ORDER: [Tab; 3] = [Tab::TwistSpace, Tab::WrenchSpace, Tab::Plan];
    let i = ORDER.iter().position(|t| *t == tab).unwrap_or(0);
    ORDER[(i + if forward { 1 } else { 2 }) % 3]
}

/// The id of the window titled `title` (how `egui::Window::new` names its area).
fn window_layer(title: &str) -> LayerId {
    LayerId::new(Order::Middle, Id::unique(Some(title)))
}

/// The Keys window's title.
const KEYS_TITLE: &str = "Keys";
const GLOSSARY_TITLE: &str = "Glossary";
const VALIDATION_TITLE: &str = "Validation: the 2000-push experiment";

/// Which windows are open, for Escape to close the topmost.
#[derive(Debug, Clone, Copy, Default)]
pub struct Open {
    /// The Keys window.
    pub keys: bool,
    /// The glossary.
    pub glossary: bool,
    /// The validation window.
    pub validation: bool,
    /// The Open window (desktop).
    pub open_file: bool,
    /// The Save window (desktop).
    pub save: bool,
    /// The controls drawer (narrow layout).
    pub controls: bool,
}

/// The keyboard's own state: whether the focus last moved by the keyboard.
#[derive(Debug, Clone, Copy, Default)]
pub struct Keyboard {
    /// The last focus move came from the keyboard (Tab, arrows), not a
    /// pointer or a finger: the focus ring is drawn only then.
    pub nav: bool,
}

impl Keyboard {
    /// This frame's keys: the focus ring's mode, Escape, then the
    /// shortcuts. A tab key switches `doc`'s tab in place; everything else
    /// is asked of the app in `out`.
    pub fn read(&mut self, ctx: &egui::Context, doc: &mut Document, open: Open, out: &mut Commands) {
        let events = ctx.input(|i| i.events.clone());
        for e in &events {
            match e {
                Event::Key {
                    key: Key::Tab | Key::ArrowUp | Key::ArrowDown | Key::ArrowLeft | Key::ArrowRight,
                    pressed: true,
                    ..
                } => self.nav = true,
                Event::PointerButton { pressed: true, .. } | Event::Touch { .. } => self.nav = false,
                _ => {}
            }
        }
        // An open menu or combo box closes on Escape by itself.
        if !egui::Popup::is_any_open(ctx) && ctx.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Escape)) {
            escape(ctx, open, out);
        }
        if ctx.text_edit_focused() {
            return;
        }
        let focused = ctx.memory(|m| m.focused()).is_some();
        let pressed = |m: Modifiers, k: Key| ctx.input_mut(|i| i.consume_key(m, k));
        // Shift+Z before Z: a pattern without Shift also matches it.
        if pressed(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z) || pressed(Modifiers::COMMAND, Key::Y) {
            out.send(Command::Redo);
        } else if pressed(Modifiers::COMMAND, Key::Z) {
            out.send(Command::Undo);
        }
        if pressed(Modifiers::NONE, Key::Questionmark) || pressed(Modifiers::NONE, Key::F1) {
            out.send(Command::Show(Window::Keys, !open.keys));
        }
        for (k, tab) in [
            (Key::Num1, Tab::TwistSpace),
            (Key::Num2, Tab::WrenchSpace),
            (Key::Num3, Tab::Plan),
        ] {
            if pressed(Modifiers::NONE, k) {
                doc.tab = tab;
            }
        }
        if pressed(Modifiers::SHIFT, Key::T) {
            doc.tab = next_tab(doc.tab, false);
        } else if pressed(Modifiers::NONE, Key::T) {
            doc.tab = next_tab(doc.tab, true);
        }
        if pressed(Modifiers::NONE, Key::P) {
            doc.tab = Tab::Plan;
            out.send(Command::PlanRegrasp);
        }
        let space = !focused && pressed(Modifiers::NONE, Key::Space);
        if space || pressed(Modifiers::NONE, Key::K) {
            out.send(Command::PlayPause);
        }
        if pressed(Modifiers::NONE, Key::Comma) {
            out.send(Command::StepPush(false));
        }
        if pressed(Modifiers::NONE, Key::Period) {
            out.send(Command::StepPush(true));
        }
        if pressed(Modifiers::NONE, Key::C) {
            out.send(Command::Show(Window::Controls, !open.controls));
        }
        if pressed(Modifiers::NONE, Key::G) {
            out.send(Command::Show(Window::Glossary, !open.glossary));
        }
    }
}

/// Escape: close the topmost open window, else the drawer (narrow
/// layout); egui has already dropped the focus.
fn escape(ctx: &egui::Context, open: Open, out: &mut Commands) {
    let top = ctx.memory(|m| m.areas().top_layer_id(Order::Middle));
    let narrow = is_narrow(ctx.content_rect().width());
    // The browser has no Open and Save windows.
    #[cfg_attr(target_arch = "wasm32", allow(unused_mut))]
    let mut windows: Vec<(&str, bool, Window)> = vec![
        (KEYS_TITLE, open.keys, Window::Keys),
        (GLOSSARY_TITLE, open.glossary, Window::Glossary),
        (VALIDATION_TITLE, open.validation, Window::Validation),
    ];
    #[cfg(not(target_arch = "wasm32"))]
    windows.push((crate::ui::open_window::TITLE, open.open_file, Window::Open));
    #[cfg(not(target_arch = "wasm32"))]
    windows.push((crate::ui::save_window::TITLE, open.save, Window::Save));
    // The topmost open window; else the first open one in this order.
    let topmost = windows
        .iter()
        .position(|(title, open, _)| *open && top == Some(window_layer(title)))
        .or_else(|| windows.iter().position(|(_, open, _)| *open));
    match topmost {
        Some(k) => out.send(Command::Show(windows[k].2, false)),
        None if narrow && open.controls => out.send(Command::Show(Window::Controls, false)),
        None => {}
    }
}

/// The Keys window: every shortcut.
pub fn help_window(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new(KEYS_TITLE)
        .open(open)
        .collapsible(false)
        .resizable(false)
        .default_pos(ctx.content_rect().center_top() + egui::vec2(-180.0, 60.0))
        .show(ctx, |ui| {
            crate::ui::glossary::reading_text(ui);
            // On a phone the descriptions wrap, inside the window and the
            // screen (the keys' column takes about 180 points).
            let room = (ctx.content_rect().width() - 230.0).clamp(120.0, 400.0);
            egui::Grid::new("shortcuts")
                .striped(true)
                .max_col_width(room)
                .show(ui, |ui| {
                    for (keys, what) in SHORTCUTS {
                        ui.label(egui::RichText::new(*keys).monospace().strong());
                        ui.add(egui::Label::new(*what).wrap());
                        ui.end_row();
                    }
                });
            ui.label("Shortcuts do nothing while you type in a field.");
            // The 3D view's own keys (`ui::twist_view`, `ui::view3d`).
            ui.add(
                egui::Label::new(
                    egui::RichText::new("In the 3D view, once it has the focus (Tab to it or click it)")
                        .strong(),
                )
                .wrap(),
            );
            egui::Grid::new("view keys")
                .striped(true)
                .max_col_width(room)
                .show(ui, |ui| {
                    for (keys, what) in crate::ui::twist_view::PROBE_KEYS {
                        ui.label(egui::RichText::new(keys).monospace().strong());
                        ui.add(egui::Label::new(what).wrap());
                        ui.end_row();
                    }
                });
        });
}

/// A ring around the widget with the keyboard focus, on top of everything,
/// while the focus is moved by the keyboard (`keyboard`).
pub fn focus_ring(ctx: &egui::Context, keyboard: bool) {
    ctx.data_mut(|d| d.insert_temp(ring_id(), None::<egui::Rect>));
    let focused = ctx.memory(|m| m.focused()).filter(|_| keyboard);
    let Some(r) = focused.and_then(|id| ctx.read_response(id)) else {
        return;
    };
    let mut rect = if r.interact_rect.is_positive() {
        r.interact_rect
    } else {
        r.rect
    };
    // The ring reaches 6 points out: kept on screen, where the top bar's
    // buttons sit 2 points from the edge (it was cut off there).
    let screen = ctx.content_rect().shrink(6.0);
    rect.min = rect.min.max(screen.min);
    rect.max = rect.max.min(screen.max);
    let painter = ctx.layer_painter(LayerId::new(Order::Foreground, Id::unique("focus ring")));
    // A white halo under the blue ring keeps it visible on dark fills.
    painter.rect_stroke(
        rect.expand(2.0),
        4.0,
        Stroke::new(5.0, Color32::WHITE),
        egui::StrokeKind::Outside,
    );
    painter.rect_stroke(
        rect.expand(3.0),
        4.0,
        Stroke::new(3.0, FOCUS_RING),
        egui::StrokeKind::Outside,
    );
    ctx.data_mut(|d| d.insert_temp(ring_id(), Some(rect)));
}

fn ring_id() -> Id {
    Id::unique("focus ring rect")
}

/// The rect of the focused widget the last frame drew its focus ring
/// around, if it drew one (tests read it).
pub fn focus_ring_rect(ctx: &egui::Context) -> Option<egui::Rect> {
    ctx.data(|d| d.get_temp::<Option<egui::Rect>>(ring_id()))
        .flatten()
}
