//! The Pacejka Magic Formula as `CommonRoad` implements it (`vehiclemodels/utils/tire_model.py`,
//! 3.0.2; document "CommonRoad: Vehicle Models 2020a" §9.3).
//!
//! Turn slip is neglected and all scaling factors λ are 1, as in `CommonRoad`. The four formulas
//! are written in `CommonRoad`'s order of operations, so that they agree with it to rounding
//! (the tests check 1800 evaluations to 1e-12 relative). Two of `CommonRoad`'s quirks are kept on
//! purpose, because the reference data has them: the vertical shift `S_vx` of the pure
//! longitudinal force is added inside the sine, and the combined-slip functions receive the slip
//! `s` (not `κ = −s`).
//!
//! The public `formula_*` methods, [`TireModel::forces`] and [`TireModel::longitudinal_force`]
//! are `CommonRoad`'s formulas in its order of operations (the reference path). The methods a
//! vehicle model integrates with ([`TireModel::prepare`], [`TireModel::forces_prepared`],
//! [`TireModel::longitudinal_force_and_slope`] and their `_pair` forms for both axles) evaluate
//! the same formulas, equal to rounding, for speed: slip-only parts computed once, `cos(atan x)`
//! as a square root, and the Magic Formula shapes of both tires (independent chains of `atan`,
//! `atan`, `sin`/`cos`) written side by side so that the processor overlaps them.
//!
//! Their `atan`, `sin` and `cos` are `kinetics2d-math`'s branching scalar forms
//! ([`kinetics2d_math::scalar`], bit-identical to its branch-free kernels and within 2 ulp of
//! `std`), not `std`'s libm calls: they take about 15 % fewer instructions per drift step than
//! glibc's (which also save and restore the floating-point environment on every call), and make
//! the results independent of the platform's libm. The branch-free kernels themselves were
//! measured slower here (December 2026: 1.3–1.7x the drift step with libm); the branching forms
//! skip the selects and the unused polynomial (see `docs/performance.md`).
use kinetics2d_math::scalar;
use kinetics2d_state::{Result, check_finite};

use crate::{PreparedSlip, TireForces, TireModel};

/// Coefficients of the Magic Formula (`CommonRoad`'s names). `Default` is `CommonRoad`'s
/// `parameters_tire.yaml`, the one set all its vehicles share. Coefficients are dimensionless
/// unless a unit is given.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct PacejkaParams {
    /// `p_cx1`: shape factor `C_x` of the pure longitudinal force; default 1.6411 (`CommonRoad`).
    pub p_cx1: f64,
    /// `p_dx1`: peak friction `μ_x` at zero camber (longitudinal); default 1.1739 (`CommonRoad`).
    pub p_dx1: f64,
    /// `p_dx3`: camber dependence of `μ_x`, 1/rad²; default 0.0 (`CommonRoad`).
    pub p_dx3: f64,
    /// `p_ex1`: curvature factor `E_x`; default 0.46403 (`CommonRoad`).
    pub p_ex1: f64,
    /// `p_kx1`: longitudinal slip stiffness per unit load `K_x/F_z`; default 22.303 (`CommonRoad`).
    pub p_kx1: f64,
    /// `p_hx1`: horizontal shift `S_hx` of the slip; default 0.0012297 (`CommonRoad`).
    pub p_hx1: f64,
    /// `p_vx1`: vertical shift per unit load, `S_vx = F_z p_vx1` (added inside the sine, as `CommonRoad` does), 1/N; default -8.8098e-06 (`CommonRoad`).
    pub p_vx1: f64,
    /// `r_bx1`: combined slip: stiffness factor of `B_xα`; default 13.276 (`CommonRoad`).
    pub r_bx1: f64,
    /// `r_bx2`: combined slip: slip dependence of `B_xα`; default -13.778 (`CommonRoad`).
    pub r_bx2: f64,
    /// `r_cx1`: combined slip: shape factor `C_xα` (tactics2d master swaps it with `r_ex1`); default 1.2568 (`CommonRoad`).
    pub r_cx1: f64,
    /// `r_ex1`: combined slip: curvature factor `E_xα` (tactics2d master swaps it with `r_cx1`); default 0.65225 (`CommonRoad`).
    pub r_ex1: f64,
    /// `r_hx1`: combined slip: horizontal shift `S_hxα` of the slip angle, rad; default 0.0050722 (`CommonRoad`).
    pub r_hx1: f64,
    /// `p_cy1`: shape factor `C_y` of the pure lateral force; default 1.3507 (`CommonRoad`).
    pub p_cy1: f64,
    /// `p_dy1`: peak friction `μ_y` at zero camber (lateral); default 1.0489 (`CommonRoad`).
    pub p_dy1: f64,
    /// `p_dy3`: camber dependence of `μ_y`, 1/rad²; default -2.8821 (`CommonRoad`).
    pub p_dy3: f64,
    /// `p_ey1`: curvature factor `E_y`; default -0.0074722 (`CommonRoad`).
    pub p_ey1: f64,
    /// `p_ky1`: cornering stiffness per unit load `K_y/F_z`, 1/rad (negative: `F_y` opposes α); default -21.92 (`CommonRoad`).
    pub p_ky1: f64,
    /// `p_hy1`: horizontal shift `S_hy` at non-zero camber, rad; default 0.0026747 (`CommonRoad`).
    pub p_hy1: f64,
    /// `p_hy3`: camber dependence of `S_hy`; default 0.031415 (`CommonRoad`).
    pub p_hy3: f64,
    /// `p_vy1`: vertical shift per unit load at non-zero camber; default 0.037318 (`CommonRoad`).
    pub p_vy1: f64,
    /// `p_vy3`: camber dependence of the vertical shift, 1/rad; default -0.32931 (`CommonRoad`).
    pub p_vy3: f64,
    /// `r_by1`: combined slip: stiffness factor of `B_yκ`; default 7.1433 (`CommonRoad`).
    pub r_by1: f64,
    /// `r_by2`: combined slip: slip-angle dependence of `B_yκ`; default 9.1916 (`CommonRoad`).
    pub r_by2: f64,
    /// `r_by3`: combined slip: slip-angle shift of `B_yκ`, rad; default -0.027856 (`CommonRoad`).
    pub r_by3: f64,
    /// `r_cy1`: combined slip: shape factor `C_yκ`; default 1.0719 (`CommonRoad`).
    pub r_cy1: f64,
    /// `r_ey1`: combined slip: curvature factor `E_yκ`; default -0.27572 (`CommonRoad`).
    pub r_ey1: f64,
    /// `r_hy1`: combined slip: horizontal shift `S_hyκ` of the slip; default 5.7448e-06 (`CommonRoad`).
    pub r_hy1: f64,
    /// `r_vy1`: combined slip: slip-induced lateral force per unit load, `D_vyκ`; default -0.027825 (`CommonRoad`).
    pub r_vy1: f64,
    /// `r_vy3`: combined slip: camber dependence of `D_vyκ`, 1/rad; default -0.27568 (`CommonRoad`).
    pub r_vy3: f64,
    /// `r_vy4`: combined slip: slip-angle dependence of `D_vyκ`, 1/rad; default 12.12 (`CommonRoad`).
    pub r_vy4: f64,
    /// `r_vy5`: combined slip: shape factor of `S_vyκ`; default 1.9 (`CommonRoad`).
    pub r_vy5: f64,
    /// `r_vy6`: combined slip: slip dependence of `S_vyκ`; default -10.704 (`CommonRoad`).
    pub r_vy6: f64,
}

impl Default for PacejkaParams {
    #[allow(clippy::unreadable_literal)]
    fn default() -> Self {
        Self {
            p_cx1: 1.6411,
            p_dx1: 1.1739,
            p_dx3: 0.0,
            p_ex1: 0.46403,
            p_kx1: 22.303,
            p_hx1: 0.0012297,
            p_vx1: -8.8098e-06,
            r_bx1: 13.276,
            r_bx2: -13.778,
            r_cx1: 1.2568,
            r_ex1: 0.65225,
            r_hx1: 0.0050722,
            p_cy1: 1.3507,
            p_dy1: 1.0489,
            p_dy3: -2.8821,
            p_ey1: -0.0074722,
            p_ky1: -21.92,
            p_hy1: 0.0026747,
            p_hy3: 0.031415,
            p_vy1: 0.037318,
            p_vy3: -0.32931,
            r_by1: 7.1433,
            r_by2: 9.1916,
            r_by3: -0.027856,
            r_cy1: 1.0719,
            r_ey1: -0.27572,
            r_hy1: 5.7448e-06,
            r_vy1: -0.027825,
            r_vy3: -0.27568,
            r_vy4: 12.12,
            r_vy5: 1.9,
            r_vy6: -10.704,
        }
    }
}

impl PacejkaParams {
    /// Checks that every coefficient is finite and that the peak factors and shape factors
    /// that divide (`p_cx1`, `p_dx1`, `p_cy1`, `p_dy1`) are not zero.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] or [`kinetics2d_state::Error::NotPositive`]
    /// naming the field (as `tire.<name>`).
    pub fn validate(&self) -> Result<()> {
        check_finite("tire.p_cx1", self.p_cx1)?;
        check_finite("tire.p_dx1", self.p_dx1)?;
        check_finite("tire.p_dx3", self.p_dx3)?;
        check_finite("tire.p_ex1", self.p_ex1)?;
        check_finite("tire.p_kx1", self.p_kx1)?;
        check_finite("tire.p_hx1", self.p_hx1)?;
        check_finite("tire.p_vx1", self.p_vx1)?;
        check_finite("tire.r_bx1", self.r_bx1)?;
        check_finite("tire.r_bx2", self.r_bx2)?;
        check_finite("tire.r_cx1", self.r_cx1)?;
        check_finite("tire.r_ex1", self.r_ex1)?;
        check_finite("tire.r_hx1", self.r_hx1)?;
        check_finite("tire.p_cy1", self.p_cy1)?;
        check_finite("tire.p_dy1", self.p_dy1)?;
        check_finite("tire.p_dy3", self.p_dy3)?;
        check_finite("tire.p_ey1", self.p_ey1)?;
        check_finite("tire.p_ky1", self.p_ky1)?;
        check_finite("tire.p_hy1", self.p_hy1)?;
        check_finite("tire.p_hy3", self.p_hy3)?;
        check_finite("tire.p_vy1", self.p_vy1)?;
        check_finite("tire.p_vy3", self.p_vy3)?;
        check_finite("tire.r_by1", self.r_by1)?;
        check_finite("tire.r_by2", self.r_by2)?;
        check_finite("tire.r_by3", self.r_by3)?;
        check_finite("tire.r_cy1", self.r_cy1)?;
        check_finite("tire.r_ey1", self.r_ey1)?;
        check_finite("tire.r_hy1", self.r_hy1)?;
        check_finite("tire.r_vy1", self.r_vy1)?;
        check_finite("tire.r_vy3", self.r_vy3)?;
        check_finite("tire.r_vy4", self.r_vy4)?;
        check_finite("tire.r_vy5", self.r_vy5)?;
        check_finite("tire.r_vy6", self.r_vy6)?;
        for (field, value) in [
            ("tire.p_cx1", self.p_cx1),
            ("tire.p_dx1", self.p_dx1),
            ("tire.p_cy1", self.p_cy1),
            ("tire.p_dy1", self.p_dy1),
        ] {
            if value == 0.0 {
                return Err(kinetics2d_state::Error::NotPositive { field, value });
            }
        }
        Ok(())
    }
}

/// `CommonRoad`'s sign function: `sign(0) = 0`.
#[inline]
fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// `cos(atan(x)) = 1/√(1 + x²)`, without the two calls.
#[inline]
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

/// `cos(shape(b, c, e, x))` for the combined-slip denominators, whose `x` is a tiny shift
/// (`r_hx1` 0.005, `r_hy1` 5.7e-6): where `|b x| < 1e-3` the two arctangents and the cosine are
/// their Taylor series (truncation below 1e-18 relative, i.e. exact to rounding), otherwise the
/// full shape.
#[inline]
fn cos_shape_small(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    if bx.abs() >= 1e-3 {
        return scalar::cos(shape(b, c, e, x));
    }
    let atan_small = |u: f64| {
        let u2 = u * u;
        u * (1.0 - u2 * (1.0 / 3.0 - u2 * (1.0 / 5.0)))
    };
    let chi = bx - e * (bx - atan_small(bx));
    // |chi| <= |bx| (1 + |e|): still small enough for the series unless e is huge.
    if chi.abs() >= 1e-3 {
        return scalar::cos(shape(b, c, e, x));
    }
    let y = c * atan_small(chi);
    let y2 = y * y;
    1.0 - y2 * (0.5 - y2 * (1.0 / 24.0))
}

/// The Magic Formula shape `C atan(B x − E (B x − atan(B x)))`.
#[inline]
fn shape(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    c * scalar::atan(bx - e * (bx - scalar::atan(bx)))
}

/// The Magic Formula shapes of `M` independent lanes `(b, c, e, x)`, step by step over the
/// lanes so that the chains (atan, then atan) of different lanes overlap in the processor:
/// returns `(b x, χ, ψ)` per lane with `χ = b x − e (b x − atan(b x))` and `ψ = c atan χ`,
/// every `ψ` bit for bit [`shape`].
#[inline]
fn shape_lanes<const M: usize>(
    b: [f64; M],
    c: [f64; M],
    e: [f64; M],
    x: [f64; M],
) -> ([f64; M], [f64; M], [f64; M]) {
    let bx: [f64; M] = core::array::from_fn(|i| b[i] * x[i]);
    let inner: [f64; M] = core::array::from_fn(|i| scalar::atan(bx[i]));
    let chi: [f64; M] = core::array::from_fn(|i| bx[i] - e[i] * (bx[i] - inner[i]));
    let outer: [f64; M] = core::array::from_fn(|i| scalar::atan(chi[i]));
    let psi: [f64; M] = core::array::from_fn(|i| c[i] * outer[i]);
    (bx, chi, psi)
}

/// `sin` (where `sine[i]`) or `cos` of [`shape`] for `M` independent lanes (see
/// [`shape_lanes`]); `sine` is a constant pattern, so the choice folds away.
#[inline]
fn shapes_sin_or_cos<const M: usize>(
    b: [f64; M],
    c: [f64; M],
    e: [f64; M],
    x: [f64; M],
    sine: [bool; M],
) -> [f64; M] {
    let (_, _, psi) = shape_lanes(b, c, e, x);
    core::array::from_fn(|i| {
        if sine[i] {
            scalar::sin(psi[i])
        } else {
            scalar::cos(psi[i])
        }
    })
}

/// The series of [`cos_shape_small`] and whether it applies (both of its conditions), for a
/// lane that has the full value computed anyway.
#[inline]
fn cos_shape_series(b: f64, c: f64, e: f64, x: f64) -> (bool, f64) {
    let bx = b * x;
    let atan_small = |u: f64| {
        let u2 = u * u;
        u * (1.0 - u2 * (1.0 / 3.0 - u2 * (1.0 / 5.0)))
    };
    let chi = bx - e * (bx - atan_small(bx));
    let y = c * atan_small(chi);
    let y2 = y * y;
    (
        bx.abs() < 1e-3 && chi.abs() < 1e-3,
        1.0 - y2 * (0.5 - y2 * (1.0 / 24.0)),
    )
}

/// The Pacejka Magic Formula tire of `CommonRoad` (pure and combined slip).
///
/// The four formulas are public methods named after `CommonRoad`'s functions, for users who need
/// the pure-slip forces; [`TireModel::forces`] composes them as `CommonRoad`'s STD does.
///
/// ```
/// use kinetics2d_tire::{MagicFormula, PacejkaParams};
/// let tire = MagicFormula::new(PacejkaParams::default()).unwrap();
/// let (fy, mu_y) = tire.formula_lateral(0.0, 0.0, 4000.0);
/// assert_eq!((fy, mu_y), (0.0, 1.0489));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(transparent))]
pub struct MagicFormula {
    /// The coefficients.
    pub params: PacejkaParams,
}

impl MagicFormula {
    /// A Magic Formula tire with `params`, validated.
    ///
    /// # Errors
    /// As [`PacejkaParams::validate`].
    pub fn new(params: PacejkaParams) -> Result<Self> {
        params.validate()?;
        Ok(Self { params })
    }

    /// Pure longitudinal force, N, for the slip `kappa` (`s = 1 − R ω / u`, negated inside as
    /// `CommonRoad` does), camber `gamma` (rad) and load `f_z` (N). `formula_longitudinal`.
    #[must_use]
    #[inline]
    pub fn formula_longitudinal(&self, kappa: f64, gamma: f64, f_z: f64) -> f64 {
        let p = &self.params;
        let kappa = -kappa;
        let s_hx = p.p_hx1;
        let s_vx = f_z * p.p_vx1;
        let kappa_x = kappa + s_hx;
        let mu_x = p.p_dx1 * (1.0 - p.p_dx3 * (gamma * gamma));
        let c_x = p.p_cx1;
        let d_x = mu_x * f_z;
        let e_x = p.p_ex1;
        let k_x = f_z * p.p_kx1;
        let b_x = k_x / (c_x * d_x);
        d_x * scalar::sin(shape(b_x, c_x, e_x, kappa_x) + s_vx)
    }

    /// Pure lateral force, N, and the lateral friction coefficient `μ_y`, for the slip angle
    /// `alpha` (rad), camber `gamma` (rad) and load `f_z` (N). `formula_lateral`.
    #[must_use]
    #[inline]
    pub fn formula_lateral(&self, alpha: f64, gamma: f64, f_z: f64) -> (f64, f64) {
        let p = &self.params;
        let sg = sign(gamma);
        let s_hy = sg * (p.p_hy1 + p.p_hy3 * gamma.abs());
        let s_vy = sg * f_z * (p.p_vy1 + p.p_vy3 * gamma.abs());
        let alpha_y = alpha + s_hy;
        let mu_y = p.p_dy1 * (1.0 - p.p_dy3 * (gamma * gamma));
        let c_y = p.p_cy1;
        let d_y = mu_y * f_z;
        let e_y = p.p_ey1;
        let k_y = f_z * p.p_ky1;
        let b_y = k_y / (c_y * d_y);
        let f_y = d_y * scalar::sin(shape(b_y, c_y, e_y, alpha_y)) + s_vy;
        (f_y, mu_y)
    }

    /// Longitudinal force under combined slip, N, from the slip `kappa` (`s`, not negated), the
    /// slip angle `alpha` (rad) and the pure-slip force `f0_x` (N).
    /// `formula_longitudinal_comb`.
    #[must_use]
    #[inline]
    pub fn formula_longitudinal_comb(&self, kappa: f64, alpha: f64, f0_x: f64) -> f64 {
        let p = &self.params;
        let s_hxalpha = p.r_hx1;
        let alpha_s = alpha + s_hxalpha;
        let b_xalpha = p.r_bx1 * scalar::cos(scalar::atan(p.r_bx2 * kappa));
        let c_xalpha = p.r_cx1;
        let e_xalpha = p.r_ex1;
        let d_xalpha = f0_x / scalar::cos(shape(b_xalpha, c_xalpha, e_xalpha, s_hxalpha));
        d_xalpha * scalar::cos(shape(b_xalpha, c_xalpha, e_xalpha, alpha_s))
    }

    /// Lateral force under combined slip, N, from the slip `kappa` (`s`), the slip angle
    /// `alpha` (rad), camber `gamma` (rad), the lateral friction `mu_y`, the load `f_z` (N) and
    /// the pure-slip force `f0_y` (N). `formula_lateral_comb`.
    #[must_use]
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn formula_lateral_comb(
        &self,
        kappa: f64,
        alpha: f64,
        gamma: f64,
        mu_y: f64,
        f_z: f64,
        f0_y: f64,
    ) -> f64 {
        let p = &self.params;
        let s_hykappa = p.r_hy1;
        let kappa_s = kappa + s_hykappa;
        let b_ykappa = p.r_by1 * scalar::cos(scalar::atan(p.r_by2 * (alpha - p.r_by3)));
        let c_ykappa = p.r_cy1;
        let e_ykappa = p.r_ey1;
        let d_ykappa = f0_y / scalar::cos(shape(b_ykappa, c_ykappa, e_ykappa, s_hykappa));
        let d_vykappa =
            mu_y * f_z * (p.r_vy1 + p.r_vy3 * gamma) * scalar::cos(scalar::atan(p.r_vy4 * alpha));
        let s_vykappa = d_vykappa * scalar::sin(p.r_vy5 * scalar::atan(p.r_vy6 * kappa));
        d_ykappa * scalar::cos(shape(b_ykappa, c_ykappa, e_ykappa, kappa_s)) + s_vykappa
    }
}

impl TireModel for MagicFormula {
    fn validate(&self) -> Result<()> {
        self.params.validate()
    }

    /// `CommonRoad`'s STD composition: the pure-slip forces, then the combined-slip ones.
    /// Zero for a load that is not positive (the formulas divide by it).
    #[inline]
    fn forces(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> TireForces {
        if load <= 0.0 {
            return TireForces::default();
        }
        let f0_x = self.formula_longitudinal(slip, camber, load);
        let (f0_y, mu_y) = self.formula_lateral(slip_angle, camber, load);
        TireForces {
            fx: self.formula_longitudinal_comb(slip, slip_angle, f0_x),
            fy: self.formula_lateral_comb(slip, slip_angle, camber, mu_y, load, f0_y),
        }
    }

    #[inline]
    fn longitudinal_force(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> f64 {
        if load <= 0.0 {
            return 0.0;
        }
        let f0_x = self.formula_longitudinal(slip, camber, load);
        self.formula_longitudinal_comb(slip, slip_angle, f0_x)
    }

    /// The exact derivative of the combined-slip longitudinal force with respect to the slip
    /// (chain rule through the pure force and through `B_xα(s)`); the force equals
    /// [`TireModel::longitudinal_force`] to rounding (this path uses the kernels).
    #[inline]
    fn longitudinal_force_and_slope(
        &self,
        slip: f64,
        slip_angle: f64,
        camber: f64,
        load: f64,
    ) -> (f64, f64) {
        let [r] = self.slope_lanes::<1, 3>([slip], [slip_angle], [camber], [load]);
        r
    }

    /// Both tires with their six shapes interleaved; each is bit for bit
    /// [`TireModel::longitudinal_force_and_slope`].
    #[inline]
    fn longitudinal_force_and_slope_pair(
        &self,
        slip: [f64; 2],
        slip_angle: [f64; 2],
        camber: [f64; 2],
        load: [f64; 2],
    ) -> [(f64, f64); 2] {
        self.slope_lanes::<2, 6>(slip, slip_angle, camber, load)
    }

    /// Precomputes the slip-only parts: the combined longitudinal stiffness factor `B_xα` and
    /// the peak `D_xα`, and the slip factor `sin(r_vy5 atan(r_vy6 s))` of `S_vyκ`.
    #[inline]
    fn prepare(&self, slip: f64, camber: f64, load: f64) -> PreparedSlip {
        let [q] = self.prepare_lanes::<1, 3>([slip], [camber], [load]);
        q
    }

    /// Both slips with their shapes interleaved; each is bit for bit [`TireModel::prepare`].
    #[inline]
    fn prepare_pair(&self, slip: [f64; 2], camber: [f64; 2], load: [f64; 2]) -> [PreparedSlip; 2] {
        self.prepare_lanes::<2, 6>(slip, camber, load)
    }

    /// The same formulas as [`TireModel::forces`], with `kinetics2d-math`'s kernels,
    /// `cos(atan(x))` evaluated as `1/√(1 + x²)` and the combined-slip denominators by their
    /// series where the argument is tiny (equal to rounding, and much cheaper).
    #[inline]
    fn forces_prepared(&self, prepared: &PreparedSlip, slip_angle: f64) -> TireForces {
        let [f] = self.forces_lanes::<1, 3>(&[*prepared], [slip_angle]);
        f
    }

    /// Both tires with their six Magic Formula shapes interleaved; each is bit for bit
    /// [`TireModel::forces_prepared`].
    #[inline]
    fn forces_prepared_pair(
        &self,
        prepared: &[PreparedSlip; 2],
        slip_angles: [f64; 2],
    ) -> [TireForces; 2] {
        self.forces_lanes::<2, 6>(prepared, slip_angles)
    }
}

impl MagicFormula {
    /// [`TireModel::longitudinal_force_and_slope`] of `N` tires (`M = 3N` lanes), the three
    /// shapes of each (pure `F0_x`, `ψ_s` at the shift, `ψ_a` at the angle) evaluated together.
    #[inline]
    fn slope_lanes<const N: usize, const M: usize>(
        &self,
        slip: [f64; N],
        slip_angle: [f64; N],
        camber: [f64; N],
        load: [f64; N],
    ) -> [(f64, f64); N] {
        debug_assert_eq!(M, 3 * N, "three shape lanes per tire");
        let p = &self.params;
        let (c_x, e_x) = (p.p_cx1, p.p_ex1);
        let (c_a, e_a, s_h) = (p.r_cx1, p.r_ex1, p.r_hx1);
        // Pure slip, as formula_longitudinal.
        let kappa_x: [f64; N] = core::array::from_fn(|i| -slip[i] + p.p_hx1);
        let d_x: [f64; N] = core::array::from_fn(|i| {
            let mu_x = p.p_dx1 * (1.0 - p.p_dx3 * (camber[i] * camber[i]));
            mu_x * load[i]
        });
        let b_x: [f64; N] = core::array::from_fn(|i| load[i] * p.p_kx1 / (c_x * d_x[i]));
        // Combined slip, as formula_longitudinal_comb: F_x = F0_x g, g = cos ψ_a / cos ψ_s.
        let z: [f64; N] = core::array::from_fn(|i| p.r_bx2 * slip[i]);
        let cos_atan_z: [f64; N] = core::array::from_fn(|i| cos_atan(z[i]));
        let b_a: [f64; N] = core::array::from_fn(|i| p.r_bx1 * cos_atan_z[i]);
        // Lanes 0..N: F0_x; N..2N: ψ_s; 2N..3N: ψ_a. `M = 3N` lanes.
        let n = N.max(1);
        let lane = |j: usize, a: f64, b: f64, c: f64| match j / n {
            0 => a,
            1 => b,
            _ => c,
        };
        let valid = |j: usize| j < 3 * N;
        let bb: [f64; M] = core::array::from_fn(|j| {
            let i = j % n;
            if valid(j) {
                lane(j, b_x[i], b_a[i], b_a[i])
            } else {
                0.0
            }
        });
        let cc: [f64; M] = core::array::from_fn(|j| lane(j, c_x, c_a, c_a));
        let ee: [f64; M] = core::array::from_fn(|j| lane(j, e_x, e_a, e_a));
        let xx: [f64; M] = core::array::from_fn(|j| {
            let i = j % n;
            if valid(j) {
                lane(j, kappa_x[i], s_h, slip_angle[i] + s_h)
            } else {
                0.0
            }
        });
        let (bx, chi, psi) = shape_lanes(bb, cc, ee, xx);
        let sc: [(f64, f64); M] = core::array::from_fn(|j| {
            let i = j % n;
            // The pure force adds S_vx inside the sine, as CommonRoad does.
            if j < n && valid(j) {
                scalar::sin_cos(psi[j] + load[i] * p.p_vx1)
            } else {
                scalar::sin_cos(psi[j])
            }
        });
        core::array::from_fn(|i| {
            if load[i] <= 0.0 {
                return (0.0, 0.0);
            }
            let (bk, phi) = (bx[i], chi[i]);
            let [(sin_t, cos_t), (sin_s, cos_s), (sin_a, cos_a)] =
                [sc[i], sc[n + i], sc[2 * n + i]];
            let f0_x = d_x[i] * sin_t;
            let dphi_dk = b_x[i] * (1.0 - e_x) + e_x * b_x[i] / (1.0 + bk * bk);
            let df0_ds = -(d_x[i] * cos_t * c_x / (1.0 + phi * phi) * dphi_dk);
            let db_ds = -(p.r_bx1 * z[i] * cos_atan_z[i] * p.r_bx2 / (1.0 + z[i] * z[i]));
            let dpsi_db = |x: f64, bx: f64, chi: f64| {
                c_a / (1.0 + chi * chi) * (x - e_a * (x - x / (1.0 + bx * bx)))
            };
            let dpsi_s = dpsi_db(s_h, bx[n + i], chi[n + i]);
            let dpsi_a = dpsi_db(slip_angle[i] + s_h, bx[2 * n + i], chi[2 * n + i]);
            let inv_cos_s = 1.0 / cos_s;
            let g = cos_a * inv_cos_s;
            // ∂g/∂B = (−sin ψ_a ψ_a' + cos ψ_a tan ψ_s ψ_s') / cos ψ_s (no division by
            // cos ψ_a).
            let dg_db = (-sin_a * dpsi_a + cos_a * (sin_s * inv_cos_s) * dpsi_s) * inv_cos_s;
            (f0_x * g, df0_ds * g + f0_x * dg_db * db_ds)
        })
    }

    /// [`TireModel::prepare`] of `N` slips (`M = 3N` lanes) with the shapes of all of them
    /// (pure `F0_x`, the `D_xα` denominator, and `r_vy5 atan(r_vy6 s)` as a shape with `E = 0`)
    /// evaluated together.
    #[inline]
    fn prepare_lanes<const N: usize, const M: usize>(
        &self,
        slip: [f64; N],
        camber: [f64; N],
        load: [f64; N],
    ) -> [PreparedSlip; N] {
        debug_assert_eq!(M, 3 * N, "three shape lanes per tire");
        let p = &self.params;
        let b_xalpha: [f64; N] = core::array::from_fn(|i| p.r_bx1 * cos_atan(p.r_bx2 * slip[i]));
        let mu_x: [f64; N] =
            core::array::from_fn(|i| p.p_dx1 * (1.0 - p.p_dx3 * (camber[i] * camber[i])));
        let d_x: [f64; N] = core::array::from_fn(|i| mu_x[i] * load[i]);
        let b_x: [f64; N] = core::array::from_fn(|i| load[i] * p.p_kx1 / (p.p_cx1 * d_x[i]));
        // Lanes 0..N: F0_x (b_x, −s + p_hx1); N..2N: D_xα's denominator (b_xα, r_hx1);
        // 2N..3N: r_vy5 atan(r_vy6 s) (E = 0: χ = b x exactly). `M = 3N` lanes.
        let n = N.max(1);
        let lane = |j: usize, a: f64, b: f64, c: f64| match j / n {
            0 => a,
            1 => b,
            _ => c,
        };
        let valid = |j: usize| j < 3 * N;
        let bb: [f64; M] = core::array::from_fn(|j| {
            let i = j % n;
            if valid(j) {
                lane(j, b_x[i], b_xalpha[i], p.r_vy6)
            } else {
                0.0
            }
        });
        let cc: [f64; M] = core::array::from_fn(|j| lane(j, p.p_cx1, p.r_cx1, p.r_vy5));
        let ee: [f64; M] = core::array::from_fn(|j| lane(j, p.p_ex1, p.r_ex1, 0.0));
        let xx: [f64; M] = core::array::from_fn(|j| {
            let i = j % n;
            if valid(j) {
                lane(j, -slip[i] + p.p_hx1, p.r_hx1, slip[i])
            } else {
                0.0
            }
        });
        let (_, _, psi) = shape_lanes(bb, cc, ee, xx);
        let sc: [f64; M] = core::array::from_fn(|j| {
            let i = j % n;
            // F0_x adds the vertical shift S_vx inside the sine, as CommonRoad does.
            let shift = if j < n && valid(j) {
                load[i] * p.p_vx1
            } else {
                0.0
            };
            // F0_x and the S_vyκ factor need the sine, D_xα's denominator the cosine.
            if j < n {
                scalar::sin(psi[j] + shift)
            } else if j < 2 * n {
                scalar::cos(psi[j])
            } else {
                scalar::sin(psi[j])
            }
        });
        core::array::from_fn(|i| {
            let mut prepared = PreparedSlip {
                slip: slip[i],
                camber: camber[i],
                load: load[i],
                cache: [0.0; 8],
            };
            if load[i] > 0.0 {
                let (gamma, f_z) = (camber[i], load[i]);
                let f0_x = d_x[i] * sc[i];
                let (small, series) = cos_shape_series(b_xalpha[i], p.r_cx1, p.r_ex1, p.r_hx1);
                let d_xalpha = f0_x / if small { series } else { sc[n + i] };
                let s_vy_factor = sc[2 * n + i];
                // The slip-angle-free parts of formula_lateral.
                let sg = sign(gamma);
                let s_hy = sg * (p.p_hy1 + p.p_hy3 * gamma.abs());
                let s_vy = sg * f_z * (p.p_vy1 + p.p_vy3 * gamma.abs());
                let mu_y = p.p_dy1 * (1.0 - p.p_dy3 * (gamma * gamma));
                let d_y = mu_y * f_z;
                let b_y = f_z * p.p_ky1 / (p.p_cy1 * d_y);
                prepared.cache = [
                    b_xalpha[i],
                    d_xalpha,
                    s_vy_factor,
                    s_hy,
                    s_vy,
                    mu_y,
                    d_y,
                    b_y,
                ];
            }
            prepared
        })
    }

    /// [`TireModel::forces_prepared`] of `N` tires (`M = 3N` lanes), the shapes of all of
    /// them (`F_x`, `F0_y`, `F_y` per tire) evaluated together.
    #[inline]
    fn forces_lanes<const N: usize, const M: usize>(
        &self,
        prepared: &[PreparedSlip; N],
        slip_angle: [f64; N],
    ) -> [TireForces; N] {
        debug_assert_eq!(M, 3 * N, "three shape lanes per tire");
        let p = &self.params;
        let q = |i: usize| prepared[i].cache;
        let b_ykappa: [f64; N] =
            core::array::from_fn(|i| p.r_by1 * cos_atan(p.r_by2 * (slip_angle[i] - p.r_by3)));
        // Lanes 0..N: F_x (b_xα, α + r_hx1); N..2N: F0_y (b_y, α + s_hy); 2N..3N: F_y (b_yκ,
        // κ + r_hy1). `M = 3N` lanes.
        let lane = |j: usize| (j / N.max(1), j % N.max(1));
        let pick = |j: usize, fx: f64, fy0: f64, fy: f64| match lane(j).0 {
            0 => fx,
            1 => fy0,
            _ => fy,
        };
        let b: [f64; M] = core::array::from_fn(|j| {
            let i = lane(j).1;
            if j >= 3 * N {
                return 0.0;
            }
            pick(j, q(i)[0], q(i)[7], b_ykappa[i])
        });
        let c: [f64; M] = core::array::from_fn(|j| pick(j, p.r_cx1, p.p_cy1, p.r_cy1));
        let e: [f64; M] = core::array::from_fn(|j| pick(j, p.r_ex1, p.p_ey1, p.r_ey1));
        let x: [f64; M] = core::array::from_fn(|j| {
            let i = lane(j).1;
            if j >= 3 * N {
                return 0.0;
            }
            pick(
                j,
                slip_angle[i] + p.r_hx1,
                slip_angle[i] + q(i)[3],
                prepared[i].slip + p.r_hy1,
            )
        });
        let sine: [bool; M] = core::array::from_fn(|j| j / N.max(1) == 1);
        let sc = shapes_sin_or_cos(b, c, e, x, sine);
        core::array::from_fn(|i| {
            let (gamma, f_z) = (prepared[i].camber, prepared[i].load);
            if f_z <= 0.0 {
                return TireForces::default();
            }
            let [_, d_xalpha, s_vy_factor, _, s_vy, mu_y, d_y, _] = q(i);
            let fx = d_xalpha * sc[i];
            let f0_y = d_y * sc[N + i] + s_vy;
            let d_ykappa = f0_y / cos_shape_small(b_ykappa[i], p.r_cy1, p.r_ey1, p.r_hy1);
            let d_vykappa =
                mu_y * f_z * (p.r_vy1 + p.r_vy3 * gamma) * cos_atan(p.r_vy4 * slip_angle[i]);
            let s_vykappa = d_vykappa * s_vy_factor;
            let fy = d_ykappa * sc[2 * N + i] + s_vykappa;
            TireForces { fx, fy }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_commonroad_yaml() {
        let p = PacejkaParams::default();
        // tactics2d master swaps these two; CommonRoad's values are r_cx1 1.2568, r_ex1 0.65225.
        assert_eq!((p.r_cx1, p.r_ex1), (1.2568, 0.65225));
        assert!(p.validate().is_ok());
    }

    #[test]
    fn validation_names_the_field() {
        let p = PacejkaParams {
            r_by2: f64::NAN,
            ..PacejkaParams::default()
        };
        let err = MagicFormula::new(p).unwrap_err();
        assert!(err.to_string().contains("tire.r_by2"));
        let p = PacejkaParams {
            p_dx1: 0.0,
            ..PacejkaParams::default()
        };
        assert!(MagicFormula::new(p).is_err());
    }

    #[test]
    fn no_load_no_force() {
        let tire = MagicFormula::default();
        assert_eq!(tire.forces(-0.1, 0.1, 0.0, 0.0), TireForces::default());
        assert_eq!(tire.longitudinal_force(-0.1, 0.1, 0.0, -5.0), 0.0);
    }

    #[test]
    fn signs_follow_commonroad() {
        let tire = MagicFormula::default();
        // Driving slip gives traction, braking slip a braking force.
        assert!(tire.forces(-0.1, 0.0, 0.0, 4000.0).fx > 0.0);
        assert!(tire.forces(0.1, 0.0, 0.0, 4000.0).fx < 0.0);
        // Lateral force opposes the slip angle.
        assert!(tire.forces(0.0, 0.1, 0.0, 4000.0).fy < 0.0);
        assert!(tire.forces(0.0, -0.1, 0.0, 4000.0).fy > 0.0);
    }

    #[test]
    fn small_shape_series_is_exact_to_rounding() {
        let p = PacejkaParams::default();
        for b in [0.0, 0.5, 7.1433, 13.276, 150.0] {
            for x in [p.r_hy1, p.r_hx1, -p.r_hx1, 1e-9] {
                let series = cos_shape_small(b, p.r_cy1, p.r_ey1, x);
                let full = scalar::cos(shape(b, p.r_cy1, p.r_ey1, x));
                assert!((series - full).abs() <= 2.0 * f64::EPSILON, "{b} {x}");
            }
        }
    }

    #[test]
    fn prepared_forces_equal_forces_to_rounding() {
        let tire = MagicFormula::default();
        for s in [-3.0, -0.2, -0.01, 0.0, 0.03, 0.5, 1.0] {
            for load in [0.0, 800.0, 6000.0] {
                let prepared = tire.prepare(s, 0.01, load);
                for a in [-1.2, -0.1, 0.0, 0.02, 0.4] {
                    let (f, g) = (
                        tire.forces_prepared(&prepared, a),
                        tire.forces(s, a, 0.01, load),
                    );
                    // Rounding, amplified where a combined-slip cosine is near zero.
                    let tol = 1e-12 * load;
                    assert!(
                        (f.fx - g.fx).abs() <= tol,
                        "{s} {a} {load}: {} {}",
                        f.fx,
                        g.fx
                    );
                    assert!(
                        (f.fy - g.fy).abs() <= tol,
                        "{s} {a} {load}: {} {}",
                        f.fy,
                        g.fy
                    );
                }
            }
        }
    }

    #[test]
    fn slope_is_the_derivative() {
        let tire = MagicFormula::default();
        for &(s, a) in &[
            (0.0, 0.0),
            (-0.05, 0.02),
            (0.1, -0.1),
            (-0.5, 0.3),
            (0.9, 1.1),
            (-40.0, 0.0),
        ] {
            let (f, slope) = tire.longitudinal_force_and_slope(s, a, 0.0, 5000.0);
            let exact = tire.longitudinal_force(s, a, 0.0, 5000.0);
            assert!(
                (f - exact).abs() <= 1e-14 * exact.abs().max(1.0),
                "{f} vs {exact}"
            );
            let h = 1e-5;
            let central = (tire.longitudinal_force(s + h, a, 0.0, 5000.0)
                - tire.longitudinal_force(s - h, a, 0.0, 5000.0))
                / (2.0 * h);
            assert!(
                (slope - central).abs() <= 1e-3 * central.abs().max(1.0),
                "{s} {a}"
            );
        }
        // Near zero slip the slope is the slip stiffness -p_kx1 F_z (within the combined-slip
        // reduction and the shifts).
        let (_, slope) = tire.longitudinal_force_and_slope(0.0, 0.0, 0.0, 5000.0);
        assert!((slope / (-22.303 * 5000.0) - 1.0).abs() < 0.05, "{slope}");
    }
}
