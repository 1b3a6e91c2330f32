//! The small-angle kernel and the rotor: `sin_cos_small` is `sin_cos` bit for bit on its whole
//! range (a million uniform and log-uniform inputs, the doubles next to the bound, signed zeros,
//! subnormals and NaN), and a rotor advanced by a small increment is within a few ulp of std's
//! sine and cosine of the sum.

mod common;

use common::{XorShift, neighbours};
use kinetics2d_math::{Rotor, SMALL_ANGLE_MAX, sin_cos, sin_cos_small};

fn assert_same_bits(x: f64) {
    let (a, b) = (sin_cos_small(x), sin_cos(x));
    assert_eq!(
        (a.0.to_bits(), a.1.to_bits()),
        (b.0.to_bits(), b.1.to_bits()),
        "x = {x:e}"
    );
}

#[test]
fn small_kernel_is_sin_cos_bit_for_bit() {
    let mut rng = XorShift::new(11);
    for _ in 0..1_000_000 {
        assert_same_bits(rng.uniform(-SMALL_ANGLE_MAX, SMALL_ANGLE_MAX));
    }
    for _ in 0..250_000 {
        // ±2^−1000 to ±2^−0.36 (≈ 0.78).
        let x = rng.log_uniform(-1000.0, SMALL_ANGLE_MAX.log2());
        assert_same_bits(x);
        assert_same_bits(-x);
    }
    for x in neighbours(SMALL_ANGLE_MAX, 1000).filter(|x| x.abs() <= SMALL_ANGLE_MAX) {
        assert_same_bits(x);
        assert_same_bits(-x);
    }
    for x in [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        f64::MIN_POSITIVE,
        1e-8,
        SMALL_ANGLE_MAX,
    ] {
        assert_same_bits(x);
    }
    let nan = sin_cos_small(f64::NAN);
    assert!(nan.0.is_nan() && nan.1.is_nan());
}

#[test]
fn rotor_advance_is_within_a_few_ulp_of_std() {
    let mut rng = XorShift::new(12);
    let mut worst: f64 = 0.0;
    for _ in 0..1_000_000 {
        let theta = rng.uniform(-3.2, 3.2);
        // Increments with few significant bits, so that θ + d is the exact sum in most cases
        // and std's value is that of the exact angle.
        let d = (rng.uniform(-0.1, 0.1) * 1024.0).round() / 1_048_576.0;
        let sum = theta + d;
        let r = Rotor::new(theta).advanced_small(d);
        let err = (r.sin - sum.sin()).abs().max((r.cos - sum.cos()).abs());
        worst = worst.max(err);
    }
    // 2 ulp of 1 for the rotation, plus the rounding of θ + d (≤ ½ ulp of π).
    assert!(worst <= 2.0 * f64::EPSILON + 2.3e-16, "worst {worst:e}");
    assert!(Rotor::fits(SMALL_ANGLE_MAX) && !Rotor::fits(0.79) && !Rotor::fits(f64::NAN));
}
