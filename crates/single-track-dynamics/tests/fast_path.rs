//! The fast paths of the dynamic model (`src/fast/`) against the reference step
//! (`src/reference.rs`):
//!
//! - `DynamicInput::fast_speed` is sound: at every speed at or above it the blend weight is 1
//!   and `pieces` is 1, so skipping the spectral radius there never changes a result.
//! - The Jacobian of the stiffness estimate (`DynamicInput::jacobian`) is that of
//!   `dynamic_rhs`.
//! - The model's step equals `step_reference` over random vehicles, states, actions, speed
//!   ranges and schedules, both backends, and over 20 s steps of 1 ms sub-steps. "Equal": the
//!   action and the speed bit for bit (the same operations); the position within 2⁻⁴⁰ ≈
//!   9.1e-13 of `max(|x|, |y|, 1)`, the heading, yaw rate and slip angle within 2⁻⁴⁰ of
//!   `max(|·|, 1)`. The fast kernel's reciprocal speeds (`x · (1/v)` for `x / v` in the same
//!   `st_rates`) and its rotor (angle addition for `sin_cos`) round differently by about an ulp
//!   per sub-step; measured at most about 4e-14 after 20 000 sub-steps (`--nocapture`).

use kinetics2d_single_track_dynamics::{
    DYNAMIC_SPEED, DynamicInput, PhysicsModel, RangeSpec, SLIP, SingleTrackBackend,
    SingleTrackDynamics, SingleTrackDynamicsParams, State, VehicleAction, YAW_RATE, blend_weight,
    dynamic_rhs,
};
use kinetics2d_testkit::measure::{against_reference, position_err};
use kinetics2d_testkit::properties::{backend, range, worst_of};
use proptest::prelude::*;
use rstest::rstest;
use std::f64::consts::TAU;

const BOUND: f64 = 1.0 / (1u64 << 40) as f64;

/// Vehicles over wide ranges: `lf`, `lr`, mass, centre-of-gravity height, μ, `I_z` = mass ×
/// gyration, `cf` = c, `cr` = 0.9 c.
fn random_vehicle() -> impl Strategy<Value = SingleTrackDynamicsParams> {
    let axles = (0.5f64..3.0, 0.5f64..3.0, 200.0f64..40_000.0, 0.0f64..2.0);
    let tires = (0.0f64..1.5, 0.3f64..3.0, 0.0f64..40.0);
    (axles, tires).prop_map(
        |((lf, lr, mass, h), (mu, gyration, c))| SingleTrackDynamicsParams {
            mu,
            i_z: mass * gyration,
            cf: c,
            cr: c * 0.9,
            ..SingleTrackDynamicsParams::tactics2d_defaults(lf, lr, mass, h)
        },
    )
}

#[test]
fn tactics2d_defaults_are_fast_above_a_few_metres_per_second() {
    let p = SingleTrackDynamicsParams::default();
    for (accel, steer) in [(0.0, 0.0), (-8.0, 0.3), (3.0, -0.5)] {
        let input = DynamicInput::new(&p, accel, steer);
        let v = input.fast_speed(0.005);
        assert!((DYNAMIC_SPEED..4.0).contains(&v), "fast from {v} m/s");
        assert_eq!(SingleTrackDynamics::pieces(&input, v, 0.005), 1);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]
    #[test]
    fn one_piece_and_no_blend_at_and_above_the_fast_speed(
        p in random_vehicle(), accel in -15.0f64..15.0, steer in -1.2f64..1.2,
        dt_ms in 1u32..=100, above in 0.0f64..1.0, scale in 0.0f64..3.0,
    ) {
        let input = DynamicInput::new(&p, accel, steer);
        let h = f64::from(dt_ms) / 1000.0;
        let v_fast = input.fast_speed(h);
        prop_assume!(v_fast.is_finite());
        // At the threshold itself, just above it and far above it, and for any shorter step.
        let mut checked = 0;
        for v in [v_fast, v_fast * (1.0 + above * 1e-3), v_fast * (1.0 + above * 10f64.powf(scale))] {
            for hh in [h, h * above, h * 0.5] {
                // Start high enough that the sub-step ends at or above the threshold too (the
                // condition the step checks, `min(v, v + a h) >= fast_speed`).
                let v0 = v - (accel * hh).min(0.0);
                if v0.min(v0 + accel * hh) >= v_fast {
                    checked += 1;
                    prop_assert_eq!(blend_weight(v0), 1.0);
                    prop_assert_eq!(blend_weight(v0 + accel * hh), 1.0);
                    prop_assert_eq!(SingleTrackDynamics::pieces(&input, v0, hh), 1, "v {} h {}", v0, hh);
                }
            }
        }
        prop_assert!(checked > 0);
    }
}

// The Jacobian the stiffness estimate uses is that of `dynamic_rhs`: the yaw acceleration and
// slip rate are affine in `(φ̇, β)`, so differences over unit steps of them are the Jacobian's
// columns to the rounding of the differences (bound: 1e-13 of the largest term; measured below
// 1e-14).
proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    #[test]
    fn jacobian_is_that_of_dynamic_rhs(
        p in random_vehicle(), accel in -15.0f64..15.0, steer in -1.2f64..1.2, v in 0.1f64..60.0,
    ) {
        let input = DynamicInput::new(&p, accel, steer);
        let rates = |r: f64, b: f64| {
            let d = dynamic_rhs(&[0.0, 0.0, 0.0, v, r, b], &input);
            [d[YAW_RATE], d[SLIP]]
        };
        let (at0, dr, db) = (rates(0.0, 0.0), rates(1.0, 0.0), rates(0.0, 1.0));
        let diff = [dr[0] - at0[0], db[0] - at0[0], dr[1] - at0[1], db[1] - at0[1]];
        let scale = [at0[0], dr[0], db[0], at0[1], dr[1], db[1]]
            .iter()
            .fold(1.0f64, |m, x| m.max(x.abs()));
        for (ours, theirs) in input.jacobian(v).into_iter().zip(diff) {
            prop_assert!((ours - theirs).abs() <= 1e-13 * scale, "{ours:e} vs {theirs:e}");
        }
    }
}

fn vehicle() -> impl Strategy<Value = SingleTrackDynamicsParams> {
    prop_oneof![
        Just(SingleTrackDynamicsParams::default()),
        Just(SingleTrackDynamicsParams::bmw_320i()),
        Just(SingleTrackDynamicsParams::ford_escort()),
        Just(SingleTrackDynamicsParams::vw_vanagon()),
    ]
}

/// The step and the reference step from `state` ([`against_reference`]: equal actions): the
/// largest difference of the position (relative to `max(|x|, |y|, 1)`), the heading, the yaw
/// rate and the slip angle (relative to `max(|·|, 1)`), after checking that the speed is equal
/// bit for bit.
fn difference(model: &SingleTrackDynamics, state: &State, action: VehicleAction, ms: u32) -> f64 {
    let reference = SingleTrackDynamics::step_reference;
    let (p, q) = against_reference(model, reference, state, action, ms);
    assert_eq!(
        p.speed.to_bits(),
        q.speed.to_bits(),
        "the speed is equal bit for bit"
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1.0);
    // The heading is wrapped to [0, 2π): a difference across the wrap counts as its rest.
    let heading = (p.heading - q.heading).abs();
    [
        position_err(&p, &q),
        heading.min(TAU - heading) / q.heading.max(1.0),
        rel(p.yaw_rate.unwrap(), q.yaw_rate.unwrap()),
        rel(p.slip_angle.unwrap(), q.slip_angle.unwrap()),
    ]
    .into_iter()
    .fold(0.0, f64::max)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    #[test]
    fn step_equals_the_reference_step(
        vehicle in vehicle(), backend in backend(), speed_range in range(-5.0, 40.0),
        interval in 1u32..=300, delta_t in proptest::option::of(-5i64..=60),
        xy in (-1e3f64..1e3, -1e3f64..1e3), heading in -7.0f64..7.0, speed in -5.0f64..45.0,
        carried in proptest::option::of((-1.0f64..1.0, -0.3f64..0.3)),
        accel in -10.0f64..10.0, steer in -0.6f64..0.6,
    ) {
        let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
            speed_range,
            delta_t,
            backend,
            ..vehicle
        })
        .unwrap();
        let mut state = State::new(0, xy.0, xy.1, heading, speed);
        if let Some((yaw_rate, slip)) = carried {
            state = state.with_yaw_rate(yaw_rate).with_slip_angle(slip);
        }
        let d = difference(&model, &state, VehicleAction::new(accel, steer), interval);
        prop_assert!(d <= BOUND, "{d:e}");
    }
}

/// Long steps: 100 random agents, one 20 s step of 1 ms sub-steps each (20 000 sub-steps, the
/// rotor re-evaluated every 16), speeds from 2 to 35 m/s, accelerations of ±2 m/s².
#[rstest]
#[case::rk4(SingleTrackBackend::Rk4, RangeSpec::Unbounded)]
#[case::rk4_speed_range(SingleTrackBackend::Rk4, RangeSpec::Pair(0.0, 30.0))]
#[case::euler(SingleTrackBackend::Euler, RangeSpec::Pair(0.0, 30.0))]
fn twenty_second_steps_equal_the_reference(
    #[case] backend: SingleTrackBackend,
    #[case] speed_range: RangeSpec,
) {
    let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
        speed_range,
        delta_t: Some(1),
        backend,
        ..SingleTrackDynamicsParams::bmw_320i()
    })
    .unwrap();
    let agent = (
        (-50.0f64..50.0, -50.0f64..50.0, 0.0f64..6.3, 2.0f64..35.0),
        (-2.0f64..2.0, -0.3f64..0.3),
    );
    let worst = worst_of(agent, 100, |((x, y, heading, speed), (accel, steer))| {
        let state = State::new(0, x, y, heading, speed);
        difference(&model, &state, VehicleAction::new(accel, steer), 20_000)
    });
    eprintln!("{backend}, {speed_range:?}, 20 s: largest relative difference {worst:.2e}");
    assert!(worst <= BOUND, "{worst:e}");
}
