//! Why the polyhedral cone disagrees with the exact cone, where it does
//! (DESIGN §3.5, "Where the polyhedral cone fails"). The viewer says it in
//! words beside the slice; this module decides which of three shapes of
//! the exact cone is to blame, from the cones themselves.

use crate::curved::CurvedCone;
use crate::face_bend::FaceBend;
use crate::kinematics::Pose;
use crate::motion_cone::MotionCone;
use crate::scenario::Scenario;
use crate::spatial::{Twist, Vec3};
use crate::wrench_set::WrenchSet;

/// Edges within this angle (rad) of one line through the origin count as
/// lying on it: their flat faces then enclose only a thin wedge.
pub const ON_ONE_LINE: f64 = 15.0 * std::f64::consts::PI / 180.0;

/// What shape of the exact cone makes its polyhedral cone wrong.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GapCause {
    /// The edges surround the origin: no pointed cone has them as edges, so
    /// the polyhedral cone is the loop of flat sectors between neighbouring
    /// edges ([`MotionCone::is_convex`] is false).
    Folded,
    /// The edges lie almost on one line through the origin (in nearly
    /// opposite pairs): the flat faces through them enclose only a thin
    /// wedge, while the exact faces between opposite edges each turn
    /// through about half a turn of directions.
    OnOneLine {
        /// The largest angle (rad) of an edge from that line.
        spread: f64,
    },
    /// The faces bend away from the flat faces through the same edges.
    Curved {
        /// The largest bend (rad), [`FaceBend::max`] over the faces.
        bend: f64,
        /// True when the largest bend is outward: the exact cone is a
        /// curved fan wider than the hull of its edges there.
        outward: bool,
    },
}

fn dir(v: Twist, length: f64) -> Option<Vec3> {
    Vec3::new(v.0.x, v.0.y, v.0.z * length).try_normalize(0.0)
}

/// The largest angle (rad) of a unit direction of `dirs` from the line
/// through the origin that fits them best (the principal axis of `Σ d dᵀ`,
/// sign-blind); `None` for fewer than two.
fn line_spread(dirs: &[Vec3]) -> Option<f64> {
    if dirs.len() < 2 {
        return None;
    }
    let m: nalgebra::Matrix3<f64> = dirs.iter().map(|d| d * d.transpose()).sum();
    let eig = m.symmetric_eigen();
    let k = eig.eigenvalues.imax();
    let axis: Vec3 = eig.eigenvectors.column(k).into_owned();
    dirs.iter()
        .map(|d| d.cross(&axis).norm().clamp(0.0, 1.0).asin())
        .max_by(f64::total_cmp)
}

/// Which shape of the exact cone `curved` its polyhedral cone `poly` fails
/// on, in the view's metric (`length` scales ω, m).
pub fn cause(poly: &MotionCone, curved: &CurvedCone, length: f64) -> GapCause {
    if !poly.is_convex() {
        return GapCause::Folded;
    }
    let dirs: Vec<Vec3> = poly.edges().iter().filter_map(|e| dir(*e, length)).collect();
    if let Some(spread) = line_spread(&dirs).filter(|s| *s < ON_ONE_LINE) {
        return GapCause::OnOneLine { spread };
    }
    let (mut bend, mut outward) = (0.0, true);
    for b in FaceBend::of_cone(curved, length).iter().flatten() {
        for p in &b.profile {
            if p[1].abs() > bend {
                (bend, outward) = (p[1].abs(), p[1] > 0.0);
            }
        }
    }
    GapCause::Curved { bend, outward }
}

/// The grip (N per finger) nearest `grip` at which pusher `pusher`'s
/// polyhedral cone at `pose` switches between the edges' hull and the
/// folded loop of sectors ([`GapCause::Folded`]), searched between the
/// grip that holds the object and twice `grip`: 48 even steps, then
/// bisection to 0.01 %. `None` when it does not switch there. The switch
/// is a real change of the polyhedral cone (a small tilt of nearly
/// opposite edges moves their hull past a half-space), not of the exact
/// cone, and it makes the disagreement jump.
pub fn fold_switch(scenario: &Scenario, pose: &Pose, pusher: usize, grip: f64) -> Option<f64> {
    let cone = &scenario.pushers.get(pusher)?.friction_cone;
    let folded = |n: f64| {
        let grasp = scenario.grasp_at(pose, n);
        WrenchSet::new(&grasp).and_then(|set| MotionCone::polyhedral(&set, cone).ok().map(|c| !c.is_convex()))
    };
    let lo = scenario.grasp_at(pose, grip).min_grip_to_hold() * 1.001;
    let hi = 2.0 * grip;
    if !(lo.is_finite() && lo < hi) {
        return None;
    }
    const STEPS: usize = 48;
    let grips: Vec<f64> = (0..=STEPS)
        .map(|k| lo + (hi - lo) * k as f64 / STEPS as f64)
        .collect();
    let states: Vec<Option<bool>> = grips.iter().map(|&n| folded(n)).collect();
    let (mut a, mut b) = grips
        .windows(2)
        .zip(states.windows(2))
        .filter(|(_, s)| s[0].is_some() && s[1].is_some() && s[0] != s[1])
        .map(|(g, _)| (g[0], g[1]))
        .min_by(|x, y| (x.0 - grip).abs().total_cmp(&(y.0 - grip).abs()))?;
    let at_a = folded(a);
    while b - a > 1e-4 * b {
        let m = 0.5 * (a + b);
        if folded(m) == at_a {
            a = m;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    fn cause_of(file: &str, text: &str, pusher: &str, grip: f64) -> GapCause {
        let s = Scenario::from_toml(text, file).unwrap();
        let grasp = s.grasp_at(&s.task.start, grip);
        let set = WrenchSet::new(&grasp).unwrap();
        let p = &s.pusher(pusher).unwrap().friction_cone;
        let poly = MotionCone::polyhedral(&set, p).unwrap();
        let curved = CurvedCone::new(&set, p, 64);
        cause(&poly, &curved, s.object.characteristic_length())
    }

    const T: &str = include_str!("../../assets/scenarios/t-shape-regrasp.toml");

    /// The T's `left` at 25 N: its four edges are two nearly opposite pairs
    /// on one line, which is why its polyhedral cone all but misses the
    /// exact one.
    #[test]
    fn the_t_s_left_cone_has_nearly_opposite_edges() {
        match cause_of("t.toml", T, "left", 25.0) {
            GapCause::OnOneLine { spread } => assert!(spread.to_degrees() < 2.0, "{spread}"),
            other => panic!("{other:?}"),
        }
    }

    /// The T's `bottom` between 11 and 12 N: the edges' hull stops being a
    /// pointed cone below, so the polyhedral cone there is the folded loop.
    #[test]
    fn the_t_s_bottom_cone_folds_between_11_and_12_newtons() {
        assert_eq!(cause_of("t.toml", T, "bottom", 11.0), GapCause::Folded);
        assert!(matches!(
            cause_of("t.toml", T, "bottom", 12.0),
            GapCause::OnOneLine { .. }
        ));
        let s = Scenario::from_toml(T, "t.toml").unwrap();
        let bottom = s.pushers.iter().position(|p| p.name == "bottom").unwrap();
        let n = fold_switch(&s, &s.task.start, bottom, 12.0).unwrap();
        assert!(n > 11.0 && n < 12.0, "{n}");
        assert_eq!(cause_of("t.toml", T, "bottom", n * 0.999), GapCause::Folded);
        assert!(matches!(
            cause_of("t.toml", T, "bottom", n * 1.001),
            GapCause::OnOneLine { .. }
        ));
    }

    /// The T's `right` at 25 N: no fold, edges spread out (though one pair
    /// is 172° apart), faces that bend a little.
    #[test]
    fn the_t_s_right_cone_is_only_curved() {
        match cause_of("t.toml", T, "right", 25.0) {
            GapCause::Curved { bend, .. } => assert!(bend > 0.0 && bend.to_degrees() < 5.0, "{bend}"),
            other => panic!("{other:?}"),
        }
    }
}
