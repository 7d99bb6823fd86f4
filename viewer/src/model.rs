//! What the viewer shows, computed by the core from the user's settings.
//!
//! [`Settings`] is what the controls edit: the scenario *file* (in its own
//! units, mm/g/N/deg) plus the grip force, pose and probe twist. Every change
//! goes back through [`Scenario::from_file`], so the viewer accepts exactly
//! what `mcone` accepts and shows the same `field: reason` when it refuses.
//! [`Model::compute`] then asks the core for every cone, test and interval;
//! nothing here is mechanics. [`GraspState`] is the one answer to "what
//! holds the object here" that every view's text is written from
//! (`crate::verdict`), so banner, table, picture and status cannot disagree.
//! With a parameter box (the file's `[uncertainty]`, DESIGN §3.7, §5.8) it
//! also asks the core's robust queries (`RobustScenario`, `RobustGrasp`,
//! `RobustCone`) for each pusher's robust cone and the probe's robust verdict.

use crate::region::StickRegion;
use glam::DVec3;
use motioncone_core::construction::Construction;
use motioncone_core::curved::CurvedCone;
use motioncone_core::face_bend::FaceBend;
use motioncone_core::grasp::Grasp;
use motioncone_core::gravity::SupportKind;
use motioncone_core::motion_cone::MotionCone;
use motioncone_core::outcome::{self, Contact, Outcome};
use motioncone_core::robust::{RobustCone, RobustScenario, Uncertainty};
use motioncone_core::scenario::ScenarioFile;
use motioncone_core::stick::{GripInterval, grip_interval, stick_margin, sticks};
use motioncone_core::units::twist_from_display;
use motioncone_core::{Pose, Scenario, ScenarioError, Twist, WrenchSet};

/// Rays per face of the curved cones (DESIGN §7's budget case).
pub const CURVED_SAMPLES: usize = 128;
/// Rays per face of the gravity-free cones. Their faces are planar (the map
/// is linear without gravity), but evenly spaced wrench directions can turn
/// the twist by most of a face's angle between two neighbours, so a few
/// rays would cut chords through the cone; the same rays as the exact cone
/// make the two coincide wherever they should (no weight in the plane).
const GRAVITY_FREE_SAMPLES: usize = CURVED_SAMPLES;

/// Everything the controls change.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    /// Where the scenario came from (file name), for messages.
    pub source: String,
    /// The scenario as written, edited by the controls.
    pub file: ScenarioFile,
    /// Grip force per finger (N).
    pub grip: f64,
    /// Configuration in the grasp: X mm, Z mm, θ deg.
    pub pose: [f64; 3],
    /// Probe twist: Vx mm/s, Vz mm/s, ωy deg/s (object axes, at the COM).
    pub probe: [f64; 3],
    /// The ωy (deg/s) of the twist view's 2D slice ([`Slice`]).
    pub slice_omega: f64,
}

impl Settings {
    /// Settings for scenario TOML `text` named `source`: its grip force and
    /// start pose, and a probe sliding the object left and up in the grasp —
    /// on the T-shape, a push by `right` that sticks at the file's 25 N but
    /// slips below 7.9 N, which is the lesson of the grip slider.
    pub fn from_toml(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let scenario = Scenario::from_toml(text, source)?;
        Ok(Self {
            source: source.to_string(),
            file: scenario.file.clone(),
            grip: scenario.grasp.force,
            pose: scenario.task.start.to_display(),
            probe: [-10.0, 5.0, 0.0],
            slice_omega: 0.0,
        })
    }

    /// The validated scenario these settings describe.
    pub fn scenario(&self) -> Result<Scenario, ScenarioError> {
        Scenario::from_file(&self.file, &self.source)
    }

    /// The scenario file as edited, at the grip shown (what *Save as TOML*
    /// writes and a link's `toml=` carries). On a table the weight presses
    /// and the file has no grip to set.
    pub fn to_file(&self) -> ScenarioFile {
        let mut f = self.file.clone();
        if f.grasp.force.is_some() {
            f.grasp.force = Some(self.grip);
        }
        f
    }

    /// Whether `file` is [`Self::to_file`]'s, without copying the outline
    /// (the title asks every frame, and an outline may have 100 000
    /// vertices). Destructured whole, so a new field cannot be missed.
    pub fn writes(&self, file: &ScenarioFile) -> bool {
        let ScenarioFile {
            object,
            grasp,
            gravity,
            pusher,
            task,
            uncertainty,
        } = file;
        let force = self.file.grasp.force.map(|_| self.grip);
        *grasp
            == motioncone_core::scenario::file::GraspFile {
                force,
                ..self.file.grasp.clone()
            }
            && *object == self.file.object
            && *gravity == self.file.gravity
            && *pusher == self.file.pusher
            && *task == self.file.task
            && *uncertainty == self.file.uncertainty
    }

    /// The model at these settings' own pose and probe, with the slice at
    /// their ω.
    pub fn model(&self) -> Result<Model, ScenarioError> {
        Ok(Model::compute(
            self.scenario()?,
            Pose::from_display(self.pose),
            self.grip,
            self.probe,
        )
        .with_slice(self.slice_omega)
        .with_uncertain())
    }
}

/// The probe twist judged against one pusher.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProbeResult {
    /// Exact stick test (DESIGN §3.4).
    pub sticks: bool,
    /// Signed stick margin (≥ 0 sticks).
    pub margin: f64,
    /// Inside the polyhedral approximation.
    pub in_polyhedral: bool,
    /// Grip forces that would make it stick (Theorem 1); `None`: none do.
    pub interval: Option<GripInterval>,
    /// The robust stick test (`RobustGrasp::sticks`, DESIGN §3.7): does it
    /// stick for every member of the box? `None` without a box.
    pub robust: Option<bool>,
}

/// What holds the object at the configuration shown: the one fact every
/// view's text is derived from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GraspState {
    /// The finger patch is not wholly on the object: the grasp is lost, the
    /// friction model does not apply and a plan never goes here. No cone.
    Lost,
    /// The support (fingers or table) holds the object against its weight
    /// on its own; every cone has its exact boundary and polyhedral edges.
    Holds,
    /// The support alone cannot hold the object: it stays only while a
    /// pusher carries part of its weight. The exact test still accepts
    /// some twists; each cone is drawn as the sampled set
    /// ([`PusherModel::region`]), and no polyhedral cone exists.
    NeedsPusher,
}

/// One pusher's cones and the probe's verdict.
#[derive(Debug, Clone)]
pub struct PusherModel {
    /// The pusher's name.
    pub name: String,
    /// Exact cone boundary; `None` unless the support holds the object.
    pub curved: Option<CurvedCone>,
    /// Per face of the exact cone, how far it bends away from the flat face
    /// through its two edges (the core's `FaceBend`; empty without a cone).
    pub bends: Vec<Option<FaceBend>>,
    /// The exact cone as a sampled set of view directions, when the support
    /// alone cannot hold the object ([`GraspState::NeedsPusher`]).
    pub region: Option<StickRegion>,
    /// The paper's polyhedral cone.
    pub polyhedral: Option<MotionCone>,
    /// The gravity-free cone (the limit as grip → ∞, Theorem 1).
    pub gravity_free: Option<CurvedCone>,
    /// The wrench-space construction of the cone (Figs. 7–8).
    pub construction: Option<Construction>,
    /// The robust cone over the box (DESIGN §3.7): the intersection of the
    /// two corners' exact cones. `None` without a box, where the grasp is
    /// lost, or when the box's weak corner cannot hold the object.
    pub robust: Option<RobustCone>,
    /// The probe twist judged by this pusher; `None` for a zero probe or a
    /// lost grasp.
    pub probe: Option<ProbeResult>,
    /// Every consistent outcome of the probe's push by this pusher (the
    /// core's `outcome::outcomes`, DESIGN §3.8): stick first when it
    /// sticks; empty for a zero probe or a lost grasp.
    pub outcomes: Vec<Outcome>,
    /// The part of the exact cone where the push may stick but need not
    /// ([`Model::with_uncertain`]); `None` until asked for.
    pub uncertain: Option<Uncertain>,
}

impl PusherModel {
    /// True when some push by this pusher sticks: it has an exact cone, a
    /// non-empty sampled set, or the probe itself sticks.
    pub fn has_sticking_twists(&self) -> bool {
        self.curved.is_some()
            || self.region.as_ref().is_some_and(|r| !r.is_empty())
            || self.probe.is_some_and(|p| p.sticks)
    }
}

/// All the numbers one frame shows.
#[derive(Debug, Clone)]
pub struct Model {
    /// The validated scenario.
    pub scenario: Scenario,
    /// The configuration shown.
    pub pose: Pose,
    /// The support at that configuration.
    pub grasp: Grasp,
    /// What holds the object here.
    pub state: GraspState,
    /// Fingers or a table.
    pub support: SupportKind,
    /// The support holds the object against its weight on its own.
    pub holds: bool,
    /// Smallest grip force that holds it (N per finger; fingers only).
    pub min_grip: f64,
    /// The grip force shown (N per finger; on a table, the table's push).
    pub grip: f64,
    /// The weight's part in the plane of the push (N): what the support
    /// must resist.
    pub weight: f64,
    /// The finger patch lies wholly on the object.
    pub on_object: bool,
    /// Characteristic length (m) that scales ω in the views.
    pub length: f64,
    /// The probe twist, SI.
    pub probe: Twist,
    /// Per pusher, file order.
    pub pushers: Vec<PusherModel>,
    /// The scenario's parameter box when some half-width is non-zero
    /// (DESIGN §5.8); `None` when the parameters are taken as exact.
    pub uncertainty: Option<Uncertainty>,
    /// Whether the support holds the object for every member of the box
    /// (`RobustGrasp::holds`, its weak corner); `None` without a box.
    pub robust_holds: Option<bool>,
    /// The 2D slice of the cones at one ω ([`Model::with_slice`]); `None`
    /// until asked for (the Plan tab recomputes every frame and shows no
    /// slice) or where the grasp is lost.
    pub slice: Option<Slice>,
}

impl Model {
    /// Ask the core for everything the views need.
    pub fn compute(scenario: Scenario, pose: Pose, grip: f64, probe: [f64; 3]) -> Self {
        let grasp = scenario.grasp_at(&pose, grip);
        let on_object = scenario.grasp_maintained(&pose);
        let holds = grasp.holds();
        let state = match (on_object, holds) {
            (false, _) => GraspState::Lost,
            (true, true) => GraspState::Holds,
            (true, false) => GraspState::NeedsPusher,
        };
        // No cone where the grasp is lost: the limit surface of a whole
        // patch does not describe a patch hanging off the object.
        let live = state != GraspState::Lost;
        let set = WrenchSet::new(&grasp).filter(|_| live);
        let free = WrenchSet::new(&grasp.without_gravity()).filter(|_| live);
        let length = scenario.object.characteristic_length();
        let probe = twist_from_display(probe);
        // The box, if any: its lowest-friction pusher cones and the two
        // corner grasps at this pose, from the core.
        let uncertainty = scenario.uncertainty.filter(|u| !u.is_zero());
        let robust = uncertainty.and_then(|u| RobustScenario::new(&scenario, u).ok());
        let corners = robust.as_ref().map(|r| r.grasp_at(&pose, grip));
        let pushers = scenario
            .pushers
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let cone = &p.friction_cone;
                let polyhedral = set.as_ref().and_then(|s| MotionCone::polyhedral(s, cone).ok());
                let judged = (live && probe.norm() > 0.0).then(|| ProbeResult {
                    sticks: sticks(&grasp, cone, probe),
                    margin: stick_margin(&grasp, cone, probe),
                    in_polyhedral: polyhedral.as_ref().is_some_and(|c| c.contains(probe)),
                    interval: grip_interval(&grasp, cone, probe),
                    robust: (robust.as_ref().zip(corners)).map(|(r, g)| g.sticks(r.pusher_cone(i), probe)),
                });
                let outcomes = if judged.is_some() {
                    outcome::outcomes(&grasp, &Contact::new(p, scenario.object.com), probe)
                } else {
                    Vec::new()
                };
                let region = (state == GraspState::NeedsPusher)
                    .then(|| StickRegion::sample(|d| sticks(&grasp, cone, view_twist(d, length))));
                let curved = set.as_ref().map(|s| CurvedCone::new(s, cone, CURVED_SAMPLES));
                PusherModel {
                    name: p.name.clone(),
                    bends: curved
                        .as_ref()
                        .map(|c| FaceBend::of_cone_judged(c, length, |v| sticks(&grasp, cone, v)))
                        .unwrap_or_default(),
                    curved,
                    region,
                    polyhedral,
                    gravity_free: free
                        .as_ref()
                        .map(|s| CurvedCone::new(s, cone, GRAVITY_FREE_SAMPLES)),
                    construction: set
                        .as_ref()
                        .map(|s| Construction::new(s, cone, CURVED_SAMPLES / 2)),
                    robust: (robust.as_ref().zip(corners))
                        .filter(|_| live)
                        .and_then(|(r, g)| RobustCone::new(&g, r.pusher_cone(i), CURVED_SAMPLES)),
                    probe: judged,
                    outcomes,
                    uncertain: None,
                }
            })
            .collect();
        let robust_holds = corners.map(|g| g.holds());
        drop(robust);
        Self {
            uncertainty,
            robust_holds,
            state,
            support: scenario.gravity.support(),
            holds,
            min_grip: grasp.min_grip_to_hold(),
            grip: grasp.grip,
            weight: grasp.gravity.linear().norm(),
            on_object,
            length,
            pose,
            grasp,
            probe,
            pushers,
            scenario,
            slice: None,
        }
    }

    /// This model with its slice at ωy = `omega` deg/s ([`Slice::compute`]).
    pub fn with_slice(mut self, omega: f64) -> Self {
        self.slice = Slice::compute(&self, omega);
        self
    }
}

/// The SI twist of a view direction `[Vx, Vz, ωy·L]` (the inverse of
/// `scenes::twist_dir` up to scale, which no verdict depends on).
pub fn view_twist(d: DVec3, length: f64) -> Twist {
    Twist::new(d.x, d.y, d.z / length)
}

mod slice;
mod uncertain;
pub use slice::{GAP_SHARE, SLICE_EXTENT, SLICE_GRID, Slice, SliceCells};
pub use uncertain::Uncertain;

#[cfg(test)]
mod tests;

/// The default scenario's settings (the T-shape, `SCENARIOS[0]`): what the
/// unit tests edit and check.
#[cfg(test)]
pub(crate) fn t_shape() -> Settings {
    let (name, text) = crate::assets::SCENARIOS[0];
    Settings::from_toml(text, name).expect("the shipped T loads")
}
