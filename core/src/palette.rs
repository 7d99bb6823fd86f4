//! The colour each pusher has in every picture: the viewer's views and
//! `mcone plot`'s figures. It is not mechanics, but it lives here, the one
//! crate both depend on, so a pusher is the same colour on screen and on
//! paper without the command-line tool depending on the GPU viewer.

/// Colour of pusher `i` (gamma-encoded RGB in `[0, 1]`), shared by every view.
pub fn pusher_color(i: usize) -> [f32; 3] {
    const PALETTE: [[f32; 3]; 5] = [
        [0.90, 0.42, 0.08],
        [0.13, 0.44, 0.85],
        [0.18, 0.62, 0.28],
        [0.62, 0.25, 0.72],
        [0.80, 0.20, 0.30],
    ];
    PALETTE[i % PALETTE.len()]
}
