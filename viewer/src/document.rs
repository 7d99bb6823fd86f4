//! The one document the viewer edits, and its undo history.
//!
//! [`Document`] is the scenario as its file with grip, pose, probe and slice
//! ([`Settings`]) together with what is on screen of it: the tab, the wrench
//! lesson's step, the twist view's layers and the picker's entry. Whatever
//! changes it — a slider, a drag in a picture, a file, a link, a tour step —
//! becomes one step of the [`History`], so Undo and Redo (Ctrl+Z,
//! Ctrl+Shift+Z, the top bar's buttons) walk back and forth over all of
//! them alike. The app commits a change once per frame and once per
//! command (`ViewerApp::commit`): egui's panels edit the document in place
//! while they are drawn, and the files, links and the tour go through
//! `ViewerApp::apply`.
//!
//! One pointer press is one step: while the pointer is held, every change
//! carries the press's number and merges into the step the press began, so
//! a drag across a slider is undone at once. Likewise one visit of the
//! keyboard focus to a text field is one step ([`Grouping`]): typing `0.2`
//! passes through `0` (clamped to the range) and `0.`, and one Undo goes
//! back to the value before the field was entered, not to a keystroke.

use crate::model::Settings;
use crate::scenes::TwistLayers;

/// The tabs of the central area.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tab {
    /// Motion cones in `[Vx, Vz, ωy]`.
    TwistSpace,
    /// The wrench-space construction, step by step.
    WrenchSpace,
    /// Regrasp planning and playback.
    Plan,
}

/// A tab's title, as the top bar shows it.
pub fn tab_title(tab: Tab) -> &'static str {
    match tab {
        Tab::TwistSpace => "Twist space",
        Tab::WrenchSpace => "Wrench space",
        Tab::Plan => "Plan",
    }
}

/// Everything the user edits, and what of it is shown.
#[derive(Debug, Clone, PartialEq)]
pub struct Document {
    /// The scenario file, grip, pose, probe and slice ω.
    pub settings: Settings,
    /// The tab shown.
    pub tab: Tab,
    /// The wrench lesson's step, 1-based.
    pub lesson_step: usize,
    /// What the twist view draws.
    pub layers: TwistLayers,
    /// The scenario picker's entry the document came from.
    pub selected: usize,
}

impl Document {
    /// A document showing `settings` on the Twist tab, from picker entry `selected`.
    pub fn new(settings: Settings, selected: usize) -> Self {
        Self {
            settings,
            tab: Tab::TwistSpace,
            lesson_step: 1,
            layers: TwistLayers::default(),
            selected,
        }
    }

    /// The same scenario and settings (whatever the view): a change of the
    /// view alone is not an undo step.
    pub fn same_content(&self, other: &Self) -> bool {
        self.settings == other.settings && self.selected == other.selected
    }
}

/// Which undo step a frame's change belongs to: the pointer press it was
/// made in, or the visit of the focus to the text field it was typed into.
/// The app tells it the input at the start of each frame (before any
/// widget, so a field that loses the focus this frame, by Enter or Tab,
/// still owns the change it makes on leaving) and asks for the frame's
/// group at the end.
#[derive(Debug, Clone, Default)]
pub struct Grouping {
    /// Groups handed out so far (presses and visits share the numbers, so
    /// no two are ever equal).
    count: u64,
    /// The press under way, if the pointer is held.
    press: Option<u64>,
    /// The text field with the focus and its visit's group.
    visit: Option<(egui::Id, u64)>,
    /// The visit under way when the frame began.
    visit_at_start: Option<u64>,
}

impl Grouping {
    /// The frame begins: `pressed`, a pointer button went down this frame;
    /// `text_focus`, the text field with the keyboard focus (egui's
    /// `Context::text_edit_focused`), if any.
    pub fn begin_frame(&mut self, pressed: bool, text_focus: Option<egui::Id>) {
        if pressed {
            self.count += 1;
            self.press = Some(self.count);
        }
        self.visit_at_start = self.follow(text_focus);
    }

    /// The frame ends: `down`, a pointer button is held; `text_focus` as in
    /// [`Self::begin_frame`]. The group the frame's change goes in (`None`:
    /// a step of its own).
    pub fn end_frame(&mut self, down: bool, text_focus: Option<egui::Id>) -> Option<u64> {
        if down {
            return self.press;
        }
        self.press = None;
        let now = self.follow(text_focus);
        self.visit_at_start.or(now)
    }

    /// Keep the visit while the focus stays on its field; a new field (or
    /// the same one entered again) is a new visit.
    fn follow(&mut self, text_focus: Option<egui::Id>) -> Option<u64> {
        self.visit = match (text_focus, self.visit) {
            (Some(id), Some((old, group))) if id == old => Some((id, group)),
            (Some(id), _) => {
                self.count += 1;
                Some((id, self.count))
            }
            (None, _) => None,
        };
        self.visit.map(|(_, group)| group)
    }
}

/// How many steps Undo keeps: a long session's slider drags never grow it
/// without bound (a document is a few kB).
pub const UNDO_DEPTH: usize = 200;

/// The undo and redo stacks: the documents before each committed change.
#[derive(Debug, Clone, Default)]
pub struct History {
    undo: Vec<Document>,
    redo: Vec<Document>,
    /// The pointer press the last step was committed in, if any.
    group: Option<u64>,
}

impl History {
    /// A change from `before` was committed; `group` is the pointer press it
    /// happened in (`None`: a key, a file, a link — never merged). A change
    /// in the same press as the last one merges into its step.
    pub fn record(&mut self, before: Document, group: Option<u64>) {
        self.redo.clear();
        if group.is_some() && group == self.group && !self.undo.is_empty() {
            return;
        }
        self.group = group;
        self.undo.push(before);
        if self.undo.len() > UNDO_DEPTH {
            self.undo.remove(0);
        }
    }

    /// The document before the last step, given the one shown now (kept for Redo).
    pub fn undo(&mut self, now: Document) -> Option<Document> {
        let back = self.undo.pop()?;
        self.redo.push(now);
        self.group = None;
        Some(back)
    }

    /// The document the last Undo left, given the one shown now.
    pub fn redo(&mut self, now: Document) -> Option<Document> {
        let forward = self.redo.pop()?;
        self.undo.push(now);
        self.group = None;
        Some(forward)
    }

    /// Whether there is a step to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Whether there is a step to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    fn doc(grip: f64) -> Document {
        let (name, text) = crate::assets::SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).unwrap();
        s.grip = grip;
        Document::new(s, 0)
    }

    #[test]
    fn undo_and_redo_walk_the_steps() {
        let mut h = History::default();
        h.record(doc(1.0), None);
        h.record(doc(2.0), None);
        assert_eq!(h.undo(doc(3.0)).unwrap().settings.grip, 2.0);
        assert_eq!(h.undo(doc(2.0)).unwrap().settings.grip, 1.0);
        assert!(h.undo(doc(1.0)).is_none());
        assert_eq!(h.redo(doc(1.0)).unwrap().settings.grip, 2.0);
        assert_eq!(h.redo(doc(2.0)).unwrap().settings.grip, 3.0);
        assert!(!h.can_redo());
        assert!(h.can_undo());
    }

    #[test]
    fn one_press_is_one_step_and_a_new_change_drops_redo() {
        let mut h = History::default();
        h.record(doc(1.0), Some(7));
        h.record(doc(1.5), Some(7));
        h.record(doc(1.8), Some(7));
        assert_eq!(h.undo(doc(2.0)).unwrap().settings.grip, 1.0);
        assert!(!h.can_undo());
        h.record(doc(1.0), Some(8));
        assert!(!h.can_redo(), "a new change after Undo forgets Redo");
        // The next press is a step of its own.
        h.record(doc(4.0), Some(9));
        assert_eq!(h.undo(doc(5.0)).unwrap().settings.grip, 4.0);
    }

    #[test]
    fn one_visit_to_a_text_field_is_one_step() {
        let (field, other) = (egui::Id::unique("friction"), egui::Id::unique("grip"));
        let mut g = Grouping::default();
        let mut h = History::default();
        // Typed keystroke by keystroke: each frame's change is committed.
        for before in [0.5, 0.05, 0.05] {
            g.begin_frame(false, Some(field));
            h.record(doc(before), g.end_frame(false, Some(field)));
        }
        // Tab: the field leaves the focus in the frame of its last change.
        g.begin_frame(false, Some(field));
        h.record(doc(0.2), g.end_frame(false, Some(other)));
        // The next field's typing is a step of its own.
        g.begin_frame(false, Some(other));
        h.record(doc(0.25), g.end_frame(false, Some(other)));
        assert_eq!(h.undo(doc(0.3)).unwrap().settings.grip, 0.25);
        assert_eq!(h.undo(doc(0.25)).unwrap().settings.grip, 0.5, "before the typing");
        assert!(!h.can_undo());
    }

    #[test]
    fn entering_the_same_field_again_or_pressing_is_a_new_step() {
        let field = egui::Id::unique("friction");
        let mut g = Grouping::default();
        let mut h = History::default();
        g.begin_frame(false, Some(field));
        h.record(doc(1.0), g.end_frame(false, None));
        g.begin_frame(false, None);
        assert_eq!(g.end_frame(false, None), None, "no field, no press: no group");
        g.begin_frame(false, Some(field));
        h.record(doc(2.0), g.end_frame(false, Some(field)));
        // A press while the field has the focus is the press's step.
        g.begin_frame(true, Some(field));
        h.record(doc(3.0), g.end_frame(true, Some(field)));
        g.begin_frame(false, Some(field));
        h.record(doc(3.5), g.end_frame(true, Some(field)));
        assert_eq!(h.undo(doc(4.0)).unwrap().settings.grip, 3.0);
        assert_eq!(h.undo(doc(3.0)).unwrap().settings.grip, 2.0);
        assert_eq!(h.undo(doc(2.0)).unwrap().settings.grip, 1.0);
    }

    #[test]
    fn the_depth_is_capped() {
        let mut h = History::default();
        for k in 0..UNDO_DEPTH + 10 {
            h.record(doc(k as f64), None);
        }
        let mut n = 0;
        let mut oldest = None;
        while let Some(d) = h.undo(doc(-1.0)) {
            oldest = Some(d.settings.grip);
            n += 1;
        }
        assert_eq!(n, UNDO_DEPTH);
        assert_eq!(oldest, Some(10.0), "the oldest steps went first");
    }
}
