//! NumPy at the edge: arguments taken as float64 arrays (a value NumPy cannot
//! read as numbers is refused naming the argument), twists checked row by
//! row, shapes broadcast as NumPy broadcasts them, and bool and float arrays
//! of the broadcast shape out (a Python scalar for shape `()`). The only
//! arithmetic is the unit conversion of `mcone check` (DESIGN §2).

use crate::invalid;
use motioncone_core::Twist;
use motioncone_core::units::{twist_from_display, twist_refusal};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{PyArray1, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyList};

/// A twist in (mm/s, mm/s, deg/s) in SI, converted as `mcone check` does:
/// every verdict depends on the direction only (DESIGN §3.4), so it is
/// scaled to unit size first, and 1e-300 or 1e300 mm/s neither underflow
/// nor overflow. A zero twist stays zero (it never sticks).
pub(crate) fn twist(t: [f64; 3]) -> Twist {
    let size = size(t);
    if size > 0.0 {
        twist_from_display(t.map(|x| x / size))
    } else {
        twist_from_display(t)
    }
}

/// The largest component's magnitude: the scale `twist` divides out.
pub(crate) fn size(t: [f64; 3]) -> f64 {
    t.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

/// `obj` as a float64 array (`numpy.asarray`). Anything that is not an
/// array of numbers (strings, ragged lists, objects) raises `ValueError`
/// naming the argument `name` and saying `what` it should hold, where
/// NumPy alone would say `could not convert string to float: 'a'`.
pub(crate) fn floats<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    what: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let py = obj.py();
    let np = py.import("numpy")?;
    let shown = || {
        let r = obj.repr().map(|r| r.to_string()).unwrap_or_default();
        match r.char_indices().nth(60) {
            Some((cut, _)) => format!("{}…", &r[..cut]),
            None => r,
        }
    };
    let refuse = || invalid(format!("{name}: expected {what}, got {}", shown()));
    let a = np.call_method1("asarray", (obj,)).map_err(|_| refuse())?;
    // Numbers only: NumPy would read the string "1.5" as 1.5.
    let kind: String = a.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "b" | "i" | "u" | "f") {
        return Err(refuse());
    }
    let kwargs = PyDict::new(py);
    kwargs.set_item("dtype", "float64")?;
    let a = np.call_method("asarray", (a,), Some(&kwargs))?;
    Ok(a.cast_into::<PyArrayDyn<f64>>()?.readonly())
}

/// A shape as NumPy prints it: `(4, 3)`, `(3,)`, `()`.
pub(crate) fn show_shape(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape.iter().map(usize::to_string).collect::<Vec<_>>().join(", ")
        ),
    }
}

/// Where element `flat` (C order) of an argument of batch shape `batch`
/// is, for a message: nothing for a single value, `row 3: ` in a vector of
/// them, `at [1, 2]: ` deeper.
pub(crate) fn at(batch: &[usize], flat: usize) -> String {
    match batch {
        [] => String::new(),
        [_] => format!("row {flat}: "),
        _ => {
            let mut index = vec![0; batch.len()];
            let mut rest = flat;
            for (slot, &n) in index.iter_mut().zip(batch).rev() {
                *slot = rest % n.max(1);
                rest /= n.max(1);
            }
            let parts: Vec<String> = index.iter().map(usize::to_string).collect();
            format!("at [{}]: ", parts.join(", "))
        }
    }
}

/// The triples of an array whose last axis is 3 (twists, poses), in C order
/// whatever the memory layout, and its batch shape (all axes but the last).
/// Any other shape is refused naming the argument: `what` says what a row is.
pub(crate) fn triples(
    a: &PyReadonlyArrayDyn<'_, f64>,
    name: &str,
    what: &str,
) -> PyResult<(Vec<usize>, Vec<[f64; 3]>)> {
    let shape = a.shape();
    let Some((&3, batch)) = shape.split_last() else {
        return Err(invalid(format!(
            "{name}: expected an n×3 array (or any shape ending in 3) of {what}, or one of 3, got shape {}",
            show_shape(shape)
        )));
    };
    let view = a.as_array();
    // `as_slice` is memory order, which is row order only when C-contiguous.
    let rows = match (a.is_c_contiguous(), view.as_slice()) {
        (true, Some(flat)) => flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
        _ => {
            let flat: Vec<f64> = view.iter().copied().collect();
            flat.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()
        }
    };
    Ok((batch.to_vec(), rows))
}

/// The twists of `obj` (…×3, mm/s, mm/s, deg/s) and their batch shape; a
/// zero or non-finite one is refused as `mcone check` refuses it, naming
/// its place (`twists: row 2: …`).
pub(crate) fn twists(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<usize>, Vec<[f64; 3]>)> {
    let what = "(vx mm/s, vz mm/s, ω deg/s)";
    let a = floats(obj, name, &format!("twists {what}"))?;
    let (batch, rows) = triples(&a, name, what)?;
    for (i, &t) in rows.iter().enumerate() {
        if let Some(reason) = twist_refusal(t) {
            return Err(invalid(format!("{name}: {}{reason}", at(&batch, i))));
        }
    }
    Ok((batch, rows))
}

/// Operands broadcast together: the common shape and, for every cell of it
/// in C order, the flat index of each operand's element there.
pub(crate) struct Broadcast {
    /// The broadcast (batch) shape.
    pub shape: Vec<usize>,
    /// Per operand, per cell: the index into that operand's elements.
    pub index: Vec<Vec<usize>>,
}

/// Broadcast operands of the batch shapes `batches` as NumPy does (aligned
/// on the right; each axis equal or 1). Refused naming the arguments and
/// their full shapes (`shown`) when they do not broadcast.
pub(crate) fn broadcast(batches: &[&[usize]], names: &[&str], shown: &[Vec<usize>]) -> PyResult<Broadcast> {
    let ndim = batches.iter().map(|b| b.len()).max().unwrap_or(0);
    let mut shape = vec![1; ndim];
    for b in batches {
        for (k, &n) in b.iter().rev().enumerate() {
            let slot = &mut shape[ndim - 1 - k];
            if *slot == 1 {
                *slot = n;
            } else if n != 1 && n != *slot {
                let shapes: Vec<String> = shown.iter().map(|s| show_shape(s)).collect();
                return Err(invalid(format!(
                    "{}: the shapes {} do not broadcast (twists and poses are matched on all but their last axis of 3, as NumPy broadcasts)",
                    names.join(", "),
                    shapes.join(", ")
                )));
            }
        }
    }
    let cells: usize = shape.iter().product();
    let mut index = Vec::with_capacity(batches.len());
    for b in batches {
        let n: usize = b.iter().product();
        // The common cases without going through a view: the same shape
        // (the identity), or one element (a single pose or grip).
        if n == cells && b.len() == ndim {
            index.push((0..n).collect());
            continue;
        }
        if n == 1 {
            index.push(vec![0; cells]);
            continue;
        }
        let own = ArrayD::from_shape_vec(IxDyn(b), (0..n).collect())
            .map_err(|e| invalid(format!("{}: {e}", names.join(", "))))?;
        let spread = own
            .broadcast(IxDyn(&shape))
            .ok_or_else(|| invalid(format!("{}: shapes do not broadcast", names.join(", "))))?;
        index.push(spread.iter().copied().collect());
    }
    Ok(Broadcast { shape, index })
}

/// `values` (C order) as a bool array of `shape`, or one Python bool for
/// shape `()`.
pub(crate) fn bools<'py>(py: Python<'py>, values: Vec<bool>, shape: &[usize]) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        let b = values.first().copied().unwrap_or(false);
        return Ok(PyBool::new(py, b).to_owned().into_any());
    }
    Ok(PyArray1::from_vec(py, values).reshape(shape.to_vec())?.into_any())
}

/// `values` (C order) as a float64 array of `shape`, or one Python float for
/// shape `()`.
pub(crate) fn numbers<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        let x = values.first().copied().unwrap_or(f64::NAN);
        return Ok(PyFloat::new(py, x).into_any());
    }
    Ok(PyArray1::from_vec(py, values).reshape(shape.to_vec())?.into_any())
}

/// Tuples of `N` (C order) as a float64 array of `shape`×`N`, or one tuple
/// for shape `()`.
pub(crate) fn tuples<'py, const N: usize>(
    py: Python<'py>,
    values: &[[f64; N]],
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    if shape.is_empty() {
        let first = values.first().copied().unwrap_or([f64::NAN; N]);
        return Ok(pyo3::types::PyTuple::new(py, first)?.into_any());
    }
    let flat: Vec<f64> = values.iter().flatten().copied().collect();
    let mut full = shape.to_vec();
    full.push(N);
    Ok(PyArray1::from_vec(py, flat).reshape(full)?.into_any())
}

/// `items` (C order) as nested lists of `shape`, or the one item for `()`.
pub(crate) fn nested<'py>(
    py: Python<'py>,
    items: &mut impl Iterator<Item = Bound<'py, PyAny>>,
    shape: &[usize],
) -> PyResult<Bound<'py, PyAny>> {
    let Some((&n, inner)) = shape.split_first() else {
        return items
            .next()
            .ok_or_else(|| invalid("outcomes: fewer results than cells (a bug)"));
    };
    let list = PyList::empty(py);
    for _ in 0..n {
        list.append(nested(py, items, inner)?)?;
    }
    Ok(list.into_any())
}

/// Rows of three as an n×3 float64 array (shape (0, 3) when empty).
pub(crate) fn rows3<'py>(py: Python<'py>, rows: &[[f64; 3]]) -> PyResult<Bound<'py, PyAny>> {
    let flat: Vec<f64> = rows.iter().flatten().copied().collect();
    Ok(PyArray1::from_vec(py, flat).reshape([rows.len(), 3])?.into_any())
}

/// One triple (a pose, a twist) from `obj`, refused naming the argument
/// `name` when it is not three numbers.
pub(crate) fn one_triple(obj: &Bound<'_, PyAny>, name: &str, what: &str) -> PyResult<[f64; 3]> {
    let a = floats(obj, name, &format!("three numbers {what}"))?;
    let values: Vec<f64> = a.as_array().iter().copied().collect();
    match (a.shape(), &values[..]) {
        ([3], &[x, y, z]) => Ok([x, y, z]),
        (shape, _) => Err(invalid(format!(
            "{name}: expected three numbers {what}, got shape {}",
            show_shape(shape)
        ))),
    }
}

/// One number from `obj` (a Python or NumPy number), refused naming the
/// argument `name` when it is not one, where PyO3 would say only `must be
/// real number, not str`.
pub(crate) fn number(obj: &Bound<'_, PyAny>, name: &str, what: &str) -> PyResult<f64> {
    let expected = if what.is_empty() {
        "a number".to_string()
    } else {
        format!("a number ({what})")
    };
    let a = floats(obj, name, &expected)?;
    match a.as_array().iter().copied().collect::<Vec<f64>>()[..] {
        [x] if a.ndim() == 0 => Ok(x),
        _ => Err(invalid(format!(
            "{name}: expected {expected}, got an array of shape {}",
            show_shape(a.shape())
        ))),
    }
}

/// `number` of an optional argument.
pub(crate) fn maybe_number(obj: Option<&Bound<'_, PyAny>>, name: &str, what: &str) -> PyResult<Option<f64>> {
    obj.map(|o| number(o, name, what)).transpose()
}

/// `one_triple` of an optional argument.
pub(crate) fn maybe_triple(
    obj: Option<&Bound<'_, PyAny>>,
    name: &str,
    what: &str,
) -> PyResult<Option<[f64; 3]>> {
    obj.map(|o| one_triple(o, name, what)).transpose()
}

/// A dict of numbers by name (`uncertainty`, `frictions`), each value
/// refused naming the argument and the key (`uncertainty: grip: …`).
pub(crate) fn numbers_by_name(
    obj: Option<&Bound<'_, PyAny>>,
    name: &str,
) -> PyResult<Option<std::collections::HashMap<String, f64>>> {
    let Some(obj) = obj else { return Ok(None) };
    let Ok(d) = obj.cast::<PyDict>() else {
        return Err(invalid(format!(
            "{name}: expected a dict of numbers by name, got {}",
            obj.repr().map(|r| r.to_string()).unwrap_or_default()
        )));
    };
    let mut out = std::collections::HashMap::new();
    for (k, v) in d.iter() {
        let key: String = k.extract().map_err(|_| {
            invalid(format!(
                "{name}: the keys are names (strings), not {}",
                k.repr().map(|r| r.to_string()).unwrap_or_default()
            ))
        })?;
        let x = number(&v, &format!("{name}: {key}"), "")?;
        out.insert(key, x);
    }
    Ok(Some(out))
}
