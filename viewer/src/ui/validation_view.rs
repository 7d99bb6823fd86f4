//! The paper's 2000-push experiment (its Fig. 10, `mcone validate`) as a
//! window: every push a point in a plane of twist space, coloured by the
//! exact stick test and drawn filled or as a ring by whether the chosen cone
//! (polyhedral, or refined with K rays per facet) contains it, with the four
//! counts beside it. The pushes and verdicts are the core's
//! (`experiment::classify`), recomputed from the settings on screen (grip,
//! frictions, configuration) every frame the window is open: 2000 stick
//! tests and cone memberships take well under a millisecond.

use crate::model::Model;
use egui::{Color32, Pos2, Rect, RichText, Sense, Stroke, vec2};
use motioncone_core::experiment::{ClassifiedPush, Table, classify};

/// Pushes in the experiment, as the paper's.
pub const PUSHES: usize = 2000;

/// The cones the window can test: the polyhedral one, then refined ones.
pub const REFINE: [usize; 5] = [0, 2, 4, 8, 16];

/// Colour of a push that sticks by the exact test.
pub const STICKS: Color32 = Color32::from_rgb(20, 120, 50);
/// Colour of a push that slips.
pub const SLIPS: Color32 = Color32::from_rgb(200, 35, 35);

/// Two axes of twist space to plot the pushes in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plane {
    /// Vx across, Vz up.
    VxVz,
    /// Vx across, ωy up.
    VxOmega,
    /// Vz across, ωy up.
    VzOmega,
}

impl Plane {
    const ALL: [Self; 3] = [Self::VxVz, Self::VxOmega, Self::VzOmega];

    /// `(across, up)` indices into `[Vx, Vz, ωy]`.
    fn axes(self) -> (usize, usize) {
        match self {
            Self::VxVz => (0, 1),
            Self::VxOmega => (0, 2),
            Self::VzOmega => (1, 2),
        }
    }

    fn label(self) -> &'static str {
        match self {
            Self::VxVz => "Vx – Vz",
            Self::VxOmega => "Vx – ωy",
            Self::VzOmega => "Vz – ωy",
        }
    }
}

/// Axis names with units, indexed like `[Vx, Vz, ωy]`.
const AXES: [&str; 3] = ["Vx [mm/s]", "Vz [mm/s]", "ωy [deg/s]"];

/// The window's state.
#[derive(Debug, Clone)]
pub struct ValidationView {
    /// The window is open (the twist tab's *Validation* toggle).
    pub open: bool,
    /// The pusher tested (file order).
    pub pusher: usize,
    /// Rays per facet of the refined cone; 0: the polyhedral cone.
    pub refine: usize,
    /// The plane the pushes are drawn in.
    pub plane: Plane,
}

impl Default for ValidationView {
    fn default() -> Self {
        Self {
            open: false,
            pusher: 0,
            refine: 0,
            plane: Plane::VxOmega,
        }
    }
}

impl ValidationView {
    /// The experiment for the settings shown: pushes from the configuration
    /// on screen, at its grip, against the chosen pusher and cone; or why
    /// there is none (the grasp cannot hold, a degenerate cone).
    pub fn pushes(&self, model: &Model) -> Result<Vec<ClassifiedPush>, String> {
        let mut s = model.scenario.clone();
        if self.pusher >= s.pushers.len() {
            return Err("no such pusher".into());
        }
        s.task.start = model.pose;
        let refine = (self.refine > 0).then_some(self.refine);
        classify(&s, self.pusher, model.grip, PUSHES, 0, refine).map_err(|e| e.to_string())
    }

    /// The cone's name as the window says it.
    fn cone_name(k: usize) -> String {
        match k {
            0 => "polyhedral".into(),
            k => format!("refined, K = {k}"),
        }
    }
}

/// The four counts, one line each, as the window prints them.
pub fn count_lines(t: &Table) -> [String; 4] {
    [
        format!("inside, sticks: {} (agree)", t.inside_stick),
        format!("inside, slips: {} (too generous)", t.inside_slip),
        format!("outside, sticks: {} (too strict)", t.outside_stick),
        format!("outside, slips: {} (agree)", t.outside_slip),
    ]
}

/// The window, while `view.open`.
pub fn show(ctx: &egui::Context, view: &mut ValidationView, model: &Model) {
    let mut open = view.open;
    egui::Window::new("Validation: the 2000-push experiment")
        .open(&mut open)
        .resizable(false)
        .default_pos(ctx.content_rect().center_top() + vec2(-260.0, 80.0))
        .show(ctx, |ui| body(ui, view, model));
    view.open = open;
}

fn body(ui: &mut egui::Ui, view: &mut ValidationView, model: &Model) {
    let name = model
        .pushers
        .get(view.pusher)
        .map_or("the pusher", |p| p.name.as_str());
    ui.label(format!(
        "2000 random pushes from the configuration shown, toward where {name} pushes: in one second \
         the object moves 0–10 mm along {name}'s push direction, ±5 mm across it, and turns ±35°. \
         Colour: the exact test (green sticks, red slips). Filled: inside the chosen cone; ring: outside."
    ));
    ui.label(
        RichText::new(
            "Not the slice's samples: the slice beside the cones judges a grid of sliding velocities \
             (Vx, Vz) at one ω, every direction alike; these are random pushes of the classic \
             experiment, mostly turning ones.",
        )
        .weak(),
    );
    ui.horizontal(|ui| {
        egui::ComboBox::new("validation pusher", "pusher")
            .selected_text(model.pushers.get(view.pusher).map_or("—", |p| p.name.as_str()))
            .show_ui(ui, |ui| {
                for (i, p) in model.pushers.iter().enumerate() {
                    ui.selectable_value(&mut view.pusher, i, &p.name);
                }
            });
        egui::ComboBox::new("validation cone", "cone")
            .selected_text(ValidationView::cone_name(view.refine))
            .show_ui(ui, |ui| {
                for k in REFINE {
                    ui.selectable_value(&mut view.refine, k, ValidationView::cone_name(k));
                }
            });
        egui::ComboBox::new("validation plane", "plane")
            .selected_text(view.plane.label())
            .show_ui(ui, |ui| {
                for p in Plane::ALL {
                    ui.selectable_value(&mut view.plane, p, p.label());
                }
            });
    });
    let pushes = match view.pushes(model) {
        Ok(p) => p,
        Err(e) => {
            ui.colored_label(SLIPS, format!("No experiment here: {e}"));
            return;
        }
    };
    ui.horizontal_top(|ui| {
        plot(ui, &pushes, view.plane);
        ui.vertical(|ui| {
            ui.set_width(250.0);
            let t = Table::of(&pushes);
            ui.label(RichText::new(format!("{} pushes", t.total())).strong());
            for line in count_lines(&t) {
                ui.label(line);
            }
            let share = 100.0 * t.disagreements() as f64 / t.total().max(1) as f64;
            ui.label(format!("disagree: {} ({share:.1} %)", t.disagreements()));
            ui.add_space(6.0);
            ui.label(
                "Red filled dots are pushes the cone accepts that slip; green rings, pushes it \
                 refuses that stick. Refining the cone (larger K) shrinks both.",
            );
        });
    });
}

/// The scatter of `pushes` in `plane`: each axis spans its pushes and the
/// origin (its unit and range on the label above or below it).
fn plot(ui: &mut egui::Ui, pushes: &[ClassifiedPush], plane: Plane) {
    let (a, b) = plane.axes();
    let coords = |p: &ClassifiedPush| {
        let v = p.twist.to_mm_deg();
        (v[a], v[b])
    };
    let (mut x0, mut x1, mut y0, mut y1) = (0.0_f64, 1e-9_f64, 0.0_f64, 1e-9_f64);
    for p in pushes {
        let (x, y) = coords(p);
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let grey = Color32::from_gray(70);
    ui.vertical(|ui| {
        let range = |lo: f64, hi: f64| format!("{:.1} to {:.1}", lo, hi);
        ui.label(RichText::new(format!("up: {}, {}", AXES[b], range(y0, y1))).color(grey));
        let (rect, _) = ui.allocate_exact_size(vec2(300.0, 280.0), Sense::hover());
        ui.label(RichText::new(format!("across: {}, {}", AXES[a], range(x0, x1))).color(grey));
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 2.0, Color32::WHITE);
        let inner = rect.shrink(6.0);
        let to_screen = |(x, y): (f64, f64)| {
            Pos2::new(
                inner.left() + ((x - x0) / (x1 - x0)) as f32 * inner.width(),
                inner.bottom() - ((y - y0) / (y1 - y0)) as f32 * inner.height(),
            )
        };
        let axis = Stroke::new(1.0, Color32::from_gray(160));
        painter.line_segment([to_screen((x0, 0.0)), to_screen((x1, 0.0))], axis);
        painter.line_segment([to_screen((0.0, y0)), to_screen((0.0, y1))], axis);
        // Faint rings under strong dots: a dense run of pushes outside the
        // cone does not hide the ones inside it.
        for p in pushes.iter().filter(|p| !p.inside) {
            painter.circle_stroke(
                to_screen(coords(p)),
                2.5,
                Stroke::new(1.0, colour(p).gamma_multiply(0.6)),
            );
        }
        for p in pushes.iter().filter(|p| p.inside) {
            painter.circle_filled(to_screen(coords(p)), 3.0, colour(p));
        }
        let mut placer = super::labels::Placer::new("validation", rect);
        placer.extent(
            "pushes",
            Rect::from_two_pos(to_screen((x0, y0)), to_screen((x1, y1))),
        );
        placer.finish(ui.ctx());
    });
}

fn colour(p: &ClassifiedPush) -> Color32 {
    if p.sticks { STICKS } else { SLIPS }
}
