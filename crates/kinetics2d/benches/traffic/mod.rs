//! The benchmarks' random source and traffic mix, written once: `benches/main.rs` steps the mix
//! in the batch groups, `crates/single-track-drift/examples/profile_step.rs` (via `#[path]`)
//! profiles the same agents, and `crates/cli/benches/cli.rs` draws its noisy tracks from the
//! same source.
#![allow(dead_code, reason = "each includer uses a part of this module")]

/// A deterministic uniform source on [0, 1) (xorshift64* from a fixed seed, the top 53 bits).
pub fn unit_uniform() -> impl FnMut() -> f64 {
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    move || {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        (seed.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A deterministic traffic-like mix of `n` agents (xorshift64*, a fixed seed): columns x (0 to
/// 1000 m), y (0 to 1000 m), heading (0 to 2π rad), speed (5 to 25 m/s), yaw rate (±0.1 rad/s),
/// slip (±0.01 rad), accel (±1 m/s²), steer (±0.3 rad), drawn from [`unit_uniform`].
pub fn traffic(n: usize) -> [Vec<f64>; 8] {
    let mut cols: [Vec<f64>; 8] = Default::default();
    let mut uniform = unit_uniform();
    for _ in 0..n {
        let row = [
            uniform() * 1000.0,
            uniform() * 1000.0,
            uniform() * core::f64::consts::TAU,
            5.0 + 20.0 * uniform(),
            0.2 * (uniform() - 0.5),
            0.02 * (uniform() - 0.5),
            2.0 * uniform() - 1.0,
            0.6 * (uniform() - 0.5),
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
    }
    cols
}
