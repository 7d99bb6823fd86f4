//! The grasp in 2D, in the gripper's frame: the finger patch stays put and the
//! object (with the pushers stuck to it) moves to the configuration shown.
//! Also drawn: each pusher's friction cone, gravity, the object at the goal
//! as a solid blue-grey outline labelled "goal", and the probe push's
//! ghosts (dashed). The view is fitted to everything it draws (the object
//! at the start, the goal, the configuration shown and any planned path),
//! and its labels are placed clear of every mark (`labels`).

use super::grasp_handles;
use super::labels::{Placer, bounds};
use super::twist_view::color32;
use crate::edit::Gesture;
use crate::model::{GraspState, Model, Settings};
use crate::scenes::{color_of, pusher_color};
use egui::{Color32, Pos2, Rect, RichText, Sense, Shape, Stroke, Vec2};
use motioncone_core::friction_cone::PusherShape;
use motioncone_core::gravity::SupportKind;
use motioncone_core::kinematics::rotate;
use motioncone_core::outcome::Mode;
use motioncone_core::spatial::{Vec2 as P, perp};
use motioncone_core::units::fixed;
use motioncone_core::{Pose, Scenario, Twist};

/// Room kept free around the content for labels (points).
const MARGIN: f32 = 46.0;
/// Length of a friction-cone edge drawn at a pusher contact (m).
const CONE_LENGTH: f64 = 0.010;

/// Maps gripper-frame points to the screen.
#[derive(Debug, Clone, Copy)]
pub(super) struct View {
    rect: Rect,
    /// Screen points per metre.
    scale: f32,
    /// The gripper-frame point at the rect's centre (m).
    centre: P,
    /// Length of the gravity arrow (m).
    arrow: f64,
}

/// An object point at configuration `q` in the gripper frame: `R(θ)(p − at) + (X, Z)`.
fn placed(scenario: &Scenario, q: &Pose, p: P) -> P {
    rotate(q.theta, p - scenario.grasp.at) + P::new(q.x, q.z)
}

/// The world length of the gravity arrow: a fifth of the content's size,
/// and at least [`ARROW_PAST_PATCH`] finger-patch radii, so that on a
/// small object (or under a wide patch) the arrow from a COM under the
/// patch still reaches well past the patch's dark disc.
fn arrow_length(span: f64, patch_radius: f64) -> f64 {
    (0.2 * span).max(ARROW_PAST_PATCH * patch_radius)
}

/// How many finger-patch radii the gravity arrow is long at least.
const ARROW_PAST_PATCH: f64 = 2.5;

impl View {
    /// A view of `rect` that holds the object at every pose of `poses`, the
    /// pushers and their cones at `pose`, the finger patch and the gravity
    /// arrow, with [`MARGIN`] points to spare.
    fn fit(rect: Rect, s: &Scenario, drawn: &[P], pose: &Pose, poses: &[Pose]) -> Self {
        let mut pts: Vec<P> = Vec::new();
        for q in poses.iter().chain([pose]) {
            pts.extend(drawn.iter().map(|v| placed(s, q, *v)));
        }
        for p in &s.pushers {
            for end in ends(p) {
                pts.push(placed(s, pose, end));
                for f in p.friction_cone.generators() {
                    let d = P::new(f.0.x, f.0.y).normalize() * CONE_LENGTH;
                    pts.push(placed(s, pose, end + d));
                }
            }
        }
        let r = s.grasp.patch_radius;
        pts.extend([P::new(-r, -r), P::new(r, r)]);
        let (lo, hi) = pts.iter().fold(
            (P::repeat(f64::INFINITY), P::repeat(f64::NEG_INFINITY)),
            |(lo, hi), p| (lo.inf(p), hi.sup(p)),
        );
        let arrow = arrow_length((hi - lo).max().max(1e-3), r);
        if s.gravity.in_plane() > 0.0 {
            let com = placed(s, pose, s.object.com);
            let tip = com + rotate(pose.theta, s.gravity.direction) * arrow;
            pts.push(tip);
        }
        let (lo, hi) = pts.iter().fold((lo, hi), |(lo, hi), p| (lo.inf(p), hi.sup(p)));
        let size = hi - lo;
        let room = (rect.size() - Vec2::splat(2.0 * MARGIN)).max(Vec2::splat(10.0));
        let scale = (room.x / size.x.max(1e-4) as f32).min(room.y / size.y.max(1e-4) as f32);
        Self {
            rect,
            scale,
            centre: (lo + hi) * 0.5,
            arrow,
        }
    }

    /// Screen points per metre.
    pub(super) fn scale(&self) -> f32 {
        self.scale
    }

    /// The same view with the gripper frame moved by `d` (m) on the screen.
    fn shifted(self, d: P) -> Self {
        Self {
            centre: self.centre - d,
            ..self
        }
    }

    /// A gripper-frame point (m) on the screen (z up).
    pub(super) fn screen(&self, p: P) -> Pos2 {
        let d = p - self.centre;
        self.rect.center() + Vec2::new(d.x as f32, -(d.y as f32)) * self.scale
    }

    /// An object point at configuration `q` on the screen.
    pub(super) fn object(&self, scenario: &Scenario, q: &Pose, p: P) -> Pos2 {
        self.screen(placed(scenario, q, p))
    }

    /// The gripper-frame point under screen point `pos`: the inverse of
    /// [`screen`](Self::screen).
    pub(super) fn gripper_at(&self, pos: Pos2) -> P {
        let d = (pos - self.rect.center()) / self.scale;
        self.centre + P::new(f64::from(d.x), -f64::from(d.y))
    }

    /// The object point at configuration `q` under screen point `pos`: the
    /// inverse of [`object`](Self::object).
    pub(super) fn object_at(&self, scenario: &Scenario, q: &Pose, pos: Pos2) -> P {
        rotate(-q.theta, self.gripper_at(pos) - P::new(q.x, q.z)) + scenario.grasp.at
    }
}

/// A pusher's contact end points (object coordinates).
fn ends(p: &motioncone_core::scenario::Pusher) -> Vec<P> {
    match p.shape {
        PusherShape::Point(a) => vec![a],
        PusherShape::Line(a, b) => vec![a, b],
    }
}
/// The outline as drawn: its vertices less those within [`DRAWN_TOLERANCE`]
/// of the object's size from the last one kept, the tolerance doubled until
/// at most [`MAX_DRAWN`] are left. So an outline of 100 000 vertices (the
/// format allows them) draws as the hundreds a picture can show, in
/// milliseconds, not a minute, while an outline of ordinary vertices draws
/// whole. Only the picture is simplified: every cone, verdict and handle
/// uses the outline itself. (Radial-distance decimation, by hand: a pass per
/// doubling, and an error below a pixel or two at the sizes the picture has.)
pub fn drawn_outline(vertices: &[P]) -> Vec<P> {
    let (lo, hi) = vertices.iter().fold(
        (P::repeat(f64::INFINITY), P::repeat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    );
    let mut tol = DRAWN_TOLERANCE * (hi - lo).max();
    loop {
        let mut out: Vec<P> = Vec::new();
        for v in vertices {
            if out.last().is_none_or(|l| (v - l).norm() >= tol) {
                out.push(*v);
            }
        }
        if out.len() <= MAX_DRAWN || !tol.is_finite() || tol <= 0.0 {
            return out;
        }
        tol *= 2.0;
    }
}

/// How far apart drawn vertices are at least, in object sizes: 0.3 px on a
/// 300 px picture of the object.
pub const DRAWN_TOLERANCE: f64 = 1e-3;

/// The most vertices an outline is drawn with (a zigzag of fine teeth is
/// drawn as its envelope's few hundred).
pub const MAX_DRAWN: usize = 2000;

fn filled_polygon(points: &[Pos2], fill: Color32) -> Shape {
    let mut triangles: Vec<u32> = Vec::new();
    earcut::Earcut::new().earcut(points.iter().map(|p| [p.x, p.y]), &[], &mut triangles);
    let mut mesh = egui::Mesh::default();
    for p in points {
        mesh.colored_vertex(*p, fill);
    }
    mesh.indices = triangles;
    Shape::mesh(mesh)
}

/// What moves the object in the picture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Motion {
    /// Plan playback: the pusher in use and its twist, whose force on the
    /// object is drawn (`None` between pushes).
    Plan(Option<(usize, Twist)>),
    /// The probe twist: where a pusher's push of it slips, what the object
    /// does instead is drawn (`ghosts`).
    Probe,
}

/// The goal's outline, label and handles: a slate blue-grey none of the
/// pusher colours or ghosts has.
pub(super) const GOAL: Color32 = Color32::from_rgb(90, 100, 130);

/// The dashes of the object where the probe's push sticks.
const STICK_GHOST: Color32 = Color32::from_gray(70);

/// Share of the object's size that the fastest point of its outline moves
/// by under the probe twist, in the time the ghosts are drawn after.
const GHOST_TRAVEL: f64 = 0.15;

/// Where each pusher's push takes the object (DESIGN §3.8): per pusher,
/// its first outcome that moves the object in the grasp (the probe twist
/// itself where it sticks), and the pose after `dt` s of it, with `dt` the
/// time in which the probe twist would move the outline's fastest point by
/// [`GHOST_TRAVEL`] of the object's size. Riding along does not move the
/// object in the grasp, so it has no ghost (its words say it).
fn ghosts(model: &Model, pose: &Pose) -> (f64, Vec<(usize, Pose, Mode)>) {
    let s = &model.scenario;
    let v = model.probe;
    let verts = s.object.polygon.vertices();
    let fastest = verts
        .iter()
        .map(|p| (v.linear() + perp(p - s.object.com) * v.angular()).norm())
        .fold(0.0, f64::max);
    let (lo, hi) = verts.iter().fold(
        (P::repeat(f64::INFINITY), P::repeat(f64::NEG_INFINITY)),
        |(lo, hi), p| (lo.inf(p), hi.sup(p)),
    );
    let size = (hi - lo).max();
    if !(fastest > 0.0 && size.is_finite()) {
        return (0.0, Vec::new());
    }
    let dt = GHOST_TRAVEL * size / fastest;
    let list = model
        .pushers
        .iter()
        .enumerate()
        .filter(|(_, p)| p.probe.is_some())
        .filter_map(|(i, p)| {
            let o = p.outcomes.iter().find(|o| o.twist.norm() > 0.0)?;
            let ghost = pose.integrate(o.twist, dt, s.grasp.at, s.object.com);
            Some((i, ghost, o.mode))
        })
        .collect();
    (dt, list)
}

/// Draw the grasp at `pose` (the model's), moved as `motion` says; `path`
/// holds further poses the view must fit (a plan's).
/// What a planning run adds to the grasp view: the poses it planned
/// through (the view is fitted to them) and, for a run that found no plan,
/// every pose its tree reached with its cost, drawn as dots so the region
/// the search could reach is seen.
#[derive(Debug, Clone, Default)]
pub struct Trace {
    /// The plan's poses (or the path to the closest node).
    pub path: Vec<Pose>,
    /// The tree's poses and their costs (DESIGN §4), when no plan was found.
    pub reached: Vec<(Pose, f64)>,
    /// A run's paths and replans (`run_view`), drawn at the centre of mass.
    pub run: Option<super::run_view::RunPaths>,
}

/// A reached pose's colour: light teal for the cheapest, dark purple for
/// the dearest (`t` in `[0, 1]`).
fn cost_color(t: f64) -> Color32 {
    let t = t.clamp(0.0, 1.0) as f32;
    let mix = |a: u8, b: u8| (f32::from(a) + (f32::from(b) - f32::from(a)) * t).round() as u8;
    Color32::from_rgb(mix(90, 70), mix(190, 20), mix(170, 120))
}

/// Draw the grasp at `pose`. Given the `settings` the model was computed
/// from, its handles can be used (`crate::edit`), and what the pointer did
/// to one is returned. While a handle is dragged the view is not fitted
/// again (what is under the pointer stays there); while the finger patch
/// is dragged, the object stays put on the screen and the patch moves.
pub fn show(
    ui: &mut egui::Ui,
    model: &Model,
    pose: &Pose,
    motion: Motion,
    size: Vec2,
    trace: &Trace,
    settings: Option<&Settings>,
) -> Option<Gesture> {
    let push = match motion {
        Motion::Plan(push) => push,
        Motion::Probe => None,
    };
    let (dt, ghosts) = match motion {
        Motion::Probe if model.state != GraspState::Lost => ghosts(model, pose),
        _ => (0.0, Vec::new()),
    };
    let active = push.map(|p| p.0);
    let (rect, response) = ui.allocate_exact_size(size, Sense::hover());
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 4.0, Color32::from_gray(250));
    let s = &model.scenario;
    let drawn = drawn_outline(s.object.polygon.vertices());
    let mut fit: Vec<Pose> = vec![s.task.start, s.task.goal];
    fit.extend_from_slice(&trace.path);
    fit.extend(trace.reached.iter().map(|r| r.0));
    fit.extend(trace.run.iter().flat_map(|r| r.all().copied()));
    fit.extend(ghosts.iter().map(|g| g.1));
    let frozen_id = response.id.with("frozen view");
    let frozen: Option<(View, P)> = ui.data(|d| d.get_temp(frozen_id));
    let view = match frozen.filter(|_| settings.is_some()) {
        Some((v, at)) => v.shifted(rotate(pose.theta, s.grasp.at - at)),
        None => View::fit(rect, s, &drawn, pose, &fit),
    };
    let mut placer = Placer::new("grasp", rect);
    let outline = |q: &Pose| -> Vec<Pos2> { drawn.iter().map(|v| view.object(s, q, *v)).collect() };

    // The goal: a solid line in its own colour, labelled, so it is not
    // taken for a push's dashed ghost.
    let goal = outline(&s.task.goal);
    placer.extent("goal outline", bounds(goal.iter().copied(), 0.0));
    painter.add(Shape::closed_line(goal.clone(), Stroke::new(1.5, GOAL)));
    let goal_anchor = goal
        .iter()
        .copied()
        .min_by(|a, b| (a.y - a.x * 0.01).total_cmp(&(b.y - b.x * 0.01)));

    // The start, faint and dotted, where the object is shown elsewhere and
    // the start's handles are used.
    let at_start =
        (pose.to_display().iter().zip(s.task.start.to_display())).all(|(a, b)| (a - b).abs() < 1e-6);
    if settings.is_some() && !at_start {
        let mut closed = outline(&s.task.start);
        placer.extent("start outline", bounds(closed.iter().copied(), 0.0));
        closed.extend(closed.first().copied());
        painter.extend(Shape::dashed_line(
            &closed,
            Stroke::new(1.0, Color32::from_gray(90)),
            1.5,
            3.0,
        ));
    }

    // Where the search got to, by cost: the centre of mass at each pose.
    let dearest = trace.reached.iter().map(|r| r.1).fold(0.0, f64::max);
    for (q, cost) in &trace.reached {
        let at = view.object(s, q, s.object.com);
        painter.circle_filled(at, 2.5, cost_color(cost / dearest.max(1e-9)));
    }

    let now = outline(pose);
    placer.extent("object", bounds(now.iter().copied(), 0.0));
    painter.add(filled_polygon(&now, Color32::from_rgb(222, 226, 235)));
    painter.add(Shape::closed_line(now, Stroke::new(1.5, Color32::from_gray(60))));
    // A run's paths, at the centre of mass, over the object.
    if let Some(run) = &trace.run {
        super::run_view::draw_paths(
            &painter,
            &response,
            run,
            &|q| view.object(s, q, s.object.com),
            None,
        );
    }

    // The probe push's predicted motion, per slipping pusher in its
    // colour: the outline a moment later, dashed, and the centre of mass's
    // path. Every pusher where it sticks moves the object alike (by the
    // probe twist): one dark ghost for them all, labelled "sticks".
    let mut ghost_labels = Vec::new();
    let mut stuck_drawn = false;
    for (i, q, mode) in &ghosts {
        let sticking = *mode == Mode::Stick;
        if sticking && std::mem::replace(&mut stuck_drawn, true) {
            continue;
        }
        let c = if sticking {
            STICK_GHOST
        } else {
            color32(color_of(s, *i))
        };
        let mut closed = outline(q);
        placer.extent(format!("ghost {i}"), bounds(closed.iter().copied(), 0.0));
        closed.extend(closed.first().copied());
        painter.extend(Shape::dashed_line(&closed, Stroke::new(1.5, c), 6.0, 3.0));
        let (from, to) = (
            view.object(s, pose, s.object.com),
            view.object(s, q, s.object.com),
        );
        if from.distance(to) > 4.0 {
            painter.arrow(from, to - from, Stroke::new(1.5, c));
        }
        if let Mode::Pivot { end, .. } = mode
            && let Some(e) = s.pushers.get(*i).and_then(|p| ends(p).get(*end).copied())
        {
            let at = view.object(s, pose, e);
            painter.circle_stroke(at, 7.0, Stroke::new(2.0, c));
            placer.mark(
                format!("pivot {i}"),
                Rect::from_center_size(at, Vec2::splat(16.0)),
            );
        }
        let far = closed
            .iter()
            .copied()
            .max_by(|a, b| a.distance(from).total_cmp(&b.distance(from)))
            .unwrap_or(to);
        let label = if sticking {
            let names: Vec<&str> = ghosts
                .iter()
                .filter(|g| g.2 == Mode::Stick)
                .map(|g| model.pushers[g.0].name.as_str())
                .collect();
            format!("{} sticks", names.join(", "))
        } else {
            format!("{} slips", model.pushers[*i].name)
        };
        ghost_labels.push((far, label, c));
    }

    // The finger patch, fixed in the gripper frame. On a table nothing
    // grips the object: the table supports it under its centre of mass.
    let table = model.support == SupportKind::Table;
    let patch_ok = model.on_object;
    if !table {
        let patch_color = if patch_ok {
            Color32::from_rgba_unmultiplied(40, 40, 40, 170)
        } else {
            Color32::from_rgba_unmultiplied(200, 20, 20, 190)
        };
        let r = (s.grasp.patch_radius as f32 * view.scale).max(2.0);
        let patch = view.screen(P::zeros());
        painter.circle_filled(patch, r, patch_color);
        placer.mark(
            "finger patch",
            Rect::from_center_size(patch, Vec2::splat(2.0 * r + 2.0)),
        );
    }

    // Gravity at the COM, in object axes turned with the object.
    let com = view.object(s, pose, s.object.com);
    painter.circle_filled(com, 3.0, Color32::BLACK);
    placer.mark("centre of mass", Rect::from_center_size(com, Vec2::splat(8.0)));
    let mut weight_tip = None;
    if s.gravity.in_plane() > 0.0 {
        let g = rotate(pose.theta, s.gravity.direction);
        let len = view.arrow as f32 * view.scale;
        let tip = com + Vec2::new(g.x as f32, -(g.y as f32)) * len;
        // A light halo under the dark arrow: it stays visible where it
        // crosses the finger patch's dark disc or a pusher's cone.
        painter.arrow(com, tip - com, Stroke::new(4.5, Color32::from_white_alpha(220)));
        painter.arrow(com, tip - com, Stroke::new(2.0, Color32::from_gray(20)));
        placer.mark("weight arrow", bounds([com, tip], 5.0));
        weight_tip = Some(tip);
    }

    let mut names = Vec::new();
    let mut pushes = Vec::new();
    for (i, p) in s.pushers.iter().enumerate() {
        let c = color32(pusher_color(&p.name));
        let lit = active.is_none_or(|a| a == i);
        let width = if active == Some(i) { 6.0 } else { 4.0 };
        let ends = ends(p);
        let color = if lit { c } else { c.gamma_multiply(0.3) };
        let on_screen: Vec<Pos2> = ends.iter().map(|e| view.object(s, pose, *e)).collect();
        match on_screen.as_slice() {
            [a, b] => {
                painter.line_segment([*a, *b], Stroke::new(width, color));
            }
            [a] => {
                painter.circle_filled(*a, width, color);
            }
            _ => {}
        }
        placer.mark(
            format!("pusher {}", p.name),
            bounds(on_screen.iter().copied(), width),
        );
        // Friction cone: the force directions of the core's cone generators,
        // at each contact end, into the object.
        let forces: Vec<P> = p
            .friction_cone
            .generators()
            .iter()
            .map(|g| P::new(g.0.x, g.0.y))
            .collect();
        for end in &ends {
            let apex = view.object(s, pose, *end);
            let tips: Vec<Pos2> = forces
                .iter()
                .take(2)
                .map(|f| view.object(s, pose, *end + f.normalize() * CONE_LENGTH))
                .collect();
            if let [t0, t1] = tips.as_slice() {
                painter.add(Shape::convex_polygon(
                    vec![apex, *t0, *t1],
                    color.gamma_multiply(0.25),
                    Stroke::new(1.0, color),
                ));
                placer.mark(format!("{} friction cone", p.name), bounds([apex, *t0, *t1], 1.0));
            }
        }
        // The label's anchor: the contact's middle, a little outside the object.
        let mid = on_screen.iter().fold(Vec2::ZERO, |a, p| a + p.to_vec2()) / on_screen.len().max(1) as f32;
        let n = rotate(pose.theta, p.normal);
        let out = -Vec2::new(n.x as f32, -(n.y as f32)) * (width + 4.0);
        names.push((mid.to_pos2() + out, p.name.clone(), color));
        if let Some((k, v)) = push
            && k == i
            && let Some(force) = push_force(model, pose, &view, v)
        {
            // The pusher's force on the object, ending at the contact:
            // `w_push(v)` of the core (DESIGN §3.4), its force part.
            let (dir, newtons, len) = force;
            // Shortened where it would leave the view (the view is fitted to
            // the object and its goal, not to forces).
            let inside = rect.shrink(8.0);
            let mut len = len;
            while len > 4.0 && !inside.contains(mid.to_pos2() - dir * len) {
                len *= 0.8;
            }
            let tail = mid.to_pos2() - dir * len;
            painter.arrow(tail, dir * len, Stroke::new(2.5, c));
            placer.mark(format!("{} force", p.name), bounds([tail, mid.to_pos2()], 5.0));
            pushes.push((tail, format!("push {newtons:.2} N"), c));
        }
    }
    for (anchor, text, color) in pushes {
        placer.label(
            &painter,
            anchor,
            4.0,
            &text,
            egui::FontId::proportional(13.0),
            color,
        );
    }
    let font = egui::FontId::proportional(13.0);
    for (anchor, text, color) in ghost_labels {
        placer.label(
            &painter,
            anchor,
            4.0,
            &text,
            egui::FontId::proportional(12.0),
            color,
        );
    }
    for (anchor, name, color) in names {
        placer.label(&painter, anchor, 4.0, &name, font.clone(), color);
    }
    if let Some(anchor) = goal_anchor {
        placer.label(&painter, anchor, 4.0, "goal", font.clone(), GOAL);
    }
    if let Some(tip) = weight_tip {
        let what = if table { "down the slope" } else { "weight" };
        placer.label(
            &painter,
            tip,
            4.0,
            &format!("{what} {:.2} N", model.weight),
            font,
            Color32::from_gray(20),
        );
    }
    let gesture = settings.and_then(|st| grasp_handles::interact(ui, &response, &view, st, s, pose));
    let held = match gesture {
        Some(Gesture::Drag(h, _)) => Some(h),
        _ => None,
    };
    if let Some(st) = settings {
        grasp_handles::draw(&painter, &response, &view, (st, s, pose), held);
    }
    ui.data_mut(|d| match (held, frozen) {
        (Some(_), None) => {
            d.insert_temp(frozen_id, (view, s.grasp.at));
        }
        (None, Some(_)) => d.remove::<(View, P)>(frozen_id),
        _ => {}
    });
    placer.finish(ui.ctx());

    let [x, z, th] = pose.to_display();
    let (status, color) = if table {
        (
            "on a table: nothing grips the object; the table supports it under its centre of mass",
            Color32::from_gray(40),
        )
    } else if patch_ok {
        ("on the object", Color32::from_gray(40))
    } else {
        (
            "OFF the object, the grasp is lost",
            Color32::from_rgb(190, 20, 20),
        )
    };
    let start = if settings.is_some() && !at_start {
        "; dotted: the start"
    } else {
        ""
    };
    // The object's own name first (the file's name may be a nickname: the
    // paper's "square" prism shows its long side here).
    ui.label(format!(
        "{} at q = [{} mm, {} mm, {}°]; blue-grey: the goal{start}.",
        s.object.name,
        fixed(x, 1),
        fixed(z, 1),
        fixed(th, 1)
    ));
    ui.label(RichText::new(format!("Finger patch: {status}.")).color(color));
    if !trace.reached.is_empty() {
        ui.label(format!(
            "Dots: the centre of mass at the {} poses the search reached, light to dark by cost (0 to \
             {dearest:.1}); none is within the goal's tolerance.",
            trace.reached.len()
        ));
    }
    if let Some(what) = (motion == Motion::Probe)
        .then(|| crate::verdict::probe_motion_sentence(model))
        .flatten()
    {
        ui.label(format!(
            "The probe's push by each pusher alone (dashes: {dt:.2} s later; grey where it sticks): {what}."
        ));
    }
    gesture
}

/// The force the pusher applies for the object to move with twist `v` at
/// `pose` (the force part of the core's `w_push(v)`, DESIGN §3.4): its
/// screen direction, its size in N and an arrow length scaled as the
/// weight's (the weight's arrow is `view.arrow` long), kept readable.
fn push_force(model: &Model, pose: &Pose, view: &View, v: Twist) -> Option<(Vec2, f64, f32)> {
    let w = model.grasp.required_wrench(v)?;
    let f = P::new(w.0.x, w.0.y);
    let newtons = f.norm();
    if !(newtons.is_finite() && newtons > 0.0) {
        return None;
    }
    let d = rotate(pose.theta, f / newtons);
    let weight = model.weight.max(1e-9);
    let len = (view.arrow * (newtons / weight).clamp(0.4, 2.0)) as f32 * view.scale;
    Some((Vec2::new(d.x as f32, -(d.y as f32)), newtons, len))
}
