//! The all-pairs (O(n²)) self-intersection test that `Polygon::new` used
//! before the sweep of `intersect.rs`. Kept as the reference the sweep must
//! agree with exactly (the property tests) and to measure what the sweep
//! saves (the geometry bench compiles this file through `#[path]`, next to
//! `intersect.rs`, which is why it names its sibling through `super`).

use super::intersect::edges_touch;
use nalgebra::Vector2;

/// First pair of edges (lower index first) that touch where they should not,
/// or `None` for a simple outline: every pair, in index order.
pub(crate) fn first_self_intersection(unit: &[Vector2<f64>], tol: f64) -> Option<(usize, usize)> {
    let n = unit.len();
    for a in 0..n {
        for b in (a + 1)..n {
            if edges_touch(unit, a, b, tol) {
                return Some((a, b));
            }
        }
    }
    None
}
