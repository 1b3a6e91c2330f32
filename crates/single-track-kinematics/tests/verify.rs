//! `verify_state`: never rejects the model's own output, rejects clearly infeasible states.

use kinetics2d_integrate::Backend;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use proptest::prelude::*;

fn model(backend: Backend) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 30.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        backend,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap()
}

proptest! {
    #[test]
    fn own_output_is_accepted(
        v0 in -5.0f64..30.0,
        heading in -10.0f64..10.0,
        accel in -20.0f64..20.0,
        steer in -1.0f64..1.0,
        interval in 1u32..400,
        euler in any::<bool>(),
    ) {
        let m = model(if euler { Backend::Euler } else { Backend::Rk4 });
        let start = State::new(0, 3.0, -2.0, heading, v0);
        let out = m.step(&start, VehicleAction::new(accel, steer), Some(interval)).unwrap().state;
        prop_assert!(m.verify_state(&out, &start, None).unwrap());
        prop_assert!(m.verify_state(&out, &start, Some(interval)).unwrap());
    }
}

#[test]
fn trajectories_of_the_model_verify() {
    let m = model(Backend::Rk4);
    let mut state = State::new(0, 0.0, 0.0, 3.1, 0.0);
    let mut t = Trajectory::new();
    t.push(state).unwrap();
    for k in 0..100 {
        let action = VehicleAction::new(
            if k < 50 { 3.0 } else { -8.0 },
            if k % 20 < 10 { 0.5 } else { -0.5 },
        );
        state = m.step(&state, action, None).unwrap().state;
        t.push(state).unwrap();
    }
    assert!(m.verify_states(&t).unwrap());
}

#[test]
fn infeasible_states_are_rejected() {
    let m = model(Backend::Rk4);
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let good = m
        .step(&last, VehicleAction::new(1.0, 0.2), None)
        .unwrap()
        .state;
    assert!(m.verify_state(&good, &last, None).unwrap());
    let mut too_fast = good;
    too_fast.speed = 31.0;
    assert!(!m.verify_state(&too_fast, &last, None).unwrap());
    let mut jumped = good;
    jumped.speed = 12.0; // +2 m/s in 0.1 s, the range allows +0.3
    assert!(!m.verify_state(&jumped, &last, None).unwrap());
    let mut teleported = good;
    teleported.position.x += 1.0;
    assert!(!m.verify_state(&teleported, &last, None).unwrap());
    let mut spun = good;
    spun.heading = 1.0;
    assert!(!m.verify_state(&spun, &last, None).unwrap());
    assert!(m.verify_state(&good, &last, Some(0)).is_err());
}
