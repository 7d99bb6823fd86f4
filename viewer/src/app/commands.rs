//! The app applying the panels' commands (`crate::command`): the tour's
//! steps through the same link code a shared link takes, and what the
//! tour reads back for its card and for tests.

use super::ViewerApp;
use crate::command::Command;

impl ViewerApp {
    /// Do what command `c` asks (`crate::command`); the frame's commit makes
    /// its change one undo step.
    pub fn apply(&mut self, c: Command) {
        match c {
            Command::OpenLink(text) => self.open_link(&text),
            Command::StartTour => {
                self.tour.dismiss_invitation();
                if self.tour.step.is_none() {
                    self.tour.before = Some(self.doc.clone());
                    self.plan_before_tour = Some(std::mem::take(&mut self.plan));
                }
                self.tour.offer_restore = false;
                self.apply(Command::TourGo(1));
            }
            Command::TourGo(k) => {
                let k = k.clamp(1, crate::tour::TOUR_STEPS);
                self.open_link(crate::tour::STEPS[k - 1].setup);
                self.doc.layers.gravity_free = k == 4;
                self.twist.camera = crate::render::OrbitCamera::default();
                self.wrench.camera = crate::render::OrbitCamera::default();
                self.wrench.pusher = 0;
                self.status = None;
                self.tour.show_step(Some(k), &mut self.doc);
                // From the keyboard, a step about the probe puts the focus
                // in its first field (the button pressed is gone).
                if self.keyboard_nav
                    && crate::tour::STEPS[k - 1]
                        .spots
                        .contains(&crate::tour::Spot::Probe)
                {
                    self.twist.focus_probe_field();
                }
            }
            Command::LeaveTour => self.tour.leave(),
            Command::RestoreBeforeTour => {
                if let Some(b) = self.tour.before.take() {
                    self.doc = b;
                    self.status = Some("restored what was on screen before the tour".into());
                    if let Some(p) = self.plan_before_tour.take() {
                        self.plan = p;
                    }
                    self.edited();
                }
                self.tour.offer_restore = false;
            }
            Command::KeepAfterTour => {
                self.tour.before = None;
                self.plan_before_tour = None;
                self.tour.offer_restore = false;
            }
            Command::DismissInvitation => self.tour.dismiss_invitation(),
        }
    }

    /// The tour step shown, 1-based.
    pub fn tour_step(&self) -> Option<usize> {
        self.tour.step
    }

    /// The one action the tour's current step asks for.
    pub fn tour_action(&self) -> String {
        self.tour.action(self.model.as_ref())
    }

    /// The tour's current step's confirmation, once the screen shows it.
    pub fn tour_confirmation(&self) -> Option<String> {
        self.tour.confirmation(&crate::tour::Screen {
            model: self.model.as_ref(),
            doc: &self.doc,
            plan: &self.plan,
            wrench_pusher: self.wrench.pusher,
        })
    }
}
