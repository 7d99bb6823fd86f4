//! [`ViewerApp`]: the eframe application — panels, tabs, file loading and
//! export. Each frame it re-validates the settings through the core and asks
//! the core for the model (a few hundred microseconds), so every control is
//! live and nothing can go stale.

use crate::assets::SCENARIOS;
use crate::model::{Model, Settings};
use crate::render::callback::Renderers;
use crate::ui::{controls, grasp_view, plan_view::PlanView, twist_view::TwistView, wrench_view::WrenchView};
use eframe::egui;
use egui::{Color32, RichText};
use motioncone_core::Pose;
use motioncone_core::units::twist_to_display;
use std::sync::{Arc, Mutex};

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

/// The whole app.
pub struct ViewerApp {
    /// Scenario sources the picker offers: `(name, TOML)`, embedded first.
    scenarios: Vec<(String, String)>,
    selected: usize,
    /// What the controls edit.
    pub settings: Settings,
    /// The tab shown.
    pub tab: Tab,
    /// The twist-space view.
    pub twist: TwistView,
    /// The wrench-space lesson.
    pub wrench: WrenchView,
    /// Planning and playback.
    pub plan: PlanView,
    model: Option<Model>,
    error: Option<String>,
    status: Option<String>,
    screenshot: Arc<Mutex<Option<Arc<egui::ColorImage>>>>,
    /// Dropped files whose bytes have been read.
    arrivals: Arc<Mutex<Vec<DroppedBytes>>>,
    has_3d: bool,
}

/// A dropped file's name and contents (or why they could not be read).
type DroppedBytes = (String, Result<Vec<u8>, String>);

impl ViewerApp {
    /// The app on the default scenario (the T-shape regrasp); installs the 3D
    /// renderer when eframe runs on wgpu.
    pub fn new(cc: &eframe::CreationContext<'_>) -> Self {
        if let Some(rs) = &cc.wgpu_render_state {
            Renderers::install(rs);
        }
        // The 3D views and the grasp are drawn on light backgrounds.
        cc.egui_ctx.set_theme(egui::Theme::Light);
        let scenarios: Vec<(String, String)> = SCENARIOS
            .iter()
            .map(|(n, t)| ((*n).to_string(), (*t).to_string()))
            .collect();
        let (name, text) = SCENARIOS[0];
        // The embedded files are checked by `assets::tests`.
        let settings = Settings::from_toml(text, name).expect("the embedded default scenario loads");
        let mut app = Self {
            scenarios,
            selected: 0,
            settings,
            tab: Tab::TwistSpace,
            twist: TwistView::default(),
            wrench: WrenchView::default(),
            plan: PlanView::default(),
            model: None,
            error: None,
            status: None,
            screenshot: Arc::default(),
            arrivals: Arc::default(),
            has_3d: cc.wgpu_render_state.is_some(),
        };
        app.refresh();
        app
    }

    /// The model shown now (the last valid one when an edit is refused).
    pub fn model(&self) -> Option<&Model> {
        self.model.as_ref()
    }

    /// Why the current settings were refused, if they were.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Switch to scenario `text` named `name`; keeps the old one and reports
    /// the error when it is refused.
    pub fn load(&mut self, name: &str, text: &str) {
        match Settings::from_toml(text, name) {
            Ok(s) => {
                self.settings = s;
                self.plan = PlanView::default();
                self.error = None;
                self.status = Some(format!("loaded {name}"));
            }
            Err(e) => self.error = Some(e.to_string()),
        }
        self.refresh();
    }

    /// Plan to the end now, in one call (the snapshot tests).
    pub fn plan_blocking(&mut self) {
        match self.settings.scenario() {
            Ok(s) => {
                let (seed, budget, baseline) = (self.plan.seed, self.plan.budget_ms, self.plan.baseline);
                let r = crate::ui::plan_view::run(s, self.settings.grip, seed, budget, baseline);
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

    /// Recompute the model from the settings (and the playback, on the plan tab).
    pub fn refresh(&mut self) {
        let scenario = match self.settings.scenario() {
            Ok(s) => s,
            Err(e) => {
                self.error = Some(e.to_string());
                return;
            }
        };
        self.error = None;
        let mut pose = Pose::from_display(self.settings.pose);
        let mut probe = self.settings.probe;
        if self.tab == Tab::Plan
            && let Some(f) = self.plan.frame()
        {
            pose = f.pose;
            if let Some((_, twist)) = f.push {
                probe = twist_to_display(twist);
            }
        }
        self.model = Some(Model::compute(scenario, pose, self.settings.grip, probe));
    }

    fn top_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            ui.label(RichText::new("motioncone").strong().size(18.0));
            let mut pick = self.selected;
            egui::ComboBox::from_id_salt("scenario")
                .selected_text(self.scenarios.get(pick).map_or("—", |s| s.0.as_str()))
                .show_ui(ui, |ui| {
                    for (i, (name, _)) in self.scenarios.iter().enumerate() {
                        ui.selectable_value(&mut pick, i, name);
                    }
                })
                .response
                .on_hover_text(
                    "Scenario files shipped with motioncone; drop a .toml file on the window to add one.",
                );
            if pick != self.selected
                && let Some((name, text)) = self.scenarios.get(pick).cloned()
            {
                self.selected = pick;
                self.load(&name, &text);
            }
            ui.separator();
            ui.selectable_value(&mut self.tab, Tab::TwistSpace, "Twist space")
                .on_hover_text("The motion cones: every twist each pusher can cause while it sticks.");
            ui.selectable_value(&mut self.tab, Tab::WrenchSpace, "Wrench space")
                .on_hover_text("How a motion cone is built, step by step (paper Figs. 7–8).");
            ui.selectable_value(&mut self.tab, Tab::Plan, "Plan")
                .on_hover_text("Plan a regrasp with T-RRT* over motion cones and play it back.");
            ui.separator();
            if ui
                .button("Export PNG")
                .on_hover_text("Save the window as a PNG image")
                .clicked()
            {
                let slot = Arc::clone(&self.screenshot);
                let ctx = ui.ctx().clone();
                ui.ctx().request_screenshot(move |image| {
                    if let Ok(mut s) = slot.lock() {
                        *s = Some(image);
                    }
                    ctx.request_repaint();
                });
            }
            if ui
                .add_enabled(self.plan.outcome.is_some(), egui::Button::new("Export plan JSON"))
                .on_hover_text("Save the plan in mcone plan --json's format")
                .clicked()
                && let Some(report) = self.plan.report()
            {
                self.status = Some(crate::export::save_json("motioncone-plan.json", &report));
            }
            if let Some(s) = &self.status {
                ui.label(RichText::new(s).small());
            }
        });
    }

    fn side_controls(&mut self, ui: &mut egui::Ui) {
        let mut changed = controls::physics(ui, &mut self.settings);
        ui.separator();
        let task = self.model.as_ref().map(|m| m.scenario.task);
        if let Some(t) = task {
            changed |= controls::pose(ui, &mut self.settings, t.start.to_display(), t.goal.to_display());
        }
        if let Some(e) = &self.error {
            ui.separator();
            ui.colored_label(Color32::from_rgb(190, 20, 20), format!("Refused: {e}"));
        }
        if let Some(m) = &self.model {
            ui.separator();
            let holds = if m.holds {
                format!(
                    "The grasp holds the object (needs ≥ {:.2} N per finger).",
                    m.min_grip
                )
            } else {
                format!(
                    "The grasp cannot hold the object: it needs ≥ {:.2} N per finger.",
                    m.min_grip
                )
            };
            ui.label(holds);
        }
        if changed {
            self.refresh();
        }
    }

    /// Files dropped on the window: read now on the desktop; in the browser
    /// the read is asynchronous, so it lands in `arrivals` a frame or two later.
    fn take_dropped_files(&mut self, ctx: &egui::Context) {
        for f in ctx.input(|i| i.raw.dropped_files.clone()) {
            let name = f
                .path()
                .file_name()
                .map_or("dropped file".into(), |n| n.to_string_lossy().into_owned());
            #[cfg(not(target_arch = "wasm32"))]
            self.arrive(name, f.bytes());
            #[cfg(target_arch = "wasm32")]
            {
                let (arrivals, ctx) = (Arc::clone(&self.arrivals), ctx.clone());
                wasm_bindgen_futures::spawn_local(async move {
                    let bytes = f.bytes_async().await;
                    if let Ok(mut a) = arrivals.lock() {
                        a.push((name, bytes));
                    }
                    ctx.request_repaint();
                });
            }
        }
        let arrived = self
            .arrivals
            .lock()
            .map(|mut a| std::mem::take(&mut *a))
            .unwrap_or_default();
        for (name, bytes) in arrived {
            self.arrive(name, bytes);
        }
    }

    /// A dropped file's bytes: load it as a scenario and add it to the picker.
    fn arrive(&mut self, name: String, bytes: Result<Vec<u8>, String>) {
        match bytes.and_then(|b| String::from_utf8(b).map_err(|e| e.to_string())) {
            Ok(text) => {
                self.load(&name, &text);
                if self.error.is_none() {
                    self.scenarios.push((name, text));
                    self.selected = self.scenarios.len() - 1;
                }
            }
            Err(e) => self.error = Some(format!("{name}: -: cannot read the file: {e}")),
        }
    }

    fn take_screenshot(&mut self) {
        let image = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = image {
            self.status = Some(crate::export::save_png("motioncone-view.png", &image));
        }
    }
}

impl eframe::App for ViewerApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let dt = f64::from(ctx.input(|i| i.stable_dt)).min(0.1);
        self.plan.tick(dt, &ctx);
        self.take_dropped_files(&ctx);
        self.take_screenshot();
        if self.tab == Tab::Plan {
            self.refresh();
        }

        egui::Panel::top("top").show(ui, |ui| self.top_bar(ui));
        egui::Panel::left("controls").exact_size(300.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| self.side_controls(ui));
        });
        let Some(model) = self.model.clone() else {
            egui::CentralPanel::default().show(ui, |ui| {
                ui.colored_label(
                    Color32::from_rgb(190, 20, 20),
                    self.error.clone().unwrap_or_default(),
                );
            });
            return;
        };
        let frame = (self.tab == Tab::Plan).then(|| self.plan.frame()).flatten();
        egui::Panel::right("grasp").exact_size(380.0).show(ui, |ui| {
            ui.label(RichText::new("The grasp (gripper frame)").strong());
            let active = frame.and_then(|f| f.push.map(|p| p.0));
            let w = ui.available_width();
            grasp_view::show(ui, &model, &model.pose, active, egui::vec2(w, w));
        });
        egui::CentralPanel::default().show(ui, |ui| {
            if !self.has_3d {
                ui.colored_label(
                    Color32::from_rgb(190, 20, 20),
                    "3D views need eframe's wgpu renderer.",
                );
            }
            match self.tab {
                Tab::TwistSpace => {
                    if self.twist.show(ui, &model, &mut self.settings) {
                        self.refresh();
                    }
                }
                Tab::WrenchSpace => self.wrench.show(ui, &model),
                Tab::Plan => self.plan_tab(ui, &model, frame),
            }
        });
    }
}

impl ViewerApp {
    fn plan_tab(&mut self, ui: &mut egui::Ui, model: &Model, frame: Option<crate::playback::Frame>) {
        let scenario = self.settings.scenario().ok();
        self.plan.controls(ui, scenario.as_ref(), self.settings.grip);
        let h = ui.available_height();
        let w = ui.available_width();
        self.plan.tree(ui, egui::vec2(w, h * 0.45));
        let mut layers = self.twist.layers;
        layers.highlight = frame.and_then(|f| f.push.map(|p| p.0));
        let caption = match frame.and_then(|f| f.push) {
            Some((k, _)) => format!(
                "Cones at the current node; the push in progress (black rod) is {}'s.",
                model.pushers.get(k).map_or("?", |p| p.name.as_str())
            ),
            None => "Cones at the start.".into(),
        };
        ui.label(caption);
        let rest = ui.available_height();
        self.twist.picture(ui, model, layers, rest);
    }
}
