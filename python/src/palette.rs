//! `motioncone.pusher_color`: the colour every motioncone picture gives a
//! pusher (the core's `palette`, by name), so a notebook's figure matches
//! the viewer and `mcone plot`.

use pyo3::prelude::*;

/// The colour of the pusher called `name`, as an (r, g, b) tuple of floats
/// in [0, 1] (sRGB, as matplotlib takes a colour): the viewer's and
/// `mcone plot`'s, by name alone, so a pusher keeps it when others are
/// added or reordered. No pusher is purple: purple means a push with more
/// than one outcome in every view.
#[pyfunction]
pub fn pusher_color(name: &str) -> (f64, f64, f64) {
    let [r, g, b] = motioncone_core::palette::pusher_color(name).map(f64::from);
    // f32 → f64 keeps the float's binary tail (0.9 → 0.899999976…); three
    // places are all a colour has.
    let round = |x: f64| (x * 1000.0).round() / 1000.0;
    (round(r), round(g), round(b))
}
