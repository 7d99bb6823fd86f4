//! The closed loop's tests (issue 27 item 6): the likelihood on a slip whose
//! twist is known by hand, zero replans in a world that is the model, a
//! truth the open-loop plan misses and the closed loop reaches, and the
//! estimate moving toward the truth.
#![allow(clippy::unwrap_used, clippy::float_cmp)]

use super::*;
use crate::friction_cone::{FrictionCone, PusherShape};
use crate::grasp::{ContactJacobian, Grasp};
use crate::limit_surface::LimitSurface;
use crate::outcome::{Contact, Side};
use crate::planner::plan;
use crate::robust::{Factors, Uncertainty};
use crate::scenario::shipped;
use crate::spatial::{Twist, Vec2, Wrench};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A standard normal draw (Box–Muller): two uniforms, one normal.
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}

/// How a closed-loop run ended.
struct Run {
    done: bool,
    end: Pose,
    commands: Vec<Command>,
    controller: Controller,
}

/// Observe `world` (with Gaussian noise `sigma` from `seed`), step the
/// controller, follow its command, until it stops (or 20 000 steps).
fn closed_loop(mut controller: Controller, world: &mut IdealWorld, sigma: Pose, seed: u64) -> Run {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut commands = Vec::new();
    for _ in 0..20_000 {
        let q = world.pose;
        let pose = Pose::new(
            q.x + sigma.x * normal(&mut rng),
            q.z + sigma.z * normal(&mut rng),
            q.theta + sigma.theta * normal(&mut rng),
        );
        let command = controller.step(Observation { pose, t: world.t }).unwrap();
        commands.push(command);
        if command.pusher.is_none() {
            return Run {
                done: command.done,
                end: world.pose,
                commands,
                controller,
            };
        }
        world.follow(&command);
    }
    panic!("the loop did not end in 20 000 steps");
}

fn within_tolerance(s: &Scenario, q: &Pose) -> bool {
    within(q, &s.task.goal, &s.task.tolerance)
}

#[test]
fn the_likelihood_of_a_slide_whose_twist_is_known_by_hand() {
    // outcome.rs's hand-derived slide: fingers at the COM (r c = 3 mm,
    // 2 μ_c N = 45 N), no gravity, a bottom pusher 19 mm under the COM with
    // μ_p = 0.8, commanded (10, 5, 0) mm/s. It slides toward +t with the
    // object's twist relative to the gripper u = (4, 5, 0) mm/s.
    let grasp = Grasp {
        surface: LimitSurface::from_contact(2, 0.5, 45.0, 0.005, 0.6),
        jacobian: ContactJacobian { d: Vec2::zeros() },
        gravity: Wrench::default(),
        grip: 45.0,
    };
    let n = Vec2::new(0.0, 1.0);
    let shape = PusherShape::Line(Vec2::new(-0.025, -0.019), Vec2::new(0.025, -0.019));
    let cone = FrictionCone::new(shape, n, 0.8, Vec2::zeros()).unwrap();
    let contact = Contact {
        shape,
        normal: n,
        com: Vec2::zeros(),
        cone: &cone,
    };
    let (sigma_mm, eps, length) = (0.05, 0.15, 0.02);
    let noise = NoiseModel {
        sigma: Pose::from_mm_deg(sigma_mm, sigma_mm, 0.05),
        model_error: eps,
        length,
    };
    let v = Twist::from_mm_deg(10.0, 5.0, 0.0);
    let dt = 0.1;
    let from = Pose::default();
    // Over 0.1 s the slide moves the object (0.4, 0.5) mm in the grasp; the
    // sensor reads it 0.03 mm right, 0.02 mm low and 0.01° turned.
    let to = Pose::from_mm_deg(0.43, 0.48, 0.01);
    let f = fits(
        &noise,
        &grasp,
        &contact,
        (&from, &to),
        dt,
        v,
        (Vec2::zeros(), Vec2::zeros()),
    );
    assert_eq!(f.len(), 1, "{f:?}");
    assert_eq!(f[0].outcome.mode, Mode::Slide(Side::Plus));
    // By hand: the slide departs from sticking by ξ dt = (−0.6, 0, 0) mm,
    // s = 0.6 mm; variance per component 2σ² + (ε s)² + floor², the angle's
    // model part (ε s / L)².
    let s = 0.6e-3;
    let var_lin = 2.0 * (sigma_mm * 1e-3f64).powi(2) + (eps * s).powi(2) + 1e-12;
    let var_th =
        2.0 * 0.05f64.to_radians().powi(2) + (eps * s / length).powi(2) + 1e-3f64.to_radians().powi(2);
    let gauss = |miss: f64, var: f64| -0.5 * miss * miss / var - 0.5 * (std::f64::consts::TAU * var).ln();
    let expect = gauss(0.03e-3, var_lin) + gauss(-0.02e-3, var_lin) + gauss(0.01f64.to_radians(), var_th);
    assert!(
        (f[0].log_likelihood - expect).abs() < 1e-6 * expect.abs(),
        "{} vs {expect}",
        f[0].log_likelihood
    );
    // Had it stuck, the object would have moved (1, 0.5) mm: the slide's
    // reading is far less likely there.
    let stuck = from.integrate(v, dt, Vec2::zeros(), Vec2::zeros());
    assert!(noise.log_density(&stuck, &stuck, &to) < f[0].log_likelihood - 20.0);
}

/// The settings of the tests' loops: no noise unless given, no robust
/// attempts unless asked.
fn config(s: &Scenario, robust: bool, sigma: Pose) -> ControlConfig {
    ControlConfig {
        robust,
        noise: sigma,
        ..ControlConfig::for_scenario(s)
    }
}

#[test]
fn in_a_world_that_is_the_model_it_follows_the_open_loop_plan_without_replanning() {
    for file in ["square-offset-low-friction.toml", "rect-validation.toml"] {
        let s = shipped(file);
        let c = config(&s, false, Pose::default());
        let open = plan(&s, &c.planner, &mut |_| false).unwrap();
        assert!(open.found);
        let mut world = IdealWorld::new(&s, &Factors::NOMINAL).unwrap();
        let run = closed_loop(
            Controller::new(s.clone(), c).unwrap(),
            &mut world,
            Pose::default(),
            0,
        );
        assert!(run.done, "{file}: {:?}", run.controller.gave_up());
        assert!(
            run.controller.replans().is_empty(),
            "{file}: {:?}",
            run.controller.replans()
        );
        assert!(within_tolerance(&s, &run.end));
        // The commands, one per observation, are the plan's edges in order,
        // each for exactly its second.
        let mut followed: Vec<(usize, Twist, f64)> = Vec::new();
        for cmd in run.commands.iter().filter(|c| c.pusher.is_some()) {
            let key = (cmd.pusher.unwrap(), cmd.twist);
            match followed.last_mut() {
                Some(last) if (last.0, last.1) == key && last.2 < 1.0 - 1e-9 => last.2 += cmd.duration,
                _ => followed.push((key.0, key.1, cmd.duration)),
            }
        }
        let edges: Vec<(usize, Twist)> = open
            .steps
            .iter()
            .filter_map(|st| st.push.map(|p| (p.pusher, p.twist)))
            .collect();
        assert_eq!(
            followed.iter().map(|f| (f.0, f.1)).collect::<Vec<_>>(),
            edges,
            "{file}"
        );
        assert!(
            followed.iter().all(|f| (f.2 - 1.0).abs() < 1e-9),
            "{file}: {followed:?}"
        );
        // The end is the plan's end, to rounding.
        let planned = open.steps.last().unwrap().pose;
        assert!((run.end.x - planned.x).abs() < 1e-12 && (run.end.z - planned.z).abs() < 1e-12);
    }
}

#[test]
fn noise_alone_does_not_replan() {
    // The truth is the file; the sensor adds 0.05 mm / 0.05° (the issue's
    // noise). The deviation test's floor and the slip evidence keep the
    // plan: it is followed to its end.
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    for file in [
        "square-offset-low-friction.toml",
        "square-offset-high-friction.toml",
        "t-shape-regrasp.toml",
    ] {
        let s = shipped(file);
        for seed in 0..3 {
            let mut world = IdealWorld::new(&s, &Factors::NOMINAL).unwrap();
            let run = closed_loop(
                Controller::new(s.clone(), config(&s, true, sigma)).unwrap(),
                &mut world,
                sigma,
                seed,
            );
            assert!(run.done && within_tolerance(&s, &run.end), "{file}, seed {seed}");
            assert!(
                run.controller.replans().is_empty(),
                "{file}, seed {seed}: {:?}",
                run.controller.replans()
            );
        }
    }
}

#[test]
fn a_robust_first_plan_needs_no_replan_either_in_a_world_that_is_the_model() {
    let s = shipped("rect-validation.toml");
    let c = config(&s, true, Pose::default());
    let mut world = IdealWorld::new(&s, &Factors::NOMINAL).unwrap();
    let run = closed_loop(
        Controller::new(s.clone(), c).unwrap(),
        &mut world,
        Pose::default(),
        0,
    );
    assert!(run.done && run.controller.replans().is_empty());
    assert!(within_tolerance(&s, &run.end));
}

/// The low-friction square in a world with 0.7 × every friction.
fn weak_square() -> (Scenario, Factors) {
    let truth = Factors {
        finger_friction: 0.7,
        grip: 1.0,
        mass: 1.0,
        pusher_friction: 0.7,
    };
    (shipped("square-offset-low-friction.toml"), truth)
}

#[test]
fn at_seven_tenths_of_the_friction_the_open_loop_plan_misses_and_the_closed_loop_reaches() {
    let (s, truth) = weak_square();
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    let c = config(&s, true, sigma);
    // Open loop: the file's plan, followed blind.
    let open = plan(&s, &c.planner, &mut |_| false).unwrap();
    assert!(open.found);
    let mut world = IdealWorld::new(&s, &truth).unwrap();
    for st in open.steps.iter().filter_map(|st| st.push) {
        world.follow(&Command {
            pusher: Some(st.pusher),
            twist: st.twist,
            duration: 1.0,
            done: false,
        });
    }
    assert!(
        !within_tolerance(&s, &world.pose),
        "open loop ends at {:?}",
        world.pose.to_mm_deg()
    );
    // Closed loop, with noise.
    let mut world = IdealWorld::new(&s, &truth).unwrap();
    let run = closed_loop(Controller::new(s.clone(), c).unwrap(), &mut world, sigma, 1);
    let ctl = &run.controller;
    assert!(
        run.done,
        "gave up: {:?}; replans {:?}",
        ctl.gave_up(),
        ctl.replans()
    );
    assert!(
        within_tolerance(&s, &run.end),
        "ends at {:?}, replans {:?}",
        run.end.to_mm_deg(),
        ctl.replans()
    );
    assert!(!ctl.replans().is_empty());
}

#[test]
fn the_estimate_moves_toward_the_truth_on_a_run_whose_pushes_slip() {
    // The file's plan followed blind at 0.7 × the friction: its pushes slip
    // (the test above). Observed at 100 Hz with noise, every 5 observations
    // make one window of the estimate.
    let (s, truth) = weak_square();
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    let c = config(&s, true, sigma);
    let open = plan(&s, &c.planner, &mut |_| false).unwrap();
    let noise = NoiseModel {
        sigma,
        model_error: c.model_error,
        length: s.object.characteristic_length(),
    };
    let mut estimator = Estimator::new(&s, &c.prior, c.levels, noise).unwrap();
    let prior = estimator.estimate();
    assert!((prior.friction - 1.0).abs() < 1e-12 && prior.credible[0] == (0.7, 1.3));
    let mut world = IdealWorld::new(&s, &truth).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut observe = |q: Pose| {
        Pose::new(
            q.x + sigma.x * normal(&mut rng),
            q.z + sigma.z * normal(&mut rng),
            q.theta + sigma.theta * normal(&mut rng),
        )
    };
    let mut slips = 0;
    let mut slip_verdicts = 0;
    for push in open.steps.iter().filter_map(|st| st.push) {
        let command = Command {
            pusher: Some(push.pusher),
            twist: push.twist,
            duration: 0.05,
            done: false,
        };
        for _ in 0..20 {
            let from = observe(world.pose);
            slips += world
                .follow(&command)
                .iter()
                .filter(|m| **m != Some(Mode::Stick))
                .count();
            let to = observe(world.pose);
            let v = estimator
                .update(&s, c.planner.grip, &from, &to, 0.05, push.pusher, push.twist)
                .unwrap();
            slip_verdicts += usize::from(v.mode != Mode::Stick);
        }
    }
    assert!(
        slips > 0 && slip_verdicts > 0,
        "{slips} slipping sub-steps, {slip_verdicts} windows"
    );
    let e = estimator.estimate();
    // The friction factor went most of the way from the prior's centre to
    // 0.7, and its credible interval lost the prior's top.
    assert!((e.friction - 0.7).abs() < 0.5 * 0.3, "{e:?}");
    assert!(
        e.credible[0].0 <= 0.7 + 1e-12 && e.credible[0].1 <= 1.0 + 1e-12,
        "{e:?}"
    );
}

#[test]
fn a_bad_observation_is_refused_by_name() {
    let s = shipped("rect-validation.toml");
    let mut c = Controller::new(s.clone(), config(&s, false, Pose::default())).unwrap();
    let bad = Observation {
        pose: Pose::new(f64::NAN, 0.0, 0.0),
        t: 0.0,
    };
    assert_eq!(
        c.step(bad).unwrap_err().to_string(),
        "observation: X is not a finite number"
    );
    c.step(Observation {
        pose: s.task.start,
        t: 1.0,
    })
    .unwrap();
    let early = Observation {
        pose: s.task.start,
        t: 0.5,
    };
    assert!(matches!(c.step(early), Err(ControlError::Backwards { .. })));
}

#[test]
fn at_both_corners_of_thirty_percent_the_closed_loop_reaches_every_paper_task() {
    // The box no robust plan of the squares covers (issue 27): the weak
    // and the strong corner, in the ideal world, with noise.
    let sigma = Pose::from_mm_deg(0.05, 0.05, 0.05);
    let weak = Uncertainty {
        friction: 0.3,
        grip: 0.3,
        mass: 0.3,
    }
    .weak_corner();
    let strong = Uncertainty {
        friction: 0.3,
        grip: 0.3,
        mass: 0.3,
    }
    .strong_corner();
    for file in [
        "square-offset-low-friction.toml",
        "square-offset-high-friction.toml",
        "rect-regrasp.toml",
        "t-shape-regrasp.toml",
    ] {
        let s = shipped(file);
        for corner in [weak, strong] {
            // Both corners scale the pushers' friction as the fingers'.
            let truth = Factors {
                pusher_friction: corner.finger_friction,
                ..corner
            };
            let mut world = IdealWorld::new(&s, &truth).unwrap();
            let run = closed_loop(
                Controller::new(s.clone(), config(&s, true, sigma)).unwrap(),
                &mut world,
                sigma,
                1,
            );
            let ctl = &run.controller;
            assert!(
                run.done && within_tolerance(&s, &run.end),
                "{file} at {truth:?}: ends at {:?} after {} replans ({:?})",
                run.end.to_mm_deg(),
                ctl.replans().len(),
                ctl.gave_up()
            );
        }
    }
}
