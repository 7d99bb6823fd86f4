//! SVG drawings read into pieces (DESIGN §6.10): the shapes `<path>`,
//! `<polygon>`, `<polyline>`, `<line>`, `<rect>` (rounded corners too),
//! `<circle>` and `<ellipse>`, through the `transform`s of their groups,
//! with the document's units: a root `width`/`height` in mm, cm, in, pt or
//! pc over a `viewBox` (as Inkscape, FreeCAD and Fusion export) sets the
//! size of a user unit; without them a user unit is a CSS pixel, 1/96 in.
//! Elements that are not drawn (`<defs>`, `<clipPath>`, `<mask>`,
//! `<symbol>`, `<marker>`, `<pattern>`, text, elements in other XML
//! namespaces, and anything under `display="none"` or `style="display:none"`,
//! Inkscape's hidden layers) are skipped.
//!
//! The XML is `roxmltree`'s, the path data, lengths, transforms and view
//! box `svgtypes`' tokens, the curves `kurbo`'s. Path data is turned into
//! curves here rather than by `svgtypes`' simplifying parser or `kurbo`'s
//! `BezPath::from_svg`, because both approximate arcs to a fixed 0.1 user
//! units, which in a drawing in mm is twice the default tolerance: here an
//! arc is approximated to a tenth of the tolerance, in mm, and flattened
//! to the rest.

use super::{Budget, ImportError, Imported, Piece, one_outline, tolerance_refusal};
mod path;

use kurbo::{Affine, Arc, BezPath, PathEl, Point};
use path::path_data;
use roxmltree::{Document, Node, ParsingOptions};
use std::str::FromStr;
use svgtypes::{Length, LengthUnit, ViewBox};

/// The SVG namespace.
const SVG_NS: &str = "http://www.w3.org/2000/svg";
/// A CSS pixel in mm: 96 per inch.
const PX_MM: f64 = 25.4 / 96.0;
/// Elements whose content is not drawn where it stands.
const NOT_DRAWN: [&str; 14] = [
    "defs",
    "clipPath",
    "mask",
    "symbol",
    "marker",
    "pattern",
    "linearGradient",
    "radialGradient",
    "filter",
    "text",
    "metadata",
    "title",
    "desc",
    "foreignObject",
];

/// The one closed outline of the SVG drawing `text` (DESIGN §6.10),
/// flattened to within `tolerance_mm`; `file` names it in errors.
///
/// ```
/// use motioncone_core::import::svg::outline_from_svg;
///
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="80mm" height="40mm" viewBox="0 0 80 40">
///   <rect x="0" y="1" width="80" height="38"/>
/// </svg>"#;
/// let part = outline_from_svg(svg, "prism.svg", 0.05)?;
/// assert_eq!(part.outline, [[-40.0, -19.0], [40.0, -19.0], [40.0, 19.0], [-40.0, 19.0]]);
/// # Ok::<(), motioncone_core::import::ImportError>(())
/// ```
pub fn outline_from_svg(text: &str, file: &str, tolerance_mm: f64) -> Result<Imported, ImportError> {
    if let Some(r) = tolerance_refusal(tolerance_mm) {
        return Err(ImportError::new(file, "tolerance", r));
    }
    let options = ParsingOptions {
        // Illustrator writes its namespaces as DTD entities; roxmltree
        // guards against entity bombs itself.
        allow_dtd: true,
        ..ParsingOptions::default()
    };
    let doc = Document::parse_with_options(text, options)
        .map_err(|e| ImportError::new(file, "", format!("not an SVG file: {e}")))?;
    let root = doc.root_element();
    if !is_svg(root, "svg") {
        return Err(ImportError::new(
            file,
            "",
            format!(
                "not an SVG file: its root element is <{}>, not <svg>",
                root.tag_name().name()
            ),
        ));
    }
    let (view, units) = viewport(root).map_err(|r| ImportError::new(file, place(&doc, root), r))?;
    let mut reader = Reader {
        doc: &doc,
        file,
        tolerance_mm,
        budget: Budget::new(),
        pieces: Vec::new(),
    };
    let ctm = view * own_transform(&reader, root)?;
    reader.children(root, ctm)?;
    one_outline(file, reader.pieces, tolerance_mm, units)
}

/// Whether `n` is the SVG element `name` (or one without a namespace, as
/// hand-written files have it).
fn is_svg(n: Node, name: &str) -> bool {
    n.is_element() && n.tag_name().name() == name && n.tag_name().namespace().is_none_or(|ns| ns == SVG_NS)
}

/// `<path id="outline"> (line 12)`: where an element is, for messages.
fn place(doc: &Document, n: Node) -> String {
    let line = doc.text_pos_at(n.range().start).row;
    match n.attribute("id") {
        Some(id) => format!("<{} id=\"{id}\"> (line {line})", n.tag_name().name()),
        None => format!("<{}> (line {line})", n.tag_name().name()),
    }
}

/// A length in mm where it has a physical size (absolute units, or plain
/// numbers and px at 96 per inch); `None` for `%`, `em`, `ex`, which have
/// none without a page to lay the drawing on.
fn length_mm(l: Length) -> Option<f64> {
    let per = match l.unit {
        LengthUnit::None | LengthUnit::Px => PX_MM,
        LengthUnit::Mm => 1.0,
        LengthUnit::Cm => 10.0,
        LengthUnit::In => 25.4,
        LengthUnit::Pt => 25.4 / 72.0,
        LengthUnit::Pc => 25.4 / 6.0,
        LengthUnit::Em | LengthUnit::Ex | LengthUnit::Percent => return None,
    };
    Some(l.number * per)
}

/// The root's user units to mm (y still down), and how they were read.
fn viewport(root: Node) -> Result<(Affine, String), String> {
    let size = |name: &str| -> Result<Option<(f64, String)>, String> {
        let Some(v) = root.attribute(name) else {
            return Ok(None);
        };
        let l = Length::from_str(v).map_err(|e| format!("{name}=\"{v}\": {e}"))?;
        match length_mm(l) {
            Some(mm) if mm.is_finite() && mm > 0.0 => Ok(Some((mm, format!("{name}=\"{v}\"")))),
            Some(_) => Err(format!("{name}=\"{v}\": must be a positive length")),
            None => Ok(None),
        }
    };
    let (w, h) = (size("width")?, size("height")?);
    let px = format!("1 user unit = 1 px = {} mm (96 per inch)", show(PX_MM));
    let Some(vb) = root.attribute("viewBox") else {
        return Ok((Affine::scale(PX_MM), format!("{px}: the drawing has no viewBox")));
    };
    let b = ViewBox::from_str(vb).map_err(|e| format!("viewBox=\"{vb}\": {e}"))?;
    if !(b.w > 0.0 && b.h > 0.0 && b.w.is_finite() && b.h.is_finite() && b.x.is_finite() && b.y.is_finite()) {
        return Err(format!("viewBox=\"{vb}\": its width and height must be positive"));
    }
    let (sx, sy, how) = match (&w, &h) {
        (Some((wm, wa)), Some((hm, ha))) => {
            let (sx, sy) = (wm / b.w, hm / b.h);
            let stretch = root
                .attribute("preserveAspectRatio")
                .is_some_and(|p| p.trim_start().starts_with("none"));
            if (sx - sy).abs() <= 1e-9 * sx.max(sy) || stretch {
                (sx, sy, format!("{wa} {ha} over viewBox=\"{vb}\""))
            } else {
                // preserveAspectRatio's default, `meet`: the drawing keeps
                // its shape and fits the smaller way.
                let s = sx.min(sy);
                (
                    s,
                    s,
                    format!("{wa} {ha} over viewBox=\"{vb}\", the smaller scale (preserveAspectRatio)"),
                )
            }
        }
        (Some((wm, wa)), None) => (wm / b.w, wm / b.w, format!("{wa} over viewBox=\"{vb}\"")),
        (None, Some((hm, ha))) => (hm / b.h, hm / b.h, format!("{ha} over viewBox=\"{vb}\"")),
        (None, None) => {
            return Ok((
                Affine::new([PX_MM, 0.0, 0.0, PX_MM, -b.x * PX_MM, -b.y * PX_MM]),
                format!("{px}: the drawing has no width or height in physical units"),
            ));
        }
    };
    let units = if (sx - sy).abs() <= 1e-9 * sx.max(sy) {
        format!("1 user unit = {} mm ({how})", show(sx))
    } else {
        format!(
            "1 user unit = {} mm across, {} mm down ({how})",
            show(sx),
            show(sy)
        )
    };
    Ok((Affine::new([sx, 0.0, 0.0, sy, -b.x * sx, -b.y * sy]), units))
}

fn show(v: f64) -> String {
    crate::units::show_number(v)
}

/// The drawing being read.
struct Reader<'a, 'input> {
    doc: &'a Document<'input>,
    file: &'a str,
    tolerance_mm: f64,
    budget: Budget,
    pieces: Vec<Piece>,
}

/// An element's own `transform` (identity when it has none).
fn own_transform(r: &Reader, n: Node) -> Result<Affine, ImportError> {
    let Some(t) = n.attribute("transform") else {
        return Ok(Affine::IDENTITY);
    };
    let t = svgtypes::Transform::from_str(t)
        .map_err(|e| ImportError::new(r.file, place(r.doc, n), format!("transform=\"{t}\": {e}")))?;
    Ok(Affine::new([t.a, t.b, t.c, t.d, t.e, t.f]))
}

/// Whether `n` is hidden: `display="none"`, or `display:none` in its style.
fn hidden(n: Node) -> bool {
    let none = |v: &str| v.trim() == "none";
    n.attribute("display").is_some_and(none)
        || n.attribute("style").is_some_and(|s| {
            s.split(';')
                .filter_map(|d| d.split_once(':'))
                .any(|(k, v)| k.trim() == "display" && none(v))
        })
}

/// The largest stretch of `a` (its largest singular value): a length of 1
/// in the element's units is at most this in mm.
fn stretch(a: Affine) -> f64 {
    let [a, b, c, d, _, _] = a.as_coeffs();
    let s = a * a + b * b + c * c + d * d;
    let det = a * d - b * c;
    (0.5 * (s + (s * s - 4.0 * det * det).max(0.0).sqrt())).sqrt()
}

impl Reader<'_, '_> {
    fn children(&mut self, n: Node, ctm: Affine) -> Result<(), ImportError> {
        for c in n.children().filter(Node::is_element) {
            self.element(c, ctm)?;
        }
        Ok(())
    }

    fn element(&mut self, n: Node, ctm: Affine) -> Result<(), ImportError> {
        let name = n.tag_name().name();
        if n.tag_name().namespace().is_some_and(|ns| ns != SVG_NS) || NOT_DRAWN.contains(&name) || hidden(n) {
            return Ok(());
        }
        let ctm = ctm * own_transform(self, n)?;
        let here = place(self.doc, n);
        let s = stretch(ctm);
        if !(s.is_finite() && s > 0.0) {
            // Scaled to nothing: nothing is drawn.
            return Ok(());
        }
        // Curves are approximated to a tenth of the tolerance (in the
        // element's units) and flattened to the rest, in mm.
        let fine = 0.1 * self.tolerance_mm / s;
        let attr = |k: &str| -> Result<f64, ImportError> { self.number(n, k) };
        let path = match name {
            "g" | "svg" | "a" | "switch" => return self.children(n, ctm),
            "path" => {
                let d = n.attribute("d").unwrap_or("");
                path_data(d, fine).map_err(|r| ImportError::new(self.file, &here, r))?
            }
            "rect" => {
                let (x, y, w, h) = (attr("x")?, attr("y")?, attr("width")?, attr("height")?);
                if w <= 0.0 || h <= 0.0 {
                    return Ok(());
                }
                let (rx, ry) = match (n.attribute("rx"), n.attribute("ry")) {
                    (None, None) => (0.0, 0.0),
                    (Some(_), None) => (attr("rx")?, attr("rx")?),
                    (None, Some(_)) => (attr("ry")?, attr("ry")?),
                    (Some(_), Some(_)) => (attr("rx")?, attr("ry")?),
                };
                rect(x, y, w, h, rx.clamp(0.0, 0.5 * w), ry.clamp(0.0, 0.5 * h), fine)
            }
            "circle" => {
                let r = attr("r")?;
                ellipse(attr("cx")?, attr("cy")?, r, r, fine)
            }
            "ellipse" => ellipse(attr("cx")?, attr("cy")?, attr("rx")?, attr("ry")?, fine),
            "polygon" | "polyline" => {
                let mut p = BezPath::new();
                for (k, (x, y)) in
                    svgtypes::PointsParser::from(n.attribute("points").unwrap_or("")).enumerate()
                {
                    if k == 0 {
                        p.move_to((x, y));
                    } else {
                        p.line_to((x, y));
                    }
                }
                if name == "polygon" {
                    p.close_path();
                }
                p
            }
            "line" => {
                let mut p = BezPath::new();
                p.move_to((attr("x1")?, attr("y1")?));
                p.line_to((attr("x2")?, attr("y2")?));
                p
            }
            _ => return Ok(()),
        };
        self.flatten(path, ctm, &here)
    }

    /// Attribute `key` of `n` as a length in user units (0 when absent).
    fn number(&self, n: Node, key: &str) -> Result<f64, ImportError> {
        let Some(v) = n.attribute(key) else {
            return Ok(0.0);
        };
        let bad =
            |why: String| ImportError::new(self.file, place(self.doc, n), format!("{key}=\"{v}\": {why}"));
        let l = Length::from_str(v).map_err(|e| bad(e.to_string()))?;
        let x = length_mm(l)
            .ok_or_else(|| bad("lengths in %, em or ex are not read; give it in user units or mm".into()))?
            / PX_MM;
        if !x.is_finite() {
            return Err(bad("must be a finite number".into()));
        }
        Ok(x)
    }

    /// `path` (the element's units) through `ctm` into mm, flattened, as
    /// pieces with z up.
    fn flatten(&mut self, path: BezPath, ctm: Affine, here: &str) -> Result<(), ImportError> {
        let mut path = path;
        path.apply_affine(ctm);
        let mut pieces: Vec<Piece> = Vec::new();
        let mut count = 0usize;
        let mut subpath = 0;
        let mut new_piece = |pieces: &mut Vec<Piece>, p: Point| {
            subpath += 1;
            pieces.push(Piece {
                points: vec![[p.x, -p.y]],
                closed: false,
                place: here.to_string(),
            });
        };
        let mut bad = false;
        kurbo::flatten(path.iter(), 0.9 * self.tolerance_mm, |el| match el {
            PathEl::MoveTo(p) => new_piece(&mut pieces, p),
            PathEl::LineTo(p) => {
                if !(p.x.is_finite() && p.y.is_finite()) {
                    bad = true;
                }
                count += 1;
                if let Some(last) = pieces.last_mut() {
                    last.points.push([p.x, -p.y]);
                }
            }
            PathEl::ClosePath => {
                if let Some(last) = pieces.last_mut() {
                    last.closed = true;
                }
            }
            // `flatten` gives lines only.
            PathEl::QuadTo(..) | PathEl::CurveTo(..) => {}
        });
        if bad {
            return Err(ImportError::new(self.file, here, "a coordinate is not finite"));
        }
        self.budget.take(count, self.file, here, self.tolerance_mm)?;
        let several = pieces.iter().filter(|p| p.points.len() >= 2).count() > 1;
        for (k, mut p) in pieces.into_iter().filter(|p| p.points.len() >= 2).enumerate() {
            if several {
                p.place = format!("{here}, subpath {}", k + 1);
            }
            self.pieces.push(p);
        }
        Ok(())
    }
}

/// A rectangle with elliptic corners of radii `rx`, `ry` (possibly 0).
fn rect(x: f64, y: f64, w: f64, h: f64, rx: f64, ry: f64, fine: f64) -> BezPath {
    let mut p = BezPath::new();
    if rx <= 0.0 || ry <= 0.0 {
        p.move_to((x, y));
        p.line_to((x + w, y));
        p.line_to((x + w, y + h));
        p.line_to((x, y + h));
        p.close_path();
        return p;
    }
    use std::f64::consts::{FRAC_PI_2, PI};
    let corners = [
        (x + w - rx, y + ry, -FRAC_PI_2),
        (x + w - rx, y + h - ry, 0.0),
        (x + rx, y + h - ry, FRAC_PI_2),
        (x + rx, y + ry, PI),
    ];
    p.move_to((x + rx, y));
    for (cx, cy, start) in corners {
        let arc = Arc::new((cx, cy), (rx, ry), start, FRAC_PI_2, 0.0);
        p.line_to(Point::new(cx + rx * start.cos(), cy + ry * start.sin()));
        p.extend(arc.append_iter(fine));
    }
    p.close_path();
    p
}

/// An ellipse (a circle when `rx == ry`); empty when a radius is not positive.
fn ellipse(cx: f64, cy: f64, rx: f64, ry: f64, fine: f64) -> BezPath {
    let mut p = BezPath::new();
    if rx > 0.0 && ry > 0.0 {
        let arc = Arc::new((cx, cy), (rx, ry), 0.0, 2.0 * std::f64::consts::PI, 0.0);
        p.move_to((cx + rx, cy));
        p.extend(arc.append_iter(fine));
        p.close_path();
    }
    p
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)]
mod tests {
    use super::*;

    fn svg(size: &str, body: &str) -> String {
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" {size}>{body}</svg>"#)
    }

    fn read(text: &str) -> Imported {
        outline_from_svg(text, "t.svg", 0.05).unwrap_or_else(|e| panic!("{e}"))
    }

    fn area(o: &[[f64; 2]]) -> f64 {
        0.5 * super::super::outline::shoelace(o)
    }

    #[test]
    fn a_rect_in_mm_comes_out_in_mm_counter_clockwise_and_centred() {
        let part = read(&svg(
            r#"width="100mm" height="60mm" viewBox="0 0 100 60""#,
            r#"<rect x="10" y="10" width="80" height="38"/>"#,
        ));
        assert_eq!(
            part.outline,
            [[-40.0, -19.0], [40.0, -19.0], [40.0, 19.0], [-40.0, 19.0]]
        );
        // The drawing's y runs down: the rectangle's centre (50, 29) is at z = -29.
        assert_eq!(part.origin, [50.0, -29.0]);
        assert_eq!(part.size, [80.0, 38.0]);
        assert!(part.units.starts_with("1 user unit = 1 mm"), "{}", part.units);
    }

    #[test]
    fn px_are_96_per_inch_and_a_viewbox_scales_user_units() {
        // No viewBox: user units are px. 96 px is an inch.
        let part = read(&svg(
            r#"width="200" height="200""#,
            r#"<rect width="96" height="48"/>"#,
        ));
        assert_eq!(part.size, [25.4, 12.7]);
        // A viewBox in tenths of a mm (width 50 mm over 500 units).
        let part = read(&svg(
            r#"width="5cm" height="3cm" viewBox="0 0 500 300""#,
            r#"<rect width="400" height="200"/>"#,
        ));
        assert_eq!(part.size, [40.0, 20.0]);
        // Inches.
        let part = read(&svg(
            r#"width="2in" height="1in" viewBox="0 0 2 1""#,
            r#"<rect width="1" height="0.5"/>"#,
        ));
        assert_eq!(part.size, [25.4, 12.7]);
    }

    #[test]
    fn group_transforms_compose() {
        // Scaled by 2 and turned a quarter: 10 × 5 becomes 10 (across) × 20 (down).
        let part = read(&svg(
            r#"width="100mm" height="100mm" viewBox="0 0 100 100""#,
            r#"<g transform="translate(50 50)"><g transform="rotate(90) scale(2)"><rect width="5" height="10"/></g></g>"#,
        ));
        assert!(
            (part.size[0] - 20.0).abs() < 1e-9 && (part.size[1] - 10.0).abs() < 1e-9,
            "{:?}",
            part.size
        );
        assert!((area(&part.outline) - 200.0).abs() < 1e-6);
        assert!(area(&part.outline) > 0.0);
    }

    #[test]
    fn arcs_and_beziers_are_flattened_within_the_tolerance() {
        // A circle of radius 20 mm as two arcs, at 0.05 mm and at 0.01 mm.
        let text = svg(
            r#"width="50mm" height="50mm" viewBox="0 0 50 50""#,
            r#"<path d="M 5 25 A 20 20 0 0 1 45 25 A 20 20 0 0 1 5 25 Z"/>"#,
        );
        for tol in [0.05, 0.01] {
            let part = outline_from_svg(&text, "c.svg", tol).unwrap();
            for v in &part.outline {
                let r = v[0].hypot(v[1]);
                assert!((r - 20.0).abs() < 1e-3, "a vertex off the circle: {r}");
            }
            // Between vertices the chord sags at most the tolerance.
            let n = part.outline.len() as f64;
            let sag = 20.0 * (1.0 - (std::f64::consts::PI / n).cos());
            assert!(sag <= tol, "{n} vertices sag {sag} mm at {tol} mm");
            assert!(sag > 0.2 * tol, "{n} vertices: far finer than asked");
        }
        // A cubic Bézier closing a D shape: every vertex on the curve or the line.
        let d = svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<path d="M0 0 C 30 0 30 40 0 40 z"/>"#,
        );
        let part = read(&d);
        assert!(part.outline.len() > 10);
        assert!((part.size[1] - 40.0).abs() < 1e-9);
        // The curve's widest point is at t = 1/2: x = 3/4 · 30 = 22.5.
        assert!((part.size[0] - 22.5).abs() < 0.05, "{:?}", part.size);
    }

    #[test]
    fn relative_smooth_and_quadratic_commands() {
        // The same square, written relative with h/v, and with a smooth curve.
        let a = read(&svg(
            r#"width="10mm" height="10mm" viewBox="0 0 10 10""#,
            r#"<path d="m1 1h8v8h-8z"/>"#,
        ));
        assert_eq!(a.size, [8.0, 8.0]);
        assert_eq!(a.outline.len(), 4);
        let s = read(&svg(
            r#"width="20mm" height="20mm" viewBox="0 0 20 20""#,
            r#"<path d="M0 10 Q 5 0 10 10 T 20 10 L 20 20 L 0 20 Z"/>"#,
        ));
        assert!(s.outline.len() > 6);
        // Under the wave down to y = 20: the Q (control (5, 0)) holds 400/3
        // mm², the T (its control reflected to (15, 20)) 200/3; with the
        // control point not reflected the T would be a line, holding 100.
        assert!((area(&s.outline) - 200.0).abs() < 0.5, "{}", area(&s.outline));
    }

    #[test]
    fn circles_ellipses_polygons_and_rounded_rects() {
        let c = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<circle cx="20" cy="20" r="10"/>"#,
        ));
        // Inscribed: short of the circle's area by at most its perimeter × the tolerance.
        let short = std::f64::consts::PI * 100.0 - area(&c.outline);
        assert!(
            short > 0.0 && short < 2.0 * std::f64::consts::PI * 10.0 * 0.05,
            "{short}"
        );
        let e = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<ellipse cx="20" cy="20" rx="15" ry="5"/>"#,
        ));
        assert!((e.size[0] - 30.0).abs() < 1e-6 && (e.size[1] - 10.0).abs() < 1e-6);
        let p = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<polygon points="0,0 30,0 30,10 10,10 10,30 0,30"/>"#,
        ));
        assert_eq!(p.outline.len(), 6);
        assert!((area(&p.outline) - 500.0).abs() < 1e-9);
        let r = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<rect width="30" height="20" rx="5"/>"#,
        ));
        // Four quarter circles of radius 5 cut the corners.
        let expect = 600.0 - (4.0 - std::f64::consts::PI) * 25.0;
        let short = expect - area(&r.outline);
        assert!(
            short > 0.0 && short < 2.0 * std::f64::consts::PI * 5.0 * 0.05,
            "{short}"
        );
        // A polyline whose ends meet is an outline too.
        let l = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<polyline points="0,0 30,0 30,10 0,0"/>"#,
        ));
        assert_eq!(l.outline.len(), 3);
    }

    #[test]
    fn hidden_and_undrawn_elements_do_not_count() {
        let part = read(&svg(
            r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
            r#"<defs><rect width="5" height="5"/></defs>
               <g style="fill:red; display : none"><rect width="9" height="9"/></g>
               <rect display="none" width="8" height="8"/>
               <rect width="30" height="20"/>"#,
        ));
        assert_eq!(part.size, [30.0, 20.0]);
    }

    #[test]
    fn no_outline_two_outlines_and_not_svg_are_refused() {
        let open = outline_from_svg(
            &svg(
                r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
                r#"<path id="edge" d="M0 0 L 30 0 L 30 20"/>"#,
            ),
            "open.svg",
            0.05,
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            open,
            "open.svg: no closed outline: 1 open path whose ends meet no other end within 0.05 mm (<path id=\"edge\"> (line 1)); close the outline (Z in SVG, a closed polyline in DXF) or join its ends"
        );
        let two = outline_from_svg(
            &svg(
                r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
                "\n<rect width=\"30\" height=\"20\"/>\n<circle id=\"hole\" cx=\"10\" cy=\"10\" r=\"3\"/>",
            ),
            "two.svg",
            0.05,
        )
        .unwrap_err()
        .to_string();
        assert!(two.starts_with("two.svg: 2 closed outlines, where one is needed: <rect> (line 2) (30 × 20 mm at [15, -10]), <circle id=\"hole\"> (line 3) (6 × 6 mm at [10, -10])"), "{two}");
        assert!(two.contains("1 of them lies inside another"), "{two}");
        let html = outline_from_svg("<html><body/></html>", "page.svg", 0.05).unwrap_err();
        assert_eq!(
            html.to_string(),
            "page.svg: not an SVG file: its root element is <html>, not <svg>"
        );
        let junk = outline_from_svg("solid part\nfacet normal 0 0 1", "part.svg", 0.05).unwrap_err();
        assert!(
            junk.to_string().starts_with("part.svg: not an SVG file: "),
            "{junk}"
        );
        let bytes = super::super::outline_from_file("bin.svg", &[0x89, b'P', b'N', b'G'], 0.05).unwrap_err();
        assert!(
            bytes
                .to_string()
                .starts_with("bin.svg: cannot read: not a text file (byte 0"),
            "{bytes}"
        );
    }

    #[test]
    fn bad_values_are_named_with_their_element() {
        let e = outline_from_svg(
            &svg(
                r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
                r#"<rect id="r" width="30%" height="20"/>"#,
            ),
            "pct.svg",
            0.05,
        )
        .unwrap_err();
        assert_eq!(e.place, "<rect id=\"r\"> (line 1)");
        assert!(e.reason.starts_with("width=\"30%\": lengths in %"), "{e}");
        let e = outline_from_svg(
            &svg(
                r#"width="40mm" height="40mm" viewBox="0 0 40 40""#,
                r#"<path d="M 0 0 L 10 x"/>"#,
            ),
            "d.svg",
            0.05,
        )
        .unwrap_err();
        assert!(e.reason.starts_with("bad path data"), "{e}");
        let e = outline_from_svg(&svg(r#"viewBox="0 0 0 10""#, ""), "vb.svg", 0.05).unwrap_err();
        assert!(e.reason.contains("negative or zero size"), "{e}");
        let e = outline_from_svg(&svg("", ""), "t.svg", 0.0).unwrap_err();
        assert_eq!(e.place, "tolerance");
    }
}
