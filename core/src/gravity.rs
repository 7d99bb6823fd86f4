//! Gravity in the plane of motion and the support it implies, DESIGN §3.3.
//!
//! The paper's Fig. 3 shows four settings; all are one model — a limit-surface
//! support plus a constant in-plane gravity wrench at the COM:
//!
//! | case | support | in-plane gravity |
//! |---|---|---|
//! | (a) horizontal table | table under the COM, `N = m g` | 0 |
//! | (b) inclined plane at angle φ | table under the COM, `N = m g cos φ` | `g sin φ` |
//! | (c) grasp in the gravity plane | the fingers | `g` |
//! | (d) grasp in a plane tilted by τ from vertical | the fingers | `g cos τ` |

use crate::spatial::{Vec2, Wrench};

/// Which of the paper's Fig. 3 settings the push happens in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PlaneCase {
    /// (a) On a horizontal table: no gravity in the plane, the table is the support.
    Horizontal,
    /// (b) On a table inclined by this angle (rad) from horizontal.
    Inclined(f64),
    /// (c) Held in a grasp in the vertical (gravity) plane.
    Vertical,
    /// (d) Held in a grasp in a plane tilted by this angle (rad) from vertical.
    Tilted(f64),
}

/// What resists the object's sliding: the fingers of the grasp, or a table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportKind {
    /// The finger patches; they move over the object as it slides.
    Fingers,
    /// The table under the COM: pressure centred on the COM, normal force the
    /// object's weight component.
    Table,
}

/// Gravity as the mechanics sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gravity {
    /// Magnitude of gravitational acceleration (m/s²), e.g. 9.81.
    pub g: f64,
    /// Unit in-plane direction of gravity in object axes (default `(0, −1)`);
    /// on an incline, the downhill direction.
    pub direction: Vec2,
    /// The Fig. 3 setting.
    pub plane: PlaneCase,
}

impl Gravity {
    /// In-plane acceleration magnitude (m/s²) for the setting.
    pub fn in_plane(&self) -> f64 {
        match self.plane {
            PlaneCase::Horizontal => 0.0,
            PlaneCase::Inclined(phi) => self.g * phi.sin(),
            PlaneCase::Vertical => self.g,
            PlaneCase::Tilted(tau) => self.g * cos_of_angle(tau),
        }
    }

    /// The support this setting implies.
    pub fn support(&self) -> SupportKind {
        match self.plane {
            PlaneCase::Horizontal | PlaneCase::Inclined(_) => SupportKind::Table,
            PlaneCase::Vertical | PlaneCase::Tilted(_) => SupportKind::Fingers,
        }
    }

    /// The table's normal force (N) for an object of `mass` (kg): the weight
    /// component normal to the plane. Only meaningful for a table support.
    pub fn table_normal_force(&self, mass: f64) -> f64 {
        match self.plane {
            PlaneCase::Inclined(phi) => mass * self.g * cos_of_angle(phi),
            _ => mass * self.g,
        }
    }

    /// `w_g = (m g ĝ, 0)` at the COM (DESIGN §3.3).
    pub fn wrench(&self, mass: f64) -> Wrench {
        let f = self.direction * (mass * self.in_plane());
        Wrench::new(f.x, f.y, 0.0)
    }
}

/// `cos a` for a file's angle (`0..=90°`, converted to radians) that is
/// exactly 0 at 90°: `cos(90°.to_radians())` is 6e-17, not 0, and that
/// residue of gravity in the plane of a grasp tilted 90° (whose weight lies
/// wholly along the fingers) made the scale-free grip interval pin
/// sticking pushes to `[0, 6e-17]` N. Above 45° it is `sin(π/2 − a)`, whose
/// subtraction is exact there (Sterbenz) and whose sine is accurate near 0.
fn cos_of_angle(a: f64) -> f64 {
    if a > std::f64::consts::FRAC_PI_4 {
        (std::f64::consts::FRAC_PI_2 - a).sin()
    } else {
        a.cos()
    }
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // exact values are the point here
mod tests {
    use super::*;

    fn gravity(plane: PlaneCase) -> Gravity {
        Gravity {
            g: 9.81,
            direction: Vec2::new(0.0, -1.0),
            plane,
        }
    }

    #[test]
    fn the_four_cases_of_fig_3() {
        let m = 0.2;
        let h = gravity(PlaneCase::Horizontal);
        assert_eq!(h.wrench(m), Wrench::new(0.0, 0.0, 0.0));
        assert_eq!(h.support(), SupportKind::Table);
        assert!((h.table_normal_force(m) - 1.962).abs() < 1e-12);

        let i = gravity(PlaneCase::Inclined(30f64.to_radians()));
        assert!((i.wrench(m).0.y + m * 9.81 * 0.5).abs() < 1e-12);
        assert!((i.table_normal_force(m) - m * 9.81 * 0.75f64.sqrt()).abs() < 1e-12);
        assert_eq!(i.support(), SupportKind::Table);

        let v = gravity(PlaneCase::Vertical);
        assert!((v.wrench(m).0.y + m * 9.81).abs() < 1e-12);
        assert_eq!(v.wrench(m).0.x, 0.0);
        assert_eq!(v.support(), SupportKind::Fingers);

        let t = gravity(PlaneCase::Tilted(60f64.to_radians()));
        assert!((t.wrench(m).0.y + m * 9.81 * 0.5).abs() < 1e-12);
        assert_eq!(t.support(), SupportKind::Fingers);
    }

    #[test]
    fn a_right_angle_leaves_no_residue() {
        // A grasp tilted 90° lies in a horizontal plane: its weight is
        // along the fingers, none of it in the plane.
        let t = gravity(PlaneCase::Tilted(90f64.to_radians()));
        assert_eq!(t.in_plane(), 0.0);
        assert_eq!(t.wrench(0.2), Wrench::new(0.0, 0.0, 0.0));
        // A table inclined 90° is a wall: it presses with nothing.
        let i = gravity(PlaneCase::Inclined(90f64.to_radians()));
        assert_eq!(i.table_normal_force(0.2), 0.0);
        // Elsewhere the cosine is the cosine, to the last bits.
        for deg in [0.0, 10.0, 45.0, 46.0, 60.0, 89.0, 89.999] {
            let a = f64::to_radians(deg);
            let c = gravity(PlaneCase::Tilted(a)).in_plane() / 9.81;
            assert!((c - a.cos()).abs() <= 2e-16, "{deg}°: {c} against {}", a.cos());
        }
        assert_eq!(gravity(PlaneCase::Tilted(0.0)).in_plane(), 9.81);
    }

    #[test]
    fn gravity_points_down_by_default() {
        // Sign anchor: the weight pulls toward −z, so it has negative f_z.
        assert!(gravity(PlaneCase::Vertical).wrench(1.0).0.y < 0.0);
    }
}
