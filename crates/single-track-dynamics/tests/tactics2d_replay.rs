//! Every tactics2d 0.1.9 scenario (the files of `tests/data/tactics2d-0.1.9`, found by glob):
//! one-step replays of the stable ones from the reference states, and the whole runs of those
//! the manifest flags `numerically_unstable`, where kinetics2d stays bounded.
//!
//! tactics2d 0.1.9 integrates the same ST equations with RK4 per sub-step and carries yaw rate
//! and slip angle in its states, so from any reference state after the first (the first has
//! none, and tactics2d initialises β with `lr/lf` where kinetics2d uses `lr/L`, a documented
//! deviation) one step of kinetics2d reproduces the next reference state. Compared: every step
//! of the scenarios not flagged `numerically_unstable` whose start and end speed are at least
//! 2 m/s (the well-conditioned regime, where kinetics2d neither blends nor splits) and in which
//! tactics2d did not clip the speed. Tolerance: x, y, heading, speed, yaw rate and slip angle to
//! `1e-12` relative (error divided by `max(1, |reference|)`).
//!
//! The flagged scenarios (tactics2d's yaw rates reach 1e176 and beyond: docs/semantics.md §4)
//! are run whole from their initial state: kinetics2d stays finite, its yaw rate within twice
//! the kinematic maximum at the scenario's top speed, while tactics2d's recorded yaw rates and
//! heading jumps explode.

mod common;

use std::path::{Path, PathBuf};

use common::{max_yaw_per_speed, model};
use kinetics2d_single_track_dynamics::{
    PhysicsModel, SingleTrackBackend, SingleTrackDynamics, VehicleAction,
};
use kinetics2d_testkit::measure::heading_err;
use kinetics2d_testkit::reference::{self, Grid};
use rstest::rstest;

const TOL: f64 = 1e-12;
const HIGH_SPEED: f64 = 2.0;

#[rstest]
fn matches_tactics2d_0_1_9_or_stays_bounded_where_it_blew_up(
    #[files("tests/data/tactics2d-0.1.9/*.json")]
    #[exclude("manifest|single_substep_grid")]
    path: PathBuf,
) {
    if reference::flags(&path).numerically_unstable {
        flagged_scenario_stays_bounded(&path);
    } else {
        one_step_matches_tactics2d(&path);
    }
}

/// Every step of a stable scenario at high speed, from the reference state before it.
fn one_step_matches_tactics2d(path: &Path) {
    let name = reference::name(path);
    let scenario = reference::scenario(path);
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
            .step(&last.to_state(), step.action(), Some(step.interval))
            .unwrap();
        assert_eq!(out.action, step.applied());
        let e = reference::state_error(&out.state, &step.state);
        assert!(e <= TOL, "{name} frame {}: error {e:e}", step.state.frame);
        worst = worst.max(e);
        compared += 1;
    }
    eprintln!("{name}: {compared} steps, max error {worst:e}");
    assert!(compared >= 10, "{name}: only {compared} steps compared");
}

/// A flagged scenario run whole from its initial state.
fn flagged_scenario_stays_bounded(path: &Path) {
    let name = reference::name(path);
    let flags = reference::flags(path);
    assert!(flags.numerically_unstable);
    let s = reference::scenario(path);
    let model = model(&s);
    let p = *model.params();
    let v_top = s
        .steps
        .iter()
        .map(|st| st.state.speed.abs())
        .fold(s.initial_state.speed.abs(), f64::max);
    let bound = 2.0 * v_top * max_yaw_per_speed(p.lf, p.lr, 0.5);
    let mut state = s.initial_state.to_state();
    let (mut max_yaw, mut max_jump) = (0.0f64, 0.0f64);
    for step in &s.steps {
        let next = model
            .step(&state, step.action(), Some(step.interval))
            .unwrap()
            .state;
        assert!(next.validate().is_ok());
        max_yaw = max_yaw.max(next.yaw_rate.unwrap().abs());
        max_jump = max_jump.max(heading_err(next.heading, state.heading));
        state = next;
    }
    eprintln!(
        "{name}: kinetics2d max |yaw rate| {max_yaw:.3} (bound {bound:.3}), max heading step {max_jump:.4}; tactics2d {:e}, {:.3}",
        flags.max_abs_yaw_rate, flags.max_heading_jump_per_step
    );
    assert!(max_yaw <= bound);
    assert!(max_jump <= 0.1 * bound + 1e-9);
    assert!(flags.max_abs_yaw_rate > 1e6 && flags.max_heading_jump_per_step > 1.0);
    assert!(flags.max_abs_yaw_rate > 1e5 * max_yaw);
}

/// The 60 one-sub-step cases (5 ms, no ranges) with speed ≥ 2 m/s, started from the yaw rate and
/// slip angle tactics2d 0.1.9 initialises (`φ̇ = v tan δ / L`, `β = atan(lr/lf tan δ)`), given
/// explicitly in the state.
#[test]
fn single_substep_grid_from_tactics2d_initial_values() {
    let grid: Grid = reference::read_json(kinetics2d_testkit::data!(
        "tactics2d-0.1.9/single_substep_grid.json"
    ));
    let k = &grid.constructor_kwargs;
    let attributes = grid.model_attributes.expect("class attributes");
    let m =
        SingleTrackDynamics::new(common::params(k, &attributes, SingleTrackBackend::Rk4)).unwrap();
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
        worst = worst.max(reference::state_error(&out.state, &case.state));
        compared += 1;
    }
    eprintln!("grid: {compared} cases, max error {worst:e}");
    assert!(
        compared >= 20 && worst <= TOL,
        "{compared} cases, error {worst:e}"
    );
}
