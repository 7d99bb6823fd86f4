//! Every quasi-static outcome of a push, DESIGN §3.8: given the gripper's
//! motion against a fixed pusher, what can the object do — stick, ride along
//! with the fingers, pivot about an end of a line pusher (sticking or
//! sliding there), slide along the pusher, or, against a point pusher, turn
//! about the contact — and with what twist and pusher force.
//!
//! **Command.** The gripper's motion is given as the twist `v` the object
//! would have relative to the gripper if it stayed still in the world
//! (stuck to the pusher). If the object moves in the world with `ξ`, its
//! twist relative to the gripper is `u = v + ξ` (at the COM, object axes).
//!
//! **Balance.** For `u ≠ 0` the pusher must supply `w_push(u) = JᵀŴ(Ju) −
//! w_g` (§3.4), which depends on the direction of `u` only. Each mode fixes
//! `ξ` to a 1- or 2-dimensional family and the pusher wrench to a known
//! face, edge or ray of `W_p`; writing the pusher wrench first, the
//! support's answer to it (the quadratic of §3.5, both roots when the grasp
//! cannot hold the object alone) gives the direction `û` of `u`, and the
//! mode is consistent when `κ û − v` lies in the mode's `ξ` family with the
//! right signs, `κ > 0`. For a ray (sliding at a point) that is one 3×3
//! linear solve; for a face (sticking at a point, or a line sliding) it is
//! one root of `det[û(β), ξ, v] = 0` over the face's parameter `β ∈ [0, 1]`,
//! found by sampling and regula falsi. No complementarity solver.

use crate::friction_cone::{FrictionCone, PusherShape};
use crate::grasp::Grasp;
use crate::gravity::SupportKind;
use crate::scenario::Pusher;
use crate::spatial::{Twist, Vec2, Vec3, Wrench, perp};
use crate::stick::sticks;
use std::ops::ControlFlow;

/// Samples of a face's parameter `β ∈ [0, 1]` where the root search looks
/// for sign changes. Two roots closer than `1/(SAMPLES − 1)` in `β` can be
/// missed (the enumeration would then say fewer outcomes than there are);
/// a test checks these find what 65 samples find on the shipped scenarios.
const SAMPLES: usize = 5;

/// Relative tolerance of the admission tests (sign of a rate, a
/// separating speed): a cosine-like size against `|v|`, like `STICK_TOL`.
const ADMIT_TOL: f64 = 1e-9;

/// Where along the pusher's tangent `t = perp(n)` (DESIGN §2, `n` the
/// pusher's normal) the object slides relative to the pusher.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// Toward `+t`.
    Plus,
    /// Toward `−t`.
    Minus,
}

impl Side {
    /// `+1` or `−1`.
    pub fn sign(self) -> f64 {
        match self {
            Self::Plus => 1.0,
            Self::Minus => -1.0,
        }
    }

    /// `+t` or `-t`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Plus => "+t",
            Self::Minus => "-t",
        }
    }
}

/// What the object does (DESIGN §3.8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Mode {
    /// The contact sticks: the object stays still in the world, `u = v`.
    Stick,
    /// The object stays in the fingers and leaves the pusher (`u = 0`, no
    /// pusher force).
    RideAlong,
    /// The object slides along the pusher toward `side`. A line pusher
    /// keeps both ends on the face (the object translates in the world); a
    /// point pusher lets it turn as well.
    Slide(Side),
    /// The object turns about contact point `end` (0: `a`, 1: `b` of a
    /// line pusher; 0 for a point pusher), the other end of a line pusher
    /// leaving the face; `slide`: while sliding there (line pushers only, a
    /// point pusher's sliding outcomes are [`Mode::Slide`]).
    Pivot {
        /// 0 for `a` (or the point), 1 for `b`.
        end: usize,
        /// `None`: the end sticks.
        slide: Option<Side>,
    },
}

impl Mode {
    /// The name used in `mcone check --json` (DESIGN §6.2): `stick`,
    /// `ride-along`, `slide +t`, `pivot a`, `pivot b, slide -t`; against a
    /// point pusher `pivot` (turning about the point while it sticks).
    pub fn name(&self, point: bool) -> String {
        match self {
            Self::Stick => "stick".into(),
            Self::RideAlong => "ride-along".into(),
            Self::Slide(s) => format!("slide {}", s.name()),
            Self::Pivot { slide: None, .. } if point => "pivot".into(),
            Self::Pivot { end, slide } => {
                let end = if *end == 0 { "a" } else { "b" };
                match slide {
                    None => format!("pivot {end}"),
                    Some(s) => format!("pivot {end}, slide {}", s.name()),
                }
            }
        }
    }
}

/// [`Mode::RideAlong`] in words for the support (DESIGN §3.3, §3.8): the
/// object keeps still relative to the support (`u = 0`) and leaves the
/// pusher, which in a grasp is riding along in the fingers, and on a table
/// (nothing grips the object there) is staying put on the table while the
/// pusher moves off it. `mcone check` and the viewer both word it so.
pub fn ride_along_words(support: SupportKind) -> &'static str {
    match support {
        SupportKind::Fingers => "rides along in the fingers",
        SupportKind::Table => "stays put on the table",
    }
}

/// One consistent outcome of a push.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// What the object does.
    pub mode: Mode,
    /// The object's twist relative to the gripper, at the COM, object axes
    /// (SI), at the commanded speed: `v` itself when it sticks, `0` when it
    /// rides along.
    pub twist: Twist,
    /// The pusher's wrench on the object at the COM, object axes (N, N,
    /// N·m); zero when it rides along.
    pub force: Wrench,
}

/// A pusher's contact as the outcomes need it: its points, normal and the
/// wrench cone its forces are taken from, and the COM.
#[derive(Debug, Clone, Copy)]
pub struct Contact<'a> {
    /// Contact points (object coordinates, m).
    pub shape: PusherShape,
    /// Unit normal into the object.
    pub normal: Vec2,
    /// The object's COM (object coordinates, m).
    pub com: Vec2,
    /// Its `W_p`: generators `a+, a−, b+, b−` (or `p+, p−`), DESIGN §3.2.
    pub cone: &'a FrictionCone,
}

impl<'a> Contact<'a> {
    /// The contact of a scenario's pusher, for an object with its COM at `com`.
    pub fn new(pusher: &'a Pusher, com: Vec2) -> Self {
        Self {
            shape: pusher.shape,
            normal: pusher.normal,
            com,
            cone: &pusher.friction_cone,
        }
    }

    /// The same contact with another cone of the same geometry (a robust
    /// run's lowest-friction cone, DESIGN §3.7).
    pub fn with_cone(self, cone: &'a FrictionCone) -> Self {
        Self { cone, ..self }
    }

    /// The contact points and how many there are (1 or 2).
    fn points(&self) -> ([Vec2; 2], usize) {
        match self.shape {
            PusherShape::Point(p) => ([p, p], 1),
            PusherShape::Line(a, b) => ([a, b], 2),
        }
    }

    /// True for a point pusher.
    pub fn is_point(&self) -> bool {
        matches!(self.shape, PusherShape::Point(_))
    }
}

/// Every consistent outcome of the push `v` against `contact` (DESIGN
/// §3.8), stick first when it sticks, then ride-along, then the sliding
/// and pivoting modes. Empty for a zero or non-finite `v`. Allocates the
/// result; [`is_certain`] does not.
pub fn outcomes(grasp: &Grasp, contact: &Contact<'_>, v: Twist) -> Vec<Outcome> {
    outcomes_with(grasp, contact, v, SAMPLES)
}

/// [`outcomes`] with `samples` points per face.
fn outcomes_with(grasp: &Grasp, contact: &Contact<'_>, v: Twist, samples: usize) -> Vec<Outcome> {
    let mut out: Vec<Outcome> = Vec::new();
    let size = v.norm();
    let _ = enumerate(grasp, contact, v, samples, &mut |o| {
        // A root at a face's edge can be found from both sides.
        let seen = out
            .iter()
            .any(|p| p.mode == o.mode && (p.twist.0 - o.twist.0).norm() <= 1e-7 * size);
        if !seen {
            out.push(o);
        }
        ControlFlow::Continue(())
    });
    out
}

/// True when the push `v` is *certain* (DESIGN §3.8): it sticks by the
/// exact test and no other outcome is consistent. Stops at the first other
/// outcome; no allocation.
pub fn is_certain(grasp: &Grasp, contact: &Contact<'_>, v: Twist) -> bool {
    let mut stick = false;
    let flow = enumerate(grasp, contact, v, SAMPLES, &mut |o| {
        if o.mode == Mode::Stick {
            stick = true;
            ControlFlow::Continue(())
        } else {
            ControlFlow::Break(())
        }
    });
    stick && flow.is_continue()
}

/// The support's side of the balance: the quadratic of DESIGN §3.5 for any
/// sign of `γ`, in twist coordinates scaled by `scale` (`(1, 1, L)`).
struct Balance<'g> {
    grasp: &'g Grasp,
    /// `b = J⁻ᵀ w_g`.
    b: Vec3,
    h_inv: Vec3,
    /// `γ = bᵀH⁻¹b − 1`.
    gamma: f64,
    scale: Vec3,
}

/// A pusher wrench (N, N, N·m) and the unit scaled twist direction `û`
/// of the object relative to the gripper it makes the support slide with.
type Answer = (Vec3, Vec3);

impl<'g> Balance<'g> {
    fn new(grasp: &'g Grasp, scale: Vec3) -> Option<Self> {
        let b = grasp.jacobian.wrench_at_contact(grasp.gravity).0;
        let h_inv = grasp.surface.h_inv();
        let gamma = b.component_mul(&b).dot(&h_inv) - 1.0;
        (gamma.is_finite() && h_inv.iter().all(|x| x.is_finite())).then_some(Self {
            grasp,
            b,
            h_inv,
            gamma,
            scale,
        })
    }

    /// How many roots of the quadratic there can be: one when the grasp
    /// holds the object (`γ < 0`), else two.
    fn branches(&self) -> usize {
        if self.gamma < 0.0 { 1 } else { 2 }
    }

    /// The pusher wrench `k e`, `k > 0`, that with gravity puts the support
    /// wrench on the limit surface, and the twist it slides the support
    /// with: root `branch` of the quadratic (the only one when the grasp
    /// holds the object, `γ < 0`; else the smaller or the larger, when
    /// real and positive).
    fn answer(&self, e: Vec3, branch: usize) -> Option<Answer> {
        let e = e.try_normalize(0.0)?;
        let j = &self.grasp.jacobian;
        let u = j.wrench_at_contact(Wrench(e)).0;
        let hu = u.component_mul(&self.h_inv);
        let (alpha, beta, gamma) = (u.dot(&hu), 2.0 * hu.dot(&self.b), self.gamma);
        let disc = beta * beta - 4.0 * alpha * gamma;
        if !(disc >= 0.0 && alpha > 0.0) {
            return None;
        }
        let sq = disc.sqrt();
        // Cancellation-free roots (§3.5); both positive only when γ ≥ 0 > β.
        let k = match (gamma < 0.0, branch) {
            (true, 0) if beta > 0.0 => 2.0 * gamma / (-beta - sq),
            (true, 0) => (-beta + sq) / (2.0 * alpha),
            (false, 0) if beta < 0.0 => 2.0 * gamma / (-beta + sq),
            (false, 1) if beta < 0.0 => (-beta + sq) / (2.0 * alpha),
            _ => return None,
        };
        if !(k > 0.0 && k.is_finite()) {
            return None;
        }
        let vc = (u * k + self.b).component_mul(&self.h_inv);
        let twist = j.twist_at_com(Twist(vc)).0.component_mul(&self.scale);
        Some((e * k, twist.try_normalize(0.0)?))
    }
}

/// What a mode asks of one solution, and how to name it.
struct Check {
    mode: Mode,
    /// Required sign of each coefficient of the `ξ` basis (`0`: any, but
    /// nonzero when `nonzero`).
    signs: [f64; 2],
    /// Which coefficient must be nonzero (a pivot's rate), if any.
    nonzero: Option<usize>,
}

/// The enumeration (DESIGN §3.8), each outcome handed to `visit` in turn
/// until it breaks.
fn enumerate(
    grasp: &Grasp,
    contact: &Contact<'_>,
    v: Twist,
    samples: usize,
    visit: &mut dyn FnMut(Outcome) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let size = v.norm();
    if !(size > 0.0 && size.is_finite()) {
        return ControlFlow::Continue(());
    }
    let (points, n_points) = contact.points();
    let points = &points[..n_points];
    let (n, com) = (contact.normal, contact.com);
    let t = perp(n);
    // Stick (§3.4).
    if sticks(grasp, contact.cone, v)
        && let Some(force) = grasp.required_wrench(v)
    {
        visit(Outcome {
            mode: Mode::Stick,
            twist: v,
            force,
        })?;
    }
    // The velocity of body point `p` under twist `x` (given at the COM).
    let at = |x: Vec3, p: Vec2| Vec2::new(x.x, x.y) + perp(p - com) * x.z;
    // Ride along: the fingers hold the object, which moves with them (in
    // the world, with −v); no pusher point may move into the pusher.
    let length = points.iter().map(|p| (p - com).norm()).fold(1e-3, f64::max);
    let scale = Vec3::new(1.0, 1.0, length);
    let vs = v.0.component_mul(&scale);
    let vsize = vs.norm();
    if grasp.holds() && points.iter().all(|&p| -at(v.0, p).dot(&n) >= -ADMIT_TOL * vsize) {
        visit(Outcome {
            mode: Mode::RideAlong,
            twist: Twist::default(),
            force: Wrench::default(),
        })?;
    }
    let Some(balance) = Balance::new(grasp, scale) else {
        return ControlFlow::Continue(());
    };
    let g = contact.cone.generators();
    // Unit twists of the world motions, scaled: turning about point `p`,
    // and translating along `t`.
    // Unit vectors, so each coefficient is a scaled speed like `|v|`.
    let turn = |p: Vec2| {
        let r = perp(com - p);
        Vec3::new(r.x, r.y, 1.0).component_mul(&scale).normalize()
    };
    let along = Vec3::new(t.x, t.y, 0.0);
    let emit = |visit: &mut dyn FnMut(Outcome) -> ControlFlow<()>,
                check: &Check,
                force: Vec3,
                u: Vec3,
                c: [f64; 2]| {
        let ok = check
            .signs
            .iter()
            .zip(c)
            .all(|(s, x)| *s == 0.0 || s * x > ADMIT_TOL * vsize)
            && check.nonzero.is_none_or(|k| c[k].abs() > ADMIT_TOL * vsize);
        if !ok {
            return ControlFlow::Continue(());
        }
        visit(Outcome {
            mode: check.mode,
            twist: Twist(u.component_div(&scale)),
            force: Wrench(force),
        })
    };
    let sides = [Side::Plus, Side::Minus];
    // Pivot about an end while sliding there (a point pusher: slide), the
    // pusher wrench on one edge generator: κ û = v + ω ρ + s t, linear.
    for (end, &p) in points.iter().enumerate() {
        // The other end must leave the face: ω perp(o − p)·n > 0.
        let separate = points
            .get(1 - end)
            .filter(|_| n_points == 2)
            .map(|&o| sign_of(perp(o - p).dot(&n)));
        for side in sides {
            // Sliding toward +t, friction leans toward −t: the `−` generator.
            let e = g[2 * end + usize::from(side == Side::Plus)].0;
            let check = match separate {
                Some(s) => Check {
                    mode: Mode::Pivot {
                        end,
                        slide: Some(side),
                    },
                    signs: [s, side.sign()],
                    nonzero: None,
                },
                None => Check {
                    mode: Mode::Slide(side),
                    signs: [0.0, side.sign()],
                    nonzero: None,
                },
            };
            for (force, dir) in (0..balance.branches()).filter_map(|k| balance.answer(e, k)) {
                if let Some((kappa, c)) = solve3(dir, turn(p), along, vs)
                    && kappa > ADMIT_TOL * vsize
                {
                    emit(visit, &check, force, dir * kappa, c)?;
                }
            }
        }
    }
    // A line pusher slides with both ends on the face: the wrench on the
    // face (a∓, b∓), ξ = s t.
    if n_points == 2 {
        for side in sides {
            let k = usize::from(side == Side::Plus);
            let check = Check {
                mode: Mode::Slide(side),
                signs: [side.sign(), 0.0],
                nonzero: None,
            };
            face(
                &balance,
                [g[k].0, g[2 + k].0],
                along,
                vs,
                samples,
                &mut |force, u, c| emit(visit, &check, force, u, [c, 0.0]),
            )?;
        }
    }
    // Pivot about a contact point that sticks: the wrench in that point's
    // Coulomb cone (p+, p−), ξ = ω ρ_p.
    for (end, &p) in points.iter().enumerate() {
        let check = match points.get(1 - end).filter(|_| n_points == 2) {
            Some(&o) => Check {
                mode: Mode::Pivot { end, slide: None },
                signs: [sign_of(perp(o - p).dot(&n)), 0.0],
                nonzero: None,
            },
            // A point pusher: any nonzero rate (zero is the stick itself).
            None => Check {
                mode: Mode::Pivot { end, slide: None },
                signs: [0.0, 0.0],
                nonzero: Some(0),
            },
        };
        face(
            &balance,
            [g[2 * end].0, g[2 * end + 1].0],
            turn(p),
            vs,
            samples,
            &mut |force, u, c| emit(visit, &check, force, u, [c, 0.0]),
        )?;
    }
    ControlFlow::Continue(())
}

/// `±1`: the sign a pivot's rate must have for the other end of a line
/// pusher to leave the face (`ω perp(o − p)·n > 0`; never `0` for a line
/// of positive length).
fn sign_of(x: f64) -> f64 {
    if x >= 0.0 { 1.0 } else { -1.0 }
}

/// `κ û − c₁ x − c₂ y = v`, solved by Cramer's rule: `(κ, [c₁, c₂])`, or
/// `None` when the three directions are (nearly) coplanar.
fn solve3(u: Vec3, x: Vec3, y: Vec3, v: Vec3) -> Option<(f64, [f64; 2])> {
    let (x, y) = (-x, -y);
    let det = u.dot(&x.cross(&y));
    if det.abs() <= 1e-12 * x.norm() * y.norm() || !det.is_finite() {
        return None;
    }
    let kappa = v.dot(&x.cross(&y)) / det;
    let c1 = u.dot(&v.cross(&y)) / det;
    let c2 = u.dot(&x.cross(&v)) / det;
    Some((kappa, [c1, c2]))
}

/// The roots over a face of `W_p`, the pusher wrench `e(β) = (1 − β) g₀ +
/// β g₁`, of `κ û(β) = v + c ξ` with `κ > 0`: sign changes of
/// `det[û(β), ξ, v]` on `samples` points of `β ∈ [0, 1]`, per root of the
/// support's quadratic, refined by regula falsi (Illinois). Each root goes
/// to `found(force, κ û, c)`.
fn face(
    balance: &Balance<'_>,
    [g0, g1]: [Vec3; 2],
    xi: Vec3,
    v: Vec3,
    samples: usize,
    found: &mut dyn FnMut(Vec3, Vec3, f64) -> ControlFlow<()>,
) -> ControlFlow<()> {
    let normal = xi.cross(&v);
    let Some(normal) = normal.try_normalize(1e-300) else {
        // `v` is itself a motion of the family: only `û ∥ ξ` could
        // balance it, a degenerate case left out.
        return ControlFlow::Continue(());
    };
    let at = |beta: f64, branch: usize| balance.answer(g0 * (1.0 - beta) + g1 * beta, branch);
    let f = |beta: f64, branch: usize| at(beta, branch).map(|(_, u)| u.dot(&normal));
    let vsize = v.norm();
    for branch in 0..balance.branches() {
        let mut prev: Option<(f64, f64)> = None;
        for i in 0..samples {
            let beta = i as f64 / (samples - 1) as f64;
            let Some(fb) = f(beta, branch) else {
                prev = None;
                continue;
            };
            let root = match prev {
                _ if fb == 0.0 => Some(beta),
                Some((b0, f0)) if f0 * fb < 0.0 => illinois(b0, f0, beta, fb, |b| f(b, branch)),
                _ => None,
            };
            prev = Some((beta, fb));
            let Some(root) = root else { continue };
            let Some((force, u)) = at(root, branch) else {
                continue;
            };
            // κ û − c ξ = v in the least-squares sense (exact at a root).
            let (p, q, r, s) = (u.dot(&xi), xi.dot(&xi), u.dot(&v), xi.dot(&v));
            let det = q - p * p;
            if det <= 1e-12 * q {
                continue;
            }
            let kappa = (q * r - p * s) / det;
            let c = (p * r - s) / det;
            if kappa > ADMIT_TOL * vsize && (u * kappa - xi * c - v).norm() <= 1e-6 * vsize {
                found(force, u * kappa, c)?;
            }
        }
    }
    ControlFlow::Continue(())
}

/// A root of `f` between `a` (value `fa`) and `b` (value `fb`) of opposite
/// signs, by the Illinois variant of regula falsi. `None` if `f` is
/// undefined somewhere on the way.
fn illinois(mut a: f64, mut fa: f64, mut b: f64, mut fb: f64, f: impl Fn(f64) -> Option<f64>) -> Option<f64> {
    for _ in 0..40 {
        let c = (a * fb - b * fa) / (fb - fa);
        if !c.is_finite() {
            return Some(b);
        }
        let fc = f(c)?;
        // `f` is a cosine (a unit twist against a unit normal).
        if fc.abs() <= 1e-13 {
            return Some(c);
        }
        if fc * fb < 0.0 {
            (a, fa) = (b, fb);
        } else {
            fa *= 0.5;
        }
        (b, fb) = (c, fc);
        if (b - a).abs() <= 1e-14 {
            break;
        }
    }
    Some(b)
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::grasp::ContactJacobian;
    use crate::limit_surface::LimitSurface;
    use crate::scenario::shipped;
    use crate::{MotionCone, Scenario, WrenchSet};

    /// Two fingers at the COM, μ_c = 0.5, r = 5 mm, c = 0.6 (r c = 3 mm),
    /// 45 N, no gravity.
    fn grasp() -> Grasp {
        Grasp {
            surface: LimitSurface::from_contact(2, 0.5, 45.0, 0.005, 0.6),
            jacobian: ContactJacobian { d: Vec2::zeros() },
            gravity: Wrench::default(),
            grip: 45.0,
        }
    }

    fn contact(cone: &FrictionCone, shape: PusherShape, normal: Vec2) -> Contact<'_> {
        Contact {
            shape,
            normal,
            com: Vec2::zeros(),
            cone,
        }
    }

    fn modes(o: &[Outcome]) -> Vec<Mode> {
        o.iter().map(|o| o.mode).collect()
    }

    #[test]
    fn a_translation_slips_along_a_flat_pusher_on_its_cone_edge() {
        // A bottom pusher 19 mm under the COM, μ_p = 0.8, no gravity; the
        // command is up and to the right, (10, 5) mm/s, steeper than the
        // Coulomb cone allows (10/5 > 0.8). Sliding along the face,
        // ξ = s t with t = perp(n) = (−1, 0), u = (10 − s, 5, 0). With the
        // fingers at the COM the support pushes back along u (H is
        // isotropic in force), so the pusher force ∝ u must lie on the cone
        // edge opposite the slide: u_x / u_z = μ_p, u = (4, 5, 0), s = 6 > 0
        // (toward +t) and friction on the object leans to −t = +x. Its line
        // of action passes through the COM (no moment), hitting the face at
        // x = −μ_p h = −15.2 mm, inside the 50 mm pusher.
        let n = Vec2::new(0.0, 1.0);
        let shape = PusherShape::Line(Vec2::new(-0.025, -0.019), Vec2::new(0.025, -0.019));
        let cone = FrictionCone::new(shape, n, 0.8, Vec2::zeros()).unwrap();
        let o = outcomes(
            &grasp(),
            &contact(&cone, shape, n),
            Twist::from_mm_deg(10.0, 5.0, 0.0),
        );
        assert_eq!(modes(&o), vec![Mode::Slide(Side::Plus)], "{o:?}");
        let [ux, uz, w] = o[0].twist.to_mm_deg();
        assert!(
            (ux - 4.0).abs() < 1e-9 && (uz - 5.0).abs() < 1e-9 && w.abs() < 1e-9,
            "{o:?}"
        );
        let f = o[0].force;
        assert!((f.0.x / f.0.y - 0.8).abs() < 1e-9 && f.0.z.abs() < 1e-12, "{f:?}");
        // The force is the full finger friction, 2 μ_c N = 45 N.
        assert!((f.linear().norm() - 45.0).abs() < 1e-9);
        assert!(!is_certain(
            &grasp(),
            &contact(&cone, shape, n),
            Twist::from_mm_deg(10.0, 5.0, 0.0)
        ));
    }

    /// ω of the hand-derived pivot: the pusher under the COM at depth `h`,
    /// the fingers at the COM, no gravity. The pusher force has no moment
    /// about the contact, so the support's moment about it vanishes:
    /// `a_m² ω_u = h a_f² u_x` with `u = v + ω (−h, 0, 1)`, hence
    /// `ω = h v_x / ((r c)² + h²)` (rad/s for v in m/s).
    fn pivot_rate(h: f64, vx: f64) -> f64 {
        let rc = 0.003;
        h * vx / (rc * rc + h * h)
    }

    #[test]
    fn a_point_pusher_under_the_com_sticks_outside_its_cone_by_turning() {
        let h = 0.019;
        let n = Vec2::new(0.0, 1.0);
        let shape = PusherShape::Point(Vec2::new(0.0, -h));
        let cone = FrictionCone::new(shape, n, 0.8, Vec2::zeros()).unwrap();
        let c = contact(&cone, shape, n);
        // Pushing up and right: outside the motion cone (which needs v_x = 0
        // here: a force through the COM), so it slips by the exact test …
        let v = Twist::from_mm_deg(10.0, 10.0, 0.0);
        assert!(!sticks(&grasp(), &cone, v));
        // … but the object can stick to the point and turn about it.
        let o = outcomes(&grasp(), &c, v);
        let pivot = o
            .iter()
            .find(|o| o.mode == Mode::Pivot { end: 0, slide: None })
            .unwrap_or_else(|| panic!("no pivot in {o:?}"));
        let w = pivot_rate(h, 0.010);
        let expect = Vec3::new(0.010 - w * h, 0.010, w);
        assert!(
            (pivot.twist.0 - expect).norm() < 1e-9 * expect.norm(),
            "{pivot:?} vs {expect:?}"
        );
        // The force passes through the contact: m = (p − com) × f = h f_x.
        let f = pivot.force;
        assert!((f.0.z - h * f.0.x).abs() < 1e-12 && f.0.y > 0.0);
        assert_eq!(Mode::Pivot { end: 0, slide: None }.name(true), "pivot");
    }

    #[test]
    fn a_line_pusher_pivots_about_the_end_under_the_com() {
        // The same pivot with a line pusher from under the COM to 30 mm
        // right: turning counter-clockwise (ω > 0) about a lifts b off.
        let h = 0.019;
        let n = Vec2::new(0.0, 1.0);
        let shape = PusherShape::Line(Vec2::new(0.0, -h), Vec2::new(0.03, -h));
        let cone = FrictionCone::new(shape, n, 0.8, Vec2::zeros()).unwrap();
        let v = Twist::from_mm_deg(10.0, 10.0, 0.0);
        // The force through the COM would hit the face left of a: it slips.
        assert!(!sticks(&grasp(), &cone, v));
        let o = outcomes(&grasp(), &contact(&cone, shape, n), v);
        let pivot = o
            .iter()
            .find(|o| o.mode == Mode::Pivot { end: 0, slide: None })
            .unwrap_or_else(|| panic!("no pivot about a in {o:?}"));
        let w = pivot_rate(h, 0.010);
        assert!(w > 0.0);
        let expect = Vec3::new(0.010 - w * h, 0.010, w);
        assert!(
            (pivot.twist.0 - expect).norm() < 1e-9 * expect.norm(),
            "{pivot:?} vs {expect:?}"
        );
        assert!(o.iter().all(|o| o.mode != Mode::Stick));
        assert_eq!(Mode::Pivot { end: 0, slide: None }.name(false), "pivot a");
    }

    #[test]
    fn lowering_onto_the_bottom_pusher_sticks_or_rides_along_never_both() {
        // Rect-validation, 10 mm/s down relative to the fingers: the pusher
        // must carry m g − 2 μ_c N, so it sticks iff the grasp cannot hold
        // the object, and exactly then the object cannot ride along.
        let s = shipped("rect-validation.toml");
        let p = s.pusher("bottom").unwrap();
        let v = Twist::from_mm_deg(0.0, -10.0, 0.0);
        let hold = s.grasp_at(&s.task.start, 1.0).min_grip_to_hold();
        for (grip, mode) in [(0.9 * hold, Mode::Stick), (1.1 * hold, Mode::RideAlong)] {
            let g = s.grasp_at(&s.task.start, grip);
            let c = Contact::new(p, s.object.com);
            assert_eq!(modes(&outcomes(&g, &c, v)), vec![mode]);
            assert_eq!(is_certain(&g, &c, v), mode == Mode::Stick);
        }
    }

    /// The T of `t-shape-regrasp.toml` without gravity, and the twists of
    /// its bottom cone a small angle inside edge `b−` (the edge where both
    /// ends of the pusher move off the face if the object stays in the
    /// fingers): `(angle from the edge in degrees, twist)`.
    fn t_bottom_near_edge() -> (Scenario, Vec<(f64, Twist)>) {
        let text = include_str!("../../assets/scenarios/t-shape-regrasp.toml").replace("g = 9.81", "g = 0");
        let s = Scenario::from_toml(&text, "t-g0.toml").unwrap();
        let g = s.grasp_at(&s.task.start, s.grasp.force);
        let set = WrenchSet::new(&g).unwrap();
        let cone = &s.pusher("bottom").unwrap().friction_cone;
        let l = s.object.characteristic_length();
        let scaled = |t: Twist| Vec3::new(t.0.x, t.0.y, t.0.z * l).normalize();
        let edge = set.ray(cone.generators()[3]).unwrap().twist;
        let axis = Wrench(cone.hull().axis());
        let mut out = Vec::new();
        for k in 0..400 {
            let lambda = 1e-4 * 1.03f64.powi(k);
            let e = Wrench(cone.generators()[3].0 * (1.0 - lambda) + axis.0 * lambda);
            let v = set.ray(e).unwrap().twist;
            let angle = scaled(v).dot(&scaled(edge)).clamp(-1.0, 1.0).acos().to_degrees();
            out.push((angle, v));
        }
        (s, out)
    }

    #[test]
    fn without_gravity_the_t_rides_along_just_inside_its_bottom_cone() {
        let (s, near) = t_bottom_near_edge();
        let g = s.grasp_at(&s.task.start, s.grasp.force);
        let p = s.pusher("bottom").unwrap();
        let c = Contact::new(p, s.object.com);
        let PusherShape::Line(a, b) = p.shape else {
            panic!("a line pusher")
        };
        let cone = MotionCone::for_grasp(&g, &p.friction_cone).unwrap();
        let mut tested = 0;
        for (angle, v) in near.into_iter().filter(|(a, _)| (0.3..=0.44).contains(a)) {
            // Inside the cone: it sticks (the polyhedral cone is exact
            // without gravity) …
            assert!(sticks(&g, &p.friction_cone, v) && cone.contains(v), "{angle}°");
            // … and if the object stayed in the fingers both ends of the
            // pusher would move off the face (the world sees the object
            // move with −v): −(v at p)·n > 0.
            for q in [a, b] {
                let at = v.linear() + perp(q - s.object.com) * v.angular();
                assert!(-at.dot(&p.normal) > 0.0, "{angle}°: {q:?}");
            }
            let o = outcomes(&g, &c, v);
            assert!(
                modes(&o).contains(&Mode::Stick) && modes(&o).contains(&Mode::RideAlong),
                "{angle}°: {o:?}"
            );
            assert!(!is_certain(&g, &c, v));
            tested += 1;
        }
        assert!(tested >= 3, "only {tested} twists 0.3–0.44° inside the edge");
    }

    #[test]
    fn the_faces_few_samples_find_what_many_find() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let (mut total, mut missed) = (0, 0);
        for file in [
            "rect-validation.toml",
            "t-shape-regrasp.toml",
            "square-offset-low-friction.toml",
        ] {
            let s = shipped(file);
            for grip in [0.5, 1.0, 3.0].map(|f| f * s.grasp.force) {
                let g = s.grasp_at(&s.task.start, grip);
                // The file's line pushers, and two point pushers at the
                // middles of the first two.
                let points: Vec<(PusherShape, Vec2, FrictionCone)> = s.pushers[..2]
                    .iter()
                    .filter_map(|p| {
                        let PusherShape::Line(a, b) = p.shape else {
                            return None;
                        };
                        let shape = PusherShape::Point((a + b) / 2.0);
                        Some((
                            shape,
                            p.normal,
                            FrictionCone::new(shape, p.normal, p.friction, s.object.com).ok()?,
                        ))
                    })
                    .collect();
                let contacts =
                    s.pushers
                        .iter()
                        .map(|p| Contact::new(p, s.object.com))
                        .chain(points.iter().map(|(shape, normal, cone)| Contact {
                            shape: *shape,
                            normal: *normal,
                            com: s.object.com,
                            cone,
                        }));
                for c in contacts {
                    for _ in 0..60 {
                        let v = Twist::new(
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-40.0..40.0),
                        );
                        let few = outcomes_with(&g, &c, v, SAMPLES);
                        let many = outcomes_with(&g, &c, v, 65);
                        // Whatever the few find, the many find too.
                        for o in &few {
                            assert!(many.iter().any(|m| m.mode == o.mode), "{o:?} not in {many:?}");
                        }
                        total += many.len();
                        missed += many
                            .iter()
                            .filter(|m| !few.iter().any(|o| o.mode == m.mode))
                            .count();
                    }
                }
            }
        }
        assert!(
            missed == 0,
            "{SAMPLES} samples per face missed {missed} of {total} outcomes"
        );
    }

    #[test]
    fn a_zero_twist_has_no_outcome() {
        let s = shipped("rect-validation.toml");
        let g = s.grasp_at(&s.task.start, s.grasp.force);
        let c = Contact::new(&s.pushers[0], s.object.com);
        assert!(outcomes(&g, &c, Twist::default()).is_empty());
        assert!(!is_certain(&g, &c, Twist::default()));
        assert!(outcomes(&g, &c, Twist::new(f64::NAN, 0.0, 0.0)).is_empty());
    }
}
