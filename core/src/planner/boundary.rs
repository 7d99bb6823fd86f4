//! `motionCone_push` on the exact motion cone, in wrench space (see
//! `push.rs`).
//!
//! The pusher must supply `w_push(v)` for the object to move with twist `v`
//! (DESIGN §3.4); one evaluation of the limit surface serves every pusher,
//! since `w_push` does not depend on the pusher. When `w_push(v)` lies in a
//! pusher's wrench cone `W_p` the twist sticks. Otherwise the closest
//! direction `e` of `W_p` to `w_push(v)` lies on its boundary, and
//! `WrenchSet::ray(e)` — one quadratic — is a twist exactly on the boundary
//! of the exact motion cone (§3.5: every boundary ray of the exact cone is
//! the image of a boundary direction of `W_p`). No polyhedral approximation
//! and no bisection: the result is exact by construction.
//!
//! The distance is measured in wrench coordinates `(f_x, f_z, m / L)`, the
//! dual of the planner's twist metric `(v_x, v_z, ω L)`, so forces and
//! moments weigh alike. The twist the planner uses is pulled a fraction of
//! the way from that boundary direction toward the axis of `W_p`, so that it
//! sticks with a margin (the cone moves with the finger during the step).

use super::feasibility::FEASIBLE_MARGIN;
use super::push::StepContext;
use crate::cone_hull::Mat3;
use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::kinematics::Pose;
use crate::spatial::{Twist, Vec3, Wrench};
use crate::wrench_set::WrenchSet;

/// How far toward the axis of `W_p` a boundary direction is pulled, tried in
/// order: the first keeps a margin of a tenth of the axis' own margin at the
/// start of the step (the margin of the blend is at least `t` times the
/// axis'); the later ones, taken only when the end of the step would slip,
/// repair it further in.
pub(super) const PULLS: [f64; 3] = [0.1, 0.35, 0.7];

impl StepContext<'_> {
    /// The closest direction of `W_p` (of `cone`) to the required wrench
    /// `w` in the metric `map`: a point on the boundary of `W_p`. `None` for
    /// a degenerate `w`.
    pub(super) fn closest_wrench(cone: &FrictionCone, w: &Vec3, map: &Mat3) -> Option<Vec3> {
        cone.hull().closest_direction(w, map)
    }

    /// The twist of the exact motion cone of `cone` whose pusher wrench is
    /// `e` (a closest direction, [`closest_wrench`](Self::closest_wrench))
    /// pulled by `pull` toward the axis of `W_p`: on the exact cone's
    /// boundary for `pull = 0`, just inside for a small pull. A unit
    /// direction in the scaled twist metric.
    pub(super) fn pulled_direction(
        &self,
        set: &WrenchSet,
        cone: &FrictionCone,
        e: &Vec3,
        pull: f64,
    ) -> Option<Vec3> {
        let e = e * (1.0 - pull) + cone.hull().axis() * pull;
        let ray = set.ray(Wrench(e))?;
        ray.twist.0.component_mul(&self.scale()).try_normalize(1e-300)
    }

    /// True when twist `v` from `from`, held for unit time, still sticks for
    /// `pusher` (with a margin) where the step ends: the finger has moved and
    /// the cone with it. One integration and one exact test (two when robust:
    /// `support.rs`).
    pub(super) fn sticks_at_end(&self, from: &Pose, pusher: usize, v: Twist) -> bool {
        let s = self.scenario;
        let end = from.integrate(v, 1.0, s.grasp.at, s.object.com);
        self.stick_margin(&self.support_at(&end), pusher, v) >= 2.0 * FEASIBLE_MARGIN
    }
}

/// The map from COM wrenches to the normalised limit-surface coordinates at
/// the contact, `z = H^{-1/2} J^{-T} w`: there `w_push(v) + w_g` is a point of
/// the unit sphere whose normal is the contact twist, so distances measure
/// twist directions (see the module docs).
pub(super) fn sphere_map(grasp: &Grasp) -> Mat3 {
    let d = grasp.jacobian.d;
    let jt_inv = Mat3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, d.y, -d.x, 1.0);
    Mat3::from_diagonal(&grasp.surface.h_inv().map(f64::sqrt)) * jt_inv
}
