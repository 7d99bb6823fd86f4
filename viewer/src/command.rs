//! Commands: what a panel asks the app to do to the document and the
//! screen, beyond editing the document in place. The panels — the top bar,
//! the side panel, the keyboard, the link's notes and *Copy link*, the
//! tour's card and invitation — read the document and the model and queue
//! what they want done in a [`Commands`]; none of them is the app or
//! reaches into it. The app applies the queue once per frame, after every
//! panel, and before it commits the frame's change as one undo step
//! (`ViewerApp::apply`), so a button, a key, a tour step, a link and a file
//! change the document the same way. (Rerun's viewer works the same way:
//! its panels send `SystemCommand`s that the app applies once per frame.)

pub use crate::export::SaveKind;

/// One thing the app is asked to do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Command {
    /// Apply a link (`key=value&…`, DESIGN §6.6's view string).
    OpenLink(String),
    /// Start the tour at its first step (or restart it).
    StartTour,
    /// Go to tour step `k` (1-based): set the state it starts from.
    TourGo(usize),
    /// Leave the tour; what is on screen stays.
    LeaveTour,
    /// Put back what was on screen before the tour began.
    RestoreBeforeTour,
    /// Keep what is on screen after the tour, and forget what was before.
    KeepAfterTour,
    /// Hide the tour's invitation for good.
    DismissInvitation,
    /// Load the scenario picker's entry `i`, unless it is the one shown.
    PickScenario(usize),
    /// Undo the last change (Ctrl+Z, the top bar's Undo).
    Undo,
    /// Redo what Undo undid (Ctrl+Shift+Z, the top bar's Redo).
    Redo,
    /// *Open…*: the system's file dialog (the Open window where there is
    /// none), or the browser's file picker.
    OpenFile,
    /// *Save as TOML…*, *Export PNG*, *Export plan JSON*: ask where, then save.
    Save(SaveKind),
    /// Open (`true`) or close a window, or the narrow layout's drawer.
    Show(Window, bool),
    /// Plan a regrasp on the Plan tab, unless a run is going on (key P).
    PlanRegrasp,
    /// Play or pause the plan's playback (Space, K).
    PlayPause,
    /// Go to the next (`true`) or the previous push of the plan (`.` and `,`).
    StepPush(bool),
    /// Put the link to what is on screen on the clipboard (*Copy link*).
    CopyLink,
    /// Forget the notes of the last link (their *dismiss*).
    DismissLinkNotes,
    /// The side panel's controls edited the document's settings in place:
    /// validate them; a refusal is shown under `control` (its label), or
    /// above the controls when `None`.
    Edited {
        /// The label of the control that made the edit.
        control: Option<String>,
    },
}

/// A window the app shows, or the narrow layout's controls drawer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    /// The controls drawer (narrow layout; the wide one always shows them).
    Controls,
    /// The Keys window: every shortcut.
    Keys,
    /// The glossary.
    Glossary,
    /// The validation window (the 2000-push experiment).
    Validation,
    /// The Open window (desktop, where there is no file dialog).
    Open,
    /// The Save window (desktop, where there is no file dialog); closing it
    /// cancels the save.
    Save,
}

/// A queue of commands, filled while the panels are drawn.
#[derive(Debug, Clone, Default)]
pub struct Commands(Vec<Command>);

impl Commands {
    /// Queue `c`.
    pub fn send(&mut self, c: Command) {
        self.0.push(c);
    }

    /// Everything queued, in order; the queue is left empty.
    pub fn take(&mut self) -> Vec<Command> {
        std::mem::take(&mut self.0)
    }

    /// What is queued, in order (tests read it).
    pub fn queued(&self) -> &[Command] {
        &self.0
    }
}
