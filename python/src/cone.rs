//! `motioncone.Cone`: one pusher's motion cone at one pose and grip, as
//! `mcone cone` reports it (DESIGN §3.5, §6.1): the pusher's wrench
//! generators, the polyhedral cone's edges, the sampled exact boundary, and
//! polyhedral membership of twists.

use crate::arrays::{self, bools, rows3};
use crate::invalid;
use motioncone_core::units::{twist_direction_display, wrench_to_display};
use motioncone_core::{CurvedCone, FrictionCone, Grasp, MotionCone, PusherShape, Scenario, WrenchSet};
use pyo3::prelude::*;

/// The motion cone of one pusher at one pose and grip (DESIGN §3.5).
///
/// Edges and curved rays are twist directions in (mm/s, mm/s, deg/s) scaled
/// to `|(v_x, v_z, ω·L)| = 1 mm/s` with `L` the object's radius of gyration,
/// exactly as `mcone cone --json` prints them.
#[pyclass(module = "motioncone", frozen)]
pub struct Cone {
    pub(crate) name: String,
    kind: &'static str,
    friction: f64,
    pub(crate) grasp: Grasp,
    pub(crate) pusher: FrictionCone,
    /// The polyhedral cone; `None` when the grasp does not hold the object.
    pub(crate) polyhedral: Option<MotionCone>,
    /// The radius of gyration `L` (m).
    pub(crate) length: f64,
}

impl Cone {
    /// The cone of pusher `index` of `scenario` on `grasp`; an error only
    /// when the core cannot build the polyhedral cone of a grasp that holds.
    pub(crate) fn new(scenario: &Scenario, index: usize, grasp: Grasp) -> PyResult<Self> {
        let p = &scenario.pushers[index];
        let polyhedral = match WrenchSet::new(&grasp) {
            Some(set) => Some(
                MotionCone::polyhedral(&set, &p.friction_cone)
                    .map_err(|e| invalid(format!("{}: pusher {}: {e}", scenario.source, p.name)))?,
            ),
            None => None,
        };
        Ok(Self {
            name: p.name.clone(),
            kind: match p.shape {
                PusherShape::Point(_) => "point",
                PusherShape::Line(..) => "line",
            },
            friction: p.friction,
            grasp,
            pusher: p.friction_cone,
            polyhedral,
            length: scenario.object.characteristic_length(),
        })
    }
}

#[pymethods]
impl Cone {
    /// The pusher's name.
    #[getter]
    fn pusher(&self) -> &str {
        &self.name
    }

    /// `"line"` or `"point"`.
    #[getter]
    fn kind(&self) -> &str {
        self.kind
    }

    /// The pusher's Coulomb coefficient.
    #[getter]
    fn friction(&self) -> f64 {
        self.friction
    }

    /// The grip force per finger (N) the cone was built at.
    #[getter]
    fn grip(&self) -> f64 {
        self.grasp.grip
    }

    /// True when the grasp holds the object against its weight, so the cone
    /// exists; when false, `edges` and `curved` are empty.
    #[getter]
    fn holds(&self) -> bool {
        self.grasp.holds()
    }

    /// The pusher's unit-force wrench generators (DESIGN §3.2), k×3 in
    /// (N, N, N·mm): `a+, a−, b+, b−` for a line pusher, `+, −` for a point.
    #[getter]
    fn generators<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let g: Vec<[f64; 3]> = self
            .pusher
            .generators()
            .iter()
            .map(|g| wrench_to_display(*g))
            .collect();
        rows3(py, &g)
    }

    /// The facets of the pusher's wrench cone as generator index pairs, in
    /// cyclic order; `curved` follows them.
    #[getter]
    fn facets(&self) -> Vec<(usize, usize)> {
        self.pusher.facets().to_vec()
    }

    /// The polyhedral cone's edges, one per generator (k×3, scaled
    /// directions); shape (0, 3) when the grasp does not hold.
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let e: Vec<[f64; 3]> = self.polyhedral.as_ref().map_or_else(Vec::new, |c| {
            c.edges()
                .iter()
                .map(|e| twist_direction_display(*e, self.length))
                .collect()
        });
        rows3(py, &e)
    }

    /// The edges of the gravity-free cone (DESIGN §3.5), scaled as `edges`.
    #[getter]
    fn gravity_free_edges<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let cone = MotionCone::for_grasp(&self.grasp.without_gravity(), &self.pusher)
            .map_err(|e| invalid(format!("pusher {}: {e}", self.name)))?;
        let e: Vec<[f64; 3]> = cone
            .edges()
            .iter()
            .map(|e| twist_direction_display(*e, self.length))
            .collect();
        rows3(py, &e)
    }

    /// The exact cone's boundary (DESIGN §3.5, `CurvedCone`): `samples` rays
    /// per face (ends included), faces in `facets` order, stacked into one
    /// k×3 array of scaled directions; (0, 3) when the grasp does not hold.
    #[pyo3(signature = (samples = crate::Whole::Value(16)), text_signature = "($self, samples=16)")]
    fn curved<'py>(&self, py: Python<'py>, samples: crate::Whole) -> PyResult<Bound<'py, PyAny>> {
        let samples: usize = crate::whole("samples", samples)?;
        if !(2..=100_000).contains(&samples) {
            return Err(invalid(format!(
                "samples: need 2 to 100000 rays per face, got {samples}"
            )));
        }
        let rays: Vec<[f64; 3]> = match WrenchSet::new(&self.grasp) {
            Some(set) => CurvedCone::new(&set, &self.pusher, samples)
                .faces
                .iter()
                .flatten()
                .map(|r| twist_direction_display(r.twist, self.length))
                .collect(),
            None => Vec::new(),
        };
        rows3(py, &rays)
    }

    /// Polyhedral-cone membership (the paper's cone, boundary included) of
    /// every twist of `twists` (…×3, mm/s, mm/s, deg/s): a bool array of
    /// the batch shape, or one bool for a single twist. All false when the
    /// grasp does not hold.
    fn contains<'py>(&self, py: Python<'py>, twists: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (shape, rows) = arrays::twists(twists, "twists")?;
        let out = rows
            .iter()
            .map(|&t| {
                self.polyhedral
                    .as_ref()
                    .is_some_and(|c| c.contains(arrays::twist(t)))
            })
            .collect();
        bools(py, out, &shape)
    }

    /// The exact stick test (DESIGN §3.4) of every twist of `twists` for
    /// this pusher, grasp and grip, as `Scenario.sticks`.
    fn sticks<'py>(&self, py: Python<'py>, twists: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let (shape, rows) = arrays::twists(twists, "twists")?;
        let out = rows
            .iter()
            .map(|&t| motioncone_core::sticks(&self.grasp, &self.pusher, arrays::twist(t)))
            .collect();
        bools(py, out, &shape)
    }

    fn __repr__(&self) -> String {
        format!(
            "Cone(pusher={:?}, kind={:?}, grip={}, holds={})",
            self.name,
            self.kind,
            self.grasp.grip,
            if self.grasp.holds() { "True" } else { "False" }
        )
    }
}
