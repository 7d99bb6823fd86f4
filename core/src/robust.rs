//! Robust motion cones: pushes that stick for **every** friction, grip and
//! mass in a box of relative half-widths, decided exactly by two stick tests
//! (DESIGN §3.7; the scenario's `[uncertainty]` table, DESIGN §5.8).
//!
//! # Why two corners suffice
//!
//! Write the limit surface (§3.1) as `H = a_f² D` with `a_f = n_f μ_c N` and
//! `D = diag(1, 1, (r c)²)`. For a twist `v` the support's friction wrench at
//! the COM is
//!
//! ```text
//! Jᵀ Ŵ(J v) = a_f a(v),     a(v) = Jᵀ D J v / sqrt(vᵀ Jᵀ D J v)
//! ```
//!
//! and gravity is `w_g = m g_∥ ĝ` (§3.3), so the stick test of §3.4 reads
//! `a_f a(v) − m g_∥ ĝ ∈ W_p(μ_p)`. `W_p` is a cone, so dividing by
//! `m g_∥ > 0` changes nothing:
//!
//! ```text
//! v sticks  ⇔  ρ a(v) − ĝ ∈ W_p(μ_p),      ρ = n_f μ_c N / (m g_∥)          (1)
//! ```
//!
//! `a(v)` depends only on the geometry (`J`, `r c`) and the twist's
//! direction. Grip, finger friction and mass enter through `ρ` alone.
//!
//! 1. **Sticking `ρ` form an interval.** For a fixed `v` and `μ_p` the points
//!    `ρ a − ĝ` lie on a line, and a line meets the convex cone `W_p` in a
//!    segment. So `S(v, μ_p) = {ρ > 0 : (1) holds}` is an interval (Theorem 1
//!    again).
//! 2. **Less pusher friction, smaller cone.** `W_p(μ)` is spanned by
//!    `n ± μ t` at each contact point (§3.2). For `0 ≤ μ' ≤ μ`,
//!    `n ± μ' t = ½(1 + μ'/μ)(n ± μ t) + ½(1 − μ'/μ)(n ∓ μ t)` is a
//!    non-negative mix of `W_p(μ)`'s generators at the same point (the
//!    normalisation of §3.2 is a positive scale). So `W_p(μ') ⊂ W_p(μ)` and
//!    `S(v, μ') ⊂ S(v, μ)`.
//! 3. **The box in `ρ`.** With half-widths `f` (every friction coefficient,
//!    each on its own), `g` (grip) and `h` (mass), `ρ` is continuous and
//!    monotone in each parameter and the box is connected, so its members
//!    sweep exactly
//!    `ρ ∈ [ρ_lo, ρ_hi]`, `ρ_lo = ρ (1 − f)(1 − g)/(1 + h)`,
//!    `ρ_hi = ρ (1 + f)(1 + g)/(1 − h)`, with each `μ_p ∈ [μ_p (1 − f), μ_p (1 + f)]`
//!    free of `ρ`.
//!
//! Hence `v` sticks for every member of the box ⇔ `[ρ_lo, ρ_hi] ⊂ S(v, μ_p (1 − f))`
//! (by 2 the lowest `μ_p` is the hardest, and it is a member) ⇔ `ρ_lo` and
//! `ρ_hi` both lie in `S(v, μ_p (1 − f))` (by 1). Two exact tests, no
//! sampling: at the **weak corner** (`μ_c` low, `N` low, `m` high, `μ_p` low)
//! and the **strong corner** (`μ_c` high, `N` high, `m` low, `μ_p` low).
//!
//! **Holding.** `bᵀ H⁻¹ b` with `b = J⁻ᵀ w_g` scales as `(m g_∥ / a_f)² ∝ 1/ρ²`
//! (§3.5), so the grasp holds for the whole box iff it holds at the weak
//! corner. The weak corner holds iff `(1 − f)(1 − g)/(1 + h) > N_hold / N`,
//! which solves for the largest half-width of one field that still holds
//! ([`largest_holding_half_width`]).
//!
//! **The robust cone** is `{v : sticks at the weak corner} ∩ {v : sticks at
//! the strong corner}`: two exact cones (§3.5) of the corner grasps against
//! the same `W_p(μ_p (1 − f))`. The boundary of `A ∩ B` lies in
//! `(∂A ∩ B) ∪ (A ∩ ∂B)`, so it is sampled by the rays of each corner's
//! [`CurvedCone`] that the other corner's exact test accepts ([`RobustCone`]);
//! membership is the two exact tests.
//!
//! **Robust grip interval.** A nominal grip `N` is robust iff its weak corner
//! sticks at grip `N (1 − g)` and its strong corner at `N (1 + g)`; with
//! `I_weak`, `I_strong` the grip intervals (§3.5) of the two corner grasps,
//! the robust grips are `I_weak / (1 − g) ∩ I_strong / (1 + g)`, again an
//! interval (the weak corner's `ρ` is the lower end of the box's for every
//! `N`).
//!
//! # Tables
//!
//! On a table the weight presses the support (§3.3): `n_f = 1`,
//! `N = m g cos φ`, `g_∥ = g sin φ`.
//!
//! - **Inclined** (`φ > 0`): `ρ = μ_c m g cos φ / (m g sin φ) = μ_c cot φ`.
//!   The mass cancels and there is no grip force, so only `friction` moves
//!   `ρ` (`ρ_lo = μ_c (1 − f) cot φ`). A `mass` half-width is accepted and
//!   changes nothing. A `grip` half-width is **refused** by the loader and by
//!   `--uncertainty` (`uncertainty.grip: …`), as `--grip` is: there is no
//!   grip to be uncertain about.
//! - **Horizontal**: `g_∥ = 0`, so `w_g = 0` and the test is
//!   `a_f a(v) ∈ W_p`, blind to any `a_f > 0`. The verdict does not depend on
//!   `ρ` at all: the robust test is the nominal test at `μ_p (1 − f)`. The
//!   grasp always holds (no in-plane weight). The same is true of a finger
//!   grasp with `g = 0`.
//!
//! The exact test accepts margins down to `−STICK_TOL` (a cosine), which
//! widens each cone by rounding only; the argument is about the cones.

use crate::cone_hull::HullError;
use crate::curved::CurvedCone;
use crate::friction_cone::FrictionCone;
use crate::grasp::Grasp;
use crate::gravity::SupportKind;
use crate::kinematics::Pose;
use crate::planner::{Metric, PlanResult, PlannerConfig};
use crate::scenario::{Scenario, UncertaintyFile};
use crate::spatial::{Twist, Vec2, Wrench};
use crate::stick::{GripInterval, STICK_TOL, grip_interval, stick_margin};
use crate::units::range_refusal;
use crate::wrench_set::{Ray, WrenchSet};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::borrow::Cow;

/// Largest relative half-width accepted: at 1 a friction or a grip could be
/// zero and a mass unbounded.
pub const MAX_HALF_WIDTH: f64 = 0.9;

/// A parameter box as relative half-widths (DESIGN §3.7, §5.8): every
/// friction coefficient lies within `μ (1 ± friction)`, each on its own, the
/// grip within `N (1 ± grip)`, the mass within `m (1 ± mass)`. Each in
/// `[0, MAX_HALF_WIDTH]`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Uncertainty {
    /// Relative half-width of every friction coefficient (fingers or table,
    /// and each pusher).
    pub friction: f64,
    /// Relative half-width of the grip force per finger (0 on a table).
    pub grip: f64,
    /// Relative half-width of the mass.
    pub mass: f64,
}

/// One half-width of an [`Uncertainty`], by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoxField {
    /// [`Uncertainty::friction`].
    Friction,
    /// [`Uncertainty::grip`].
    Grip,
    /// [`Uncertainty::mass`].
    Mass,
}

impl BoxField {
    /// All three, in file order.
    pub const ALL: [Self; 3] = [Self::Friction, Self::Grip, Self::Mass];

    /// The key in `[uncertainty]` and in `--uncertainty`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Friction => "friction",
            Self::Grip => "grip",
            Self::Mass => "mass",
        }
    }
}

/// A refused half-width: which key, why (the loader prefixes
/// `uncertainty.`, the CLI `--uncertainty: `).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{key}: {reason}")]
pub struct UncertaintyError {
    /// `friction`, `grip` or `mass`.
    pub key: &'static str,
    /// What is wrong, worded as the loader's other range checks.
    pub reason: String,
}

/// One member of a box, as factors on the nominal values (each `1` is
/// nominal). The pusher factor is the same for every pusher here; a sample
/// that varies each pusher on its own builds its cones itself
/// ([`monte_carlo`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factors {
    /// On the finger (or table) friction `μ_c`.
    pub finger_friction: f64,
    /// On the grip per finger `N` (ignored on a table).
    pub grip: f64,
    /// On the mass `m` (on a table it scales the pressing weight too).
    pub mass: f64,
    /// On each pusher's friction `μ_p`.
    pub pusher_friction: f64,
}

impl Factors {
    /// The nominal parameters.
    pub const NOMINAL: Self = Self {
        finger_friction: 1.0,
        grip: 1.0,
        mass: 1.0,
        pusher_friction: 1.0,
    };
}

impl Uncertainty {
    /// No uncertainty: the robust tests are the nominal ones.
    pub const ZERO: Self = Self {
        friction: 0.0,
        grip: 0.0,
        mass: 0.0,
    };

    /// Validate half-widths as written (DESIGN §5.8): each in
    /// `[0, MAX_HALF_WIDTH]`, absent meaning 0; on a table (`support`) a
    /// non-zero `grip` is refused, since the weight, not a grip, presses.
    pub fn from_file(u: &UncertaintyFile, support: SupportKind) -> Result<Self, UncertaintyError> {
        let check = |key: &'static str, x: Option<f64>| -> Result<f64, UncertaintyError> {
            let x = x.unwrap_or(0.0);
            match range_refusal(x, 0.0, false, MAX_HALF_WIDTH, "") {
                Some(reason) => Err(UncertaintyError { key, reason }),
                None => Ok(x),
            }
        };
        let u = Self {
            friction: check("friction", u.friction)?,
            grip: check("grip", u.grip)?,
            mass: check("mass", u.mass)?,
        };
        if support == SupportKind::Table && u.grip > 0.0 {
            return Err(UncertaintyError {
                key: "grip",
                reason: "a table has no grip force to be uncertain about (the object's weight presses it, DESIGN §3.7); leave it out or set 0".into(),
            });
        }
        Ok(u)
    }

    /// The half-width of `field`.
    pub fn get(&self, field: BoxField) -> f64 {
        match field {
            BoxField::Friction => self.friction,
            BoxField::Grip => self.grip,
            BoxField::Mass => self.mass,
        }
    }

    /// The same box with `field`'s half-width set to `x`.
    pub fn with(mut self, field: BoxField, x: f64) -> Self {
        match field {
            BoxField::Friction => self.friction = x,
            BoxField::Grip => self.grip = x,
            BoxField::Mass => self.mass = x,
        }
        self
    }

    /// True when every half-width is 0.
    pub fn is_zero(&self) -> bool {
        self.friction <= 0.0 && self.grip <= 0.0 && self.mass <= 0.0
    }

    /// The weak corner (lowest `ρ`, lowest `μ_p`): `μ_c`, `N` low, `m` high.
    pub fn weak_corner(&self) -> Factors {
        Factors {
            finger_friction: 1.0 - self.friction,
            grip: 1.0 - self.grip,
            mass: 1.0 + self.mass,
            pusher_friction: 1.0 - self.friction,
        }
    }

    /// The strong corner (highest `ρ`, lowest `μ_p`): `μ_c`, `N` high, `m` low.
    pub fn strong_corner(&self) -> Factors {
        Factors {
            finger_friction: 1.0 + self.friction,
            grip: 1.0 + self.grip,
            mass: 1.0 - self.mass,
            pusher_friction: 1.0 - self.friction,
        }
    }
}

/// `pusher`'s friction cone with its friction scaled by `factor`.
fn scaled_cone(scenario: &Scenario, pusher: usize, factor: f64) -> Result<FrictionCone, HullError> {
    let p = &scenario.pushers[pusher];
    FrictionCone::new(p.shape, p.normal, p.friction * factor, scenario.object.com)
}

/// A scenario with a parameter box: the pushers' cones at their lowest
/// friction, built once, and the two corner grasps on demand (DESIGN §3.7).
///
/// ```
/// use motioncone_core::robust::{RobustScenario, Uncertainty};
/// use motioncone_core::{Scenario, Twist, sticks};
///
/// let scenario = Scenario::from_toml(
///     include_str!("../../assets/scenarios/rect-validation.toml"),
///     "rect-validation.toml",
/// )?;
/// let u = Uncertainty { friction: 0.15, grip: 0.1, mass: 0.1 };
/// let robust = RobustScenario::new(&scenario, u)?;
/// let grasp = robust.grasp_at(&scenario.task.start, scenario.grasp.force);
/// assert!(grasp.holds());
///
/// // Pushing right against the left pusher sticks at every member of the box ...
/// let v = Twist::from_mm_deg(10.0, 0.0, 0.0);
/// assert!(grasp.sticks(robust.pusher_cone(0), v));
/// // ... and a nominal push near the edge of the cone does not survive it.
/// let nominal = scenario.grasp_at(&scenario.task.start, scenario.grasp.force);
/// let edge = Twist::from_mm_deg(10.0, -3.225, 0.0);
/// assert!(sticks(&nominal, &scenario.pushers[0].friction_cone, edge));
/// assert!(!grasp.sticks(robust.pusher_cone(0), edge));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct RobustScenario<'a> {
    scenario: &'a Scenario,
    uncertainty: Uncertainty,
    weak: Factors,
    strong: Factors,
    /// Each pusher's `W_p` at `μ_p (1 − f)`, in the scenario's order: owned,
    /// or lent by a planner that builds them once per run
    /// ([`RobustScenario::with_cones`]).
    pushers: Cow<'a, [FrictionCone]>,
}

/// Every pusher's wrench cone at its lowest friction `μ_p (1 − f)` in the
/// box `uncertainty` (DESIGN §3.7), in the scenario's order: what
/// [`RobustScenario::with_cones`] borrows. Fails only on a degenerate cone,
/// as [`RobustScenario::new`].
pub fn lowest_friction_cones(
    scenario: &Scenario,
    uncertainty: &Uncertainty,
) -> Result<Vec<FrictionCone>, HullError> {
    let low = 1.0 - uncertainty.friction;
    (0..scenario.pushers.len())
        .map(|i| scaled_cone(scenario, i, low))
        .collect()
}

impl<'a> RobustScenario<'a> {
    /// The box `uncertainty` around `scenario`'s parameters. Fails only if a
    /// pusher's cone at its lowest friction is degenerate (it is a subset of
    /// a cone the loader accepted, so this does not happen for a loaded
    /// scenario).
    pub fn new(scenario: &'a Scenario, uncertainty: Uncertainty) -> Result<Self, HullError> {
        let pushers = lowest_friction_cones(scenario, &uncertainty)?;
        Ok(Self {
            scenario,
            uncertainty,
            weak: uncertainty.weak_corner(),
            strong: uncertainty.strong_corner(),
            pushers: Cow::Owned(pushers),
        })
    }

    /// [`new`](Self::new) with the lowest-friction cones already built
    /// ([`lowest_friction_cones`] of the same scenario and box): no
    /// allocation, so a planner can make one per step. `cones` must have one
    /// cone per pusher.
    pub fn with_cones(scenario: &'a Scenario, uncertainty: Uncertainty, cones: &'a [FrictionCone]) -> Self {
        debug_assert_eq!(cones.len(), scenario.pushers.len());
        Self {
            scenario,
            uncertainty,
            weak: uncertainty.weak_corner(),
            strong: uncertainty.strong_corner(),
            pushers: Cow::Borrowed(cones),
        }
    }

    /// The scenario.
    pub fn scenario(&self) -> &'a Scenario {
        self.scenario
    }

    /// The box.
    pub fn uncertainty(&self) -> &Uncertainty {
        &self.uncertainty
    }

    /// Pusher `i`'s wrench cone at its lowest friction `μ_p (1 − f)`: the
    /// cone both corners are tested against.
    pub fn pusher_cone(&self, i: usize) -> &FrictionCone {
        &self.pushers[i]
    }

    /// Every pusher's lowest-friction cone, in the scenario's order.
    pub fn pusher_cones(&self) -> &[FrictionCone] {
        &self.pushers
    }

    /// The two corner grasps at `pose` with nominal grip `grip` (N per
    /// finger; ignored on a table).
    pub fn grasp_at(&self, pose: &Pose, grip: f64) -> RobustGrasp {
        self.grasp_with_finger_at(pose.finger_on_object(self.scenario.grasp.at), grip)
    }

    /// [`grasp_at`](Self::grasp_at) given the finger centre on the object
    /// (object coordinates, m). No allocation.
    pub fn grasp_with_finger_at(&self, finger: Vec2, grip: f64) -> RobustGrasp {
        let s = self.scenario;
        // How a corner's support force relates to the nominal grip: the grip
        // factor with fingers; on a table the weight presses, so the mass
        // factor.
        let scale = |f: &Factors| match s.gravity.support() {
            SupportKind::Fingers => f.grip,
            SupportKind::Table => f.mass,
        };
        RobustGrasp {
            weak: s.grasp_with_factors(finger, grip, &self.weak),
            strong: s.grasp_with_factors(finger, grip, &self.strong),
            weak_scale: scale(&self.weak),
            strong_scale: scale(&self.strong),
        }
    }
}

/// The two corner grasps of a box at one pose (DESIGN §3.7): everything the
/// robust tests need, with no allocation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobustGrasp {
    /// The weak corner: `μ_c (1 − f)`, `N (1 − g)`, `m (1 + h)` (lowest `ρ`).
    pub weak: Grasp,
    /// The strong corner: `μ_c (1 + f)`, `N (1 + g)`, `m (1 − h)` (highest `ρ`).
    pub strong: Grasp,
    /// `weak.grip` over the nominal support force.
    weak_scale: f64,
    /// `strong.grip` over the nominal support force.
    strong_scale: f64,
}

impl RobustGrasp {
    /// True when the support holds the object for every member of the box:
    /// holding is monotone in `ρ`, so the weak corner decides.
    pub fn holds(&self) -> bool {
        self.weak.holds()
    }

    /// The smallest nominal grip (N per finger) at which the whole box holds.
    pub fn min_grip_to_hold(&self) -> f64 {
        self.weak.min_grip_to_hold() / self.weak_scale
    }

    /// `w_push(v)` at the weak and the strong corner (DESIGN §3.4); `None`
    /// for a zero twist. With these, testing several pushers costs one
    /// margin per corner and pusher.
    #[inline]
    pub fn required_wrenches(&self, v: Twist) -> Option<[Wrench; 2]> {
        Some([self.weak.required_wrench(v)?, self.strong.required_wrench(v)?])
    }

    /// The robust stick margin: the smaller of the two corners' exact
    /// margins against `low` (a pusher's lowest-friction cone,
    /// [`RobustScenario::pusher_cone`]). `≥ −STICK_TOL` sticks for the whole
    /// box.
    #[inline]
    pub fn stick_margin(&self, low: &FrictionCone, v: Twist) -> f64 {
        stick_margin(&self.weak, low, v).min(stick_margin(&self.strong, low, v))
    }

    /// The robust stick test: does `v` stick for every member of the box?
    /// Two exact tests (DESIGN §3.7).
    #[inline]
    pub fn sticks(&self, low: &FrictionCone, v: Twist) -> bool {
        self.stick_margin(low, v) >= -STICK_TOL
    }

    /// The nominal grips `N` (per finger) for which every member of the box
    /// around `N` sticks: `I_weak / (1 − g) ∩ I_strong / (1 + g)` (module
    /// docs). `None` when no grip does. With a zero box it is
    /// [`grip_interval`] itself.
    pub fn grip_interval(&self, low: &FrictionCone, v: Twist) -> Option<GripInterval> {
        let w = grip_interval(&self.weak, low, v)?;
        let s = grip_interval(&self.strong, low, v)?;
        // Corner grips `N · scale` in `[min, max]` ⇔ `N` in `[min, max] / scale`.
        let min = (w.min / self.weak_scale).max(s.min / self.strong_scale);
        let max = match (w.max, s.max) {
            (Some(a), Some(b)) => Some((a / self.weak_scale).min(b / self.strong_scale)),
            (Some(a), None) => Some(a / self.weak_scale),
            (None, Some(b)) => Some(b / self.strong_scale),
            (None, None) => None,
        };
        if max.is_some_and(|m| m < min) || !min.is_finite() {
            return None;
        }
        Some(GripInterval { min, max })
    }
}

/// The robust cone of one pusher at one pose: the intersection of the two
/// corners' exact cones (DESIGN §3.7). Its boundary is sampled at any
/// resolution; membership ([`contains`](Self::contains)) is exact.
///
/// Frame and units as [`CurvedCone`]: twists at the COM, object axes, unit
/// SI norm.
#[derive(Debug, Clone, PartialEq)]
pub struct RobustCone {
    /// The weak corner's curved faces (in [`FrictionCone::facets`] order),
    /// then the strong corner's, each keeping only the rays the other
    /// corner's exact test accepts. A face may be empty (wholly outside the
    /// other cone) or broken (the other cone cuts across it).
    pub faces: Vec<Vec<Ray>>,
    grasp: RobustGrasp,
    pusher: FrictionCone,
}

impl RobustCone {
    /// The robust cone of `low` (a lowest-friction cone,
    /// [`RobustScenario::pusher_cone`]) with `samples ≥ 2` rays per corner
    /// face. `None` when the box does not hold the object at its weak
    /// corner: then, as for a nominal grasp that slips, there is no cone.
    pub fn new(grasp: &RobustGrasp, low: &FrictionCone, samples: usize) -> Option<Self> {
        let weak = WrenchSet::new(&grasp.weak)?;
        // ρ_hi ≥ ρ_lo, so the strong corner holds whenever the weak one does.
        let strong = WrenchSet::new(&grasp.strong)?;
        let mut faces = Vec::with_capacity(2 * low.facets().len());
        for (set, other) in [(&weak, &grasp.strong), (&strong, &grasp.weak)] {
            for face in CurvedCone::new(set, low, samples).faces {
                faces.push(
                    face.into_iter()
                        .filter(|r| stick_margin(other, low, r.twist) >= -STICK_TOL)
                        .collect(),
                );
            }
        }
        Some(Self {
            faces,
            grasp: *grasp,
            pusher: *low,
        })
    }

    /// Exact membership: the robust stick test.
    pub fn contains(&self, v: Twist) -> bool {
        self.grasp.sticks(&self.pusher, v)
    }

    /// True when no sampled boundary ray survived: at this resolution the
    /// corners' cones do not overlap.
    pub fn is_empty(&self) -> bool {
        self.faces.iter().all(Vec::is_empty)
    }
}

/// The largest half-width of `field` (others as in `uncertainty`), on a
/// grid of `0.001` and at most [`MAX_HALF_WIDTH`], for which the box still
/// holds the object at `pose` with nominal grip `grip`; `None` when none
/// does (not even 0), or for `grip` on a table, which has no grip.
///
/// From the module docs: the weak corner holds iff
/// `q > s₀ = N_hold / N`, with `q = (1 − f)(1 − g)/(1 + h)` on fingers and
/// `q = 1 − f` on a table (the weight cancels). Solved for the one field,
/// rounded down, and confirmed by building the weak corner.
pub fn largest_holding_half_width(
    scenario: &Scenario,
    pose: &Pose,
    grip: f64,
    uncertainty: &Uncertainty,
    field: BoxField,
) -> Option<f64> {
    let finger = pose.finger_on_object(scenario.grasp.at);
    let nominal = scenario.grasp_with_finger_at(finger, grip);
    let s0 = nominal.gravity_level().sqrt();
    let (f, g, h) = (uncertainty.friction, uncertainty.grip, uncertainty.mass);
    let table = scenario.gravity.support() == SupportKind::Table;
    // The supremum of the field's half-widths that hold.
    let sup = match (field, table) {
        (BoxField::Grip, true) => return None,
        (BoxField::Friction, true) => 1.0 - s0,
        // The mass cancels on a table: all or nothing.
        (BoxField::Mass, true) => {
            if 1.0 - f > s0 {
                f64::INFINITY
            } else {
                return None;
            }
        }
        (BoxField::Friction, false) => 1.0 - s0 * (1.0 + h) / (1.0 - g),
        (BoxField::Grip, false) => 1.0 - s0 * (1.0 + h) / (1.0 - f),
        (BoxField::Mass, false) => (1.0 - f) * (1.0 - g) / s0 - 1.0,
    };
    if sup.is_nan() {
        return None;
    }
    // Holding is strict, so the supremum itself does not hold: step below
    // it, then confirm with the real corner (rounding could disagree).
    let mut k = (sup.min(MAX_HALF_WIDTH + 1e-3) * 1e3).floor();
    if k / 1e3 >= sup {
        k -= 1.0;
    }
    k = k.min(MAX_HALF_WIDTH * 1e3);
    let holds = |x: f64| {
        scenario
            .grasp_with_factors(finger, grip, &uncertainty.with(field, x).weak_corner())
            .holds()
    };
    while k >= 0.0 {
        if holds(k / 1e3) {
            return Some(k / 1e3);
        }
        k -= 1.0;
    }
    None
}

/// What [`monte_carlo`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct MonteCarlo {
    /// Parameter sets drawn.
    pub samples: usize,
    /// Parameter sets under which some edge of the plan slips somewhere.
    pub slipping_samples: usize,
    /// Per plan step (index into [`PlanResult::steps`]; 0, the start, has no
    /// edge): how many parameter sets make the edge into it slip.
    pub slips_per_edge: Vec<usize>,
    /// The step whose incoming edge slips most often (the first on a tie);
    /// `None` when nothing slips.
    pub worst_edge: Option<usize>,
}

/// Replay `plan`'s edges under `samples` parameter sets drawn uniformly in
/// the box (seeded by `seed`, ChaCha8): every friction coefficient (fingers
/// and each pusher) on its own, the grip and the mass. Each edge is checked
/// where the planner checks it (DESIGN §4, feasibility): at the start, the
/// end and every quarter step between (`config.step`, 4 to 256 intervals),
/// along the finger's path on the object ([`Pose::finger_path`]), by the
/// exact test of §3.4. The finger patch does not depend on the parameters,
/// so it is not re-checked. Fails only if a pusher cone at a drawn friction
/// is degenerate.
pub fn monte_carlo(
    scenario: &Scenario,
    plan: &PlanResult,
    config: &PlannerConfig,
    uncertainty: &Uncertainty,
    samples: usize,
    seed: u64,
) -> Result<MonteCarlo, HullError> {
    let (at, com) = (scenario.grasp.at, scenario.object.com);
    let metric = Metric {
        length: scenario.object.characteristic_length(),
    };
    // The check points of every edge, once: (step index, pusher, twist, fingers).
    let edges: Vec<(usize, usize, Twist, Vec<Vec2>)> = plan
        .steps
        .windows(2)
        .enumerate()
        .filter_map(|(k, w)| {
            let push = w[1].push?;
            let from = w[0].pose;
            let end = from.integrate(push.twist, 1.0, at, com);
            // As the planner's `grid`: a quarter step apart, 4 to 256 intervals.
            let n = (4.0 * metric.distance(&from, &end) / config.step)
                .ceil()
                .clamp(4.0, 256.0) as u32;
            let fingers = from.finger_path(push.twist, n, at, com).collect();
            Some((k + 1, push.pusher, push.twist, fingers))
        })
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Uniform in [1 − x, 1 + x]; exactly 1 when x = 0.
    let mut draw = |x: f64| 1.0 + x * (2.0 * rng.random::<f64>() - 1.0);
    let mut slips_per_edge = vec![0; plan.steps.len()];
    let mut slipping_samples = 0;
    let mut cones = Vec::with_capacity(scenario.pushers.len());
    for _ in 0..samples {
        let factors = Factors {
            finger_friction: draw(uncertainty.friction),
            grip: draw(uncertainty.grip),
            mass: draw(uncertainty.mass),
            pusher_friction: 1.0,
        };
        cones.clear();
        for i in 0..scenario.pushers.len() {
            cones.push(scaled_cone(scenario, i, draw(uncertainty.friction))?);
        }
        let mut slipped = false;
        for (k, pusher, v, fingers) in &edges {
            let slips = fingers.iter().any(|&finger| {
                let grasp = scenario.grasp_with_factors(finger, config.grip, &factors);
                stick_margin(&grasp, &cones[*pusher], *v) < -STICK_TOL
            });
            if slips {
                slips_per_edge[*k] += 1;
                slipped = true;
            }
        }
        slipping_samples += usize::from(slipped);
    }
    let worst_edge = slips_per_edge
        .iter()
        .enumerate()
        .filter(|&(_, &n)| n > 0)
        .max_by_key(|&(k, &n)| (n, std::cmp::Reverse(k)))
        .map(|(k, _)| k);
    Ok(MonteCarlo {
        samples,
        slipping_samples,
        slips_per_edge,
        worst_edge,
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::float_cmp)] // exact equality is the point of some checks
mod tests {
    use super::*;
    use crate::scenario::shipped;
    use crate::stick::sticks;

    const ALL: [&str; 5] = [
        "rect-validation.toml",
        "rect-regrasp.toml",
        "square-offset-high-friction.toml",
        "square-offset-low-friction.toml",
        "t-shape-regrasp.toml",
    ];

    /// A spread of twists (SI) in every direction.
    fn twists() -> impl Iterator<Item = Twist> {
        (0..400).map(|i| {
            let t = f64::from(i);
            Twist::new((t * 0.7).sin(), (t * 1.3).cos(), 20.0 * (t * 0.37).sin())
        })
    }

    #[test]
    fn a_zero_box_is_the_nominal_test_bit_for_bit() {
        for name in ALL {
            let s = shipped(name);
            let r = RobustScenario::new(&s, Uncertainty::ZERO).unwrap();
            let pose = s.task.start;
            let g = s.grasp_at(&pose, s.grasp.force);
            let rg = r.grasp_at(&pose, s.grasp.force);
            assert_eq!(rg.weak, g);
            assert_eq!(rg.strong, g);
            assert_eq!(rg.holds(), g.holds());
            assert_eq!(rg.min_grip_to_hold(), g.min_grip_to_hold());
            for (i, p) in s.pushers.iter().enumerate() {
                assert_eq!(r.pusher_cone(i), &p.friction_cone);
                for v in twists() {
                    assert_eq!(rg.sticks(r.pusher_cone(i), v), sticks(&g, &p.friction_cone, v));
                    assert_eq!(
                        rg.grip_interval(r.pusher_cone(i), v),
                        grip_interval(&g, &p.friction_cone, v)
                    );
                }
            }
        }
    }

    #[test]
    fn the_robust_test_implies_the_nominal_one_and_shrinks_with_the_box() {
        let s = shipped("t-shape-regrasp.toml");
        let pose = s.task.start;
        let boxes = [0.0, 0.05, 0.1, 0.2, 0.4].map(|x| Uncertainty {
            friction: x,
            grip: x,
            mass: x,
        });
        for i in 0..s.pushers.len() {
            let mut previous: Option<Vec<bool>> = None;
            for u in boxes {
                let r = RobustScenario::new(&s, u).unwrap();
                let rg = r.grasp_at(&pose, s.grasp.force);
                let verdicts: Vec<bool> = twists().map(|v| rg.sticks(r.pusher_cone(i), v)).collect();
                if let Some(prev) = &previous {
                    // Nested boxes: whatever sticks for the larger sticks for the smaller.
                    assert!(verdicts.iter().zip(prev).all(|(now, before)| !now || *before));
                }
                previous = Some(verdicts);
            }
        }
    }

    #[test]
    fn the_robust_grip_interval_is_where_both_corners_stick() {
        let s = shipped("rect-validation.toml");
        let u = Uncertainty {
            friction: 0.1,
            grip: 0.2,
            mass: 0.1,
        };
        let r = RobustScenario::new(&s, u).unwrap();
        let pose = s.task.start;
        let mut checked = 0;
        for v in twists() {
            for i in 0..s.pushers.len() {
                let low = r.pusher_cone(i);
                let Some(iv) = r.grasp_at(&pose, 45.0).grip_interval(low, v) else {
                    continue;
                };
                // Inside (just) the interval every grip's box sticks; just
                // outside some corner slips.
                let hi = iv.max.unwrap_or(iv.min * 4.0 + 10.0);
                for t in [0.01, 0.5, 0.99] {
                    let n = iv.min + t * (hi - iv.min);
                    if n > 0.0 {
                        assert!(r.grasp_at(&pose, n).sticks(low, v), "{v:?} at {n} N");
                    }
                }
                if iv.min > 1e-6 {
                    assert!(!r.grasp_at(&pose, iv.min * 0.99).sticks(low, v));
                }
                if let Some(max) = iv.max {
                    assert!(!r.grasp_at(&pose, max * 1.01).sticks(low, v));
                }
                checked += 1;
            }
        }
        assert!(checked > 20, "{checked}");
    }

    #[test]
    fn robust_cone_rays_lie_on_the_robust_boundary() {
        let s = shipped("rect-regrasp.toml");
        let u = Uncertainty {
            friction: 0.15,
            grip: 0.1,
            mass: 0.1,
        };
        let r = RobustScenario::new(&s, u).unwrap();
        let rg = r.grasp_at(&s.task.start, s.grasp.force);
        for i in 0..s.pushers.len() {
            let low = r.pusher_cone(i);
            let cone = RobustCone::new(&rg, low, 64).unwrap();
            assert_eq!(cone.faces.len(), 2 * low.facets().len());
            assert!(!cone.is_empty());
            for ray in cone.faces.iter().flatten() {
                let m = rg.stick_margin(low, ray.twist);
                assert!(m.abs() < 1e-9, "{m}");
                assert!(cone.contains(ray.twist));
            }
        }
    }

    #[test]
    fn a_box_that_cannot_hold_has_no_cone_and_says_how_wide_would_hold() {
        let s = shipped("rect-validation.toml");
        let pose = s.task.start;
        // Holding at the COM needs 1.109 N; at 1.3 N the margin is 15 %.
        let grip = 1.3;
        let s0 = 0.113 * 9.81 / (2.0 * 0.5) / grip;
        let u = Uncertainty {
            friction: 0.1,
            grip: 0.1,
            mass: 0.0,
        };
        let r = RobustScenario::new(&s, u).unwrap();
        let rg = r.grasp_at(&pose, grip);
        assert!(s.grasp_at(&pose, grip).holds());
        assert!(!rg.holds());
        assert!(RobustCone::new(&rg, r.pusher_cone(0), 16).is_none());
        assert!((rg.min_grip_to_hold() - s0 * grip / 0.81).abs() < 1e-9);
        let f = largest_holding_half_width(&s, &pose, grip, &u, BoxField::Friction).unwrap();
        let exact = 1.0 - s0 / 0.9;
        assert!(f < exact && f > exact - 1.001e-3, "{f} vs {exact}");
        let m = largest_holding_half_width(&s, &pose, grip, &u, BoxField::Mass);
        assert_eq!(m, None); // even an exact mass does not save this box
        let u = Uncertainty {
            friction: 0.05,
            grip: 0.0,
            mass: 0.5,
        };
        let m = largest_holding_half_width(&s, &pose, grip, &u, BoxField::Mass).unwrap();
        let exact = 0.95 / s0 - 1.0;
        assert!(m < exact && m > exact - 1.001e-3, "{m} vs {exact}");
        assert!(
            RobustScenario::new(&s, u.with(BoxField::Mass, m))
                .unwrap()
                .grasp_at(&pose, grip)
                .holds()
        );
        assert!(
            !RobustScenario::new(&s, u.with(BoxField::Mass, m + 2e-3))
                .unwrap()
                .grasp_at(&pose, grip)
                .holds()
        );
        // Ample grip: the whole range holds.
        let g = largest_holding_half_width(&s, &pose, 45.0, &u, BoxField::Grip);
        assert_eq!(g, Some(MAX_HALF_WIDTH));
    }

    #[test]
    fn monte_carlo_slips_only_where_the_robust_test_fails() {
        use crate::planner::plan;
        let s = shipped("square-offset-low-friction.toml");
        let config = PlannerConfig::for_scenario(&s);
        let r = plan(&s, &config, &mut |_| false).unwrap();
        assert!(r.found);
        let u = Uncertainty {
            friction: 0.2,
            grip: 0.2,
            mass: 0.2,
        };
        let mc = monte_carlo(&s, &r, &config, &u, 400, 1).unwrap();
        assert_eq!(mc.samples, 400);
        assert!(mc.slipping_samples > 0 && mc.slipping_samples <= 400);
        assert_eq!(mc, monte_carlo(&s, &r, &config, &u, 400, 1).unwrap());
        let worst = mc.worst_edge.unwrap();
        assert_eq!(mc.slips_per_edge.iter().max(), Some(&mc.slips_per_edge[worst]));
        // An edge robust at every check point cannot slip for any member.
        let robust = RobustScenario::new(&s, u).unwrap();
        let (at, com) = (s.grasp.at, s.object.com);
        let metric = Metric {
            length: s.object.characteristic_length(),
        };
        for (k, w) in r.steps.windows(2).enumerate() {
            let push = w[1].push.unwrap();
            let end = w[0].pose.integrate(push.twist, 1.0, at, com);
            let n = (4.0 * metric.distance(&w[0].pose, &end) / config.step)
                .ceil()
                .clamp(4.0, 256.0) as u32;
            let robust_edge = w[0].pose.finger_path(push.twist, n, at, com).all(|f| {
                robust
                    .grasp_with_finger_at(f, config.grip)
                    .sticks(robust.pusher_cone(push.pusher), push.twist)
            });
            if robust_edge {
                assert_eq!(mc.slips_per_edge[k + 1], 0, "edge {}", k + 1);
            }
        }
        // A zero box is the nominal plan, which sticks with a margin.
        let zero = monte_carlo(&s, &r, &config, &Uncertainty::ZERO, 50, 1).unwrap();
        assert_eq!((zero.slipping_samples, zero.worst_edge), (0, None));
    }

    #[test]
    fn half_widths_are_validated_like_the_files_other_numbers() {
        let u = |f, g, m| UncertaintyFile {
            friction: f,
            grip: g,
            mass: m,
        };
        let ok = Uncertainty::from_file(&u(Some(0.15), None, Some(0.9)), SupportKind::Fingers).unwrap();
        assert_eq!((ok.friction, ok.grip, ok.mass), (0.15, 0.0, 0.9));
        let e = Uncertainty::from_file(&u(None, Some(0.95), None), SupportKind::Fingers).unwrap_err();
        assert_eq!(e.to_string(), "grip: 0.95 is out of range [0, 0.9]");
        let e = Uncertainty::from_file(&u(Some(-0.1), None, None), SupportKind::Fingers).unwrap_err();
        assert_eq!(e.key, "friction");
        let e = Uncertainty::from_file(&u(None, None, Some(f64::NAN)), SupportKind::Fingers).unwrap_err();
        assert_eq!(e.to_string(), "mass: must be a finite number, got NaN");
        let e = Uncertainty::from_file(&u(None, Some(0.1), None), SupportKind::Table).unwrap_err();
        assert_eq!(e.key, "grip");
        assert!(Uncertainty::from_file(&u(Some(0.2), Some(0.0), Some(0.3)), SupportKind::Table).is_ok());
    }
}
