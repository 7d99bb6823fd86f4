//! The probe's three number fields (Vx, Vz, ωy), typed into as a form is:
//! what is typed before a Tab goes into the field it was typed in, Tab moves
//! on, Enter applies and keeps the place.
//!
//! Why this needs care: egui moves the keyboard focus for a Tab at the start
//! of the frame that carries it, before any field has read that frame's
//! text. When frames are slow (a browser without a GPU, a recompute after an
//! edit) a person's `5` and Tab arrive in the same frame, and the `5` went
//! into the next field; text typed right after a Tab landed in a field not
//! yet ready for it, and text with its Enter in one frame was dropped. So
//! while a probe field has the focus, a frame handles the keys up to a Tab
//! (or Enter), that key alone in the next frame, and what follows it in the
//! frame after, each frame asking for the next.

use egui::{Event, FocusDirection, Id, Key};

/// Width of each field (points): fixed, so that a field switching to text
/// editing (which drops its unit) does not move the fields after it from
/// under the pointer (a second click on Vx landed in Vz).
const WIDTH: f32 = 118.0;

/// The fields' labels (their units), in order.
pub const UNITS: [&str; 3] = ["Vx mm/s", "Vz mm/s", "ωy deg/s"];

/// What the fields keep between frames: their ids and the events held
/// back for the next frame.
#[derive(Debug, Clone, Default)]
struct Held {
    ids: Vec<Id>,
    events: Vec<Event>,
}

fn held_id() -> Id {
    Id::unique("motioncone probe fields")
}

/// A key that ends a field's text (Tab, Shift+Tab, Enter) and the way it
/// moves the focus.
fn tab(e: &Event) -> Option<FocusDirection> {
    match e {
        Event::Key {
            key: Key::Enter,
            pressed: true,
            ..
        } => Some(FocusDirection::None),
        Event::Key {
            key: Key::Tab,
            pressed: true,
            modifiers,
            ..
        } if !modifiers.any() => Some(FocusDirection::Next),
        Event::Key {
            key: Key::Tab,
            pressed: true,
            modifiers,
            ..
        } if modifiers.shift_only() => Some(FocusDirection::Previous),
        _ => None,
    }
}

/// Split this frame's events at a Tab while a probe field has the focus
/// (see the module's doc), holding the rest back in `held`.
fn pace(ctx: &egui::Context, held: &mut Held) {
    let earlier = std::mem::take(&mut held.events);
    if !earlier.is_empty() {
        ctx.input_mut(|i| {
            let now = std::mem::take(&mut i.events);
            i.events = earlier;
            i.events.extend(now);
        });
    }
    let ours = ctx.memory(|m| m.focused()).is_some_and(|f| held.ids.contains(&f));
    if !ours {
        return;
    }
    let split = ctx.input_mut(|i| {
        let (t, direction) = i
            .events
            .iter()
            .enumerate()
            .find_map(|(k, e)| Some((k, tab(e)?)))?;
        // Keys before the Tab: this frame, the focus staying. The Tab
        // first: it alone, the focus moving.
        let keep = if t == 0 { 1 } else { t };
        let rest = i.events.split_off(keep);
        Some((rest, (t == 0).then_some(direction)))
    });
    if let Some((rest, direction)) = split {
        ctx.memory_mut(|m| m.move_focus(direction.unwrap_or(FocusDirection::None)));
        if !rest.is_empty() {
            held.events = rest;
            ctx.request_repaint();
        }
    }
}

/// Select all of field `id`'s text, as a click into it does, so that what
/// is typed next replaces the number.
fn select_all(ctx: &egui::Context, id: Id) {
    use egui::text::{CCursor, CCursorRange};
    let mut state = egui::TextEdit::load_state(ctx, id).unwrap_or_default();
    // Far past the end: the text edit clamps the cursor to its text.
    state
        .cursor
        .set_char_range(Some(CCursorRange::two(CCursor::new(0), CCursor::new(64))));
    state.store(ctx, id);
}

/// The three fields of `probe` (display units) in a row; true when a value
/// changed. `focus_first`: give Vx the keyboard focus now (and clear it).
pub fn fields(ui: &mut egui::Ui, probe: &mut [f64; 3], focus_first: &mut bool) -> bool {
    let ctx = ui.ctx().clone();
    let mut held: Held = ctx.data_mut(|d| d.get_temp(held_id())).unwrap_or_default();
    pace(&ctx, &mut held);
    let mut changed = false;
    let height = ui.spacing().interact_size.y;
    let mut ids = Vec::with_capacity(3);
    for (k, (v, unit)) in probe.iter_mut().zip(UNITS).enumerate() {
        let r = ui.add_sized(
            [WIDTH, height],
            egui::DragValue::new(v).speed(0.1).suffix(format!(" {unit}")),
        );
        changed |= r.changed();
        // Enter applies the number and keeps the place, as a form's field
        // would: the field stays in focus, its text selected.
        let entered = r.lost_focus() && ui.input(|i| i.key_pressed(Key::Enter));
        if entered || (k == 0 && std::mem::take(focus_first)) {
            r.request_focus();
            select_all(&ctx, r.id);
        }
        ids.push(r.id);
    }
    held.ids = ids;
    ctx.data_mut(|d| d.insert_temp(held_id(), held));
    changed
}
