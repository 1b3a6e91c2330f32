//! Shared helpers of the math tests: a deterministic xorshift generator, ulp distance on bit
//! patterns and an error histogram.

#![allow(dead_code)] // each test file uses a different subset

/// Marsaglia's xorshift64*: deterministic, seedable, no dependency.
pub struct XorShift(u64);

impl XorShift {
    /// A generator from a nonzero seed.
    pub fn new(seed: u64) -> Self {
        Self(seed | 1)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// A random sign times a magnitude log-uniform in [2^lo, 2^hi).
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let m = self.uniform(lo, hi).exp2();
        if self.next_u64() & 1 == 0 { m } else { -m }
    }
}

/// The position of `x` on the line of f64 bit patterns, monotone in the value (−0 and +0 meet).
fn ordinal(x: f64) -> i64 {
    #[allow(clippy::cast_possible_wrap)]
    let b = x.to_bits() as i64;
    if b < 0 { i64::MIN - b } else { b }
}

/// The number of f64 between `a` and `b` (0 for two NaNs, `u64::MAX` for one NaN).
pub fn ulp_distance(a: f64, b: f64) -> u64 {
    match (a.is_nan(), b.is_nan()) {
        (true, true) => 0,
        (false, false) => ordinal(a).abs_diff(ordinal(b)),
        _ => u64::MAX,
    }
}

/// Counts of ulp errors 0, 1, 2 and more, the maximum and an input where it occurs.
#[derive(Debug, Default)]
pub struct Histogram {
    pub counts: [u64; 4],
    pub max: u64,
    pub worst: (f64, f64),
}

impl Histogram {
    /// Records the error of `ours` against `reference` at input `(x, y)`.
    pub fn add(&mut self, x: f64, y: f64, ours: f64, reference: f64) {
        let d = ulp_distance(ours, reference);
        self.counts[usize::try_from(d.min(3)).unwrap_or(3)] += 1;
        if d > self.max {
            self.max = d;
            self.worst = (x, y);
        }
    }

    /// Prints the histogram (visible with `--nocapture`) and asserts the 2-ulp bound.
    pub fn report(&self, name: &str) {
        let total: u64 = self.counts.iter().sum();
        println!(
            "{name:<40} n={total:>8} 0ulp={:>8} 1ulp={:>7} 2ulp={:>5} >2ulp={} max={} at {:?}",
            self.counts[0], self.counts[1], self.counts[2], self.counts[3], self.max, self.worst
        );
        assert!(total > 0, "{name}: no inputs");
        assert!(
            self.max <= 2,
            "{name}: max error {} ulp at {:?}",
            self.max,
            self.worst
        );
    }
}

/// Measures a one-argument function against its reference on the given inputs.
pub fn measure(
    name: &str,
    inputs: impl Iterator<Item = f64>,
    ours: fn(f64) -> f64,
    reference: fn(f64) -> f64,
) {
    let mut h = Histogram::default();
    for x in inputs {
        h.add(x, 0.0, ours(x), reference(x));
    }
    h.report(name);
}

/// The `count` doubles on each side of `x` (and `x` itself).
pub fn neighbours(x: f64, count: u64) -> impl Iterator<Item = f64> {
    let b = x.to_bits();
    (b - count..=b + count).map(f64::from_bits)
}
