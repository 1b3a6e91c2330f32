//! The point mass's two optimizations (`src/motion.rs`) against their plain forms:
//!
//! - `norm` (the square root of the sum of squares where that is safe) against `f64::hypot`:
//!   within 1 ulp where the sum of squares is safe, `hypot` itself (bit for bit) beyond, and
//!   ±∞ / NaN as `hypot` gives them.
//! - The model's step, whose euler backend tests "was the speed clipped" on squared speeds,
//!   against `step_reference` (`src/reference.rs`), which tests the norm: equal bit for bit
//!   over random parameters, states, actions and schedules, both backends. The two tests can
//!   disagree only where `|v'|²` lies within an ulp or so of a threshold's square, 1e-12 m/s
//!   beyond a limit, which random states do not hit.

use kinetics2d_point_mass::{
    DVec2, PhysicsModel, PointMass, PointMassBackend, PointMassParams, RangeSpec, State, norm,
};
use proptest::prelude::*;

/// A finite f64 of either sign over most of the exponent range.
fn wide() -> impl Strategy<Value = f64> {
    (any::<bool>(), -600i32..600, 1.0f64..2.0)
        .prop_map(|(negative, e, m)| if negative { -m } else { m } * 2f64.powi(e))
}

fn range(hi: f64) -> impl Strategy<Value = RangeSpec> {
    prop_oneof![
        Just(RangeSpec::Unbounded),
        (0.0..hi).prop_map(RangeSpec::Scalar),
        (0.0..hi, 0.0..hi).prop_map(|(a, b)| RangeSpec::Pair(a.min(b), a.max(b))),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]
    #[test]
    fn norm_is_hypot_to_an_ulp(x in wide(), y in wide()) {
        let (fast, exact) = (norm(DVec2::new(x, y)), x.hypot(y));
        prop_assert!(fast.to_bits().abs_diff(exact.to_bits()) <= 1, "norm({x:e}, {y:e}) = {fast:e}, hypot {exact:e}");
    }
}

#[test]
fn norm_of_special_values_is_hypot() {
    let special = [
        0.0,
        -0.0,
        1e-300,
        1e300,
        f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
    ];
    for x in special {
        for y in special {
            let (fast, exact) = (norm(DVec2::new(x, y)), x.hypot(y));
            assert!(
                fast.to_bits().abs_diff(exact.to_bits()) <= 1,
                "norm({x:e}, {y:e})"
            );
        }
    }
    for (x, y) in [
        (f64::INFINITY, f64::NAN),
        (f64::NAN, 1.0),
        (f64::NEG_INFINITY, 0.0),
    ] {
        let (fast, exact) = (norm(DVec2::new(x, y)), x.hypot(y));
        assert_eq!(fast.is_nan(), exact.is_nan());
        if !exact.is_nan() {
            assert_eq!(fast, exact);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5000))]
    #[test]
    fn step_equals_the_reference_step(
        speed_range in range(6.0), accel_range in range(4.0), euler in any::<bool>(),
        interval in 1u32..=500, delta_t in proptest::option::of(-5i64..=120),
        position in (-1e3f64..1e3, -1e3f64..1e3), velocity in (-8.0f64..8.0, -8.0f64..8.0),
        heading in -7.0f64..7.0, accel in (-5.0f64..5.0, -5.0f64..5.0),
    ) {
        let model = PointMass::new(PointMassParams {
            speed_range,
            accel_range,
            delta_t,
            backend: if euler { PointMassBackend::Euler } else { PointMassBackend::Newton },
            ..PointMassParams::default()
        })
        .unwrap();
        let state = State::new(0, position.0, position.1, heading, 0.0)
            .with_velocity(DVec2::new(velocity.0, velocity.1));
        let action = DVec2::new(accel.0, accel.1);
        let ours = model.step(&state, action, Some(interval)).unwrap();
        let reference = model.step_reference(&state, action, Some(interval)).unwrap();
        prop_assert_eq!(ours, reference);
    }
}
