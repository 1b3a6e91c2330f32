//! Vectorizable transcendental kernels for kinetics2d: `sin`, `cos`, `sin_cos`, `tan`, `atan`,
//! `atan2`, `tanh` and `expm1` in pure f64 arithmetic.
//!
//! `f64::sin` and friends are calls into the platform's libm, and a loop that calls them cannot be
//! vectorized. The functions at the crate root are written with plain `+ - * /`, bit masks and
//! value selects: no data-dependent branch, no call, no table, no `unsafe`, no FMA and no
//! fast-math (the [`scalar`] forms branch, with the same results). A loop over
//! slices that calls them is vectorized by LLVM (four lanes per `ymm` register with
//! `-C target-cpu=native` on AVX2, two per `xmm` register on baseline x86-64), and the result of a
//! lane is bit-identical to the scalar call on the same input: the operations and their order are
//! the same, and Rust never contracts `a * b + c` into a fused multiply-add on its own.
//!
//! # Accuracy
//!
//! Each function is within 2 ulp of the corresponding `std` function over its documented range;
//! the test suite checks this on a million inputs per function and range and reports the
//! histogram (see `docs/math.md` for the measured maxima). The algorithms are the classic
//! fdlibm/msun ones (Cody–Waite reduction with a three-part π/2, minimax polynomials, the
//! `atan` table of four breakpoints, `expm1`'s rational kernel), restructured so that every path
//! is computed and the right one selected, which keeps them branch-free.
//!
//! | function | accurate range | beyond |
//! |---|---|---|
//! | [`sin`], [`cos`], [`sin_cos`], [`tan`] | \|x\| ≤ [`TRIG_EXACT_MAX`] ≈ 1.647e6 | see [`TRIG_EXACT_MAX`] |
//! | [`atan`](fn@atan), [`atan2`] | all f64 | — |
//! | [`tanh`], [`expm1`] | all f64 | — |
//!
//! NaN gives NaN, ±∞ gives what `std` gives (`sin(∞) = NaN`, `atan(±∞) = ±π/2`,
//! `tanh(±∞) = ±1`, `expm1(−∞) = −1`), and −0.0 is preserved wherever `std` preserves it.
//!
//! # Scalar code
//!
//! [`scalar`] has branching forms of [`atan`](fn@atan), [`atan2`], [`sin`], [`cos`] and [`sin_cos`] with
//! exactly the same results: they take only the path an input needs, which a lone scalar
//! evaluation prefers, and do not vectorize.
//!
//! # Batches
//!
//! The `*_slice` functions ([`sin_cos_slice`], [`atan_slice`], [`tanh_slice`], ...) apply the
//! scalar function to every element and are vectorized; they give exactly the bits of the scalar
//! call. Code that keeps its own structure-of-arrays loops calls the scalar functions inside the
//! loop and gets the same bits and the same vectorization.
//!
//! ```
//! use kinetics2d_math::{sin_cos, sin_cos_slice};
//!
//! let heading = [0.0, 0.5, -1.25, 3.0, 100.0];
//! let (mut s, mut c) = ([0.0; 5], [0.0; 5]);
//! sin_cos_slice(&heading, &mut s, &mut c);
//! for (i, &h) in heading.iter().enumerate() {
//!     assert_eq!((s[i], c[i]), sin_cos(h)); // batch and scalar: the same bits
//!     assert!((s[i] - h.sin()).abs() <= 2.0 * f64::EPSILON);
//! }
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The private helpers are `#[inline(always)]` on purpose: a loop vectorizes only if every call
// in its body is inlined, and LLVM left `expm1` as a call inside `tanh_slice` without it.
#![allow(clippy::inline_always)]

mod atan;
mod exp;
pub mod real;
mod rotor;
pub mod scalar;
mod slice;
mod trig;

pub use atan::{atan, atan2};
pub use exp::{expm1, tanh};
pub use real::{LaneAccess, LaneMask, Lanes, Mask, Real, Two};
pub use rotor::Rotor;
pub use slice::{
    atan_slice, atan2_slice, cos_slice, expm1_slice, sin_cos_slice, sin_slice, tan_slice,
    tanh_slice,
};
pub use trig::{SMALL_ANGLE_MAX, TRIG_EXACT_MAX, cos, sin, sin_cos, sin_cos_small, tan};

/// The sign bit of an f64.
const SIGN: u64 = 1 << 63;

/// `1.5 · 2^52`: adding and subtracting it rounds a value of magnitude below 2^51 to the nearest
/// integer (ties to even), and the low bits of the sum are that integer in two's complement.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// `if c { a } else { b }` on values that are both already computed: LLVM lowers it to a select
/// (a blend in vector code), never to a branch in optimized builds.
#[inline(always)]
fn select(c: bool, a: f64, b: f64) -> f64 {
    if c { a } else { b }
}

/// Flips the sign of `x` where `sign` has the sign bit set (`sign` is 0 or [`SIGN`]).
#[inline(always)]
fn xor_sign(x: f64, sign: u64) -> f64 {
    f64::from_bits(x.to_bits() ^ sign)
}

/// Knuth's two-sum: `s + e == a + b` exactly, for any order of magnitude.
#[inline(always)]
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let v = s - a;
    let e = (a - (s - v)) + (b - v);
    (s, e)
}

/// Dekker's split of `a` into two halves of 26 bits each, `hi + lo == a` exactly.
#[inline(always)]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// Dekker's two-product without FMA: `p + e == a · b` exactly (barring overflow and underflow).
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = ((ah * bh - p) + ah * bl + al * bh) + al * bl;
    (p, e)
}
