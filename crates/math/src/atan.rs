//! `atan` and `atan2`: fdlibm's reduction to |t| ≤ 7/16 by four breakpoints (atan ½, 1, 3/2,
//! ∞), evaluated for every lane with selects instead of branches, and an odd minimax polynomial.

use crate::{SIGN, select, two_prod, two_sum, xor_sign};

/// atan(½), atan(1), atan(3/2), atan(∞) = π/2: high parts.
const ATAN_HI: [f64; 4] = [
    f64::from_bits(0x3FDD_AC67_0561_BB4F),
    f64::from_bits(0x3FE9_21FB_5444_2D18),
    f64::from_bits(0x3FEF_730B_D281_F69B),
    f64::from_bits(0x3FF9_21FB_5444_2D18),
];
/// The low parts (the value minus the high part, rounded).
const ATAN_LO: [f64; 4] = [
    f64::from_bits(0x3C7A_2B7F_222F_65E2),
    f64::from_bits(0x3C81_A626_3314_5C07),
    f64::from_bits(0x3C70_0788_7AF0_CBBD),
    f64::from_bits(0x3C91_A626_3314_5C07),
];
/// atan(t) ≈ t − t·(T0 t² + T1 t⁴ + ... + T10 t²²) on |t| ≤ 7/16 (fdlibm).
const T: [f64; 11] = [
    f64::from_bits(0x3FD5_5555_5555_550D),
    f64::from_bits(0xBFC9_9999_9998_EBC4),
    f64::from_bits(0x3FC2_4924_9200_83FF),
    f64::from_bits(0xBFBC_71C6_FE23_1671),
    f64::from_bits(0x3FB7_45CD_C54C_206E),
    f64::from_bits(0xBFB3_B0F2_AF74_9A6D),
    f64::from_bits(0x3FB1_0D66_A0D0_3D51),
    f64::from_bits(0xBFAD_DE2D_52DE_FD9A),
    f64::from_bits(0x3FA9_7B4B_2476_0DEB),
    f64::from_bits(0xBFA2_B444_2C6A_6C2F),
    f64::from_bits(0x3F90_AD3A_E322_DA11),
];
/// π rounded to 53 bits, and π minus that.
const PI_HI: f64 = f64::from_bits(0x4009_21FB_5444_2D18);
const PI_LO: f64 = f64::from_bits(0x3CA1_A626_3314_5C07);

/// fdlibm's reduction of `a ≥ 0` (or NaN) for the arctangent: `(num, den, hi, lo)` with
/// atan(a) = atan(num/den) + hi + lo, |num/den| ≤ 7/16, selected branch-free.
#[inline(always)]
fn reduce_atan(a: f64) -> (f64, f64, f64, f64) {
    let b0 = a >= 0.4375;
    let b1 = a >= 0.6875;
    let b2 = a >= 1.1875;
    let b3 = a >= 2.4375;
    // The reduced argument t = (a − c)/(1 + c·a) in fdlibm's exact forms: 2a − 1 and a − 1,
    // a − 1.5 are exact on their intervals.
    let num = select(
        b3,
        -1.0,
        select(
            b2,
            a - 1.5,
            select(b1, a - 1.0, select(b0, 2.0 * a - 1.0, a)),
        ),
    );
    let den = select(
        b3,
        a,
        select(
            b2,
            1.0 + 1.5 * a,
            select(b1, a + 1.0, select(b0, 2.0 + a, 1.0)),
        ),
    );
    let hi = select(
        b3,
        ATAN_HI[3],
        select(
            b2,
            ATAN_HI[2],
            select(b1, ATAN_HI[1], select(b0, ATAN_HI[0], 0.0)),
        ),
    );
    let lo = select(
        b3,
        ATAN_LO[3],
        select(
            b2,
            ATAN_LO[2],
            select(b1, ATAN_LO[1], select(b0, ATAN_LO[0], 0.0)),
        ),
    );
    (num, den, hi, lo)
}

/// [`reduce_atan`] with branches, and its quotient: `(num/den, hi, lo)` for every input (NaN
/// takes the last arm, as it fails every comparison there); on that arm, |a| < 7/16, the
/// branch-free form divides by 1, which is exact and is skipped here.
#[inline(always)]
pub(crate) fn reduce_atan_branching(a: f64) -> (f64, f64, f64) {
    if a >= 2.4375 {
        (-1.0 / a, ATAN_HI[3], ATAN_LO[3])
    } else if a >= 1.1875 {
        ((a - 1.5) / (1.0 + 1.5 * a), ATAN_HI[2], ATAN_LO[2])
    } else if a >= 0.6875 {
        ((a - 1.0) / (a + 1.0), ATAN_HI[1], ATAN_LO[1])
    } else if a >= 0.4375 {
        ((2.0 * a - 1.0) / (2.0 + a), ATAN_HI[0], ATAN_LO[0])
    } else {
        (a, 0.0, 0.0)
    }
}

/// The arctangent's polynomial on the reduced argument `t`: atan(t) + hi + lo + extra = h − l,
/// returns `(h, l)` with `h = hi`.
#[inline(always)]
pub(crate) fn atan_poly(t: f64, hi: f64, lo: f64, extra: f64) -> (f64, f64) {
    let z = t * t;
    let w = z * z;
    let s1 = z * (T[0] + w * (T[2] + w * (T[4] + w * (T[6] + w * (T[8] + w * T[10])))));
    let s2 = w * (T[1] + w * (T[3] + w * (T[5] + w * (T[7] + w * T[9]))));
    (hi, (t * (s1 + s2) - (lo + extra)) - t)
}

/// atan(a + extra) = h − l for `a ≥ 0` (or NaN) and a tiny correction `extra` already divided by
/// 1 + a²; returns `(h, l)` with `h` one of the table's high parts (or 0).
#[inline(always)]
fn atan_parts(a: f64, extra: f64) -> (f64, f64) {
    let (num, den, hi, lo) = reduce_atan(a);
    atan_poly(num / den, hi, lo, extra)
}

/// The arctangent's short path: |x| below this takes no reduction (fdlibm's first interval).
pub(crate) const ATAN_SMALL: f64 = 0.4375;

/// [`atan`] for |x| < [`ATAN_SMALL`] (meaningless beyond): the polynomial alone, exactly the
/// operations [`atan`] and [`crate::scalar::atan`] perform there (the reduction divides by 1
/// and adds zeros), so the same bits.
#[inline(always)]
pub(crate) fn atan_small(x: f64) -> f64 {
    let (h, l) = atan_poly(x.abs(), 0.0, 0.0, 0.0);
    xor_sign(h - l, x.to_bits() & SIGN)
}

/// Arctangent of `x` in radians, in [−π/2, π/2], within 2 ulp of `f64::atan` for every f64.
///
/// Branch-free: the breakpoint constants are selected per input. `atan(−0) = −0`,
/// `atan(±∞) = ±π/2`, `atan(NaN) = NaN`.
///
/// ```
/// use core::f64::consts::FRAC_PI_2;
/// assert_eq!(kinetics2d_math::atan(f64::INFINITY), FRAC_PI_2);
/// assert!((kinetics2d_math::atan(0.3) - 0.3_f64.atan()).abs() <= f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn atan(x: f64) -> f64 {
    let (h, l) = atan_parts(x.abs(), 0.0);
    xor_sign(h - l, x.to_bits() & SIGN)
}

/// The angle of the point `(x, y)` in radians, in [−π, π], within 2 ulp of `f64::atan2` for
/// every pair of f64.
///
/// The quotient |y|/|x| is carried in double-double (its rounding error enters the arctangent as
/// a first-order correction), and π − atan for `x < 0` is formed with a two-sum, so the result
/// is rounded essentially once. Special values follow `std` (IEEE 754): `atan2(±0, +0) = ±0`,
/// `atan2(±0, −0) = ±π`, `atan2(±∞, ±∞) = ±π/4` or `±3π/4`, `atan2(y, ±0) = ±π/2` for `y ≠ 0`,
/// NaN in either argument gives NaN.
///
/// ```
/// use core::f64::consts::PI;
/// assert_eq!(kinetics2d_math::atan2(0.0, -0.0), PI);
/// assert!((kinetics2d_math::atan2(-1.0, -2.0) - (-1.0_f64).atan2(-2.0)).abs() <= 4.0 * f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn atan2(y: f64, x: f64) -> f64 {
    atan2_with(y, x, atan_parts)
}

/// [`atan2`] with the arctangent of its reduced quotient computed by `parts` ([`atan_parts`], or
/// the same values with branches for [`crate::scalar::atan2`]).
#[inline(always)]
pub(crate) fn atan2_with(y: f64, x: f64, parts: impl Fn(f64, f64) -> (f64, f64)) -> f64 {
    let ax = x.abs();
    let ay = y.abs();
    let t = ay / ax;
    // 0/0 and ∞/∞ are the only quotients that are NaN without a NaN input.
    let t = select(ay == 0.0 && ax == 0.0, 0.0, t);
    let t = select(ay == f64::INFINITY && ax == f64::INFINITY, 1.0, t);
    // The rounding error of the quotient, exact via Dekker's product; zero where it is not
    // finite (t = 0 or ∞, overflow in the split): there the correction is far below an ulp.
    let (p, pe) = two_prod(t, ax);
    let delta = ((ay - p) - pe) / ax / (1.0 + t * t);
    let delta = select(delta.is_finite(), delta, 0.0);
    let (h, l) = parts(t, delta);
    let (z, ze) = two_sum(h, -l);
    // x < 0 (sign bit, so −0 counts): π − z, with z's error and π's low part added once.
    let (d, de) = two_sum(PI_HI, -z);
    let left = d + ((de + PI_LO) - ze);
    let r = select(x.is_sign_negative(), left, z);
    xor_sign(r, y.to_bits() & SIGN)
}
