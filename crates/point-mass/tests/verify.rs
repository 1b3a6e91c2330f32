//! The point mass's `verify_state` / `verify_states`: sound in both directions.

use kinetics2d_point_mass::Verifier as _;
use kinetics2d_point_mass::{Check, PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, PhysicsModel, State, Trajectory};
use kinetics2d_testkit::verify::rejected_by;
use proptest::prelude::*;

fn model(backend: PointMassBackend) -> PointMass {
    PointMass::new(PointMassParams {
        speed_range: (0.0, 5.0).into(),
        accel_range: (0.0, 2.0).into(),
        backend,
        ..PointMassParams::default()
    })
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// No false rejection: every transition the model itself produces from one of its states
    /// (speed inside the range) is accepted, for both backends, any interval and sub-step, with
    /// the limits touched.
    #[test]
    fn accepts_its_own_transitions(
        x in -1e4f64..1e4, y in -1e4f64..1e4, heading in 0.0f64..std::f64::consts::TAU,
        speed in prop_oneof![0.0f64..5.0, Just(5.0), Just(0.0)],
        dir in 0.0f64..std::f64::consts::TAU,
        ax in -4.0f64..4.0, ay in -4.0f64..4.0,
        interval in 1u32..400, delta_t in 1i64..60, euler in any::<bool>(),
    ) {
        let m = PointMass::new(PointMassParams {
            speed_range: (0.0, 5.0).into(),
            accel_range: (0.0, 2.0).into(),
            delta_t: Some(delta_t),
            backend: if euler { PointMassBackend::Euler } else { PointMassBackend::Newton },
            ..PointMassParams::default()
        }).unwrap();
        let s = State::new(0, x, y, heading, 0.0)
            .with_velocity(DVec2::new(speed * dir.cos(), speed * dir.sin()));
        let next = m.step(&s, DVec2::new(ax, ay), Some(interval)).unwrap().state;
        let t = m.check_transition(&next, &s, None).unwrap();
        prop_assert!(t.valid, "{t:?}");
    }
}

/// A start outside the speed range is not a state of the model: the transition from it is
/// rejected by the speed check (the model's step would clamp it first, which a recorded
/// trajectory cannot do), unless the speed noise reaches the range.
#[test]
fn rejects_a_start_outside_the_range() {
    let m = model(PointMassBackend::Newton);
    let last = State::new(0, 0.0, 0.0, 0.0, 6.0);
    let next = m.step(&last, DVec2::ZERO, None).unwrap().state;
    let t = m.check_transition(&next, &last, None).unwrap();
    assert_eq!(
        t.rejected_by().map(|v| (v.check, v.value)),
        Some((Check::Speed, 6.0))
    );
    let noise = kinetics2d_point_mass::Noise::new(0.0, 0.0, 1.0);
    assert!(
        m.check_transition_with(&next, &last, None, &noise)
            .unwrap()
            .valid
    );
}

#[test]
fn rejects_speed_outside_range() {
    let m = model(PointMassBackend::Newton);
    let last = State::new(0, 0.0, 0.0, 0.0, 4.9);
    let fast = State::new(100, 0.5, 0.0, 0.0, 5.1);
    // Rejected by the full check and by `verify_state`, the speed check among the rejecting.
    let checks = rejected_by(&m, &fast, &last);
    assert!(checks.contains(&Check::Speed), "{checks:?}");
}

#[test]
fn rejects_acceleration_beyond_the_maximum() {
    let m = model(PointMassBackend::Euler);
    let last = State::new(0, 0.0, 0.0, 0.0, 1.0);
    // Implied acceleration 2 · (0.13 − 0.1) / 0.01 = 6 m/s² > 2.
    let jump = State::new(100, 0.13, 0.0, 0.0, 1.3);
    let v = m.check_transition(&jump, &last, None).unwrap().violations;
    assert!(
        v.iter().any(|v| v.check == Check::Accel && v.value > 5.9),
        "{v:?}"
    );
    // A velocity that changes direction abruptly.
    let turn = State::new(100, 0.1, 0.0, 0.0, 0.0).with_velocity(DVec2::new(0.0, 1.0));
    let v = m.check_transition(&turn, &last, None).unwrap().violations;
    assert!(v.iter().any(|v| v.check == Check::VelocityChange), "{v:?}");
}

#[test]
fn frames_must_increase() {
    let m = model(PointMassBackend::Newton);
    let a = State::new(100, 0.0, 0.0, 0.0, 1.0);
    let b = State::new(100, 0.0, 0.0, 0.0, 1.0);
    assert!(m.verify_state(&b, &a, None).is_err());
    assert!(Trajectory::from_states(vec![a, b]).is_err());
}

/// tactics2d compares every state with the first one and needs an fps; kinetics2d compares
/// each state with its predecessor over its own frame difference, gaps included.
#[test]
fn verify_states_walks_consecutive_pairs_with_gaps() {
    let m = model(PointMassBackend::Newton);
    // Circle at 1 m/s with a 2 m/s² centripetal acceleration (radius 0.5 m), uneven frames.
    let mut s = State::new(0, 0.0, 0.0, 0.0, 1.0);
    let mut states = vec![s];
    for interval in [100u32, 100, 250, 40, 100, 200, 100] {
        let a = DVec2::new(-s.velocity.y, s.velocity.x) * (2.0 / s.speed);
        s = m.step(&s, a, Some(interval)).unwrap().state;
        states.push(s);
    }
    let trajectory = Trajectory::from_states(states.clone()).unwrap();
    assert!(!trajectory.is_stable_frequency());
    assert!(m.verify_states(&trajectory).unwrap());
    // tactics2d's loop on a stable-frequency trajectory compares the last state with the first
    // over one frame step (1000 / fps): that is infeasible although every pair is fine.
    let mut s = State::new(0, 0.0, 0.0, 0.0, 1.0);
    let mut stable = vec![s];
    for _ in 0..8 {
        let a = DVec2::new(-s.velocity.y, s.velocity.x) * (2.0 / s.speed);
        s = m.step(&s, a, None).unwrap().state;
        stable.push(s);
    }
    let stable = Trajectory::from_states(stable).unwrap();
    assert_eq!(stable.frame_step(), Some(100));
    assert!(m.verify_states(&stable).unwrap());
    let tactics2d_loop = m
        .check_transition(stable.last().unwrap(), &stable.states()[0], Some(100))
        .unwrap();
    assert!(!tactics2d_loop.valid);
    // One impossible jump anywhere makes the trajectory invalid.
    let mut bad = states;
    bad[3].position.x += 1.0;
    assert!(
        !m.verify_states(&Trajectory::from_states(bad).unwrap())
            .unwrap()
    );
}
