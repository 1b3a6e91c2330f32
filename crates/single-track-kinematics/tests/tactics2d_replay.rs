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
//!
//! The scenarios are the files of `tests/data/tactics2d-0.1.9` and `tests/data/tactics2d-master`
//! (a test per file, found by glob), the one-sub-step grids apart.

mod common;

use std::path::{Path, PathBuf};

use common::model;
use kinetics2d_single_track_kinematics::{PhysicsModel, SingleTrackBackend, State, VehicleAction};
use kinetics2d_testkit::reference::{self, Grid};
use rstest::rstest;

const TOL: f64 = 1e-9;

/// Returns (steps compared along trajectories, steps compared one at a time, max error).
fn replay(path: &Path, backend: SingleTrackBackend) -> (usize, usize, f64) {
    let name = reference::name(path);
    assert!(!reference::flags(path).numerically_unstable, "{name}");
    let scenario = reference::scenario(path);
    let kwargs = &scenario.constructor_kwargs;
    let m = model(kwargs, backend);
    let mut worst: f64 = 0.0;

    // As trajectories: every run of consecutive steps in which tactics2d does not clip is
    // replayed from the reference state before the run, without resetting in between.
    let mut along = 0;
    let mut state: Option<State> = None;
    let mut last = scenario.initial_state.clone();
    for (k, step) in scenario.steps.iter().enumerate() {
        if kwargs.clipped(step.state.speed) {
            state = None;
        } else {
            let start = state.unwrap_or_else(|| last.to_state());
            let out = m.step(&start, step.action(), Some(step.interval)).unwrap();
            assert_eq!(out.action, step.applied());
            let e = reference::state_error(&out.state, &step.state);
            assert!(
                e <= TOL,
                "{name} ({backend}) step {k} (trajectory): error {e:e}"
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
        if !kwargs.clipped(step.state.speed) {
            let out = m
                .step(&last.to_state(), step.action(), Some(step.interval))
                .unwrap();
            let e = reference::state_error(&out.state, &step.state);
            assert!(e <= TOL, "{name} ({backend}) single step {k}: error {e:e}");
            worst = worst.max(e);
            single += 1;
        }
        last = step.state.clone();
    }
    eprintln!("{name} ({backend}): {along} steps along, {single} single, max error {worst:e}");
    assert!(
        along >= 10 && along == single,
        "{name}: {along} / {single} steps compared"
    );
    (along, single, worst)
}

#[rstest]
fn rk4_matches_tactics2d_0_1_9(
    #[files("tests/data/tactics2d-0.1.9/*.json")]
    #[exclude("manifest|single_substep_grid")]
    path: PathBuf,
) {
    replay(&path, SingleTrackBackend::Rk4);
}

#[rstest]
fn euler_matches_tactics2d_master(
    #[files("tests/data/tactics2d-master/*.json")]
    #[exclude("manifest|single_substep_grid")]
    path: PathBuf,
) {
    replay(&path, SingleTrackBackend::Euler);
}

/// 60 random states, one 5 ms step each (no ranges).
#[rstest]
#[case::rk4("tactics2d-0.1.9", SingleTrackBackend::Rk4)]
#[case::euler("tactics2d-master", SingleTrackBackend::Euler)]
fn single_substep_grid(#[case] implementation: &str, #[case] backend: SingleTrackBackend) {
    let grid: Grid = reference::read_json(
        kinetics2d_testkit::data!()
            .join(implementation)
            .join("single_substep_grid.json"),
    );
    let m = model(&grid.constructor_kwargs, backend);
    assert_eq!(grid.cases.len(), 60);
    let mut worst: f64 = 0.0;
    for case in &grid.cases {
        let (a, d) = (case.action[0], case.action[1]);
        let out = m
            .step(
                &case.initial_state.to_state(),
                VehicleAction::new(a, d),
                Some(case.interval),
            )
            .unwrap();
        worst = worst.max(reference::state_error(&out.state, &case.state));
    }
    eprintln!("{implementation} grid ({backend}): max error {worst:e}");
    assert!(worst <= TOL, "{worst:e}");
}
