//! Verification of the drift model: each clearly infeasible transition is rejected by its own
//! outer bound (from the tire's friction limit); a pass is an outer bound.

use kinetics2d_single_track_drift::Verifier as _;
use kinetics2d_single_track_drift::{Check, Decision, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_verify::report;

fn model() -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        speed_range: RangeSpec::Pair(0.0, 40.0),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap()
}

fn legal() -> (SingleTrackDrift, State, State) {
    let m = model();
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let next = m
        .step(&last, VehicleAction::new(1.0, 0.05), None)
        .unwrap()
        .state;
    (m, last, next)
}

fn checks(m: &SingleTrackDrift, state: &State, last: &State) -> Vec<Check> {
    let t = m.check_transition(state, last, None).unwrap();
    assert!(!t.valid && t.decided_by == Decision::Rejected, "{t:?}");
    assert!(!m.verify_state(state, last, None).unwrap());
    t.violations.iter().map(|v| v.check).collect()
}

#[test]
fn legal_transition_is_reproduced() {
    let (m, last, next) = legal();
    let t = m.check_transition(&next, &last, None).unwrap();
    assert!(t.valid && t.violations.is_empty(), "{t:?}");
    assert_eq!(t.decided_by, Decision::Reproduced, "{t:?}");
    let action = t.inferred.unwrap().action;
    assert!(
        (action.accel - 1.0).abs() < 1e-3 && (action.steer - 0.05).abs() < 1e-3,
        "{action:?}"
    );
}

#[test]
fn rejects_speed_outside_speed_range() {
    let (m, last, mut next) = legal();
    next.speed = 40.5;
    assert!(checks(&m, &next, &last).contains(&Check::Speed));
}

#[test]
fn rejects_acceleration_beyond_command_and_friction() {
    let (m, last, mut next) = legal();
    // |v̇| ≤ 11.5 + μ̂ g: a 4 m/s change in 100 ms (40 m/s²) is beyond it.
    let limit = 11.5 + m.friction_bound() * 9.81;
    assert!(limit < 40.0, "{limit}");
    next.speed = 14.0;
    assert!(checks(&m, &next, &last).contains(&Check::Accel));
    next.speed = 6.0;
    assert!(checks(&m, &next, &last).contains(&Check::Accel));
}

#[test]
fn rejects_heading_change_beyond_the_yaw_limit() {
    let (m, last, mut next) = legal();
    next.heading = 3.0;
    assert!(checks(&m, &next, &last).contains(&Check::Heading));
}

#[test]
fn rejects_displacement_beyond_maximum_travel() {
    let (m, last, mut next) = legal();
    next.position.x += 5.0;
    assert!(checks(&m, &next, &last).contains(&Check::Displacement));
}

#[test]
fn rejects_frame_that_does_not_increase() {
    let (m, last, mut next) = legal();
    next.frame = last.frame;
    assert!(m.check_transition(&next, &last, None).is_err());
    assert!(m.verify_state(&next, &last, None).is_err());
    assert!(Trajectory::from_states(vec![last, next]).is_err());
}

#[test]
fn report_over_a_trajectory_with_gaps() {
    let m = model();
    let mut s = State::new(0, 0.0, 0.0, 0.0, 12.0);
    let mut states = vec![s];
    for interval in [100u32, 250, 40, 100, 33] {
        s = m
            .step(&s, VehicleAction::new(-2.0, 0.1), Some(interval))
            .unwrap()
            .state;
        states.push(s);
    }
    let t = Trajectory::from_states(states.clone()).unwrap();
    assert!(m.verify_states(&t).unwrap());
    let r = report(&m, &t).unwrap();
    assert!(r.valid && r.transitions.len() == 5);
    states[4].position.y += 10.0;
    let r = report(&m, &Trajectory::from_states(states).unwrap()).unwrap();
    let bad = r.first_invalid().unwrap();
    assert_eq!(bad.frame, 490);
    assert!(
        bad.violations
            .iter()
            .any(|v| v.check == Check::Displacement)
    );
}

/// A steering range reaching beyond ±π/2 (found by the CLI fuzz test): `tan` of its largest
/// end is no bound on `|tan δ|` inside it (`tan 9.4 ≈ 0.025`), so the heading bound made the
/// model's own transitions infeasible. Such ranges now get no heading bound; the steps the
/// model takes under them verify (the first from a state without a yaw rate, the kinematic
/// default, the others with the yaw rate the model wrote).
#[test]
fn steering_range_beyond_a_right_angle_has_no_heading_bound() {
    let m = SingleTrackDrift::new(SingleTrackDriftParams {
        steer_range: RangeSpec::Scalar(9.4),
        interval: 7,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap();
    for steer in [1.2, 1.5, 1.57, 3.0, -9.0] {
        let mut last = State::new(0, -19.3, 54.2, 11.1, 3.9);
        let mut trajectory = vec![last];
        for _ in 0..6 {
            last = m
                .step(&last, VehicleAction::new(-5.0, steer), None)
                .unwrap()
                .state;
            trajectory.push(last);
        }
        for pair in trajectory.windows(2) {
            let t = m.check_transition(&pair[1], &pair[0], None).unwrap();
            assert!(t.valid, "steer {steer}: {t:?}");
        }
    }
}
