//! Accuracy of `rk4` at the default 5 ms sub-step: the position after 10 s of a smooth
//! manoeuvre (acceleration `0.5 sin(2πt/4)`, steering `0.1 sin(2πt/3)`, held per 100 ms step,
//! speeds ≥ 2 m/s) against the same right-hand side integrated with RK4 at 0.05 ms.
//! Requirement: at most 1e-4 m. Measured: see the test output (`--nocapture`).

use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams, rhs};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::accuracy::{fine_rk4_100ms, position_error, smooth_manoeuvre};
use rstest::rstest;

fn action(k: usize) -> VehicleAction {
    smooth_manoeuvre(k, 0.1)
}

#[rstest]
#[case::seed_v2(SingleTrackDynamicsParams::default(), 2.0)]
#[case::seed_v5(SingleTrackDynamicsParams::default(), 5.0)]
#[case::seed_v15(SingleTrackDynamicsParams::default(), 15.0)]
#[case::seed_v30(SingleTrackDynamicsParams::default(), 30.0)]
#[case::bmw_320i_v2(SingleTrackDynamicsParams::bmw_320i(), 2.0)]
#[case::bmw_320i_v15(SingleTrackDynamicsParams::bmw_320i(), 15.0)]
fn rk4_at_5ms_is_within_1e_4_m_after_10_s(
    #[case] params: SingleTrackDynamicsParams,
    #[case] v0: f64,
) {
    let model = SingleTrackDynamics::new(params).unwrap();
    let first = model.input(action(0));
    let (beta0, yaw0) = (first.beta_k, first.kinematic_yaw_rate(v0));
    let mut state = State::new(0, 0.0, 0.0, 0.0, v0)
        .with_yaw_rate(yaw0)
        .with_slip_angle(beta0);
    let mut fine = [0.0, 0.0, 0.0, v0, yaw0, beta0];
    for k in 0..100 {
        let a = action(k);
        state = model.step(&state, a, None).unwrap().state;
        let input = model.input(model.limits().clip(a));
        fine = fine_rk4_100ms(fine, |s: &[f64; 6]| rhs(s, &input));
        assert!(state.speed >= 2.0);
    }
    let err = position_error(&state, &fine);
    eprintln!(
        "dynamics v0 = {v0}: position error after 10 s {err:.3e} m (yaw rate {:.3e} rad/s off)",
        (state.yaw_rate.unwrap() - fine[4]).abs()
    );
    assert!(err <= 1e-4, "{err:e}");
}
