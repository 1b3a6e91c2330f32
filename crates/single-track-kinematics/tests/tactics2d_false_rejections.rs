//! Regression tests for tactics2d master's false rejections (research report §4): its
//! `verify_state` rejects the model's own legal output for rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range.
//! kinetics2d accepts them, and every step that master rejected in the reference scenarios
//! copied to `tests/data/tactics2d-master-verify` (tactics2d master's own Euler states, every
//! file found by glob).

mod common;

use std::f64::consts::PI;
use std::path::PathBuf;

use common::reference_model;
use kinetics2d_single_track_kinematics::{Decision, SingleTrackBackend, State};
use kinetics2d_testkit::false_rejections;
use kinetics2d_testkit::reference::{self, RefState};
use rstest::rstest;
use serde::Deserialize;

#[rstest]
fn rest_to_rest(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let (rest, next) = false_rejections::rest_to_rest(&reference_model(backend));
    for s in next {
        assert_eq!(s.position, rest.position);
    }
}

#[rstest]
fn straight_at_constant_speed(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let (_, t) = false_rejections::straight_at_constant_speed(&reference_model(backend), 5);
    // The hand-built straight transition is reproduced by an inferred action of no input.
    assert_eq!(t.decided_by, Decision::Inference, "{t:?}");
    let action = t.inferred.unwrap().action;
    assert!(
        action.accel.abs() < 1e-9 && action.steer.abs() < 1e-9,
        "{action:?}"
    );
}

#[rstest]
fn heading_near_pi(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
    #[values(PI - 0.01, PI, PI + 0.01)] heading: f64,
    #[values(-0.2, 0.0, 0.2)] steer: f64,
) {
    false_rejections::heading_near_pi(&reference_model(backend), heading, steer);
}

#[rstest]
fn turn_above_half_steer(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
    #[values(0.6, 0.75, 0.9, 1.0, 1.4)] fraction: f64,
    #[values(2.0, 8.0, 25.0)] speed: f64,
) {
    false_rejections::turn_above_half_steer(&reference_model(backend), fraction, speed, 10);
}

#[derive(Deserialize)]
struct Verdict {
    result: Option<bool>,
}

#[derive(Deserialize)]
struct Step {
    verify_state: Verdict,
    state: RefState,
}

#[derive(Deserialize)]
struct Scenario {
    constructor_kwargs: reference::Kwargs,
    initial_state: RefState,
    steps: Vec<Step>,
}

/// How many steps of each file tactics2d master rejected (its README lists the files).
const REJECTED_BY_MASTER: [(&str, usize); 5] = [
    ("const_steer_turn", 93),
    ("limits_clip", 40),
    ("brake_to_stop", 13),
    ("test_suite_vehicle", 254),
    ("const_accel_straight", 11),
];

/// Every step tactics2d master rejected in its own reference runs is accepted (with master's
/// Euler backend, which reproduces those states to rounding away from the speed limits).
#[rstest]
fn master_rejected_steps_are_accepted(
    #[files("tests/data/tactics2d-master-verify/*.json")] path: PathBuf,
) {
    let name = reference::name(&path);
    let rejected_by_master = REJECTED_BY_MASTER
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| panic!("{name}: add master's count of rejections"))
        .1;
    let scenario: Scenario = reference::read_json(&path);
    let m = common::model(&scenario.constructor_kwargs, SingleTrackBackend::Euler);
    let mut last = scenario.initial_state.to_state();
    let mut count = 0;
    for step in &scenario.steps {
        let state: State = step.state.to_state();
        if step.verify_state.result == Some(false) {
            count += 1;
            let t = m.check_transition(&state, &last, None).unwrap();
            assert!(t.valid, "{name} frame {}: {t:?}", state.frame);
        }
        last = state;
    }
    assert_eq!(count, rejected_by_master);
}
