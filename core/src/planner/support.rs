//! The one stick test every part of the planner goes through, nominal or
//! robust (DESIGN §3.4, §3.7, §4).
//!
//! A [`Support`] is what holds the object at one finger position: the
//! nominal grasp, or — when the run plans robustly — the two corner grasps
//! of the box ([`RobustGrasp`]). [`Support::required`] gives the wrench(es)
//! a pusher must supply for a twist, and [`StepContext::margin`] their stick
//! margin against a pusher: the nominal margin against the pusher's `W_p`,
//! or the smaller of the two corners' margins against its lowest-friction
//! `W_p(μ_p (1 − f))`, which is `≥ −STICK_TOL` iff the twist sticks for
//! every member of the box (§3.7, `robust.rs`). The feasibility grid, the
//! propagation's inside test, its projections and the finish all use these,
//! so nominal and robust planning share every code path; on the nominal
//! path the arithmetic is the nominal test's, bit for bit.

use super::push::StepContext;
use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::kinematics::Pose;
use crate::robust::RobustGrasp;
use crate::spatial::{Twist, Vec2, Wrench};

/// What holds the object at one finger position.
#[derive(Debug, Clone, Copy)]
pub(super) enum Support {
    /// The nominal grasp.
    Nominal(Grasp),
    /// The box's weak and strong corner grasps.
    Robust(RobustGrasp),
}

/// The wrench(es) a pusher must supply for one twist (DESIGN §3.4
/// `w_push(v)`): one per grasp of the [`Support`].
#[derive(Debug, Clone, Copy)]
pub(super) enum Required {
    /// At the nominal grasp.
    Nominal(Wrench),
    /// At the weak and at the strong corner.
    Robust([Wrench; 2]),
}

impl Support {
    /// The wrench(es) for twist `v`; `None` for a zero twist.
    #[inline(always)]
    pub(super) fn required(&self, v: Twist) -> Option<Required> {
        match self {
            Self::Nominal(g) => g.required_wrench(v).map(Required::Nominal),
            Self::Robust(r) => r.required_wrenches(v).map(Required::Robust),
        }
    }

    /// The grasps the projections of `motionCone_push` may work with: the
    /// nominal one, or the weak and the strong corner (`boundary.rs`).
    pub(super) fn grasps(&self) -> (&Grasp, Option<&Grasp>) {
        match self {
            Self::Nominal(g) => (g, None),
            Self::Robust(r) => (&r.weak, Some(&r.strong)),
        }
    }
}

impl Required {
    /// The wrench of grasp `corner` (0: the nominal grasp or the weak
    /// corner, 1: the strong corner; [`Support::grasps`]).
    pub(super) fn corner(&self, corner: usize) -> Wrench {
        match self {
            Self::Nominal(w) => *w,
            Self::Robust(w) => w[corner.min(1)],
        }
    }
}

impl StepContext<'_> {
    /// What holds the object with the finger centre at `finger` (object
    /// coordinates, m). No allocation.
    #[inline(always)]
    pub(super) fn support_at_finger(&self, finger: Vec2) -> Support {
        match &self.robust {
            None => Support::Nominal(self.scenario.grasp_with_finger_at(finger, self.grip)),
            Some(r) => Support::Robust(r.grasp_with_finger_at(finger, self.grip)),
        }
    }

    /// The wrench(es) for twist `v` with the finger centre at `finger`:
    /// [`support_at_finger`](Self::support_at_finger) then
    /// [`Support::required`], without building the [`Support`] (the walks'
    /// hot path: one per check point).
    #[inline(always)]
    pub(super) fn required_at_finger(&self, finger: Vec2, v: Twist) -> Option<Required> {
        match &self.robust {
            None => self
                .scenario
                .grasp_with_finger_at(finger, self.grip)
                .required_wrench(v)
                .map(Required::Nominal),
            Some(r) => r
                .grasp_with_finger_at(finger, self.grip)
                .required_wrenches(v)
                .map(Required::Robust),
        }
    }

    /// What holds the object at configuration `pose`.
    #[inline(always)]
    pub(super) fn support_at(&self, pose: &Pose) -> Support {
        self.support_at_finger(pose.finger_on_object(self.scenario.grasp.at))
    }

    /// The wrench cone pusher `pusher`'s twists are tested against: its
    /// `W_p`, or its lowest-friction `W_p(μ_p (1 − f))` when robust.
    #[inline(always)]
    pub(super) fn cone(&self, pusher: usize) -> &FrictionCone {
        match &self.robust {
            None => &self.scenario.pushers[pusher].friction_cone,
            Some(_) => &self.low_cones[pusher],
        }
    }

    /// The stick margin of `pusher` for the required wrench(es) `w` (a
    /// cosine; `≥ −STICK_TOL` sticks): nominal, or the smaller of the two
    /// corners' (DESIGN §3.7: the box sticks iff both corners do).
    #[inline(always)]
    pub(super) fn margin(&self, w: &Required, pusher: usize) -> f64 {
        // The cone follows from the variant of `w` (loop-invariant in the
        // walks, so the branch leaves the loop): the nominal path is the
        // nominal test's code and speed.
        match w {
            Required::Nominal(w) => self.scenario.pushers[pusher].friction_cone.margin(*w),
            Required::Robust([a, b]) => {
                let cone = &self.low_cones[pusher];
                cone.margin(*a).min(cone.margin(*b))
            }
        }
    }

    /// The stick margin of twist `v` for `pusher` held by `support`: `-1`
    /// for a zero twist, as `stick::stick_margin`.
    #[inline(always)]
    pub(super) fn stick_margin(&self, support: &Support, pusher: usize, v: Twist) -> f64 {
        match support.required(v) {
            Some(w) => self.margin(&w, pusher),
            None => -1.0,
        }
    }
}
