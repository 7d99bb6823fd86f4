//! The app applying the panels' commands (`crate::command`): the top bar's
//! files, Undo and windows, the keyboard's shortcuts, the side panel's
//! edits and *Copy link*, the tour's steps through the same link code a
//! shared link takes; and what the tour reads back for its card and for
//! tests.

use super::ViewerApp;
use crate::command::{Command, Window};
use crate::document::Tab;

impl ViewerApp {
    /// Do what command `c` asks (`crate::command`); the frame's commit makes
    /// its change one undo step. `ctx`: for the clipboard, the file picker
    /// and the screenshot an export takes.
    pub fn apply(&mut self, ctx: &egui::Context, c: Command) {
        match c {
            Command::OpenLink(text) => self.open_link(&text),
            Command::StartTour => {
                self.tour.dismiss_invitation();
                if self.tour.step.is_none() {
                    self.tour.before = Some(self.doc.clone());
                    self.plan_before_tour = Some(std::mem::take(&mut self.plan));
                }
                self.tour.offer_restore = false;
                self.tour_go(1);
            }
            Command::TourGo(k) => self.tour_go(k),
            Command::LeaveTour => self.tour.leave(),
            Command::RestoreBeforeTour => {
                if let Some(b) = self.tour.before.take() {
                    self.doc = b;
                    self.status.say("restored what was on screen before the tour");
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
            Command::PickScenario(pick) => self.pick_scenario(pick),
            Command::Undo => self.undo(),
            Command::Redo => self.redo(),
            Command::OpenFile => self.open_dialog(ctx),
            Command::Save(kind) => self.save(ctx, kind),
            Command::Show(w, open) => self.show_window(w, open),
            Command::PlanRegrasp => {
                self.doc.tab = Tab::Plan;
                if !self.plan.running()
                    && let Ok(s) = self.doc.settings.scenario()
                {
                    self.plan.start(s, self.doc.settings.grip);
                }
            }
            Command::PlayPause => self.plan.play_pause(),
            Command::StepPush(forward) => self.plan.step_push(forward),
            Command::CopyLink => self.copy_link(ctx),
            Command::DismissLinkNotes => self.link_notes.clear(),
            Command::Edited { control } => {
                self.edited();
                // A refusal of this edit is shown under the control that made it.
                if let Some(r) = &mut self.refusal {
                    r.control = control;
                }
            }
        }
    }

    /// Go to tour step `k` (1-based): set the state it starts from.
    pub(crate) fn tour_go(&mut self, k: usize) {
        let k = k.clamp(1, crate::tour::TOUR_STEPS);
        self.open_link(crate::tour::STEPS[k - 1].setup);
        self.doc.layers.gravity_free = k == 4;
        self.twist.camera = crate::render::OrbitCamera::default();
        self.wrench.camera = crate::render::OrbitCamera::default();
        self.wrench.pusher = 0;
        self.status.clear();
        self.tour.show_step(Some(k), &mut self.doc);
        // From the keyboard, a step about the probe puts the focus in its
        // first field (the button pressed is gone).
        if self.keyboard.nav
            && crate::tour::STEPS[k - 1]
                .spots
                .contains(&crate::spots::Spot::Probe)
        {
            self.twist.focus_probe_field();
        }
    }

    /// Load the picker's scenario `pick` if it is not the one shown.
    fn pick_scenario(&mut self, pick: usize) {
        if pick != self.doc.selected
            && let Some((name, text)) = self.scenarios.get(pick).cloned()
        {
            self.doc.selected = pick;
            self.load(&name, &text);
        }
    }

    /// Open or close window `w` (or the drawer).
    fn show_window(&mut self, w: Window, open: bool) {
        match w {
            Window::Controls => self.controls_open = open,
            Window::Keys => self.keys_help = open,
            Window::Glossary => self.glossary = open,
            Window::Validation => self.twist.validation.open = open,
            #[cfg(not(target_arch = "wasm32"))]
            Window::Open => self.open_window.open = open,
            #[cfg(not(target_arch = "wasm32"))]
            Window::Save => {
                // The Save window opens with a save to ask about
                // (`save`); closing it cancels that save.
                if !open && self.save_window.is_open() {
                    self.save_window.close();
                    self.status.say("Save cancelled");
                }
            }
            #[cfg(target_arch = "wasm32")]
            Window::Open | Window::Save => {}
        }
    }

    /// Open…: the system's dialog, or the browser's file picker.
    fn open_dialog(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = ctx;
            match self.dialogs.open_path() {
                Some(path) => self.open_path(&path),
                None if self.dialogs.unavailable() => {
                    self.open_window.open = true;
                    self.status.say("no file dialog here: choose in the Open window");
                }
                None => {}
            }
        }
        // The browser's picker may open behind or after this frame, and a
        // cancelled one says nothing: say what is awaited.
        #[cfg(target_arch = "wasm32")]
        match crate::files::pick_in_browser(std::sync::Arc::clone(&self.arrivals), ctx.clone()) {
            Ok(()) => self
                .status
                .say("Open…: choose a scenario .toml in the browser's file picker"),
            Err(e) => self.status.say(format!("could not open the file picker: {e:?}")),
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
