//! The twist view's 2D slice: every pusher's cones cut by the plane
//! ωy = const of twist space, over a disc of `(Vx, Vz)`, as the core's
//! closed polylines (`cone_cut`, DESIGN §3.9). At ω = 0 the plane passes
//! through the apex, so each cone shows as sectors; elsewhere as its conic
//! section. Computed once per settings change, never per frame.

use super::{GraspState, Model};
use motioncone_core::cone_cut::{self, Cut, Plane, Window};
use motioncone_core::cone_gap::{self, GapCause};
use motioncone_core::robust::RobustScenario;
use motioncone_core::units::twist_from_display;

/// Half-width of the slice's disc of `(Vx, Vz)` (mm/s): about the probe's
/// default speed, so that at a few tens of deg/s turning and sliding
/// compare (ω·L is of that size for the shipped objects).
pub const SLICE_EXTENT: f64 = 25.0;
/// Points per side of the lattice the keyboard cursor steps on (odd, so
/// the origin is one): a step is [`Slice::cell`].
pub const SLICE_GRID: usize = 61;

/// The share of the disc above which a pusher's disagreement is explained
/// in words (`SliceCells::gap`).
pub const GAP_SHARE: f64 = 0.03;

/// mm/s per m/s: the cuts are SI, the slice is drawn in mm/s.
const MM: f64 = 1e3;

/// Scanlines across the disc for the area where two cuts disagree.
const AREA_LINES: usize = 400;

/// One pusher's cones on the slice, as the core's cuts (m/s).
#[derive(Debug, Clone, PartialEq)]
pub struct SliceCells {
    /// The exact cone's cut (the exact stick test, DESIGN §3.4).
    pub exact: Cut,
    /// The polyhedral cone's cut; `None` where no polyhedral cone exists
    /// (the support cannot hold the object alone).
    pub polyhedral: Option<Cut>,
    /// The gravity-free cone's cut (the limit as grip → ∞).
    pub gravity_free: Cut,
    /// The robust cone's cut (DESIGN §3.7); `None` without a box or where
    /// the box's weak corner cannot hold.
    pub robust: Option<Cut>,
    /// Shares of the disc: the exact cone, and where exact and polyhedral
    /// disagree (0 without a polyhedral cone).
    pub exact_share: f64,
    /// See [`Self::exact_share`].
    pub disagree_share: f64,
    /// Why the two disagree, when they do on more than [`GAP_SHARE`] of the
    /// disc: the core's `cone_gap::cause`, and the grip where the
    /// polyhedral cone folds or unfolds (`cone_gap::fold_switch`), if near.
    pub gap: Option<(GapCause, Option<f64>)>,
}

impl SliceCells {
    /// Whether `(vx, vz)` (mm/s) is inside the exact cut.
    pub fn exact_at(&self, p: [f64; 2]) -> bool {
        self.exact.contains(si(p))
    }

    /// Whether `(vx, vz)` (mm/s) is inside the polyhedral cut.
    pub fn polyhedral_at(&self, p: [f64; 2]) -> bool {
        self.polyhedral.as_ref().is_some_and(|c| c.contains(si(p)))
    }
}

/// mm/s → m/s.
fn si(p: [f64; 2]) -> [f64; 2] {
    [p[0] / MM, p[1] / MM]
}

/// The cones cut by the plane ωy = const of twist space, over the disc of
/// [`SLICE_EXTENT`]: the twist view's 2D slice.
#[derive(Debug, Clone, PartialEq)]
pub struct Slice {
    /// ωy of the plane (deg/s).
    pub omega: f64,
    /// The plane, SI, as the core's cuts take it.
    pub plane: Plane,
    /// Per pusher, file order.
    pub pushers: Vec<SliceCells>,
}

impl Slice {
    /// The disc the slice shows, SI.
    pub fn window() -> Window {
        Window::Disc {
            radius: SLICE_EXTENT / MM,
        }
    }

    /// One step of the keyboard cursor's lattice (mm/s).
    pub fn cell() -> f64 {
        2.0 * SLICE_EXTENT / (SLICE_GRID - 1) as f64
    }

    /// `(Vx, Vz)` (mm/s) of lattice point `(row, col)`; row 0 is the top.
    pub fn point(row: usize, col: usize) -> [f64; 2] {
        let c = Self::cell();
        [col as f64 * c - SLICE_EXTENT, SLICE_EXTENT - row as f64 * c]
    }

    /// The lattice's display twists `[Vx, Vz, ωy]` on the disc, with their
    /// index (row-major), but the zero twist (which has no direction).
    pub fn samples(omega: f64) -> impl Iterator<Item = (usize, [f64; 3])> {
        (0..SLICE_GRID * SLICE_GRID).filter_map(move |k| {
            let [vx, vz] = Self::point(k / SLICE_GRID, k % SLICE_GRID);
            let on_disc = vx.hypot(vz) <= SLICE_EXTENT + 1e-9;
            let zero = vx == 0.0 && vz == 0.0 && omega == 0.0;
            (on_disc && !zero).then_some((k, [vx, vz, omega]))
        })
    }

    /// Ask the core for every pusher's cuts; `None` when the grasp is lost
    /// (no verdict exists there).
    pub fn compute(model: &Model, omega: f64) -> Option<Self> {
        if model.state == GraspState::Lost {
            return None;
        }
        let plane = Plane {
            omega: twist_from_display([0.0, 0.0, omega]).0.z,
            length: model.length,
        };
        let window = Self::window();
        let free = model.grasp.without_gravity();
        let robust = model
            .uncertainty
            .and_then(|u| RobustScenario::new(&model.scenario, u).ok());
        let corners = robust.as_ref().map(|r| r.grasp_at(&model.pose, model.grip));
        let pushers = (model.scenario.pushers.iter().zip(&model.pushers).enumerate())
            .map(|(i, (p, pm))| {
                let exact = cone_cut::exact(&model.grasp, &p.friction_cone, &plane, &window);
                let polyhedral = pm
                    .polyhedral
                    .as_ref()
                    .map(|c| cone_cut::polyhedral(c, &plane, &window));
                let gravity_free = cone_cut::exact(&free, &p.friction_cone, &plane, &window);
                let robust = (robust.as_ref().zip(corners))
                    .filter(|(_, g)| g.holds())
                    .map(|(r, g)| cone_cut::robust(&g, r.pusher_cone(i), &plane, &window));
                let disagree_share = polyhedral.as_ref().map_or(0.0, |poly| {
                    cone_cut::disagreement_area(&exact, poly, &window, AREA_LINES) / window.area()
                });
                let gap = (disagree_share > GAP_SHARE)
                    .then(|| Some((pm.polyhedral.as_ref()?, pm.curved.as_ref()?)))
                    .flatten()
                    .map(|(poly, curved)| {
                        let cause = cone_gap::cause(poly, curved, model.length);
                        (
                            cause,
                            cone_gap::fold_switch(&model.scenario, &model.pose, i, model.grip),
                        )
                    });
                SliceCells {
                    exact_share: exact.area() / window.area(),
                    exact,
                    polyhedral,
                    gravity_free,
                    robust,
                    disagree_share,
                    gap,
                }
            })
            .collect();
        Some(Self {
            omega,
            plane,
            pushers,
        })
    }
}
