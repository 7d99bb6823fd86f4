//! Landing a projected twist on the exact motion cone (see `push.rs`).
//!
//! The polyhedral projection is only an estimate: it can slip by the exact
//! test, or stick with room to spare toward the wanted twist. Bisection with
//! the exact test (40 ns) along great-circle arcs in the planner's scaled
//! twist metric finds the exact boundary instead, with a margin that holds
//! at both ends of the step.

use super::push::{FEASIBLE_MARGIN, StepContext};
use crate::curved::interior_rays;
use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::kinematics::Pose;
use crate::spatial::{Twist, Vec3};
use crate::stick::{stick_margin, sticks};
use crate::wrench_set::WrenchSet;

/// Stick margin a landed twist keeps, as a fraction of the margin of the
/// pusher's central ray. The cone moves with the finger during the step, so a
/// twist right on the boundary at the start could slip at the end. The margin
/// is a cosine in wrench space with mixed units (N and N·m), so a fixed value
/// would mean very different angles for different pushers; relative to the
/// central ray it means "a tenth of the way in" everywhere.
const LAND_MARGIN: f64 = 0.1;

/// Bisection steps along an arc: 2⁻⁸ of the arc, ~0.35° for a right angle.
const BISECTIONS: u32 = 8;

/// How a twist was landed on the exact cone.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Landing {
    /// The polyhedral projection stuck as it was.
    Projected,
    /// It slipped, and was first moved toward the central ray.
    Repaired,
}

/// The exact cone of one pusher for one step, as the planner's landing sees
/// it: a unit direction (scaled metric) `keeps` when the twist of that
/// direction and the step's size sticks with margin at least `min` both at
/// the start of the step and at its end, where the finger has moved.
struct Exact<'a> {
    ctx: &'a StepContext<'a>,
    from: Pose,
    start: &'a Grasp,
    cone: &'a FrictionCone,
    size: f64,
    min: f64,
}

impl Exact<'_> {
    fn keeps(&self, u: Vec3) -> bool {
        let s = self.ctx.scenario;
        let v = Twist((u * self.size).component_div(&self.ctx.scale()));
        if stick_margin(self.start, self.cone, v) < self.min {
            return false;
        }
        let end = self.from.integrate(v, 1.0, s.grasp.at, s.object.com);
        stick_margin(&s.grasp_at(&end, self.ctx.grip), self.cone, v) >= self.min
    }

    /// The point of the great-circle arc from unit `a` (which keeps the
    /// margin) toward unit `b` that is farthest from `a` and still keeps it,
    /// by bisection.
    fn farthest(&self, a: Vec3, b: Vec3) -> Vec3 {
        if self.keeps(b) {
            return b;
        }
        let at = |t: f64| (a * (1.0 - t) + b * t).normalize();
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (lo + hi);
            if self.keeps(at(mid)) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        at(lo)
    }
}

impl StepContext<'_> {
    /// Land the polyhedral projection `p` of unit wanted direction `w`
    /// (scaled metric, step length `size`) for pusher `pusher` on the exact
    /// cone: an anchor that keeps the margin — `p` itself, or else the point
    /// nearest `p` on the arc from the pusher's central ray (which sticks by
    /// construction) — then the point of the arc from the anchor toward `w`
    /// farthest along it that still keeps it. That lands on the exact
    /// boundary between the anchor and `w`, so it is never farther from `w`
    /// than the anchor, and it corrects the polyhedral cone's error in both
    /// directions (too strict and too loose). Returns the unit direction
    /// (scaled) and how it was found; `None` when the grasp cannot hold (no
    /// central ray) or the central ray itself does not keep the margin.
    pub(super) fn land(
        &self,
        from: &Pose,
        grasp: &Grasp,
        pusher: usize,
        p: Twist,
        w: Vec3,
        size: f64,
    ) -> Option<(Vec3, Landing)> {
        let scale = self.scale();
        let cone = &self.scenario.pushers[pusher].cone;
        let p_hat = p.0.component_mul(&scale).try_normalize(1e-300)?;
        let set = WrenchSet::new(grasp)?;
        let centre = interior_rays(&set, cone)?[0].component_mul(&scale).normalize();
        let m0 = stick_margin(grasp, cone, Twist(centre.component_div(&scale)));
        let exact = Exact {
            ctx: self,
            from: *from,
            start: grasp,
            cone,
            size,
            min: (LAND_MARGIN * m0).max(2.0 * FEASIBLE_MARGIN),
        };
        if !exact.keeps(centre) {
            return None;
        }
        // `farthest` returns `p` itself when it keeps the margin.
        let anchor = exact.farthest(centre, p_hat);
        let how = if sticks(grasp, cone, p) {
            Landing::Projected
        } else {
            Landing::Repaired
        };
        // Antipodal directions have no arc between them; keep the anchor.
        if anchor.dot(&w) < -1.0 + 1e-9 {
            return Some((anchor, how));
        }
        Some((exact.farthest(anchor, w), how))
    }
}
