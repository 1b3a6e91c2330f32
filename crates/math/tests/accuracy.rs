//! Accuracy against std on about a million deterministic inputs per function and range, plus
//! edge cases: every function within 2 ulp of std (run with `--nocapture` for the histograms).

mod common;

use common::{XorShift, measure, neighbours};
use core::f64::consts::FRAC_PI_2;
use kinetics2d_math as km;

/// Inputs per function and range; the same in debug and release so CI measures what the
/// documentation reports.
const N: usize = 1_000_000;

fn uniform(seed: u64, n: usize, lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    let mut rng = XorShift::new(seed);
    (0..n).map(move |_| rng.uniform(lo, hi))
}

fn log_uniform(seed: u64, n: usize, lo: f64, hi: f64) -> impl Iterator<Item = f64> {
    let mut rng = XorShift::new(seed);
    (0..n).map(move |_| rng.log_uniform(lo, hi))
}

/// Multiples of π/2 up to 64 turns and a sample up to the exact-reduction bound, 200 doubles on
/// each side of each: the inputs where a reduction cancels.
fn near_multiples_of_pi_2() -> impl Iterator<Item = f64> {
    let mut rng = XorShift::new(77);
    let large = (0..200).map(move |_| (rng.next_u64() % (1 << 20)) as f64);
    (1..=256)
        .map(f64::from)
        .chain(large)
        .flat_map(|k| neighbours(k * FRAC_PI_2, 200))
}

#[test]
fn sin_cos_tan_near_multiples_of_pi_2() {
    let x: Vec<f64> = near_multiples_of_pi_2().collect();
    measure("sin near k*pi/2", x.iter().copied(), km::sin, f64::sin);
    measure("cos near k*pi/2", x.iter().copied(), km::cos, f64::cos);
    measure("tan near k*pi/2", x.iter().copied(), km::tan, f64::tan);
}

#[test]
fn sin_cos_small_and_large_magnitudes() {
    let x: Vec<f64> = log_uniform(3, N / 4, -60.0, 20.6).collect();
    measure(
        "sin 2^-60<=|x|<=1.6e6",
        x.iter().copied(),
        km::sin,
        f64::sin,
    );
    measure(
        "cos 2^-60<=|x|<=1.6e6",
        x.iter().copied(),
        km::cos,
        f64::cos,
    );
}

#[test]
fn sin_cos_agrees_with_sin_and_cos() {
    for x in uniform(4, N / 10, -50.0, 50.0) {
        assert_eq!(km::sin_cos(x), (km::sin(x), km::cos(x)), "x = {x}");
    }
}

#[test]
fn atan2_range() {
    let mut h = common::Histogram::default();
    let mut rng = XorShift::new(10);
    for i in 0..N {
        let (y, x) = if i % 2 == 0 {
            (rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0))
        } else {
            (rng.log_uniform(-30.0, 30.0), rng.log_uniform(-30.0, 30.0))
        };
        h.add(y, x, km::atan2(y, x), y.atan2(x));
    }
    h.report("atan2 |x|,|y|<=100 and 2^-30..2^30");
}

/// One test per line: `name(ours, reference): [label, inputs], ...` measures `ours` against
/// `reference` on each range's inputs.
macro_rules! range_tests {
    ($($name:ident($ours:expr, $reference:expr): $([$label:expr, $inputs:expr]),+;)*) => {$(
        #[test]
        fn $name() {
            $(measure($label, $inputs, $ours, $reference);)+
        }
    )*};
}

range_tests! {
    sin_within_50(km::sin, f64::sin): ["sin |x|<=50", uniform(1, N, -50.0, 50.0)];
    cos_within_50(km::cos, f64::cos): ["cos |x|<=50", uniform(2, N, -50.0, 50.0)];
    tan_steering_range(km::tan, f64::tan): ["tan |x|<=1.2", uniform(5, N, -1.2, 1.2)];
    tan_within_50(km::tan, f64::tan): ["tan |x|<=50", uniform(6, N, -50.0, 50.0)];
    atan_range(km::atan, f64::atan):
        ["atan |x|<=1e6", uniform(7, N / 2, -1e6, 1e6)],
        ["atan |x|<=4", uniform(8, N / 2, -4.0, 4.0)],
        ["atan 2^-40<=|x|<=2^70", log_uniform(9, N / 2, -40.0, 70.0)];
    tanh_range(km::tanh, f64::tanh):
        ["tanh |x|<=30", uniform(11, N, -30.0, 30.0)],
        ["tanh |x|<=2", uniform(12, N / 2, -2.0, 2.0)],
        ["tanh 2^-60<=|x|<=2^5", log_uniform(13, N / 2, -60.0, 5.0)];
    expm1_range(km::expm1, f64::exp_m1):
        ["expm1 |x|<=50", uniform(14, N / 2, -50.0, 50.0)],
        ["expm1 -745<=x<=709.7", uniform(15, N / 4, -745.0, 709.7)],
        ["expm1 2^-60<=|x|<=2^3", log_uniform(16, N / 2, -60.0, 3.0)];
}
