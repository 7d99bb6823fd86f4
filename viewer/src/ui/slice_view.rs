//! The 2D slice beside the twist view: every pusher's exact and polyhedral
//! cone cut by the plane ωy = const, drawn in the `(Vx, Vz)` plane. Filled
//! where the exact test says the push sticks, outlined where the polyhedral
//! cone contains the twist, hatched where the two disagree, with the count
//! of disagreeing samples per pusher as text. Every verdict is the core's,
//! computed once per settings change in [`crate::model::Slice`]; this file
//! only paints them. A click sets the probe to the clicked twist.

use super::labels::Placer;
use super::twist_view::color32;
use crate::model::{GraspState, Model, SLICE_EXTENT, SLICE_GRID, Settings, Slice};
use crate::scenes::pusher_color;
use egui::{Color32, FontId, Pos2, Rect, RichText, Sense, Stroke, Vec2, vec2};
use motioncone_core::cone_gap::GapCause;

/// Range of the slice's ω slider (deg/s).
pub const OMEGA_RANGE: std::ops::RangeInclusive<f64> = -90.0..=90.0;

/// Screen mapping of the slice's square: `(Vx, Vz)` mm/s ↔ points.
#[derive(Debug, Clone, Copy)]
pub struct SliceFrame {
    /// Where the origin is drawn.
    pub centre: Pos2,
    /// Points per mm/s.
    pub scale: f32,
}

impl SliceFrame {
    /// The frame filling the square `rect` (the disc and half a cell).
    pub fn new(rect: Rect) -> Self {
        let reach = SLICE_EXTENT + Slice::cell() / 2.0;
        Self {
            centre: rect.center(),
            scale: (rect.width().min(rect.height()) / 2.0 - 4.0) / reach as f32,
        }
    }

    /// Screen point of `(vx, vz)`; Vz points up.
    pub fn to_screen(&self, v: [f64; 2]) -> Pos2 {
        self.centre + vec2(v[0] as f32, -(v[1] as f32)) * self.scale
    }

    /// `(vx, vz)` of screen point `p`.
    pub fn from_screen(&self, p: Pos2) -> [f64; 2] {
        let d = (p - self.centre) / self.scale;
        [f64::from(d.x), -f64::from(d.y)]
    }
}

/// The probe's `(Vx, Vz)` of a click at `(vx, vz)`, rounded to 0.1 mm/s so
/// that the probe's fields read as what was clicked.
fn rounded(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

/// One pusher's line of text: how many samples disagree.
pub fn disagreement_text(name: &str, cells: &crate::model::SliceCells, sampled: usize) -> String {
    if cells.polyhedral.is_none() {
        return format!("{name}: no polyhedral cone here");
    }
    let share = 100.0 * cells.disagree as f64 / sampled.max(1) as f64;
    format!(
        "{name}: exact and polyhedral disagree on {} of {sampled} sampled twists ({share:.1} %)",
        cells.disagree
    )
}

/// Why a pusher's polyhedral cone disagrees with its exact one on this
/// slice, in a sentence or two from the core's `cone_gap` (only where the
/// slice found more than `GAP_SHARE` of its samples disagreeing).
pub fn gap_sentence(name: &str, cells: &crate::model::SliceCells, grip: f64) -> Option<String> {
    let (cause, switch) = cells.gap?;
    let (poly, exact) = (cells.polyhedral.as_ref()?, &cells.exact);
    let strict = exact.iter().zip(poly).filter(|(e, p)| **e && !**p).count();
    let generous = exact.iter().zip(poly).filter(|(e, p)| !**e && **p).count();
    let counts = format!("{strict} twists stick outside it, {generous} inside it slip");
    let mut text = match cause {
        GapCause::OnOneLine { spread } => format!(
            "Why: {name}'s edges lie within {:.1}° of one line, in opposite pairs. Flat faces through them \
             enclose a thin wedge, but each curved face between opposite edges turns half a turn ({counts}).",
            spread.to_degrees()
        ),
        GapCause::Folded => format!(
            "Why: {name}'s edges surround the origin, so no flat-faced cone has them as edges; its polyhedral \
             cone is the loop of flat sectors between them, which follows the curved faces roughly ({counts})."
        ),
        GapCause::Curved { bend, outward } => format!(
            "Why: {name}'s faces bend up to {:.1}° {} the flat faces through its edges: the exact cone is {} \
             the hull of its edges ({counts}).",
            bend.to_degrees(),
            if outward { "beyond" } else { "inside" },
            if outward {
                "a curved fan wider than"
            } else {
                "narrower than"
            }
        ),
    };
    if let Some(n) = switch {
        let side = if n < grip { "Below" } else { "Above" };
        let becomes = if cause == GapCause::Folded {
            "the edges' hull is a pointed cone again, and the polyhedral cone is that hull"
        } else {
            "the edges' hull holds a line, and the polyhedral cone becomes the loop of sectors"
        };
        text.push_str(&format!(
            " {side} {n:.2} N {becomes}: the count jumps there, the exact cone does not."
        ));
    }
    Some(text)
}

/// The slice: its ω slider, the picture, one line per pusher. Returns
/// true when the settings changed (ω or, by a click, the probe).
pub fn show(ui: &mut egui::Ui, model: &Model, settings: &mut Settings) -> bool {
    let mut changed = false;
    ui.label(RichText::new("Slice at one ω").strong()).on_hover_text(
        "The cones cut by the plane of twists that turn at this ωy: each point is a sliding velocity \
         (Vx, Vz). At ω = 0 the plane passes through every cone's tip, so a cone shows as wedges of \
         directions.",
    );
    ui.horizontal(|ui| {
        ui.spacing_mut().slider_width = (ui.available_width() - 100.0).max(50.0);
        changed |= ui
            .add(
                egui::Slider::new(&mut settings.slice_omega, OMEGA_RANGE)
                    .step_by(1.0)
                    .suffix(" deg/s")
                    .text("ω"),
            )
            .on_hover_text("The ωy of the slice's plane.")
            .changed();
    });
    let Some(slice) = model.slice.as_ref().filter(|_| model.state != GraspState::Lost) else {
        ui.label("No slice: no push is judged while the grasp is lost.");
        return changed;
    };
    let side = ui.available_width().min(ui.available_height() - 150.0).max(120.0);
    let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::click());
    let frame = SliceFrame::new(rect);
    crate::spots::mark(ui, crate::spots::Spot::Slice, rect);
    paint(ui, rect, frame, model, slice, settings);
    let response = response.on_hover_text("Click to set the probe to this (Vx, Vz) at the slice's ω.");
    if response.clicked()
        && let Some(p) = response.interact_pointer_pos()
    {
        let [vx, vz] = frame.from_screen(p);
        settings.probe = [rounded(vx), rounded(vz), slice.omega];
        changed = true;
    }
    // The words under the picture scroll within the column, so that the
    // probe table below keeps its place however much there is to say.
    let bar = ui.spacing().scroll;
    egui::ScrollArea::vertical()
        .id_salt("slice words")
        // The bar's room comes out of the column, not beside it.
        .max_width(ui.available_width() - (bar.bar_inner_margin + bar.bar_width + bar.bar_outer_margin))
        .max_height(ui.available_height().max(40.0))
        .show(ui, |ui| words(ui, model, slice));
    changed
}

/// The counts, why they are what they are, and the legend.
fn words(ui: &mut egui::Ui, model: &Model, slice: &Slice) {
    for (i, (p, cells)) in model.pushers.iter().zip(&slice.pushers).enumerate() {
        ui.colored_label(
            color32(pusher_color(i)),
            disagreement_text(&p.name, cells, slice.sampled),
        );
        if let Some(why) = gap_sentence(&p.name, cells, model.grip) {
            ui.label(RichText::new(why).color(color32(pusher_color(i)).gamma_multiply(0.85)));
        }
    }
    ui.label(
        "Filled: the exact test says it sticks. Thick outline: inside the polyhedral cone. Thin dashed \
         outline: the gravity-free cone. Hatched: exact and polyhedral disagree. Black dot: the probe; a \
         ring when it turns at another ω (its Vx, Vz shown here).",
    );
    ui.label(
        RichText::new(format!(
            "The {} sampled twists are a {SLICE_GRID}×{SLICE_GRID} grid of (Vx, Vz) over the disc of \
             {SLICE_EXTENT:.0} mm/s at this ω, every direction alike; the Validation window's 2000 pushes \
             are random pushes of the classic experiment instead.",
            slice.sampled
        ))
        .weak(),
    );
}

/// The picture: fills, outlines, hatching, axes and the probe.
fn paint(ui: &egui::Ui, rect: Rect, frame: SliceFrame, model: &Model, slice: &Slice, settings: &Settings) {
    let painter = ui.painter_at(rect);
    let mut placer = Placer::new("slice", rect);
    painter.rect_filled(rect, 2.0, Color32::WHITE);
    let radius = SLICE_EXTENT as f32 * frame.scale;
    painter.circle_stroke(frame.centre, radius, Stroke::new(1.0, Color32::from_gray(170)));
    let axis = Stroke::new(1.0, Color32::from_gray(150));
    painter.line_segment(
        [
            frame.to_screen([-SLICE_EXTENT, 0.0]),
            frame.to_screen([SLICE_EXTENT, 0.0]),
        ],
        axis,
    );
    painter.line_segment(
        [
            frame.to_screen([0.0, -SLICE_EXTENT]),
            frame.to_screen([0.0, SLICE_EXTENT]),
        ],
        axis,
    );
    let n = SLICE_GRID;
    let half = (Slice::cell() as f32 * frame.scale) / 2.0;
    let cell_rect = |k: usize| {
        Rect::from_center_size(
            frame.to_screen(Slice::point(k / n, k % n)),
            Vec2::splat(2.0 * half),
        )
    };
    // The zero twist has no direction: at ω = 0 its cell is no boundary.
    let origin = (slice.omega == 0.0).then_some((n / 2) * n + n / 2);
    for (i, cells) in slice.pushers.iter().enumerate() {
        let color = color32(pusher_color(i));
        // Exact cone: runs of sticking cells per row, one rectangle each.
        for row in 0..n {
            let mut col = 0;
            while col < n {
                if !cells.exact[row * n + col] {
                    col += 1;
                    continue;
                }
                let start = col;
                while col < n && cells.exact[row * n + col] {
                    col += 1;
                }
                let r = cell_rect(row * n + start).union(cell_rect(row * n + col - 1));
                painter.rect_filled(r, 0.0, color.gamma_multiply(0.35));
            }
        }
        // The gravity-free cone: a thin dashed outline (half of each cell
        // edge where its membership changes), lighter than the polyhedral one.
        let light = Stroke::new(1.2, color.gamma_multiply(0.75));
        let free = &cells.gravity_free;
        for k in (0..n * n).filter(|k| Some(*k) != origin) {
            let r = cell_rect(k);
            if k % n + 1 < n && Some(k + 1) != origin && free[k] != free[k + 1] {
                painter.line_segment([r.right_top(), r.right_center()], light);
            }
            if k + n < n * n && Some(k + n) != origin && free[k] != free[k + n] {
                painter.line_segment([r.left_bottom(), r.center_bottom()], light);
            }
        }
        let Some(poly) = &cells.polyhedral else { continue };
        // Disagreement: a dark wash and one diagonal per cell, which joins
        // into hatching over a region.
        let hatch = Stroke::new(1.0, Color32::from_black_alpha(170));
        for (k, (&e, &p)) in cells.exact.iter().zip(poly).enumerate() {
            if e != p && Some(k) != origin {
                let r = cell_rect(k);
                painter.rect_filled(r, 0.0, Color32::from_black_alpha(30));
                painter.line_segment([r.left_bottom(), r.right_top()], hatch);
            }
        }
        // Polyhedral cone: the cell edges where membership changes.
        let outline = Stroke::new(2.0, color);
        for k in 0..n * n {
            if Some(k) == origin {
                continue;
            }
            let r = cell_rect(k);
            if k % n + 1 < n && Some(k + 1) != origin && poly[k] != poly[k + 1] {
                painter.line_segment([r.right_top(), r.right_bottom()], outline);
            }
            if k + n < n * n && Some(k + n) != origin && poly[k] != poly[k + n] {
                painter.line_segment([r.left_bottom(), r.right_bottom()], outline);
            }
        }
    }
    // The probe: a black dot on the slice when it turns at the slice's ω,
    // else a ring at its (Vx, Vz), pulled onto the disc's rim if beyond it.
    let [vx, vz, w] = settings.probe;
    let speed = vx.hypot(vz);
    let beyond = speed > SLICE_EXTENT;
    let pull = if beyond { SLICE_EXTENT / speed } else { 1.0 };
    let at = frame.to_screen([vx * pull, vz * pull]);
    let on_slice = (w - slice.omega).abs() < 1e-6 && model.probe.norm() > 0.0;
    if on_slice && !beyond {
        painter.circle_filled(at, 4.0, Color32::BLACK);
    } else {
        painter.circle_stroke(at, 4.0, Stroke::new(2.0, Color32::BLACK));
    }
    placer.mark("probe", Rect::from_center_size(at, Vec2::splat(8.0)));
    let font = FontId::proportional(12.0);
    let ink = Color32::from_gray(60);
    placer.label(
        &painter,
        frame.to_screen([SLICE_EXTENT, 0.0]),
        4.0,
        "Vx",
        font.clone(),
        ink,
    );
    placer.label(
        &painter,
        frame.to_screen([0.0, SLICE_EXTENT]),
        4.0,
        "Vz",
        font.clone(),
        ink,
    );
    let note = if on_slice {
        "probe".to_string()
    } else {
        format!("probe (at ω {w:.0} deg/s)")
    };
    placer.label(&painter, at, 6.0, &note, font, Color32::BLACK);
    placer.finish(ui.ctx());
}
