//! `Cone.cut`: the cone cut by the plane of one ω as closed polylines, the
//! core's `cone_cut` (DESIGN §3.9), each an (n, 2) NumPy array of
//! `(Vx, Vz)` in mm/s, for a notebook to fill with matplotlib as the viewer's
//! slice and `mcone plot cone` draw them.

use crate::cone::Cone;
use crate::invalid;
use motioncone_core::cone_cut::{self, Cut, Plane, Window};
use motioncone_core::units::range_refusal;
use numpy::PyArray1;
use numpy::PyArrayMethods;
use pyo3::prelude::*;

/// A cut's loops as (n, 2) float64 arrays in mm/s.
fn loops<'py>(py: Python<'py>, cut: &Cut) -> PyResult<Vec<Bound<'py, PyAny>>> {
    cut.loops
        .iter()
        .map(|l| {
            let flat: Vec<f64> = l.iter().flat_map(|p| [p[0] * 1e3, p[1] * 1e3]).collect();
            Ok(PyArray1::from_vec(py, flat).reshape([l.len(), 2])?.into_any())
        })
        .collect()
}

#[pymethods]
impl Cone {
    /// The cone cut by the plane ωy = `omega` (deg/s) over the disc of
    /// `radius` (mm/s) about the origin, as closed polylines: a list of
    /// (n, 2) arrays of (Vx, Vz) in mm/s, the last point joining the first;
    /// outer boundaries counter-clockwise, holes clockwise (DESIGN §3.9).
    /// `kind` is `"exact"` (the exact stick test), `"polyhedral"` (the
    /// paper's cone: a polygon) or `"gravity_free"`. Every vertex is on the
    /// boundary to 0.01° of direction. Empty when nothing sticks there, or
    /// for `"polyhedral"` when the grasp does not hold.
    #[pyo3(signature = (omega = 0.0, radius = 25.0, kind = "exact"), text_signature = "($self, omega=0.0, radius=25.0, kind='exact')")]
    fn cut<'py>(
        &self,
        py: Python<'py>,
        omega: f64,
        radius: f64,
        kind: &str,
    ) -> PyResult<Vec<Bound<'py, PyAny>>> {
        if let Some(r) = range_refusal(omega, -1e6, false, 1e6, "deg/s") {
            return Err(invalid(format!("omega: {r}")));
        }
        if let Some(r) = range_refusal(radius, 0.0, true, 1e6, "mm/s") {
            return Err(invalid(format!("radius: {r}")));
        }
        let plane = Plane {
            omega: omega.to_radians(),
            length: self.length,
        };
        let window = Window::Disc {
            radius: radius * 1e-3,
        };
        let cut = match kind {
            "exact" => cone_cut::exact(&self.grasp, &self.pusher, &plane, &window),
            "polyhedral" => self
                .polyhedral
                .as_ref()
                .map(|c| cone_cut::polyhedral(c, &plane, &window))
                .unwrap_or_default(),
            "gravity_free" => cone_cut::exact(&self.grasp.without_gravity(), &self.pusher, &plane, &window),
            other => {
                return Err(invalid(format!(
                    "kind: {other:?} is not a cut; give \"exact\", \"polyhedral\" or \"gravity_free\""
                )));
            }
        };
        loops(py, &cut)
    }
}
