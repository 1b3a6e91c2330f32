//! Edge cases of every function against std: zeros (with their sign), tiny and subnormal
//! inputs, huge inputs, ±∞ and NaN; and the documented behaviour beyond the exact trig range.

mod common;

use common::{XorShift, ulp_distance};
use kinetics2d_math as km;
use rstest::rstest;

const EDGES: [f64; 16] = [
    0.0,
    -0.0,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    1e-300,
    -3e-200,
    1e-9,
    -0.5,
    1.0,
    -1.0,
    700.0,
    -1e6,
    f64::INFINITY,
    f64::NEG_INFINITY,
];

/// Asserts `ours` matches `reference` on `x`: both NaN, or equal zeros of the same sign, or
/// within 2 ulp.
fn same(name: &str, x: f64, ours: f64, reference: f64) {
    if reference == 0.0 {
        assert_eq!(
            ours.to_bits(),
            reference.to_bits(),
            "{name}({x:e}): {ours:e} vs {reference:e}"
        );
    } else {
        let d = ulp_distance(ours, reference);
        assert!(
            d <= 2,
            "{name}({x:e}): {ours:e} vs std {reference:e} ({d} ulp)"
        );
    }
}

#[rstest]
#[case::sin("sin", km::sin, f64::sin)]
#[case::cos("cos", km::cos, f64::cos)]
#[case::tan("tan", km::tan, f64::tan)]
#[case::atan("atan", km::atan, f64::atan)]
#[case::tanh("tanh", km::tanh, f64::tanh)]
#[case::expm1("expm1", km::expm1, f64::exp_m1)]
fn edges_match_std(#[case] name: &str, #[case] ours: fn(f64) -> f64, #[case] std: fn(f64) -> f64) {
    for x in EDGES {
        same(name, x, ours(x), std(x));
    }
    assert!(ours(f64::NAN).is_nan(), "{name}(NaN)");
    assert!(ours(-f64::NAN).is_nan(), "{name}(-NaN)");
}

#[rstest]
#[case::pi_2(core::f64::consts::FRAC_PI_2)]
#[case::pi(core::f64::consts::PI)]
#[case::three_pi_2(3.0 * core::f64::consts::FRAC_PI_2)]
#[case::two_pi(core::f64::consts::TAU)]
#[case::hundred_pi(100.0 * core::f64::consts::PI)]
fn trig_at_rounded_multiples_of_pi_2(#[case] x: f64) {
    for v in [x, -x] {
        same("sin", v, km::sin(v), v.sin());
        same("cos", v, km::cos(v), v.cos());
        same("tan", v, km::tan(v), v.tan());
    }
}

#[test]
fn special_values_of_atan_and_tanh() {
    use core::f64::consts::FRAC_PI_2;
    assert_eq!(km::atan(f64::INFINITY), FRAC_PI_2);
    assert_eq!(km::atan(f64::NEG_INFINITY), -FRAC_PI_2);
    assert_eq!(km::tanh(f64::INFINITY), 1.0);
    assert_eq!(km::tanh(f64::NEG_INFINITY), -1.0);
    assert_eq!(km::tanh(19.5), 1.0);
    assert_eq!(km::expm1(f64::NEG_INFINITY), -1.0);
    assert_eq!(km::expm1(f64::INFINITY), f64::INFINITY);
    assert_eq!(km::expm1(709.8), f64::INFINITY);
    assert!(km::expm1(709.78).is_finite());
    assert!(km::sin(f64::INFINITY).is_nan() && km::cos(f64::NEG_INFINITY).is_nan());
    assert!(km::tan(f64::INFINITY).is_nan());
}

#[test]
fn atan2_special_values_match_std() {
    let values = [
        0.0,
        -0.0,
        5e-324,
        -1e-300,
        1.0,
        -1.0,
        3.5,
        -1e300,
        f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];
    for y in values {
        for x in values {
            let (ours, reference) = (km::atan2(y, x), y.atan2(x));
            if reference.is_nan() {
                assert!(ours.is_nan(), "atan2({y:e}, {x:e}) = {ours:e}, std NaN");
            } else {
                same("atan2", y, ours, reference);
                assert_eq!(
                    ours.is_sign_negative(),
                    reference.is_sign_negative(),
                    "atan2({y}, {x})"
                );
            }
        }
    }
}

/// Beyond the exact reduction range the error is that of perturbing x by about 2 ulp: the
/// absolute error stays below |x|·2^−50 up to 2^50; beyond 2^51 sin and cos stay in [−1, 1].
#[test]
fn trig_beyond_the_exact_range() {
    let mut rng = XorShift::new(99);
    let mut worst: f64 = 0.0;
    for _ in 0..100_000 {
        let x = rng.log_uniform(20.7, 50.0);
        let (s, c) = km::sin_cos(x);
        let err = (s - x.sin()).abs().max((c - x.cos()).abs()) / x.abs();
        worst = worst.max(err);
    }
    println!(
        "beyond TRIG_EXACT_MAX up to 2^50: max |error|/|x| = {worst:e} (2^{:.1})",
        worst.log2()
    );
    assert!(worst <= 2f64.powi(-50), "relative-to-x error {worst:e}");
    for _ in 0..10_000 {
        let x = rng.log_uniform(51.0, 1023.0);
        let (s, c) = km::sin_cos(x);
        assert!(
            (-1.0..=1.0).contains(&s) && (-1.0..=1.0).contains(&c),
            "sin_cos({x:e}) = ({s}, {c})"
        );
        assert!(!km::tan(x).is_nan(), "tan({x:e})");
    }
}
