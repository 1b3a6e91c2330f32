//! Accuracy of `rk4` at the default 5 ms sub-step: the position after 10 s of a smooth
//! manoeuvre (acceleration `0.5 sin(2πt/4)`, steering `0.3 sin(2πt/3)`, held per 100 ms step,
//! speeds ≥ 2 m/s) against the same right-hand side integrated with RK4 at 0.05 ms.
//! Requirement: at most 1e-6 m. Measured: see the test output (`--nocapture`).

use kinetics2d_single_track_kinematics::{
    KinematicInput, SingleTrackKinematics, SingleTrackKinematicsParams, rhs,
};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::accuracy::{fine_rk4_100ms, position_error, smooth_manoeuvre};
use rstest::rstest;

fn action(k: usize) -> VehicleAction {
    smooth_manoeuvre(k, 0.3)
}

#[rstest]
#[case::v2(2.0)]
#[case::v5(5.0)]
#[case::v15(15.0)]
#[case::v30(30.0)]
fn rk4_at_5ms_is_within_1e_6_m_after_10_s(#[case] v0: f64) {
    let params = SingleTrackKinematicsParams::default();
    let model = SingleTrackKinematics::new(params).unwrap();
    let mut state = State::new(0, 0.0, 0.0, 0.0, v0);
    let mut fine = [0.0, 0.0, 0.0, v0];
    for k in 0..100 {
        let a = action(k);
        state = model.step(&state, a, None).unwrap().state;
        let input = KinematicInput::new(params.lf, params.lr, a.accel, a.steer);
        fine = fine_rk4_100ms(fine, |s: &[f64; 4]| rhs(s, &input));
        assert!(state.speed >= 2.0);
    }
    let err = position_error(&state, &fine);
    eprintln!("kinematics v0 = {v0}: position error after 10 s {err:.3e} m");
    assert!(err <= 1e-6, "{err:e}");
}
