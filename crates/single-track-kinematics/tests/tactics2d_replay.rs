//! Replays of the tactics2d reference scenarios: `rk4` against tactics2d 0.1.9 (PyPI) and
//! `euler` against tactics2d master (d7095aa).
//!
//! Tolerance: x, y, heading and speed agree to `1e-9` relative (with an absolute floor: the
//! error is divided by `max(1, |reference|)`); in practice the figures are at rounding level.
//!
//! Steps in which tactics2d clips the speed are left out (kinetics2d stops exactly at a speed
//! limit inside the sub-step, tactics2d clips after the RK4/Euler step: a documented deviation,
//! tested against its own expectation in `tests/deviations.rs`). Every other step is compared
//! twice: along trajectories (each run of consecutive clip-free steps is replayed from the
//! reference state before it, the model's output feeding the next step), and one step at a time
//! from the reference state. No
//! kinematic scenario is flagged `numerically_unstable`, and every interval is covered
//! (100 ms, 33/5, 9/5, 50/3 and 4 ms with the default `delta_t`).

mod common;

use common::{RefState, clipped, heading_err, is_flagged_unstable, load_scenario, model, rel_err};
use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::SingleTrackKinematics;
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use rstest::rstest;

const TOL: f64 = 1e-9;

fn err(ours: &State, reference: &RefState) -> f64 {
    assert_eq!(ours.frame, reference.frame);
    rel_err(ours.x(), reference.x)
        .max(rel_err(ours.y(), reference.y))
        .max(heading_err(ours.heading, reference.heading))
        .max(rel_err(ours.speed, reference.speed))
}

/// Returns (steps compared along trajectories, steps compared one at a time, max error).
fn replay(implementation: &str, name: &str, backend: SingleTrackBackend) -> (usize, usize, f64) {
    assert!(!is_flagged_unstable(implementation, name));
    let scenario = load_scenario(implementation, name);
    let kwargs = &scenario.constructor_kwargs;
    let m: SingleTrackKinematics = model(kwargs, backend);
    let mut worst: f64 = 0.0;

    // As trajectories: every run of consecutive steps in which tactics2d does not clip is
    // replayed from the reference state before the run, without resetting in between.
    let mut along = 0;
    let mut state: Option<State> = None;
    let mut last = scenario.initial_state.clone();
    for (k, step) in scenario.steps.iter().enumerate() {
        if clipped(kwargs, step.state.speed) {
            state = None;
        } else {
            let start = state.unwrap_or_else(|| last.to_state());
            let out = m
                .step(
                    &start,
                    VehicleAction::new(step.action[0], step.action[1]),
                    Some(step.interval),
                )
                .unwrap();
            assert_eq!(
                out.action,
                VehicleAction::new(step.applied_accel, step.applied_delta)
            );
            let e = err(&out.state, &step.state);
            assert!(
                e <= TOL,
                "{implementation}/{name} step {k} (trajectory): error {e:e}"
            );
            worst = worst.max(e);
            state = Some(out.state);
            along += 1;
        }
        last = step.state.clone();
    }

    // One step at a time from the reference states, wherever tactics2d did not clip.
    let mut single = 0;
    let mut last = scenario.initial_state.clone();
    for (k, step) in scenario.steps.iter().enumerate() {
        if !clipped(kwargs, step.state.speed) {
            let out = m
                .step(
                    &last.to_state(),
                    VehicleAction::new(step.action[0], step.action[1]),
                    Some(step.interval),
                )
                .unwrap();
            let e = err(&out.state, &step.state);
            assert!(
                e <= TOL,
                "{implementation}/{name} single step {k}: error {e:e}"
            );
            worst = worst.max(e);
            single += 1;
        }
        last = step.state.clone();
    }
    eprintln!(
        "{implementation}/{name} ({backend}): {along} steps along, {single} single, max error {worst:e}"
    );
    (along, single, worst)
}

#[rstest]
#[case::accel_steer_sinusoid("accel_steer_sinusoid")]
#[case::brake_to_stop("brake_to_stop")]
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
#[case::limits_clip("limits_clip")]
#[case::low_speed_threshold("low_speed_threshold")]
#[case::no_ranges("no_ranges")]
#[case::reverse("reverse")]
#[case::test_suite_vehicle("test_suite_vehicle")]
fn rk4_matches_tactics2d_0_1_9(#[case] name: &str) {
    let (along, single, _) = replay("tactics2d-0.1.9", name, SingleTrackBackend::Rk4);
    assert!(
        along >= 10 && along == single,
        "{name}: {along} / {single} steps compared"
    );
}

#[rstest]
#[case::accel_steer_sinusoid("accel_steer_sinusoid")]
#[case::brake_to_stop("brake_to_stop")]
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
#[case::limits_clip("limits_clip")]
#[case::low_speed_threshold("low_speed_threshold")]
#[case::no_ranges("no_ranges")]
#[case::reverse("reverse")]
#[case::test_suite_vehicle("test_suite_vehicle")]
fn euler_matches_tactics2d_master(#[case] name: &str) {
    let (along, single, _) = replay("tactics2d-master", name, SingleTrackBackend::Euler);
    assert!(
        along >= 10 && along == single,
        "{name}: {along} / {single} steps compared"
    );
}

/// 60 random states, one 5 ms step each (no ranges).
#[rstest]
#[case::rk4("tactics2d-0.1.9", SingleTrackBackend::Rk4)]
#[case::euler("tactics2d-master", SingleTrackBackend::Euler)]
fn single_substep_grid(#[case] implementation: &str, #[case] backend: SingleTrackBackend) {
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
        cases: Vec<Case>,
    }
    let path = common::data_dir()
        .join(implementation)
        .join("single_substep_grid.json");
    let grid: Grid = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let m = model(&grid.constructor_kwargs, backend);
    assert_eq!(grid.cases.len(), 60);
    let mut worst: f64 = 0.0;
    for case in &grid.cases {
        let out = m
            .step(
                &case.initial_state.to_state(),
                VehicleAction::new(case.action[0], case.action[1]),
                Some(case.interval),
            )
            .unwrap();
        worst = worst.max(err(&out.state, &case.state));
    }
    eprintln!("{implementation} grid ({backend}): max error {worst:e}");
    assert!(worst <= TOL, "{worst:e}");
}
