//! `expm1` and `tanh`: fdlibm's `expm1` (reduction by ln 2 with a correction term, a rational
//! kernel in r², and seven ways of scaling back by 2^k, all computed and one selected) and
//! fdlibm's `tanh` on top of it.

use crate::{ROUND, SIGN, select, xor_sign};

const LN2_HI: f64 = f64::from_bits(0x3FE6_2E42_FEE0_0000);
const LN2_LO: f64 = f64::from_bits(0x3DEA_39EF_3579_3C76);
const INV_LN2: f64 = f64::from_bits(0x3FF7_1547_652B_82FE);
/// The largest x whose `expm1` is finite.
const O_THRESHOLD: f64 = f64::from_bits(0x4086_2E42_FEFA_39EF);
/// Below this, `expm1(x)` rounds to −1 (e^x < 2^−54).
const LOW_CLAMP: f64 = -60.0;
// R1(z) ≈ 1 + Q1 z + ... + Q5 z⁵ for z = r²/2, error below 2^−61 on |r| ≤ ln2/2 (fdlibm).
const Q1: f64 = f64::from_bits(0xBFA1_1111_1111_10F4);
const Q2: f64 = f64::from_bits(0x3F5A_01A0_19FE_5585);
const Q3: f64 = f64::from_bits(0xBF14_CE19_9EAA_DBB7);
const Q4: f64 = f64::from_bits(0x3ED0_CFCA_86E6_5239);
const Q5: f64 = f64::from_bits(0xBE8A_FDB7_6E09_C32D);

/// 2^k for an integer k in [−1022, 1023], built from the exponent bits.
#[inline(always)]
fn pow2(k: i64) -> f64 {
    // Out-of-range k (only in lanes whose value is not selected) wraps harmlessly.
    f64::from_bits(((k.wrapping_add(1023) as u64) & 0x7FF) << 52)
}

/// `e^x − 1`, within 2 ulp of `f64::exp_m1` for every f64 (fdlibm's algorithm, < 1 ulp).
///
/// Accurate near 0, where `x.exp() - 1.0` cancels. Branch-free. `expm1(−0) = −0`,
/// `expm1(+∞) = +∞`, `expm1(−∞) = −1`, overflow to +∞ above about 709.78, NaN gives NaN.
///
/// ```
/// let x = 1e-10;
/// assert!((kinetics2d_math::expm1(x) - x.exp_m1()).abs() <= 2.0 * f64::EPSILON * x);
/// assert_eq!(kinetics2d_math::expm1(f64::NEG_INFINITY), -1.0);
/// ```
#[inline]
#[must_use]
pub fn expm1(x: f64) -> f64 {
    // Below −60 the result is −1 whatever x is; clamping keeps 2^k normal. NaN passes.
    let xc = select(x < LOW_CLAMP, LOW_CLAMP, x);
    let t = xc * INV_LN2 + ROUND;
    #[allow(clippy::cast_possible_wrap)] // both bit patterns are below 2^63
    let k = t.to_bits() as i64 - ROUND.to_bits() as i64;
    let kf = t - ROUND;
    // x = k ln2 + r + c; k·LN2_HI is exact (32-bit constant, |k| ≤ 1024).
    let hi = xc - kf * LN2_HI;
    let lo = kf * LN2_LO;
    let r = hi - lo;
    let c = (hi - r) - lo;
    // expm1(r) = r − e with fdlibm's rational kernel.
    let hfx = 0.5 * r;
    let hxs = r * hfx;
    let r1 = 1.0 + hxs * (Q1 + hxs * (Q2 + hxs * (Q3 + hxs * (Q4 + hxs * Q5))));
    let t3 = 3.0 - r1 * hfx;
    let e = hxs * ((r1 - t3) / (6.0 - r * t3));
    let e = (r * (e - c) - c) - hxs;
    // Scale back: every case of fdlibm, computed, then the one for k selected.
    // 2^k as 2^(k−1)·2 so that k = 1024 (x just below the overflow threshold) works.
    let twopkm1 = pow2(k - 1);
    let v0 = r - e;
    let vm1 = 0.5 * (r - e) - 0.5;
    let v1 = select(r < -0.25, -2.0 * (e - (r + 0.5)), 1.0 + 2.0 * (r - e));
    let vfar = (1.0 - (e - r)) * twopkm1 * 2.0 - 1.0;
    let two_mk = pow2(-k);
    let vmid = ((1.0 - two_mk) - (e - r)) * twopkm1 * 2.0;
    let vhigh = ((r - (e + two_mk)) + 1.0) * twopkm1 * 2.0;
    let v = select(
        k == 0,
        v0,
        select(
            k == -1,
            vm1,
            select(
                k == 1,
                v1,
                select(k <= -2 || k > 56, vfar, select(k < 20, vmid, vhigh)),
            ),
        ),
    );
    select(x > O_THRESHOLD, f64::INFINITY, v)
}

/// Hyperbolic tangent of `x`, within 2 ulp of `f64::tanh` for every f64 (fdlibm's formulas).
///
/// |x| < 1: `−t/(t + 2)` with `t = expm1(−2|x|)`; 1 ≤ |x|: `1 − 2/(t + 2)` with
/// `t = expm1(2|x|)`, saturating at exactly ±1 from |x| ≈ 19 on. Branch-free: one `expm1`,
/// the formula selected. `tanh(−0) = −0`, `tanh(±∞) = ±1`, `tanh(NaN) = NaN`.
///
/// ```
/// assert_eq!(kinetics2d_math::tanh(30.0), 1.0);
/// assert!((kinetics2d_math::tanh(0.4) - 0.4_f64.tanh()).abs() <= 2.0 * f64::EPSILON);
/// ```
#[inline]
#[must_use]
pub fn tanh(x: f64) -> f64 {
    let a = x.abs();
    let big = a >= 1.0;
    // 2|x| ≥ 44 gives exactly 1 either way; clamping keeps expm1 away from its overflow.
    let arg = select(big, select(a > 22.0, 44.0, 2.0 * a), -2.0 * a);
    let t = expm1(arg);
    let z = select(big, 1.0 - 2.0 / (t + 2.0), -t / (t + 2.0));
    xor_sign(z, x.to_bits() & SIGN)
}
