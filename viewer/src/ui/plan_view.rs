//! Regrasp planning, animated: run the core's planner (`plan_job`: a slice
//! per frame), show the tree as the search grows it, then in insertion
//! order with the chosen path,
//! and play the regrasp back with play, pause, scrub and speed. With a
//! parameter box set, the "robust" toggle plans with the core's robust test
//! (`PlannerConfig::robust`, DESIGN §3.7).

use super::plan_explain::{how_tip, push_bounds, step_words, tally_text};
use super::plan_job::Job;
use super::twist_view::color32;
use crate::playback::{self, Frame};
use crate::scenes::color_of;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};
use motioncone_core::planner::{PlanResult, Planner, PlannerConfig, Propagation, Reached, plan};
use motioncone_core::report::{PlanReport, planner_name};
use motioncone_core::robust::Uncertainty;
use motioncone_core::{Pose, Scenario};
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

    /// The regrasp at the current playback time.
    pub fn frame(&self) -> Option<Frame> {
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
        let Some(o) = &self.outcome else {
            ui.label("Plan a regrasp to see the tree and play it back.");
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
            ui.add(
                egui::Slider::new(&mut self.time, 0.0..=end.max(1e-9))
                    .suffix(" edges")
                    .fixed_decimals(2),
            )
            .on_hover_text("Scrub through the regrasp: each unit is one push step.");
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
        if let Some((k, n)) = self.push_index() {
            ui.label(if k == 0 {
                format!("start · {n} push(es)")
            } else {
                format!("push {k} of {n}")
            });
        }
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

    /// The tree in configuration space (X–Z; θ in the hover text): while
    /// the search runs, the tree so far; then, growing in insertion order,
    /// with the plan's path and the playback position.
    pub fn tree(&self, ui: &mut egui::Ui, size: Vec2) {
        let growing = self.job.as_ref().and_then(Job::planner);
        let title = match (growing, &self.outcome) {
            (Some(p), _) => format!(
                "Tree in configuration space, X–Z [mm]: searching, {} nodes so far",
                p.tree().nodes.len()
            ),
            (None, Some(o)) => format!(
                "Tree in configuration space, X–Z [mm] ({} of {} nodes) · green dot: start · red box: goal ± \
                 tolerance · black: the plan · ring: now",
                self.revealed,
                o.result.tree.nodes.len()
            ),
            (None, None) => "Tree in configuration space, X–Z [mm]".into(),
        };
        ui.label(title);
        let size = Vec2::new(size.x, (size.y - ui.spacing().interact_size.y).max(60.0));
        let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 4.0, Color32::from_gray(250));
        let (nodes, scenario, revealed, steps) = match (growing, &self.outcome) {
            (Some(p), _) => (&p.tree().nodes, p.scenario(), usize::MAX, &[][..]),
            (None, Some(o)) => (
                &o.result.tree.nodes,
                &o.scenario,
                self.revealed,
                &o.result.steps[..],
            ),
            (None, None) => return,
        };
        let task = scenario.task;
        let tol = Vec2::new(task.tolerance.x as f32, task.tolerance.z as f32);
        let xz = |q: &Pose| Vec2::new(q.x as f32, q.z as f32);
        // Everything drawn: the start, the goal's tolerance box, every node.
        let (mut lo, mut hi) = (
            xz(&task.start).min(xz(&task.goal) - tol),
            xz(&task.start).max(xz(&task.goal) + tol),
        );
        for n in nodes {
            lo = lo.min(xz(&n.pose));
            hi = hi.max(xz(&n.pose));
        }
        // Marks are drawn up to MARK points around their point: keep that free.
        const MARK: f32 = 10.0;
        let room = (rect.size() - Vec2::splat(2.0 * MARK)).max(Vec2::splat(1.0));
        let span = (hi - lo).max(Vec2::splat(1e-4));
        let scale = (room.x / span.x).min(room.y / span.y);
        let mid = (lo + hi) * 0.5;
        let at = |q: &Pose| -> Pos2 {
            rect.center() + Vec2::new(q.x as f32 - mid.x, -(q.z as f32 - mid.y)) * scale
        };
        for n in nodes.iter().take(revealed) {
            if let (Some(p), Some(k)) = (n.parent, n.pusher)
                && let Some(parent) = nodes.get(p)
            {
                let c = color32(color_of(scenario, k)).gamma_multiply(0.6);
                painter.line_segment([at(&parent.pose), at(&n.pose)], Stroke::new(1.0, c));
            }
        }
        // How each node was reached: a hollow square where the push was
        // projected onto a cone (or sampled), a dot where the wanted push
        // stuck as it was; straight pushes unmarked.
        for n in nodes.iter().take(revealed) {
            let c = color32(color_of(scenario, n.pusher.unwrap_or(0)));
            match n.reached {
                Reached::Projected | Reached::Sampled => {
                    let r = Rect::from_center_size(at(&n.pose), Vec2::splat(6.0));
                    painter.rect_stroke(r, 0.0, Stroke::new(1.2, c), egui::StrokeKind::Middle);
                }
                Reached::Inside => {
                    painter.circle_filled(at(&n.pose), 2.5, c);
                }
                Reached::Start | Reached::Straight => {}
            }
        }
        if growing.is_none() && revealed >= nodes.len() {
            let path: Vec<Pos2> = steps.iter().map(|s| at(&s.pose)).collect();
            painter.add(egui::Shape::line(path, Stroke::new(3.0, Color32::from_gray(20))));
        }
        painter.circle_filled(at(&task.start), 5.0, Color32::from_rgb(20, 140, 40));
        let goal_box = Rect::from_center_size(at(&task.goal), (tol * 2.0 * scale).max(Vec2::splat(8.0)));
        painter.rect_stroke(
            goal_box,
            0.0,
            Stroke::new(2.0, Color32::from_rgb(200, 30, 30)),
            egui::StrokeKind::Middle,
        );
        if let Some(f) = self.frame() {
            painter.circle_stroke(at(&f.pose), 7.0, Stroke::new(2.5, Color32::BLACK));
        }
        let mut placer = super::labels::Placer::new("tree", rect);
        placer.mark(
            "start",
            Rect::from_center_size(at(&task.start), Vec2::splat(10.0)),
        );
        placer.mark("goal box", goal_box.expand(1.0));
        placer.extent(
            "tree",
            super::labels::bounds(nodes.iter().map(|n| at(&n.pose)), 0.0),
        );
        placer.finish(ui.ctx());
    }
}
