//! Regression tests for tactics2d master's false rejections (research report §4; master's
//! dynamic model shares the kinematic model's `verify_state`): rest to rest, straight driving
//! at constant speed, headings near π and turns above about 55 % of the steering range are the
//! model's own output and are accepted.

mod common;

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

// The heading-near-π and turn grids (the testkit's macro; the cases as listed there).
kinetics2d_testkit::heading_and_turn_false_rejection_tests!(model(SingleTrackBackend::Rk4));
