//! From a drawing's pieces to its one outline (DESIGN §6.10): open pieces
//! whose ends meet chained into loops, loops with no area dropped, exactly
//! one loop kept or a refusal saying how many and where, and that loop
//! centred, rounded, made counter-clockwise and validated as a scenario's
//! outline. Shared by the SVG and DXF readers.

use super::{ImportError, Imported, MAX_POINTS, Piece};
use crate::geometry::{MAX_VERTICES, Polygon};
use crate::spatial::Vec2;

/// The one closed outline among a drawing's `pieces`: the open ones
/// chained where their ends meet (within `tolerance_mm`), then exactly one
/// closed loop with an area, or a refusal saying how many and where.
pub(crate) fn one_outline(
    file: &str,
    pieces: Vec<Piece>,
    tolerance_mm: f64,
    units: String,
) -> Result<Imported, ImportError> {
    let (mut loops, open) = chain(pieces, tolerance_mm);
    // A closed path with no area (a line drawn there and back) is a stroke,
    // not a part.
    let flat = loops.len();
    loops.retain(|l| shoelace(&l.points).abs() > tolerance_mm * tolerance_mm);
    let flat = flat - loops.len();
    match loops.len() {
        0 => {
            let mut reason = String::from("no closed outline");
            if open.is_empty() && flat == 0 {
                reason.push_str(": the drawing has no shapes (paths, polygons, rectangles, circles…)");
            } else {
                let mut parts = Vec::new();
                if !open.is_empty() {
                    parts.push(format!(
                        "{} open path{} whose ends meet no other end within {} mm ({})",
                        open.len(),
                        if open.len() == 1 { "" } else { "s" },
                        crate::units::show_number(tolerance_mm),
                        places(&open)
                    ));
                }
                if flat > 0 {
                    parts.push(format!("{flat} closed path(s) with no area"));
                }
                reason.push_str(&format!(
                    ": {}; close the outline (Z in SVG, a closed polyline in DXF) or join its ends",
                    parts.join(", and ")
                ));
            }
            Err(ImportError::new(file, "", reason))
        }
        1 => {
            let Some(l) = loops.pop() else {
                return Err(ImportError::new(file, "", "no closed outline"));
            };
            finish(file, l, tolerance_mm, units)
        }
        n => {
            let listed: Vec<String> = loops
                .iter()
                .take(6)
                .map(|l| {
                    let (lo, hi) = bounds(&l.points);
                    format!(
                        "{} ({} × {} mm at [{}, {}])",
                        l.place,
                        shown(hi[0] - lo[0]),
                        shown(hi[1] - lo[1]),
                        shown(0.5 * (lo[0] + hi[0])),
                        shown(0.5 * (lo[1] + hi[1]))
                    )
                })
                .collect();
            let more = if n > 6 {
                format!(", and {} more", n - 6)
            } else {
                String::new()
            };
            let inside = inner_count(&loops);
            let holes = if inside > 0 {
                format!(
                    "; {inside} of them {} inside another: a scenario's object has no holes (DESIGN §5.1), so leave {} out",
                    if inside == 1 { "lies" } else { "lie" },
                    if inside == 1 { "it" } else { "them" }
                )
            } else {
                String::new()
            };
            Err(ImportError::new(
                file,
                "",
                format!(
                    "{n} closed outlines, where one is needed: {}{more}{holes}; keep only the part's outline in the drawing",
                    listed.join(", ")
                ),
            ))
        }
    }
}

fn shown(v: f64) -> String {
    crate::units::show_number(crate::units::round_to(v, 2))
}

/// Up to four pieces' places, and how many more.
fn places(pieces: &[Piece]) -> String {
    let mut s: Vec<String> = pieces.iter().take(4).map(|p| p.place.clone()).collect();
    if pieces.len() > 4 {
        s.push(format!("{} more", pieces.len() - 4));
    }
    s.join(", ")
}

/// How many of `loops` lie inside another (their first point inside its
/// polygon): the holes of a part drawn with them.
fn inner_count(loops: &[Piece]) -> usize {
    loops
        .iter()
        .enumerate()
        .filter(|(i, l)| {
            loops
                .iter()
                .enumerate()
                .any(|(j, o)| j != *i && point_in(&o.points, l.points[0]))
        })
        .count()
}

/// Even-odd point-in-polygon test; enough to tell a hole from a neighbour.
fn point_in(poly: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inside = false;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if x > p[0] {
                inside = !inside;
            }
        }
    }
    inside
}

fn bounds(points: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    points
        .iter()
        .fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        })
}

/// Twice the signed area.
pub(crate) fn shoelace(points: &[[f64; 2]]) -> f64 {
    (0..points.len())
        .map(|k| {
            let (a, b) = (points[k], points[(k + 1) % points.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

fn close_to(a: [f64; 2], b: [f64; 2], tol: f64) -> bool {
    (a[0] - b[0]).hypot(a[1] - b[1]) <= tol
}

/// The closed loops of `pieces`: the closed ones as they are, and chains of
/// open ones joined end to end (either way round) where ends lie within
/// `tol`; an open piece whose own ends meet is closed. Returns the loops
/// and the open pieces left over.
fn chain(pieces: Vec<Piece>, tol: f64) -> (Vec<Piece>, Vec<Piece>) {
    let (mut loops, mut open): (Vec<Piece>, Vec<Piece>) = pieces
        .into_iter()
        .filter(|p| p.points.len() >= 2)
        .partition(|p| p.closed);
    let mut left = Vec::new();
    while let Some(mut c) = open.pop() {
        let mut joined = vec![c.place.clone()];
        // Grown at its end until nothing meets it, then turned round once
        // to grow at its start.
        let mut turned = false;
        while let (Some(&first), Some(&last)) = (c.points.first(), c.points.last()) {
            if c.points.len() > 2 && close_to(first, last, tol) {
                c.points.pop();
                c.closed = true;
                break;
            }
            // The next piece is one that starts or ends at this one's end.
            let Some((k, reversed)) = open.iter().enumerate().find_map(|(k, o)| {
                if close_to(last, o.points[0], tol) {
                    Some((k, false))
                } else if o.points.last().is_some_and(|&e| close_to(last, e, tol)) {
                    Some((k, true))
                } else {
                    None
                }
            }) else {
                if turned {
                    break;
                }
                c.points.reverse();
                turned = true;
                continue;
            };
            let mut next = open.swap_remove(k);
            if reversed {
                next.points.reverse();
            }
            joined.push(next.place);
            c.points.extend(next.points.into_iter().skip(1));
        }
        if joined.len() > 1 {
            c.place = if joined.len() <= 4 {
                joined.join(" + ")
            } else {
                format!(
                    "{} pieces joined end to end: {} + … + {}",
                    joined.len(),
                    joined[0],
                    joined[joined.len() - 1]
                )
            };
        }
        if c.closed {
            loops.push(c);
        } else {
            left.push(c);
        }
    }
    (loops, left)
}

/// The outline from its loop: duplicates dropped, counter-clockwise,
/// centred on its bounding box, rounded, validated as a scenario outline.
fn finish(file: &str, l: Piece, tolerance_mm: f64, units: String) -> Result<Imported, ImportError> {
    let (lo, hi) = bounds(&l.points);
    let origin = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let mut outline: Vec<[f64; 2]> = Vec::with_capacity(l.points.len());
    for p in &l.points {
        let q = [p[0] - origin[0], p[1] - origin[1]].map(|v| crate::units::round_to(v, 4));
        if outline.last() != Some(&q) {
            outline.push(q);
        }
    }
    while outline.len() > 1 && outline.first() == outline.last() {
        outline.pop();
    }
    if shoelace(&outline) < 0.0 {
        outline.reverse();
    }
    if outline.len() > MAX_VERTICES {
        return Err(ImportError::new(
            file,
            l.place,
            format!(
                "flattened to within {} mm, the outline has {} vertices; at most {MAX_VERTICES} are accepted: import it with a larger --tolerance",
                crate::units::show_number(tolerance_mm),
                outline.len()
            ),
        ));
    }
    let size = [hi[0] - lo[0], hi[1] - lo[1]];
    // Centred, the outline reaches half its size from the origin.
    if let Some(far) = size.iter().find(|v| 0.5 * **v > crate::scenario::MAX_MM) {
        return Err(ImportError::new(
            file,
            l.place,
            format!(
                "the outline is {} mm across; centred, a scenario's coordinates lie within ±{} mm (check the drawing's units)",
                shown(*far),
                crate::scenario::MAX_MM
            ),
        ));
    }
    Polygon::new(outline.iter().map(|v| Vec2::new(v[0], v[1]) * 1e-3).collect())
        .map_err(|e| ImportError::new(file, l.place.clone(), format!("the outline {e}")))?;
    Ok(Imported {
        outline,
        place: l.place,
        origin,
        size,
        tolerance_mm,
        units,
    })
}

/// Counts points as a reader flattens, refusing a drawing that would need
/// more than [`MAX_POINTS`].
pub(crate) struct Budget {
    used: usize,
}

impl Budget {
    pub(crate) fn new() -> Self {
        Self { used: 0 }
    }

    /// Take `n` more points, or say why not.
    pub(crate) fn take(
        &mut self,
        n: usize,
        file: &str,
        place: &str,
        tolerance_mm: f64,
    ) -> Result<(), ImportError> {
        self.used += n;
        if self.used > MAX_POINTS {
            return Err(ImportError::new(
                file,
                place,
                format!(
                    "flattened to within {} mm the drawing needs more than {MAX_POINTS} points; import it with a larger --tolerance",
                    crate::units::show_number(tolerance_mm)
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact coordinates are the point
mod tests {
    use super::*;

    fn piece(points: &[[f64; 2]], closed: bool, place: &str) -> Piece {
        Piece {
            points: points.to_vec(),
            closed,
            place: place.into(),
        }
    }

    #[test]
    fn open_pieces_that_meet_are_chained_into_one_loop() {
        // A square drawn as four separate lines, one of them backwards.
        let pieces = vec![
            piece(&[[0.0, 0.0], [10.0, 0.0]], false, "line 1"),
            piece(&[[10.0, 10.0], [10.0, 0.0]], false, "line 2"),
            piece(&[[10.0, 10.0], [0.0, 10.0]], false, "line 3"),
            piece(&[[0.0, 10.0], [0.0, 0.00001]], false, "line 4"),
        ];
        let got = one_outline("sq.dxf", pieces, 0.01, "mm".into()).unwrap();
        assert_eq!(got.outline.len(), 4);
        assert_eq!(got.origin, [5.0, 5.0]);
        assert!(shoelace(&got.outline) > 0.0, "counter-clockwise");
        assert!(
            got.place.contains("line 1") && got.place.contains("line 4"),
            "{}",
            got.place
        );
    }

    #[test]
    fn a_gap_wider_than_the_tolerance_leaves_the_outline_open() {
        let pieces = vec![
            piece(&[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]], false, "path at line 3"),
            piece(&[[10.0, 10.0], [0.0, 10.0], [0.0, 0.5]], false, "path at line 4"),
        ];
        let e = one_outline("gap.svg", pieces, 0.01, "mm".into()).unwrap_err();
        assert_eq!(e.file, "gap.svg");
        assert!(e.reason.starts_with("no closed outline: 1 open path "), "{e}");
        assert!(e.reason.contains("within 0.01 mm"), "{e}");
    }

    #[test]
    fn two_outlines_are_refused_with_where_they_are_and_a_hole_is_named() {
        let outer = piece(
            &[[0.0, 0.0], [40.0, 0.0], [40.0, 20.0], [0.0, 20.0]],
            true,
            "rect at line 2",
        );
        let hole = piece(
            &[[5.0, 5.0], [5.0, 10.0], [10.0, 10.0], [10.0, 5.0]],
            true,
            "circle at line 3",
        );
        let e = one_outline("two.svg", vec![outer, hole], 0.05, "mm".into()).unwrap_err();
        let s = e.to_string();
        assert!(s.starts_with("two.svg: 2 closed outlines, where one is needed: rect at line 2 (40 × 20 mm at [20, 10]), circle at line 3 (5 × 5 mm at [7.5, 7.5])"), "{s}");
        assert!(s.contains("1 of them lies inside another"), "{s}");
    }

    #[test]
    fn an_empty_drawing_says_so() {
        let e = one_outline("empty.svg", vec![], 0.05, "mm".into()).unwrap_err();
        assert_eq!(
            e.to_string(),
            "empty.svg: no closed outline: the drawing has no shapes (paths, polygons, rectangles, circles…)"
        );
    }

    #[test]
    fn a_crossing_outline_is_refused_where_it_is() {
        // Its edge from (10, 10) down to (5, -5) crosses the first one.
        let bow = piece(
            &[[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [5.0, -5.0], [0.0, 10.0]],
            true,
            "path at line 5",
        );
        let e = one_outline("bow.svg", vec![bow], 0.05, "mm".into()).unwrap_err();
        assert_eq!(e.place, "path at line 5");
        assert!(e.reason.contains("cross or touch"), "{e}");
    }

    #[test]
    fn a_part_far_from_the_drawing_s_origin_is_moved_but_one_too_big_is_refused() {
        let far = piece(
            &[[15000.0, 0.0], [16000.0, 0.0], [16000.0, 500.0], [15000.0, 500.0]],
            true,
            "rect",
        );
        let got = one_outline("far.svg", vec![far], 0.05, "mm".into()).unwrap();
        assert_eq!(got.outline[0], [-500.0, -250.0]);
        let big = piece(
            &[[0.0, 0.0], [25000.0, 0.0], [25000.0, 10.0], [0.0, 10.0]],
            true,
            "rect",
        );
        let e = one_outline("big.svg", vec![big], 0.05, "mm".into()).unwrap_err();
        assert!(e.reason.starts_with("the outline is 25000 mm across"), "{e}");
    }
}
