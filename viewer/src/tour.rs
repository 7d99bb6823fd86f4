//! The guided tour: seven steps across the tabs, each of which sets the
//! state it is about (a link string, which the app applies as it applies
//! any link: `Command::TourGo`), so it sets exactly what a shared link would, frames the part of the screen to
//! look at, says in a few plain sentences what it shows, and asks for one
//! action. The step's confirmation (a line with a painted ✓: the default
//! fonts have no such glyph) appears only once the state says the action's
//! result came about, read from the core's verdicts the model already holds (the probe's exact test and polyhedral cone, the
//! support and weight, the planner's result): the tour never judges a push
//! itself. Offered on first visit by a small invitation in the grasp panel
//! (its dismissal is kept in the browser's local storage, and on the desktop
//! in a file the viewer binary names: [`Tour::remember_in`]), started by the
//! top bar's *Learn*, left at any step with the state kept.
//!
//! Widgets the steps point at record where they were drawn with [`mark`]
//! (`crate::spots`, below the panels and the tour, so neither imports the other);
//! the card and the frames are painted last, on the foreground layer. The
//! tour reads the screen ([`Screen`]) and asks the app for changes through
//! [`Commands`]; it never reaches into the app.

use crate::command::{Command, Commands};
use crate::document::{Document, Tab};
use crate::model::{GraspState, Model};
pub use crate::spots::{Spot, clear_marks, mark, marked};
use crate::ui::plan_view::PlanView;
use egui::{Color32, Id, LayerId, Order, Rect, RichText, Stroke};
use motioncone_core::gravity::SupportKind;

/// The colour of the tour's frames and card border.
pub const HIGHLIGHT: Color32 = Color32::from_rgb(214, 40, 160);

/// One step: its title, what it shows, and what it points at.
#[derive(Debug, Clone, Copy)]
pub struct Step {
    /// A few words.
    pub title: &'static str,
    /// Two or three plain sentences: what the highlighted part shows.
    pub text: &'static str,
    /// What is framed.
    pub spots: &'static [Spot],
    /// The state the step starts from, as a link (`crate::link`).
    pub setup: &'static str,
}

/// The steps, in order.
pub const STEPS: [Step; TOUR_STEPS] = [
    Step {
        title: "A direction in a cone",
        text: "A twist is a velocity of the object in the grasp: sliding (Vx, Vz) and turning (ωy). Each \
               pusher's motion cone holds the twists it can cause while it sticks to the object. The probe \
               now points down, where no pusher can push at this grip: every row says slips.",
        spots: &[Spot::Slice, Spot::Probe],
        setup: "scenario=t-shape-regrasp&tab=twist&grip=25&probe=0,-10,0&omega=0",
    },
    Step {
        title: "When the grip drops",
        text: "The fingers' friction resists the object sliding in the grasp, and it grows with the grip. \
               This probe (left and up) is one the right pusher can cause at 25 N: its row says sticks, \
               and the last column says from which grip on.",
        spots: &[Spot::Grip, Spot::Probe],
        setup: "scenario=t-shape-regrasp&tab=twist&grip=25&probe=-10,5,0&omega=0",
    },
    Step {
        title: "Where the cone comes from",
        text: "The ellipsoid holds every force and moment the fingers' friction can resist. The pusher can \
               press with any force in its friction cone, and the fingers must also carry the weight. \
               Where that shifted cone meets the ellipsoid lies the wrench set.",
        spots: &[Spot::Lesson, Spot::WrenchView],
        setup: "scenario=t-shape-regrasp&tab=wrench&step=1&grip=25",
    },
    Step {
        title: "Gravity curves the cone",
        text: "The wire cones are the cones the object would have without its weight. The weight shifts \
               the pusher's cone off the ellipsoid's centre, so the exact cones bend away from the wire \
               ones, the more so the lighter the grip (10 N here).",
        spots: &[Spot::Plane, Spot::TwistView],
        setup: "scenario=t-shape-regrasp&tab=twist&grip=10&probe=-10,5,0&omega=0",
    },
    Step {
        title: "Which pusher moves it which way",
        text: "A pusher can only push, and its friction lets it drag the object a little sideways, so \
               each cone points away from its pusher's face (the grasp on the right shows where each \
               sits). The slice shows the cones' directions of sliding in their colours.",
        spots: &[Spot::Slice, Spot::Probe],
        setup: "scenario=t-shape-regrasp&tab=twist&grip=25&probe=0,-10,0&omega=0",
    },
    Step {
        title: "Polyhedral versus exact",
        text: "The polyhedral cone (outline) has flat faces through the exact cone's edges; the exact \
               cone (filled) curves with gravity. Where they disagree the slice is hatched: a planner \
               trusting the polyhedral cone there refuses pushes that work, or plans pushes that slip.",
        spots: &[Spot::Slice, Spot::Probe],
        setup: "scenario=t-shape-regrasp&tab=twist&grip=25&probe=0,-10,0&omega=0",
    },
    Step {
        title: "Plan a regrasp",
        text: "The planner moves the object in the grasp from start to goal by a chain of pushes, each \
               one inside a motion cone, so each one sticks. Its tree grows in the box under the planner's \
               buttons, above the cones; the grasp view plays the plan back with the active pusher's force.",
        spots: &[Spot::PlanControls],
        setup: "scenario=t-shape-regrasp&tab=plan&grip=25&pose=0,0,0",
    },
];

/// The number of steps (kept in `crate::tables`, where the link reads it).
pub use crate::tables::TOUR_STEPS;

/// The tour's state.
#[derive(Debug, Clone, Default)]
pub struct Tour {
    /// The step shown, 1-based; `None` when no tour runs.
    pub step: Option<usize>,
    /// The first-visit invitation was dismissed (or the tour started).
    pub invitation_dismissed: bool,
    /// Step 5: the pushers whose row has said *sticks* since it began.
    pub seen: Vec<bool>,
    /// The document before the tour began, offered back on leaving.
    pub before: Option<Document>,
    /// The tour was left and `before` is on offer (the card asks).
    pub offer_restore: bool,
    /// Desktop: the file whose existence says the invitation was dismissed
    /// (`None`: nothing is remembered, as in tests).
    #[cfg(not(target_arch = "wasm32"))]
    remembered_in: Option<std::path::PathBuf>,
}

/// What a step's setup link sets, in words with units, for its card:
/// "scenario t-shape-regrasp, the Twist space tab, grip 25 N, …".
pub fn describe_setup(setup: &str) -> String {
    let (l, _) = crate::link::parse(setup);
    let three = |v: [f64; 3], units: [&str; 3]| {
        v.iter()
            .zip(units)
            .map(|(x, u)| format!("{} {u}", crate::link::num(*x)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut parts = Vec::new();
    if let Some(s) = &l.scenario {
        parts.push(format!("scenario {s}"));
    }
    if let Some(t) = l.tab {
        parts.push(format!("the {} tab", crate::document::tab_title(t)));
    }
    if let Some(k) = l.step {
        parts.push(format!("lesson step {k}"));
    }
    if let Some(g) = l.grip {
        parts.push(format!("grip {} N", crate::link::num(g)));
    }
    if let Some(p) = l.probe {
        parts.push(format!("probe ({})", three(p, ["mm/s", "mm/s", "deg/s"])));
    }
    if let Some(p) = l.pose {
        parts.push(format!("pose ({})", three(p, ["mm", "mm", "deg"])));
    }
    if let Some(w) = l.omega {
        parts.push(format!("slice ω {} deg/s", crate::link::num(w)));
    }
    parts.join(", ")
}

/// The local storage key keeping the invitation's dismissal (browser).
#[cfg(target_arch = "wasm32")]
const DISMISSED_KEY: &str = "motioncone-tour-invitation";

#[cfg(target_arch = "wasm32")]
fn storage() -> Option<web_sys::Storage> {
    web_sys::window()?.local_storage().ok().flatten()
}

impl Tour {
    /// A new tour state; in the browser, the invitation stays dismissed once it was.
    pub fn new() -> Self {
        #[cfg(target_arch = "wasm32")]
        let dismissed = storage()
            .and_then(|s| s.get_item(DISMISSED_KEY).ok().flatten())
            .is_some();
        #[cfg(not(target_arch = "wasm32"))]
        let dismissed = false;
        Self {
            invitation_dismissed: dismissed,
            ..Self::default()
        }
    }

    /// Desktop: remember the invitation's dismissal in the file `path`
    /// (created with its directory on dismissal); if it exists, the
    /// invitation was dismissed before and is not offered again. The viewer
    /// binary names a file in the user's configuration directory; the
    /// library does not, so tests never read or write it.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn remember_in(&mut self, path: std::path::PathBuf) {
        if path.exists() {
            self.invitation_dismissed = true;
        }
        self.remembered_in = Some(path);
    }

    /// Hide the invitation for good (remembered in the browser, and on the
    /// desktop where [`remember_in`](Self::remember_in) named a file).
    pub fn dismiss_invitation(&mut self) {
        self.invitation_dismissed = true;
        #[cfg(target_arch = "wasm32")]
        if let Some(s) = storage() {
            let _ = s.set_item(DISMISSED_KEY, "dismissed");
        }
        // Losing this only means the invitation is offered once more: no
        // reason to bother the user with an error.
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(path) = &self.remembered_in {
            let _ = path
                .parent()
                .map_or(Ok(()), std::fs::create_dir_all)
                .and_then(|()| std::fs::write(path, "dismissed\n"));
        }
    }
}

/// What the tour reads of the screen to judge a step: the model shown
/// (the core's verdicts), the document, the plan and the wrench lesson's
/// pusher.
pub struct Screen<'a> {
    /// The model shown, if the settings have one.
    pub model: Option<&'a Model>,
    /// The document shown.
    pub doc: &'a Document,
    /// Planning and playback.
    pub plan: &'a PlanView,
    /// The wrench lesson's pusher.
    pub wrench_pusher: usize,
}

impl Tour {
    /// Show step `k` without changing the state (a link's `tour` key; the
    /// app's `TourGo` sets the state first).
    pub fn show_step(&mut self, k: Option<usize>, doc: &mut Document) {
        if k.is_some() {
            self.invitation_dismissed = true;
        }
        // Step 4 is about the wire cones, which a link does not carry.
        if k == Some(4) {
            doc.layers.gravity_free = true;
        }
        self.step = k;
        self.seen.clear();
    }

    /// Leave the tour; everything on screen stays as it is, and the card
    /// offers to restore what was there before the tour.
    pub fn leave(&mut self) {
        self.step = None;
        self.seen.clear();
        self.offer_restore = self.before.is_some();
    }

    /// The one action the current step asks for.
    pub fn action(&self, m: Option<&Model>) -> String {
        match self.step {
            Some(1) => "Click inside a filled wedge of the slice (or type a probe, e.g. Vx −10, Vz 5): a \
                        twist inside some pusher's cone."
                .into(),
            Some(2) => {
                let min = (m.and_then(|m| m.pushers.iter().find(|p| p.name == "right")))
                    .and_then(|p| p.probe?.interval)
                    .map_or("its threshold".into(), |iv| format!("{:.1} N", iv.min));
                format!("Drag the grip force slider below {min} and watch the right row.")
            }
            Some(3) => "Press Next > above the picture until step 4, the wrench set.".into(),
            Some(4) => "Set the gravity plane (side panel) to horizontal: the object lies on a table.".into(),
            Some(5) => "Set the probe (click in the slice) so that each pusher's row says sticks in turn: \
                        left, right and bottom."
                .into(),
            Some(6) => "Click in a hatched part of the slice.".into(),
            Some(7) => "Press Plan regrasp; the plan plays back by itself.".into(),
            _ => String::new(),
        }
    }

    /// Step 5's progress: the pushers found so far.
    fn progress(&self, m: Option<&Model>) -> Option<String> {
        let m = m.filter(|_| self.step == Some(5))?;
        let names: Vec<String> = (m.pushers.iter().enumerate())
            .map(|(i, p)| {
                let seen = self.seen.get(i).copied().unwrap_or(false);
                format!("{} {}", p.name, if seen { "found" } else { "to go" })
            })
            .collect();
        Some(format!("So far: {}.", names.join(", ")))
    }

    /// The current step's confirmation, once the state shows the action's
    /// result (from the core's verdicts in the model); `None` before.
    pub fn confirmation(&self, screen: &Screen<'_>) -> Option<String> {
        let m = screen.model?;
        let named = |name: &str| m.pushers.iter().find(|p| p.name == name);
        match self.step? {
            1 => {
                let p = m.pushers.iter().find(|p| p.probe.is_some_and(|r| r.sticks))?;
                Some(format!(
                    "Confirmed: {0}'s row says sticks: this twist is inside {0}'s cone, so {0} can move the object \
                     this way without slipping on it.",
                    p.name
                ))
            }
            2 => {
                let r = named("right")?.probe?;
                (m.state != GraspState::Lost && !r.sticks && m.support == SupportKind::Fingers).then(|| {
                    format!(
                        "Confirmed: At {:.2} N the right row says slips: the ellipsoid shrank with the grip, the \
                         weight did not, so the same push now slips.",
                        m.grip
                    )
                })
            }
            3 => {
                let p = m.pushers.get(screen.wrench_pusher)?;
                (screen.doc.tab == Tab::WrenchSpace && screen.doc.lesson_step >= 4 && p.construction.is_some()).then(|| {
                    format!(
                        "Confirmed: Step {}: the black curve bounds {}'s wrench set; the ellipsoid's normals along it \
                         are that pusher's motion cone.",
                        screen.doc.lesson_step, p.name
                    )
                })
            }
            4 => (m.support == SupportKind::Table && m.weight == 0.0).then(|| {
                "Confirmed: On the table no weight acts in the plane (0 N), so each exact cone is its wire \
                 gravity-free cone again: its faces are flat."
                    .to_string()
            }),
            5 => (!self.seen.is_empty() && self.seen.iter().all(|&s| s)).then(|| {
                "Confirmed: Every pusher's row has said sticks: each moves the object its own way, and no push \
                 moves it toward the pusher."
                    .to_string()
            }),
            6 => {
                let p = (m.pushers.iter())
                    .filter(|_| m.state == GraspState::Holds)
                    .find(|p| p.probe.is_some_and(|r| r.sticks != r.in_polyhedral))?;
                let r = p.probe?;
                Some(if r.sticks {
                    format!(
                        "Confirmed: {}: the exact test says sticks, but the twist is outside the polyhedral cone: a \
                         planner using it would never try this push.",
                        p.name
                    )
                } else {
                    format!(
                        "Confirmed: {}: the twist is inside the polyhedral cone, but the exact test says slips: a \
                         planner using it would plan a push that fails.",
                        p.name
                    )
                })
            }
            7 => {
                let o = screen.plan.outcome.as_ref()?;
                (screen.doc.tab == Tab::Plan && o.result.found && screen.plan.time > 0.0).then(|| {
                    format!(
                        "Confirmed: The planner found a regrasp: {} ({}); every step sticks by the exact test, \
                         and the grasp view is playing it.",
                        crate::ui::plan_explain::tally_text(&o.result),
                        crate::ui::plan_explain::step_words(&o.result)
                    )
                })
            }
            _ => None,
        }
    }

    /// The invitation is due: no tour runs, none was just left, and it
    /// was not dismissed.
    pub fn invitation_due(&self) -> bool {
        self.step.is_none() && !self.offer_restore && !self.invitation_dismissed
    }

    /// The invitation as one row (the narrow top bar's): on a phone a card
    /// would cover the foot of the tab.
    pub fn invitation_row(ui: &mut egui::Ui, out: &mut Commands) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("New here?").strong());
            ui.label(format!("A {TOUR_STEPS}-step tour:"));
            invitation_buttons(ui, out);
        });
    }

    /// Each frame, after the panels: follow step 5's progress, then draw
    /// the frames and the card (or the invitation, or the offer to restore)
    /// at the foot of `right`, the grasp panel; in the `narrow` layout the
    /// invitation is the top bar's row instead ([`Tour::invitation_row`]).
    /// The card's buttons queue their commands in `out`.
    pub fn ui(
        &mut self,
        ctx: &egui::Context,
        right: Rect,
        narrow: bool,
        screen: &Screen<'_>,
        out: &mut Commands,
    ) {
        if self.step == Some(5)
            && let Some(m) = screen.model
        {
            let sticking: Vec<bool> = m
                .pushers
                .iter()
                .map(|p| p.probe.is_some_and(|r| r.sticks))
                .collect();
            self.seen.resize(sticking.len(), false);
            for (s, now) in self.seen.iter_mut().zip(sticking) {
                *s |= now;
            }
        }
        let Some(k) = self.step else {
            if self.offer_restore {
                restore_offer(ctx, right, out);
            } else if self.invitation_due() && !narrow {
                invitation(ctx, right, out);
            }
            return;
        };
        // Under popups and menus (Foreground): an open menu covers the frame,
        // not the frame the menu's items.
        let painter = ctx.layer_painter(LayerId::new(Order::Middle, Id::unique("tour highlight")));
        for &spot in STEPS[k - 1].spots {
            if let Some(r) = marked(ctx, spot) {
                painter.rect_stroke(
                    r.expand(3.0),
                    4.0,
                    Stroke::new(3.0, HIGHLIGHT),
                    egui::StrokeKind::Outside,
                );
            }
        }
        let step = STEPS[k - 1];
        let action = self.action(screen.model);
        let confirmation = self.confirmation(screen);
        let progress = self.progress(screen.model);
        let framed: Vec<Rect> = (step.spots.iter())
            .filter_map(|&spot| marked(ctx, spot))
            .collect();
        card(ctx, right, &framed, |ui| {
            ui.label(RichText::new(format!("Tour, step {k} of {TOUR_STEPS}: {}", step.title)).strong());
            ui.label(step.text);
            ui.label(
                RichText::new(format!("This step set: {}.", describe_setup(step.setup)))
                    .color(Color32::from_gray(90)),
            );
            ui.label(
                RichText::new(format!("Try it: {action}"))
                    .strong()
                    .color(HIGHLIGHT),
            );
            if let Some(p) = progress {
                ui.label(p);
            }
            match confirmation {
                Some(c) => {
                    ui.horizontal_top(|ui| {
                        tick(ui);
                        ui.add(egui::Label::new(RichText::new(c).strong().color(DONE)).wrap());
                    });
                }
                None => {
                    ui.label(RichText::new("(waiting for it)").color(Color32::from_gray(110)));
                }
            }
            ui.horizontal_wrapped(|ui| {
                if ui
                    .add_enabled(k > 1, egui::Button::new("Previous step"))
                    .clicked()
                {
                    out.send(Command::TourGo(k - 1));
                }
                if k < TOUR_STEPS {
                    if ui.button("Next step").clicked() {
                        out.send(Command::TourGo(k + 1));
                    }
                } else if ui.button("Finish tour").clicked() {
                    out.send(Command::LeaveTour);
                }
                if ui
                    .button("Leave tour")
                    .on_hover_text(
                        "Stop the tour; what is on screen stays, and you may restore what was before.",
                    )
                    .clicked()
                {
                    out.send(Command::LeaveTour);
                }
            });
        });
    }
}

/// The invitation's two answers, on the card and on the narrow row.
fn invitation_buttons(ui: &mut egui::Ui, out: &mut Commands) {
    if ui.button("Start the tour").clicked() {
        out.send(Command::StartTour);
    }
    if ui.button("No thanks").clicked() {
        out.send(Command::DismissInvitation);
    }
}

fn restore_offer(ctx: &egui::Context, right: Rect, out: &mut Commands) {
    card(ctx, right, &[], |ui| {
        ui.label(RichText::new("You left the tour.").strong());
        ui.label(
            "The tour set its own scenario, grip, probe and tab. Put back what was on screen \
             before it began, or keep what is here now?",
        );
        ui.horizontal_wrapped(|ui| {
            if ui.button("Restore what I had").clicked() {
                out.send(Command::RestoreBeforeTour);
            }
            if ui.button("Keep this").clicked() {
                out.send(Command::KeepAfterTour);
            }
        });
    });
}

fn invitation(ctx: &egui::Context, right: Rect, out: &mut Commands) {
    card(ctx, right, &[], |ui| {
        ui.label(RichText::new("New here?").strong());
        ui.label(format!(
            "A guided tour in {TOUR_STEPS} steps shows what a motion cone is, with one thing to try per \
             step. Learn (top bar) starts it any time."
        ));
        ui.horizontal_wrapped(|ui| invitation_buttons(ui, out));
    });
}

/// The colour of a confirmation.
pub const DONE: Color32 = Color32::from_rgb(20, 130, 40);

/// A check mark, painted (the default fonts have no ✓).
fn tick(ui: &mut egui::Ui) {
    let (r, _) = ui.allocate_exact_size(egui::vec2(16.0, 16.0), egui::Sense::hover());
    let p = |x: f32, y: f32| r.left_top() + egui::vec2(x, y) * r.width();
    let stroke = Stroke::new(2.5, DONE);
    ui.painter().line_segment([p(0.15, 0.55), p(0.4, 0.8)], stroke);
    ui.painter().line_segment([p(0.4, 0.8), p(0.9, 0.2)], stroke);
}

fn card_id() -> Id {
    Id::unique("tour card")
}

/// Where the tour's card (or the invitation) was drawn last, if it was.
pub fn card_rect(ctx: &egui::Context) -> Option<Rect> {
    ctx.memory(|m| m.area_rect(card_id()))
}

/// The rectangles of the windows open on screen (the glossary, Keys, the
/// curved faces…: egui's windows are its areas on the middle layer).
fn open_windows(ctx: &egui::Context) -> Vec<Rect> {
    ctx.memory(|m| {
        (m.areas().visible_layer_ids().into_iter())
            .filter(|l| l.order == Order::Middle)
            .filter_map(|l| m.area_rect(l.id))
            .collect()
    })
}

/// Where a card of `size` goes: the first of `places` (their top-left
/// corners, in order of preference) that covers no open window of
/// `windows` and none of the framed `spots`; failing that, the one that
/// covers the least, a window's area counting four times a spot's (the
/// step may send the reader to a spot, but a window is what they opened
/// to read).
pub fn place_card(size: egui::Vec2, places: &[egui::Pos2], windows: &[Rect], spots: &[Rect]) -> egui::Pos2 {
    let covered = |at: egui::Pos2| {
        let card = Rect::from_min_size(at, size);
        let area = |rs: &[Rect]| -> f32 {
            rs.iter()
                .map(|r| r.intersect(card))
                .filter(|r| r.is_positive())
                .map(|r| r.area())
                .sum()
        };
        4.0 * area(windows) + area(spots)
    };
    let mut best: Option<(egui::Pos2, f32)> = None;
    for &at in places {
        let c = covered(at);
        if best.is_none_or(|(_, b)| c < b) {
            best = Some((at, c));
        }
    }
    best.map_or(egui::Pos2::ZERO, |(at, _)| at)
}

/// A card as wide as `right`, the grasp panel (the tab, in the narrow
/// layout): at its foot where that covers nothing ([`place_card`]), else at
/// its top, else at the foot or the top of the rest of the window below
/// the top bar, whichever covers no open window and none of the step's
/// framed `spots`.
fn card(ctx: &egui::Context, right: Rect, spots: &[Rect], add: impl FnOnce(&mut egui::Ui)) {
    let margin = 6.0;
    let width = right.width() - 2.0 * margin;
    // Laid out at its last size (the first frame: a guess, redone below).
    let size = card_rect(ctx).map_or(egui::vec2(width, 200.0), |r| egui::vec2(width, r.height()));
    let screen = ctx.content_rect();
    let (top, foot) = (right.top() + margin, right.bottom() - margin - size.y);
    let lefts = [
        right.left() + margin,
        screen.right() - margin - width,
        screen.center().x - 0.5 * width,
        screen.left() + margin,
    ];
    let mut places = vec![egui::pos2(lefts[0], foot), egui::pos2(lefts[0], top)];
    for x in lefts {
        places.push(egui::pos2(x, screen.bottom() - margin - size.y));
        places.push(egui::pos2(x, top));
    }
    let at = place_card(size, &places, &open_windows(ctx), spots);
    let drawn = egui::Area::new(card_id())
        .order(Order::Foreground)
        .fixed_pos(at)
        .show(ctx, |ui| {
            egui::Frame::popup(ui.style())
                .stroke(Stroke::new(2.0, HIGHLIGHT))
                .inner_margin(10.0)
                .show(ui, |ui| {
                    ui.set_width(width - 24.0);
                    add(ui);
                })
                .response
                .rect
        })
        .inner;
    // The place was chosen by the card's last size: when the text changed
    // its height, lay the frame out again rather than show it misplaced.
    if (drawn.height() - size.y).abs() > 0.5 {
        ctx.request_discard("the tour card changed height");
    }
}
