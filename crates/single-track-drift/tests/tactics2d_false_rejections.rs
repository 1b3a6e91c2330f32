//! Regression tests for tactics2d master's false rejections (research report §4; master's
//! drift model shares the kinematic model's `verify_state`): rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range are the
//! model's own output and are accepted.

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

// The heading-near-π and turn grids (the testkit's macro; the cases as listed there).
kinetics2d_testkit::heading_and_turn_false_rejection_tests!(model(SingleTrackBackend::Rk4));
