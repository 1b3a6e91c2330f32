//! Criterion benchmarks of kinetics2d, one group per area; run them with `cargo xtask bench`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kinetics2d::prelude::*;

/// One 100 ms point-mass step (newton: closed form; euler: 20 sub-steps of 5 ms).
fn point_mass(c: &mut Criterion) {
    let mut group = c.benchmark_group("point_mass_step");
    for backend in [Backend::Newton, Backend::Euler] {
        let model = PointMass::new(PointMassParams {
            speed_range: (0.0, 10.0).into(),
            accel_range: (0.0, 2.0).into(),
            backend,
            ..PointMassParams::default()
        })
        .expect("valid parameters");
        let state = State::new(0, 0.0, 0.0, 0.3, 1.5);
        let action = DVec2::new(0.8, -0.4);
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    group.finish();
}

/// One 100 ms single-track step (20 sub-steps of 5 ms), kinematic and dynamic, per backend.
fn single_track(c: &mut Criterion) {
    let mut group = c.benchmark_group("single_track_step");
    let state = State::new(0, 0.0, 0.0, 0.3, 8.0);
    let action = VehicleAction::new(0.5, 0.1);
    for backend in [Backend::Rk4, Backend::Euler] {
        let kinematics = SingleTrackKinematics::new(SingleTrackKinematicsParams {
            steer_range: (-0.5, 0.5).into(),
            speed_range: (0.0, 30.0).into(),
            accel_range: (-8.0, 3.0).into(),
            backend,
            ..SingleTrackKinematicsParams::default()
        })
        .expect("valid parameters");
        group.bench_function(format!("kinematics_{}", backend.name()), |b| {
            b.iter(|| kinematics.step(black_box(&state), black_box(action), None));
        });
        let dynamics = SingleTrackDynamics::new(SingleTrackDynamicsParams {
            steer_range: (-0.5, 0.5).into(),
            speed_range: (0.0, 30.0).into(),
            accel_range: (-8.0, 3.0).into(),
            backend,
            ..SingleTrackDynamicsParams::default()
        })
        .expect("valid parameters");
        let carried = state.with_yaw_rate(0.28).with_slip_angle(0.05);
        group.bench_function(format!("dynamics_{}", backend.name()), |b| {
            b.iter(|| dynamics.step(black_box(&carried), black_box(action), None));
        });
    }
    group.finish();
}

criterion_group!(benches, point_mass, single_track);
criterion_main!(benches);
