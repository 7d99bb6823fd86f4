//! A run played on the Plan tab (issue 27, DESIGN §4.1 "A run on screen"):
//! a run file read by the core (`control::run_file`) and played by its own
//! clock, the true pose at each instant driving the grasp picture and the
//! cones; the executed path (true, and observed faintly) beside the planned
//! one and the replans' plans, in the grasp view and the tree view, the
//! replans as marks that say why on hover, and the estimate of the
//! friction, grip and mass factors over time against the truth.

use crate::playback::Frame;
use egui::{Color32, Pos2, Rect, Shape, Stroke, Vec2};
use motioncone_core::control::run_file::{self, RunFile, RunReplan, RunReplanReason};
use motioncone_core::units::twist_from_display;
use motioncone_core::{Pose, Scenario};

/// The executed (true) path: near black, solid.
pub const EXECUTED: Color32 = Color32::from_rgb(25, 25, 25);
/// The observed poses: the executed path's colour, faint.
pub const OBSERVED: Color32 = Color32::from_rgba_premultiplied(70, 70, 70, 70);
/// The first plan: mid grey, dashed.
pub const PLANNED: Color32 = Color32::from_rgb(125, 125, 125);
/// A replan's mark (`run_plot` marks replans too, so it holds the colour).
use super::labels::Placer;
use super::run_plot::replan_mark;

/// The poses a run adds to a picture, in SI, and where the playback is.
#[derive(Debug, Clone, Default)]
pub struct RunPaths {
    /// The first plan's poses.
    pub planned: Vec<Pose>,
    /// Each replan's new plan, from where it planned.
    pub replanned: Vec<Vec<Pose>>,
    /// The true poses, row by row.
    pub executed: Vec<Pose>,
    /// The observed poses, row by row.
    pub observed: Vec<Pose>,
    /// Each replan's pose and what it says on hover.
    pub marks: Vec<(Pose, String)>,
    /// Rows played so far (the executed path is drawn up to here).
    pub now: usize,
}

impl RunPaths {
    /// Every pose a picture must fit.
    pub fn all(&self) -> impl Iterator<Item = &Pose> {
        self.planned
            .iter()
            .chain(self.replanned.iter().flatten())
            .chain(&self.executed)
    }
}

/// Why a replan happened, in words.
pub fn reason_words(r: &RunReplan) -> String {
    match r.reason {
        RunReplanReason::Deviation => "the observed pose left the plan's prediction".into(),
        RunReplanReason::Outcome => format!(
            "a push predicted to stick did something else ({})",
            r.mode.as_deref().unwrap_or("a slip")
        ),
        RunReplanReason::Short => "the plan ended outside the goal's tolerance".into(),
    }
}

/// A replan's hover text: when, why, and what the new plan is.
pub fn replan_words(k: usize, r: &RunReplan) -> String {
    let [x, z, th] = r.from;
    format!(
        "Replan {} at {:.2} s: {}. Planned again from [{x:.2} mm, {z:.2} mm, {th:.2}°]: {}{}{}.",
        k + 1,
        r.t,
        reason_words(r),
        if r.found {
            "reaches the goal"
        } else {
            "ends at the closest pose found"
        },
        if r.robust {
            ", robust over the estimate's credible box"
        } else {
            ", at the estimate (not robust)"
        },
        if r.repaired {
            ", reusing the rest of the previous plan"
        } else {
            ""
        },
    )
}

/// A run on screen: the file, its playback clock and its poses in SI.
#[derive(Debug, Clone)]
pub struct RunView {
    /// The run as the core read it.
    pub run: RunFile,
    /// The run file's name.
    pub name: String,
    /// What did not match the scenario on screen (its hash, a pusher's
    /// name), if anything.
    pub warning: Option<String>,
    /// Playback time (s, the run's clock).
    pub time: f64,
    /// Playing or paused.
    pub playing: bool,
    /// Playback speed multiplier.
    pub speed: f64,
    /// Each row's pusher as an index into the scenario's pushers.
    pushers: Vec<Option<usize>>,
    paths: RunPaths,
}

impl RunView {
    /// `run` (named `name`) against `scenario`, the one its `scenario_file`
    /// names; `warning` says what already did not match.
    pub fn new(run: RunFile, name: &str, scenario: &Scenario, warning: Option<String>) -> Self {
        let mut unknown = Vec::new();
        let pushers = run
            .trace
            .iter()
            .map(|r| {
                let n = r.pusher.as_deref()?;
                let k = scenario.pushers.iter().position(|p| p.name == n);
                if k.is_none() && !unknown.contains(&n) {
                    unknown.push(n);
                }
                k
            })
            .collect();
        let warning = match (warning, unknown.is_empty()) {
            (w, true) => w,
            (w, false) => Some(format!(
                "{}{name}: trace: no pusher {} in {}; those rows show no push",
                w.map(|w| format!("{w}; ")).unwrap_or_default(),
                unknown.join(", "),
                scenario.source
            )),
        };
        let poses = |ps: &[[f64; 3]]| ps.iter().map(run_file::pose).collect::<Vec<_>>();
        let paths = RunPaths {
            planned: poses(&run.planned),
            replanned: run.replans.iter().map(|r| poses(&r.path)).collect(),
            executed: run.trace.iter().map(|r| run_file::pose(&r.true_pose)).collect(),
            observed: run.trace.iter().map(|r| run_file::pose(&r.observed)).collect(),
            marks: (run.replans.iter().enumerate())
                .map(|(k, r)| (run_file::pose(&r.from), replan_words(k, r)))
                .collect(),
            now: 0,
        };
        Self {
            time: run.span().0,
            run,
            name: name.to_string(),
            warning,
            playing: true,
            speed: 1.0,
            pushers,
            paths,
        }
    }

    /// The row shown now (index into the trace).
    fn row(&self) -> usize {
        let k = self.run.trace.partition_point(|r| r.t <= self.time);
        k.saturating_sub(1)
    }

    /// Advance the clock by `dt` seconds of the screen's.
    pub fn tick(&mut self, dt: f64, ctx: &egui::Context) {
        if !self.playing {
            return;
        }
        let end = self.run.span().1;
        self.time = (self.time + dt * self.speed).min(end);
        if self.time >= end {
            self.playing = false;
        }
        ctx.request_repaint();
    }

    /// Play, or pause (from the start again once the run has ended).
    pub fn play_pause(&mut self) {
        let (t0, t1) = self.run.span();
        if !self.playing && self.time >= t1 {
            self.time = t0;
        }
        self.playing = !self.playing;
    }

    /// The object now: its true pose and the push commanded.
    pub fn frame(&self) -> Frame {
        let k = self.row();
        let row = &self.run.trace[k];
        let push = self
            .pushers
            .get(k)
            .copied()
            .flatten()
            .zip(row.twist)
            .map(|(p, v)| (p, twist_from_display(v)));
        Frame {
            pose: run_file::pose(&row.true_pose),
            push,
            step: k,
        }
    }

    /// The poses the pictures draw, up to now.
    pub fn paths(&self) -> RunPaths {
        RunPaths {
            now: self.row() + 1,
            ..self.paths.clone()
        }
    }

    /// The replans so far and in all.
    pub fn replans_so_far(&self) -> (usize, usize) {
        let n = self.run.replans.iter().filter(|r| r.t <= self.time).count();
        (n, self.run.replans.len())
    }

    /// One line saying what run this is and how it ended.
    pub fn summary(&self) -> String {
        let r = &self.run;
        let world = if r.simulator == "ideal" {
            "the core's ideal world".to_string()
        } else {
            r.simulator.clone()
        };
        let [x, z, th] = r.final_pose;
        let file = self.name.rsplit(['/', '\\']).next().unwrap_or(&self.name);
        format!(
            "Run {file}: {} in {world}, truth friction × {:.2}, grip × {:.2}, mass × {:.2} the file's; noise {} mm / {}°; \
             {} replan{}; ended at [{x:.2} mm, {z:.2} mm, {th:.2}°], {} the goal's tolerance.",
            if r.closed_loop { "closed loop" } else { "open loop" },
            r.truth.friction,
            r.truth.grip,
            r.truth.mass,
            r.noise.mm,
            r.noise.deg,
            r.replans.len(),
            if r.replans.len() == 1 { "" } else { "s" },
            if r.within_tolerance { "within" } else { "outside" },
        )
    }

    /// The run's summary, warning and playback row.
    pub fn controls(&mut self, ui: &mut egui::Ui) -> bool {
        let mut close = false;
        ui.label(self.summary());
        if let Some(w) = &self.warning {
            ui.colored_label(crate::ui::twist_view::WARN, w);
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .button(if self.playing { "Pause run" } else { "Play run" })
                .clicked()
            {
                self.play_pause();
            }
            let (t0, t1) = self.run.span();
            // Shown to 0.01 s but not rounded: egui rounds a slider's value
            // to its fixed decimals every frame, which snapped the clock to
            // 0.01 s (the picture a row off the tree's cursor) and froze
            // playback at 0.1× (1.7 ms a frame, rounded away).
            ui.add(
                egui::Slider::new(&mut self.time, t0..=t1.max(t0 + 1e-9))
                    .suffix(" s")
                    .custom_formatter(|t, _| format!("{t:.2}")),
            )
            .on_hover_text("Scrub through the run by its clock (seconds).");
            let (n, all) = self.replans_so_far();
            ui.label(format!("{n} of {all} replans so far"));
            egui::ComboBox::from_label("run speed")
                .selected_text(format!("{}×", self.speed))
                .show_ui(ui, |ui| {
                    for s in [0.1, 0.25, 0.5, 1.0, 2.0] {
                        ui.selectable_value(&mut self.speed, s, format!("{s}×"));
                    }
                });
            close = ui
                .button("Close run")
                .on_hover_text("Stop showing the run; the scenario stays.")
                .clicked();
        });
        close
    }

    /// The estimate over time against the truth (`run_plot`).
    pub fn estimate_plot(&self, ui: &mut egui::Ui, size: Vec2) {
        super::run_plot::estimate_plot(ui, &self.run, self.time, size);
    }
}

/// Draw `paths` on a picture that maps a pose to the screen with `at`: the
/// first plan dashed grey, each replan's plan dotted grey, the observed
/// poses faint, the true path solid up to now, the replans as yellow
/// diamonds; hovering a diamond says why it happened. With the picture's
/// `labels`, the diamonds are marks its labels avoid and each is numbered
/// `R1`, `R2`, … where it finds room (a small picture passes none: the
/// numbers would cover each other).
pub fn draw_paths(
    painter: &egui::Painter,
    hover: &egui::Response,
    paths: &RunPaths,
    at: &dyn Fn(&Pose) -> Pos2,
    mut labels: Option<&mut Placer>,
) {
    let line = |ps: &[Pose]| ps.iter().map(at).collect::<Vec<Pos2>>();
    painter.extend(Shape::dashed_line(
        &line(&paths.planned),
        Stroke::new(2.0, PLANNED),
        6.0,
        4.0,
    ));
    for p in &paths.replanned {
        painter.extend(Shape::dashed_line(&line(p), Stroke::new(1.2, PLANNED), 2.0, 3.0));
    }
    for q in &paths.observed[..paths.now.min(paths.observed.len())] {
        painter.circle_filled(at(q), 1.5, OBSERVED);
    }
    let done = &paths.executed[..paths.now.min(paths.executed.len())];
    painter.add(Shape::line(line(done), Stroke::new(2.5, EXECUTED)));
    let mut hovered = None;
    let d = 6.0;
    let centres: Vec<Pos2> = paths.marks.iter().map(|(q, _)| at(q)).collect();
    if let Some(placer) = labels.as_deref_mut() {
        for (k, c) in centres.iter().enumerate() {
            placer.mark(
                format!("replan R{}", k + 1),
                Rect::from_center_size(*c, Vec2::splat(2.0 * d)),
            );
        }
    }
    for (k, (&c, (_, words))) in centres.iter().zip(&paths.marks).enumerate() {
        painter.add(replan_mark(c, d));
        if let Some(placer) = labels.as_deref_mut() {
            let font = egui::FontId::proportional(11.0);
            placer.label(
                painter,
                c,
                d + 1.0,
                &format!("R{}", k + 1),
                font,
                Color32::from_gray(40),
            );
        }
        if hover.hover_pos().is_some_and(|p| p.distance(c) <= d + 3.0) {
            hovered = Some(words.clone());
        }
    }
    if let Some(words) = hovered {
        hover.clone().on_hover_text_at_pointer(words);
    }
}
