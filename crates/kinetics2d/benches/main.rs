//! Criterion benchmarks of kinetics2d, one group per area; run them with `cargo xtask bench`.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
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

/// Verification of a one-million-state kinematic trajectory (RK4, 100 ms steps of 20 sub-steps,
/// built once outside the timing loop): `verify_states` (bounds, then action inference per
/// transition), the bound checks alone, and stepping the model over the same trajectory's
/// actions, for the ratio.
fn verify(c: &mut Criterion) {
    const STATES: usize = 1_000_000;
    let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: (-0.5, 0.5).into(),
        speed_range: (0.0, 30.0).into(),
        accel_range: (-8.0, 3.0).into(),
        ..SingleTrackKinematicsParams::default()
    })
    .expect("valid parameters");
    let mut actions = Vec::with_capacity(STATES - 1);
    let mut states = Vec::with_capacity(STATES);
    let mut state = State::new(0, 0.0, 0.0, 0.3, 10.0);
    states.push(state);
    for k in 0..STATES - 1 {
        let t = k as f64;
        let action = VehicleAction::new(2.0 * (t / 53.0).sin(), 0.4 * (t / 37.0).sin());
        state = model.step(&state, action, None).expect("finite").state;
        actions.push(action);
        states.push(state);
    }
    let trajectory = Trajectory::from_states(states).expect("increasing frames");
    // Every transition is the model's own: both checks walk the whole trajectory.
    assert_eq!(model.verify_states(&trajectory).ok(), Some(true));
    assert_eq!(
        kinetics2d::verify::bounds_only(&model, &trajectory).ok(),
        Some(true)
    );
    let mut group = c.benchmark_group("verify");
    group.sample_size(10);
    group.throughput(Throughput::Elements((STATES - 1) as u64));
    group.bench_function("verify_states_1m", |b| {
        b.iter(|| model.verify_states(black_box(&trajectory)));
    });
    group.bench_function("bounds_only_1m", |b| {
        b.iter(|| kinetics2d::verify::bounds_only(&model, black_box(&trajectory)));
    });
    group.bench_function("step_1m", |b| {
        b.iter(|| {
            let mut last = 0.0;
            for (s, a) in trajectory.states().iter().zip(&actions) {
                last = model
                    .step(black_box(s), *a, None)
                    .expect("finite")
                    .state
                    .x();
            }
            last
        });
    });
    group.finish();
}

/// One 100 ms drift step (`CommonRoad` BMW 320i, 20 sub-steps of 5 ms, rk4 and euler), with the
/// kinematic model's rk4 step measured in the same group as the baseline of the ratio
/// (issue 4: a drift step should cost no more than about 30 kinematic steps).
fn single_track_drift(c: &mut Criterion) {
    let mut group = c.benchmark_group("single_track_drift_step");
    let start = State::new(0, 0.0, 0.0, 0.3, 12.0);
    let action = VehicleAction::new(1.5, 0.08);
    for backend in [Backend::Rk4, Backend::Euler] {
        let model = SingleTrackDrift::new(SingleTrackDriftParams {
            backend,
            ..SingleTrackDriftParams::bmw_320i()
        })
        .expect("valid parameters");
        // A state that carries yaw rate, slip angle and wheel speeds, as in a running simulation.
        let state = model
            .step(&start, VehicleAction::new(1.0, 0.05), None)
            .expect("warm-up step")
            .state;
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    // Launch from rest: the low-speed blend zone, where the body sub-step is split.
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).expect("valid");
    let rest = State::new(0, 0.0, 0.0, 0.0, 0.0);
    let launch = VehicleAction::new(2.5, 0.0);
    group.bench_function("rk4_from_rest", |b| {
        b.iter(|| model.step(black_box(&rest), black_box(launch), None));
    });
    let p = SingleTrackDriftParams::bmw_320i();
    let kinematics = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        lf: p.lf,
        lr: p.lr,
        steer_range: p.steer_range,
        speed_range: p.speed_range,
        accel_range: p.accel_range,
        ..SingleTrackKinematicsParams::default()
    })
    .expect("valid parameters");
    group.bench_function("kinematics_rk4_baseline", |b| {
        b.iter(|| kinematics.step(black_box(&start), black_box(action), None));
    });
    group.finish();
}

criterion_group!(
    benches,
    point_mass,
    single_track,
    single_track_drift,
    verify
);
criterion_main!(benches);
