//! The status line's message, and when it goes stale.
//!
//! A message answers the action that made it ("saved …", "copied the
//! link", "undid the last change"): it stays while the user reads it — the
//! pointer moving, hovering it for the whole text, frames going by — and
//! goes at their next action: a click or a tap, a key, an edit of the
//! document or the view (a tab, a slider, a drag on the grasp), a command.
//! An action that says something replaces the message with its own, so the
//! line never shows what an earlier action did beside the result of a
//! later one.

/// The status line's message and whether it is news.
#[derive(Debug, Clone, Default)]
pub struct Status {
    text: Option<String>,
    /// How many messages were said so far.
    said: u64,
    /// `said` at the end of the last frame: a frame that ends with it
    /// unchanged said nothing (a message said between frames — a file
    /// named on the command line, a test's call — counts for the next).
    seen: u64,
}

impl Status {
    /// Say `text` on the status line, in place of what it said.
    pub fn say(&mut self, text: impl Into<String>) {
        self.text = Some(text.into());
        self.said += 1;
    }

    /// Clear the line.
    pub fn clear(&mut self) {
        self.text = None;
    }

    /// The message shown, if any.
    pub fn text(&self) -> Option<&str> {
        self.text.as_deref()
    }

    /// The end of a frame: if the user acted in it and nothing was said
    /// since the last frame's end, the message belongs to an earlier action
    /// and goes.
    pub fn end_frame(&mut self, acted: bool) {
        if acted && self.said == self.seen {
            self.text = None;
        }
        self.seen = self.said;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_message_stays_until_the_next_action_that_says_nothing() {
        let mut s = Status::default();
        s.say("copied the link");
        s.end_frame(true);
        assert_eq!(
            s.text(),
            Some("copied the link"),
            "the action's own frame keeps it"
        );
        // Frames go by, the pointer moves: it stays.
        for _ in 0..3 {
            s.end_frame(false);
        }
        assert_eq!(s.text(), Some("copied the link"));
        // Another action that says the same again keeps it, as its own.
        s.say("copied the link");
        s.end_frame(true);
        assert_eq!(s.text(), Some("copied the link"));
        // The next action says nothing: the message is stale and goes.
        s.end_frame(true);
        assert_eq!(s.text(), None);
        // Said between frames (a file named on the command line), it is
        // the next frame's news, whatever that frame changes.
        s.say("loaded mine.toml");
        s.end_frame(true);
        assert_eq!(s.text(), Some("loaded mine.toml"));
    }
}
