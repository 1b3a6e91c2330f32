//! The differences from tactics2d, one test each (listed in `docs/deviations.md`).

mod common;

use std::f64::consts::TAU;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{KinematicInput, slip_angle};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::properties::assert_brakes_to_rest_without_creep;
use kinetics2d_testkit::reference;
use rstest::rstest;

/// The reference `brake_to_stop` (10 m/s, −6 m/s², steer 0.05): kinetics2d stops exactly when
/// the speed reaches 0 inside a sub-step. With RK4 the heading turned is the exact
/// `v0² / (2|a|) · cos β tan δ / L` to 1e-12 and the vehicle stays put once stopped;
/// tactics2d 0.1.9 (RK4, then clip) creeps backwards by about 1.5 mm and 2.7e-5 rad per step.
#[test]
fn braking_stops_exactly_at_zero_without_creep() {
    let scenario = reference::scenario(kinetics2d_testkit::data!(
        "tactics2d-0.1.9/brake_to_stop.json"
    ));
    let model = common::model(&scenario.constructor_kwargs, SingleTrackBackend::Rk4);
    let mut state = scenario.initial_state.to_state();
    let mut trajectory = vec![state];
    for step in &scenario.steps {
        state = model.step(&state, step.action(), None).unwrap().state;
        trajectory.push(state);
    }
    let gain = KinematicInput::new(1.4, 1.4, 0.0, 0.05).yaw_per_speed;
    let exact = 10.0 * 10.0 / 12.0 * gain;
    assert!(
        (state.heading - exact).abs() <= 1e-12,
        "{} vs {exact}",
        state.heading
    );
    // Monotone forward progress, and nothing moves after the stop.
    for pair in trajectory.windows(2) {
        let forward = (pair[1].position - pair[0].position).dot(pair[0].velocity);
        assert!(forward >= 0.0);
        assert!(pair[1].heading >= pair[0].heading);
        if pair[0].speed == 0.0 {
            assert_eq!(pair[1].position, pair[0].position);
            assert_eq!(pair[1].heading, pair[0].heading);
        }
    }
    // tactics2d 0.1.9 keeps creeping backwards while "stopped".
    let stopped: Vec<_> = scenario
        .steps
        .iter()
        .filter(|s| s.state.speed == 0.0)
        .collect();
    assert!(stopped.len() > 5);
    assert!(
        stopped
            .windows(2)
            .all(|w| w[1].state.x < w[0].state.x - 1e-3)
    );
    assert!((scenario.steps.last().unwrap().state.heading - exact).abs() > 3e-4);
}

/// The same with Euler: no creep either, and the stop is reached inside the sub-step.
#[test]
fn euler_braking_holds_at_zero() {
    let model = common::reference_model(SingleTrackBackend::Euler);
    let start = State::new(0, 0.0, 0.0, 0.0, 1.0);
    let action = VehicleAction::new(-6.0, 0.2);
    let states = assert_brakes_to_rest_without_creep(&model, start, action, 5);
    for w in states.windows(2) {
        assert!(w[1].position.x >= w[0].position.x && w[1].heading >= w[0].heading);
    }
}

/// Reaching the top of the speed range inside a sub-step: ride it from there on.
#[test]
fn top_speed_is_reached_inside_the_substep() {
    let model = common::reference_model(SingleTrackBackend::Rk4);
    let state = State::new(0, 0.0, 0.0, 0.0, 29.99);
    let out = model
        .step(&state, VehicleAction::new(3.0, 0.0), None)
        .unwrap()
        .state;
    assert_eq!(out.speed, 30.0);
    // 29.99 → 30 in 1/300 s at 3 m/s², then 30 m/s: x = 29.99 t1 + 1.5 t1² + 30 (0.1 − t1).
    let t1 = 0.01 / 3.0;
    let exact = 29.99 * t1 + 1.5 * t1 * t1 + 30.0 * (0.1 - t1);
    assert!(
        (out.position.x - exact).abs() <= 1e-12,
        "{} vs {exact}",
        out.position.x
    );
}

/// An initial speed above the range is clamped onto it before integrating (tactics2d moves the
/// first sub-step at the out-of-range speed).
#[test]
fn initial_speed_outside_the_range_is_clamped_first() {
    let model = common::reference_model(SingleTrackBackend::Rk4);
    let out = model
        .step(
            &State::new(0, 0.0, 0.0, 0.0, 35.0),
            VehicleAction::new(0.0, 0.0),
            None,
        )
        .unwrap()
        .state;
    assert_eq!(out.speed, 30.0);
    assert!((out.position.x - 3.0).abs() <= 1e-12);
    // The acceleration acts from the first instant (found by the verify crate's
    // no-false-rejection test: the first sub-step used to be held at the limit).
    let braking = model
        .step(
            &State::new(0, 0.0, 0.0, 0.0, 35.0),
            VehicleAction::new(-5.0, 0.0),
            None,
        )
        .unwrap()
        .state;
    assert!((braking.speed - 29.5).abs() <= 1e-12, "{}", braking.speed);
}

/// Output velocity along φ + β, `slip_angle = β`, `yaw_rate` the kinematic yaw rate
/// (tactics2d: velocity along φ, no slip angle, no yaw rate).
#[rstest]
#[case::left(0.3)]
#[case::right(-0.4)]
fn velocity_points_along_heading_plus_beta(#[case] steer: f64) {
    let model = common::reference_model(SingleTrackBackend::Rk4);
    let out = model
        .step(
            &State::new(0, 0.0, 0.0, 1.0, 10.0),
            VehicleAction::new(0.5, steer),
            None,
        )
        .unwrap()
        .state;
    let beta = slip_angle(1.4, 1.4, steer);
    assert_eq!(out.slip_angle, Some(beta));
    let direction = out.velocity.y.atan2(out.velocity.x).rem_euclid(TAU);
    assert!((direction - (out.heading + beta).rem_euclid(TAU)).abs() <= 1e-12);
    assert!((out.velocity.length() - out.speed).abs() <= 1e-12);
    let gain = KinematicInput::new(1.4, 1.4, 0.0, steer).yaw_per_speed;
    assert!((out.yaw_rate.unwrap() - out.speed * gain).abs() <= 1e-15);
    assert_eq!(out.accel, 0.5);
    assert!((out.acceleration.length() - 0.5).abs() < 1e-15);
}

/// Heading in [0, 2π) (tactics2d's `np.mod` can return exactly 2π).
#[test]
fn heading_is_in_zero_two_pi() {
    let model = common::reference_model(SingleTrackBackend::Rk4);
    let mut state = State::new(0, 0.0, 0.0, 0.0, 8.0);
    for _ in 0..200 {
        state = model
            .step(&state, VehicleAction::new(0.0, -0.5), None)
            .unwrap()
            .state;
        assert!((0.0..TAU).contains(&state.heading));
    }
    let out = model
        .step(
            &State::new(0, 0.0, 0.0, -1e-17, 0.0),
            VehicleAction::default(),
            None,
        )
        .unwrap()
        .state;
    assert_eq!(out.heading, 0.0);
}
