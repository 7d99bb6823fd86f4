//! From scenario TOML to a validated [`Scenario`]: parse, then check every
//! value and convert to SI. Each check names its field so that a refusal
//! reads "file: field: reason".

use super::file::{GravityFile, PusherFile, ScenarioFile};
use super::{GraspSpec, Object, Pusher, Scenario, ScenarioError, Task};
use crate::friction_cone::{FrictionCone, PusherShape};
use crate::geometry::{MAX_VERTICES, Polygon, PolygonError};
use crate::gravity::{Gravity, PlaneCase, SupportKind};
use crate::kinematics::Pose;
use crate::robust::Uncertainty;
use crate::spatial::Vec2;
use crate::units::{GRAM, mm, mm2, range_refusal, show_number};

/// Largest coordinate accepted, mm: a 10 m object is not a grasp problem.
pub const MAX_MM: f64 = 1e4;
/// Largest pose angle accepted, deg: one turn either way.
pub const MAX_DEG: f64 = 360.0;
/// How far (mm) a pusher may sit from the outline and still be "on" it; also
/// the shortest line pusher, since one shorter than this cannot be told from
/// a point by that test.
const ON_BOUNDARY_MM: f64 = 1e-3;
/// Smallest grip accepted, N per finger (`grasp.force`, `--grip`): 1 mN,
/// a tenth of a gram's weight. Below it the limit surface's semi-axes
/// (friction × grip × lever arm) underflow.
pub const MIN_GRIP: f64 = 1e-3;
/// Largest grip accepted, N per finger.
pub const MAX_GRIP: f64 = 1e5;
/// Smallest mass accepted, g (1 mg).
const MIN_MASS_G: f64 = 1e-3;
/// Smallest finger (or table) friction coefficient accepted: ten times below
/// PTFE on PTFE (about 0.04), the most slippery dry pair in use.
const MIN_FRICTION: f64 = 1e-3;
/// Smallest finger patch radius accepted, mm (1 µm).
const MIN_PATCH_MM: f64 = 1e-3;

/// Why `g` is not an accepted grip (N per finger), or `None`: a finite
/// number in `[MIN_GRIP, MAX_GRIP]`. The one check of `grasp.force`,
/// `mcone --grip` and Python's `grip=`; the caller names the field.
pub fn grip_refusal(g: f64) -> Option<String> {
    range_refusal(g, MIN_GRIP, false, MAX_GRIP, "N")
}

/// Smallest limit-surface constant `grasp.c` accepted. `c` is the patch's
/// mean pressure-weighted distance from its centre over `r`: 2/3 for uniform
/// pressure on a disc, 3π/16 ≈ 0.59 for Hertzian contact, π/4 ≈ 0.79 for a
/// rigid flat punch, 1/2 for pressure falling linearly to the rim, 2/(n+3)
/// for `(1 − ρ)ⁿ`; 1 (all of it on the rim) is the largest possible. Real
/// pads give about 0.4–0.7; 0.1 is pressure concentrated as `(1 − ρ)¹⁷`,
/// and a smaller `c` describes a patch that resists no twist at all, whose
/// moment semi-axis underflows for tiny values (DESIGN §5.2).
pub const MIN_C: f64 = 0.1;
/// How far (deg) a pusher normal may lean from its face's inward normal.
const NORMAL_LEAN_DEG: f64 = 1.0;

struct Ctx<'a> {
    file: &'a str,
}

impl Ctx<'_> {
    fn err(&self, field: impl Into<String>, reason: impl Into<String>) -> ScenarioError {
        ScenarioError {
            file: self.file.to_string(),
            field: field.into(),
            reason: reason.into(),
        }
    }

    /// A finite number within `[lo, hi]`; `lo_open` excludes `lo`.
    fn number(
        &self,
        field: &str,
        x: f64,
        lo: f64,
        lo_open: bool,
        hi: f64,
        unit: &str,
    ) -> Result<f64, ScenarioError> {
        match range_refusal(x, lo, lo_open, hi, unit) {
            Some(reason) => Err(self.err(field, reason)),
            None => Ok(x),
        }
    }

    fn point(&self, field: &str, p: [f64; 2]) -> Result<Vec2, ScenarioError> {
        for x in p {
            self.number(field, x, -MAX_MM, false, MAX_MM, "mm")?;
        }
        Ok(mm2(p))
    }

    fn direction(&self, field: &str, d: [f64; 2]) -> Result<Vec2, ScenarioError> {
        if !(d[0].is_finite() && d[1].is_finite()) {
            return Err(self.err(field, format!("must be finite, got [{}, {}]", d[0], d[1])));
        }
        // Scale by the largest component first: the norm of [1e300, 0]
        // overflows and would normalise to zero.
        let m = d[0].abs().max(d[1].abs());
        if m == 0.0 {
            return Err(self.err(field, "must be a non-zero direction"));
        }
        Ok(Vec2::new(d[0] / m, d[1] / m).normalize())
    }

    fn pose(&self, field: &str, p: [f64; 3]) -> Result<Pose, ScenarioError> {
        self.number(field, p[0], -MAX_MM, false, MAX_MM, "mm")?;
        self.number(field, p[1], -MAX_MM, false, MAX_MM, "mm")?;
        self.number(field, p[2], -MAX_DEG, false, MAX_DEG, "deg")?;
        Ok(Pose::from_display(p))
    }
}

/// Whether `p` lies in the convex hull of `vertices` (an outline, so at
/// least three not all on a line), its boundary included within 1e-12 of
/// the hull's size. The hull is Andrew's monotone chain, written here because
/// it is twenty lines and the core has no geometry crate to take it from;
/// O(n log n), once per load.
fn in_convex_hull(vertices: &[Vec2], p: Vec2) -> bool {
    let mut pts: Vec<Vec2> = vertices.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    let mut hull: Vec<Vec2> = Vec::with_capacity(pts.len() + 1);
    hull_chain(pts.iter().copied(), &mut hull);
    hull_chain(pts.iter().rev().copied(), &mut hull);
    let (lo, hi) = (pts[0], pts[pts.len() - 1]);
    let size = (hi - lo).norm().max(f64::MIN_POSITIVE);
    let tol = 1e-12 * size;
    // Counter-clockwise: p is inside when it is left of (or within `tol` of)
    // every edge.
    (0..hull.len()).all(|i| {
        let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
        turn(a, b, p) >= -tol * (b - a).norm()
    })
}

/// `(a − o) × (b − o)`: positive when `o → a → b` turns left.
fn turn(o: Vec2, a: Vec2, b: Vec2) -> f64 {
    (a - o).perp(&(b - o))
}

/// One chain of the monotone-chain hull (lower, then upper): push `points`
/// onto `hull`, dropping every point that does not turn left, then drop
/// the chain's last point, which starts the next chain.
fn hull_chain(points: impl Iterator<Item = Vec2>, hull: &mut Vec<Vec2>) {
    let start = hull.len();
    for q in points {
        while hull.len() >= start + 2 && turn(hull[hull.len() - 2], hull[hull.len() - 1], q) <= 0.0 {
            hull.pop();
        }
        hull.push(q);
    }
    hull.pop();
}

/// `x` rounded to three decimals, with no negative zero (so a message never
/// shows "-0.000").
fn round3(x: f64) -> f64 {
    (x * 1e3).round() / 1e3 + 0.0
}

/// Where in `text` byte offset `at` falls, as "line L, column C".
fn line_col(text: &str, at: usize) -> String {
    let before = text.get(..at.min(text.len())).unwrap_or("");
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    format!("line {line}, column {col}")
}

fn parse(text: &str, ctx: &Ctx) -> Result<ScenarioFile, ScenarioError> {
    let de = toml::Deserializer::parse(text).map_err(|e| {
        let at = e
            .span()
            .map_or_else(|| "TOML".to_string(), |s| line_col(text, s.start));
        ctx.err(at, format!("not valid TOML: {}", e.message().trim()))
    })?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let inner = e.inner();
        let (field, missing) = field_of(e.path().to_string(), inner.message());
        // A missing key has no place of its own: the span is its parent
        // table's (line 1, column 1 for a top-level key), which helps nobody.
        let at = match (missing, inner.span()) {
            (false, Some(s)) => format!(" (at {})", line_col(text, s.start)),
            _ => String::new(),
        };
        ctx.err(field, format!("{}{at}", inner.message().trim()))
    })
}

/// The field a deserializing error at serde path `path` with `message` is
/// about, and whether it is a missing key. At the top level serde has no
/// path: the key an unknown-key message quotes, or "(top level)"; a missing
/// key is reported at its parent, so it is named itself.
fn field_of(path: String, message: &str) -> (String, bool) {
    let at_top = path == "." || path.is_empty();
    let mut field = if !at_top {
        path
    } else if let Some(key) = message
        .strip_prefix("unknown field `")
        .and_then(|m| m.split('`').next())
    {
        key.to_string()
    } else {
        "(top level)".to_string()
    };
    let missing = message
        .strip_prefix("missing field `")
        .and_then(|m| m.split('`').next());
    if let Some(key) = missing {
        field = if at_top {
            key.to_string()
        } else {
            format!("{field}.{key}")
        };
    }
    (field, missing.is_some())
}

/// The file as JSON text (the same document: Python's `Scenario.from_dict`),
/// with the fields named as a TOML file's would be.
pub(super) fn from_json(text: &str, source: &str) -> Result<Scenario, ScenarioError> {
    let ctx = Ctx { file: source };
    let mut de = serde_json::Deserializer::from_str(text);
    let f: ScenarioFile = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let message = e.inner().to_string();
        // serde_json appends " at line L column C" of the JSON text, which
        // the caller never wrote: drop it.
        let message = message.split(" at line ").next().unwrap_or_default().to_string();
        let (field, _) = field_of(e.path().to_string(), &message);
        ctx.err(field, message)
    })?;
    from_file(&f, source)
}

pub(super) fn from_toml(text: &str, source: &str) -> Result<Scenario, ScenarioError> {
    let f = parse(text, &Ctx { file: source })?;
    from_file(&f, source)
}

pub(super) fn from_file(f: &ScenarioFile, source: &str) -> Result<Scenario, ScenarioError> {
    let ctx = Ctx { file: source };

    // [object]
    let o = &f.object;
    if o.name.trim().is_empty() {
        return Err(ctx.err("object.name", "must not be empty"));
    }
    // Refused before converting anything: a file of millions of vertices is
    // turned away at once, with the polygon's own wording.
    let count = o.polygon.len();
    if count > MAX_VERTICES {
        let e = PolygonError::TooManyVertices { count };
        return Err(ctx.err("object.polygon", format!("the outline {e}")));
    }
    let mut vertices = Vec::with_capacity(count);
    for (i, p) in o.polygon.iter().enumerate() {
        vertices.push(ctx.point(&format!("object.polygon[{i}]"), *p)?);
    }
    let polygon =
        Polygon::new(vertices).map_err(|e| ctx.err("object.polygon", format!("the outline {e}")))?;
    let mass = ctx.number("object.mass", o.mass, MIN_MASS_G, false, 1e6, "g")? * GRAM;
    // The given centre of mass or, by default, the outline's centroid, both
    // checked alike: within the outline's convex hull, where every body's
    // centre of mass lies (a U's or an L's falls in its notch, off the
    // outline itself; DESIGN §5.1). The centroid always passes.
    let com = match o.com {
        Some(c) => ctx.point("object.com", c)?,
        None => polygon.centroid(),
    };
    if !in_convex_hull(polygon.vertices(), com) {
        return Err(ctx.err(
            "object.com",
            format!(
                "[{}, {}] mm lies outside the outline's convex hull, where no part's centre of mass can be",
                show_number(round3(com.x * 1e3)),
                show_number(round3(com.y * 1e3))
            ),
        ));
    }

    // [gravity]
    let gravity = gravity(f.gravity.as_ref(), &ctx)?;

    // [grasp]
    let gf = &f.grasp;
    let at = ctx.point("grasp.at", gf.at)?;
    let friction = ctx.number("grasp.friction", gf.friction, MIN_FRICTION, false, 10.0, "")?;
    let patch_radius = mm(ctx.number(
        "grasp.patch_radius",
        gf.patch_radius,
        MIN_PATCH_MM,
        false,
        MAX_MM,
        "mm",
    )?);
    let c = ctx.number("grasp.c", gf.c.unwrap_or(0.6), MIN_C, false, 1.0, "")?;
    let (force, fingers) = match gravity.support() {
        SupportKind::Fingers => {
            let force = gf
                .force
                .ok_or_else(|| ctx.err("grasp.force", "missing: the normal force of each finger, in N"))?;
            let force = grip_refusal(force).map_or(Ok(force), |r| Err(ctx.err("grasp.force", r)))?;
            let fingers = gf.fingers.unwrap_or(2);
            if !(1..=16).contains(&fingers) {
                return Err(ctx.err("grasp.fingers", format!("{fingers} is out of range [1, 16]")));
            }
            (force, fingers)
        }
        SupportKind::Table => {
            if gf.force.is_some() {
                return Err(ctx.err(
                    "grasp.force",
                    "must be absent on a table: the table presses with the object's weight",
                ));
            }
            if gf.fingers.is_some_and(|n| n != 1) {
                return Err(ctx.err(
                    "grasp.fingers",
                    "a table is one support contact; leave it out or set 1",
                ));
            }
            let pressed = gravity.table_normal_force(mass);
            if pressed < MIN_GRIP {
                return Err(ctx.err(
                    "gravity.g",
                    format!(
                        "the table presses with only {} N (the weight's component normal to it); at least {MIN_GRIP} N is needed",
                        show_number(pressed)
                    ),
                ));
            }
            (pressed, 1)
        }
    };
    let grasp = GraspSpec {
        at,
        force,
        friction,
        patch_radius,
        c,
        fingers,
    };

    // [[pusher]]
    if f.pusher.is_empty() {
        return Err(ctx.err("pusher", "at least one [[pusher]] is needed"));
    }
    let mut pushers: Vec<Pusher> = Vec::with_capacity(f.pusher.len());
    for (i, p) in f.pusher.iter().enumerate() {
        let pusher = pusher(i, p, &polygon, com, &ctx)?;
        if pushers.iter().any(|q| q.name == pusher.name) {
            return Err(ctx.err(
                format!("pusher[{i}].name"),
                format!("\"{}\" is used twice; names must be unique", pusher.name),
            ));
        }
        pushers.push(pusher);
    }

    // [task]
    let t = &f.task;
    let start = ctx.pose("task.start", t.start.unwrap_or([0.0; 3]))?;
    let goal = ctx.pose("task.goal", t.goal)?;
    let tol = t.tolerance.unwrap_or([1.0, 1.0, 2.0]);
    for (k, x) in tol.iter().enumerate() {
        let unit = if k == 2 { "deg" } else { "mm" };
        ctx.number(&format!("task.tolerance[{k}]"), *x, 0.0, true, MAX_MM, unit)?;
    }
    let tolerance = Pose::from_display(tol);

    // [uncertainty]
    let uncertainty = match &f.uncertainty {
        Some(u) => Some(
            Uncertainty::from_file(u, gravity.support())
                .map_err(|e| ctx.err(format!("uncertainty.{}", e.key), e.reason))?,
        ),
        None => None,
    };

    let scenario = Scenario {
        source: source.to_string(),
        file: f.clone(),
        object: Object {
            name: o.name.clone(),
            polygon,
            mass,
            com,
        },
        grasp,
        gravity,
        pushers,
        task: Task {
            start,
            goal,
            tolerance,
        },
        uncertainty,
    };
    let off = |field: &str, what: &str, q: &Pose| {
        let p = q.finger_on_object(at);
        ctx.err(
            field,
            format!(
                "the finger patch (radius {} mm, centred at [{:.2}, {:.2}] mm on the object) is not wholly on the object {what}",
                gf.patch_radius,
                p.x * 1e3,
                p.y * 1e3
            ),
        )
    };
    let (lo, hi) = scenario.object.polygon.bounds();
    let room = 0.5 * (hi.x - lo.x).min(hi.y - lo.y);
    if scenario.gravity.support() == SupportKind::Fingers && patch_radius > room {
        return Err(ctx.err(
            "grasp.patch_radius",
            format!(
                "a {} mm patch cannot fit anywhere on the object (at most {:.2} mm: half its narrowest extent)",
                gf.patch_radius,
                room * 1e3
            ),
        ));
    }
    if !scenario.grasp_maintained(&Pose::default()) {
        return Err(off("grasp.at", "at q = 0", &Pose::default()));
    }
    if !scenario.grasp_maintained(&start) {
        return Err(off("task.start", "at the start", &start));
    }
    if !scenario.grasp_maintained(&goal) {
        return Err(off("task.goal", "at the goal", &goal));
    }
    Ok(scenario)
}

fn gravity(g: Option<&GravityFile>, ctx: &Ctx) -> Result<Gravity, ScenarioError> {
    let default = GravityFile {
        g: None,
        direction: None,
        plane: None,
        angle: None,
    };
    let g = g.unwrap_or(&default);
    let mag = ctx.number("gravity.g", g.g.unwrap_or(9.81), 0.0, false, 100.0, "m/s²")?;
    let direction = ctx.direction("gravity.direction", g.direction.unwrap_or([0.0, -1.0]))?;
    let plane_name = g.plane.as_deref().unwrap_or("vertical");
    let angle = |name: &str| -> Result<f64, ScenarioError> {
        let a = g.angle.ok_or_else(|| {
            ctx.err(
                "gravity.angle",
                format!("missing: a {name} plane needs its angle in degrees"),
            )
        })?;
        Ok(ctx
            .number("gravity.angle", a, 0.0, false, 90.0, "deg")?
            .to_radians())
    };
    let plane = match plane_name {
        "vertical" => PlaneCase::Vertical,
        "horizontal" => PlaneCase::Horizontal,
        "tilted" => PlaneCase::Tilted(angle("tilted")?),
        "inclined" => PlaneCase::Inclined(angle("inclined")?),
        other => {
            return Err(ctx.err(
                "gravity.plane",
                format!("unknown plane \"{other}\"; expected vertical, tilted, inclined or horizontal"),
            ));
        }
    };
    if g.angle.is_some() && matches!(plane, PlaneCase::Vertical | PlaneCase::Horizontal) {
        return Err(ctx.err(
            "gravity.angle",
            format!("only a tilted or inclined plane has an angle, not a {plane_name} one"),
        ));
    }
    Ok(Gravity {
        g: mag,
        direction,
        plane,
    })
}

fn pusher(
    i: usize,
    p: &PusherFile,
    polygon: &Polygon,
    com: Vec2,
    ctx: &Ctx,
) -> Result<Pusher, ScenarioError> {
    let field = |k: &str| format!("pusher[{i}].{k}");
    if p.name.trim().is_empty() {
        return Err(ctx.err(field("name"), "must not be empty"));
    }
    let tol = mm(ON_BOUNDARY_MM);
    let (shape, face) = match (p.a, p.b, p.at) {
        (Some(a), Some(b), None) => {
            let (a, b) = (ctx.point(&field("a"), a)?, ctx.point(&field("b"), b)?);
            let length = (a - b).norm();
            if length <= tol {
                // Not "must differ": on a finely tessellated outline (a
                // 100 000-gon of 10 mm radius has 0.6 µm faces) a pusher
                // laid on one face has distinct end points that are closer
                // than the tolerance; say so, with the numbers.
                let reason = if length == 0.0 {
                    "a line pusher's end points must differ (use `at` for a point pusher)".to_owned()
                } else {
                    format!(
                        "a line pusher must be longer than {ON_BOUNDARY_MM} mm, the tolerance of \
                         \"on the outline\" (a and b are {:.2e} mm apart); use `at` for a point pusher",
                        length * 1e3
                    )
                };
                return Err(ctx.err(field("b"), reason));
            }
            let face = polygon.edge_containing_segment(a, b, tol).ok_or_else(|| {
                ctx.err(
                    field("a"),
                    "the segment a–b does not lie on one edge of the object's outline",
                )
            })?;
            (PusherShape::Line(a, b), face)
        }
        (None, None, Some(at)) => {
            let at = ctx.point(&field("at"), at)?;
            let face = polygon
                .edge_containing_segment(at, at, tol)
                .ok_or_else(|| ctx.err(field("at"), "the point is not on the object's outline"))?;
            (PusherShape::Point(at), face)
        }
        (None, None, None) => {
            return Err(ctx.err(
                field("a"),
                "give the end points `a` and `b` (line pusher) or `at` (point pusher)",
            ));
        }
        _ => {
            return Err(ctx.err(
                field("at"),
                "give either `a` and `b` (line pusher) or `at` (point pusher), not a mix",
            ));
        }
    };
    let normal = ctx.direction(&field("normal"), p.normal)?;
    let inward = polygon.inward_normal(face);
    if normal.dot(&inward) < NORMAL_LEAN_DEG.to_radians().cos() {
        // The angle from the sine and cosine together: accurate near 0° and 180°.
        let lean = normal.perp(&inward).abs().atan2(normal.dot(&inward)).to_degrees();
        // Two decimals, more when they would round down to the limit itself.
        let shown = if (lean * 100.0).round() / 100.0 > NORMAL_LEAN_DEG {
            format!("{lean:.2}")
        } else {
            format!("{lean:.4}")
        };
        return Err(ctx.err(
            field("normal"),
            format!(
                "must push into the object along its face's inward normal [{:.3}, {:.3}], within {NORMAL_LEAN_DEG}°: it leans {shown}°",
                round3(inward.x),
                round3(inward.y)
            ),
        ));
    }
    let friction = ctx.number(&field("friction"), p.friction, 0.0, false, 10.0, "")?;
    let friction_cone = FrictionCone::new(shape, normal, friction, com)
        .map_err(|e| ctx.err(field("normal"), format!("no friction cone: {e}")))?;
    Ok(Pusher {
        name: p.name.clone(),
        shape,
        normal,
        friction,
        friction_cone,
    })
}

#[cfg(test)]
mod tests {
    use super::in_convex_hull;
    use crate::spatial::Vec2;

    fn pts(p: &[[f64; 2]]) -> Vec<Vec2> {
        p.iter().map(|q| Vec2::new(q[0], q[1])).collect()
    }

    #[test]
    fn the_hull_holds_a_notch_and_its_edges_but_nothing_beyond() {
        // The L of tests/fixtures/l-bracket-point-top.toml: its centroid
        // (21.7, 16.7) lies in the notch, off the outline, inside the hull.
        let l = pts(&[
            [0.0, 0.0],
            [60.0, 0.0],
            [60.0, 15.0],
            [15.0, 15.0],
            [15.0, 50.0],
            [0.0, 50.0],
        ]);
        assert!(in_convex_hull(&l, Vec2::new(21.71, 16.71)));
        assert!(in_convex_hull(&l, Vec2::new(30.0, 0.0)), "on an edge");
        assert!(in_convex_hull(&l, Vec2::new(60.0, 15.0)), "a vertex");
        assert!(
            in_convex_hull(&l, Vec2::new(37.5, 32.5)),
            "on the hull's diagonal"
        );
        assert!(!in_convex_hull(&l, Vec2::new(37.6, 32.6)), "just past it");
        assert!(!in_convex_hull(&l, Vec2::new(-1e-6, 10.0)));
        // Collinear points on the hull and a reflex vertex change nothing.
        let u = pts(&[
            [-40.0, -25.0],
            [0.0, -25.0],
            [40.0, -25.0],
            [40.0, 25.0],
            [26.0, 25.0],
            [26.0, -11.0],
            [-26.0, -11.0],
            [-26.0, 25.0],
            [-40.0, 25.0],
        ]);
        assert!(in_convex_hull(&u, Vec2::new(0.0, -6.2)));
        assert!(in_convex_hull(&u, Vec2::new(0.0, 25.0)));
        assert!(!in_convex_hull(&u, Vec2::new(0.0, 25.001)));
    }
}
