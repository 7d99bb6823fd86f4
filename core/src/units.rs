//! Conversions between the SI used inside the core and the paper's units used
//! at the edges (files, command line, JSON): mm, g, N, degrees (DESIGN §2).
//!
//! The main types offer the same conversions as methods:
//! [`Twist::from_mm_deg`], [`Wrench::from_n_nmm`],
//! [`Pose::from_mm_deg`](crate::Pose::from_mm_deg).

use crate::spatial::{Twist, Vec2, Wrench};

/// Metres per millimetre.
pub const MM: f64 = 1e-3;
/// Kilograms per gram.
pub const GRAM: f64 = 1e-3;

/// Millimetres to metres.
#[inline]
pub fn mm(x: f64) -> f64 {
    x * MM
}
/// Metres to millimetres.
#[inline]
pub fn to_mm(x: f64) -> f64 {
    x / MM
}
/// A point in mm to metres.
#[inline]
pub fn mm2(p: [f64; 2]) -> Vec2 {
    Vec2::new(mm(p[0]), mm(p[1]))
}

/// A twist from (mm/s, mm/s, deg/s).
pub fn twist_from_display(v: [f64; 3]) -> Twist {
    Twist::new(mm(v[0]), mm(v[1]), v[2].to_radians())
}
/// A twist as (mm/s, mm/s, deg/s).
pub fn twist_to_display(v: Twist) -> [f64; 3] {
    [to_mm(v.0.x), to_mm(v.0.y), v.0.z.to_degrees()]
}
/// A twist direction as the tool prints cone edges: in (mm/s, mm/s, deg/s),
/// scaled so that `|(v_x, v_z, ω·L)| = 1 mm/s` for the characteristic length
/// `length` (m). A plain unit vector in mixed units would let degrees swamp
/// millimetres; with `L` a rotation and a slide of the object's points at the
/// same speed weigh the same. Zero for a zero or non-finite twist.
pub fn twist_direction_display(v: Twist, length: f64) -> [f64; 3] {
    let n = (v.0.x * v.0.x + v.0.y * v.0.y + (v.0.z * length).powi(2)).sqrt();
    if n > 0.0 && n.is_finite() {
        twist_to_display(Twist(v.0 / n * MM))
    } else {
        [0.0; 3]
    }
}
/// Why a twist given at an edge (mm/s, mm/s, deg/s) cannot be judged, or
/// `None` when it can: a component that is not a finite number, or the zero
/// twist, which has no direction (every verdict depends on the direction
/// only, DESIGN §3.4). The one wording of `mcone check` and the Python
/// bindings; the caller puts the argument's name (or the file and line) in
/// front.
pub fn twist_refusal(v: [f64; 3]) -> Option<String> {
    let shown = || {
        let parts: Vec<String> = v.iter().map(|x| show_number(*x)).collect();
        format!("[{}]", parts.join(", "))
    };
    if v.iter().any(|x| !x.is_finite()) {
        return Some(format!(
            "{} is not a twist: every component must be a finite number",
            shown()
        ));
    }
    if v.iter().all(|x| *x == 0.0) {
        return Some(format!(
            "{} is the zero twist; it has no direction to test",
            shown()
        ));
    }
    None
}

/// Below this magnitude (in mm, deg, mm/s or deg/s) a value in a document is
/// rounding noise, not a position or an angle: 10⁻⁹ mm is a picometre.
pub const DOCUMENT_ZERO: f64 = 1e-9;

/// `x` as documents carry it: 0 when `|x|` is below [`DOCUMENT_ZERO`]
/// (`3.8e-15` of rounding noise), and never `-0`.
pub fn clean(x: f64) -> f64 {
    if x.abs() < DOCUMENT_ZERO { 0.0 } else { x }
}

/// `x` rounded to `decimals` places as it will be printed, with no `-0`:
/// `-0.0000001` at six decimals prints `0.000000`, not `-0.000000`.
pub fn round_to(x: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    let r = (x * scale).round() / scale;
    if r == 0.0 || !r.is_finite() { r.abs() } else { r }
}

/// `x` with `decimals` fixed decimals, as a page shows a coordinate
/// (`12.5`, `0.0`), but never a negative zero: a value that rounds to zero
/// prints `0.0`, not `-0.0` (a pose a hair left of the start).
pub fn fixed(x: f64, decimals: usize) -> String {
    without_negative_zero(format!("{x:.decimals$}"))
}

/// `text`, a formatted number, without the sign of a negative zero
/// (`-0.0` → `0.0`, `-0` → `0`); any other text unchanged. For numbers
/// formatted elsewhere (a widget's own formatter).
pub fn without_negative_zero(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if !rest.is_empty() && rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// A number as messages show it: at most six significant digits, trailing
/// zeros dropped, plainly for magnitudes in `[10⁻⁴, 10⁷)` and in `e`
/// notation otherwise (`1e300`, `1.5e-8`), with no negative zero; `NaN`,
/// `inf`, `-inf` as Rust writes them. A value echoed back to the user never
/// runs to hundreds of digits.
pub fn show_number(x: f64) -> String {
    if !x.is_finite() {
        return x.to_string();
    }
    if x == 0.0 {
        return "0".into();
    }
    let trim = |s: String| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        }
    };
    let exp = format!("{x:.5e}");
    let (mantissa, power) = exp.split_once('e').unwrap_or((&exp, "0"));
    let power: i32 = power.parse().unwrap_or(0);
    if (-4..7).contains(&power) {
        // Six significant digits: 5 - power decimals (none for 10⁵..10⁷).
        let decimals = usize::try_from(5 - power).unwrap_or(0);
        trim(format!("{x:.decimals$}"))
    } else {
        format!("{}e{power}", trim(mantissa.to_string()))
    }
}

/// A wrench as (N, N, N·mm).
pub fn wrench_to_display(w: Wrench) -> [f64; 3] {
    [w.0.x, w.0.y, to_mm(w.0.z)]
}
/// A wrench from (N, N, N·mm).
pub fn wrench_from_display(w: [f64; 3]) -> Wrench {
    Wrench::new(w[0], w[1], mm(w[2]))
}

/// Why `x` is not a finite number within `[lo, hi]` (`lo_open` excludes
/// `lo`), or `None` when it is. The one wording of every range refusal, in
/// files and (through [`Uncertainty::from_file`](crate::robust::Uncertainty::from_file))
/// on the command line (`mcone --rate`, `--speed`).
pub fn range_refusal(x: f64, lo: f64, lo_open: bool, hi: f64, unit: &str) -> Option<String> {
    if !x.is_finite() {
        return Some(format!("must be a finite number, got {x}"));
    }
    let below = if lo_open { x <= lo } else { x < lo };
    if below || x > hi {
        let open = if lo_open { "(" } else { "[" };
        let (x, lo, hi) = (show_number(x), show_number(lo), show_number(hi));
        let x = if unit.is_empty() { x } else { format!("{x} {unit}") };
        return Some(format!("{x} is out of range {open}{lo}, {hi}]"));
    }
    None
}

#[cfg(test)]
mod tests {

    #[test]
    fn fixed_decimals_never_show_a_negative_zero() {
        assert_eq!(fixed(-1e-9, 1), "0.0");
        assert_eq!(fixed(-0.0, 1), "0.0");
        assert_eq!(fixed(-0.04, 1), "0.0");
        assert_eq!(fixed(-0.05001, 1), "-0.1");
        assert_eq!(fixed(-12.25, 2), "-12.25");
        assert_eq!(fixed(3.0, 0), "3");
        assert_eq!(fixed(-0.4, 0), "0");
        assert_eq!(without_negative_zero("-0.000".into()), "0.000");
        assert_eq!(without_negative_zero("-".into()), "-");
        assert_eq!(without_negative_zero("-inf".into()), "-inf");
    }

    use super::*;

    #[test]
    fn documents_carry_clean_zeros() {
        assert_eq!(clean(-6.9e-15).to_bits(), 0.0f64.to_bits());
        assert_eq!(clean(-0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(clean(1e-6).to_bits(), 1e-6f64.to_bits());
        assert_eq!(format!("{:.6}", round_to(-4e-7, 6)), "0.000000");
        assert_eq!(format!("{:.6}", round_to(-6e-7, 6)), "-0.000001");
        assert_eq!(format!("{:.3}", round_to(-0.0, 3)), "0.000");
    }

    #[test]
    fn numbers_in_messages_keep_six_significant_digits() {
        let cases = [
            (1e300, "1e300"),
            (-1.5e-8, "-1.5e-8"),
            (1e-308, "1e-308"),
            (0.95, "0.95"),
            (0.1 + 0.2, "0.3"),
            (1e6, "1000000"),
            (1e7, "1e7"),
            (123_456_789.0, "1.23457e8"),
            (0.001, "0.001"),
            (0.00012345678, "0.000123457"),
            (45.0, "45"),
            (-0.0, "0"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ];
        for (x, want) in cases {
            assert_eq!(show_number(x), want, "{x:e}");
        }
    }

    #[test]
    fn zero_and_non_finite_twists_are_refused() {
        assert_eq!(
            twist_refusal([0.0, -0.0, 0.0]).as_deref(),
            Some("[0, 0, 0] is the zero twist; it has no direction to test")
        );
        assert_eq!(
            twist_refusal([f64::NAN, 1.0, 0.0]).as_deref(),
            Some("[NaN, 1, 0] is not a twist: every component must be a finite number")
        );
        assert!(twist_refusal([0.0, 0.0, f64::INFINITY]).is_some());
        assert_eq!(twist_refusal([1e-300, 0.0, 0.0]), None);
    }

    #[test]
    fn twist_round_trip() {
        let v = [12.0, -3.5, 45.0];
        let t = twist_from_display(v);
        assert!((t.0.x - 0.012).abs() < 1e-15);
        assert!((t.0.z - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
        let back = twist_to_display(t);
        for i in 0..3 {
            assert!((back[i] - v[i]).abs() < 1e-12);
        }
    }

    #[test]
    fn directions_weigh_rotation_by_the_length() {
        // 1 rad/s at L = 20 mm counts like 20 mm/s.
        let d = twist_direction_display(Twist::new(0.02, 0.0, 1.0), 0.02);
        let s = 0.5f64.sqrt();
        assert!((d[0] - s).abs() < 1e-12);
        assert!((d[2] - (s / 20.0).to_degrees()).abs() < 1e-9);
    }
}
