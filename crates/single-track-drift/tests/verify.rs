//! Verification of the drift model: each clearly infeasible transition is rejected by its own
//! outer bound (from the tire's friction limit); a pass is an outer bound.

use kinetics2d_single_track_drift::Verifier as _;
use kinetics2d_single_track_drift::{Check, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::verify::{
    assert_frames_must_increase, assert_report_over_gaps, assert_reproduced,
    assert_spoiled_rejected, legal_at_10_m_s,
};
use rstest::rstest;

fn model() -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        speed_range: RangeSpec::Pair(0.0, 40.0),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap()
}

fn legal() -> (SingleTrackDrift, State, State) {
    legal_at_10_m_s(model(), VehicleAction::new(1.0, 0.05))
}

#[test]
fn legal_transition_is_reproduced() {
    let (m, last, next) = legal();
    assert_reproduced(&m, &next, &last, VehicleAction::new(1.0, 0.05), 1e-3);
}

/// |v̇| ≤ 11.5 + μ̂ g: a 4 m/s change in 100 ms (40 m/s², the acceleration cases below) is
/// beyond it.
#[test]
fn the_acceleration_bound_is_command_and_friction_below_40() {
    let limit = 11.5 + model().friction_bound() * 9.81;
    assert!(limit < 40.0, "{limit}");
}

/// The legal transition with its end state changed: rejected by that quantity's check.
#[rstest]
#[case::speed_outside_speed_range(|s: &mut State| s.speed = 40.5, Check::Speed)]
#[case::accelerating_beyond_command_and_friction(|s: &mut State| s.speed = 14.0, Check::Accel)]
#[case::braking_beyond_command_and_friction(|s: &mut State| s.speed = 6.0, Check::Accel)]
#[case::heading_change_beyond_the_yaw_limit(|s: &mut State| s.heading = 3.0, Check::Heading)]
#[case::displacement_beyond_maximum_travel(|s: &mut State| s.position.x += 5.0, Check::Displacement)]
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
    let spoil = |s: &mut State| s.position.y += 10.0;
    assert_report_over_gaps(&model(), start, &steps, 4, spoil, Check::Displacement);
}

/// A steering range reaching beyond ±π/2 (found by the CLI fuzz test): `tan` of its largest
/// end is no bound on `|tan δ|` inside it (`tan 9.4 ≈ 0.025`), so the heading bound made the
/// model's own transitions infeasible. Such ranges now get no heading bound; the steps the
/// model takes under them verify (the first from a state without a yaw rate, the kinematic
/// default, the others with the yaw rate the model wrote).
#[test]
fn steering_range_beyond_a_right_angle_has_no_heading_bound() {
    let m = SingleTrackDrift::new(SingleTrackDriftParams {
        steer_range: RangeSpec::Scalar(9.4),
        interval: 7,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap();
    for steer in [1.2, 1.5, 1.57, 3.0, -9.0] {
        let mut last = State::new(0, -19.3, 54.2, 11.1, 3.9);
        let mut trajectory = vec![last];
        for _ in 0..6 {
            last = m
                .step(&last, VehicleAction::new(-5.0, steer), None)
                .unwrap()
                .state;
            trajectory.push(last);
        }
        for pair in trajectory.windows(2) {
            let t = m.check_transition(&pair[1], &pair[0], None).unwrap();
            assert!(t.valid, "steer {steer}: {t:?}");
        }
    }
}
