//! Regression: the grip cap's bound `μ g / v` is NaN once an overflowing input makes `v`
//! infinite (`∞ / ∞`), and `f64::clamp` panics on a NaN bound; the step must report the
//! overflow instead (found by the Python suite's huge-input test).

use kinetics2d_single_track_kinematics::{
    Error, PhysicsModel, SingleTrackBackend, SingleTrackKinematics, SingleTrackKinematicsParams,
    State, VehicleAction,
};
use rstest::rstest;

#[rstest]
fn an_overflowing_step_is_an_error_not_a_panic(
    #[values(None, Some(0.85))] mu: Option<f64>,
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        mu,
        backend,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap();
    let state = State::new(0, 0.0, 0.0, 0.0, 1e308);
    // RK4's stages overflow, Euler's single evaluation stays just finite: either way a
    // finite state or the overflow error, never a panic.
    match model.step(&state, VehicleAction::new(1e308, 0.1), None) {
        Ok(step) => assert!(step.state.validate().is_ok(), "{mu:?} {backend}: {step:?}"),
        Err(e) => assert!(matches!(e, Error::Overflow { .. }), "{mu:?} {backend}: {e}"),
    }
}
