//! NumPy at the edge: n×3 arrays of twists in (mm/s, mm/s, deg/s) in, bool
//! and n×3 float arrays out. The only arithmetic is the unit conversion of
//! `mcone check` (DESIGN §2).

use crate::invalid;
use motioncone_core::Twist;
use motioncone_core::units::{twist_from_display, twist_refusal};
use numpy::{AllowTypeChange, PyArray1, PyArrayLikeDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyBool;

/// Twists as given: anything NumPy turns into a float64 array of shape
/// (n, 3), or (3,) for a single twist.
pub(crate) type Twists<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;

/// A twist in (mm/s, mm/s, deg/s) in SI, converted as `mcone check` does:
/// every verdict depends on the direction only (DESIGN §3.4), so it is
/// scaled to unit size first, and 1e-300 or 1e300 mm/s neither underflow
/// nor overflow. A zero twist stays zero (it never sticks).
pub(crate) fn twist(t: [f64; 3]) -> Twist {
    let size = t.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if size > 0.0 {
        twist_from_display(t.map(|x| x / size))
    } else {
        twist_from_display(t)
    }
}

/// Extension methods of [`Twists`].
pub(crate) trait TwistRows {
    /// True for a single twist of shape (3,).
    fn single(&self) -> bool;
    /// `f` of every twist (a row), in order; refuses any shape but (n, 3)
    /// and (3,), and a zero or non-finite row (DESIGN §6.2).
    fn map(&self, py: Python<'_>, f: impl FnMut(Twist) -> bool) -> PyResult<Vec<bool>>;
}

impl TwistRows for Twists<'_> {
    fn single(&self) -> bool {
        self.ndim() == 1
    }

    fn map(&self, _py: Python<'_>, mut f: impl FnMut(Twist) -> bool) -> PyResult<Vec<bool>> {
        let shape = self.shape();
        let ok = matches!(shape, [3] | [_, 3]);
        if !ok {
            return Err(invalid(format!(
                "twists: expected an n×3 array of (vx mm/s, vz mm/s, ω deg/s), or one twist of 3, got shape {shape:?}"
            )));
        }
        let single = self.single();
        // A zero or non-finite row is refused, as `mcone check` refuses it,
        // naming the row (or just `twists` for a single twist).
        let refuse = |i: usize, reason: String| {
            if single {
                invalid(format!("twists: {reason}"))
            } else {
                invalid(format!("twists: row {i}: {reason}"))
            }
        };
        // `as_slice` is memory order, which is row order only when C-contiguous.
        let copied: Vec<f64>;
        let flat: &[f64] = match (self.is_c_contiguous(), self.as_slice()) {
            (true, Ok(flat)) => flat,
            _ => {
                // A strided or Fortran-ordered view: copy it out in row order.
                copied = self.as_array().iter().copied().collect();
                &copied
            }
        };
        let mut out = Vec::with_capacity(flat.len() / 3);
        for (i, c) in flat.chunks_exact(3).enumerate() {
            let t = [c[0], c[1], c[2]];
            if let Some(reason) = twist_refusal(t) {
                return Err(refuse(i, reason));
            }
            out.push(f(twist(t)));
        }
        Ok(out)
    }
}

/// `values` as a bool array, or one Python bool when `single`.
pub(crate) fn bools<'py>(py: Python<'py>, values: Vec<bool>, single: bool) -> PyResult<Bound<'py, PyAny>> {
    if single {
        let b = values.first().copied().unwrap_or(false);
        return Ok(PyBool::new(py, b).to_owned().into_any());
    }
    Ok(PyArray1::from_vec(py, values).into_any())
}

/// Rows of three as an n×3 float64 array (shape (0, 3) when empty).
pub(crate) fn rows3<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([rows.len(), 3])?.into_any())
}
