//! Commands: what a panel asks the app to do to the document and the
//! screen, beyond editing the document in place. Panels that are not the
//! app — the tour's card and invitation — queue them in a [`Commands`];
//! the app applies the queue once per frame, after every panel, and before
//! it commits the frame's change as one undo step (`ViewerApp::apply`), so
//! a tour step, a link and a file change the document the same way.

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
}
