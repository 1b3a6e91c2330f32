//! One test per documented deviation of the point mass from tactics2d 0.1.9
//! (docs/deviations.md, rows P1–P5), each compared with what tactics2d's reference shows.

use std::f64::consts::{PI, TAU};

use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, PhysicsModel, State, Step};
use kinetics2d_testkit::{data, reference};
use rstest::rstest;
use serde_json::Value;

fn model(backend: PointMassBackend, speed: (f64, f64), accel: (f64, f64)) -> PointMass {
    PointMass::new(PointMassParams {
        speed_range: speed.into(),
        accel_range: accel.into(),
        backend,
        ..PointMassParams::default()
    })
    .unwrap()
}

/// `m`'s step from the origin, heading 0, at speed `speed` under `accel` over its interval.
fn step_from_origin(m: &PointMass, speed: f64, accel: DVec2) -> Step<DVec2> {
    m.step(&State::new(0, 0.0, 0.0, 0.0, speed), accel, None)
        .unwrap()
}

/// P1: tactics2d computes the clipped norm and discards it; kinetics2d clips the acceleration
/// by its norm, keeping its direction. Reference: `limits_accel_and_max_speed` (a = 3 with max
/// 2) shows tactics2d's speed growing by 0.3 m/s per step; kinetics2d's grows by 0.2.
#[rstest]
#[case::newton(PointMassBackend::Newton, "newton")]
#[case::euler(PointMassBackend::Euler, "euler")]
fn acceleration_clipped_by_norm(#[case] backend: PointMassBackend, #[case] folder: &str) {
    let m = model(backend, (0.0, 5.0), (0.0, 2.0));
    let step = step_from_origin(&m, 0.0, DVec2::new(3.0, 0.0));
    assert_eq!(step.action, DVec2::new(2.0, 0.0));
    assert!((step.state.speed - 0.2).abs() < 1e-15);
    assert!((step.state.x() - 0.01).abs() < 1e-15);

    let data: Value = reference::read_json(data!().join(format!(
        "PointMass_{folder}/limits_accel_and_max_speed.json"
    )));
    let tactics2d_speed = data["steps"][0]["state"]["speed"].as_f64().unwrap();
    assert!(
        (tactics2d_speed - 0.3).abs() < 1e-12,
        "tactics2d does not clip: {tactics2d_speed}"
    );

    // The direction is kept for an oblique vector, and the norm lands on the limit.
    let step = step_from_origin(&m, 0.0, DVec2::new(3.0, 4.0));
    assert!((step.action.length() - 2.0).abs() < 1e-15);
    assert!((step.action.y / step.action.x - 4.0 / 3.0).abs() < 1e-15);
    // A minimum norm raises a small acceleration along its direction.
    let m = model(backend, (0.0, 5.0), (1.0, 2.0));
    let step = step_from_origin(&m, 1.0, DVec2::new(0.0, 0.5));
    assert_eq!(step.action, DVec2::new(0.0, 1.0));
}

/// P2: tactics2d's newton checks the speed range only at the end of the interval; kinetics2d
/// checks it during the interval. Braking through zero with a minimum speed of 0.5 m/s: the
/// speed dips below 0.5 mid-interval and is back above it at the end.
#[test]
fn speed_limit_hit_mid_interval() {
    let m = model(PointMassBackend::Newton, (0.5, 10.0), (0.0, 20.0));
    // v0 = 1 m/s along x, a = -20 m/s² along x: in 100 ms the velocity goes 1 → -1; the speed
    // falls to 0.5 at t = 25 ms.
    let step = step_from_origin(&m, 1.0, DVec2::new(-20.0, 0.0));
    let s = step.state;
    assert!((s.speed - 0.5).abs() < 1e-12, "speed {}", s.speed);
    assert!((s.velocity.x - 0.5).abs() < 1e-12);
    // x = v0 t1 + a t1²/2 + v1 (dt − t1) = 0.025 − 0.00625 + 0.5 · 0.075.
    assert!(
        (s.x() - (0.025 - 0.006_25 + 0.0375)).abs() < 1e-12,
        "x {}",
        s.x()
    );
    // tactics2d's end-of-interval check: speed |1 − 2| = 1 is inside the range, so it would
    // have reversed to -1 m/s with x = 0.1 − 0.1 = 0.
    let end = 1.0 - 20.0 * 0.1;
    assert!(m.limits().speed.unwrap().contains(f64::abs(end)));
}

/// P3: tactics2d's newton keeps an initial speed above the maximum (8 with max 5 stays 8);
/// kinetics2d clamps it onto the range first, in both backends.
#[rstest]
#[case::newton(PointMassBackend::Newton, "newton")]
#[case::euler(PointMassBackend::Euler, "euler")]
fn initial_over_range_speed_clamped(#[case] backend: PointMassBackend, #[case] folder: &str) {
    let m = model(backend, (0.0, 5.0), (0.0, 2.0));
    let step = step_from_origin(&m, 8.0, DVec2::ZERO);
    assert!((step.state.speed - 5.0).abs() < 1e-15);
    assert!((step.state.x() - 0.5).abs() < 1e-12);
    let data: Value = reference::read_json(
        data!().join(format!("PointMass_{folder}/initial_over_max_speed.json")),
    );
    let tactics2d_x = data["steps"][0]["state"]["x"].as_f64().unwrap();
    // newton: 0.8 m at 8 m/s; euler's trapezoid mixes 8 and 5 m/s in its first sub-step.
    assert!(tactics2d_x > 0.5 + 1e-3, "tactics2d x {tactics2d_x}");
}

/// P4: tactics2d resets the heading of a stopped point mass to `atan2(0, 0) = 0`; kinetics2d
/// keeps it.
#[rstest]
#[case::newton(PointMassBackend::Newton)]
#[case::euler(PointMassBackend::Euler)]
fn heading_kept_at_standstill(#[case] backend: PointMassBackend) {
    let m = model(backend, (0.0, 10.0), (0.0, 2.0));
    let start = State::new(0, 0.0, 0.0, 1.0, 0.0);
    let step = m.step(&start, DVec2::ZERO, None).unwrap();
    assert_eq!(step.state.heading, 1.0);
    assert_eq!(step.state.velocity, DVec2::ZERO);
    // Braking exactly to rest keeps the heading of the motion.
    // 0.2 − 2 · 0.1 is exactly 0 in floating point: one sub-step of 100 ms lands on rest.
    let m = PointMass::new(PointMassParams {
        speed_range: (0.0, 10.0).into(),
        delta_t: Some(100),
        backend,
        ..PointMassParams::default()
    })
    .unwrap();
    let moving = State::new(0, 0.0, 0.0, PI / 2.0, 0.0).with_velocity(DVec2::new(0.0, 0.2));
    let stopped = m.step(&moving, DVec2::new(0.0, -2.0), None).unwrap().state;
    assert_eq!(stopped.velocity, DVec2::ZERO);
    assert!(
        (stopped.heading - PI / 2.0).abs() < 1e-15,
        "heading {}",
        stopped.heading
    );
}

/// P5: tactics2d's point mass reports `atan2` in [−π, π]; kinetics2d reports `[0, 2π)`.
#[rstest]
#[case::newton(PointMassBackend::Newton)]
#[case::euler(PointMassBackend::Euler)]
fn heading_in_zero_two_pi(#[case] backend: PointMassBackend) {
    let m = model(backend, (0.0, 10.0), (0.0, 2.0));
    let moving_down = State::new(0, 0.0, 0.0, 0.0, 0.0).with_velocity(DVec2::new(1.0, -1.0));
    let s = m.step(&moving_down, DVec2::ZERO, None).unwrap().state;
    assert!(
        (s.heading - 7.0 * PI / 4.0).abs() < 1e-12,
        "heading {}",
        s.heading
    );
    let backwards = State::new(0, 0.0, 0.0, 0.0, 0.0).with_velocity(DVec2::new(-1.0, -1e-300));
    let s = m.step(&backwards, DVec2::ZERO, None).unwrap().state;
    assert!((0.0..TAU).contains(&s.heading), "heading {}", s.heading);
}
