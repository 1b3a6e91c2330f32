//! [`atan_table`]: [`atan`](crate::atan) bit for bit, with the breakpoint constants loaded from
//! small tables by an index instead of selected, for scalar code.
//!
//! [`atan`](crate::atan) selects its reduction (numerator, denominator and the high and low
//! parts of the breakpoint's arctangent) among five intervals with sixteen value selects, which
//! vectorize but cost about three instructions each in scalar code. Here the interval index
//! `k = [a ≥ 7/16] + [a ≥ 11/16] + [a ≥ 19/16] + [a ≥ 39/16]` picks the constants from tables,
//! and fdlibm's reduced arguments are written as `num = A_k a + B_k`, `den = C_k a + D_k` with
//! `A_k, C_k ∈ {0, 1, 1.5, 2}`: every product is exact and every sum is the operation fdlibm
//! performs (`2a − 1`, `2 + a`, `a − 1`, `a + 1`, `a − 1.5`, `1 + 1.5a`, `−1`, `a`), so the
//! result has exactly the bits of [`atan`](crate::atan) for every input (also tested on
//! millions of inputs and the special values in `tests/atan_table.rs`). A scalar step can use
//! it and a vectorized lane loop [`atan`](crate::atan), and both give the same bits.

use crate::atan::{ATAN_HI, ATAN_LO, T};
use crate::{SIGN, xor_sign};

/// `A_k` of `num = A_k a + B_k` per interval (`a`, `2a − 1`, `a − 1`, `a − 1.5`, `−1`).
const NUM_A: [f64; 5] = [1.0, 2.0, 1.0, 1.0, 0.0];
/// `B_k` of the numerator.
const NUM_B: [f64; 5] = [0.0, -1.0, -1.0, -1.5, -1.0];
/// `C_k` of `den = C_k a + D_k` per interval (`1`, `2 + a`, `a + 1`, `1 + 1.5a`, `a`).
const DEN_C: [f64; 5] = [0.0, 1.0, 1.0, 1.5, 1.0];
/// `D_k` of the denominator.
const DEN_D: [f64; 5] = [1.0, 2.0, 1.0, 1.0, 0.0];
/// The arctangent of the interval's breakpoint, high parts (0 for the first interval).
const HI: [f64; 5] = [0.0, ATAN_HI[0], ATAN_HI[1], ATAN_HI[2], ATAN_HI[3]];
/// The low parts.
const LO: [f64; 5] = [0.0, ATAN_LO[0], ATAN_LO[1], ATAN_LO[2], ATAN_LO[3]];

/// Arctangent of `x` in radians, bit for bit [`atan`](crate::atan) (within 2 ulp of
/// `f64::atan` for every f64), cheaper in scalar code; in a loop meant to vectorize use
/// [`atan`](crate::atan) (the tables would become gathers).
///
/// ```
/// for x in [0.0, -0.3, 0.5, 1.0, 2.0, -7.5, 1e300, f64::INFINITY] {
///     assert_eq!(kinetics2d_math::atan_table(x).to_bits(), kinetics2d_math::atan(x).to_bits());
/// }
/// assert!(kinetics2d_math::atan_table(f64::NAN).is_nan());
/// ```
#[inline]
#[must_use]
pub fn atan_table(x: f64) -> f64 {
    let a = x.abs();
    let k = usize::from(a >= 0.4375)
        + usize::from(a >= 0.6875)
        + usize::from(a >= 1.1875)
        + usize::from(a >= 2.4375);
    // The numerator's `A_k a` must be 0 for a = ∞ in the last interval: clamp to f64::MAX
    // (which changes nothing else: only the last interval reaches it, where A_k = 0). NaN
    // (k = 0) still reaches the denominator.
    let a_num = if a < f64::MAX { a } else { f64::MAX };
    let num = NUM_A[k] * a_num + NUM_B[k];
    let den = DEN_C[k] * a + DEN_D[k];
    let (hi, lo) = (HI[k], LO[k]);
    let t = num / den;
    let z = t * t;
    let w = z * z;
    let s1 = z * (T[0] + w * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * T[10])))));
    let s2 = w * (T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * T[9]))));
    let l = (t * (s1 + s2) - lo) - t;
    xor_sign(hi - l, x.to_bits() & SIGN)
}
