//! Regression tests for tactics2d master's false rejections (research report §4; master's
//! drift model shares the kinematic model's `verify_state`): rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range are the
//! model's own output and are accepted.

use std::f64::consts::PI;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::Verifier as _;
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use rstest::rstest;

fn model(backend: SingleTrackBackend) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(0.0, 30.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        backend,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap()
}

fn accepted(m: &SingleTrackDrift, state: &State, last: &State) {
    let t = m.check_transition(state, last, None).unwrap();
    assert!(t.valid, "{t:?}");
    assert!(m.verify_state(state, last, None).unwrap());
}

#[rstest]
fn rest_to_rest(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let m = model(backend);
    let rest = State::new(0, 12.0, -3.0, 1.0, 0.0);
    for action in [VehicleAction::new(0.0, 0.3), VehicleAction::new(-8.0, -0.5)] {
        let next = m.step(&rest, action, None).unwrap().state;
        assert_eq!(next.speed, 0.0);
        accepted(&m, &next, &rest);
    }
}

#[rstest]
fn straight_at_constant_speed(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let m = model(backend);
    let mut last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    for _ in 0..5 {
        let next = m
            .step(&last, VehicleAction::new(0.0, 0.0), None)
            .unwrap()
            .state;
        accepted(&m, &next, &last);
        last = next;
    }
    accepted(
        &m,
        &State::new(100, 1.0, 0.0, 0.0, 10.0),
        &State::new(0, 0.0, 0.0, 0.0, 10.0),
    );
}

#[rstest]
fn heading_near_pi(
    #[values(PI - 0.01, PI, PI + 0.01)] heading: f64,
    #[values(-0.2, 0.0, 0.2)] steer: f64,
) {
    let m = model(SingleTrackBackend::Rk4);
    let last = State::new(0, 50.0, 20.0, heading, 8.0);
    let next = m
        .step(&last, VehicleAction::new(0.5, steer), None)
        .unwrap()
        .state;
    accepted(&m, &next, &last);
}

#[rstest]
fn turn_above_half_steer(
    #[values(0.6, 0.75, 0.9, 1.0, 1.4)] fraction: f64,
    #[values(2.0, 8.0, 25.0)] speed: f64,
) {
    let m = model(SingleTrackBackend::Rk4);
    for steer in [0.5 * fraction, -0.5 * fraction] {
        let mut last = State::new(0, 0.0, 0.0, 1.0, speed);
        for _ in 0..10 {
            let next = m
                .step(&last, VehicleAction::new(0.0, steer), None)
                .unwrap()
                .state;
            accepted(&m, &next, &last);
            last = next;
        }
    }
}
