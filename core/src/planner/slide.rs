//! Steering along the part's outline: the wanted twist with the finger's
//! motion through the edges it is about to cross taken out.
//!
//! The finger patch must stay on the object (DESIGN §4). A wanted twist
//! toward a sample across a notch moves the finger straight at the edge of
//! its corridor, and any push along it, however well it sticks, ends where
//! the patch would leave. Near an edge (within a step of the patch touching
//! it) the finger's velocity on the object is projected onto the edge's
//! tangent when it points outward, as a motion planner slides along an
//! obstacle; the rotation rate is kept (DESIGN §4, step 2).

use super::push::StepContext;
use crate::kinematics::Pose;
use crate::spatial::{Twist, Vec2, perp};

impl StepContext<'_> {
    /// `wanted` from `q` with the finger's outward motion through every edge
    /// within a step of the patch removed (unchanged away from the outline,
    /// and on a table, where the patch may leave).
    pub(super) fn slide(&self, q: &Pose, wanted: Twist) -> Twist {
        let s = self.scenario;
        if !matches!(s.gravity.support(), crate::gravity::SupportKind::Fingers) {
            return wanted;
        }
        let poly = &s.object.polygon;
        let f = q.finger_on_object(s.grasp.at);
        let u = f - s.object.com;
        let w = wanted.angular();
        // The finger seen from the object moves with u̇ = −v_lin − ω perp(u).
        let mut fdot = -wanted.linear() - perp(u) * w;
        let near = s.grasp.patch_radius + self.step;
        let mut changed = false;
        for i in 0..poly.edge_count() {
            let (a, b) = poly.edge(i);
            let ab = b - a;
            let t = ((f - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            if (a + ab * t - f).norm() > near {
                continue;
            }
            let n = poly.inward_normal(i);
            let out = fdot.dot(&n);
            if out < 0.0 {
                fdot -= n * out;
                changed = true;
            }
        }
        if !changed {
            return wanted;
        }
        let lin: Vec2 = -fdot - perp(u) * w;
        Twist::new(lin.x, lin.y, w)
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the rotation rate is kept bit for bit
mod tests {
    use super::*;
    use crate::planner::feasibility::FeasibilityMemo;
    use crate::planner::tree::Metric;
    use crate::scenario::shipped as scenario;

    /// The finger's velocity on the object under `v` from `q`.
    fn finger_velocity(s: &crate::Scenario, q: &Pose, v: Twist) -> Vec2 {
        let u = q.finger_on_object(s.grasp.at) - s.object.com;
        -v.linear() - perp(u) * v.angular()
    }

    /// On the Z bracket's lower bar (the finger 3 mm from its top edge at
    /// z = −11 mm), a twist that moves the finger up and right keeps its
    /// rightward part and its rotation; the upward part, which would carry
    /// the patch off, goes. Away from the outline nothing changes.
    #[test]
    fn a_wanted_twist_slides_along_the_edge_it_would_cross() {
        let s = scenario("z-bracket-route.toml");
        let memo = FeasibilityMemo::default();
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        let ctx = StepContext::new(&s, s.grasp.force, metric, 0.002, &memo);
        // The finger starts at [−33, −18] mm; q = (0, −4 mm, 0) puts it at
        // [−33, −14] mm, 3 mm below the top edge (the patch is 4 mm).
        let q = Pose::new(0.0, -0.004, 0.0);
        let finger = q.finger_on_object(s.grasp.at);
        assert!((finger - Vec2::new(-0.033, -0.014)).norm() < 1e-12);
        // Seen from the object the finger moves by −v: this twist moves it
        // right (+x) and up (+z), and turns a little.
        let v = Twist::new(-0.01, -0.01, 0.05);
        let before = finger_velocity(&s, &q, v);
        assert!(before.y > 0.0, "the finger moves up, toward the edge");
        let slid = ctx.slide(&q, v);
        let after = finger_velocity(&s, &q, slid);
        assert!(after.y.abs() < 1e-12, "no motion through the edge: {after:?}");
        assert!((after.x - before.x).abs() < 1e-12, "the motion along it is kept");
        assert_eq!(slid.angular(), v.angular());
        // Moving away from the edge (down) is left alone, as is any twist
        // with the finger in the middle of the bar's corridor.
        let away = Twist::new(-0.01, 0.01, 0.0);
        assert_eq!(ctx.slide(&q, away), away);
        assert_eq!(ctx.slide(&Pose::new(0.0, 0.0, 0.0), v), v);
    }

    /// On a table the patch may leave the outline, so nothing slides.
    #[test]
    fn on_a_table_nothing_slides() {
        let mut s = scenario("z-bracket-route.toml");
        s.gravity.plane = crate::gravity::PlaneCase::Horizontal;
        let memo = FeasibilityMemo::default();
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        let ctx = StepContext::new(&s, s.grasp.force, metric, 0.002, &memo);
        let q = Pose::new(0.0, -0.004, 0.0);
        for v in [Twist::new(-0.01, -0.01, 0.05), Twist::new(0.0, -0.3, 1.0)] {
            assert_eq!(ctx.slide(&q, v), v);
        }
    }
}
