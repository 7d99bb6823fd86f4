//! [`ViewerApp`]: the eframe application — its state and each frame.
//! Scenarios arriving are in `loading.rs`, the panels' sizes and the narrow
//! layout's drawer in `layout.rs`, the commands the panels queue in
//! `commands.rs` and the Plan tab's frame in `plan_tab.rs`. Each frame it re-validates the settings through the core and asks
//! the core for the model (a few hundred microseconds), so every control is
//! live and nothing can go stale. An edit the core refuses is reverted, so
//! the controls always show the state the pictures show, and the reason
//! stays beside the control until the next edit. The panels — the top bar
//! (`ui::top_bar`), the side panel (`ui::side_panel`, with the link's notes
//! and *Copy link*, `ui::share`), the keyboard (`ui::keys`: shortcuts,
//! Escape, the focus ring) and the tour — read the document and the model,
//! and queue [`Command`](crate::command::Command)s, which `commands.rs`
//! applies once per frame after every panel; applying links is in
//! `links.rs`, the status line's message and when it goes stale in
//! `status.rs`.
//!
//! Two layouts, chosen by the window's width ([`is_narrow`]): from
//! [`NARROW_BELOW`] points up, the controls on the left, the tab in the
//! middle and the grasp on the right, all always shown; below it (phones,
//! tablets in portrait) the tab takes the whole window and the controls,
//! with the grasp above them, are a drawer toggled by the top bar's
//! *Controls* (closed at start): a sheet along the bottom on a portrait
//! window, a panel on the left on a landscape one.

use crate::assets::SCENARIOS;
use crate::command::Commands;
use crate::document::{Document, Grouping, History};
use crate::files::Dialogs;
use crate::model::{Model, Settings};
use crate::render::callback::Renderers;
use crate::ui::controls::Refusal;
use crate::ui::{
    grasp_view::{self, Motion},
    plan_view::PlanView,
    twist_view::TwistView,
    wrench_view::WrenchView,
};
use eframe::egui;
use egui::Color32;
use motioncone_core::Pose;
use motioncone_core::units::twist_to_display;
use std::sync::{Arc, Mutex};

mod commands;
mod layout;
mod links;
mod loading;
mod plan_tab;
mod saving;
mod status;

pub use crate::document::{Tab, tab_title};
pub use layout::{
    NARROW_BELOW, PanelRects, TOOLTIP_WIDTH, drawer_size, is_narrow, left_width, right_width, tooltip_width,
};
pub use status::Status;

pub use crate::files::Arrival;

/// The whole app.
pub struct ViewerApp {
    /// Scenario sources the picker offers: `(name, TOML)`, embedded first.
    pub(crate) scenarios: Vec<(String, String)>,
    /// What the user edits: the scenario and what is on screen of it.
    pub doc: Document,
    /// The last settings the core accepted (what a refused edit reverts to).
    last_good: Settings,
    /// Undo and Redo (`crate::document`).
    pub(crate) history: History,
    /// The document as last committed to the history.
    committed: Document,
    /// Which undo step a frame's change joins: a press's changes, and a
    /// text field's while it has the focus, are one step each.
    grouping: Grouping,
    /// The twist-space view.
    pub twist: TwistView,
    /// The wrench-space lesson.
    pub wrench: WrenchView,
    /// Planning and playback.
    pub plan: PlanView,
    /// The Plan tab as it was when the tour began: its steps open other
    /// scenarios, so *Restore what I had* puts this back with the document.
    plan_before_tour: Option<PlanView>,
    /// The file dialogs (the system's; tests script them).
    pub dialogs: Box<dyn Dialogs>,
    model: Option<Model>,
    /// The model's not-certain part is out of date ([`Self::finish_uncertain`]).
    uncertain_due: bool,
    /// The model's slice is the one from before the drag under way
    /// ([`Self::finish_uncertain`] recomputes it on release).
    slice_due: bool,
    /// A pointer button (or a finger) was held at the frame's start.
    pointer_down: bool,
    /// The last edit the core refused (reverted), until the next edit.
    pub(crate) refusal: Option<Refusal>,
    /// Why the last file could not be loaded.
    pub(crate) load_error: Option<String>,
    /// The status line's message (`status.rs`).
    pub(crate) status: Status,
    pub(crate) screenshot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    /// Where the screenshot being taken goes.
    #[cfg(not(target_arch = "wasm32"))]
    pub(crate) png_target: Option<std::path::PathBuf>,
    #[cfg(target_arch = "wasm32")]
    pub(crate) png_target: Option<String>,
    /// Dropped or picked files whose bytes have been read.
    pub(crate) arrivals: Arc<Mutex<Vec<Arrival>>>,
    /// The glossary window is open (the top bar's Glossary button).
    pub glossary: bool,
    /// What the last link (URL fragment or `--view`) could not set.
    pub(crate) link_notes: Vec<String>,
    /// The guided tour (`crate::tour`).
    pub tour: crate::tour::Tour,
    /// What the panels asked for this frame (`crate::command`).
    pub(crate) commands: Commands,
    /// The URL fragment last read or written (browser).
    #[cfg(target_arch = "wasm32")]
    pub(crate) fragment: Option<String>,
    /// The controls drawer is open (the narrow layout; the wide one always
    /// shows the controls).
    pub controls_open: bool,
    /// The Keys window (the top bar's *Keys*, or `?`) is open.
    pub keys_help: bool,
    /// Where each document came from and saves to (`crate::origin`).
    pub(crate) origins: crate::origin::Origins,
    /// Save as… without a file dialog (`ui::save_window`).
    #[cfg(not(target_arch = "wasm32"))]
    pub save_window: crate::ui::save_window::SaveWindow,
    /// The window title last set ([`Self::title`]).
    shown_title: Option<String>,
    /// Open… without a file dialog (`ui::open_window`).
    #[cfg(not(target_arch = "wasm32"))]
    pub open_window: crate::ui::open_window::OpenWindow,
    /// The keyboard's state (`ui::keys`).
    keyboard: crate::ui::keys::Keyboard,
    /// The tour step the narrow layout last opened the drawer for.
    tour_seen: Option<usize>,
    has_3d: bool,
    panels: PanelRects,
}

impl ViewerApp {
    /// The app on the default scenario (the T-shape regrasp); installs the 3D
    /// renderer when eframe runs on wgpu.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(rs) = &cc.wgpu_render_state {
            Renderers::install(rs);
        }
        // The 3D views and the grasp are drawn on light backgrounds.
        cc.egui_ctx.set_theme(egui::Theme::Light);
        crate::fonts::install(&cc.egui_ctx);
        let scenarios: Vec<(String, String)> = SCENARIOS
            .iter()
            .map(|(n, t)| ((*n).to_string(), (*t).to_string()))
            .collect();
        let (name, text) = SCENARIOS[0];
        // The embedded files are checked by `assets::tests`.
        let settings = Settings::from_toml(text, name).expect("the embedded default scenario loads");
        #[cfg(not(target_arch = "wasm32"))]
        let dialogs: Box<dyn Dialogs> = Box::new(crate::files::SystemDialogs::default());
        #[cfg(target_arch = "wasm32")]
        let dialogs: Box<dyn Dialogs> = Box::new(crate::files::ScriptedDialogs::default());
        let mut origins = crate::origin::Origins::default();
        origins.arrived(name, text, None, &settings);
        let doc = Document::new(settings, 0);
        let mut app = Self {
            origins,
            #[cfg(not(target_arch = "wasm32"))]
            save_window: Default::default(),
            shown_title: None,
            scenarios,
            last_good: doc.settings.clone(),
            committed: doc.clone(),
            doc,
            history: History::default(),
            grouping: Grouping::default(),
            twist: TwistView::default(),
            wrench: WrenchView::default(),
            plan: PlanView::default(),
            plan_before_tour: None,
            dialogs,
            model: None,
            uncertain_due: false,
            slice_due: false,
            pointer_down: false,
            refusal: None,
            load_error: None,
            status: Status::default(),
            screenshot: Arc::default(),
            png_target: None,
            arrivals: Arc::default(),
            glossary: false,
            link_notes: Vec::new(),
            tour: crate::tour::Tour::new(),
            commands: Commands::default(),
            #[cfg(target_arch = "wasm32")]
            fragment: None,
            controls_open: false,
            keys_help: false,
            #[cfg(not(target_arch = "wasm32"))]
            open_window: Default::default(),
            keyboard: Default::default(),
            tour_seen: None,
            has_3d: cc.wgpu_render_state.is_some(),
            panels: PanelRects::default(),
        };
        #[cfg(target_arch = "wasm32")]
        if let Some(rs) = &cc.wgpu_render_state
            && let Some(note) = renderer_note(rs.adapter.get_info().backend)
        {
            app.status.say(note);
        }
        app.refresh();
        app
    }

    /// The model shown now.
    pub fn model(&self) -> Option<&Model> {
        self.model.as_ref()
    }

    /// Why the last edit or file was refused, if it was (the core's
    /// `file: field: reason`).
    pub fn error(&self) -> Option<String> {
        self.refusal
            .as_ref()
            .map(|r| r.error.to_string())
            .or_else(|| self.load_error.clone())
    }

    /// The status line (the last load or export).
    pub fn status(&self) -> Option<&str> {
        self.status.text()
    }

    /// Where the panels were in the last frame.
    pub fn panels(&self) -> PanelRects {
        self.panels
    }

    /// Plan to the end now, in one call (the snapshot tests).
    pub fn plan_blocking(&mut self) {
        match self.doc.settings.scenario() {
            Ok(s) => {
                let config = self.plan.config(&s, self.doc.settings.grip);
                let r = crate::ui::plan_view::run(s, config, self.plan.budget_ms);
                self.plan.finish(r);
                self.plan.revealed = self
                    .plan
                    .outcome
                    .as_ref()
                    .map_or(0, |o| o.result.tree.nodes.len());
            }
            Err(e) => self.plan.error = Some(e.to_string()),
        }
        self.refresh();
    }

    /// A control changed the settings: forget the last refusal and recompute.
    pub fn edited(&mut self) {
        self.refusal = None;
        self.refresh();
    }

    /// Recompute the model from the settings (and the playback, on the plan
    /// tab). Settings the core refuses are reverted to the last accepted
    /// ones, and the refusal is kept to show beside its control.
    pub fn refresh(&mut self) {
        // The Plan tab refreshes every frame; when the file has not changed
        // since the model was made, its validated scenario is reused rather
        // than checked again (a 100 000-vertex outline takes tens of ms).
        let unchanged = (self.model.as_ref()).filter(|m| {
            m.scenario.file == self.doc.settings.file && m.scenario.source == self.doc.settings.source
        });
        if let Some(m) = unchanged {
            let s = m.scenario.clone();
            self.last_good = self.doc.settings.clone();
            return self.refresh_with(s);
        }
        let scenario = match self.doc.settings.scenario() {
            Ok(s) => {
                self.last_good = self.doc.settings.clone();
                s
            }
            Err(error) => {
                self.refusal = Some(Refusal { control: None, error });
                self.doc.settings = self.last_good.clone();
                match self.doc.settings.scenario() {
                    Ok(s) => s,
                    Err(_) => return,
                }
            }
        };
        self.refresh_with(scenario);
    }

    /// The model of validated `scenario` at the settings' pose, grip and
    /// probe (or the playback's, on the Plan tab).
    fn refresh_with(&mut self, scenario: motioncone_core::Scenario) {
        let mut pose = Pose::from_display(self.doc.settings.pose);
        let mut probe = self.doc.settings.probe;
        if self.doc.tab == Tab::Plan
            && let Some(f) = self.plan.frame()
        {
            pose = f.pose;
            if let Some((_, twist)) = f.push {
                probe = twist_to_display(twist);
            }
        }
        let grip = self.doc.settings.grip;
        let compute = || Model::compute(scenario, pose, grip, probe);
        // The Plan tab recomputes every frame: timed on the other tabs only.
        let mut model = if self.doc.tab == Tab::Plan {
            compute()
        } else {
            crate::timing::timed("model", compute)
        };
        // The Plan tab recomputes every frame and shows no slice: skip its
        // few thousand stick tests there.
        if self.doc.tab != Tab::Plan {
            let omega = self.doc.settings.slice_omega;
            // The slice is half of the rest (~2 800 twists per pusher, each
            // judged three ways): while a drag goes on, the last one is
            // kept, unless the drag is the slice's own ω, and `ui`
            // recomputes it once the pointer is released
            // (docs/BENCHMARKS.md, 2026-12-24, issue 28).
            let kept = (self.model.as_ref())
                .and_then(|old| old.slice.clone())
                .filter(|s| {
                    self.pointer_down
                        && s.omega.to_bits() == omega.to_bits()
                        && s.pushers.len() == model.pushers.len()
                });
            if let Some(slice) = kept {
                model.slice = Some(slice);
                self.slice_due = true;
            } else {
                model = crate::timing::timed("slice", || model.with_slice(omega));
                self.slice_due = false;
            }
            // The not-certain part costs twice the rest of the model (an
            // outcome enumeration per sphere direction inside a cone,
            // docs/BENCHMARKS.md): while a drag goes on, the last one is
            // kept (so nothing jumps), and `ui` recomputes it once the
            // pointer is released.
            if let Some(old) = &self.model
                && old.scenario.pushers.len() == model.pushers.len()
            {
                for (p, o) in model.pushers.iter_mut().zip(&old.pushers) {
                    p.uncertain.clone_from(&o.uncertain);
                }
            }
            self.uncertain_due = true;
        }
        self.model = Some(model);
    }

    /// Commit the document's change since the last commit as one undo step
    /// (`crate::document`): once per frame, after every panel, and before
    /// Undo and Redo. A change of the view alone (tab, lesson step, layers)
    /// is no step of its own; Undo gives back the view of the step it
    /// restores. `group`: the pointer press the change happened in.
    /// Returns whether the document (its content or its view) changed.
    pub(crate) fn commit(&mut self, group: Option<u64>) -> bool {
        if self.doc.same_content(&self.committed) {
            let (d, c) = (&self.doc, &self.committed);
            let moved = d.tab != c.tab || d.lesson_step != c.lesson_step || d.layers != c.layers;
            self.committed.clone_from(&self.doc);
            return moved;
        }
        let before = std::mem::replace(&mut self.committed, self.doc.clone());
        self.history.record(before, group);
        true
    }

    /// Undo the last change (Ctrl+Z, the top bar's Undo).
    pub fn undo(&mut self) {
        self.commit(None);
        if let Some(d) = self.history.undo(self.doc.clone()) {
            self.show_document(d, "undid the last change");
        }
    }

    /// Redo what the last Undo undid (Ctrl+Shift+Z, the top bar's Redo).
    pub fn redo(&mut self) {
        self.commit(None);
        if let Some(d) = self.history.redo(self.doc.clone()) {
            self.show_document(d, "redid the change");
        }
    }

    /// Whether Undo and Redo have a step to go to.
    pub fn can_undo_redo(&self) -> (bool, bool) {
        let changed = !self.doc.same_content(&self.committed);
        (
            changed || self.history.can_undo(),
            !changed && self.history.can_redo(),
        )
    }

    /// Put document `d` on screen whole (Undo, Redo): a plan of another
    /// scenario is dropped, since it no longer matches.
    fn show_document(&mut self, d: Document, status: &str) {
        if d.settings.file != self.doc.settings.file || d.settings.source != self.doc.settings.source {
            self.plan.forget();
        }
        self.doc = d;
        self.committed = self.doc.clone();
        self.refusal = None;
        self.load_error = None;
        self.status.say(status);
        self.refresh();
    }

    /// Apply what the panels queued this frame (`commands.rs`); returns
    /// whether there was anything.
    fn apply_queued(&mut self, ctx: &egui::Context) -> bool {
        let commands = self.commands.take();
        let commanded = !commands.is_empty();
        for c in commands {
            self.apply(ctx, c);
        }
        // What the commands changed is drawn by the next frame.
        if commanded {
            ctx.request_repaint();
        }
        commanded
    }

    /// Compute the model's slice and not-certain part if they are due and
    /// no drag goes on.
    fn finish_uncertain(&mut self, ctx: &egui::Context) {
        // The Plan tab shows no purple; coming back recomputes the model.
        if self.doc.tab == Tab::Plan {
            self.uncertain_due = false;
            self.slice_due = false;
        }
        if self.slice_due && !ctx.input(|i| i.pointer.any_down()) {
            self.slice_due = false;
            let omega = self.doc.settings.slice_omega;
            self.model = (self.model.take()).map(|m| crate::timing::timed("slice", || m.with_slice(omega)));
        }
        // The release of the pointer is an input event: it brings a frame.
        if !self.uncertain_due || ctx.input(|i| i.pointer.any_down()) {
            return;
        }
        self.uncertain_due = false;
        self.model = (self.model.take()).map(|m| crate::timing::timed("uncertain", || m.with_uncertain()));
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let started = web_time::Instant::now();
        let ctx = ui.ctx().clone();
        crate::ui::labels::clear(&ctx);
        crate::tour::clear_marks(&ctx);
        layout::fit_style(&ctx);
        self.pointer_down = ctx.input(|i| i.pointer.any_down());
        let text_focus = || {
            ctx.text_edit_focused()
                .then(|| ctx.memory(|m| m.focused()))
                .flatten()
        };
        (self.grouping).begin_frame(ctx.input(|i| i.pointer.any_pressed()), text_focus());
        // The user acts this frame (a press, a key, typing): the status
        // line's message goes unless this frame says a new one (`status.rs`).
        let pressed = ctx.input(|i| {
            i.pointer.any_pressed()
                || (i.events.iter())
                    .any(|e| matches!(e, egui::Event::Key { pressed: true, .. } | egui::Event::Text(_)))
        });
        // Before any widget: shortcuts take their keys first.
        let open = self.open_windows();
        self.keyboard.read(&ctx, &mut self.doc, open, &mut self.commands);
        let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
        self.plan.tick(dt, &ctx);
        self.take_dropped_files(&ctx);
        self.take_screenshot();
        // The Plan tab's model follows the playback; the Twist tab's needs
        // its slice, which the Plan tab's skips (once, on coming back).
        let no_slice = (self.model.as_ref())
            .is_some_and(|m| m.slice.is_none() && m.state != crate::model::GraspState::Lost);
        if self.doc.tab == Tab::Plan || (self.doc.tab == Tab::TwistSpace && no_slice) {
            self.refresh();
        }
        self.finish_uncertain(&ctx);
        let screen = ctx.content_rect().size();
        let narrow = is_narrow(screen.x);
        // A tour step about a control opens the drawer it is in.
        if self.tour.step != self.tour_seen {
            self.tour_seen = self.tour.step;
            let spots = self
                .tour
                .step
                .and_then(|k| crate::tour::STEPS.get(k - 1))
                .map(|s| s.spots);
            let control =
                |s: &crate::spots::Spot| matches!(s, crate::spots::Spot::Grip | crate::spots::Spot::Plane);
            if narrow && spots.is_some_and(|s| s.iter().any(control)) {
                self.controls_open = true;
            }
        }

        let unsaved = self.unsaved().then(|| self.document_name());
        let bar = crate::ui::top_bar::Bar {
            scenarios: &self.scenarios,
            unsaved: unsaved.as_deref(),
            undo_redo: self.can_undo_redo(),
            has_plan: self.plan.outcome.is_some(),
            touring: self.tour.step.is_some(),
            glossary: self.glossary,
            keys_help: self.keys_help,
            controls_open: self.controls_open,
            status: self.status.text(),
        };
        let top = egui::Panel::top("top")
            .show(ui, |ui| {
                if narrow {
                    crate::ui::top_bar::narrow(ui, &mut self.doc, &bar, &mut self.commands);
                    if self.tour.invitation_due() {
                        crate::tour::Tour::invitation_row(ui, &mut self.commands);
                    }
                    crate::ui::top_bar::narrow_status(ui, bar.status);
                } else {
                    crate::ui::top_bar::wide(ui, &mut self.doc, &bar, &mut self.commands);
                }
            })
            .response
            .rect;
        let frame = (self.doc.tab == Tab::Plan).then(|| self.plan.frame()).flatten();
        let plan_tab = self.doc.tab == Tab::Plan;
        let mut trace = (self.plan.outcome.as_ref())
            .map(|o| grasp_view::Trace {
                path: o.result.steps.iter().map(|s| s.pose).collect(),
                reached: if o.result.found || !plan_tab {
                    Vec::new()
                } else {
                    o.result.tree.nodes.iter().map(|n| (n.pose, n.cost)).collect()
                },
                run: None,
            })
            .unwrap_or_default();
        trace.run = (self.plan.run.as_ref()).filter(|_| plan_tab).map(|r| r.paths());
        let push = if self.doc.tab == Tab::Plan {
            Motion::Plan(frame.and_then(|f| f.push))
        } else {
            Motion::Probe
        };
        let (left, right) = if narrow {
            self.drawer(ui, screen, push, &trace)
        } else {
            let left = egui::Panel::left("controls")
                .exact_size(left_width(screen.x))
                .resizable(false)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.side_panel(ui));
                })
                .response
                .rect;
            let Some(model) = self.model.clone() else {
                self.no_model(ui);
                self.apply_queued(&ctx);
                return;
            };
            let mut drag = None;
            let right = egui::Panel::right("grasp")
                .exact_size(right_width(screen.x))
                .resizable(false)
                .show(ui, |ui| {
                    let fit = |ui: &egui::Ui| {
                        let w = ui.available_width();
                        let h = (ui.available_height() - 3.0 * ui.spacing().interact_size.y).max(80.0);
                        egui::vec2(w, w.min(h))
                    };
                    drag = layout::grasp(ui, (&model, &self.doc.settings), push, fit, &trace).1;
                })
                .response
                .rect;
            self.grasp_drag(&model, drag);
            (left, right)
        };
        let Some(model) = self.model.clone() else {
            self.no_model(ui);
            self.apply_queued(&ctx);
            return;
        };
        let central = egui::CentralPanel::default()
            .show(ui, |ui| {
                if !self.has_3d {
                    ui.colored_label(
                        Color32::from_rgb(190, 20, 20),
                        "3D views need eframe's wgpu renderer.",
                    );
                }
                match self.doc.tab {
                    Tab::TwistSpace => {
                        if self
                            .twist
                            .show(ui, &model, &mut self.doc.settings, &mut self.doc.layers)
                        {
                            self.edited();
                        }
                    }
                    Tab::WrenchSpace => self.wrench.show(ui, &model, &mut self.doc.lesson_step),
                    Tab::Plan => self.plan_tab(ui, &model, frame),
                }
            })
            .response
            .rect;
        crate::ui::glossary::show(&ctx, &mut self.glossary);
        crate::ui::validation_view::show(&ctx, &mut self.twist.validation, &model);
        crate::ui::bend_view::show(&ctx, &mut self.twist.bend, &model);
        crate::ui::keys::help_window(&ctx, &mut self.keys_help);
        #[cfg(not(target_arch = "wasm32"))]
        if let Some(path) = self.open_window.show(&ctx) {
            self.open_path(&path);
        }
        #[cfg(not(target_arch = "wasm32"))]
        self.save_window_ui(&ctx);
        // The tour's card sits at the foot of the grasp panel; in the narrow
        // layout at the foot of the tab (not over the drawer's controls).
        let card_at = if narrow { central } else { right };
        let screen = crate::tour::Screen {
            model: self.model.as_ref(),
            doc: &self.doc,
            plan: &self.plan,
            wrench_pusher: self.wrench.pusher,
        };
        self.tour.ui(&ctx, card_at, narrow, &screen, &mut self.commands);
        let commanded = self.apply_queued(&ctx);
        self.sync_fragment();
        // An edit this frame left the not-certain part to compute: one more
        // frame (a drag's release brings its own).
        if self.uncertain_due && !ctx.input(|i| i.pointer.any_down()) {
            ctx.request_repaint();
        }
        crate::ui::keys::focus_ring(&ctx, self.keyboard.nav);
        let group = (self.grouping).end_frame(ctx.input(|i| i.pointer.any_down()), text_focus());
        let changed = self.commit(group);
        self.status.end_frame(pressed || commanded || changed);
        self.sync_title(&ctx);
        crate::timing::frame_done(started);
        self.panels = PanelRects {
            top,
            left,
            right,
            central,
        };
    }
}

/// What the status line says once about the renderer: WebGPU found no
/// adapter and eframe fell back to WebGL2 (wgpu's GL backend), which the
/// browser otherwise reports only on its console.
pub fn renderer_note(backend: eframe::egui_wgpu::wgpu::Backend) -> Option<&'static str> {
    (backend == eframe::egui_wgpu::wgpu::Backend::Gl)
        .then_some("WebGPU is not available in this browser: drawing with WebGL2.")
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui_wgpu::wgpu::Backend;

    /// The WebGL2 fallback is said on screen; WebGPU and the desktop's
    /// backends say nothing.
    #[test]
    fn only_the_webgl2_fallback_gets_a_note() {
        assert!(renderer_note(Backend::Gl).is_some_and(|n| n.contains("WebGL2")));
        for b in [Backend::BrowserWebGpu, Backend::Vulkan, Backend::Metal] {
            assert_eq!(renderer_note(b), None, "{b:?}");
        }
    }
}
