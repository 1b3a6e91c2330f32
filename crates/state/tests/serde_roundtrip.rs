//! Round trips of the serde feature: `State`, `Trajectory`, `Bounds` and `RangeSpec` through JSON.

use kinetics2d_state::{Bounds, DVec2, RangeSpec, State, Trajectory, VehicleAction};

#[test]
fn state_round_trips_exactly() {
    let state = State::new(100, 1.0 / 3.0, -2.5e-7, 6.283_185_307_179_585, -4.2)
        .with_yaw_rate(0.123_456_789_012_345_67)
        .with_slip_angle(-0.01)
        .with_wheel_speeds(30.1, 29.9);
    let json = serde_json::to_string(&state).unwrap();
    let back: State = serde_json::from_str(&json).unwrap();
    assert_eq!(back, state);
    let plain = State::new(0, 0.0, 0.0, 0.0, 1.0).with_velocity(DVec2::new(0.6, 0.8));
    let back: State = serde_json::from_str(&serde_json::to_string(&plain).unwrap()).unwrap();
    assert_eq!(back, plain);
}

#[test]
fn trajectory_round_trips_and_revalidates() {
    let t = Trajectory::from_states(vec![
        State::new(0, 0.0, 0.0, 0.0, 1.0),
        State::new(100, 0.1, 0.0, 0.0, 1.0),
        State::new(300, 0.3, 0.0, 0.0, 1.0),
    ])
    .unwrap();
    let json = serde_json::to_string(&t).unwrap();
    let back: Trajectory = serde_json::from_str(&json).unwrap();
    assert_eq!(back, t);
    assert!(!back.is_stable_frequency());

    // A serialized trajectory whose frames go backwards is refused on the way in.
    let bad = json.replacen("\"frame\":300", "\"frame\":50", 1);
    let err = serde_json::from_str::<Trajectory>(&bad).unwrap_err();
    assert!(err.to_string().contains("does not increase"), "{err}");
}

#[test]
fn bounds_and_specs_round_trip() {
    let b = Bounds::new("speed_range", 0.0, 30.0).unwrap();
    let json = serde_json::to_string(&b).unwrap();
    assert_eq!(json, "[0.0,30.0]");
    assert_eq!(serde_json::from_str::<Bounds>(&json).unwrap(), b);
    assert!(serde_json::from_str::<Bounds>("[3.0,1.0]").is_err());

    for spec in [RangeSpec::Scalar(5.0), RangeSpec::Pair(-0.5, 0.5)] {
        let json = serde_json::to_string(&spec).unwrap();
        assert_eq!(serde_json::from_str::<RangeSpec>(&json).unwrap(), spec);
    }
    let action = VehicleAction::new(1.5, -0.25);
    let json = serde_json::to_string(&action).unwrap();
    assert_eq!(
        serde_json::from_str::<VehicleAction>(&json).unwrap(),
        action
    );
}
