//! DXF drawings read into pieces (DESIGN §6.10), with the `dxf` crate (ASCII
//! and binary DXF): the model space's `LINE`, `ARC`, `CIRCLE`, `ELLIPSE`,
//! `LWPOLYLINE` and 2D `POLYLINE` (their bulges as arcs) and `SPLINE`,
//! in the drawing's `$INSUNITS` (mm when it has none). Only the drawing
//! plane counts: an entity whose extrusion is −Z (a mirrored arc) is
//! mirrored back; one tilted out of the plane is refused. Block inserts are
//! not expanded (an error with none outline left says so); paper space,
//! text, dimensions and hatches are skipped.
//!
//! Arcs are `kurbo`'s, approximated to a tenth of the tolerance and
//! flattened to the rest, as in SVG. A spline is sampled by de Boor's
//! algorithm (rational ones too), each knot span split until the curve at a
//! quarter, half and three quarters of a piece lies within the tolerance of
//! its chord; a spline given by fit points only is taken as the polyline
//! through them.

use super::{Budget, ImportError, Imported, Piece, one_outline, tolerance_refusal};
use dxf::entities::{EntityType, LwPolyline, Polyline, Spline};
use dxf::enums::Units;
use kurbo::{Arc, BezPath, PathEl, Point, SvgArc, Vec2};

/// The one closed outline of the DXF drawing `bytes` (DESIGN §6.10),
/// flattened to within `tolerance_mm`; `file` names it in errors.
pub fn outline_from_dxf(bytes: &[u8], file: &str, tolerance_mm: f64) -> Result<Imported, ImportError> {
    if let Some(r) = tolerance_refusal(tolerance_mm) {
        return Err(ImportError::new(file, "tolerance", r));
    }
    let drawing = dxf::Drawing::load(&mut std::io::Cursor::new(bytes))
        .map_err(|e| ImportError::new(file, "", format!("not a DXF file: {e}")))?;
    let (scale, units) = unit_mm(drawing.header.default_drawing_units);
    let mut r = Reader {
        file,
        tol: tolerance_mm,
        scale,
        budget: Budget::new(),
        pieces: Vec::new(),
    };
    let mut inserts = 0;
    for (k, e) in drawing.entities().enumerate() {
        if e.common.is_in_paper_space {
            continue;
        }
        // Its place in the ENTITIES section: a file need not carry handles
        // (R12), and the crate makes up the missing ones.
        let here = format!("{} no. {}", kind(&e.specific), k + 1);
        match &e.specific {
            EntityType::Insert(_) => inserts += 1,
            specific => r.entity(specific, &here)?,
        }
    }
    one_outline(file, r.pieces, tolerance_mm, units).map_err(|mut e| {
        if inserts > 0 && e.reason.starts_with("no closed outline") {
            e.reason.push_str(&format!(
                "; {inserts} block insert(s) (INSERT) are not expanded: explode them in the CAD program"
            ));
        }
        e
    })
}

/// A drawing unit in mm, and the words for the file's comment.
fn unit_mm(u: Units) -> (f64, String) {
    let (mm, name) = match u {
        Units::Unitless => {
            return (
                1.0,
                "1 drawing unit = 1 mm (the drawing sets no $INSUNITS)".into(),
            );
        }
        Units::Inches => (25.4, "in"),
        Units::Feet => (304.8, "ft"),
        Units::Millimeters => (1.0, "mm"),
        Units::Centimeters => (10.0, "cm"),
        Units::Meters => (1000.0, "m"),
        Units::Microinches => (25.4e-6, "microinch"),
        Units::Mils => (25.4e-3, "mil"),
        Units::Microns => (1e-3, "µm"),
        Units::Decimeters => (100.0, "dm"),
        Units::Nanometers => (1e-6, "nm"),
        Units::Yards => (914.4, "yd"),
        Units::USSurveyInch => (25.4 * 1.000_002, "US survey inch"),
        Units::USSurveyFeet => (304.8 * 1.000_002, "US survey foot"),
        // A part is not drawn in km, light years or parsecs; taken as mm.
        _ => {
            return (
                1.0,
                format!("1 drawing unit = 1 mm (the drawing's $INSUNITS, {u:?}, is no part's unit)"),
            );
        }
    };
    (
        mm,
        format!(
            "1 drawing unit = {} mm ($INSUNITS {name})",
            crate::units::show_number(mm)
        ),
    )
}

/// The DXF name of an entity, for messages.
fn kind(e: &EntityType) -> &'static str {
    match e {
        EntityType::Line(_) => "LINE",
        EntityType::Arc(_) => "ARC",
        EntityType::Circle(_) => "CIRCLE",
        EntityType::Ellipse(_) => "ELLIPSE",
        EntityType::LwPolyline(_) => "LWPOLYLINE",
        EntityType::Polyline(_) => "POLYLINE",
        EntityType::Spline(_) => "SPLINE",
        EntityType::Insert(_) => "INSERT",
        _ => "entity",
    }
}

struct Reader<'a> {
    file: &'a str,
    tol: f64,
    /// Drawing units to mm.
    scale: f64,
    budget: Budget,
    pieces: Vec<Piece>,
}

impl Reader<'_> {
    /// Its plane: `1` for +Z, `-1` for −Z (the object coordinate system's x
    /// mirrored), or a refusal for a tilted one.
    fn plane(&self, normal: &dxf::Vector, here: &str) -> Result<f64, ImportError> {
        let n = (normal.x * normal.x + normal.y * normal.y + normal.z * normal.z).sqrt();
        if n > 0.0 && normal.x.abs() <= 1e-9 * n && normal.y.abs() <= 1e-9 * n {
            return Ok(normal.z.signum());
        }
        Err(ImportError::new(
            self.file,
            here,
            "lies out of the drawing's XY plane (its extrusion is not ±Z); draw the outline in the XY plane",
        ))
    }

    fn mm(&self, x: f64, y: f64) -> Point {
        Point::new(x * self.scale, y * self.scale)
    }

    fn entity(&mut self, e: &EntityType, here: &str) -> Result<(), ImportError> {
        // Arcs to a tenth of the tolerance; flattening takes the rest.
        let fine = 0.1 * self.tol;
        let mut path = BezPath::new();
        match e {
            EntityType::Line(l) => {
                path.move_to(self.mm(l.p1.x, l.p1.y));
                path.line_to(self.mm(l.p2.x, l.p2.y));
            }
            EntityType::Arc(a) => {
                let m = self.plane(&a.normal, here)?;
                let sweep = (a.end_angle - a.start_angle).rem_euclid(360.0);
                let sweep = if sweep < 1e-9 { 360.0 } else { sweep };
                let (c, r) = (self.mm(m * a.center.x, a.center.y), a.radius * self.scale);
                // Mirrored (extrusion −Z): angles are measured from −X, clockwise.
                let start = if m < 0.0 {
                    180.0 - a.start_angle
                } else {
                    a.start_angle
                };
                let arc = Arc::new(c, (r, r), start.to_radians(), m * sweep.to_radians(), 0.0);
                if r > 0.0 {
                    path.move_to(c + Vec2::from_angle(arc.start_angle) * r);
                    path.extend(arc.append_iter(fine));
                }
            }
            EntityType::Circle(ci) => {
                let m = self.plane(&ci.normal, here)?;
                let (c, r) = (self.mm(m * ci.center.x, ci.center.y), ci.radius * self.scale);
                if r > 0.0 {
                    let arc = Arc::new(c, (r, r), 0.0, std::f64::consts::TAU, 0.0);
                    path.move_to(c + Vec2::new(r, 0.0));
                    path.extend(arc.append_iter(fine));
                    path.close_path();
                }
            }
            EntityType::Ellipse(el) => {
                let m = self.plane(&el.normal, here)?;
                // An ellipse is in world coordinates; a −Z one runs clockwise.
                let c = self.mm(el.center.x, el.center.y);
                let major = Vec2::new(el.major_axis.x, el.major_axis.y) * self.scale;
                let radii = (major.length(), major.length() * el.minor_axis_ratio);
                let sweep = (el.end_parameter - el.start_parameter).rem_euclid(std::f64::consts::TAU);
                // Files write the parameters to a dozen digits: 2π may read back a hair off.
                let full = sweep < 1e-9 || (sweep - std::f64::consts::TAU).abs() < 1e-9;
                let sweep = if full { std::f64::consts::TAU } else { sweep };
                let arc = Arc::new(c, radii, m * el.start_parameter, m * sweep, major.atan2());
                if radii.0 > 0.0 && radii.1 > 0.0 {
                    let (s, c) = arc.start_angle.sin_cos();
                    let (rs, rc) = arc.x_rotation.sin_cos();
                    let (x, y) = (radii.0 * c, radii.1 * s);
                    path.move_to(c_point(arc.center, rc * x - rs * y, rs * x + rc * y));
                    path.extend(arc.append_iter(fine));
                    if full {
                        path.close_path();
                    }
                }
            }
            EntityType::LwPolyline(p) => self.lw_polyline(p, &mut path, here)?,
            EntityType::Polyline(p) => self.polyline(p, &mut path, here)?,
            EntityType::Spline(s) => return self.spline(s, here),
            _ => return Ok(()),
        }
        self.flatten(&path, here)
    }

    /// Vertices with bulges into `path`: each bulge `b = tan(θ/4)` an arc of
    /// included angle θ, counter-clockwise when positive; mirrored by `m`.
    fn bulged(&self, vertices: &[(f64, f64, f64)], closed: bool, m: f64, path: &mut BezPath) {
        let n = vertices.len();
        let fine = 0.1 * self.tol;
        for k in 0..n {
            let (x, y, _) = vertices[k];
            let p = self.mm(m * x, y);
            if k == 0 {
                path.move_to(p);
                continue;
            }
            let (_, _, b) = vertices[k - 1];
            bulge_to(path, p, m * b, fine);
        }
        if closed && n > 1 {
            let (x, y, _) = vertices[0];
            let (_, _, b) = vertices[n - 1];
            bulge_to(path, self.mm(m * x, y), m * b, fine);
            path.close_path();
        }
    }

    fn lw_polyline(&self, p: &LwPolyline, path: &mut BezPath, here: &str) -> Result<(), ImportError> {
        let m = self.plane(&p.extrusion_direction, here)?;
        let v: Vec<(f64, f64, f64)> = p.vertices.iter().map(|v| (v.x, v.y, v.bulge)).collect();
        self.bulged(&v, p.is_closed(), m, path);
        Ok(())
    }

    fn polyline(&self, p: &Polyline, path: &mut BezPath, here: &str) -> Result<(), ImportError> {
        if p.is_3d_polygon_mesh() || p.is_polyface_mesh() {
            return Ok(());
        }
        let m = if p.is_3d_polyline() {
            1.0
        } else {
            self.plane(&p.normal, here)?
        };
        let v: Vec<(f64, f64, f64)> = p
            .vertices()
            // The frame of a spline-fit polyline is not its curve.
            .filter(|v| !v.is_spline_frame_control_point())
            .map(|v| (v.location.x, v.location.y, v.bulge))
            .collect();
        self.bulged(&v, p.is_closed(), m, path);
        Ok(())
    }

    /// A spline (DESIGN §6.10): de Boor's algorithm over its knots,
    /// each span split until it lies within the tolerance of its chords.
    fn spline(&mut self, s: &Spline, here: &str) -> Result<(), ImportError> {
        let p = usize::try_from(s.degree_of_curve).unwrap_or(0);
        let ctrl: Vec<[f64; 2]> = s
            .control_points
            .iter()
            .map(|c| [c.x * self.scale, c.y * self.scale])
            .collect();
        let bad = |why: &str| ImportError::new(self.file, here, why.to_string());
        if ctrl.is_empty() {
            // Fit points only: the polyline through them.
            let pts: Vec<[f64; 2]> = s
                .fit_points
                .iter()
                .map(|c| [c.x * self.scale, c.y * self.scale])
                .collect();
            return self.push(pts, s.is_closed(), here);
        }
        let knots = &s.knot_values;
        if p == 0
            || knots.len() != ctrl.len() + p + 1
            || knots.iter().any(|k| !k.is_finite())
            || knots.windows(2).any(|w| w[0] > w[1])
        {
            return Err(bad(
                "a spline whose degree, knots and control points do not fit together",
            ));
        }
        let weights: Vec<f64> = if s.weight_values.len() == ctrl.len() {
            s.weight_values.clone()
        } else {
            vec![1.0; ctrl.len()]
        };
        if weights.iter().any(|w| !w.is_finite() || *w <= 0.0) {
            return Err(bad("a spline with a weight that is not a positive number"));
        }
        let curve = Nurbs {
            p,
            knots,
            ctrl: &ctrl,
            weights: &weights,
        };
        let (t0, t1) = (knots[p], knots[knots.len() - p - 1]);
        let mut pts = vec![curve.at(t0)];
        // Each knot span on its own: a span is one polynomial piece.
        let mut spans: Vec<f64> = knots[p..=knots.len() - p - 1].to_vec();
        spans.dedup();
        for w in spans.windows(2) {
            let (a, b) = (w[0].max(t0), w[1].min(t1));
            if b > a {
                let before = pts.len();
                curve.flatten(a, b, self.tol, 0, &mut pts);
                self.budget.take(pts.len() - before, self.file, here, self.tol)?;
            }
        }
        self.push(pts, s.is_closed(), here)
    }

    /// A finished polyline as a piece.
    fn push(&mut self, points: Vec<[f64; 2]>, closed: bool, here: &str) -> Result<(), ImportError> {
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return Err(ImportError::new(self.file, here, "a coordinate is not finite"));
        }
        if points.len() >= 2 {
            self.pieces.push(Piece {
                points,
                closed,
                place: here.to_string(),
            });
        }
        Ok(())
    }

    /// `path` (mm) flattened into pieces.
    fn flatten(&mut self, path: &BezPath, here: &str) -> Result<(), ImportError> {
        let mut pieces: Vec<(Vec<[f64; 2]>, bool)> = Vec::new();
        kurbo::flatten(path.iter(), 0.9 * self.tol, |el| match el {
            PathEl::MoveTo(p) => pieces.push((vec![[p.x, p.y]], false)),
            PathEl::LineTo(p) => {
                if let Some(last) = pieces.last_mut() {
                    last.0.push([p.x, p.y]);
                }
            }
            PathEl::ClosePath => {
                if let Some(last) = pieces.last_mut() {
                    last.1 = true;
                }
            }
            PathEl::QuadTo(..) | PathEl::CurveTo(..) => {}
        });
        let n = pieces.iter().map(|p| p.0.len()).sum();
        self.budget.take(n, self.file, here, self.tol)?;
        for (points, closed) in pieces {
            self.push(points, closed, here)?;
        }
        Ok(())
    }
}

fn c_point(c: Point, dx: f64, dy: f64) -> Point {
    Point::new(c.x + dx, c.y + dy)
}

/// An arc (or line, for a bulge of 0) from the path's current point to `to`.
fn bulge_to(path: &mut BezPath, to: Point, b: f64, fine: f64) {
    let Some(from) = path.elements().last().and_then(|e| e.end_point()) else {
        return;
    };
    if b == 0.0 || !b.is_finite() {
        path.line_to(to);
        return;
    }
    // θ = 4 atan|b|; the chord c subtends it at radius c / (2 sin(θ/2)).
    let theta = 4.0 * b.abs().atan();
    let r = (to - from).hypot() / (2.0 * (0.5 * theta).sin());
    let arc = SvgArc {
        from,
        to,
        radii: Vec2::new(r, r),
        x_rotation: 0.0,
        large_arc: theta > std::f64::consts::PI,
        // y up: the positive-angle direction is counter-clockwise.
        sweep: b > 0.0,
    };
    match Arc::from_svg_arc(&arc) {
        Some(a) => path.extend(a.append_iter(fine)),
        None => path.line_to(to),
    }
}

/// A (rational) B-spline curve.
struct Nurbs<'a> {
    p: usize,
    knots: &'a [f64],
    ctrl: &'a [[f64; 2]],
    weights: &'a [f64],
}

impl Nurbs<'_> {
    /// The point at `t` by de Boor's algorithm in homogeneous coordinates.
    fn at(&self, t: f64) -> [f64; 2] {
        let (p, u) = (self.p, self.knots);
        let n = self.ctrl.len();
        // The span k with u[k] <= t < u[k + 1], within [p, n - 1].
        let k = (p..n).rev().find(|&k| u[k] <= t).unwrap_or(p);
        let mut d: Vec<[f64; 3]> = (0..=p)
            .map(|j| {
                let (c, w) = (self.ctrl[j + k - p], self.weights[j + k - p]);
                [c[0] * w, c[1] * w, w]
            })
            .collect();
        for r in 1..=p {
            for j in (r..=p).rev() {
                let i = j + k - p;
                let den = u[i + p + 1 - r] - u[i];
                let a = if den > 0.0 { (t - u[i]) / den } else { 0.0 };
                let prev = d[j - 1];
                for (x, q) in d[j].iter_mut().zip(prev) {
                    *x = (1.0 - a) * q + a * *x;
                }
            }
        }
        let [x, y, w] = d[p];
        [x / w, y / w]
    }

    /// Points after `at(a)` up to `at(b)`, splitting `[a, b]` until the
    /// curve at its quarters lies within `tol` of the chord (and at least
    /// four pieces per span, so a span that bends back is not mistaken for
    /// its chord). Depth-limited at 2¹⁶ pieces per span.
    fn flatten(&self, a: f64, b: f64, tol: f64, depth: u32, out: &mut Vec<[f64; 2]>) {
        let (pa, pb) = (self.at(a), self.at(b));
        let off = |t: f64| distance_to_segment(self.at(t), pa, pb);
        let h = b - a;
        let straight = depth >= 2 && [0.25, 0.5, 0.75].iter().all(|f| off(a + f * h) <= tol);
        if straight || depth >= 16 {
            out.push(pb);
            return;
        }
        let mid = a + 0.5 * h;
        self.flatten(a, mid, tol, depth + 1, out);
        self.flatten(mid, b, tol, depth + 1, out);
    }
}

fn distance_to_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use dxf::LwPolylineVertex;
    use dxf::entities::Entity;
    use dxf::{Drawing, Point as DxfPoint};

    /// A drawing of the version that has every entity read here.
    fn new_drawing(units: Units) -> Drawing {
        let mut d = Drawing::new();
        d.header.version = dxf::enums::AcadVersion::R2013;
        d.header.default_drawing_units = units;
        d
    }

    /// `entities` saved as an ASCII DXF in mm.
    fn drawing(entities: Vec<EntityType>) -> Vec<u8> {
        let mut d = new_drawing(Units::Millimeters);
        for e in entities {
            d.add_entity(Entity::new(e));
        }
        let mut out = Vec::new();
        d.save(&mut out).unwrap();
        out
    }

    fn line(a: (f64, f64), b: (f64, f64)) -> EntityType {
        EntityType::Line(dxf::entities::Line::new(
            DxfPoint::new(a.0, a.1, 0.0),
            DxfPoint::new(b.0, b.1, 0.0),
        ))
    }

    fn area(o: &[[f64; 2]]) -> f64 {
        0.5 * super::super::outline::shoelace(o)
    }

    #[test]
    fn lines_and_an_arc_chain_into_a_d_shape() {
        // A 40 × 20 slot's half: three lines and a half circle of radius 10.
        let mut arc = dxf::entities::Arc::new(DxfPoint::new(40.0, 10.0, 0.0), 10.0, -90.0, 90.0);
        arc.normal = dxf::Vector::z_axis();
        let bytes = drawing(vec![
            line((0.0, 0.0), (40.0, 0.0)),
            EntityType::Arc(arc),
            line((40.0, 20.0), (0.0, 20.0)),
            line((0.0, 20.0), (0.0, 0.0)),
        ]);
        let part = outline_from_dxf(&bytes, "d.dxf", 0.05).unwrap();
        assert!(
            (part.size[0] - 50.0).abs() < 1e-9 && (part.size[1] - 20.0).abs() < 1e-9,
            "{:?}",
            part.size
        );
        let expect = 800.0 + 0.5 * std::f64::consts::PI * 100.0;
        let short = expect - area(&part.outline);
        assert!(
            short > 0.0 && short < std::f64::consts::PI * 10.0 * 0.05,
            "{short}"
        );
        assert!(part.units.contains("$INSUNITS mm"), "{}", part.units);
    }

    #[test]
    fn a_bulged_closed_polyline_in_inches() {
        // A 1 × 1 in square whose top edge bulges out into a half circle.
        let mut p = LwPolyline::default();
        for (x, y, b) in [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 1.0), (0.0, 1.0, 0.0)] {
            p.vertices.push(LwPolylineVertex {
                x,
                y,
                bulge: b,
                ..LwPolylineVertex::default()
            });
        }
        p.set_is_closed(true);
        let mut d = new_drawing(Units::Inches);
        d.add_entity(Entity::new(EntityType::LwPolyline(p)));
        let mut bytes = Vec::new();
        d.save(&mut bytes).unwrap();
        let part = outline_from_dxf(&bytes, "b.dxf", 0.05).unwrap();
        // 25.4 wide, 25.4 + 12.7 tall: the bulge of 1 is a half circle, to the outside.
        assert!((part.size[0] - 25.4).abs() < 1e-9, "{:?}", part.size);
        assert!((part.size[1] - 38.1).abs() < 0.05, "{:?}", part.size);
        let expect = 25.4 * 25.4 + 0.5 * std::f64::consts::PI * 12.7 * 12.7;
        assert!((expect - area(&part.outline)).abs() < std::f64::consts::PI * 12.7 * 0.05);
    }

    #[test]
    fn a_closed_spline_follows_its_curve() {
        // A periodic-looking closed quadratic B-spline through a square's
        // control polygon: the curve passes through the edges' midpoints.
        let ctrl = [
            (0.0, 0.0),
            (20.0, 0.0),
            (20.0, 20.0),
            (0.0, 20.0),
            (0.0, 0.0),
            (20.0, 0.0),
        ];
        let mut s = Spline {
            degree_of_curve: 2,
            control_points: ctrl.iter().map(|c| DxfPoint::new(c.0, c.1, 0.0)).collect(),
            knot_values: (0..9).map(f64::from).collect(),
            ..Spline::default()
        };
        s.set_is_closed(true);
        let bytes = drawing(vec![EntityType::Spline(s)]);
        let part = outline_from_dxf(&bytes, "s.dxf", 0.01).unwrap();
        // Its extent is the midpoints' square, 20 × 20 less nothing: from
        // (10, 0) round through (20, 10), (10, 20), (0, 10).
        assert!(
            (part.size[0] - 20.0).abs() < 0.02 && (part.size[1] - 20.0).abs() < 0.02,
            "{:?}",
            part.size
        );
        // Each quarter is a parabola over a right angle: the area is the
        // square less 4 × (1/3 × half the corner triangle)… computed: 20² × 5/6.
        assert!(
            (area(&part.outline) - 400.0 * 5.0 / 6.0).abs() < 0.5,
            "{}",
            area(&part.outline)
        );
    }

    #[test]
    fn an_ellipse_and_a_mirrored_arc() {
        let e = dxf::entities::Ellipse {
            center: DxfPoint::new(5.0, 5.0, 0.0),
            major_axis: dxf::Vector::new(0.0, 15.0, 0.0), // upright, 30 tall
            minor_axis_ratio: 0.5,
            ..dxf::entities::Ellipse::default()
        };
        let part = outline_from_dxf(&drawing(vec![EntityType::Ellipse(e)]), "e.dxf", 0.01).unwrap();
        assert!(
            (part.size[0] - 15.0).abs() < 1e-6 && (part.size[1] - 30.0).abs() < 1e-6,
            "{:?}",
            part.size
        );
        assert!((part.origin[0] - 5.0).abs() < 1e-9 && (part.origin[1] - 5.0).abs() < 1e-9);
        // The D of the first test, its arc drawn with extrusion −Z: in its
        // own (mirrored) coordinates the centre is (-40, 10), from 90° to 270°.
        let mut arc = dxf::entities::Arc::new(DxfPoint::new(-40.0, 10.0, 0.0), 10.0, 90.0, 270.0);
        arc.normal = dxf::Vector::new(0.0, 0.0, -1.0);
        let bytes = drawing(vec![
            line((0.0, 0.0), (40.0, 0.0)),
            EntityType::Arc(arc),
            line((40.0, 20.0), (0.0, 20.0)),
            line((0.0, 20.0), (0.0, 0.0)),
        ]);
        let part = outline_from_dxf(&bytes, "m.dxf", 0.05).unwrap();
        assert!(
            (part.size[0] - 50.0).abs() < 1e-9,
            "the arc bulges right: {:?}",
            part.size
        );
        // A tilted arc is refused where it is.
        let mut tilted = dxf::entities::Arc::new(DxfPoint::new(0.0, 0.0, 0.0), 10.0, 0.0, 90.0);
        tilted.normal = dxf::Vector::new(0.0, 1.0, 0.0);
        let e = outline_from_dxf(&drawing(vec![EntityType::Arc(tilted)]), "t.dxf", 0.05).unwrap_err();
        assert_eq!(e.place, "ARC no. 1");
        assert!(e.reason.contains("XY plane"), "{e}");
    }

    #[test]
    fn no_outline_and_not_dxf_are_refused() {
        let bytes = drawing(vec![
            line((0.0, 0.0), (40.0, 0.0)),
            line((40.0, 0.0), (40.0, 20.0)),
        ]);
        let e = outline_from_dxf(&bytes, "open.dxf", 0.05).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("open.dxf: no closed outline: 1 open path"),
            "{e}"
        );
        let e = outline_from_dxf(b"hello", "junk.dxf", 0.05).unwrap_err();
        assert!(e.to_string().starts_with("junk.dxf: not a DXF file: "), "{e}");
    }
}
