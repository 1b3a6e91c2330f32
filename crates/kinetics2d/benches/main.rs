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

/// One 100 ms drift step (`CommonRoad` BMW 320i, 20 sub-steps of 5 ms, rk4 and euler) against
/// a kinematic single-track step measured in the same run.
///
/// STAND-IN: the kinematic model (`kinetics2d-single-track-kinematics`) is not on main yet;
/// `kinematic_stand_in_rk4` is a faithful inline RK4 kinematic step (Kong et al., 20 sub-steps,
/// β held per step) to be replaced by the real model's step when it lands.
fn single_track_drift(c: &mut Criterion) {
    let mut group = c.benchmark_group("single_track_drift_step");
    for backend in [Backend::Rk4, Backend::Euler] {
        let model = SingleTrackDrift::new(SingleTrackDriftParams {
            backend,
            ..SingleTrackDriftParams::bmw_320i()
        })
        .expect("valid parameters");
        let state = model
            .step(
                &State::new(0, 0.0, 0.0, 0.3, 12.0),
                VehicleAction::new(1.0, 0.05),
                None,
            )
            .expect("warm-up step")
            .state;
        let action = VehicleAction::new(1.5, 0.08);
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    // Launch from rest: the low-speed blend zone, where the body sub-step is split.
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).expect("valid");
    let rest = State::new(0, 0.0, 0.0, 0.0, 0.0);
    group.bench_function("rk4_from_rest", |b| {
        b.iter(|| {
            model.step(
                black_box(&rest),
                black_box(VehicleAction::new(2.5, 0.0)),
                None,
            )
        });
    });
    group.bench_function("kinematic_stand_in_rk4", |b| {
        b.iter(|| kinematic_stand_in(black_box([0.0, 0.0, 0.3, 12.0]), black_box((1.5, 0.08))));
    });
    group.finish();
}

/// Stand-in kinematic single-track step (see [`single_track_drift`]): 100 ms as 20 RK4
/// sub-steps of `(x, y, φ, v)` with `β = atan(lr/L tan δ)`, speed clipped to [0, 50.8] after
/// each sub-step, heading wrapped, as the model crate will do.
fn kinematic_stand_in(x0: [f64; 4], (accel, steer): (f64, f64)) -> [f64; 4] {
    use kinetics2d::integrate::{Integrator, Rk4, Schedule};
    let (lf, lr) = (1.156_195_706_4, 1.422_717_093_6);
    let l = lf + lr;
    let steer = steer.clamp(-1.066, 1.066);
    let beta = (lr / l * steer.tan()).atan();
    let yaw_per_v = beta.cos() * steer.tan() / l;
    let mut x = x0;
    for h in Schedule::new(100, None).expect("schedule") {
        x = Rk4::step(
            |s: &[f64; 4]| {
                let (sin, cos) = (s[2] + beta).sin_cos();
                [s[3] * cos, s[3] * sin, s[3] * yaw_per_v, accel]
            },
            &x,
            h,
        );
        x[3] = x[3].clamp(0.0, 50.8);
    }
    x[2] = kinetics2d::state::wrap_to_two_pi(x[2]);
    x
}

criterion_group!(benches, point_mass, single_track_drift);
criterion_main!(benches);
