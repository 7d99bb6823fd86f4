//! What the closed loop reads and what it answers (DESIGN §4.1): an
//! [`Observation`] of the object in the grasp, and the [`Command`] the
//! robot follows until the next one. SI inside, as the rest of the core;
//! [`Observation::from_mm_deg`] and [`Command::twist_mm_deg`] are the edge.

use crate::kinematics::Pose;
use crate::spatial::Twist;

/// A measured pose of the object in the grasp (DESIGN §3.6) at a time: what
/// a camera or a tactile sensor gives, noise included.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Observation {
    /// The measured configuration `(X, Z, θ)` (m, m, rad).
    pub pose: Pose,
    /// When it was measured (s), on any clock that does not run backwards.
    pub t: f64,
}

impl Observation {
    /// From the paper's units: `X`, `Z` in mm, `θ` in degrees, `t` in s.
    pub fn from_mm_deg(x_mm: f64, z_mm: f64, theta_deg: f64, t: f64) -> Self {
        Self {
            pose: Pose::from_mm_deg(x_mm, z_mm, theta_deg),
            t,
        }
    }
}

/// What to do until the next observation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// The pusher (index into the scenario's pushers) to push against;
    /// `None` when the task is done or the controller has given up
    /// ([`Controller::gave_up`](super::Controller::gave_up)).
    pub pusher: Option<usize>,
    /// The twist to follow: the object's twist relative to the gripper if
    /// the push sticks (at the COM, object axes, SI), the planner's edge
    /// twist (DESIGN §4). The gripper moves with its inverse (§6.6). Zero
    /// when `pusher` is `None`.
    pub twist: Twist,
    /// How long to follow it before the next observation (s); 0 when
    /// `pusher` is `None`.
    pub duration: f64,
    /// True when the object is within the task's tolerance of the goal at
    /// the end of a plan: nothing more to do.
    pub done: bool,
}

impl Command {
    /// Nothing to do: `done`, or given up when not.
    pub(super) fn stop(done: bool) -> Self {
        Self {
            pusher: None,
            twist: Twist::default(),
            duration: 0.0,
            done,
        }
    }

    /// The twist in (mm/s, mm/s, deg/s).
    pub fn twist_mm_deg(&self) -> [f64; 3] {
        self.twist.to_mm_deg()
    }
}

/// Why an observation was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// A pose component or the time is not a finite number.
    #[error("observation: {0} is not a finite number")]
    NotFinite(&'static str),
    /// The time went backwards.
    #[error("observation: t = {t} s is before the previous observation's {previous} s")]
    Backwards {
        /// This observation's time (s).
        t: f64,
        /// The previous one's (s).
        previous: f64,
    },
}

impl Observation {
    /// Refuse a non-finite pose or time.
    pub(super) fn check(&self) -> Result<(), ControlError> {
        let named = [
            ("X", self.pose.x),
            ("Z", self.pose.z),
            ("θ", self.pose.theta),
            ("t", self.t),
        ];
        match named.iter().find(|(_, x)| !x.is_finite()) {
            Some((name, _)) => Err(ControlError::NotFinite(name)),
            None => Ok(()),
        }
    }
}
