//! Batch against scalar: every slice helper gives exactly the bits of the scalar function,
//! including on edge cases, and the results are pinned by a hash of their bit patterns.

mod common;

use common::XorShift;
use kinetics2d_math as km;

/// Inputs over the models' ranges with edge cases mixed in (an odd length to exercise the
/// vector loops' remainders).
fn inputs(seed: u64) -> Vec<f64> {
    let mut rng = XorShift::new(seed);
    let mut x: Vec<f64> = (0..10_001).map(|_| rng.uniform(-60.0, 60.0)).collect();
    x.extend([
        0.0,
        -0.0,
        5e-324,
        1e-300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        1e20,
        -3e6,
    ]);
    x
}

fn assert_bits(name: &str, x: &[f64], batch: &[f64], scalar: impl Fn(f64) -> f64) {
    for (i, (&b, &v)) in batch.iter().zip(x).enumerate() {
        assert_eq!(b.to_bits(), scalar(v).to_bits(), "{name}[{i}] at x = {v:e}");
    }
}

/// A function's name, its slice form and its scalar form.
type UnaryCase = (&'static str, fn(&[f64], &mut [f64]), fn(f64) -> f64);

#[test]
fn slices_match_scalar_bits() {
    let x = inputs(1);
    let mut out = vec![0.0; x.len()];
    let mut out2 = vec![0.0; x.len()];
    km::sin_cos_slice(&x, &mut out, &mut out2);
    assert_bits("sin_cos.0", &x, &out, km::sin);
    assert_bits("sin_cos.1", &x, &out2, km::cos);
    let unary: [UnaryCase; 6] = [
        ("sin", km::sin_slice, km::sin),
        ("cos", km::cos_slice, km::cos),
        ("tan", km::tan_slice, km::tan),
        ("atan", km::atan_slice, km::atan),
        ("tanh", km::tanh_slice, km::tanh),
        ("expm1", km::expm1_slice, km::expm1),
    ];
    for (name, slice, scalar) in unary {
        slice(&x, &mut out);
        assert_bits(name, &x, &out, scalar);
    }
    let y = inputs(2);
    km::atan2_slice(&y, &x, &mut out);
    for (i, &o) in out.iter().enumerate() {
        assert_eq!(o.to_bits(), km::atan2(y[i], x[i]).to_bits(), "atan2[{i}]");
    }
}

/// A hash of the bit patterns of every function on fixed inputs: a change of any result bit
/// (another compiler, target or optimization level must not cause one) fails here. A NaN
/// result (from a NaN or infinite input) is hashed as one NaN: which NaN an operation returns
/// (its sign, its payload) is not specified and does change with the optimization level (the
/// CPU's default NaN at run time, a positive one when folded at compile time).
#[test]
fn results_are_pinned() {
    let x = inputs(3);
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: f64| {
        h ^= if v.is_nan() { f64::NAN } else { v }.to_bits();
        h = h.wrapping_mul(0x0000_0100_0000_01B3);
    };
    for &v in &x {
        let (s, c) = km::sin_cos(v);
        for r in [
            s,
            c,
            km::tan(v),
            km::atan(v),
            km::atan2(v, 1.5),
            km::tanh(v),
            km::expm1(v),
        ] {
            eat(r);
        }
    }
    println!("result hash {h:#018x}");
    assert_eq!(h, 0xe25c_75d4_7258_9d29, "result hash changed");
}

#[test]
#[should_panic(expected = "differ in length")]
fn mismatched_lengths_panic() {
    km::atan_slice(&[1.0, 2.0], &mut [0.0]);
}
