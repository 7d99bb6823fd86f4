//! SVG path data (`d`) as curves: every command of SVG 1.1 §8.3, tokenised
//! by `svgtypes`, arcs through `kurbo`'s `SvgArc` approximated to a given
//! accuracy (rather than the fixed 0.1 user units of `svgtypes`' and
//! `kurbo`'s own converters, see the parent module).

use kurbo::{Arc, BezPath, Point, SvgArc, Vec2};
use svgtypes::{PathParser, PathSegment};

/// SVG path data as curves, arcs approximated to within `fine` (user
/// units): relative commands made absolute, `H`/`V` as lines, the smooth
/// `S`/`T` with the previous control point reflected, and drawing after a
/// `Z` starting where that subpath started, as SVG 1.1 §8.3 says.
pub(super) fn path_data(d: &str, fine: f64) -> Result<BezPath, String> {
    let mut path = BezPath::new();
    let (mut cur, mut start) = (Point::ZERO, Point::ZERO);
    let (mut last_cubic, mut last_quad): (Option<Point>, Option<Point>) = (None, None);
    let mut started = false;
    for seg in PathParser::from(d) {
        let seg = seg.map_err(|e| format!("bad path data: {e}"))?;
        let abs = seg.is_abs();
        let to = |cur: Point, x: f64, y: f64| {
            if abs {
                Point::new(x, y)
            } else {
                cur + Vec2::new(x, y)
            }
        };
        if !started && !matches!(seg, PathSegment::MoveTo { .. }) {
            path.move_to(start);
            started = true;
        }
        let (mut cubic, mut quad) = (None, None);
        match seg {
            PathSegment::MoveTo { x, y, .. } => {
                cur = to(cur, x, y);
                start = cur;
                path.move_to(cur);
                started = true;
            }
            PathSegment::LineTo { x, y, .. } => {
                cur = to(cur, x, y);
                path.line_to(cur);
            }
            PathSegment::HorizontalLineTo { x, .. } => {
                cur = Point::new(if abs { x } else { cur.x + x }, cur.y);
                path.line_to(cur);
            }
            PathSegment::VerticalLineTo { y, .. } => {
                cur = Point::new(cur.x, if abs { y } else { cur.y + y });
                path.line_to(cur);
            }
            PathSegment::CurveTo {
                x1, y1, x2, y2, x, y, ..
            } => {
                let (c1, c2, p) = (to(cur, x1, y1), to(cur, x2, y2), to(cur, x, y));
                path.curve_to(c1, c2, p);
                (cubic, cur) = (Some(c2), p);
            }
            PathSegment::SmoothCurveTo { x2, y2, x, y, .. } => {
                let c1 = last_cubic.map_or(cur, |c| cur + (cur - c));
                let (c2, p) = (to(cur, x2, y2), to(cur, x, y));
                path.curve_to(c1, c2, p);
                (cubic, cur) = (Some(c2), p);
            }
            PathSegment::Quadratic { x1, y1, x, y, .. } => {
                let (c, p) = (to(cur, x1, y1), to(cur, x, y));
                path.quad_to(c, p);
                (quad, cur) = (Some(c), p);
            }
            PathSegment::SmoothQuadratic { x, y, .. } => {
                let c = last_quad.map_or(cur, |c| cur + (cur - c));
                let p = to(cur, x, y);
                path.quad_to(c, p);
                (quad, cur) = (Some(c), p);
            }
            PathSegment::EllipticalArc {
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
                ..
            } => {
                let p = to(cur, x, y);
                let arc = SvgArc {
                    from: cur,
                    to: p,
                    radii: Vec2::new(rx, ry),
                    x_rotation: x_axis_rotation.to_radians(),
                    large_arc,
                    sweep,
                };
                match Arc::from_svg_arc(&arc) {
                    Some(a) => path.extend(a.append_iter(fine)),
                    // Zero radii, or the same end points: a line (SVG's rule).
                    None => path.line_to(p),
                }
                cur = p;
            }
            PathSegment::ClosePath { .. } => {
                path.close_path();
                cur = start;
                started = false;
            }
        }
        (last_cubic, last_quad) = (cubic, quad);
    }
    Ok(path)
}
