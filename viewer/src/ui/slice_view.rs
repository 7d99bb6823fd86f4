//! The 2D slice beside the twist view: every pusher's cones cut by the
//! plane ωy = const, drawn in the `(Vx, Vz)` plane as the core's closed
//! polylines (`cone_cut`, DESIGN §3.9): the exact cone filled, the
//! polyhedral one outlined, the gravity-free one dashed, the robust and the
//! not-certain parts filled as the 3D view colours them, and hatching
//! exactly where exact and polyhedral disagree, each as its layer is ticked.
//! The cuts are computed once per settings change in
//! [`crate::model::Slice`]; this file only paints them. A click, or the
//! arrow keys and Enter when the slice has keyboard focus, sets the probe.

use super::labels::Placer;
use super::twist_view::color32;
use crate::model::{GraspState, Model, SLICE_EXTENT, Settings, Slice, SliceCells};
use crate::scenes::{TwistLayers, UNCERTAIN, color_of, pusher_color, robust_color};
use egui::{Color32, FontId, Key, Mesh, Pos2, Rect, RichText, Sense, Shape, Stroke, Vec2, vec2};
use motioncone_core::cone_cut::{Cut, xor_spans};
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
    /// The frame filling the square `rect` (the disc and a little room).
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

    /// Screen point of a cut's vertex (m/s).
    fn of_si(&self, v: [f64; 2]) -> Pos2 {
        self.to_screen([v[0] * 1e3, v[1] * 1e3])
    }
}

/// The probe's `(Vx, Vz)` of a click at `(vx, vz)`, rounded to 0.1 mm/s so
/// that the probe's fields read as what was clicked.
fn rounded(v: f64) -> f64 {
    (v * 10.0).round() / 10.0
}

/// One pusher's line of text: how much of the disc the two cones
/// disagree on.
pub fn disagreement_text(name: &str, cells: &SliceCells) -> String {
    if cells.polyhedral.is_none() {
        return format!("{name}: no polyhedral cone here");
    }
    format!(
        "{name}: exact and polyhedral disagree on {:.1} % of the disc",
        100.0 * cells.disagree_share
    )
}

/// Why a pusher's polyhedral cone disagrees with its exact one on this
/// slice, in a sentence or two from the core's `cone_gap` (only where the
/// two disagree on more than `GAP_SHARE` of the disc).
pub fn gap_sentence(name: &str, cells: &SliceCells, grip: f64) -> Option<String> {
    let (cause, switch) = cells.gap?;
    let poly = cells.polyhedral.as_ref()?.area() / Slice::window().area();
    // |E \ P| and |P \ E| from |E|, |P| and |E xor P|.
    let strict = 100.0 * (cells.disagree_share + cells.exact_share - poly) / 2.0;
    let generous = 100.0 * (cells.disagree_share - cells.exact_share + poly) / 2.0;
    let counts = format!(
        "{:.1} % of the disc sticks outside it, {:.1} % inside it slips",
        strict.max(0.0),
        generous.max(0.0)
    );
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
            " {side} {n:.2} N {becomes}: the share jumps there, the exact cone does not."
        ));
    }
    Some(text)
}

/// The keyboard cursor's `(Vx, Vz)` (mm/s), kept in egui's memory under the
/// slice's id while the slice has focus.
fn cursor_id(id: egui::Id) -> egui::Id {
    id.with("cursor")
}

/// One arrow key's step of the cursor, in lattice cells (Shift: five).
fn arrow_step(ui: &egui::Ui) -> Option<[f64; 2]> {
    ui.input_mut(|i| {
        let fast = if i.modifiers.shift { 5.0 } else { 1.0 };
        let mut step = None;
        for (key, d) in [
            (Key::ArrowLeft, [-1.0, 0.0]),
            (Key::ArrowRight, [1.0, 0.0]),
            (Key::ArrowUp, [0.0, 1.0]),
            (Key::ArrowDown, [0.0, -1.0]),
        ] {
            for m in [egui::Modifiers::NONE, egui::Modifiers::SHIFT] {
                if i.consume_key(m, key) {
                    step = Some([d[0] * fast, d[1] * fast]);
                }
            }
        }
        step
    })
}

/// The stacked slice's largest side (points): a phone's width, or a
/// tablet's in portrait less its margins.
const STACKED_SIDE: f32 = 420.0;

/// The slice: its ω slider, the picture, one line per pusher. Returns
/// true when the settings changed (ω or, by a click or Enter, the probe).
/// `stacked`: below the 3D view in a scrolled column (a phone), where the
/// picture takes the width, not what is left of the screen's height.
pub fn show(
    ui: &mut egui::Ui,
    model: &Model,
    settings: &mut Settings,
    layers: TwistLayers,
    stacked: bool,
) -> bool {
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
    let side = if stacked {
        ui.available_width().min(STACKED_SIDE)
    } else {
        ui.available_width().min(ui.available_height() - 150.0)
    }
    .max(120.0);
    let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::click());
    response.widget_info(|| {
        egui::WidgetInfo::labeled(egui::Role::Canvas, true, "Slice: click, or arrow keys and Enter")
    });
    let frame = SliceFrame::new(rect);
    crate::spots::mark(ui, crate::spots::Spot::Slice, rect);
    // The keyboard: while focused, the arrows move a cursor on the slice's
    // lattice (kept on the disc) and Enter or Space sets the probe there.
    let cursor = if response.has_focus() {
        super::view3d::hold_arrows(ui, response.id);
        let id = cursor_id(response.id);
        let cell = Slice::cell();
        let snap = |v: f64| (v / cell).round() * cell;
        let mut at = ui
            .data(|d| d.get_temp::<[f64; 2]>(id))
            .unwrap_or([snap(settings.probe[0]), snap(settings.probe[1])]);
        if let Some(d) = arrow_step(ui) {
            let next = [at[0] + d[0] * cell, at[1] + d[1] * cell];
            if next[0].hypot(next[1]) <= SLICE_EXTENT + 1e-9 {
                at = next;
            }
        }
        if ui.input_mut(|i| {
            i.consume_key(egui::Modifiers::NONE, Key::Enter)
                || i.consume_key(egui::Modifiers::NONE, Key::Space)
        }) {
            settings.probe = [rounded(at[0]), rounded(at[1]), slice.omega];
            changed = true;
        }
        ui.data_mut(|d| d.insert_temp(id, at));
        Some(at)
    } else {
        ui.data_mut(|d| d.remove::<[f64; 2]>(cursor_id(response.id)));
        None
    };
    paint(ui, rect, frame, model, slice, settings, layers, cursor);
    let response = response.on_hover_text(
        "Click to set the probe to this (Vx, Vz) at the slice's ω. By keyboard: Tab to the slice, arrow keys \
         (Shift: five steps) move the cross, Enter sets the probe.",
    );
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
        .show(ui, |ui| words(ui, model, slice, layers));
    changed
}

/// The shares, why they are what they are, and the legend.
fn words(ui: &mut egui::Ui, model: &Model, slice: &Slice, layers: TwistLayers) {
    for (p, cells) in model.pushers.iter().zip(&slice.pushers) {
        ui.colored_label(color32(pusher_color(&p.name)), disagreement_text(&p.name, cells));
        if let Some(why) = gap_sentence(&p.name, cells, model.grip) {
            ui.label(RichText::new(why).color(color32(pusher_color(&p.name)).gamma_multiply(0.85)));
        }
    }
    let mut legend = Vec::new();
    if layers.curved {
        legend.push("Filled: the exact test says it sticks.");
    }
    if layers.polyhedral {
        legend.push("Thick outline: the polyhedral cone.");
    }
    if layers.curved && layers.polyhedral {
        legend.push("Hatched: exact and polyhedral disagree.");
    }
    if layers.gravity_free {
        legend.push("Dashed: the gravity-free cone.");
    }
    if layers.robust && model.uncertainty.is_some() {
        legend.push("Dark: robust over the box.");
    }
    if layers.uncertain {
        legend.push("Purple: more than one outcome is possible there.");
    }
    legend.push("Black dot: the probe; a ring when it turns at another ω (its Vx, Vz shown here).");
    ui.label(legend.join(" "));
    ui.label(
        RichText::new(format!(
            "The boundaries are the core's exact curves on this plane over the disc of {SLICE_EXTENT:.0} mm/s \
             (to 0.01° of direction); the shares are their areas. The Validation window's 2000 pushes are \
             random pushes of the classic experiment instead."
        ))
        .weak(),
    );
}

/// Fill `cut` with `color`: earcut on each piece (outer ring and holes;
/// egui fills convex paths only), and the rings stroked thinly in the same
/// colour so the edges are antialiased.
fn fill(painter: &egui::Painter, frame: SliceFrame, cut: &Cut, color: Color32) {
    for piece in cut.pieces() {
        let mut points: Vec<Pos2> = piece.outer.iter().map(|&v| frame.of_si(v)).collect();
        let mut holes = Vec::new();
        for h in &piece.holes {
            holes.push(points.len() as u32);
            points.extend(h.iter().map(|&v| frame.of_si(v)));
        }
        let mut triangles: Vec<u32> = Vec::new();
        earcut::Earcut::new().earcut(points.iter().map(|p| [p.x, p.y]), &holes, &mut triangles);
        let mut mesh = Mesh::default();
        for p in &points {
            mesh.colored_vertex(*p, color);
        }
        mesh.indices = triangles;
        painter.add(Shape::mesh(mesh));
    }
    outline(painter, frame, cut, Stroke::new(1.0, color));
}

/// Stroke every loop of `cut`.
fn outline(painter: &egui::Painter, frame: SliceFrame, cut: &Cut, stroke: Stroke) {
    for l in &cut.loops {
        let points: Vec<Pos2> = l.iter().map(|&v| frame.of_si(v)).collect();
        painter.add(Shape::closed_line(points, stroke));
    }
}

/// Dash every loop of `cut`.
fn dashed(painter: &egui::Painter, frame: SliceFrame, cut: &Cut, stroke: Stroke) {
    for l in &cut.loops {
        let mut points: Vec<Pos2> = l.iter().map(|&v| frame.of_si(v)).collect();
        if let Some(&first) = points.first() {
            points.push(first);
        }
        painter.extend(Shape::dashed_line(&points, stroke, 5.0, 4.0));
    }
}

/// Diagonal hatching exactly over the part of the disc where `a` and `b`
/// disagree: each hatch line is clipped to the stretches inside one cut
/// and not the other (the core's `xor_spans`).
fn hatch(painter: &egui::Painter, frame: SliceFrame, a: &Cut, b: &Cut, stroke: Stroke) {
    let spacing = 5.0 / f64::from(frame.scale) * 1e-3; // 5 points, in m/s
    let r = SLICE_EXTENT * 1e-3;
    let d = [std::f64::consts::FRAC_1_SQRT_2, std::f64::consts::FRAC_1_SQRT_2];
    let n = [d[1], -d[0]];
    let lines = (2.0 * r / spacing).ceil() as i64;
    for k in -lines / 2..=lines / 2 {
        let c = k as f64 * spacing;
        let p = [n[0] * c, n[1] * c];
        for [t0, t1] in xor_spans(&a.spans(p, d), &b.spans(p, d)) {
            let at = |t: f64| frame.of_si([p[0] + t * d[0], p[1] + t * d[1]]);
            painter.line_segment([at(t0), at(t1)], stroke);
        }
    }
}

/// The picture: fills, outlines, hatching, axes, the probe and the cursor.
#[allow(clippy::too_many_arguments)]
fn paint(
    ui: &egui::Ui,
    rect: Rect,
    frame: SliceFrame,
    model: &Model,
    slice: &Slice,
    settings: &Settings,
    layers: TwistLayers,
    cursor: Option<[f64; 2]>,
) {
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
    for (i, cells) in slice.pushers.iter().enumerate() {
        let c = color_of(&model.scenario, i);
        let color = color32(c);
        if layers.curved {
            fill(&painter, frame, &cells.exact, color.gamma_multiply(0.35));
        }
        if layers.robust
            && let Some(robust) = &cells.robust
        {
            fill(
                &painter,
                frame,
                robust,
                color32(robust_color(c)).gamma_multiply(0.6),
            );
        }
        if layers.uncertain
            && let Some(cut) = model.pushers[i]
                .uncertain
                .as_ref()
                .and_then(|u| u.slice_at(slice.omega))
        {
            fill(&painter, frame, cut, color32(UNCERTAIN).gamma_multiply(0.7));
        }
        if layers.gravity_free {
            dashed(
                &painter,
                frame,
                &cells.gravity_free,
                Stroke::new(1.2, color.gamma_multiply(0.75)),
            );
        }
        let Some(poly) = &cells.polyhedral else { continue };
        if layers.curved && layers.polyhedral {
            hatch(
                &painter,
                frame,
                &cells.exact,
                poly,
                Stroke::new(1.0, Color32::from_black_alpha(170)),
            );
        }
        if layers.polyhedral {
            outline(&painter, frame, poly, Stroke::new(2.0, color));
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
    // The keyboard cursor: a cross with a focus-coloured ring.
    if let Some(c) = cursor {
        let p = frame.to_screen(c);
        let ink = Stroke::new(1.5, ui.visuals().selection.stroke.color);
        painter.line_segment([p - vec2(7.0, 0.0), p + vec2(7.0, 0.0)], ink);
        painter.line_segment([p - vec2(0.0, 7.0), p + vec2(0.0, 7.0)], ink);
        painter.circle_stroke(p, 5.0, ink);
        painter.rect_stroke(rect, 2.0, ink, egui::StrokeKind::Inside);
    }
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
