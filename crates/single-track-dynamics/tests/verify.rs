//! Verification of the dynamic model: each clearly infeasible transition is rejected by its
//! own outer bound; a pass says which check decided (the outer bounds).

use kinetics2d_single_track_dynamics::{Check, SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::verify::{
    assert_frames_must_increase, assert_report_over_gaps, assert_reproduced,
    assert_spoiled_rejected, legal_at_10_m_s,
};
use rstest::rstest;

fn model() -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 45.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap()
}

fn legal() -> (SingleTrackDynamics, State, State) {
    legal_at_10_m_s(model(), VehicleAction::new(1.0, 0.2))
}

#[test]
fn legal_transition_passes_the_outer_bounds() {
    let (m, last, next) = legal();
    assert_reproduced(&m, &next, &last, VehicleAction::new(1.0, 0.2), 1e-4);
}

/// The legal transition with its end state changed: rejected by that quantity's check.
#[rstest]
#[case::speed_outside_speed_range(|s: &mut State| s.speed = 46.0, Check::Speed)]
// −1 m/s in 0.1 s is −10 m/s²; the range allows −8.
#[case::braking_beyond_accel_range(|s: &mut State| s.speed = 9.0, Check::Accel)]
// +5 m/s² > 3.
#[case::accelerating_beyond_accel_range(|s: &mut State| s.speed = 10.5, Check::Accel)]
#[case::displacement_beyond_maximum_travel(|s: &mut State| s.position.y += 0.5, Check::Displacement)]
fn rejects(#[case] spoil: fn(&mut State), #[case] check: Check) {
    let (m, last, next) = legal();
    assert_spoiled_rejected(&m, &last, &next, spoil, check);
}

#[test]
fn rejects_frame_that_does_not_increase() {
    let (m, last, next) = legal();
    assert_frames_must_increase(&m, &last, &next);
}

#[test]
fn report_over_a_trajectory_with_gaps() {
    let steps = [100, 250, 40, 100, 33].map(|i| (VehicleAction::new(-2.0, 0.1), i));
    let start = State::new(0, 0.0, 0.0, 0.0, 12.0);
    assert_report_over_gaps(&model(), start, &steps, 3, |s| s.speed += 1.0, Check::Accel);
}
