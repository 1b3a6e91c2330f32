//! Regression tests for tactics2d master's false rejections (research report §4; master's
//! drift model shares the kinematic model's `verify_state`): rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range are the
//! model's own output and are accepted.

use std::f64::consts::PI;

use kinetics2d_single_track_drift::{
    PhysicsModel, SingleTrackBackend, SingleTrackDrift, SingleTrackDriftParams,
};
use kinetics2d_testkit::false_rejections::{self, REFERENCE_RANGES};
use rstest::rstest;

fn model(backend: SingleTrackBackend) -> SingleTrackDrift {
    let [steer_range, speed_range, accel_range] = REFERENCE_RANGES;
    SingleTrackDrift::new(SingleTrackDriftParams {
        steer_range,
        speed_range,
        accel_range,
        backend,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap()
}

#[rstest]
fn rest_to_rest(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    false_rejections::rest_to_rest(&model(backend));
}

#[rstest]
fn straight_at_constant_speed(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    false_rejections::straight_at_constant_speed(&model(backend), 5);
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
