//! Which of the two layouts a window gets (the module docs of
//! [`crate::app`] describe both): the panels ask it to lay themselves out,
//! the app to choose its panels.

/// Windows narrower than this (points) get the narrow layout: the tab
/// alone, the controls in a drawer. 1024 points (a laptop's small window,
/// a tablet in landscape) still has room for three columns.
pub const NARROW_BELOW: f32 = 1000.0;

/// Whether a window `width` points wide gets the narrow layout.
pub fn is_narrow(width: f32) -> bool {
    width < NARROW_BELOW
}
