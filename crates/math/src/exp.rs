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

/// tanh(a) ≈ a + a·z·(P0 + P1 z + ... + P17 z¹⁷), z = a², on 0 ≤ a ≤ 1: the Chebyshev
/// interpolant of (tanh(√z)/√z − 1)/z at 18 nodes (computed for this crate with 110-digit
/// decimal arithmetic), relative error below 2^−56 after rounding the coefficients.
const TANH_P: [f64; 18] = [
    f64::from_bits(0xBFD5_5555_5555_5555), // -0.3333333333333333
    f64::from_bits(0x3FC1_1111_1111_1110), // 0.1333333333333333
    f64::from_bits(0xBFAB_A1BA_1BA1_B8C3), // -0.05396825396825158
    f64::from_bits(0x3F96_64F4_882B_9D51), // 0.021869488536052476
    f64::from_bits(0xBF82_26E3_55D2_40FA), // -0.008863235527571057
    f64::from_bits(0x3F6D_6D3D_09A5_8B38), // 0.0035921280042869007
    f64::from_bits(0xBF57_DA35_F384_5119), // -0.00145583408999978
    f64::from_bits(0x3F43_557E_29B0_35B5), // 0.0005900255231396286
    f64::from_bits(0xBF2F_578A_0233_6539), // -0.00023912009883168288
    f64::from_bits(0x3F19_65C1_C0A7_A029), // 9.688372680438706e-05
    f64::from_bits(0xBF04_8C83_5D08_EB0B), // -3.9193877118445524e-05
    f64::from_bits(0x3EF0_82BA_0683_6CB0), // 1.5745783827775153e-05
    f64::from_bits(0xBED9_E8B9_D822_61BA), // -6.177207412382354e-06
    f64::from_bits(0x3EC3_1A43_3450_0A8E), // 2.2772059389286955e-06
    f64::from_bits(0xBEA8_BD6F_5C8D_AD4C), // -7.373088744938371e-07
    f64::from_bits(0x3E89_7237_D2C0_0D33), // 1.8958869796312845e-07
    f64::from_bits(0xBE61_D780_E216_E2D0), // -3.323296150374837e-08
    f64::from_bits(0x3E28_E4DA_3A2A_A99A), // 2.8980377692517546e-09
];

/// 2^k for an integer k in [−1022, 1023], built from the exponent bits.
#[inline(always)]
fn pow2(k: i64) -> f64 {
    // Out-of-range k (only in lanes whose value is not selected) wraps harmlessly.
    #[allow(clippy::cast_sign_loss)] // the bits are masked to the exponent field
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
    expm1_inline(x)
}

/// [`expm1`], always inlined: [`tanh`] and the slice loops need it inline to vectorize.
#[inline(always)]
fn expm1_inline(x: f64) -> f64 {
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

/// Hyperbolic tangent of `x`, within 2 ulp of `f64::tanh` for every f64.
///
/// |x| < 1: an odd polynomial of degree 35 (within 1 ulp of the true value; glibc's `tanh`,
/// which `std` calls on Linux, is itself up to about 1.6 ulp off there); 1 ≤ |x|: fdlibm's
/// `1 − 2/(t + 2)` with `t = expm1(2|x|)`, saturating at exactly ±1 from |x| ≈ 19 on.
/// Branch-free: both are computed and one selected. `tanh(−0) = −0`, `tanh(±∞) = ±1`,
/// `tanh(NaN) = NaN`.
///
/// ```
/// assert_eq!(kinetics2d_math::tanh(30.0), 1.0);
/// assert!((kinetics2d_math::tanh(0.4) - 0.4_f64.tanh()).abs() <= 2.0 * f64::EPSILON);
/// ```
#[inline(always)]
#[must_use]
pub fn tanh(x: f64) -> f64 {
    let a = x.abs();
    let z = a * a;
    let mut p = TANH_P[TANH_P.len() - 1];
    for &c in TANH_P[..TANH_P.len() - 1].iter().rev() {
        p = p * z + c;
    }
    let small = a + a * (z * p);
    // 2|x| ≥ 44 gives exactly 1; clamping keeps expm1 away from its overflow. NaN passes.
    let t = expm1_inline(select(a > 22.0, 44.0, 2.0 * a));
    let large = 1.0 - 2.0 / (t + 2.0);
    xor_sign(select(a < 1.0, small, large), x.to_bits() & SIGN)
}
