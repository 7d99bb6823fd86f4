//! Outlines from CAD drawings (DESIGN §6.10): an SVG (or DXF) file read
//! into the one closed outline of a part, in mm, counter-clockwise, its
//! bounding box centred on the origin, curves flattened to a stated
//! tolerance, ready for [`crate::scenario::skeleton::skeleton`]. What
//! `mcone import` runs, and what the viewer runs on a dropped or opened
//! drawing, so both read a drawing the same way.
//!
//! Each format's reader ([`svg`], and `dxf` with the `dxf` feature) gives the drawing's pieces: the
//! polylines of its shapes in mm with z up, closed or open, each with where
//! it is in the file. Here the open pieces whose ends meet are chained into
//! loops (a CAD outline is often a run of separate lines and arcs), and the
//! one closed loop is the outline; none, or more than one, is refused,
//! saying how many and where.

#[cfg(feature = "dxf")]
pub mod dxf;
mod outline;
pub mod svg;

pub(crate) use outline::{Budget, one_outline};

use crate::geometry::MAX_VERTICES;
use crate::scenario::ScenarioFile;

/// The flattening tolerance when none is given (mm): the largest distance
/// from a curve to the polyline that replaces it, well below a machined or
/// printed part's accuracy, so a 50 mm circle has about 50 vertices.
pub const DEFAULT_TOLERANCE_MM: f64 = 0.05;
/// The smallest tolerance accepted (mm): a tenth of a micrometre.
pub const MIN_TOLERANCE_MM: f64 = 1e-4;
/// The largest tolerance accepted (mm).
pub const MAX_TOLERANCE_MM: f64 = 10.0;
/// The most points the flattened drawing may have before it is refused
/// (a tolerance far too fine for the drawing's size), so a bad flag cannot
/// fill the memory: ten times the outline's own limit.
pub(crate) const MAX_POINTS: usize = 10 * MAX_VERTICES;

/// A drawing refused: which file, where in it (may be empty), why.
/// Shown as `file: where: reason`, or `file: reason` when no one place is
/// to blame, as a refused scenario is (DESIGN §5.7).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {}{reason}", if place.is_empty() { String::new() } else { format!("{place}: ") })]
pub struct ImportError {
    /// The drawing's file name (or source name).
    pub file: String,
    /// The element or entity to blame (`<path id="outline"> at line 4`),
    /// empty when it is the drawing as a whole.
    pub place: String,
    /// What is wrong, in words.
    pub reason: String,
}

impl ImportError {
    pub(crate) fn new(file: &str, place: impl Into<String>, reason: impl Into<String>) -> Self {
        Self {
            file: file.to_string(),
            place: place.into(),
            reason: reason.into(),
        }
    }
}

/// One polyline of a drawing, in mm with z up (the drawing's y flipped
/// where it points down).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Piece {
    /// Its points; a closed piece does not repeat the first at the end.
    pub points: Vec<[f64; 2]>,
    /// Whether it is closed (an SVG `Z`, a closed polyline, a circle).
    pub closed: bool,
    /// Where it is in the file, for messages.
    pub place: String,
}

/// The outline of a drawing.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    /// Its vertices (mm), counter-clockwise, its bounding box centred on the
    /// origin, rounded to 10⁻⁴ mm; a valid scenario outline (DESIGN §5.1).
    pub outline: Vec<[f64; 2]>,
    /// Where the outline is in the file: its element(s) or entities.
    pub place: String,
    /// The drawing's point (mm, z up) that is the origin of `outline`: the
    /// centre of its bounding box in the drawing.
    pub origin: [f64; 2],
    /// The width and height of its bounding box (mm).
    pub size: [f64; 2],
    /// The flattening tolerance used (mm).
    pub tolerance_mm: f64,
    /// How the drawing's units were read (`1 user unit = 1 mm (width="80mm",
    /// viewBox 80 wide)`), for the file's comment.
    pub units: String,
}

impl Imported {
    /// What a written skeleton's comment says of where the outline came
    /// from: the source, the tolerance, the size and the shift. Lines
    /// without the leading `# `.
    pub fn describe(&self, file: &str) -> Vec<String> {
        let mm = |v: f64| crate::units::show_number(crate::units::round_to(v, 4));
        vec![
            format!("Imported by `mcone import` from {file}: {}.", self.place),
            format!("Units: {}.", self.units),
            format!(
                "Curves flattened to within {} mm (--tolerance): {} vertices, {} × {} mm.",
                mm(self.tolerance_mm),
                self.outline.len(),
                mm(self.size[0]),
                mm(self.size[1])
            ),
            format!(
                "Moved so its bounding box is centred on the origin: the drawing's [{}, {}] mm (z up) is [0, 0] here.",
                mm(self.origin[0]),
                mm(self.origin[1])
            ),
        ]
    }
}

/// A scenario made from a drawing: what `mcone import` writes and what the
/// viewer opens from a dropped or picked drawing.
#[derive(Debug, Clone, PartialEq)]
pub struct Skeleton {
    /// The drawing's outline and where it came from.
    pub part: Imported,
    /// The scenario ([`crate::scenario::skeleton::skeleton`]); it loads.
    pub file: ScenarioFile,
    /// Its text: a comment saying where the outline came from, how it was
    /// read and which numbers are placeholders, then
    /// [`ScenarioFile::to_toml`].
    pub text: String,
}

/// The scenario skeleton of the drawing `bytes` (DESIGN §6.10): its outline
/// ([`outline_from_file`], flattened to within `tolerance_mm`), the object
/// called `name` (`None`: the file name without its extension), the rest
/// as [`crate::scenario::skeleton::skeleton`] makes it. `file` names the
/// drawing in errors and in the comment. Refused as the drawing would be,
/// or, naming the drawing and the field, when the outline cannot be a
/// scenario's.
pub fn skeleton_from_drawing(
    file: &str,
    bytes: &[u8],
    name: Option<&str>,
    tolerance_mm: f64,
) -> Result<Skeleton, ImportError> {
    let part = outline_from_file(file, bytes, tolerance_mm)?;
    let path = std::path::Path::new(file);
    let stem = path.file_stem().map(|s| s.to_string_lossy().into_owned());
    let name = name
        .map(str::to_string)
        .or(stem)
        .unwrap_or_else(|| file.to_string());
    let scenario = crate::scenario::skeleton::skeleton(&name, part.outline.clone())
        .map_err(|e| ImportError::new(file, e.field, e.reason))?;
    let shown = path
        .file_name()
        .map_or_else(|| file.to_string(), |s| s.to_string_lossy().into_owned());
    let mut text = format!("# A scenario skeleton for {name:?} (docs/DESIGN.md §6.10).\n");
    for line in part
        .describe(&shown)
        .into_iter()
        .chain(crate::scenario::skeleton::placeholders(&scenario))
    {
        text.push_str(&format!("# {line}\n"));
    }
    text.push_str(&scenario.to_toml());
    Ok(Skeleton {
        part,
        file: scenario,
        text,
    })
}

/// Why `tolerance_mm` cannot be used, if it cannot.
pub fn tolerance_refusal(tolerance_mm: f64) -> Option<String> {
    crate::units::range_refusal(tolerance_mm, MIN_TOLERANCE_MM, false, MAX_TOLERANCE_MM, "mm")
}

/// The outline of the drawing `bytes`, read as the name `file` says: `.dxf`
/// as DXF (when the crate is built with the `dxf` feature), anything else
/// as SVG. `file` names it in errors.
pub fn outline_from_file(file: &str, bytes: &[u8], tolerance_mm: f64) -> Result<Imported, ImportError> {
    let is_dxf = std::path::Path::new(file)
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("dxf"));
    if is_dxf {
        #[cfg(feature = "dxf")]
        return dxf::outline_from_dxf(bytes, file, tolerance_mm);
        #[cfg(not(feature = "dxf"))]
        return Err(ImportError::new(
            file,
            "",
            "DXF drawings are not read by this build; export the outline as SVG",
        ));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        ImportError::new(
            file,
            "",
            format!(
                "cannot read: not a text file (byte {} is not UTF-8); an SVG drawing is an XML text file",
                e.valid_up_to()
            ),
        )
    })?;
    svg::outline_from_svg(text, file, tolerance_mm)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact coordinates are the point
mod tests {
    use super::*;

    #[test]
    fn a_drawing_s_skeleton_reads_back_and_says_where_it_came_from() {
        let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" width="80mm" height="40mm" viewBox="0 0 80 40"><rect y="1" width="80" height="38"/></svg>"#;
        let made = skeleton_from_drawing("parts/prism.svg", svg.as_bytes(), None, 0.05).unwrap();
        assert_eq!(made.file.object.name, "prism");
        assert_eq!(
            made.file.object.polygon,
            [[-40.0, -19.0], [40.0, -19.0], [40.0, 19.0], [-40.0, 19.0]]
        );
        let back: ScenarioFile = toml::from_str(&made.text).unwrap();
        assert_eq!(back, made.file);
        assert!(made.text.starts_with("# A scenario skeleton for \"prism\" (docs/DESIGN.md §6.10).\n# Imported by `mcone import` from prism.svg: <rect> (line 1).\n"), "{}", made.text);
        assert!(
            made.text
                .contains("# Curves flattened to within 0.05 mm (--tolerance): 4 vertices, 80 × 38 mm.\n")
        );
        crate::Scenario::from_toml(&made.text, "prism.toml").unwrap();
        // A name of its own, and a refusal naming the drawing.
        let named = skeleton_from_drawing("prism.svg", svg.as_bytes(), Some("Delrin prism"), 0.05).unwrap();
        assert_eq!(named.file.object.name, "Delrin prism");
        let e = skeleton_from_drawing("x.svg", b"<svg xmlns='http://www.w3.org/2000/svg'/>", None, 0.05)
            .unwrap_err();
        assert_eq!(e.file, "x.svg");
    }

    #[test]
    fn the_tolerance_has_a_range() {
        assert!(tolerance_refusal(DEFAULT_TOLERANCE_MM).is_none());
        assert!(tolerance_refusal(0.0).is_some());
        assert!(tolerance_refusal(f64::NAN).is_some());
        assert!(tolerance_refusal(11.0).is_some());
    }
}
