//! Axis ticks a person reads: round values (1, 2 or 5 × a power of ten)
//! across a range, for the tree view's millimetres and the run's plots.

/// About `want` round values within `[lo, hi]`, ascending; none for an
/// empty or non-finite range.
pub fn ticks(lo: f64, hi: f64, want: usize) -> Vec<f64> {
    let span = hi - lo;
    if !(span > 0.0 && span.is_finite()) || want == 0 {
        return Vec::new();
    }
    let raw = span / want as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    // Multiples of the step, so 0 is one exactly when the range holds it
    // (never -0).
    (first..=last).map(|k| k as f64 * step + 0.0).collect()
}

#[cfg(test)]
mod tests {
    use super::ticks;

    #[test]
    fn ticks_are_round_and_inside_the_range() {
        let near = |a: Vec<f64>, b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
        };
        assert!(near(ticks(-3.0, 21.0, 5), &[0.0, 5.0, 10.0, 15.0, 20.0]));
        assert!(near(ticks(0.62, 1.38, 4), &[0.8, 1.0, 1.2]));
        assert!(ticks(1.0, 1.0, 4).is_empty());
        assert!(ticks(0.0, f64::NAN, 4).is_empty());
        assert!(ticks(-1.0, 1.0, 2).iter().all(|t| t.to_string() != "-0"));
    }
}
