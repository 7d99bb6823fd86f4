//! Benchmarks against the budgets of DESIGN §7: one polyhedral cone, one
//! exact stick test, and the curved cone of 3 pushers × 128 rays per face, on
//! the paper's validation prism (`assets/scenarios/rect-validation.toml`),
//! plus a folded polyhedral cone, and the robust stick test over a
//! parameter box (DESIGN §3.7) beside the nominal test in the same run,
//! and the outcome enumeration of one push (DESIGN §3.8) for each of the
//! three pushers, with the certainty test the planner makes.
//! Run with `cargo bench -p motioncone-core --bench cones`.
#![allow(missing_docs, clippy::unwrap_used)]

mod common;
use common::scenario;

use criterion::{Criterion, criterion_group, criterion_main};
use motioncone_core::outcome::{Contact, is_certain, outcomes};
use motioncone_core::stick::sticks;
use motioncone_core::{CurvedCone, MotionCone, RobustScenario, Twist, Uncertainty, WrenchSet};
use std::hint::black_box;

fn cones(c: &mut Criterion) {
    let s = scenario("rect-validation.toml");
    let grasp = s.grasp_at(&s.task.start, s.grasp.force);
    let left = &s.pushers[0].friction_cone;

    c.bench_function("polyhedral cone, one line pusher", |b| {
        b.iter(|| MotionCone::for_grasp(black_box(&grasp), black_box(left)).unwrap())
    });

    // A cone the nonlinear map folds (not the hull of its edges): the wide
    // bottom pusher of the high-friction square.
    let sq = scenario("square-offset-high-friction.toml");
    let sq_grasp = sq.grasp_at(&sq.task.start, sq.grasp.force);
    let bottom = &sq.pusher("bottom").unwrap().friction_cone;
    assert!(!MotionCone::for_grasp(&sq_grasp, bottom).unwrap().is_convex());
    c.bench_function("polyhedral cone, one folded line pusher", |b| {
        b.iter(|| MotionCone::for_grasp(black_box(&sq_grasp), black_box(bottom)).unwrap())
    });

    let twist = Twist::new(0.006, -0.002, 0.3);
    c.bench_function("exact stick test, one twist", |b| {
        b.iter(|| sticks(black_box(&grasp), black_box(left), black_box(twist)))
    });

    // The robust test: two exact tests at the box's corners. The corner
    // grasps and the low-friction pusher cones are built once, as a caller
    // (the planner) would per finger position and per run.
    let box_ = Uncertainty {
        friction: 0.15,
        grip: 0.1,
        mass: 0.1,
    };
    let robust = RobustScenario::new(&s, box_).unwrap();
    let corners = robust.grasp_at(&s.task.start, s.grasp.force);
    let low = robust.pusher_cone(0);
    c.bench_function("robust stick test, one twist (2 corners)", |b| {
        b.iter(|| black_box(&corners).sticks(black_box(low), black_box(twist)))
    });
    c.bench_function("robust stick test incl. building the corner grasps", |b| {
        b.iter(|| {
            robust
                .grasp_at(black_box(&s.task.start), black_box(s.grasp.force))
                .sticks(black_box(low), black_box(twist))
        })
    });

    // Every outcome of one push (DESIGN §3.8), per pusher: left sticks
    // (certain), right rides along, bottom slips several ways.
    for p in &s.pushers {
        let contact = Contact::new(p, s.object.com);
        c.bench_function(&format!("outcomes of one push, {} pusher", p.name), |b| {
            b.iter(|| outcomes(black_box(&grasp), black_box(&contact), black_box(twist)))
        });
    }
    let contact = Contact::new(&s.pushers[0], s.object.com);
    assert!(is_certain(&grasp, &contact, twist));
    c.bench_function("certainty test, one sticking push (left pusher)", |b| {
        b.iter(|| is_certain(black_box(&grasp), black_box(&contact), black_box(twist)))
    });

    c.bench_function("curved cone, 3 pushers x 128 per face", |b| {
        b.iter(|| {
            let set = WrenchSet::new(black_box(&grasp)).unwrap();
            s.pushers
                .iter()
                .map(|p| CurvedCone::new(&set, &p.friction_cone, 128))
                .collect::<Vec<_>>()
        })
    });
}

criterion_group!(benches, cones);
criterion_main!(benches);
