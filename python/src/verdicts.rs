//! `Scenario`'s mechanics over NumPy arrays of twists, poses and grips
//! broadcast together (batch.rs): the support, the stick test (nominal,
//! over a box, certain), every outcome of a push and grip intervals; and at
//! one pose and grip each pusher's cone and the robust cone. Each is what
//! `mcone cone` and `mcone check` report (DESIGN §3, §6.1–6.2); every
//! verdict is the core's.

use crate::arrays::{self, bools, maybe_number, maybe_triple, numbers, numbers_by_name, tuples};
use crate::cone::Cone;
use crate::{Scenario, Whole, invalid, whole};
use motioncone_core::outcome::{Contact, Mode, outcomes};
use motioncone_core::stick::{GripInterval, grip_interval, sticks};
use motioncone_core::units::{to_mm, twist_direction_display, wrench_to_display};
use motioncone_core::{Grasp, RobustCone};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

#[pymethods]
impl Scenario {
    /// The support at a pose and grip, as numbers (DESIGN §3.1, §3.3): the
    /// limit surface's semi-axes `force` (N) and `moment` (N·mm), the offset
    /// `d` (mm) from the COM to the support, the gravity wrench (N, N, N·mm),
    /// the grip (N), whether it holds and the grip it needs to. With arrays
    /// of poses (…×3) and grips, each value is an array of their broadcast
    /// shape (`d` …×2, `gravity` …×3).
    #[pyo3(signature = (pose = None, grip = None))]
    fn support<'py>(
        &self,
        py: Python<'py>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let b = self.batch(None, pose, grip)?;
        let grasps = self.grasps(&b);
        let each =
            |f: &dyn Fn(&Grasp) -> f64| -> Vec<f64> { b.setting_of.iter().map(|&k| f(&grasps[k])).collect() };
        let d = PyDict::new(py);
        d.set_item("force", numbers(py, each(&|g| g.surface.force), &b.shape)?)?;
        d.set_item(
            "moment",
            numbers(py, each(&|g| to_mm(g.surface.moment)), &b.shape)?,
        )?;
        let offsets: Vec<[f64; 2]> = b
            .setting_of
            .iter()
            .map(|&k| [to_mm(grasps[k].jacobian.d.x), to_mm(grasps[k].jacobian.d.y)])
            .collect();
        d.set_item("d", tuples(py, &offsets, &b.shape)?)?;
        let gravity: Vec<[f64; 3]> = b
            .setting_of
            .iter()
            .map(|&k| wrench_to_display(grasps[k].gravity))
            .collect();
        d.set_item("gravity", tuples(py, &gravity, &b.shape)?)?;
        d.set_item("grip", numbers(py, each(&|g| g.grip), &b.shape)?)?;
        let holds: Vec<bool> = b.setting_of.iter().map(|&k| grasps[k].holds()).collect();
        d.set_item("holds", bools(py, holds, &b.shape)?)?;
        d.set_item(
            "min_grip_to_hold",
            numbers(py, each(&|g| g.min_grip_to_hold()), &b.shape)?,
        )?;
        Ok(d)
    }

    /// The motion cone of `pusher` at `pose` (mm, mm, deg; default the
    /// task's start) and `grip` (N per finger; default the file's).
    #[pyo3(signature = (pusher, pose = None, grip = None))]
    fn cone(
        &self,
        pusher: &str,
        pose: Option<&Bound<'_, PyAny>>,
        grip: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Cone> {
        let i = self.pusher_index(pusher)?;
        let grasp = self.grasp(pose_arg(pose)?, grip_arg(grip)?)?;
        Cone::new(&self.inner, i, grasp)
    }

    /// The exact stick test (DESIGN §3.4) of every twist of `twists`
    /// (…×3, mm/s, mm/s, deg/s) for `pusher` at `pose` (…×3, mm, mm, deg;
    /// default the task's start) and `grip` (N per finger; default the
    /// file's), all three broadcast as NumPy does: a bool array of the
    /// broadcast shape, or one bool when every argument is a single value.
    /// A zero or non-finite twist raises `ValueError` naming its row, as
    /// `mcone check` refuses it. With `uncertainty` (`{"friction": F,
    /// "grip": G, "mass": M}`, as `mcone check --uncertainty`), the robust
    /// verdict: it sticks for every friction, grip and mass in the box
    /// (DESIGN §3.7; `robust_sticks`).
    #[pyo3(signature = (pusher, twists, pose = None, grip = None, uncertainty = None))]
    fn sticks<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: &Bound<'py, PyAny>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
        uncertainty: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let uncertainty = numbers_by_name(uncertainty, "uncertainty")?;
        let i = self.pusher_index(pusher)?;
        let b = self.batch(Some((twists, "twists")), pose, grip)?;
        // The GIL is released over the cells: other Python threads run on.
        let out: Vec<bool> = match &uncertainty {
            None => py.detach(|| {
                let grasps = self.grasps(&b);
                let cone = &self.inner.pushers[i].friction_cone;
                b.cells()
                    .map(|(t, k)| sticks(&grasps[k], cone, arrays::twist(t)))
                    .collect()
            }),
            Some(u) => {
                let robust = self.robust_box(u)?;
                py.detach(|| {
                    let grasps: Vec<_> = b.settings.iter().map(|(p, g)| robust.grasp_at(p, *g)).collect();
                    let low = robust.pusher_cone(i);
                    b.cells()
                        .map(|(t, k)| grasps[k].sticks(low, arrays::twist(t)))
                        .collect()
                })
            }
        };
        bools(py, out, &b.shape)
    }

    /// The robust cone of `pusher` over the box `uncertainty` (DESIGN §3.7,
    /// `mcone cone --uncertainty`'s `robust.curved`): the sampled boundary,
    /// `samples` rays per corner face, the weak corner's faces then the
    /// strong one's, flattened to an n×3 array of twist directions scaled as
    /// `Cone.edges`; 0×3 when the box does not hold the object.
    #[pyo3(
        signature = (pusher, uncertainty, pose = None, grip = None, samples = Whole::Value(16)),
        text_signature = "($self, pusher, uncertainty, pose=None, grip=None, samples=16)"
    )]
    fn robust_curved<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        uncertainty: &Bound<'py, PyAny>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
        samples: Whole,
    ) -> PyResult<Bound<'py, PyAny>> {
        let uncertainty = numbers_by_name(Some(uncertainty), "uncertainty")?.unwrap_or_default();
        let (pose, grip) = (pose_arg(pose)?, grip_arg(grip)?);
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
    /// Shapes, broadcasting and refusals as `sticks`.
    #[pyo3(signature = (pusher, twists, pose = None, grip = None))]
    fn certain<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: &Bound<'py, PyAny>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let b = self.batch(Some((twists, "twists")), pose, grip)?;
        let contact = Contact::new(&self.inner.pushers[i], self.inner.object.com);
        let out: Vec<bool> = py.detach(|| {
            let grasps = self.grasps(&b);
            b.cells()
                .map(|(t, k)| {
                    let found = outcomes(&grasps[k], &contact, arrays::twist(t));
                    found.len() == 1 && found[0].mode == Mode::Stick
                })
                .collect()
        });
        bools(py, out, &b.shape)
    }

    /// Every consistent outcome of each push of `twists` against `pusher`
    /// (DESIGN §3.8), stick first, as `mcone check --json`'s `outcomes`: per
    /// twist a list of `{"mode": "stick" | "ride-along" | "slide +t" |
    /// "pivot a" | …, "twist": [vx, vz, ω], "force": [fx, fz, m]}`, the
    /// object's twist relative to the gripper at the given twist's speed
    /// (mm/s, mm/s, deg/s) and the pusher's wrench on the object at the COM
    /// (N, N, N·mm). One list for a single twist, else nested lists of the
    /// broadcast shape; shapes and refusals as `sticks`.
    #[pyo3(signature = (pusher, twists, pose = None, grip = None))]
    fn outcomes<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twists: &Bound<'py, PyAny>,
        pose: Option<&Bound<'py, PyAny>>,
        grip: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let i = self.pusher_index(pusher)?;
        let b = self.batch(Some((twists, "twists")), pose, grip)?;
        let contact = Contact::new(&self.inner.pushers[i], self.inner.object.com);
        let point = contact.is_point();
        let found: Vec<_> = py.detach(|| {
            let grasps = self.grasps(&b);
            b.cells()
                .map(|(t, k)| (arrays::size(t), outcomes(&grasps[k], &contact, arrays::twist(t))))
                .collect()
        });
        let mut lists = Vec::with_capacity(found.len());
        // As `mcone check` words them: at the given twist's own speed.
        for (speed, each) in found {
            let list = PyList::empty(py);
            for o in each {
                let d = PyDict::new(py);
                d.set_item("mode", o.mode.name(point))?;
                d.set_item("twist", o.twist.to_mm_deg().map(|x| x * speed).to_vec())?;
                d.set_item("force", o.force.to_n_nmm().to_vec())?;
                list.append(d)?;
            }
            lists.push(list.into_any());
        }
        arrays::nested(py, &mut lists.into_iter(), &b.shape)
    }

    /// The grip forces (N per finger) at which each twist of `twist` (…×3,
    /// mm/s, mm/s, deg/s) sticks for `pusher` at `pose` (…×3, broadcast
    /// with the twists; DESIGN §3.5). A single twist at a single pose gives
    /// `(lo, hi)`, `hi` infinite when unbounded, or `None` when no grip
    /// works; arrays give a float array of the broadcast shape × 2, NaN in
    /// both columns where no grip works. A zero or non-finite twist raises
    /// `ValueError`. With `uncertainty`, the nominal grips at which it
    /// sticks over the whole box (`mcone check`'s `robust_grip_interval`).
    #[pyo3(signature = (pusher, twist, pose = None, uncertainty = None))]
    fn grip_interval<'py>(
        &self,
        py: Python<'py>,
        pusher: &str,
        twist: &Bound<'py, PyAny>,
        pose: Option<&Bound<'py, PyAny>>,
        uncertainty: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let uncertainty = numbers_by_name(uncertainty, "uncertainty")?;
        let i = self.pusher_index(pusher)?;
        let b = self.batch(Some((twist, "twist")), pose, None)?;
        let found: Vec<Option<GripInterval>> = match &uncertainty {
            None => py.detach(|| {
                let grasps = self.grasps(&b);
                let cone = &self.inner.pushers[i].friction_cone;
                b.cells()
                    .map(|(t, k)| grip_interval(&grasps[k], cone, arrays::twist(t)))
                    .collect()
            }),
            Some(u) => {
                let robust = self.robust_box(u)?;
                py.detach(|| {
                    let grasps: Vec<_> = b.settings.iter().map(|(p, g)| robust.grasp_at(p, *g)).collect();
                    let low = robust.pusher_cone(i);
                    b.cells()
                        .map(|(t, k)| grasps[k].grip_interval(low, arrays::twist(t)))
                        .collect()
                })
            }
        };
        let ends = |g: &GripInterval| [g.min, g.max.unwrap_or(f64::INFINITY)];
        if b.shape.is_empty() {
            return Ok(match found.first().and_then(Option::as_ref) {
                Some(g) => PyTuple::new(py, ends(g))?.into_any(),
                None => py.None().into_bound(py),
            });
        }
        let rows: Vec<[f64; 2]> = found
            .iter()
            .map(|g| g.as_ref().map_or([f64::NAN; 2], ends))
            .collect();
        tuples(py, &rows, &b.shape)
    }

    /// The smallest grip (N per finger) at which the support holds the object
    /// at `pose` (DESIGN §3.5, `N_hold`): a float, or an array of the poses'
    /// batch shape for poses …×3.
    #[pyo3(signature = (pose = None))]
    fn min_grip<'py>(
        &self,
        py: Python<'py>,
        pose: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let b = self.batch(None, pose, None)?;
        let needs: Vec<f64> = b
            .settings
            .iter()
            .map(|(p, g)| self.inner.grasp_at(p, *g).min_grip_to_hold())
            .collect();
        let out: Vec<f64> = b.setting_of.iter().map(|&k| needs[k]).collect();
        numbers(py, out, &b.shape)
    }
}

/// A single pose argument (mm, mm, deg), refused naming `pose`.
pub(crate) fn pose_arg(pose: Option<&Bound<'_, PyAny>>) -> PyResult<Option<[f64; 3]>> {
    maybe_triple(pose, "pose", "(X mm, Z mm, θ deg)")
}

/// A single grip argument (N per finger), refused naming `grip`.
pub(crate) fn grip_arg(grip: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f64>> {
    maybe_number(grip, "grip", "N per finger")
}
