//! Regression tests for tactics2d master's false rejections (research report §4): its
//! `verify_state` rejects the model's own legal output for rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range.
//! kinetics2d accepts them, and every step that master rejected in the reference scenarios
//! copied to `tests/data/tactics2d-master-verify` (tactics2d master's own Euler states).

use std::f64::consts::PI;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::Verifier as _;
use kinetics2d_single_track_kinematics::{
    Decision, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use rstest::rstest;
use serde::Deserialize;

/// The reference scenarios' model: lf = lr = 1.4, steer ±0.5, speed [0, 30], accel [−8, 3].
fn model(backend: SingleTrackBackend) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(0.0, 30.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        delta_t: Some(5),
        backend,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap()
}

fn accepted(m: &SingleTrackKinematics, state: &State, last: &State) {
    let t = m.check_transition(state, last, None).unwrap();
    assert!(t.valid, "{t:?}");
    assert!(m.verify_state(state, last, None).unwrap());
}

#[rstest]
fn rest_to_rest(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let m = model(backend);
    let rest = State::new(0, 12.0, -3.0, 1.0, 0.0);
    let next = m
        .step(&rest, VehicleAction::new(0.0, 0.3), None)
        .unwrap()
        .state;
    assert_eq!((next.position, next.speed), (rest.position, 0.0));
    accepted(&m, &next, &rest);
    // Braking at rest stays at rest (speed range [0, 30]).
    let braking = m
        .step(&rest, VehicleAction::new(-8.0, -0.5), None)
        .unwrap()
        .state;
    accepted(&m, &braking, &rest);
    // A hand-built copy of the state 100 ms later (master: its Y interval is reversed).
    let mut same = rest;
    same.frame = 100;
    accepted(&m, &same, &rest);
}

#[rstest]
fn straight_at_constant_speed(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let m = model(backend);
    // master: x = 1.0 > X1 = 0.9995 because it multiplies by cos β_max < 1.
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let next = State::new(100, 1.0, 0.0, 0.0, 10.0);
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.decided_by == Decision::Reproduced, "{t:?}");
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
    // master: the X interval is reversed for headings near π.
    let m = model(backend);
    let last = State::new(0, 50.0, 20.0, heading, 8.0);
    let next = m
        .step(&last, VehicleAction::new(0.5, steer), None)
        .unwrap()
        .state;
    accepted(&m, &next, &last);
}

#[rstest]
fn turn_above_half_steer(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
    #[values(0.6, 0.75, 0.9, 1.0, 1.4)] fraction: f64,
    #[values(2.0, 8.0, 25.0)] speed: f64,
) {
    // master's yaw bound v/L · sin(atan(lr/L · δ)) is below the model's v cos β tan δ / L
    // from about 55 % of the steering range on; 1.4 is clipped to the maximum.
    let m = model(backend);
    for steer in [0.5 * fraction, -0.5 * fraction] {
        let last = State::new(0, 0.0, 0.0, 1.0, speed);
        let next = m
            .step(&last, VehicleAction::new(0.0, steer), None)
            .unwrap()
            .state;
        accepted(&m, &next, &last);
    }
}

#[derive(Deserialize)]
struct RefState {
    frame: i64,
    x: f64,
    y: f64,
    heading: f64,
    speed: f64,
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
struct Kwargs {
    lf: f64,
    lr: f64,
    steer_range: [f64; 2],
    speed_range: [f64; 2],
    accel_range: [f64; 2],
    delta_t: i64,
}

#[derive(Deserialize)]
struct Scenario {
    constructor_kwargs: Kwargs,
    initial_state: RefState,
    steps: Vec<Step>,
}

impl RefState {
    fn to_state(&self) -> State {
        State::new(self.frame, self.x, self.y, self.heading, self.speed)
    }
}

/// Every step tactics2d master rejected in its own reference runs is accepted (with master's
/// Euler backend, which reproduces those states to rounding away from the speed limits).
#[rstest]
#[case::const_steer_turn("const_steer_turn", 93)]
#[case::limits_clip("limits_clip", 40)]
#[case::brake_to_stop("brake_to_stop", 13)]
#[case::test_suite_vehicle("test_suite_vehicle", 254)]
#[case::const_accel_straight("const_accel_straight", 11)]
fn master_rejected_steps_are_accepted(#[case] name: &str, #[case] rejected_by_master: usize) {
    let path = format!(
        "{}/tests/data/tactics2d-master-verify/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let scenario: Scenario = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let k = &scenario.constructor_kwargs;
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        lf: k.lf,
        lr: k.lr,
        steer_range: k.steer_range.into(),
        speed_range: k.speed_range.into(),
        accel_range: k.accel_range.into(),
        delta_t: Some(k.delta_t),
        backend: SingleTrackBackend::Euler,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap();
    let mut last = scenario.initial_state.to_state();
    let mut count = 0;
    for step in &scenario.steps {
        let state = step.state.to_state();
        if step.verify_state.result == Some(false) {
            count += 1;
            let t = m.check_transition(&state, &last, None).unwrap();
            assert!(t.valid, "{name} frame {}: {t:?}", state.frame);
        }
        last = state;
    }
    assert_eq!(count, rejected_by_master);
}
