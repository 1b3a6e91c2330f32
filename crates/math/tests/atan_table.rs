//! `atan_table` against `atan`: the same bits on several million inputs (uniform, log-uniform
//! over the whole f64 range, the neighbours of every breakpoint, special values), and within
//! 2 ulp of std.

mod common;

use common::{XorShift, measure, neighbours};
use kinetics2d_math as km;

fn assert_same_bits(x: f64) {
    assert_eq!(
        km::atan_table(x).to_bits(),
        km::atan(x).to_bits(),
        "atan_table({x:e})"
    );
}

#[test]
fn same_bits_as_atan_on_millions_of_inputs() {
    let mut rng = XorShift::new(2026);
    for _ in 0..2_000_000 {
        assert_same_bits(rng.uniform(-6.0, 6.0));
    }
    for _ in 0..1_000_000 {
        assert_same_bits(rng.log_uniform(-1074.0, 1024.0));
    }
    for _ in 0..1_000_000 {
        // Random bit patterns: every exponent, NaNs and infinities included.
        assert_same_bits(f64::from_bits(rng.next_u64()));
    }
}

#[test]
fn same_bits_at_breakpoints_and_special_values() {
    for b in [0.4375, 0.6875, 1.1875, 2.4375] {
        for x in neighbours(b, 1000) {
            assert_same_bits(x);
            assert_same_bits(-x);
        }
    }
    for x in [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        f64::MIN_POSITIVE,
        1e-300,
        1.0,
        -1.0,
        1e300,
        f64::MAX,
        -f64::MAX,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
    ] {
        assert_same_bits(x);
    }
    assert!(km::atan_table(f64::NAN).is_nan());
    assert!(km::atan_table(-0.0).is_sign_negative());
}

#[test]
fn within_2_ulp_of_std() {
    let mut rng = XorShift::new(99);
    let x: Vec<f64> = (0..1_000_000).map(|_| rng.uniform(-30.0, 30.0)).collect();
    measure(
        "atan_table |x|<=30",
        x.iter().copied(),
        km::atan_table,
        f64::atan,
    );
}
