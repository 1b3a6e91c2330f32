//! Branching forms of `atan`, `atan2`, `sin`, `cos` and `sin_cos` for scalar code: the same
//! bits as the branch-free functions of the crate root, in fewer instructions.
//!
//! The branch-free kernels compute every path and select one, which a vector lane needs and a
//! lone scalar evaluation pays for: the arctangent divides and runs its selects for every input,
//! the sine and cosine reduce the argument and evaluate both polynomials. The functions here
//! branch instead: the arctangent picks its interval (and skips the division on the first),
//! a sine or cosine of |x| ≤ [`SMALL_ANGLE_MAX`] skips the reduction, and beyond it only the
//! polynomial the quadrant needs is evaluated. Each path performs exactly the operations of the
//! lane the branch-free function would select, so every result is bit-identical to it
//! (`tests/scalar.rs` checks millions of inputs), and within 2 ulp of `std` as that one is.
//!
//! They serve latency- and instruction-bound scalar code such as the drift model's tire
//! evaluations, where `std`'s libm calls also save and restore the floating-point environment.
//!
//! ```
//! use kinetics2d_math::scalar;
//! for x in [0.0, -0.3, 0.9, 2.5, -40.0, 1e300] {
//!     assert_eq!(scalar::atan(x).to_bits(), kinetics2d_math::atan(x).to_bits());
//!     assert_eq!(scalar::sin(x).to_bits(), kinetics2d_math::sin(x).to_bits());
//! }
//! ```

use crate::atan::{atan_poly, atan2_with, reduce_atan_branching};
use crate::trig::{SMALL_ANGLE_MAX, cos_kernel, reduce, sin_kernel};
use crate::{SIGN, xor_sign};

/// Arctangent of `x` in radians: bit-identical to [`crate::atan`](fn@crate::atan) (within 2 ulp of
/// `f64::atan` for every f64), with branches.
#[inline]
#[must_use]
pub fn atan(x: f64) -> f64 {
    let a = x.abs();
    let (t, hi, lo) = reduce_atan_branching(a);
    let (h, l) = atan_poly(t, hi, lo, 0.0);
    xor_sign(h - l, x.to_bits() & SIGN)
}

/// The angle of the point `(x, y)` in radians, in [−π, π]: bit-identical to [`crate::atan2`]
/// (within 2 ulp of `f64::atan2` for every pair), with the arctangent's interval chosen by
/// branches.
#[inline]
#[must_use]
pub fn atan2(y: f64, x: f64) -> f64 {
    atan2_with(y, x, |t, extra| {
        let (t, hi, lo) = reduce_atan_branching(t);
        atan_poly(t, hi, lo, extra)
    })
}

/// Sine of `x` (radians): bit-identical to [`crate::sin`] (within 2 ulp of `f64::sin` for
/// |x| ≤ [`crate::TRIG_EXACT_MAX`]), with branches.
#[inline]
#[must_use]
pub fn sin(x: f64) -> f64 {
    let sign = x.to_bits() & SIGN;
    let a = x.abs();
    if a <= SMALL_ANGLE_MAX {
        return xor_sign(a - sin_kernel(a, 0.0), sign);
    }
    let (hi, lo, q) = reduce(a);
    let v = if q & 1 == 0 {
        hi - sin_kernel(hi, lo)
    } else {
        let (cw, ct) = cos_kernel(hi, lo);
        cw + ct
    };
    xor_sign(v, ((q & 2) << 62) ^ sign)
}

/// Cosine of `x` (radians): bit-identical to [`crate::cos`] (within 2 ulp of `f64::cos` for
/// |x| ≤ [`crate::TRIG_EXACT_MAX`]), with branches.
#[inline]
#[must_use]
pub fn cos(x: f64) -> f64 {
    let a = x.abs();
    if a <= SMALL_ANGLE_MAX {
        let (cw, ct) = cos_kernel(a, 0.0);
        return cw + ct;
    }
    let (hi, lo, q) = reduce(a);
    let v = if q & 1 == 0 {
        let (cw, ct) = cos_kernel(hi, lo);
        cw + ct
    } else {
        hi - sin_kernel(hi, lo)
    };
    xor_sign(v, (q.wrapping_add(1) & 2) << 62)
}

/// `(sin x, cos x)`: bit-identical to [`crate::sin_cos`], with a branch that skips the argument
/// reduction for |x| ≤ [`SMALL_ANGLE_MAX`].
#[inline]
#[must_use]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= SMALL_ANGLE_MAX {
        crate::sin_cos_small(x)
    } else {
        crate::sin_cos(x)
    }
}
