//! Verification of the drift model: each clearly infeasible transition is rejected by its own
//! outer bound (from the tire's friction limit); a pass is an outer bound.

use kinetics2d_single_track_drift::Verifier as _;
use kinetics2d_single_track_drift::{Check, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};

mod common;

/// The BMW 320i, speed [0, 40] m/s.
fn model() -> SingleTrackDrift {
    common::bmw_320i_up_to(40.0)
}

// The legal transition at 10 m/s under a = 1 m/s², δ = 0.05 rad; the gaps' trajectory
// spoiled by 10 m sideways after its fourth step.
kinetics2d_testkit::legal_transition_tests! {
    model: model(),
    action: VehicleAction::new(1.0, 0.05);
    legal_transition_is_reproduced within 1e-3;
    rejects: Check {
        #[case::speed_outside_speed_range(|s: &mut State| s.speed = 40.5, Check::Speed)]
        #[case::accelerating_beyond_command_and_friction(|s: &mut State| s.speed = 14.0, Check::Accel)]
        #[case::braking_beyond_command_and_friction(|s: &mut State| s.speed = 6.0, Check::Accel)]
        #[case::heading_change_beyond_the_yaw_limit(|s: &mut State| s.heading = 3.0, Check::Heading)]
        #[case::displacement_beyond_maximum_travel(|s: &mut State| s.position.x += 5.0, Check::Displacement)]
    }
    gaps: 4, |s: &mut State| s.position.y += 10.0, Check::Displacement;
}

/// |v̇| ≤ 11.5 + μ̂ g: a 4 m/s change in 100 ms (40 m/s², the acceleration cases above) is
/// beyond it.
#[test]
fn the_acceleration_bound_is_command_and_friction_below_40() {
    let limit = 11.5 + model().friction_bound() * 9.81;
    assert!(limit < 40.0, "{limit}");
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
