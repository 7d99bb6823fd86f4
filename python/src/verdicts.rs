//! `Scenario`'s mechanics at one pose and grip: the support, each pusher's
//! cone, the stick test over NumPy arrays (nominal, over a box, certain),
//! grip intervals and the robust cone, each as `mcone cone` and `mcone
//! check` report it (DESIGN §3, §6.1–6.2). Every verdict is the core's.

use crate::arrays::{self, TwistRows, Twists, bools};
use crate::cone::Cone;
use crate::{Scenario, invalid, whole};
use motioncone_core::RobustCone;
use motioncone_core::outcome::{Contact, Mode, outcomes};
use motioncone_core::stick::{grip_interval, sticks};
use motioncone_core::units::{to_mm, twist_direction_display, twist_refusal, wrench_to_display};
use pyo3::prelude::*;
use pyo3::types::PyDict;

#[pymethods]
impl Scenario {
    /// The support at a pose and grip, as numbers (DESIGN §3.1, §3.3): the
    /// limit surface's semi-axes `force` (N) and `moment` (N·mm), the offset
    /// `d` (mm) from the COM to the support, the gravity wrench (N, N, N·mm),
    /// the grip (N), whether it holds and the grip it needs to.
    #[pyo3(signature = (pose = None, grip = None))]
    fn support<'py>(
        &self,
        py: Python<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let g = self.grasp(pose, grip)?;
        let d = PyDict::new(py);
        d.set_item("force", g.surface.force)?;
        d.set_item("moment", to_mm(g.surface.moment))?;
        d.set_item("d", (to_mm(g.jacobian.d.x), to_mm(g.jacobian.d.y)))?;
        let w = wrench_to_display(g.gravity);
        d.set_item("gravity", (w[0], w[1], w[2]))?;
        d.set_item("grip", g.grip)?;
        d.set_item("holds", g.holds())?;
        d.set_item("min_grip_to_hold", g.min_grip_to_hold())?;
        Ok(d)
    }

    /// The motion cone of `pusher` at `pose` (mm, mm, deg; default the
    /// task's start) and `grip` (N per finger; default the file's).
    #[pyo3(signature = (pusher, pose = None, grip = None))]
    fn cone(&self, pusher: &str, pose: Option<[f64; 3]>, grip: Option<f64>) -> PyResult<Cone> {
        let i = self.pusher_index(pusher)?;
        let grasp = self.grasp(pose, grip)?;
        Cone::new(&self.inner, i, grasp)
    }

    /// The exact stick test (DESIGN §3.4) of every row of `twists` (n×3,
    /// mm/s, mm/s, deg/s) for `pusher`: a bool array of n. A zero or
    /// non-finite twist raises `ValueError` naming its row, as `mcone check`
    /// refuses it. A single twist (3,) gives one bool. With `uncertainty`
    /// (`{"friction": F, "grip": G, "mass": M}`, as `mcone check
    /// --uncertainty`), the robust verdict: it sticks for every friction,
    /// grip and mass in the box (DESIGN §3.7; `robust_sticks`).
    #[pyo3(signature = (pusher, twists, pose = None, grip = None, uncertainty = None))]
    fn sticks<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: Twists<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
        uncertainty: Option<std::collections::HashMap<String, f64>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let out = match &uncertainty {
            None => {
                let grasp = self.grasp(pose, grip)?;
                let cone = &self.inner.pushers[i].friction_cone;
                twists.map(py, |v| sticks(&grasp, cone, v))?
            }
            Some(u) => {
                let (robust, grasp) = self.robust(u, pose, grip)?;
                let low = robust.pusher_cone(i);
                twists.map(py, |v| grasp.sticks(low, v))?
            }
        };
        bools(py, out, twists.single())
    }

    /// The robust cone of `pusher` over the box `uncertainty` (DESIGN §3.7,
    /// `mcone cone --uncertainty`'s `robust.curved`): the sampled boundary,
    /// `samples` rays per corner face, the weak corner's faces then the
    /// strong one's, flattened to an n×3 array of twist directions scaled as
    /// `Cone.edges`; 0×3 when the box does not hold the object.
    #[pyo3(signature = (pusher, uncertainty, pose = None, grip = None, samples = 16))]
    fn robust_curved<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        uncertainty: std::collections::HashMap<String, f64>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
        samples: i128,
    ) -> PyResult<Bound<'py, PyAny>> {
        let samples: usize = whole("samples", samples)?;
        if !(2..=100_000).contains(&samples) {
            return Err(invalid(format!(
                "samples: need 2 to 100000 rays per face, got {samples}"
            )));
        }
        let i = self.pusher_index(pusher)?;
        let (robust, grasp) = self.robust(&uncertainty, pose, grip)?;
        let length = self.inner.object.characteristic_length();
        let rays: Vec<[f64; 3]> = RobustCone::new(&grasp, robust.pusher_cone(i), samples)
            .map(|c| {
                c.faces
                    .iter()
                    .flatten()
                    .map(|r| twist_direction_display(r.twist, length))
                    .collect()
            })
            .unwrap_or_default();
        arrays::rows3(py, &rays)
    }

    /// Whether sticking is the only consistent outcome of each push of
    /// `twists` against `pusher` (no riding along with the fingers, sliding
    /// or pivoting on the pusher; DESIGN §3.8): `mcone check`'s `certain`.
    /// Shapes and refusals as `sticks`.
    #[pyo3(signature = (pusher, twists, pose = None, grip = None))]
    fn certain<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: Twists<'py>,
        pose: Option<[f64; 3]>,
        grip: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let grasp = self.grasp(pose, grip)?;
        let contact = Contact::new(&self.inner.pushers[i], self.inner.object.com);
        let out = twists.map(py, |v| {
            let found = outcomes(&grasp, &contact, v);
            found.len() == 1 && found[0].mode == Mode::Stick
        })?;
        bools(py, out, twists.single())
    }

    /// The grip forces (N per finger) at which `twist` (mm/s, mm/s, deg/s)
    /// sticks for `pusher` (DESIGN §3.5): `(lo, hi)`, `hi` infinite when
    /// unbounded, or `None` when no grip works. A zero or non-finite twist
    /// raises `ValueError`. With `uncertainty`, the nominal grips at which
    /// it sticks over the whole box (`mcone check`'s `robust_grip_interval`).
    #[pyo3(signature = (pusher, twist, pose = None, uncertainty = None))]
    fn grip_interval(
        &self,
        pusher: &str,
        twist: [f64; 3],
        pose: Option<[f64; 3]>,
        uncertainty: Option<std::collections::HashMap<String, f64>>,
    ) -> PyResult<Option<(f64, f64)>> {
        if let Some(reason) = twist_refusal(twist) {
            return Err(invalid(format!("twist: {reason}")));
        }
        let i = self.pusher_index(pusher)?;
        let v = arrays::twist(twist);
        let g = match &uncertainty {
            None => {
                let grasp = self.grasp(pose, None)?;
                grip_interval(&grasp, &self.inner.pushers[i].friction_cone, v)
            }
            Some(u) => {
                let (robust, grasp) = self.robust(u, pose, None)?;
                grasp.grip_interval(robust.pusher_cone(i), v)
            }
        };
        Ok(g.map(|g| (g.min, g.max.unwrap_or(f64::INFINITY))))
    }

    /// The smallest grip (N per finger) at which the support holds the object
    /// at `pose` (DESIGN §3.5, `N_hold`).
    #[pyo3(signature = (pose = None))]
    fn min_grip(&self, pose: Option<[f64; 3]>) -> PyResult<f64> {
        Ok(self.grasp(pose, None)?.min_grip_to_hold())
    }
}
