//! The wrench-space construction of a motion cone — the paper's Figs. 7 and 8,
//! DESIGN §3.5 — as data a viewer can draw step by step.
//!
//! Everything is in the *contact* frame at the finger centre, where the limit
//! surface is an axis-aligned ellipsoid: the pusher's generalized friction
//! cone mapped there (`J⁻ᵀ e`), shifted by the weight the fingers must also
//! carry (`b = J⁻ᵀ w_g`), cut by the ellipsoid (the wrench set), and the
//! surface normals at the cut, which are the contact twists and, mapped to the
//! COM, the motion cone.

use crate::curved::CurvedCone;
use crate::friction_cone::FrictionCone;
use crate::limit_surface::LimitSurface;
use crate::spatial::{Twist, Wrench};
use crate::wrench_set::{Ray, WrenchSet};

/// One pusher's construction at one grasp.
#[derive(Debug, Clone, PartialEq)]
pub struct Construction {
    /// The grasp's limit surface (semi-axes in N and N·m).
    pub surface: LimitSurface,
    /// Apex of the shifted pusher cone (contact frame): the support wrench
    /// when the pusher pushes with zero force, i.e. the weight alone.
    pub apex: Wrench,
    /// Unit generators of the pusher cone in the contact frame (`J⁻ᵀ e_i`).
    pub generators: Vec<Wrench>,
    /// Facets of the pusher cone, as pairs of generator indices.
    pub facets: Vec<(usize, usize)>,
    /// The wrench set's boundary: per facet, rays whose supports lie on the
    /// ellipsoid (the same rays as the curved cone's faces).
    pub boundary: Vec<Vec<Ray>>,
}

impl Construction {
    /// The construction of `pusher`'s cone on `set`, `samples` rays per facet.
    pub fn new(set: &WrenchSet, pusher: &FrictionCone, samples: usize) -> Self {
        let grasp = set.grasp();
        let j = &grasp.jacobian;
        let generators = pusher
            .generators()
            .iter()
            .filter_map(|&e| j.wrench_at_contact(e).normalized())
            .collect();
        Self {
            surface: grasp.surface,
            apex: j.wrench_at_contact(grasp.gravity),
            generators,
            facets: pusher.facets().to_vec(),
            boundary: CurvedCone::new(set, pusher, samples).faces,
        }
    }

    /// The outward normal of the limit surface at a ray's support — the
    /// contact twist (maximum dissipation, DESIGN §3.1), unit length.
    pub fn normal(&self, ray: &Ray) -> Option<Twist> {
        self.surface.twist_of(ray.support).normalized()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::friction_cone::PusherShape;
    use crate::grasp::{ContactJacobian, Grasp};
    use crate::spatial::Vec2;

    #[test]
    fn boundary_lies_on_the_surface_and_in_the_shifted_cone() {
        let grasp = Grasp {
            surface: LimitSurface::from_contact(2, 0.5, 15.0, 0.005, 0.6),
            jacobian: ContactJacobian {
                d: Vec2::new(0.01, -0.004),
            },
            gravity: Wrench::new(0.0, -0.2 * 9.81, 0.0),
            grip: 15.0,
        };
        let pusher = FrictionCone::new(
            PusherShape::Line(Vec2::new(-0.05, -0.01), Vec2::new(-0.05, 0.01)),
            Vec2::new(1.0, 0.0),
            0.5,
            Vec2::zeros(),
        )
        .expect("cone");
        let set = WrenchSet::new(&grasp).expect("holds");
        let c = Construction::new(&set, &pusher, 8);
        assert_eq!(c.generators.len(), 4);
        assert_eq!(c.boundary.len(), c.facets.len());
        for ray in c.boundary.iter().flatten() {
            assert!((c.surface.level(ray.support) - 1.0).abs() < 1e-9);
            // support − apex is a non-negative pusher wrench mapped to the contact.
            let pushed = grasp.jacobian.wrench_at_com(Wrench(ray.support.0 - c.apex.0));
            assert!(pusher.margin(pushed) > -1e-9, "{pushed:?}");
            // The normal mapped to the COM is the ray's twist.
            let n = c.normal(ray).expect("normal");
            let at_com = grasp.jacobian.twist_at_com(n).normalized().expect("twist");
            assert!((at_com.0 - ray.twist.0).norm() < 1e-9);
        }
    }
}
