//! Accuracy of `rk4` at the default 5 ms sub-step: the position after 10 s of a smooth
//! manoeuvre (acceleration `0.5 sin(2πt/4)`, steering `0.3 sin(2πt/3)`, held per 100 ms step,
//! speeds ≥ 2 m/s) against the same right-hand side integrated with RK4 at 0.05 ms.
//! Requirement: at most 1e-6 m. Measured: see the test output (`--nocapture`).

use kinetics2d_integrate::{Integrator, Rk4};
use kinetics2d_single_track_kinematics::{
    KinematicInput, SingleTrackKinematics, SingleTrackKinematicsParams, rhs,
};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use rstest::rstest;

fn action(k: usize) -> VehicleAction {
    let t = 0.1 * k as f64;
    VehicleAction::new(
        0.5 * (std::f64::consts::TAU * t / 4.0).sin(),
        0.3 * (std::f64::consts::TAU * t / 3.0).sin(),
    )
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
    let h = 0.05e-3;
    for k in 0..100 {
        let a = action(k);
        state = model.step(&state, a, None).unwrap().state;
        let input = KinematicInput::new(params.lf, params.lr, a.accel, a.steer);
        for _ in 0..2000 {
            fine = Rk4::step(|s: &[f64; 4]| rhs(s, &input), &fine, h);
        }
        assert!(state.speed >= 2.0);
    }
    let err = ((state.x() - fine[0]).powi(2) + (state.y() - fine[1]).powi(2)).sqrt();
    eprintln!("kinematics v0 = {v0}: position error after 10 s {err:.3e} m");
    assert!(err <= 1e-6, "{err:e}");
}
