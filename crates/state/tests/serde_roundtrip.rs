//! Round trips of the serde feature: `State`, `Trajectory`, `Bounds` and `RangeSpec` through JSON
//! (the test kit's round-trip harness: equal back through the text and through
//! `serde_json::Value`, the same text again).

use kinetics2d_state::{Bounds, DVec2, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_testkit::serde::{assert_round_trip, assert_unknown_field_refused};

#[test]
fn state_round_trips_exactly() {
    let state = State::new(100, 1.0 / 3.0, -2.5e-7, 6.283_185_307_179_585, -4.2)
        .with_yaw_rate(0.123_456_789_012_345_67)
        .with_slip_angle(-0.01)
        .with_wheel_speeds(30.1, 29.9);
    assert_round_trip(&state);
    assert_round_trip(&State::new(0, 0.0, 0.0, 0.0, 1.0).with_velocity(DVec2::new(0.6, 0.8)));
    assert_unknown_field_refused(&state, "wheel_base");
}

#[test]
fn trajectory_round_trips_and_revalidates() {
    let t = Trajectory::from_states(vec![
        State::new(0, 0.0, 0.0, 0.0, 1.0),
        State::new(100, 0.1, 0.0, 0.0, 1.0),
        State::new(300, 0.3, 0.0, 0.0, 1.0),
    ])
    .unwrap();
    let json = assert_round_trip(&t);
    let back: Trajectory = serde_json::from_str(&json).unwrap();
    assert!(!back.is_stable_frequency());

    // A serialized trajectory whose frames go backwards is refused on the way in.
    let bad = json.replacen("\"frame\":300", "\"frame\":50", 1);
    let err = serde_json::from_str::<Trajectory>(&bad).unwrap_err();
    assert!(err.to_string().contains("does not increase"), "{err}");
}

#[test]
fn bounds_and_specs_round_trip() {
    let b = Bounds::new("speed_range", 0.0, 30.0).unwrap();
    assert_eq!(assert_round_trip(&b), "[0.0,30.0]");
    assert!(serde_json::from_str::<Bounds>("[3.0,1.0]").is_err());

    for spec in [RangeSpec::Scalar(5.0), RangeSpec::Pair(-0.5, 0.5)] {
        assert_round_trip(&spec);
    }
    assert_round_trip(&VehicleAction::new(1.5, -0.25));
}
