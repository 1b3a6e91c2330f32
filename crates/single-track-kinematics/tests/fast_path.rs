//! The model's step (`src/fast/`: rotor sub-steps, plain-step proofs, chunked sub-steps)
//! against `step_reference` (`src/reference.rs`: the integrator over `rhs` with a full
//! `sin_cos` per stage), over random states, actions, speed ranges and schedules, both
//! backends, and over 20 s steps of 1 ms sub-steps (20 000 sub-steps, the rotor re-evaluated
//! every 16).
//!
//! The grip limit (`mu`) is drawn too: a sub-step where it may cap the yaw rate takes the
//! reference sub-step, so the capped steps are the reference's.
//!
//! Requirement ("equal"): the speed, the heading, the velocity, the yaw rate and the action bit
//! for bit (the same operations: only the positions go through the rotor); the position
//! within 2⁻⁴⁰ ≈ 9.1e-13 of `max(|x|, |y|, 1)` (the rotor differs from `sin_cos` of the
//! rounded stage angle by about an ulp per sub-step; measured at most about 4e-14 after
//! 20 000 sub-steps, see `--nocapture`).

use kinetics2d_single_track_kinematics::{
    PhysicsModel, RangeSpec, SingleTrackBackend, SingleTrackKinematics,
    SingleTrackKinematicsParams, State, VehicleAction,
};
use kinetics2d_testkit::measure::{against_reference, position_err};
use kinetics2d_testkit::properties::{backend, range, worst_of};
use proptest::prelude::*;
use rstest::rstest;

const BOUND: f64 = 1.0 / (1u64 << 40) as f64;

/// The step and the reference step from `state` ([`against_reference`]: equal actions): the
/// position difference relative to `max(|x|, |y|, 1)`, after checking that everything else is
/// equal bit for bit.
fn difference(model: &SingleTrackKinematics, state: &State, action: VehicleAction, ms: u32) -> f64 {
    let reference = SingleTrackKinematics::step_reference;
    let (p, q) = against_reference(model, reference, state, action, ms);
    let only_position = State {
        position: q.position,
        ..p
    };
    assert_eq!(only_position, q, "only the position may differ");
    position_err(&p, &q)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]
    #[test]
    fn step_equals_the_reference_step(
        backend in backend(), speed_range in range(-15.0, 40.0), steer in 0.1f64..1.5,
        interval in 1u32..=300, delta_t in proptest::option::of(-5i64..=120),
        xy in (-1e3f64..1e3, -1e3f64..1e3), heading in -7.0f64..7.0, speed in -20.0f64..45.0,
        accel in -12.0f64..12.0, steer_action in -1.6f64..1.6,
        mu in proptest::option::of(0.0f64..1.5),
    ) {
        let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
            mu,
            speed_range,
            steer_range: RangeSpec::Scalar(steer),
            accel_range: RangeSpec::Unbounded,
            delta_t,
            backend,
            ..SingleTrackKinematicsParams::bmw_320i()
        })
        .unwrap();
        let state = State::new(0, xy.0, xy.1, heading, speed);
        let d = difference(&model, &state, VehicleAction::new(accel, steer_action), interval);
        prop_assert!(d <= BOUND, "{d:e}");
    }
}

/// Long steps: 100 random agents, one 20 s step of 1 ms sub-steps each.
#[rstest]
#[case::rk4(SingleTrackBackend::Rk4, RangeSpec::Unbounded)]
#[case::rk4_speed_range(SingleTrackBackend::Rk4, RangeSpec::Pair(0.0, 20.0))]
#[case::euler(SingleTrackBackend::Euler, RangeSpec::Unbounded)]
fn twenty_second_steps_equal_the_reference(
    #[case] backend: SingleTrackBackend,
    #[case] speed_range: RangeSpec,
) {
    let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        speed_range,
        steer_range: RangeSpec::Pair(-0.9, 0.9),
        accel_range: RangeSpec::Unbounded,
        delta_t: Some(1),
        backend,
        ..SingleTrackKinematicsParams::bmw_320i()
    })
    .unwrap();
    let agent = (
        -50.0f64..50.0,
        -50.0f64..50.0,
        0.0f64..6.3,
        -15.0f64..35.0,
        -2.0f64..2.0,
        -0.9f64..0.9,
    );
    let worst = worst_of(agent, 100, |(x, y, heading, speed, accel, steer)| {
        let state = State::new(0, x, y, heading, speed);
        difference(&model, &state, VehicleAction::new(accel, steer), 20_000)
    });
    eprintln!("{backend}, {speed_range:?}, 20 s: largest relative position difference {worst:.2e}");
    assert!(worst <= BOUND, "{worst:e}");
}
