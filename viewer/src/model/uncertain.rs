//! Where a pusher's push may stick but need not (DESIGN §3.8): the
//! directions of twist space inside its exact cone where another outcome
//! is consistent too, sampled like [`StickRegion`] with the core's
//! `sticks` and `outcome::is_certain`. The twist view paints them purple.

use super::{GraspState, Model, view_twist};
use crate::region::StickRegion;
use motioncone_core::cone_cut::{self, Cut};
use motioncone_core::outcome::{self, Contact, Mode};
use motioncone_core::stick::sticks;

/// Where a pusher's push is possible but not *certain* (DESIGN §3.8):
/// it sticks by the exact test, yet another outcome is also consistent.
#[derive(Debug, Clone, PartialEq)]
pub struct Uncertain {
    /// Those directions, sampled like [`StickRegion`] (empty: none found).
    pub region: StickRegion,
    /// Their share of the sampled directions that stick (0–1).
    pub share: f64,
    /// The other outcomes at one of them, for the sentence that names
    /// them (empty when the region is).
    pub others: Vec<Mode>,
    /// The same set cut by the slice's plane (the core's
    /// `cone_cut::not_certain`) and that plane's ω (deg/s); `None` without
    /// a slice.
    pub slice: Option<(f64, Cut)>,
}

impl Uncertain {
    /// The slice's cut when it was taken at ω `omega` (deg/s): during a
    /// drag the last one is kept, and a cut at another ω would be wrong.
    pub fn slice_at(&self, omega: f64) -> Option<&Cut> {
        self.slice
            .as_ref()
            .filter(|(w, _)| (*w - omega).abs() < 1e-9)
            .map(|(_, c)| c)
    }
}

impl Model {
    /// This model with each pusher's [`Uncertain`] directions: the twist
    /// view's, a few thousand outcome enumerations (the Plan tab skips it).
    pub fn with_uncertain(mut self) -> Self {
        if self.state == GraspState::Lost {
            return self;
        }
        let (grasp, length) = (&self.grasp, self.length);
        let plane = self.slice.as_ref().map(|s| (s.omega, s.plane));
        for (p, m) in self.scenario.pushers.iter().zip(&mut self.pushers) {
            let cone = &p.friction_cone;
            let contact = Contact::new(p, self.scenario.object.com);
            // Cheap stick test first: the enumeration runs only inside the cone.
            let region = StickRegion::sample(|d| {
                let v = view_twist(d, length);
                sticks(grasp, cone, v) && !outcome::is_certain(grasp, &contact, v)
            });
            let stick = StickRegion::sample(|d| sticks(grasp, cone, view_twist(d, length)));
            let others = region
                .inside
                .first()
                .map(|t| {
                    let d = (t[0] + t[1] + t[2]).as_dvec3();
                    outcome::outcomes(grasp, &contact, view_twist(d.normalize(), length))
                        .into_iter()
                        .map(|o| o.mode)
                        .filter(|m| *m != Mode::Stick)
                        .collect()
                })
                .unwrap_or_default();
            let slice = plane.map(|(w, pl)| {
                (
                    w,
                    cone_cut::not_certain(grasp, &contact, &pl, &super::Slice::window()),
                )
            });
            m.uncertain = Some(Uncertain {
                slice,
                share: if stick.fraction > 0.0 {
                    region.fraction / stick.fraction
                } else {
                    0.0
                },
                region,
                others,
            });
        }
        self
    }
}
