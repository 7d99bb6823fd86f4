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

use crate::region::StickRegion;
use glam::DVec3;
use motioncone_core::construction::Construction;
use motioncone_core::curved::CurvedCone;
use motioncone_core::grasp::Grasp;
use motioncone_core::gravity::SupportKind;
use motioncone_core::motion_cone::MotionCone;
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
    /// The exact cone as a sampled set of view directions, when the support
    /// alone cannot hold the object ([`GraspState::NeedsPusher`]).
    pub region: Option<StickRegion>,
    /// The paper's polyhedral cone.
    pub polyhedral: Option<MotionCone>,
    /// The gravity-free cone (the limit as grip → ∞, Theorem 1).
    pub gravity_free: Option<CurvedCone>,
    /// The wrench-space construction of the cone (Figs. 7–8).
    pub construction: Option<Construction>,
    /// The probe twist judged by this pusher; `None` for a zero probe or a
    /// lost grasp.
    pub probe: Option<ProbeResult>,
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
        let pushers = scenario
            .pushers
            .iter()
            .map(|p| {
                let cone = &p.friction_cone;
                let polyhedral = set.as_ref().and_then(|s| MotionCone::polyhedral(s, cone).ok());
                let judged = (live && probe.norm() > 0.0).then(|| ProbeResult {
                    sticks: sticks(&grasp, cone, probe),
                    margin: stick_margin(&grasp, cone, probe),
                    in_polyhedral: polyhedral.as_ref().is_some_and(|c| c.contains(probe)),
                    interval: grip_interval(&grasp, cone, probe),
                });
                let region = (state == GraspState::NeedsPusher)
                    .then(|| StickRegion::sample(|d| sticks(&grasp, cone, view_twist(d, length))));
                PusherModel {
                    name: p.name.clone(),
                    curved: set.as_ref().map(|s| CurvedCone::new(s, cone, CURVED_SAMPLES)),
                    region,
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
        }
    }
}

/// The SI twist of a view direction `[Vx, Vz, ωy·L]` (the inverse of
/// `scenes::twist_dir` up to scale, which no verdict depends on).
pub fn view_twist(d: DVec3, length: f64) -> Twist {
    Twist::new(d.x, d.y, d.z / length)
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

    /// The T-shape with a 1 mm patch: the fingers alone cannot hold it.
    fn patch_1mm() -> Model {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        s.file.grasp.patch_radius = 1.0;
        s.model().expect("valid")
    }

    #[test]
    fn when_the_fingers_cannot_hold_a_pusher_s_cone_is_the_exact_set_of_sticking_twists() {
        let m = patch_1mm();
        assert_eq!(m.state, GraspState::NeedsPusher);
        let right = &m.pushers[1];
        assert_eq!(right.name, "right");
        let probe = right.probe.expect("judged");
        assert!(probe.sticks, "the default probe sticks for right at 25 N");
        let region = right.region.as_ref().expect("sampled");
        assert!(region.fraction > 0.01, "{}", region.fraction);
        // The rim is on the exact boundary: the core's margin is ~0 there.
        let p = &m.scenario.pushers[1].friction_cone;
        for d in region.rim.iter().flatten() {
            let margin = stick_margin(&m.grasp, p, view_twist(d.as_dvec3(), m.length));
            assert!(margin.abs() < 1e-4, "rim margin {margin}");
        }
        // The probe's direction is inside a filled piece of the set.
        let dir = crate::scenes::twist_dir(m.probe, m.length).expect("probe");
        let inside = |t: &[glam::Vec3; 3]| (0..3).all(|k| t[k].cross(t[(k + 1) % 3]).dot(dir) >= -1e-6);
        assert!(
            region.inside.iter().any(inside),
            "the sticking probe is drawn inside right's set"
        );
        // No polyhedral cone and no curved boundary exist here.
        assert!(
            m.pushers
                .iter()
                .all(|p| p.polyhedral.is_none() && p.curved.is_none())
        );
    }

    #[test]
    fn off_the_object_the_grasp_is_lost_and_nothing_is_judged() {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        s.pose = [15.0, 0.0, 30.0];
        let m = s.model().expect("valid");
        assert_eq!(m.state, GraspState::Lost);
        assert!(
            m.pushers
                .iter()
                .all(|p| p.curved.is_none() && p.region.is_none() && p.probe.is_none())
        );
    }

    #[test]
    fn on_a_horizontal_table_the_exact_cone_is_the_gravity_free_cone() {
        let (name, text) = SCENARIOS[0];
        let mut s = Settings::from_toml(text, name).expect("loads");
        crate::ui::controls::set_plane(&mut s, "horizontal");
        let m = s.model().expect("valid");
        assert_eq!((m.state, m.weight), (GraspState::Holds, 0.0));
        for p in &m.pushers {
            let (exact, free) = (
                p.curved.as_ref().expect("exact"),
                p.gravity_free.as_ref().expect("free"),
            );
            assert_eq!(exact.faces.len(), free.faces.len());
            for (a, b) in exact.faces.iter().zip(&free.faces) {
                assert_eq!(
                    a.len(),
                    b.len(),
                    "{}: the wire is drawn through the same rays",
                    p.name
                );
                for (x, y) in a.iter().zip(b) {
                    assert!((x.twist.0 - y.twist.0).norm() < 1e-9);
                }
            }
        }
    }

    #[test]
    fn every_control_recomputes_the_probe_s_verdict() {
        let (name, text) = SCENARIOS[0];
        let base = Settings::from_toml(text, name).expect("loads");
        // A probe that turns as well as slides, so the patch radius matters
        // (a pure translation does not turn the patch).
        let judged = |s: &Settings| -> Vec<(f64, Option<GripInterval>)> {
            let mut s = s.clone();
            s.probe = [-10.0, 5.0, 20.0];
            let m = s.model().expect("valid");
            m.pushers
                .iter()
                .map(|p| p.probe.map(|r| (r.margin, r.interval)).expect("judged"))
                .collect()
        };
        let before = judged(&base);
        type Edit = fn(&mut Settings);
        let edits: [(&str, Edit); 9] = [
            ("grip", |s| s.grip = 12.0),
            ("finger friction", |s| s.file.grasp.friction = 0.3),
            ("patch radius", |s| s.file.grasp.patch_radius = 2.0),
            ("mass", |s| s.file.object.mass = 200.0),
            ("pusher friction", |s| s.file.pusher[1].friction = 0.3),
            ("plane", |s| crate::ui::controls::set_plane(s, "tilted")),
            ("pose", |s| s.pose = [3.0, -2.0, 5.0]),
            ("probe", |s| s.probe = [-10.0, 4.0, 0.0]),
            ("mass again", |s| s.file.object.mass = 20.0),
        ];
        for (what, edit) in edits {
            let mut s = base.clone();
            edit(&mut s);
            let after = if what == "probe" {
                let m = s.model().expect("valid");
                m.pushers
                    .iter()
                    .map(|p| p.probe.map(|r| (r.margin, r.interval)).expect("judged"))
                    .collect()
            } else {
                judged(&s)
            };
            assert_ne!(before, after, "{what} changed nothing in the probe table");
        }
    }

    #[test]
    fn a_row_that_sticks_has_a_grip_interval_holding_the_grip_shown() {
        // The probe table never says "no grip" beside "sticks" (fingers).
        for (name, text) in SCENARIOS {
            let mut s = Settings::from_toml(text, name).expect("loads");
            for probe in [
                [-10.0, 5.0, 0.0],
                [5.0, 0.0, 10.0],
                [0.0, 5.0, -20.0],
                [10.0, -2.0, 0.0],
            ] {
                s.probe = probe;
                let m = s.model().expect("valid");
                for p in &m.pushers {
                    let r = p.probe.expect("judged");
                    if r.sticks {
                        let iv = r
                            .interval
                            .unwrap_or_else(|| panic!("{name} {probe:?} {}", p.name));
                        assert!(iv.min <= m.grip + 1e-9 && iv.max.is_none_or(|hi| m.grip <= hi + 1e-9));
                    }
                }
            }
        }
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
