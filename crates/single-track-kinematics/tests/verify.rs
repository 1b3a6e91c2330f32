//! Verification of the kinematic model: each clearly infeasible transition is rejected by its
//! own check, the action is inferred with its residual, and trajectories get per-transition
//! reports.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{
    Check, Decision, SingleTrackKinematics, SingleTrackKinematicsParams, Tolerance,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_testkit::verify::{
    assert_frames_must_increase, assert_report_over_gaps, assert_spoiled_rejected, legal_at_10_m_s,
    rejected_by,
};
use kinetics2d_verify::{Verifier, report};
use rstest::rstest;

fn model(backend: SingleTrackBackend) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 30.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        backend,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap()
}

/// A legal transition at 10 m/s with a = 1, δ = 0.2 over 100 ms, and the model.
fn legal() -> (SingleTrackKinematics, State, State) {
    legal_at_10_m_s(model(SingleTrackBackend::Rk4), VehicleAction::new(1.0, 0.2))
}

#[test]
fn legal_transition_is_accepted_by_inference() {
    let (m, last, next) = legal();
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.violations.is_empty(), "{t:?}");
    assert_eq!(t.decided_by, Decision::Reproduced);
    assert!(m.verify_state(&next, &last, Some(100)).unwrap());
}

#[test]
fn rejects_speed_outside_speed_range() {
    let (m, last, next) = legal();
    assert_spoiled_rejected(&m, &last, &next, |s| s.speed = 30.5, Check::Speed);
}

#[test]
fn rejects_acceleration_outside_accel_range() {
    let (m, last, mut next) = legal();
    // +2 m/s in 0.1 s is 20 m/s²; the range allows 3. Braking: −1 m/s is −10 < −8.
    next.speed = 12.0;
    let v = m.check_transition(&next, &last, None).unwrap().violations;
    assert_eq!(v[0].check, Check::Accel);
    assert!(
        (v[0].value - 20.0).abs() < 1e-9 && v[0].limit < 3.1,
        "{v:?}"
    );
    next.speed = 9.0;
    assert!(rejected_by(&m, &next, &last).contains(&Check::Accel));
}

#[test]
fn rejects_heading_change_beyond_maximum_steer() {
    let (m, last, mut next) = legal();
    // At most 10.05 m · cos β tan 0.5 / 2.8 = 0.189 rad in 100 ms at full steer.
    next.heading = 0.25;
    let v = m.check_transition(&next, &last, None).unwrap().violations;
    let h = v.iter().find(|v| v.check == Check::Heading).unwrap();
    assert!(h.limit > 0.18 && h.limit < 0.2, "{h:?}");
    // The same, turning right across 0 (heading wraps to 2π − 0.25).
    next.heading = std::f64::consts::TAU - 0.25;
    assert!(rejected_by(&m, &next, &last).contains(&Check::Heading));
}

#[test]
fn rejects_displacement_beyond_maximum_travel() {
    let (m, last, mut next) = legal();
    // The end speed 10.1 m/s: the farthest profile rises at the largest 3 m/s² for 1/30 s and
    // holds 10.1 m/s (the speed may be held from any moment on): 1.008333 m in 100 ms.
    next.position.x = 1.1;
    next.position.y = 0.0;
    let v = m.check_transition(&next, &last, None).unwrap().violations;
    let d = v.iter().find(|v| v.check == Check::Displacement).unwrap();
    let far = 10.0 / 30.0 + 1.5 / 900.0 + 10.1 * (0.1 - 1.0 / 30.0);
    assert!((d.limit - far).abs() < 1e-5, "{d:?}");
    // An end speed on the top of the range leaves a ≥ 2 m/s² open: the bound is the fastest
    // admissible profile, 29.8 → 30 m/s at 3 m/s² and then 30 m/s: 2.99333 m.
    let last = State::new(0, 0.0, 0.0, 0.0, 29.8);
    let mut fast = State::new(100, 2.99, 0.0, 0.0, 30.0);
    assert!(m.check_transition(&fast, &last, None).unwrap().valid);
    fast.position.x = 2.993;
    assert!(m.check_transition(&fast, &last, None).unwrap().valid);
    fast.position.x = 2.994;
    assert!(rejected_by(&m, &fast, &last).contains(&Check::Displacement));
}

#[test]
fn rejects_frame_that_does_not_increase() {
    let (m, last, mut next) = legal();
    assert_frames_must_increase(&m, &last, &next);
    next.frame = last.frame - 100;
    assert!(m.verify_state(&next, &last, None).is_err());
    assert!(Trajectory::from_states(vec![last, next]).is_err());
}

#[test]
fn rejects_what_no_action_reproduces() {
    let m = model(SingleTrackBackend::Rk4);
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let mut next = m
        .step(&last, VehicleAction::new(0.0, 0.0), None)
        .unwrap()
        .state;
    // 5 cm sideways and 5 cm short: within the travel and the heading bounds, but the heading
    // does not change, so the car went straight (β = 0) along its heading, at least 1 m at
    // 10 m/s: the direction of travel is 0.05 rad off, and the chord 4.9 cm short.
    next.position.x -= 0.05;
    next.position.y += 0.05;
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(!t.valid, "{t:?}");
    assert_eq!(t.decided_by, Decision::Rejected);
    assert_eq!(t.violations.len(), 2);
    let d = t.violations[0];
    assert_eq!(d.check, Check::Displacement);
    assert!(d.value < d.limit && (d.limit - 1.0).abs() < 1e-5, "{d:?}");
    let v = t.violations[1];
    assert_eq!(v.check, Check::Direction);
    assert!(
        (v.value - (0.05f64 / 0.95).atan()).abs() < 1e-5 && v.limit < 1e-5,
        "{v:?}"
    );
    // The same check is among the bounds: bounds_only gives the same verdict.
    let mut out = Vec::new();
    m.check_bounds(&next, &last, 100, &mut out).unwrap();
    assert_eq!(out, t.violations);
    // With 5 cm of position noise the offset is explained (the positions may be 10 cm off).
    let noise = kinetics2d_verify::Noise::new(0.05, 0.0, 0.0);
    let t = m.check_transition_with(&next, &last, None, &noise).unwrap();
    assert!(t.valid && t.decided_by == Decision::Reproduced, "{t:?}");
}

#[rstest]
#[case::rk4_straight(SingleTrackBackend::Rk4, 10.0, 1.0, 0.0, 100)]
#[case::rk4_left(SingleTrackBackend::Rk4, 10.0, -2.0, 0.3, 100)]
#[case::rk4_right_odd_interval(SingleTrackBackend::Rk4, 6.0, 0.5, -0.45, 33)]
#[case::rk4_reversing(SingleTrackBackend::Rk4, -3.0, -1.0, 0.4, 100)]
#[case::euler_left(SingleTrackBackend::Euler, 8.0, 2.5, 0.35, 100)]
#[case::euler_long(SingleTrackBackend::Euler, 20.0, -7.0, -0.1, 400)]
fn infers_the_applied_action(
    #[case] backend: SingleTrackBackend,
    #[case] v0: f64,
    #[case] accel: f64,
    #[case] steer: f64,
    #[case] interval: u32,
) {
    let m = model(backend);
    let last = State::new(1000, 5.0, -3.0, 2.0, v0);
    let next = m
        .step(&last, VehicleAction::new(accel, steer), Some(interval))
        .unwrap()
        .state;
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.decided_by == Decision::Reproduced, "{t:?}");
    let inferred = t.inferred.unwrap();
    assert!(inferred.residual <= 1.0);
    assert!((inferred.action.accel - accel).abs() < 1e-6, "{inferred:?}");
    assert!((inferred.action.steer - steer).abs() < 1e-6, "{inferred:?}");
}

#[test]
fn inference_at_a_speed_limit_is_an_outer_bound_when_it_cannot_reproduce() {
    // Braking to a stop inside the interval: a is not (v1 − v0)/T. The inference still finds
    // an action that reproduces it (the edge of the consistent range).
    let m = model(SingleTrackBackend::Rk4);
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        speed_range: RangeSpec::Pair(0.0, 30.0),
        ..*m.params()
    })
    .unwrap();
    let last = State::new(0, 0.0, 0.0, 0.0, 0.4);
    let next = m
        .step(&last, VehicleAction::new(-8.0, 0.3), None)
        .unwrap()
        .state;
    assert_eq!(next.speed, 0.0);
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid, "{t:?}");
    let inferred = t.inferred.unwrap();
    assert!(inferred.residual <= 1.0, "{inferred:?}");
    assert!((inferred.action.accel + 8.0).abs() < 1e-6, "{inferred:?}");
    // Recorded with a small error (1 cm): no reproduction, but a limit was touched, so the
    // (passed) bounds decide.
    let mut noisy = next;
    noisy.position.x += 0.01;
    let t = m.check_transition(&noisy, &last, None).unwrap();
    assert!(t.valid && t.decided_by == Decision::OuterBounds, "{t:?}");
}

#[test]
fn tolerance_is_a_parameter() {
    let (m, last, mut next) = legal();
    next.position.y += 1e-4;
    assert!(!m.verify_state(&next, &last, None).unwrap());
    // Measured data at the millimetre level: scale every tolerance by 1e3.
    let loose = m.with_tolerance(Tolerance::default().scaled(1e3));
    assert_eq!(loose.tolerance().position, 1e-3);
    let t = loose.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.decided_by == Decision::Reproduced, "{t:?}");
}

/// `verify_states` compares each state with its predecessor over its own frame difference:
/// no fps needed, gaps are fine; the report lists every transition.
#[test]
fn report_over_a_trajectory_with_gaps() {
    let m = model(SingleTrackBackend::Rk4);
    let steps: Vec<_> = [100u32, 100, 250, 40, 100, 200, 33, 100]
        .into_iter()
        .enumerate()
        .map(|(k, interval)| {
            let accel = if k < 4 { 3.0 } else { -2.0 };
            (VehicleAction::new(accel, 0.5 - 0.12 * k as f64), interval)
        })
        .collect();
    let start = State::new(0, 0.0, 0.0, 3.0, 2.0);
    // One impossible jump anywhere: the report names the frame and the check, and the next
    // transition (from the jumped state) is rejected too.
    let spoil = |s: &mut State| s.position.x += 3.0;
    let mut states = assert_report_over_gaps(&m, start, &steps, 5, spoil, Check::Displacement);
    assert!(
        !Trajectory::from_states(states.clone())
            .unwrap()
            .is_stable_frequency()
    );
    states[5].position.x += 3.0;
    let r = report(&m, &Trajectory::from_states(states).unwrap()).unwrap();
    assert_eq!(r.transitions.iter().filter(|t| !t.valid).count(), 2);
}

/// A steering range that lies wholly beyond ±π/2 (found by fuzzing the command line, where it
/// made the action search clamp onto an empty interval and panic): verification still answers,
/// and accepts the model's own step under such a range.
#[rstest]
#[case(-3.49, -3.42)]
#[case(1.6, 2.0)]
#[case(-1e6, -2.0)]
fn steer_range_beyond_a_right_angle_is_searched_as_given(#[case] lo: f64, #[case] hi: f64) {
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(lo, hi),
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap();
    let last = State::new(0, 1.0, 2.0, 0.3, 8.0);
    let next = m
        .step(&last, VehicleAction::new(0.5, 0.5 * (lo + hi)), None)
        .unwrap()
        .state;
    assert!(m.verify_state(&next, &last, None).unwrap());
    // A transition far out of reach: answered (infeasible), not a panic.
    let mut far = next;
    far.position.x += 50.0;
    assert!(!m.verify_state(&far, &last, None).unwrap());
}
