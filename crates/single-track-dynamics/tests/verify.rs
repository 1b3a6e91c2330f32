//! Verification of the dynamic model: each clearly infeasible transition is rejected by its
//! own outer bound; a pass says which check decided (the outer bounds).

use kinetics2d_single_track_dynamics::Verifier as _;
use kinetics2d_single_track_dynamics::{
    Check, Decision, SingleTrackDynamics, SingleTrackDynamicsParams,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::verify::{
    assert_frames_must_increase, assert_report_over_gaps, rejected_by,
};

fn model() -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 45.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap()
}

fn legal() -> (SingleTrackDynamics, State, State) {
    let m = model();
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let next = m
        .step(&last, VehicleAction::new(1.0, 0.2), None)
        .unwrap()
        .state;
    (m, last, next)
}

#[test]
fn legal_transition_passes_the_outer_bounds() {
    let (m, last, next) = legal();
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.violations.is_empty(), "{t:?}");
    assert_eq!(t.decided_by, Decision::Reproduced);
    let action = t.inferred.unwrap().action;
    assert!(
        (action.accel - 1.0).abs() < 1e-4 && (action.steer - 0.2).abs() < 1e-4,
        "{action:?}"
    );
}

#[test]
fn rejects_speed_outside_speed_range() {
    let (m, last, mut next) = legal();
    next.speed = 46.0;
    assert!(rejected_by(&m, &next, &last).contains(&Check::Speed));
}

#[test]
fn rejects_acceleration_outside_accel_range() {
    let (m, last, mut next) = legal();
    next.speed = 9.0; // −1 m/s in 0.1 s is −10 m/s²; the range allows −8
    assert!(rejected_by(&m, &next, &last).contains(&Check::Accel));
    next.speed = 10.5; // +5 m/s² > 3
    assert!(rejected_by(&m, &next, &last).contains(&Check::Accel));
}

#[test]
fn rejects_displacement_beyond_maximum_travel() {
    let (m, last, mut next) = legal();
    next.position.y += 0.5;
    assert!(rejected_by(&m, &next, &last).contains(&Check::Displacement));
}

#[test]
fn rejects_frame_that_does_not_increase() {
    let (m, last, next) = legal();
    assert_frames_must_increase(&m, &last, &next);
}

#[test]
fn report_over_a_trajectory_with_gaps() {
    let steps = [100, 250, 40, 100, 33].map(|i| (VehicleAction::new(-2.0, 0.1), i));
    let start = State::new(0, 0.0, 0.0, 0.0, 12.0);
    assert_report_over_gaps(&model(), start, &steps, 3, |s| s.speed += 1.0, Check::Accel);
}
