//! A scenario with its parameters scaled (the estimate's, or a hand-made
//! truth's), and an **ideal world** that moves the object exactly as the
//! outcome model of DESIGN §3.8 says at those parameters: what the closed
//! loop's tests and benchmark simulate against (DESIGN §4.1). A real
//! simulator (MuJoCo) or robot takes its place outside the core.

use super::observe::Command;
use crate::kinematics::Pose;
use crate::outcome::{Contact, Mode, outcomes};
use crate::robust::Factors;
use crate::scenario::{Scenario, ScenarioError};
use crate::spatial::Twist;

/// `scenario` with its finger (or table) friction, every pusher's friction,
/// the grip and the mass multiplied by `factors`, and its task starting at
/// `start`; validated as a file is (a start whose finger patch is off the
/// object is refused, naming `task.start`). The file's values stay bit for
/// bit where a factor is an exact 1.
pub fn scaled(scenario: &Scenario, factors: &Factors, start: &Pose) -> Result<Scenario, ScenarioError> {
    let mut file = scenario.file.clone();
    file.grasp.friction *= factors.finger_friction;
    for p in &mut file.pusher {
        p.friction *= factors.pusher_friction;
    }
    file.object.mass *= factors.mass;
    if let Some(force) = &mut file.grasp.force {
        *force *= factors.grip;
    }
    file.task.start = Some(start.to_display());
    let mut s = Scenario::from_file(&file, &scenario.source)?;
    // The start in SI exactly as given, not through mm and back.
    s.task.start = *start;
    Ok(s)
}

/// How finely [`IdealWorld::follow`] re-enumerates the outcomes as the
/// finger moves on the object: at most this much travel (m) per sub-step.
const SUBSTEP: f64 = 1e-4;

/// The object in a world that obeys the outcome model at the true
/// parameters: each command is followed in sub-steps, and in each the
/// object does the push's outcome at its current pose — stick when
/// sticking is consistent, else the first other outcome the enumeration
/// finds (deterministic); when none is consistent it stays in the fingers.
#[derive(Debug, Clone)]
pub struct IdealWorld {
    /// The scenario at the true parameters.
    pub truth: Scenario,
    /// The true pose of the object in the grasp.
    pub pose: Pose,
    /// The time (s).
    pub t: f64,
}

impl IdealWorld {
    /// A world at `scenario`'s parameters times `truth`, the object at the
    /// task's start.
    pub fn new(scenario: &Scenario, truth: &Factors) -> Result<Self, ScenarioError> {
        let truth = scaled(scenario, truth, &scenario.task.start)?;
        Ok(Self {
            pose: truth.task.start,
            truth,
            t: 0.0,
        })
    }

    /// Follow `command` for its duration; the modes that happened, in
    /// order, one per sub-step (`None` where no outcome was consistent).
    pub fn follow(&mut self, command: &Command) -> Vec<Option<Mode>> {
        let mut modes = Vec::new();
        let Some(pusher) = command.pusher else {
            return modes;
        };
        let s = &self.truth;
        let (at, com) = (s.grasp.at, s.object.com);
        let v = command.twist;
        let travel = v.linear().norm() + v.angular().abs() * s.object.characteristic_length();
        let n = ((travel * command.duration / SUBSTEP).ceil() as usize).max(1);
        let dt = command.duration / n as f64;
        let contact = Contact::new(&s.pushers[pusher], com);
        for _ in 0..n {
            let grasp = s.grasp_at(&self.pose, s.grasp.force);
            let found = outcomes(&grasp, &contact, v);
            let (mode, u) = match found.first() {
                Some(o) => (Some(o.mode), o.twist),
                None => (None, Twist::default()),
            };
            self.pose = self.pose.integrate(u, dt, at, com);
            modes.push(mode);
        }
        self.t += command.duration;
        modes
    }
}
