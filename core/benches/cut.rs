//! Benchmarks of the cone cuts at one ω (DESIGN §3.9): one pusher's exact,
//! polyhedral and not-certain cuts on the viewer's slice (the T-shape, a
//! 25 mm/s disc, ω = 0 and 30 deg/s), and the slice as the viewer computes
//! it on every settings change (3 pushers × exact, polyhedral and
//! gravity-free cuts, and the disagreement's area).
//! Run with `cargo bench -p motioncone-core --bench cut`.
#![allow(missing_docs, clippy::unwrap_used)]

mod common;
use common::scenario;

use criterion::{Criterion, criterion_group, criterion_main};
use motioncone_core::MotionCone;
use motioncone_core::cone_cut::{self, Plane, Window};
use motioncone_core::outcome::Contact;
use std::hint::black_box;

fn cuts(c: &mut Criterion) {
    let s = scenario("t-shape-regrasp.toml");
    let grasp = s.grasp_at(&s.task.start, s.grasp.force);
    let window = Window::Disc { radius: 0.025 };
    let length = s.object.characteristic_length();
    let right = &s.pusher("right").unwrap().friction_cone;
    for omega in [0.0_f64, 30.0] {
        let plane = Plane {
            omega: omega.to_radians(),
            length,
        };
        c.bench_function(&format!("exact cut, T right, ω {omega}"), |b| {
            b.iter(|| cone_cut::exact(black_box(&grasp), black_box(right), &plane, &window))
        });
    }
    let plane = Plane { omega: 0.0, length };
    let cone = MotionCone::for_grasp(&grasp, right).unwrap();
    c.bench_function("polyhedral cut, T right, ω 0", |b| {
        b.iter(|| cone_cut::polyhedral(black_box(&cone), &plane, &window))
    });
    let bottom = s.pusher("bottom").unwrap();
    let contact = Contact::new(bottom, s.object.com);
    let plane30 = Plane {
        omega: 30f64.to_radians(),
        length,
    };
    c.bench_function("not-certain cut, T bottom, ω 30", |b| {
        b.iter(|| cone_cut::not_certain(black_box(&grasp), &contact, &plane30, &window))
    });
    let free = grasp.without_gravity();
    c.bench_function("the viewer's slice, T, ω 30 (3 pushers)", |b| {
        b.iter(|| {
            for p in &s.pushers {
                let exact = cone_cut::exact(&grasp, &p.friction_cone, &plane30, &window);
                let poly = MotionCone::for_grasp(&grasp, &p.friction_cone)
                    .ok()
                    .map(|c| cone_cut::polyhedral(&c, &plane30, &window));
                black_box(cone_cut::exact(&free, &p.friction_cone, &plane30, &window));
                if let Some(poly) = poly {
                    black_box(cone_cut::disagreement_area(&exact, &poly, &window, 1000));
                }
            }
        })
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = cuts
}
criterion_main!(benches);
