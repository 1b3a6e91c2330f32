//! The branching functions of `kinetics2d_math::scalar` against the branch-free ones, bit for
//! bit: uniform inputs over the ranges the models use, log-uniform magnitudes over the whole
//! f64 line, every interval boundary of the arctangent and the small-angle bound of the sine and
//! cosine with their neighbouring doubles, and the special values.

mod common;

use common::XorShift;
use kinetics2d_math::{self as km, scalar};

/// `x` and its `k` neighbouring doubles on each side (towards and away from zero).
fn around(x: f64, k: u64) -> Vec<f64> {
    let b = x.to_bits();
    (0..=k)
        .flat_map(|i| [f64::from_bits(b + i), f64::from_bits(b.saturating_sub(i))])
        .flat_map(|v| [v, -v])
        .collect()
}

fn inputs() -> Vec<f64> {
    let mut rng = XorShift::new(0x005C_A1A2);
    let mut x: Vec<f64> = (0..1_000_000).map(|_| rng.uniform(-8.0, 8.0)).collect();
    x.extend((0..500_000).map(|_| rng.log_uniform(-1074.0, 1023.9)));
    x.extend((0..200_000).map(|_| rng.uniform(-1e6, 1e6)));
    for edge in [
        0.4375,
        0.6875,
        1.1875,
        2.4375,
        km::SMALL_ANGLE_MAX,
        core::f64::consts::FRAC_PI_4,
    ] {
        x.extend(around(edge, 1000));
    }
    x.extend([
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        f64::MIN_POSITIVE,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        -f64::NAN,
        km::TRIG_EXACT_MAX,
        1e300,
    ]);
    x
}

fn check(name: &str, fast: impl Fn(f64) -> f64, reference: impl Fn(f64) -> f64) {
    let mut checked = 0usize;
    for x in inputs() {
        let (a, b) = (fast(x), reference(x));
        // NaN payloads may differ in sign; any NaN for NaN is the contract.
        if b.is_nan() {
            assert!(a.is_nan(), "{name}({x:e}) = {a:e}, expected NaN");
        } else {
            assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "{name}({x:e}): {a:e} against {b:e}"
            );
        }
        checked += 1;
    }
    assert!(checked > 1_700_000);
}

#[test]
fn atan_is_the_branch_free_atan() {
    check("atan", scalar::atan, km::atan);
}

#[test]
fn sin_is_the_branch_free_sin() {
    check("sin", scalar::sin, km::sin);
}

#[test]
fn cos_is_the_branch_free_cos() {
    check("cos", scalar::cos, km::cos);
}

#[test]
fn sin_cos_is_the_branch_free_sin_cos() {
    check("sin_cos.0", |x| scalar::sin_cos(x).0, km::sin);
    check("sin_cos.1", |x| scalar::sin_cos(x).1, km::cos);
}

#[test]
fn atan2_is_the_branch_free_atan2() {
    let x = inputs();
    let mut rng = XorShift::new(0x0000_A7A2);
    let mut checked = 0usize;
    for (i, &a) in x.iter().enumerate() {
        // Each input against a shuffled partner and its neighbour; every tenth also against
        // ±0, ±1 and ±∞.
        let partner = x[usize::try_from(rng.next_u64() % x.len() as u64).unwrap_or(0)];
        let neighbour = x[(i + 1) % x.len()];
        let specials = [0.0, -0.0, 1.0, -1.0, f64::INFINITY, f64::NEG_INFINITY];
        let extra = if i % 10 == 0 { &specials[..] } else { &[] };
        for &b in [partner, neighbour].iter().chain(extra) {
            for (y, xx) in [(a, b), (b, a)] {
                let (fast, reference) = (scalar::atan2(y, xx), km::atan2(y, xx));
                if reference.is_nan() {
                    assert!(
                        fast.is_nan(),
                        "atan2({y:e}, {xx:e}) = {fast:e}, expected NaN"
                    );
                } else {
                    assert_eq!(fast.to_bits(), reference.to_bits(), "atan2({y:e}, {xx:e})");
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 8_000_000);
}
