//! Regression tests for tactics2d master's false rejections (research report §4; master's
//! dynamic model shares the kinematic model's `verify_state`): rest to rest, straight driving
//! at constant speed, headings near π and turns above about 55 % of the steering range are the
//! model's own output and are accepted.

mod common;

use std::f64::consts::PI;

use common::reference_model as model;
use kinetics2d_single_track_dynamics::SingleTrackBackend;
use kinetics2d_testkit::false_rejections;
use rstest::rstest;

#[rstest]
fn rest_to_rest(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let (rest, next) = false_rejections::rest_to_rest(&model(backend));
    for s in next {
        assert_eq!(s.position, rest.position);
    }
}

#[rstest]
fn straight_at_constant_speed(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let (first, _) = false_rejections::straight_at_constant_speed(&model(backend), 5);
    assert!((first.position.x - 1.0).abs() < 1e-12);
}

#[rstest]
fn heading_near_pi(
    #[values(PI - 0.01, PI, PI + 0.01)] heading: f64,
    #[values(-0.2, 0.0, 0.2)] steer: f64,
) {
    false_rejections::heading_near_pi(&model(SingleTrackBackend::Rk4), heading, steer);
}

/// Ten steps, so that the carried yaw rate builds up.
#[rstest]
fn turn_above_half_steer(
    #[values(0.6, 0.75, 0.9, 1.0, 1.4)] fraction: f64,
    #[values(2.0, 8.0, 25.0)] speed: f64,
) {
    false_rejections::turn_above_half_steer(&model(SingleTrackBackend::Rk4), fraction, speed, 10);
}
