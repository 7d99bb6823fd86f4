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
//! every member of the box (§3.7, `robust.rs`). When the run asks for
//! certain pushes (`PlannerConfig::certain`, §3.8) the margin of a push that
//! sticks is also `-1` unless sticking is its only outcome
//! (`outcome::is_certain`, at the nominal grasp or at both corners against
//! the lowest-friction cone). The feasibility grid, the propagation's inside
//! test, its projections and the finish all use these, so nominal, robust
//! and certain planning share every code path; on the nominal path the
//! arithmetic is the nominal test's, bit for bit.

use super::push::StepContext;
use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::kinematics::Pose;
use crate::outcome::{Contact, is_certain};
use crate::robust::RobustGrasp;
use crate::spatial::{Twist, Vec2, Wrench};
use crate::stick::STICK_TOL;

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
pub(super) enum Wrenches {
    /// At the nominal grasp.
    Nominal(Wrench),
    /// At the weak and at the strong corner.
    Robust([Wrench; 2]),
}

/// What a stick margin is taken of: the [`Wrenches`] of one twist and, when
/// the run asks for certain pushes (DESIGN §3.8), the support and the twist
/// the certainty test needs.
#[derive(Debug, Clone, Copy)]
pub(super) struct Required {
    /// `w_push(v)` per grasp.
    pub(super) wrenches: Wrenches,
    /// `Some((support, v))` when planning for certain pushes.
    certain: Option<(Support, Twist)>,
}

impl Support {
    /// The wrench(es) for twist `v`; `None` for a zero twist. `certain`:
    /// keep what the certainty test needs.
    #[inline(always)]
    pub(super) fn required(&self, v: Twist, certain: bool) -> Option<Required> {
        let wrenches = match self {
            Self::Nominal(g) => Wrenches::Nominal(g.required_wrench(v)?),
            Self::Robust(r) => Wrenches::Robust(r.required_wrenches(v)?),
        };
        Some(Required {
            wrenches,
            certain: certain.then_some((*self, v)),
        })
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
        match self.wrenches {
            Wrenches::Nominal(w) => w,
            Wrenches::Robust(w) => w[corner.min(1)],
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
        if self.certain {
            return self.support_at_finger(finger).required(v, true);
        }
        let wrenches = match &self.robust {
            None => Wrenches::Nominal(
                self.scenario
                    .grasp_with_finger_at(finger, self.grip)
                    .required_wrench(v)?,
            ),
            Some(r) => Wrenches::Robust(r.grasp_with_finger_at(finger, self.grip).required_wrenches(v)?),
        };
        Some(Required {
            wrenches,
            certain: None,
        })
    }

    /// The wrench(es) for twist `v` held by `support`, with what the
    /// certainty test needs when the run asks for it.
    #[inline(always)]
    pub(super) fn required(&self, support: &Support, v: Twist) -> Option<Required> {
        support.required(v, self.certain)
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
        let m = match &w.wrenches {
            Wrenches::Nominal(w) => self.scenario.pushers[pusher].friction_cone.margin(*w),
            Wrenches::Robust([a, b]) => {
                let cone = &self.low_cones[pusher];
                cone.margin(*a).min(cone.margin(*b))
            }
        };
        match &w.certain {
            Some((support, v)) if m >= -STICK_TOL && !self.certain_at(support, pusher, *v) => -1.0,
            _ => m,
        }
    }

    /// True when `v` held by `support` is certain for `pusher` (DESIGN
    /// §3.8): at the nominal grasp, or at both corner grasps against the
    /// pusher's lowest-friction cone.
    fn certain_at(&self, support: &Support, pusher: usize, v: Twist) -> bool {
        let contact = Contact::new(&self.scenario.pushers[pusher], self.scenario.object.com);
        match support {
            Support::Nominal(g) => is_certain(g, &contact, v),
            Support::Robust(r) => {
                let contact = contact.with_cone(&self.low_cones[pusher]);
                is_certain(&r.weak, &contact, v) && is_certain(&r.strong, &contact, v)
            }
        }
    }

    /// The stick margin of twist `v` for `pusher` held by `support`: `-1`
    /// for a zero twist, as `stick::stick_margin`.
    #[inline(always)]
    pub(super) fn stick_margin(&self, support: &Support, pusher: usize, v: Twist) -> f64 {
        match self.required(support, v) {
            Some(w) => self.margin(&w, pusher),
            None => -1.0,
        }
    }
}
