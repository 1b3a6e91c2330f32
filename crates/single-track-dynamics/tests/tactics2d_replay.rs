//! One-step replays of the high-speed tactics2d 0.1.9 scenarios from the reference states.
//!
//! tactics2d 0.1.9 integrates the same ST equations with RK4 per sub-step and carries yaw rate
//! and slip angle in its states, so from any reference state after the first (the first has
//! none, and tactics2d initialises β with `lr/lf` where kinetics2d uses `lr/L`, a documented
//! deviation) one step of kinetics2d reproduces the next reference state. Compared: every step
//! of the scenarios not flagged `numerically_unstable` whose start and end speed are at least
//! 2 m/s (the well-conditioned regime, where kinetics2d neither blends nor splits) and in which
//! tactics2d did not clip the speed. Tolerance: x, y, heading, speed, yaw rate and slip angle to
//! `1e-12` relative (error divided by `max(1, |reference|)`).

mod common;

use common::{RefState, flags, heading_err, load_scenario, model, rel_err};
use kinetics2d_single_track_dynamics::SingleTrackDynamics;
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use rstest::rstest;

const TOL: f64 = 1e-12;
const HIGH_SPEED: f64 = 2.0;

fn err(ours: &State, reference: &RefState) -> f64 {
    assert_eq!(ours.frame, reference.frame);
    rel_err(ours.x(), reference.x)
        .max(rel_err(ours.y(), reference.y))
        .max(heading_err(ours.heading, reference.heading))
        .max(rel_err(ours.speed, reference.speed))
        .max(rel_err(ours.yaw_rate.unwrap(), reference.yaw_rate.unwrap()))
        .max(rel_err(
            ours.slip_angle.unwrap(),
            reference.slip_angle.unwrap(),
        ))
}

#[rstest]
#[case::accel_steer_sinusoid("accel_steer_sinusoid")]
#[case::const_accel_straight("const_accel_straight")]
#[case::const_steer_turn("const_steer_turn")]
#[case::const_steer_turn_right("const_steer_turn_right")]
#[case::dt1_accel_from_5ms("dt1_accel_from_5ms")]
#[case::dt1_accel_steer_sinusoid("dt1_accel_steer_sinusoid")]
#[case::dt1_brake_to_stop("dt1_brake_to_stop")]
#[case::dt1_const_steer_turn("dt1_const_steer_turn")]
#[case::interval33_dt5("interval33_dt5")]
#[case::interval4_default_dt("interval4_default_dt")]
#[case::interval50_dt3("interval50_dt3")]
#[case::interval9_dt5("interval9_dt5")]
#[case::no_ranges("no_ranges")]
#[case::test_suite_vehicle("test_suite_vehicle")]
fn one_step_matches_tactics2d_0_1_9(#[case] name: &str) {
    assert!(!flags(name).numerically_unstable);
    let scenario = load_scenario(name);
    let m: SingleTrackDynamics = model(&scenario);
    let speed_range = scenario.constructor_kwargs.speed_range;
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    for pair in scenario.steps.windows(2) {
        let (last, step) = (&pair[0].state, &pair[1]);
        let inside =
            speed_range.is_none_or(|[lo, hi]| lo < step.state.speed && step.state.speed < hi);
        if last.speed < HIGH_SPEED || step.state.speed < HIGH_SPEED || !inside {
            continue;
        }
        let out = m
            .step(
                &last.to_state(),
                VehicleAction::new(step.action[0], step.action[1]),
                Some(step.interval),
            )
            .unwrap();
        assert_eq!(
            out.action,
            VehicleAction::new(step.applied_accel, step.applied_delta)
        );
        let e = err(&out.state, &step.state);
        assert!(e <= TOL, "{name} frame {}: error {e:e}", step.state.frame);
        worst = worst.max(e);
        compared += 1;
    }
    eprintln!("{name}: {compared} steps, max error {worst:e}");
    assert!(compared >= 10, "{name}: only {compared} steps compared");
}

/// The 60 one-sub-step cases (5 ms, no ranges) with speed ≥ 2 m/s, started from the yaw rate and
/// slip angle tactics2d 0.1.9 initialises (`φ̇ = v tan δ / L`, `β = atan(lr/lf tan δ)`), given
/// explicitly in the state.
#[test]
fn single_substep_grid_from_tactics2d_initial_values() {
    #[derive(serde::Deserialize)]
    struct Case {
        interval: u32,
        initial_state: RefState,
        action: [f64; 2],
        state: RefState,
    }
    #[derive(serde::Deserialize)]
    struct Grid {
        constructor_kwargs: common::Kwargs,
        model_attributes: common::Attributes,
        cases: Vec<Case>,
    }
    let grid: Grid = common::read("tactics2d-0.1.9/single_substep_grid.json");
    let k = &grid.constructor_kwargs;
    let m = SingleTrackDynamics::new(common::params(
        k,
        &grid.model_attributes,
        kinetics2d_integrate::SingleTrackBackend::Rk4,
    ))
    .unwrap();
    let mut compared = 0;
    let mut worst: f64 = 0.0;
    for case in grid
        .cases
        .iter()
        .filter(|c| c.initial_state.speed >= HIGH_SPEED && c.state.speed >= HIGH_SPEED)
    {
        let (v, delta) = (case.initial_state.speed, case.action[1]);
        let start = case
            .initial_state
            .to_state()
            .with_yaw_rate(v / (k.lf + k.lr) * delta.tan())
            .with_slip_angle((k.lr / k.lf * delta.tan()).atan());
        let out = m
            .step(
                &start,
                VehicleAction::new(case.action[0], delta),
                Some(case.interval),
            )
            .unwrap();
        worst = worst.max(err(&out.state, &case.state));
        compared += 1;
    }
    eprintln!("grid: {compared} cases, max error {worst:e}");
    assert!(
        compared >= 20 && worst <= TOL,
        "{compared} cases, error {worst:e}"
    );
}
