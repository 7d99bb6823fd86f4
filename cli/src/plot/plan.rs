//! `mcone plot plan`: a regrasp plan in the grasp plane (the gripper's
//! frame, mm, finger centre at the origin, DESIGN §2): the object's outline
//! at the start (filled) and the goal (dashed), where each push ends
//! (thin), the COM's path coloured by the pusher pushing, the pushers at
//! the start, the finger patch, and as light dots every pose the search
//! reached, so a failed search shows the region it covered. The plan is the
//! core's (planned here, or re-planned from a saved report by the core's
//! `replay`) and its path the core's waypoints.

use super::{Figure, Mark, colour};
use crate::Invalid;
use crate::args::PlotPlanArgs;
use crate::plan::{config, load, refusal};
use motioncone_core::kinematics::{Pose, rotate};
use motioncone_core::planner::{PlanResult, Propagation, plan};
use motioncone_core::replay::{read_report, replay};
use motioncone_core::spatial::Vec2;
use motioncone_core::trajectory::{Timing, waypoints};
use motioncone_core::units::show_number;
use motioncone_core::{PusherShape, Scenario};
use plotters::coord::Shift;
use plotters::prelude::*;

/// A polyline in the gripper frame (mm).
type Line = Vec<(f64, f64)>;

/// The figure.
pub struct PlanFigure {
    title: String,
    start: Line,
    goal: Line,
    ends: Vec<Line>,
    /// The COM's path, per push: pusher index and points.
    path: Vec<(usize, Line)>,
    /// The pushers at the start: name, and their contact (two points, or one).
    pushers: Vec<(String, Line)>,
    patch: Line,
    reached: Line,
    summary: String,
}

/// `p` (object coordinates, m) in the gripper frame at `q` (mm):
/// `R(θ)(p − at) + (X, Z)` (DESIGN §2).
fn in_gripper(q: &Pose, at: Vec2, p: Vec2) -> (f64, f64) {
    let g = rotate(q.theta, p - at) + Vec2::new(q.x, q.z);
    (g.x * 1e3, g.y * 1e3)
}

/// The closed outline of `s`'s object at `q`.
fn outline(s: &Scenario, q: &Pose) -> Line {
    let v = s.object.polygon.vertices();
    v.iter()
        .chain(v.first())
        .map(|&p| in_gripper(q, s.grasp.at, p))
        .collect()
}

impl PlanFigure {
    /// Plan (or re-plan a saved report) as `a` asks.
    pub fn new(a: &PlotPlanArgs) -> Result<Self, Invalid> {
        let (s, r) = match (&a.plan, &a.scenario) {
            (Some(path), _) => {
                let doc = read_report(path).map_err(Invalid)?;
                let r = replay(&doc, &path.display().to_string()).map_err(Invalid)?;
                (r.scenario, r.result)
            }
            (None, Some(path)) => {
                let (s, grip) = load(path, a.grip)?;
                let c = config(&s, grip, a.seed, a.iterations, Propagation::MotionCone, None);
                let r = plan(&s, &c, &mut |_| false).map_err(|e| refusal(&s, &e, a.grip.is_some()))?;
                (s, r)
            }
            (None, None) => return Err(Invalid("give a scenario file, or --plan PLAN_JSON".into())),
        };
        Ok(Self::of(&s, &r))
    }

    fn of(s: &Scenario, r: &PlanResult) -> Self {
        let at = s.grasp.at;
        let pushes = r.pushes();
        let ways = waypoints(s, r, &Timing::per_edge(20));
        let mut path: Vec<(usize, Line)> = Vec::new();
        for w in &ways {
            let p = in_gripper(&w.object, at, s.object.com);
            match path.last_mut() {
                Some((i, line)) if *i == w.pusher && !w.switch => line.push(p),
                _ => path.push((w.pusher, vec![p])),
            }
        }
        let start = s.task.start;
        let pushers = s
            .pushers
            .iter()
            .map(|p| {
                let pts = match p.shape {
                    PusherShape::Line(a, b) => vec![in_gripper(&start, at, a), in_gripper(&start, at, b)],
                    PusherShape::Point(q) => vec![in_gripper(&start, at, q)],
                };
                (p.name.clone(), pts)
            })
            .collect();
        let radius = s.grasp.patch_radius * 1e3;
        let patch = (0..=64)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / 64.0;
                (radius * t.cos(), radius * t.sin())
            })
            .collect();
        let reached = r
            .tree
            .nodes
            .iter()
            .map(|n| in_gripper(&n.pose, at, s.object.com))
            .collect();
        let names: Vec<&str> = pushes.iter().map(|p| p.name.as_str()).collect();
        let summary = if r.found {
            format!(
                "{} push(es) ({}), cost {}, {} nodes",
                pushes.len(),
                names.join(", "),
                show_number((r.cost() * 1e3).round() / 1e3),
                r.tree.nodes.len()
            )
        } else {
            format!(
                "NO PLAN in {} iterations; {} nodes, the path to the closest",
                r.iterations,
                r.tree.nodes.len()
            )
        };
        Self {
            title: format!("{}: {summary}", s.object.name),
            start: outline(s, &start),
            goal: outline(s, &s.task.goal),
            ends: pushes.iter().map(|p| outline(s, &p.to)).collect(),
            path,
            pushers,
            patch,
            reached,
            summary,
        }
    }
}

impl Figure for PlanFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let mut chart = super::chart(
            root,
            &self.title,
            self.axes(),
            ("X [mm], gripper frame", "Z [mm]"),
        )?;
        let grey = RGBColor(120, 120, 120);
        let dots = RGBColor(170, 170, 200);
        chart
            .draw_series(std::iter::once(Polygon::new(
                self.start.clone(),
                RGBColor(220, 225, 235).filled(),
            )))
            .map_err(e)?;
        chart
            .draw_series(self.reached.iter().map(|&p| Circle::new(p, 2, dots.filled())))
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(self.start.clone(), BLACK.stroke_width(2)))
            .map_err(e)?;
        for end in &self.ends {
            chart
                .draw_series(LineSeries::new(end.clone(), grey.stroke_width(1)))
                .map_err(e)?;
        }
        chart
            .draw_series(DashedLineSeries::new(
                self.goal.clone(),
                8,
                5,
                RED.stroke_width(2),
            ))
            .map_err(e)?;
        chart
            .draw_series(LineSeries::new(self.patch.clone(), BLACK.stroke_width(1)))
            .map_err(e)?;
        for (i, line) in &self.path {
            let name = self.pushers.get(*i).map_or("", |p| p.0.as_str());
            chart
                .draw_series(LineSeries::new(line.clone(), colour(name).stroke_width(3)))
                .map_err(e)?;
        }
        let mut items = vec![
            (Mark::Line(BLACK, 2), "the object at the start".to_string()),
            (Mark::Dashed(RED), "the object at the goal".to_string()),
            (Mark::Line(grey, 1), "the object where each push ends".to_string()),
            (Mark::Ring(BLACK), "the finger patch (the origin)".to_string()),
            (
                Mark::Dot(dots),
                format!("the COM at the {} poses reached", self.reached.len()),
            ),
        ];
        for (name, pts) in &self.pushers {
            let c = colour(name);
            if pts.len() == 2 {
                chart
                    .draw_series(LineSeries::new(pts.clone(), c.stroke_width(6)))
                    .map_err(e)?;
            } else {
                chart
                    .draw_series(pts.iter().map(|&p| Circle::new(p, 6, c.filled())))
                    .map_err(e)?;
            }
            items.push((
                Mark::Line(c, 4),
                format!("{name}, and the COM's path as it pushes"),
            ));
        }
        super::legend(root, &items)?;
        Ok(())
    }

    fn axes(&self) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
        let all = self
            .start
            .iter()
            .chain(&self.goal)
            .chain(self.ends.iter().flatten())
            .chain(&self.reached);
        let (mut x0, mut x1, mut z0, mut z1) =
            (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for &(x, z) in all {
            (x0, x1, z0, z1) = (x0.min(x), x1.max(x), z0.min(z), z1.max(z));
        }
        // Equal scales, the drawing centred, 8 % to spare.
        super::equal_scales(
            0.5 * (x0 + x1),
            0.5 * (z0 + z1),
            1.08 * (x1 - x0),
            1.08 * (z1 - z0),
        )
    }

    fn shows(&self) -> String {
        format!("plan: {}", self.summary)
    }
}
