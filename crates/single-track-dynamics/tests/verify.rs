//! `verify_state`: never rejects the model's own output, rejects clearly infeasible states.

use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use proptest::prelude::*;

fn model() -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 45.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap()
}

proptest! {
    #[test]
    fn own_output_is_accepted(
        v0 in -5.0f64..45.0,
        heading in -10.0f64..10.0,
        yaw in proptest::option::of(-2.0f64..2.0),
        slip in proptest::option::of(-0.3f64..0.3),
        accel in -20.0f64..20.0,
        steer in -1.0f64..1.0,
        interval in 1u32..300,
    ) {
        let m = model();
        let mut start = State::new(0, 3.0, -2.0, heading, v0);
        start.yaw_rate = yaw;
        start.slip_angle = slip;
        let out = m.step(&start, VehicleAction::new(accel, steer), Some(interval)).unwrap().state;
        prop_assert!(m.verify_state(&out, &start, None).unwrap());
    }
}

#[test]
fn infeasible_states_are_rejected() {
    let m = model();
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let good = m
        .step(&last, VehicleAction::new(1.0, 0.2), None)
        .unwrap()
        .state;
    assert!(m.verify_state(&good, &last, None).unwrap());
    let mut too_fast = good;
    too_fast.speed = 46.0;
    assert!(!m.verify_state(&too_fast, &last, None).unwrap());
    let mut jumped = good;
    jumped.speed = 9.0; // −1 m/s in 0.1 s, the range allows −0.8
    assert!(!m.verify_state(&jumped, &last, None).unwrap());
    let mut teleported = good;
    teleported.position.y += 0.5;
    assert!(!m.verify_state(&teleported, &last, None).unwrap());
}
