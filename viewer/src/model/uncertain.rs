//! Where a pusher's push may stick but need not (DESIGN §3.8): the
//! directions of twist space inside its exact cone where another outcome
//! is consistent too, sampled like [`StickRegion`] with the core's
//! `sticks` and `outcome::is_certain`. The twist view paints them purple.

use super::{GraspState, Model, view_twist};
use crate::region::StickRegion;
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
}

impl Model {
    /// This model with each pusher's [`Uncertain`] directions: the twist
    /// view's, a few thousand outcome enumerations (the Plan tab skips it).
    pub fn with_uncertain(mut self) -> Self {
        if self.state == GraspState::Lost {
            return self;
        }
        let (grasp, length) = (&self.grasp, self.length);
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
            m.uncertain = Some(Uncertain {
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
