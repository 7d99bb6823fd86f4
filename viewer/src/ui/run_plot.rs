//! The run's estimate over time (`run_view`): the friction, grip and mass
//! factors the controller believed at each row, solid, against the truth,
//! dashed in the same colour, with the replans as ticks and a cursor at the
//! playback's time; round ticks on both axes (`axis_ticks`).

use egui::{Color32, Pos2, Rect, Sense, Shape, Stroke, Vec2};
use motioncone_core::control::run_file::RunFile;

/// A replan's mark: Okabe and Ito's yellow, the one colour of their set
/// no pusher has (`motioncone_core::palette`), always with a dark edge,
/// since it is faint on white (the yellow it replaced, (245, 200, 40), was
/// near the left pusher's orange).
const REPLAN: Color32 = Color32::from_rgb(240, 228, 66);

/// The edge of a replan's mark.
const REPLAN_EDGE: Color32 = Color32::from_gray(40);

/// A replan's mark centred at `c`, `d` from centre to corner.
pub fn replan_mark(c: Pos2, d: f32) -> Shape {
    Shape::convex_polygon(
        vec![
            c + Vec2::new(0.0, -d),
            c + Vec2::new(d, 0.0),
            c + Vec2::new(0.0, d),
            c + Vec2::new(-d, 0.0),
        ],
        REPLAN,
        Stroke::new(1.2, REPLAN_EDGE),
    )
}

/// The estimate's factors, each with its truth dashed in its colour.
const FACTOR_COLORS: [Color32; 3] = [
    Color32::from_rgb(30, 30, 30),
    Color32::from_rgb(0, 128, 128),
    Color32::from_rgb(150, 85, 20),
];

/// The estimate of the factors over time, each solid, with the truth
/// dashed in its colour, the replans as ticks and a cursor at now.
pub fn estimate_plot(ui: &mut egui::Ui, r: &RunFile, time: f64, size: Vec2) {
    let est: Vec<(f64, [f64; 3])> = (r.trace.iter())
        .filter_map(|row| row.estimate.map(|e| (row.t, [e.friction, e.grip, e.mass])))
        .collect();
    if est.is_empty() {
        ui.label("Open loop: nothing was estimated.");
        return;
    }
    ui.label(
        "The estimate over time (solid) against the truth (dashed): friction (black), grip (teal), \
         mass (brown), as factors on the file's values; yellow ticks: replans.",
    );
    let (rect, _) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, Color32::from_gray(250));
    let truth = [r.truth.friction, r.truth.grip, r.truth.mass];
    let values = est.iter().flat_map(|e| e.1).chain(truth).chain([1.0]);
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    let pad = ((hi - lo) * 0.1).max(0.05);
    let (lo, hi) = (lo - pad, hi + pad);
    let (t0, t1) = r.span();
    let plot = Rect::from_min_max(rect.min + Vec2::new(40.0, 6.0), rect.max - Vec2::new(8.0, 18.0));
    let x = |t: f64| plot.left() + ((t - t0) / (t1 - t0).max(1e-9)) as f32 * plot.width();
    let y = |v: f64| plot.bottom() - ((v - lo) / (hi - lo)) as f32 * plot.height();
    let axis = Stroke::new(1.0, Color32::from_gray(120));
    let font = egui::FontId::proportional(11.0);
    let text = Color32::from_gray(60);
    for v in super::axis_ticks::ticks(lo, hi, 4) {
        painter.line_segment(
            [Pos2::new(plot.left() - 3.0, y(v)), Pos2::new(plot.right(), y(v))],
            Stroke::new(0.5, Color32::from_gray(215)),
        );
        painter.text(
            Pos2::new(plot.left() - 5.0, y(v)),
            egui::Align2::RIGHT_CENTER,
            format!("{v:.2}"),
            font.clone(),
            text,
        );
    }
    for t in super::axis_ticks::ticks(t0, t1, 8) {
        painter.line_segment(
            [
                Pos2::new(x(t), plot.bottom()),
                Pos2::new(x(t), plot.bottom() + 3.0),
            ],
            axis,
        );
        painter.text(
            Pos2::new(x(t), plot.bottom() + 4.0),
            egui::Align2::CENTER_TOP,
            format!("{t:.1} s"),
            font.clone(),
            text,
        );
    }
    painter.line_segment([plot.left_bottom(), plot.right_bottom()], axis);
    painter.line_segment([plot.left_bottom(), plot.left_top()], axis);
    // Each replan a thin dark tick across the plot with the tree's mark on
    // top (a yellow line alone is faint on white).
    for rp in &r.replans {
        let tick = [Pos2::new(x(rp.t), plot.top()), Pos2::new(x(rp.t), plot.bottom())];
        painter.extend(Shape::dashed_line(&tick, Stroke::new(1.0, REPLAN_EDGE), 3.0, 3.0));
        painter.add(replan_mark(Pos2::new(x(rp.t), plot.top()), 4.0));
    }
    for (i, c) in FACTOR_COLORS.iter().enumerate() {
        let line: Vec<Pos2> = est.iter().map(|(t, e)| Pos2::new(x(*t), y(e[i]))).collect();
        painter.add(Shape::line(line, Stroke::new(1.8, *c)));
        let level = [
            Pos2::new(plot.left(), y(truth[i])),
            Pos2::new(plot.right(), y(truth[i])),
        ];
        painter.extend(Shape::dashed_line(&level, Stroke::new(1.2, *c), 6.0, 4.0));
    }
    let now = x(time.clamp(t0, t1));
    painter.line_segment(
        [Pos2::new(now, plot.top()), Pos2::new(now, plot.bottom())],
        Stroke::new(1.0, Color32::from_gray(40)),
    );
}
