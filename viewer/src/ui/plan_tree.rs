//! The Plan tab's tree in configuration space (X–Z, mm): the search's
//! nodes and edges in their pushers' colours, the plan, the start and the
//! goal's tolerance box, a run's executed path and replans (`run_view`),
//! on axes with millimetre ticks. The view is the task's box (start and
//! goal with their tolerance, and a margin), fixed for a scenario, so two
//! plans of one task are drawn at one scale and can be compared; what lies
//! outside it is clipped, and counted in the caption.

use super::run_view::{self, RunPaths};
use super::twist_view::color32;
use crate::scenes::color_of;
use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};
use motioncone_core::planner::{Node, PlanStep, Reached};
use motioncone_core::{Pose, Scenario};

/// What the tree view draws.
pub struct TreeScene<'a> {
    /// The scenario planned on (its task frames the view).
    pub scenario: &'a Scenario,
    /// The tree's nodes, in insertion order.
    pub nodes: &'a [Node],
    /// How many of them are drawn (the growth animation).
    pub revealed: usize,
    /// The plan, drawn once the tree is whole.
    pub path: &'a [PlanStep],
    /// The playback's pose (a ring).
    pub now: Option<Pose>,
    /// A run's paths, when one is shown.
    pub run: Option<RunPaths>,
}

/// The view's box in X–Z (mm): the start and the goal with its tolerance,
/// grown by half their distance (at least 5 mm, and twice the largest
/// tolerance) on every side. It depends on the task alone, never on a plan.
pub fn view_box(s: &Scenario) -> (Vec2, Vec2) {
    let t = &s.task;
    let mm = |q: &Pose| {
        let [x, z, _] = q.to_display();
        Vec2::new(x as f32, z as f32)
    };
    let tol = mm(&t.tolerance);
    let (a, b) = (mm(&t.start), mm(&t.goal));
    let (lo, hi) = (a.min(b - tol), a.max(b + tol));
    let margin = (0.5 * (b - a).length()).max(5.0).max(2.0 * tol.max_elem());
    (lo - Vec2::splat(margin), hi + Vec2::splat(margin))
}

/// Room left of and under the plot for the tick labels (points).
const LEFT: f32 = 46.0;
const BOTTOM: f32 = 18.0;

/// Draw `scene` in `rect`'s worth of space; `title` goes above. Returns
/// how many of the drawn nodes lay outside the view.
pub fn draw(ui: &mut egui::Ui, size: Vec2, scene: &TreeScene<'_>) -> usize {
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    let outer = ui.painter_at(rect);
    outer.rect_filled(rect, 4.0, Color32::from_gray(250));
    let plot = Rect::from_min_max(
        rect.min + Vec2::new(LEFT, 14.0),
        rect.max - Vec2::new(6.0, BOTTOM),
    );
    if plot.width() < 10.0 || plot.height() < 10.0 {
        return 0;
    }
    let s = scene.scenario;
    let (lo, hi) = view_box(s);
    let span = (hi - lo).max(Vec2::splat(1e-3));
    // One scale for X and Z, so a turn looks like a turn.
    let scale = (plot.width() / span.x).min(plot.height() / span.y);
    let mid = (lo + hi) * 0.5;
    let xz = |q: &Pose| {
        let [x, z, _] = q.to_display();
        Vec2::new(x as f32, z as f32)
    };
    let screen = |v: Vec2| plot.center() + Vec2::new(v.x - mid.x, -(v.y - mid.y)) * scale;
    let at = |q: &Pose| screen(xz(q));
    // What the plot shows, in mm: the box, widened along one axis.
    let seen_lo = mid - plot.size() * 0.5 / scale;
    let seen_hi = mid + plot.size() * 0.5 / scale;
    axes(&outer, plot, (seen_lo, seen_hi), &screen);
    let painter = ui.painter_at(plot);
    let nodes = scene.nodes;
    let drawn = &nodes[..scene.revealed.min(nodes.len())];
    for n in drawn {
        if let (Some(p), Some(k)) = (n.parent, n.pusher)
            && let Some(parent) = nodes.get(p)
        {
            let c = color32(color_of(s, k)).gamma_multiply(0.6);
            painter.line_segment([at(&parent.pose), at(&n.pose)], Stroke::new(1.0, c));
        }
    }
    // How each node was reached: a hollow square where the push was
    // projected onto a cone (or sampled), a dot where the wanted push
    // stuck as it was; straight pushes unmarked.
    for n in drawn {
        let c = color32(color_of(s, n.pusher.unwrap_or(0)));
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
    let outside = drawn.iter().filter(|n| !plot.contains(at(&n.pose))).count();
    if scene.revealed >= nodes.len() && !scene.path.is_empty() {
        let path: Vec<Pos2> = scene.path.iter().map(|s| at(&s.pose)).collect();
        painter.add(egui::Shape::line(path, Stroke::new(3.0, Color32::from_gray(20))));
    }
    let task = &s.task;
    let tol = xz(&task.tolerance);
    let goal_box = Rect::from_center_size(at(&task.goal), (tol * 2.0 * scale).max(Vec2::splat(8.0)));
    // The start, the goal box and the now ring are marks before a run's
    // labels look for room.
    let mut placer = super::labels::Placer::new("tree", rect);
    placer.mark(
        "start",
        Rect::from_center_size(at(&task.start), Vec2::splat(10.0)),
    );
    placer.mark("goal box", goal_box.expand(1.0));
    if let Some(q) = scene.now {
        placer.mark("now", Rect::from_center_size(at(&q), Vec2::splat(18.0)));
    }
    if let Some(run) = &scene.run {
        run_view::draw_paths(&painter, &response, run, &at, Some(&mut placer));
    }
    painter.circle_filled(at(&task.start), 5.0, Color32::from_rgb(20, 140, 40));
    painter.rect_stroke(
        goal_box,
        0.0,
        Stroke::new(2.0, Color32::from_rgb(200, 30, 30)),
        egui::StrokeKind::Middle,
    );
    if let Some(q) = scene.now {
        painter.circle_stroke(at(&q), 7.0, Stroke::new(2.5, Color32::BLACK));
    }
    placer.extent(
        "tree",
        super::labels::bounds(drawn.iter().map(|n| at(&n.pose)), 0.0).intersect(plot),
    );
    placer.finish(ui.ctx());
    outside
}

/// The axes' ticks in mm along the plot's left and bottom edges, with
/// light grid lines; `seen` is the range shown (mm).
fn axes(painter: &egui::Painter, plot: Rect, seen: (Vec2, Vec2), screen: &dyn Fn(Vec2) -> Pos2) {
    let (lo, hi) = seen;
    let grid = Stroke::new(0.5, Color32::from_gray(222));
    let tick = Stroke::new(1.0, Color32::from_gray(110));
    let font = egui::FontId::proportional(11.0);
    let text = Color32::from_gray(60);
    let xs = super::axis_ticks::ticks(f64::from(lo.x), f64::from(hi.x), (plot.width() / 70.0) as usize);
    let zs = super::axis_ticks::ticks(
        f64::from(lo.y),
        f64::from(hi.y),
        (plot.height() / 40.0).max(2.0) as usize,
    );
    let label = |v: f64, all: &[f64]| {
        let step = all.windows(2).map(|w| w[1] - w[0]).next().unwrap_or(1.0);
        if step >= 1.0 {
            format!("{v:.0}")
        } else {
            format!("{v:.1}")
        }
    };
    // No tick label under the axes' names.
    for x in &xs {
        let p = screen(Vec2::new(*x as f32, 0.0));
        if p.x > plot.right() - 44.0 {
            continue;
        }
        painter.line_segment([Pos2::new(p.x, plot.top()), Pos2::new(p.x, plot.bottom())], grid);
        painter.line_segment(
            [Pos2::new(p.x, plot.bottom()), Pos2::new(p.x, plot.bottom() + 3.0)],
            tick,
        );
        painter.text(
            Pos2::new(p.x, plot.bottom() + 3.0),
            egui::Align2::CENTER_TOP,
            label(*x, &xs),
            font.clone(),
            text,
        );
    }
    for z in &zs {
        let p = screen(Vec2::new(0.0, *z as f32));
        painter.line_segment([Pos2::new(plot.left(), p.y), Pos2::new(plot.right(), p.y)], grid);
        painter.line_segment(
            [Pos2::new(plot.left() - 3.0, p.y), Pos2::new(plot.left(), p.y)],
            tick,
        );
        painter.text(
            Pos2::new(plot.left() - 5.0, p.y),
            egui::Align2::RIGHT_CENTER,
            label(*z, &zs),
            font.clone(),
            text,
        );
    }
    painter.text(
        plot.right_bottom() + Vec2::new(0.0, 3.0),
        egui::Align2::RIGHT_TOP,
        "X [mm]",
        font.clone(),
        text,
    );
    painter.text(
        plot.left_top() + Vec2::new(-5.0, -2.0),
        egui::Align2::RIGHT_BOTTOM,
        "Z [mm]",
        font,
        text,
    );
    painter.rect_stroke(
        plot,
        0.0,
        Stroke::new(1.0, Color32::from_gray(170)),
        egui::StrokeKind::Middle,
    );
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use motioncone_core::planner::{PlannerConfig, plan};

    /// The box is the task's, whatever the plan: and on every shipped task
    /// the plan of seed 0 lies inside it, so the fixed scale hides no plan.
    #[test]
    fn the_view_is_the_task_s_box_and_holds_every_shipped_plan() {
        for (name, text) in crate::assets::SCENARIOS {
            let s = Scenario::from_toml(text, name).unwrap();
            let (lo, hi) = view_box(&s);
            let mut other = s.clone();
            other.object.mass *= 2.0;
            assert_eq!(
                view_box(&other),
                (lo, hi),
                "{name}: the box follows the task alone"
            );
            let r = plan(&s, &PlannerConfig::for_scenario(&s), &mut |_| false).unwrap();
            for step in &r.steps {
                let [x, z, _] = step.pose.to_display();
                let (x, z) = (x as f32, z as f32);
                assert!(
                    (lo.x..=hi.x).contains(&x) && (lo.y..=hi.y).contains(&z),
                    "{name}: plan pose ({x:.1}, {z:.1}) outside {lo:?}..{hi:?}"
                );
            }
        }
    }
}
