//! Big and CAD-like outlines through the scenario loader (DESIGN §5.1, §5.4):
//! straight faces split by collinear vertices are one face to a pusher, a
//! fold-back is still refused, a 50 000-vertex outline loads, and more than
//! `MAX_VERTICES` are refused with a message naming the cap. No timing
//! assertions: speed is measured in `benches/geometry.rs`.

#![allow(clippy::unwrap_used)]

use motioncone_core::geometry::MAX_VERTICES;
use motioncone_core::{Scenario, ScenarioError};
use std::fmt::Write;

/// A scenario with `polygon` (TOML array text) and one pusher, `pusher`
/// (the key lines of its table).
fn scenario(polygon: &str, pusher: &str) -> String {
    format!(
        r#"[object]
name = "big"
polygon = {polygon}
mass = 113
[grasp]
at = [0, 0]
force = 45
friction = 0.5
patch_radius = 5
[[pusher]]
name = "p"
{pusher}
friction = 0.8
[task]
goal = [1, 0, 0]
"#
    )
}

fn load(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml(text, "big.toml")
}

/// The left line pusher of the rectangular prism, a = [-40, -12] to
/// b = [-40, 12].
const LEFT: &str = "a = [-40, -12]\nb = [-40, 12]\nnormal = [1, 0]";

#[test]
fn a_pusher_spans_a_face_split_by_collinear_vertices() {
    // The prism's left face, as a CAD export might list it: split at
    // z = 5, -3 and -10, and starting mid-face.
    let polygon = "[[-40, -3], [-40, -10], [-40, -19], [40, -19], [40, 19], [-40, 19], [-40, 5]]";
    let s = load(&scenario(polygon, LEFT)).unwrap();
    let outline = s.object.polygon.vertices();
    assert_eq!(outline.len(), 4, "merged outline {outline:?}");
    assert_eq!(s.object.polygon.edge_count(), 4);
    // A sloped face split in its middle, with the pusher across the split.
    let polygon = "[[-40, -19], [40, -19], [40, 19], [0, 19], [-20, 0]]";
    let slope = "a = [-30, -9.5]\nb = [-10, 9.5]\nnormal = [0.6887, -0.7250]";
    let s = load(&scenario(polygon, slope)).unwrap();
    assert_eq!(s.object.polygon.edge_count(), 4);
}

#[test]
fn a_fold_back_is_still_refused() {
    // The left face runs down to z = -5, back up to 5, then down to the
    // corner: the same refusal as before merging existed.
    let polygon = "[[-40, -19], [40, -19], [40, 19], [-40, 19], [-40, -5], [-40, 5]]";
    let e = load(&scenario(polygon, LEFT)).unwrap_err();
    assert_eq!(e.field, "object.polygon");
    assert_eq!(
        e.reason,
        "the outline edges 3 and 4 cross or touch (the outline must not self-intersect)"
    );
}

/// `n` vertices, counter-clockwise, on a circle of radius `r` mm whose
/// radius wobbles by 2 % (so the edges differ), level at angle 0 (vertex 0
/// is at [1.02 r, 0] with a face normal along -x).
fn circle(n: usize, r: f64) -> String {
    let mut s = String::from("[");
    for i in 0..n {
        let t = std::f64::consts::TAU * i as f64 / n as f64;
        let r = r * (1.0 + 0.02 * (5.0 * t).cos());
        write!(s, "[{:.6}, {:.6}],", r * t.cos(), r * t.sin()).unwrap();
    }
    s.push(']');
    s
}

#[test]
fn a_50_000_vertex_outline_loads() {
    // A smoke test (the all-pairs check took about a minute here in
    // debug), not a timing assertion. The point pusher sits on vertex 0.
    let n = 50_000;
    let text = scenario(&circle(n, 40.0), "at = [40.8, 0]\nnormal = [-1, 0]");
    let s = load(&text).unwrap();
    // Six decimals put some neighbours exactly on a line (near angle 0 the
    // steps are [-0.000002, 0.005127] twice running): those are merged.
    let edges = s.object.polygon.edge_count();
    assert!(edges > n / 2 && edges <= n, "{edges} edges");
    // The area of r = R (1 + ε cos 5t) is π R² (1 + ε²/2), in m².
    let area = std::f64::consts::PI * 0.04f64.powi(2) * (1.0 + 0.02f64.powi(2) / 2.0);
    let got = s.object.polygon.signed_area();
    assert!((got - area).abs() < 1e-6 * area, "area {got} m², expected {area}");
}

#[test]
fn more_than_the_cap_is_refused_naming_it() {
    let n = MAX_VERTICES + 1;
    let e = load(&scenario(&circle(n, 40.0), "at = [40.8, 0]\nnormal = [-1, 0]")).unwrap_err();
    assert_eq!(e.field, "object.polygon");
    assert_eq!(
        e.reason,
        "the outline has 100001 vertices; at most 100000 are accepted: simplify the outline"
    );
}

#[test]
fn a_line_pusher_shorter_than_the_tolerance_says_so() {
    // On a 100 000-gon of 10 mm radius every face is 0.63 µm long: a line
    // pusher laid on one face is shorter than the 1 µm "on the outline"
    // tolerance. Refused, but no longer as "end points must differ".
    let polygon = "[[-40, -19], [40, -19], [40, 19], [-40, 19]]";
    let e = load(&scenario(
        polygon,
        "a = [-40, 0]\nb = [-40, 0.0006]\nnormal = [1, 0]",
    ))
    .unwrap_err();
    assert_eq!(e.field, "pusher[0].b");
    assert!(e.reason.contains("must be longer than 0.001 mm"), "{e}");
    assert!(e.reason.contains("6.00e-4 mm apart"), "{e}");
    let e = load(&scenario(polygon, "a = [-40, 0]\nb = [-40, 0]\nnormal = [1, 0]")).unwrap_err();
    assert!(e.reason.contains("end points must differ"), "{e}");
}
