//! Criterion benchmarks: `std` against kinetics2d-math over 4096-element slices, one group per
//! function, throughput in elements (criterion reports time per slice and elements per second).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinetics2d_math as km;

const LEN: usize = 4096;

/// Deterministic inputs uniform in [lo, hi) (xorshift64*).
fn inputs(lo: f64, hi: f64) -> Vec<f64> {
    let mut s: u64 = 0x9E37_79B9_7F4A_7C15;
    (0..LEN)
        .map(|_| {
            s ^= s >> 12;
            s ^= s << 25;
            s ^= s >> 27;
            let u = (s.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / 9_007_199_254_740_992.0;
            lo + (hi - lo) * u
        })
        .collect()
}

/// One function: `std` element by element against the kinetics2d-math slice helper.
fn pair(
    c: &mut Criterion,
    name: &str,
    x: &[f64],
    reference: fn(f64) -> f64,
    ours: fn(&[f64], &mut [f64]),
) {
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(LEN as u64));
    let mut out = vec![0.0; LEN];
    group.bench_function(BenchmarkId::new("std", LEN), |b| {
        b.iter(|| {
            for (o, &v) in out.iter_mut().zip(black_box(x)) {
                *o = reference(v);
            }
            black_box(&out);
        });
    });
    group.bench_function(BenchmarkId::new("kinetics2d_math", LEN), |b| {
        b.iter(|| {
            ours(black_box(x), &mut out);
            black_box(&out);
        });
    });
    group.finish();
}

fn trig(c: &mut Criterion) {
    let heading = inputs(-50.0, 50.0);
    pair(c, "sin", &heading, f64::sin, km::sin_slice);
    pair(c, "cos", &heading, f64::cos, km::cos_slice);
    let steering = inputs(-1.2, 1.2);
    pair(c, "tan", &steering, f64::tan, km::tan_slice);

    let mut group = c.benchmark_group("sin_cos");
    group.throughput(Throughput::Elements(LEN as u64));
    let (mut s, mut co) = (vec![0.0; LEN], vec![0.0; LEN]);
    group.bench_function(BenchmarkId::new("std", LEN), |b| {
        b.iter(|| {
            for ((si, ci), &v) in s.iter_mut().zip(co.iter_mut()).zip(black_box(&heading)) {
                (*si, *ci) = v.sin_cos();
            }
            black_box((&s, &co));
        });
    });
    group.bench_function(BenchmarkId::new("kinetics2d_math", LEN), |b| {
        b.iter(|| {
            km::sin_cos_slice(black_box(&heading), &mut s, &mut co);
            black_box((&s, &co));
        });
    });
    group.finish();
}

fn inverse_and_hyperbolic(c: &mut Criterion) {
    pair(c, "atan", &inputs(-10.0, 10.0), f64::atan, km::atan_slice);
    pair(c, "tanh", &inputs(-5.0, 5.0), f64::tanh, km::tanh_slice);
    pair(c, "expm1", &inputs(-5.0, 5.0), f64::exp_m1, km::expm1_slice);

    let (y, x) = (inputs(-10.0, 10.0), inputs(-9.0, 11.0));
    let mut group = c.benchmark_group("atan2");
    group.throughput(Throughput::Elements(LEN as u64));
    let mut out = vec![0.0; LEN];
    group.bench_function(BenchmarkId::new("std", LEN), |b| {
        b.iter(|| {
            for ((o, &yv), &xv) in out.iter_mut().zip(black_box(&y)).zip(black_box(&x)) {
                *o = yv.atan2(xv);
            }
            black_box(&out);
        });
    });
    group.bench_function(BenchmarkId::new("kinetics2d_math", LEN), |b| {
        b.iter(|| {
            km::atan2_slice(black_box(&y), black_box(&x), &mut out);
            black_box(&out);
        });
    });
    group.finish();
}

criterion_group!(benches, trig, inverse_and_hyperbolic);
criterion_main!(benches);
