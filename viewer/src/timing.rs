//! How long the model's parts take to compute, said where a person (or
//! tests/web/e2e.mjs) can read it: in the browser, one console line per
//! recompute, `MCONE_TIMING part=<what> ms=<milliseconds>`, and one for the
//! whole frame it happened in (`part=frame`: the model, the layout and the
//! meshes, not the GPU's drawing); on the desktop, nothing (criterion's
//! benches measure there, docs/BENCHMARKS.md). The browser's own figure
//! matters because its module runs on one thread, without native SIMD.

use std::cell::Cell;
use web_time::Instant;

thread_local! {
    /// Something was timed since the frame began.
    static TIMED: Cell<bool> = const { Cell::new(false) };
}

/// Run `f` and report its time under `part` (`"model"`, `"slice"`,
/// `"uncertain"`, …).
pub fn timed<T>(part: &str, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let out = f();
    report(part, start.elapsed().as_secs_f64() * 1e3);
    TIMED.with(|t| t.set(true));
    out
}

/// The frame that began at `start` ends: report its time if it recomputed
/// anything ([`timed`]).
pub fn frame_done(start: Instant) {
    if TIMED.with(|t| t.replace(false)) {
        report("frame", start.elapsed().as_secs_f64() * 1e3);
    }
}

/// Say that `part` took `ms` milliseconds.
#[cfg(target_arch = "wasm32")]
pub fn report(part: &str, ms: f64) {
    web_sys::console::log_1(&format!("MCONE_TIMING part={part} ms={ms:.1}").into());
}

/// Say that `part` took `ms` milliseconds (the desktop: nothing).
#[cfg(not(target_arch = "wasm32"))]
pub fn report(_part: &str, _ms: f64) {}
