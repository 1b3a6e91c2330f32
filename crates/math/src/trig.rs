//! `sin`, `cos`, `sin_cos` and `tan`: Cody–Waite reduction by π/2 with a three-part constant,
//! fdlibm's minimax kernels on [−π/4, π/4], and a quadrant select instead of a branch.

use crate::{ROUND, SIGN, select, two_prod, two_sum, xor_sign};

/// The largest |x| for which the reduction of [`sin`], [`cos`], [`sin_cos`] and [`tan`] is
/// exact: 2^20 · π/2 ≈ 1.647e6 (the quadrant index fits 20 bits, so its products with the 33-bit
/// parts of π/2 are exact).
///
/// Up to this bound the functions are within 2 ulp of `std` (measured: see `docs/math.md`), also
/// next to multiples of π/2. Beyond it, up to about 2^51 ≈ 2.2e15, the reduction is off by at
/// most about |x| · 2^−52, the rounding of `x` itself: the result is that of a neighbouring input
/// a few ulp of `x` away, so the absolute error grows like |x| · 2^−52 (for headings a few
/// thousand turns away from zero still below 1e−9 rad). Beyond 2^51 the result is unspecified
/// but finite, in [−1, 1] for `sin` and `cos`. Wrap large angles first (`wrap_to_two_pi`), or call
/// `f64::sin` when such inputs are expected.
pub const TRIG_EXACT_MAX: f64 = 1_048_576.0 * core::f64::consts::FRAC_PI_2;

/// 2/π rounded to 53 bits.
const INV_PIO2: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
/// The first 33 bits of π/2.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
/// The next 33 bits of π/2.
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
/// The next 33 bits of π/2.
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
/// π/2 − (`PIO2_1` + `PIO2_2` + `PIO2_3`) rounded to 53 bits.
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);

// sin(x) ≈ x + S1 x³ + ... + S6 x¹³ on [−π/4, π/4], relative error below 2^−58 (fdlibm).
const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);

// cos(x) ≈ 1 − x²/2 + C1 x⁴ + ... + C6 x¹⁴ on [−π/4, π/4], error below 2^−58 (fdlibm).
const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);

/// `a = |x|` (or NaN) reduced to `hi + lo ≈ a − n·π/2` with |hi| ≤ π/4 (slightly more at the
/// rounding boundary), and the quadrant `n mod 4` in the low two bits of the returned integer.
#[inline(always)]
pub(crate) fn reduce(a: f64) -> (f64, f64, u64) {
    let t = a * INV_PIO2 + ROUND;
    let quadrant = t.to_bits();
    let n = t - ROUND;
    // Exact for n < 2^20 (33-bit parts times a 20-bit integer, and Sterbenz's lemma for the
    // first subtraction); the two-sums keep the rounding errors of the next two subtractions,
    // which matter when `a` is close to a multiple of π/2.
    let r0 = a - n * PIO2_1;
    let (s1, e1) = two_sum(r0, -(n * PIO2_2));
    let (s2, e2) = two_sum(s1, -(n * PIO2_3));
    let tail = (e1 + e2) - n * PIO2_3T;
    let hi = s2 + tail;
    let lo = (s2 - hi) + tail;
    // Only inputs beyond 2^51 (where the rounding trick no longer gives an integer n) reach the
    // clamps; they keep those results finite and bounded. NaN passes through.
    let hi = select(hi > 2.0, 2.0, select(hi < -2.0, -2.0, hi));
    let lo = select(lo > 1e-12, 1e-12, select(lo < -1e-12, -1e-12, lo));
    (hi, lo, quadrant)
}

/// sin(x + y) = x − p for |x| ≤ π/4 and a tail |y| ≤ ulp(x); returns `p` (fdlibm's kernel).
#[inline(always)]
pub(crate) fn sin_kernel(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    (z * (0.5 * y - v * r) - y) - v * S1
}

/// cos(x + y) = w + t for |x| ≤ π/4 and a tail |y| ≤ ulp(x); returns `(w, t)` (fdlibm's
/// kernel; `w + t` is the rounded cosine, `t` a correction far below ulp(w) + (1 − w)).
#[inline(always)]
pub(crate) fn cos_kernel(x: f64, y: f64) -> (f64, f64) {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    (w, ((1.0 - w) - hz) + (z * r - x * y))
}

/// Sine of `x` (radians), within 2 ulp of `f64::sin` for |x| ≤ [`TRIG_EXACT_MAX`].
///
/// Branch-free: both kernels are evaluated and the quadrant selects one. `sin(−0) = −0`,
/// `sin(±∞) = NaN`, `sin(NaN) = NaN`. For |x| beyond [`TRIG_EXACT_MAX`] see that constant.
///
/// ```
/// let x = 0.7;
/// assert!((kinetics2d_math::sin(x) - x.sin()).abs() <= f64::EPSILON);
/// assert!(kinetics2d_math::sin(-0.0).is_sign_negative());
/// ```
#[inline(always)]
#[must_use]
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}

/// Cosine of `x` (radians), within 2 ulp of `f64::cos` for |x| ≤ [`TRIG_EXACT_MAX`].
///
/// Branch-free like [`sin`]. `cos(±0) = 1`, `cos(±∞) = NaN`, `cos(NaN) = NaN`.
///
/// ```
/// assert_eq!(kinetics2d_math::cos(0.0), 1.0);
/// assert!((kinetics2d_math::cos(2.0) - 2.0_f64.cos()).abs() <= f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

/// `(sin x, cos x)` with one reduction; each component is bit-identical to [`sin`] and [`cos`]
/// and within 2 ulp of `std` for |x| ≤ [`TRIG_EXACT_MAX`].
///
/// ```
/// let (s, c) = kinetics2d_math::sin_cos(1.0);
/// assert!((s - 1.0_f64.sin()).abs() <= f64::EPSILON && (c - 1.0_f64.cos()).abs() <= f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let sign = x.to_bits() & SIGN;
    let (hi, lo, q) = reduce(x.abs());
    let s = hi - sin_kernel(hi, lo);
    let (cw, ct) = cos_kernel(hi, lo);
    let c = cw + ct;
    let odd = q & 1 != 0;
    // sin: q = 0: s, 1: c, 2: −s, 3: −c.  cos: q = 0: c, 1: −s, 2: −c, 3: s.
    let sv = select(odd, c, s);
    let cv = select(odd, s, c);
    let sin_sign = ((q & 2) << 62) ^ sign;
    let cos_sign = (q.wrapping_add(1) & 2) << 62;
    (xor_sign(sv, sin_sign), xor_sign(cv, cos_sign))
}

/// The largest |x| for which [`sin_cos_small`] is [`sin_cos`] bit for bit: 0.78 rad, just
/// below π/4 (where the reduction's quadrant index is still 0 for every input).
pub const SMALL_ANGLE_MAX: f64 = 0.78;

/// `(sin x, cos x)` for a small angle, without the argument reduction: for
/// |x| ≤ [`SMALL_ANGLE_MAX`] (and NaN) it returns exactly the bits of [`sin_cos`], in about a
/// third of the instructions. Beyond that bound the result is meaningless (it may be
/// non-finite): the caller checks the bound (branch-free, so it vectorizes like [`sin_cos`]).
///
/// It serves angle increments within an integration step (see [`Rotor`](crate::Rotor)).
///
/// ```
/// use kinetics2d_math::{sin_cos, sin_cos_small};
/// for x in [0.0, -0.0, 1e-300, 0.004, -0.3, 0.78] {
///     let (a, b) = (sin_cos_small(x), sin_cos(x));
///     assert_eq!((a.0.to_bits(), a.1.to_bits()), (b.0.to_bits(), b.1.to_bits()));
/// }
/// ```
#[inline(always)]
#[must_use]
pub fn sin_cos_small(x: f64) -> (f64, f64) {
    // `sin_cos` with the quadrant 0 and the reduction's exact result (|x|, +0) written out.
    let sign = x.to_bits() & SIGN;
    let a = x.abs();
    let s = a - sin_kernel(a, 0.0);
    let (cw, ct) = cos_kernel(a, 0.0);
    (xor_sign(s, sign), cw + ct)
}

/// Tangent of `x` (radians), within 2 ulp of `f64::tan` for |x| ≤ [`TRIG_EXACT_MAX`], also next
/// to the poles.
///
/// The sine and cosine kernels' unrounded parts are divided in double-double arithmetic (Dekker's
/// product, no FMA), so the quotient is rounded once. `tan(−0) = −0`, `tan(±∞) = NaN`. Beyond
/// [`TRIG_EXACT_MAX`] see that constant (past 2^51 the result is unspecified and may be ±∞).
///
/// ```
/// let x = 1.2; // a large steering angle
/// assert!((kinetics2d_math::tan(x) - x.tan()).abs() <= 2.0 * 2.0 * f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn tan(x: f64) -> f64 {
    let sign = x.to_bits() & SIGN;
    let (hi, lo, q) = reduce(x.abs());
    let (sh, sl) = (hi, -sin_kernel(hi, lo));
    let (ch, cl) = cos_kernel(hi, lo);
    let odd = q & 1 != 0;
    // Even quadrants: sin/cos; odd quadrants: −cos/sin.
    let (nh, nl) = (select(odd, ch, sh), select(odd, cl, sl));
    let (dh, dl) = (select(odd, sh, ch), select(odd, sl, cl));
    // Normalize numerator and denominator (|low| ≤ 0.1·|high| here, so fast two-sum is exact).
    let n = nh + nl;
    let nl = (nh - n) + nl;
    let d = dh + dl;
    let dl = (dh - d) + dl;
    let q1 = n / d;
    let (p, pe) = two_prod(q1, d);
    let rem = ((n - p) - pe) + (nl - q1 * dl);
    let t = q1 + rem / d;
    xor_sign(t, ((q & 1) << 63) ^ sign)
}
