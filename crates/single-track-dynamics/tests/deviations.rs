//! The differences from tactics2d, one test each (listed in `docs/deviations.md`). The low-speed
//! and stability deviations are in `tests/low_speed.rs` and `tests/stability.rs`.

mod common;

use std::f64::consts::TAU;

use kinetics2d_single_track_dynamics::{SingleTrackBackend, SingleTrackDynamics};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};

fn model() -> SingleTrackDynamics {
    common::reference_model(SingleTrackBackend::Rk4)
}

/// Missing yaw rate and slip angle start from the kinematic values with `lr/L`
/// (tactics2d: `β = atan(lr/lf · tan δ)`, `φ̇ = v tan δ / L`).
#[test]
fn missing_yaw_rate_and_slip_start_kinematic_with_lr_over_l() {
    let m = model();
    let (v, delta) = (8.0, 0.2);
    let beta = (1.4 / 2.8 * f64::tan(delta)).atan();
    let yaw = v * beta.cos() * delta.tan() / 2.8;
    let action = VehicleAction::new(0.0, delta);
    let bare = m
        .step(&State::new(0, 0.0, 0.0, 0.0, v), action, None)
        .unwrap()
        .state;
    let explicit = State::new(0, 0.0, 0.0, 0.0, v)
        .with_yaw_rate(yaw)
        .with_slip_angle(beta);
    assert_eq!(bare, m.step(&explicit, action, None).unwrap().state);
    let tactics2d = State::new(0, 0.0, 0.0, 0.0, v)
        .with_yaw_rate(v * delta.tan() / 2.8)
        .with_slip_angle((1.4 / 1.4 * delta.tan()).atan());
    assert_ne!(bare, m.step(&tactics2d, action, None).unwrap().state);
}

/// Yaw rate and slip angle are carried from step to step (tactics2d master resets them every
/// step): two 100 ms steps are one 200 ms step, to rounding (1e-12 relative: the rotor of
/// `φ + β` is re-evaluated at every step's start, so the bits may differ; resetting the yaw rate
/// and slip angle would differ by orders of magnitude more).
#[test]
fn yaw_rate_and_slip_are_carried() {
    let m = model();
    let action = VehicleAction::new(1.0, 0.3);
    let start = State::new(0, 0.0, 0.0, 0.0, 6.0);
    let one = m.step(&start, action, Some(100)).unwrap().state;
    let two = m.step(&one, action, Some(100)).unwrap().state;
    let whole = m.step(&start, action, Some(200)).unwrap().state;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(1.0);
    assert_eq!(two.frame, whole.frame);
    for (a, b) in [
        (two.x(), whole.x()),
        (two.y(), whole.y()),
        (two.heading, whole.heading),
        (two.speed, whole.speed),
        (two.yaw_rate.unwrap(), whole.yaw_rate.unwrap()),
        (two.slip_angle.unwrap(), whole.slip_angle.unwrap()),
    ] {
        assert!(close(a, b), "{a} against {b}");
    }
    let reset = m
        .step(
            &State {
                yaw_rate: None,
                slip_angle: None,
                ..one
            },
            action,
            Some(100),
        )
        .unwrap()
        .state;
    assert!((reset.yaw_rate.unwrap() - whole.yaw_rate.unwrap()).abs() > 1e-6);
    assert!(one.yaw_rate.is_some() && one.slip_angle.is_some());
}

/// The remainder sub-step is integrated (tactics2d master drops it: an interval of 4 ms with the
/// default 5 ms sub-step did not move at all).
#[test]
fn remainder_substep_is_integrated() {
    let m = model();
    for (interval, x) in [(4, 0.024), (33, 0.198)] {
        let start = State::new(0, 0.0, 0.0, 0.0, 6.0);
        let out = m.step(&start, VehicleAction::new(0.0, 0.0), Some(interval));
        assert!(
            (out.unwrap().state.position.x - x).abs() < 1e-12,
            "{interval} ms"
        );
    }
}

/// The output carries velocity along φ + β, the yaw rate and the slip angle, the applied
/// acceleration with its sign, and a heading in [0, 2π) (tactics2d: no vx, vy, yaw rate or
/// slip in its output, `accel` as an absolute value).
#[test]
fn output_state_is_complete() {
    let m = model();
    let out = m
        .step(
            &State::new(0, 0.0, 0.0, 0.0, 10.0),
            VehicleAction::new(-2.0, -0.3),
            None,
        )
        .unwrap()
        .state;
    let beta = out.slip_angle.unwrap();
    let direction = out.velocity.y.atan2(out.velocity.x).rem_euclid(TAU);
    assert!((direction - (out.heading + beta).rem_euclid(TAU)).abs() < 1e-12);
    assert!((out.velocity.length() - out.speed).abs() < 1e-12);
    assert!(out.yaw_rate.unwrap() < 0.0);
    assert_eq!(out.accel, -2.0);
    assert!((0.0..TAU).contains(&out.heading));
}

/// Braking to the bottom of the speed range stops exactly there and stays (no backward creep).
#[test]
fn braking_stops_without_creep() {
    let start = State::new(0, 0.0, 0.0, 0.0, 2.0);
    let action = VehicleAction::new(-6.0, 0.2);
    kinetics2d_testkit::properties::assert_brakes_to_rest_without_creep(
        &model(),
        start,
        action,
        10,
    );
}
