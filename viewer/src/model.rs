//! What the viewer shows, computed by the core from the user's settings.
//!
//! [`Settings`] is what the controls edit: the scenario *file* (in its own
//! units, mm/g/N/deg) plus the grip force, pose and probe twist. Every change
//! goes back through [`Scenario::from_file`], so the viewer accepts exactly
//! what `mcone` accepts and shows the same `field: reason` when it refuses.
//! [`Model::compute`] then asks the core for every cone, test and interval;
//! nothing here is mechanics.

use motioncone_core::construction::Construction;
use motioncone_core::curved::CurvedCone;
use motioncone_core::grasp::Grasp;
use motioncone_core::motion_cone::MotionCone;
use motioncone_core::scenario::ScenarioFile;
use motioncone_core::stick::{GripInterval, grip_interval, stick_margin, sticks};
use motioncone_core::units::twist_from_display;
use motioncone_core::{Pose, Scenario, ScenarioError, Twist, WrenchSet};

/// Rays per face of the curved cones (DESIGN §7's budget case).
pub const CURVED_SAMPLES: usize = 128;
/// Rays per face of the gravity-free cones: their faces are planar (the map
/// is linear without gravity), so a few rays draw them exactly.
const GRAVITY_FREE_SAMPLES: usize = 8;

/// Everything the controls change.
#[derive(Debug, Clone)]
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
}

impl Settings {
    /// Settings for scenario TOML `text` named `source`: its grip force and
    /// start pose, and a probe sliding the object left and up in the grasp —
    /// on the T-shape, a push by `right` that sticks at the file's 25 N but
    /// slips below 7.9 N, which is the lesson of the grip slider.
    pub fn from_toml(text: &str, source: &str) -> Result<Self, ScenarioError> {
        let scenario = Scenario::from_toml(text, source)?;
        let file: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError {
            file: source.to_string(),
            field: "-".into(),
            reason: e.message().to_string(),
        })?;
        Ok(Self {
            source: source.to_string(),
            file,
            grip: scenario.grasp.force,
            pose: scenario.task.start.to_display(),
            probe: [-10.0, 5.0, 0.0],
        })
    }

    /// The validated scenario these settings describe.
    pub fn scenario(&self) -> Result<Scenario, ScenarioError> {
        Scenario::from_file(&self.file, &self.source)
    }

    /// The model at these settings' own pose and probe.
    pub fn model(&self) -> Result<Model, ScenarioError> {
        Ok(Model::compute(
            self.scenario()?,
            Pose::from_display(self.pose),
            self.grip,
            self.probe,
        ))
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
}

/// One pusher's cones and the probe's verdict.
#[derive(Debug, Clone)]
pub struct PusherModel {
    /// The pusher's name.
    pub name: String,
    /// Exact cone boundary; `None` when the grasp cannot hold the object.
    pub curved: Option<CurvedCone>,
    /// The paper's polyhedral cone.
    pub polyhedral: Option<MotionCone>,
    /// The gravity-free cone (the limit as grip → ∞, Theorem 1).
    pub gravity_free: Option<CurvedCone>,
    /// The wrench-space construction of the cone (Figs. 7–8).
    pub construction: Option<Construction>,
    /// The probe twist judged by this pusher.
    pub probe: Option<ProbeResult>,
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
    /// The support holds the object against its weight.
    pub holds: bool,
    /// Smallest grip force that holds it (N per finger).
    pub min_grip: f64,
    /// The finger patch lies wholly on the object.
    pub on_object: bool,
    /// Characteristic length (m) that scales ω in the views.
    pub length: f64,
    /// The probe twist, SI.
    pub probe: Twist,
    /// Per pusher, file order.
    pub pushers: Vec<PusherModel>,
}

impl Model {
    /// Ask the core for everything the views need.
    pub fn compute(scenario: Scenario, pose: Pose, grip: f64, probe: [f64; 3]) -> Self {
        let grasp = scenario.grasp_at(&pose, grip);
        let set = WrenchSet::new(&grasp);
        let free = WrenchSet::new(&grasp.without_gravity());
        let probe = twist_from_display(probe);
        let pushers = scenario
            .pushers
            .iter()
            .map(|p| {
                let cone = &p.friction_cone;
                let polyhedral = set.as_ref().and_then(|s| MotionCone::polyhedral(s, cone).ok());
                let judged = (probe.norm() > 0.0).then(|| ProbeResult {
                    sticks: sticks(&grasp, cone, probe),
                    margin: stick_margin(&grasp, cone, probe),
                    in_polyhedral: polyhedral.as_ref().is_some_and(|c| c.contains(probe)),
                    interval: grip_interval(&grasp, cone, probe),
                });
                PusherModel {
                    name: p.name.clone(),
                    curved: set.as_ref().map(|s| CurvedCone::new(s, cone, CURVED_SAMPLES)),
                    polyhedral,
                    gravity_free: free
                        .as_ref()
                        .map(|s| CurvedCone::new(s, cone, GRAVITY_FREE_SAMPLES)),
                    construction: set
                        .as_ref()
                        .map(|s| Construction::new(s, cone, CURVED_SAMPLES / 2)),
                    probe: judged,
                }
            })
            .collect();
        Self {
            holds: grasp.holds(),
            min_grip: grasp.min_grip_to_hold(),
            on_object: scenario.grasp_maintained(&pose),
            length: scenario.object.characteristic_length(),
            pose,
            grasp,
            probe,
            pushers,
            scenario,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assets::SCENARIOS;

    fn model(grip: f64) -> Model {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        s.grip = grip;
        s.model().expect("valid")
    }

    #[test]
    fn the_default_scenario_has_every_cone() {
        let m = model(25.0);
        assert!(m.holds && m.on_object);
        assert_eq!(m.pushers.len(), 3);
        for p in &m.pushers {
            let curved = p.curved.as_ref().expect("curved");
            assert!(curved.faces.iter().all(|f| f.len() == CURVED_SAMPLES));
            assert!(p.polyhedral.is_some() && p.gravity_free.is_some() && p.construction.is_some());
            assert!(p.probe.is_some());
        }
    }

    #[test]
    fn a_grip_too_light_to_hold_has_no_cones_and_says_what_would() {
        let m = model(1.0);
        assert!(!m.holds);
        assert!(m.min_grip > 1.0 && m.min_grip < 25.0, "{}", m.min_grip);
        assert!(
            m.pushers
                .iter()
                .all(|p| p.curved.is_none() && p.polyhedral.is_none())
        );
        // Without gravity there is always a cone.
        assert!(m.pushers.iter().all(|p| p.gravity_free.is_some()));
    }

    #[test]
    fn edited_settings_are_validated_by_the_core() {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        s.file.grasp.friction = -1.0;
        let e = s.scenario().expect_err("negative friction");
        assert_eq!(e.field, "grasp.friction");
    }
}
