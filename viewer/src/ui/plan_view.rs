//! Regrasp planning, animated: run the core's planner (`plan_job`: a slice
//! per frame), show the tree as the search grows it, then in insertion
//! order with the chosen path,
//! and play the regrasp back with play, pause, scrub and speed. With a
//! parameter box set, the "robust" toggle plans with the core's robust test
//! (`PlannerConfig::robust`, DESIGN §3.7). A run opened from a file
//! (`run_view`) plays here too, in place of a plan.

use super::plan_explain::{how_tip, position_words, push_bounds, step_words, tally_text};
use super::plan_job::Job;
use super::run_view::RunView;
use crate::playback::{self, Frame};
use egui::{Color32, Sense, Vec2};
use motioncone_core::Scenario;
use motioncone_core::planner::{PlanResult, Planner, PlannerConfig, Propagation, plan};
use motioncone_core::report::{PlanReport, planner_name};
use motioncone_core::robust::Uncertainty;
use web_time::{Duration, Instant};

/// A finished planning run.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// What the planner returned.
    pub result: PlanResult,
    /// The scenario it planned on (settings may change afterwards).
    pub scenario: Scenario,
    /// Planning time (ms).
    pub ms: f64,
    /// The wall-clock budget it was given (ms), as the button said.
    pub budget_ms: f64,
    /// The planner's settings (seed, grip, motion cones or the baseline).
    pub config: PlannerConfig,
    /// Why no plan was found, in the cones' terms (the core's
    /// `diagnosis`, DESIGN §4 "Why no plan"); `None` when one was.
    pub diagnosis: Option<motioncone_core::diagnosis::Diagnosis>,
}

impl Outcome {
    /// A finished run, with its diagnosis when it found no plan.
    pub fn new(
        result: PlanResult,
        scenario: Scenario,
        ms: f64,
        budget_ms: f64,
        config: PlannerConfig,
    ) -> Self {
        let diagnosis = (!result.found).then(|| {
            let closest = result.tree.nodes[result.end].pose;
            motioncone_core::diagnosis::diagnose(&scenario, config.grip, Some(&closest))
        });
        Self {
            result,
            scenario,
            ms,
            budget_ms,
            config,
            diagnosis,
        }
    }
}

/// The scenario's box when some half-width is non-zero: what the robust
/// toggle plans with.
pub fn robust_box(scenario: &Scenario) -> Option<Uncertainty> {
    scenario.uncertainty.filter(|u| !u.is_zero())
}

/// Plan `scenario` with `config` within `budget_ms`, on this thread.
pub fn run(scenario: Scenario, config: PlannerConfig, budget_ms: u64) -> Result<Outcome, String> {
    let t0 = Instant::now();
    let budget = Duration::from_millis(budget_ms);
    let mut stop = |i: usize| i.is_multiple_of(16) && t0.elapsed() > budget;
    let result = plan(&scenario, &config, &mut stop).map_err(|e| e.to_string())?;
    Ok(Outcome::new(
        result,
        scenario,
        t0.elapsed().as_secs_f64() * 1e3,
        budget_ms as f64,
        config,
    ))
}

/// How far past a push's first pose [`PlanView::step_push`] stops
/// (edges): the push is in progress there, and the pose still its start's
/// to the eye. At least 0.01: the scrub slider keeps two decimals of it.
const PUSH_START: f64 = 0.01;

/// The plan tab's state.
pub struct PlanView {
    /// Planner seed.
    pub seed: u64,
    /// Time budget (ms).
    pub budget_ms: u64,
    /// Use the rejection-check baseline instead of motion cones.
    pub baseline: bool,
    /// Plan robustly over the scenario's box (ignored without one).
    pub robust: bool,
    /// Accept only certain pushes (`PlannerConfig::certain`, DESIGN §3.8).
    pub certain: bool,
    /// The last finished run.
    pub outcome: Option<Outcome>,
    /// Why the last run could not start.
    pub error: Option<String>,
    /// Playback time, in edges.
    pub time: f64,
    /// Playing or paused.
    pub playing: bool,
    /// Playback speed multiplier.
    pub speed: f64,
    /// Tree nodes revealed so far (the growth animation).
    pub revealed: usize,
    /// Where the last export went.
    pub message: Option<String>,
    /// A run opened from a file, played in place of a plan.
    pub run: Option<RunView>,
    job: Option<Job>,
}

impl Default for PlanView {
    fn default() -> Self {
        Self {
            seed: 0,
            budget_ms: 1000,
            baseline: false,
            robust: false,
            certain: false,
            outcome: None,
            error: None,
            time: 0.0,
            playing: false,
            speed: 1.0,
            revealed: 0,
            message: None,
            run: None,
            job: None,
        }
    }
}

/// Seconds one push (however many edges it has) plays for at speed 1:
/// slow enough to follow which pusher pushes and where the object goes.
pub const SECONDS_PER_PUSH: f64 = 2.0;
/// Seconds the tree takes to grow in, whatever the frame rate.
const GROW_SECONDS: f64 = 1.5;

impl PlanView {
    /// True while a run is in progress.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }

    /// Nodes of the tree of the search in progress, if one runs.
    pub fn searching_nodes(&self) -> Option<usize> {
        self.job
            .as_ref()
            .and_then(Job::planner)
            .map(|p| p.tree().nodes.len())
    }

    /// Drop the plan shown and any run in progress (the scenario changed
    /// under it: Undo, Redo); the planner's settings stay.
    pub fn forget(&mut self) {
        *self = Self {
            seed: self.seed,
            budget_ms: self.budget_ms,
            baseline: self.baseline,
            robust: self.robust,
            certain: self.certain,
            speed: self.speed,
            ..Self::default()
        };
    }

    /// Take a finished run.
    pub fn finish(&mut self, result: Result<Outcome, String>) {
        match result {
            Ok(o) => {
                self.outcome = Some(o);
                self.error = None;
                self.time = 0.0;
                self.revealed = 0;
                self.playing = true;
            }
            Err(e) => self.error = Some(e),
        }
    }

    /// The planner's settings for a run of these options on `scenario` at
    /// grip `grip` (N); `robust` plans with the scenario's box, if it has one.
    pub fn config(&self, scenario: &Scenario, grip: f64) -> PlannerConfig {
        PlannerConfig {
            seed: self.seed,
            grip,
            robust: robust_box(scenario).filter(|_| self.robust),
            certain: self.certain,
            propagation: if self.baseline {
                Propagation::BASELINE
            } else {
                Propagation::MotionCone
            },
            ..PlannerConfig::for_scenario(scenario)
        }
    }

    /// Start planning ([`PlanView::tick`] collects the outcome).
    pub fn start(&mut self, scenario: Scenario, grip: f64) {
        self.start_capped(scenario, grip, None);
    }

    /// Start planning with at most `iterations` (a link's re-plan: the
    /// run it shows ended there), else the planner's default.
    pub fn start_capped(&mut self, scenario: Scenario, grip: f64, iterations: Option<usize>) {
        let mut config = self.config(&scenario, grip);
        if let Some(n) = iterations {
            config.max_iterations = n;
        }
        match Planner::new(scenario, config) {
            Ok(planner) => {
                self.error = None;
                // A plan of its own replaces a run shown.
                self.run = None;
                self.job = Some(Job::start(
                    planner,
                    Duration::from_millis(self.budget_ms),
                    super::plan_job::SLICE,
                ));
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Plan one slice of a run in progress (collecting it once it ends), and advance
    /// the animations by `dt` seconds.
    pub fn tick(&mut self, dt: f64, ctx: &egui::Context) {
        if let Some(job) = &mut self.job {
            if let Some(r) = job.poll() {
                self.job = None;
                self.finish(r);
            }
            ctx.request_repaint();
        }
        if let Some(r) = &mut self.run {
            r.tick(dt, ctx);
        }
        let Some(o) = &self.outcome else { return };
        let n = o.result.tree.nodes.len();
        if self.revealed < n {
            let more = (dt * n as f64 / GROW_SECONDS).ceil() as usize;
            self.revealed = (self.revealed + more.max(1)).min(n);
            ctx.request_repaint();
        }
        let end = playback::duration(&o.result.steps);
        if self.playing {
            // The push in progress sets the pace: its edges in SECONDS_PER_PUSH.
            let bounds = push_bounds(&o.result);
            let edges = bounds
                .windows(2)
                .find(|w| self.time < w[1])
                .map_or(1.0, |w| w[1] - w[0]);
            self.time = (self.time + dt * edges / SECONDS_PER_PUSH * self.speed).min(end);
            if self.time >= end {
                self.playing = false;
            }
            ctx.request_repaint();
        }
    }

    /// Step the playback to the start of the next (`forward`) or previous
    /// push and pause there; from the last push forward, to the end.
    pub fn step_push(&mut self, forward: bool) {
        let Some(o) = &self.outcome else { return };
        let bounds = push_bounds(&o.result);
        let end = bounds.last().copied().unwrap_or(0.0);
        // A push's start is shown just past its first pose, where its
        // twist is the push in progress.
        let starts: Vec<f64> = bounds[..bounds.len() - 1]
            .iter()
            .map(|b| b + PUSH_START)
            .collect();
        let at = self.time;
        self.time = if forward {
            starts.iter().copied().find(|s| *s > at + 1e-9).unwrap_or(end)
        } else {
            starts
                .iter()
                .rev()
                .copied()
                .find(|s| *s < at - 1e-9)
                .unwrap_or(0.0)
        };
        self.playing = false;
    }

    /// Play, or pause (from the start again once the plan has ended).
    pub fn play_pause(&mut self) {
        let Some(o) = &self.outcome else { return };
        if !self.playing && self.time >= playback::duration(&o.result.steps) {
            self.time = 0.0;
        }
        self.playing = !self.playing;
    }

    /// The push in progress (1-based) and how many the plan has; 0 at the
    /// start.
    pub fn push_index(&self) -> Option<(usize, usize)> {
        let o = self.outcome.as_ref()?;
        let bounds = push_bounds(&o.result);
        let n = bounds.len() - 1;
        let k = if self.time <= 0.0 {
            0
        } else {
            bounds
                .windows(2)
                .position(|w| self.time <= w[1])
                .map_or(n, |k| k + 1)
        };
        Some((k, n))
    }

    /// The regrasp at the current playback time (a run's true pose, while
    /// one is shown).
    pub fn frame(&self) -> Option<Frame> {
        if let Some(r) = &self.run {
            return Some(r.frame());
        }
        let o = self.outcome.as_ref()?;
        playback::frame_at(&o.scenario, &o.result.steps, self.time)
    }

    /// Planner controls, run summary and playback controls.
    pub fn controls(&mut self, ui: &mut egui::Ui, scenario: Option<&Scenario>, grip: f64) {
        ui.horizontal_wrapped(|ui| {
            ui.add(egui::DragValue::new(&mut self.seed).prefix("seed "))
                .on_hover_text("Random seed: the same seed gives the same tree.");
            ui.add(
                egui::DragValue::new(&mut self.budget_ms)
                    .range(10..=60_000)
                    .suffix(" ms budget"),
            )
            .on_hover_text("Planning stops when this time runs out, with the closest node reached.");
            ui.checkbox(&mut self.baseline, "rejection-check baseline")
                .on_hover_text(
                    "Propagate by sampling twists and keeping those that pass the exact stick test, \
                 instead of by motion cones. The benchmark (mcone bench) compares the two planners' \
                 success, time and iterations on the same tasks and seeds.",
                );
            let has_box = scenario.and_then(robust_box);
            ui.add_enabled(has_box.is_some(), egui::Checkbox::new(&mut self.robust, "robust"))
                .on_hover_text(match has_box {
                    Some(u) => format!(
                        "Plan with the robust stick test: every push sticks for every member of the box \
                         ({}), checked at both of its corners wherever the nominal test is used.",
                        crate::verdict::box_text(&u)
                    ),
                    None => "Set a box under Uncertainty to plan pushes that stick for all of it.".into(),
                })
                .on_disabled_hover_text(
                    "Set a box under Uncertainty to plan pushes that stick for all of it.",
                );
            ui.checkbox(&mut self.certain, "certain").on_hover_text(
                "Plan only with pushes whose one possible outcome is sticking: none that could also ride \
                 along in the fingers, slide or pivot (the purple, ambiguous part of a cone; Certain, in the Glossary).",
            );
            let can = scenario.is_some() && !self.running();
            if ui.add_enabled(can, egui::Button::new("Plan regrasp")).clicked()
                && let Some(s) = scenario
            {
                self.start(s.clone(), grip);
            }
            if let Some(job) = &self.job {
                ui.spinner();
                ui.label(job.progress());
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(190, 20, 20), e);
        }
        if let Some(r) = &mut self.run {
            if r.controls(ui) {
                self.run = None;
            }
            return;
        }
        let Some(o) = &self.outcome else {
            ui.label(
                "Plan a regrasp to see the tree and play it back, or open a run (a .json that \
                 motioncone.mujoco or the ideal_run example wrote) to see one executed.",
            );
            return;
        };
        let r = &o.result;
        let pushes = r.pushes();
        let names: Vec<&str> = pushes
            .iter()
            .map(|p| o.scenario.pushers.get(p.pusher).map_or("?", |q| q.name.as_str()))
            .collect();
        let st = r.stats;
        ui.label(format!(
            "{} · {} planner{} · seed {} · {:.1} ms · {} iterations · {} nodes · cost {:.1} · pushes: {}",
            if r.found {
                "FOUND"
            } else {
                "NOT FOUND (closest node shown)"
            },
            planner_name(o.config.propagation),
            o.config
                .robust
                .map(|u| format!(" · robust over {}", crate::verdict::box_text(&u)))
                .unwrap_or_default()
                + if o.config.certain {
                    " · certain pushes"
                } else {
                    ""
                },
            o.config.seed,
            o.ms,
            r.iterations,
            r.tree.nodes.len(),
            r.cost(),
            names.join(" -> ")
        ));
        if let Some(d) = &o.diagnosis {
            let why = d.sentences();
            if why.is_empty() {
                ui.colored_label(
                    crate::ui::twist_view::WARN,
                    "Why: the cones show nothing in the way at the start and the goal; a larger budget may \
                     find a plan.",
                );
            } else {
                ui.colored_label(crate::ui::twist_view::WARN, "Why no plan, in the cones' terms:");
                for s in why {
                    ui.colored_label(crate::ui::twist_view::WARN, format!("• {s}"));
                }
            }
        }
        ui.label(format!("The plan: {}", tally_text(r)))
            .on_hover_text(how_tip());
        ui.label(format!("The plan, push by push: {}", step_words(r)))
            .on_hover_text(format!(
                "Each push, with how each of its steps was found:\n{}\nOn the tree, hollow squares are \
                 projected or sampled poses, dots poses reached as wanted.",
                how_tip()
            ));
        ui.label(format!(
            "The search toward random samples (every extension of the tree, not only the plan's; pushes \
             toward the goal not counted): {} as wanted, {} projected, {} repaired after the exact test, {} \
             dropped",
            st.inside, st.projected, st.repaired, st.dropped
        ))
        .on_hover_text(
            "Every time the tree grew toward a random sample. Repaired: the exact stick test rejected the \
             cone's twist and it was moved inside. Dropped: no pusher could make the step.",
        );
        let end = playback::duration(&r.steps);
        // Two rows: in one, the scrub slider would not fit a laptop's tab;
        // each wraps on a phone.
        ui.horizontal_wrapped(|ui| self.playback_row(ui));
        ui.horizontal_wrapped(|ui| {
            // Wide enough to scrub a step at a time on a plan of dozens, but
            // leaving its label room on the same line (on a phone the label
            // wrapped mid-phrase under a full-width slider).
            let position = self.position();
            let words = ui
                .painter()
                .layout_no_wrap(
                    position.clone(),
                    egui::TextStyle::Body.resolve(ui.style()),
                    Color32::BLACK,
                )
                .size()
                .x;
            let room = ui.available_width() - words - 3.0 * ui.spacing().item_spacing.x;
            ui.spacing_mut().slider_width = room.clamp(100.0, 240.0);
            ui.add(egui::Slider::new(&mut self.time, 0.0..=end.max(1e-9)).show_value(false))
                .on_hover_text(
                    "Scrub through the regrasp, step by step of the plan: the label beside it says which \
                     step and push are shown.",
                );
            ui.label(position);
            egui::ComboBox::from_label("speed")
                .selected_text(format!("{}×", self.speed))
                .show_ui(ui, |ui| {
                    for s in [0.25, 0.5, 1.0, 2.0, 4.0] {
                        ui.selectable_value(&mut self.speed, s, format!("{s}×"));
                    }
                });
        });
    }

    /// Play or pause, the previous and next push, and which push is shown.
    fn playback_row(&mut self, ui: &mut egui::Ui) {
        if ui
            .button("Previous push")
            .on_hover_text("Back to the start of the previous push, paused.")
            .clicked()
        {
            self.step_push(false);
        }
        if ui.button(if self.playing { "Pause" } else { "Play" }).clicked() {
            self.play_pause();
        }
        if ui
            .button("Next push")
            .on_hover_text("On to the start of the next push, paused.")
            .clicked()
        {
            self.step_push(true);
        }
    }

    /// Where the playback is, in steps and pushes of the plan
    /// ([`position_words`]): what the scrub slider and the step text say.
    pub fn position(&self) -> String {
        let (Some(o), Some(f), Some((k, n))) = (&self.outcome, self.frame(), self.push_index()) else {
            return String::new();
        };
        position_words(f.step, o.result.steps.len().saturating_sub(1), k, n)
    }

    /// The plan, tree included, as `mcone plan --json --tree` reports it
    /// (DESIGN §6).
    pub fn report(&self) -> Option<PlanReport> {
        let o = self.outcome.as_ref()?;
        // The budget is recorded as given; a replay reproduces the run by
        // its iteration count, whatever the clock did.
        Some(PlanReport::new(
            &o.scenario,
            &o.config,
            Some(o.budget_ms),
            &o.result,
            o.ms,
            true,
        ))
    }

    /// The tree in configuration space (`plan_tree`): while the search
    /// runs, the tree so far; then, growing in insertion order, with the
    /// plan's path and the playback position; or a run's paths on
    /// `shown`, the scenario on screen.
    pub fn tree(&self, ui: &mut egui::Ui, size: Vec2, shown: Option<&Scenario>) {
        use super::plan_tree::{TreeScene, draw};
        let growing = self.job.as_ref().and_then(Job::planner);
        let axes = "Tree in configuration space, X and Z in mm (the task's box, one scale for every plan)";
        let (title, scene) = match (growing, &self.outcome, &self.run) {
            (Some(p), _, _) => (
                format!("{axes}: searching, {} nodes so far", p.tree().nodes.len()),
                Some(TreeScene {
                    scenario: p.scenario(),
                    nodes: &p.tree().nodes,
                    revealed: usize::MAX,
                    path: &[],
                    now: None,
                    run: None,
                }),
            ),
            (None, _, Some(r)) => (
                format!(
                    "{axes} · dashed: the first plan · dotted: replans' plans · black: the executed path (dots: \
                     observed) · yellow: replans (hover) · ring: now"
                ),
                shown.map(|s| TreeScene {
                    scenario: s,
                    nodes: &[],
                    revealed: 0,
                    path: &[],
                    now: Some(r.frame().pose),
                    run: Some(r.paths()),
                }),
            ),
            (None, Some(o), None) => (
                format!(
                    "{axes} ({} of {} nodes) · green dot: start · red box: goal ± tolerance · black: the plan · \
                     ring: now",
                    self.revealed,
                    o.result.tree.nodes.len()
                ),
                Some(TreeScene {
                    scenario: &o.scenario,
                    nodes: &o.result.tree.nodes,
                    revealed: self.revealed,
                    path: &o.result.steps,
                    now: self.frame().map(|f| f.pose),
                    run: None,
                }),
            ),
            // Before a plan: the task alone, where the tree will grow.
            (None, None, None) => (
                format!(
                    "{axes} · green dot: start · red box: goal ± tolerance; Plan regrasp grows the tree here"
                ),
                shown.map(|s| TreeScene {
                    scenario: s,
                    nodes: &[],
                    revealed: 0,
                    path: &[],
                    now: None,
                    run: None,
                }),
            ),
        };
        ui.label(title);
        let size = Vec2::new(size.x, (size.y - ui.spacing().interact_size.y).max(60.0));
        match scene {
            Some(scene) => {
                let outside = draw(ui, size, &scene);
                if outside > 0 {
                    ui.label(format!(
                        "{outside} node{} lie outside the task's box and are not drawn.",
                        if outside == 1 { "" } else { "s" }
                    ));
                }
            }
            None => {
                let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
                ui.painter_at(rect)
                    .rect_filled(rect, 4.0, Color32::from_gray(250));
            }
        }
    }
}
