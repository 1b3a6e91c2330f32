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
//! # One text
//!
//! The formulas are written once, generic over [`Real`] (`kinetics2d-math`), and everything
//! evaluates that text:
//! - the public `formula_*` methods and [`TireModel::forces`] on `f64`, one tire;
//! - [`TireModel::forces_lanes`] on lanes (a vehicle's two axles side by side, or many
//!   vehicles' axles in the lanes of a batch), every lane bit for bit the `f64` evaluation;
//! - [`TireModel::slip_response`] and its lane form on forward-mode dual numbers (`dual.rs`):
//!   the forces and their slip derivatives `∂F_x/∂s`, `∂F_y/∂s` in one pass, the forces bit for
//!   bit those of [`TireModel::forces`].
//!
//! Two rewritings of `CommonRoad`'s text, equal to rounding, are part of it: `cos(atan x)` is
//! `1/√(1 + x²)`, and the denominator `cos(shape(B_yκ, C, E, r_hy1))` of the combined lateral
//! force, whose argument is tiny (`|B r_hy1| ≤ |r_by1 r_hy1|`, 4e-5 with `CommonRoad`'s
//! values), is its Taylor series where the parameters bound the argument below 1e-3
//! (truncation below 1e-18 relative).
//!
//! The `atan`, `sin` and `cos` are `kinetics2d-math`'s: on `f64` its branching scalar forms
//! ([`kinetics2d_math::scalar`]), on lanes its branch-free kernels, bit-identical to each other
//! and within 2 ulp of `std`; not `std`'s libm, whose calls also save and restore the
//! floating-point environment and make the results depend on the platform.
use kinetics2d_math::{LaneAccess, Real};
use kinetics2d_state::{Result, check_finite};

use crate::dual::Dual;
use crate::{SlipResponse, TireForces, TireModel};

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
#[inline(always)]
fn sign<R: Real>(x: R) -> R {
    let zero = R::splat(0.0);
    R::select(
        x.gt(zero),
        R::splat(1.0),
        R::select(x.lt(zero), R::splat(-1.0), zero),
    )
}

/// `cos(atan(x)) = 1/√(1 + x²)`, without the two calls.
#[inline(always)]
fn cos_atan<R: Real>(x: R) -> R {
    R::splat(1.0) / (x * x + 1.0).sqrt()
}

/// The Magic Formula shape `C atan(B x − E (B x − atan(B x)))`.
#[inline(always)]
fn shape<R: Real>(b: R, c: f64, e: f64, x: R) -> R {
    let bx = b * x;
    (bx - (bx - bx.atan()) * e).atan() * c
}

/// Whether `cos(shape(B, c, e, x))` may be taken as its Taylor series for every `|B| ≤ b_max`:
/// `|B x|`, `|χ|` and `|c χ|` all stay below 1e-3, where the series of [`cos_shape`] are exact to
/// rounding (their truncation is below 1e-18 relative).
#[inline(always)]
fn series_applies(b_max: f64, c: f64, e: f64, x: f64) -> bool {
    (b_max * x).abs() * (1.0 + e.abs()) * c.abs().max(1.0) < 1e-3
}

/// `cos(shape(b, c, e, x))`; where `series` (see [`series_applies`]), the two arctangents and
/// the cosine as their Taylor series, which is what the shape's value is to rounding there.
#[inline(always)]
fn cos_shape<R: Real>(b: R, c: f64, e: f64, x: R, series: bool) -> R {
    if !series {
        return shape(b, c, e, x).cos();
    }
    let one = R::splat(1.0);
    let atan_small = |u: R| {
        let u2 = u * u;
        u * (one - u2 * (R::splat(1.0 / 3.0) - u2 * (1.0 / 5.0)))
    };
    let bx = b * x;
    let chi = bx - (bx - atan_small(bx)) * e;
    let y = atan_small(chi) * c;
    let y2 = y * y;
    one - y2 * (R::splat(0.5) - y2 * (1.0 / 24.0))
}

/// The slip-free parts of `formula_longitudinal`: `(B_x, D_x, S_vx)`.
#[inline(always)]
fn longitudinal_peaks<R: Real>(p: &PacejkaParams, gamma: R, f_z: R) -> (R, R, R) {
    let s_vx = f_z * p.p_vx1;
    let mu_x = (R::splat(1.0) - gamma * gamma * p.p_dx3) * p.p_dx1;
    let c_x = p.p_cx1;
    let d_x = mu_x * f_z;
    let k_x = f_z * p.p_kx1;
    let b_x = k_x / (d_x * c_x);
    (b_x, d_x, s_vx)
}

/// Pure longitudinal force (`formula_longitudinal`) from [`longitudinal_peaks`]; see
/// [`MagicFormula::formula_longitudinal`].
#[inline(always)]
fn longitudinal_force<R: Real>(p: &PacejkaParams, kappa: R, (b_x, d_x, s_vx): (R, R, R)) -> R {
    let kappa = -kappa;
    let s_hx = p.p_hx1;
    let kappa_x = kappa + s_hx;
    let (c_x, e_x) = (p.p_cx1, p.p_ex1);
    (shape(b_x, c_x, e_x, kappa_x) + s_vx).sin() * d_x
}

/// Pure lateral force and `μ_y` (`formula_lateral`); see [`MagicFormula::formula_lateral`].
#[inline(always)]
fn formula_lateral<R: Real>(p: &PacejkaParams, alpha: R, gamma: R, f_z: R) -> (R, R) {
    let sg = sign(gamma);
    let s_hy = sg * (gamma.abs() * p.p_hy3 + p.p_hy1);
    let s_vy = sg * f_z * (gamma.abs() * p.p_vy3 + p.p_vy1);
    let alpha_y = alpha + s_hy;
    let mu_y = (R::splat(1.0) - gamma * gamma * p.p_dy3) * p.p_dy1;
    let c_y = p.p_cy1;
    let d_y = mu_y * f_z;
    let e_y = p.p_ey1;
    let k_y = f_z * p.p_ky1;
    let b_y = k_y / (d_y * c_y);
    let f_y = shape(b_y, c_y, e_y, alpha_y).sin() * d_y + s_vy;
    (f_y, mu_y)
}

/// Longitudinal force under combined slip (`formula_longitudinal_comb`); see
/// [`MagicFormula::formula_longitudinal_comb`].
#[inline(always)]
fn formula_longitudinal_comb<R: Real>(p: &PacejkaParams, kappa: R, alpha: R, f0_x: R) -> R {
    let s_hxalpha = p.r_hx1;
    let alpha_s = alpha + s_hxalpha;
    let b_xalpha = cos_atan(kappa * p.r_bx2) * p.r_bx1;
    let c_xalpha = p.r_cx1;
    let e_xalpha = p.r_ex1;
    let series = series_applies(p.r_bx1, c_xalpha, e_xalpha, s_hxalpha);
    let d_xalpha = f0_x / cos_shape(b_xalpha, c_xalpha, e_xalpha, R::splat(s_hxalpha), series);
    shape(b_xalpha, c_xalpha, e_xalpha, alpha_s).cos() * d_xalpha
}

/// The slip-angle parts of `formula_lateral_comb`: `(B_yκ, D_yκ, D_vyκ)`.
#[inline(always)]
fn lateral_comb_peaks<R: Real>(
    p: &PacejkaParams,
    alpha: R,
    gamma: R,
    mu_y: R,
    f_z: R,
    f0_y: R,
) -> (R, R, R) {
    let s_hykappa = p.r_hy1;
    let b_ykappa = cos_atan((alpha - p.r_by3) * p.r_by2) * p.r_by1;
    let c_ykappa = p.r_cy1;
    let e_ykappa = p.r_ey1;
    let series = series_applies(p.r_by1, c_ykappa, e_ykappa, s_hykappa);
    let d_ykappa = f0_y / cos_shape(b_ykappa, c_ykappa, e_ykappa, R::splat(s_hykappa), series);
    let d_vykappa = mu_y * f_z * (gamma * p.r_vy3 + p.r_vy1) * cos_atan(alpha * p.r_vy4);
    (b_ykappa, d_ykappa, d_vykappa)
}

/// The slip parts of `formula_lateral_comb`, from [`lateral_comb_peaks`].
#[inline(always)]
fn lateral_comb_force<R: Real>(
    p: &PacejkaParams,
    kappa: R,
    (b_ykappa, d_ykappa, d_vykappa): (R, R, R),
) -> R {
    let kappa_s = kappa + p.r_hy1;
    let s_vykappa = d_vykappa * ((kappa * p.r_vy6).atan() * p.r_vy5).sin();
    shape(b_ykappa, p.r_cy1, p.r_ey1, kappa_s).cos() * d_ykappa + s_vykappa
}

/// `CommonRoad`'s STD composition at a load that is positive (the caller selects 0 elsewhere):
/// the pure-slip forces, then the combined-slip ones.
#[inline(always)]
fn combined<R: Real>(p: &PacejkaParams, slip: R, alpha: R, gamma: R, f_z: R) -> TireForces<R> {
    let f0_x = longitudinal_force(p, slip, longitudinal_peaks(p, gamma, f_z));
    let (f0_y, mu_y) = formula_lateral(p, alpha, gamma, f_z);
    let fx = formula_longitudinal_comb(p, slip, alpha, f0_x);
    let fy = lateral_comb_force(
        p,
        slip,
        lateral_comb_peaks(p, alpha, gamma, mu_y, f_z, f0_y),
    );
    TireForces { fx, fy }
}

/// [`combined`], zero where the load is not positive.
#[inline(always)]
fn forces_of<R: Real>(p: &PacejkaParams, slip: R, alpha: R, gamma: R, f_z: R) -> TireForces<R> {
    let loaded = f_z.gt(R::splat(0.0));
    let f = combined(p, slip, alpha, gamma, f_z);
    let zero = R::splat(0.0);
    TireForces {
        fx: R::select(loaded, f.fx, zero),
        fy: R::select(loaded, f.fy, zero),
    }
}

/// [`forces_of`] and the slip derivatives: the same text on dual numbers in the slip (the
/// slip-angle-only parts on plain numbers), the forces bit for bit [`forces_of`]'s.
#[inline(always)]
fn response_of<R: Real>(p: &PacejkaParams, slip: R, alpha: R, gamma: R, f_z: R) -> SlipResponse<R> {
    let c = Dual::constant;
    let s = Dual::variable(slip);
    let (b_x, d_x, s_vx) = longitudinal_peaks(p, gamma, f_z);
    let f0_x = longitudinal_force(p, s, (c(b_x), c(d_x), c(s_vx)));
    let (f0_y, mu_y) = formula_lateral(p, alpha, gamma, f_z);
    let fx = formula_longitudinal_comb(p, s, c(alpha), f0_x);
    let (b, d, dv) = lateral_comb_peaks(p, alpha, gamma, mu_y, f_z, f0_y);
    let fy = lateral_comb_force(p, s, (c(b), c(d), c(dv)));
    let loaded = f_z.gt(R::splat(0.0));
    let zero = R::splat(0.0);
    let pick = |x: R| R::select(loaded, x, zero);
    SlipResponse {
        forces: TireForces {
            fx: pick(fx.v),
            fy: pick(fy.v),
        },
        slip_slopes: TireForces {
            fx: pick(fx.d),
            fy: pick(fy.d),
        },
    }
}

/// The Pacejka Magic Formula tire of `CommonRoad` (pure and combined slip).
///
/// The four formulas are public methods named after `CommonRoad`'s functions, for users who need
/// the pure-slip forces; [`TireModel::forces`] composes them as `CommonRoad`'s STD does. All of
/// them, the lane forms and the slip response evaluate one generic text (see the module
/// documentation).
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
        longitudinal_force(p, kappa, longitudinal_peaks(p, gamma, f_z))
    }

    /// Pure lateral force, N, and the lateral friction coefficient `μ_y`, for the slip angle
    /// `alpha` (rad), camber `gamma` (rad) and load `f_z` (N). `formula_lateral`.
    #[must_use]
    #[inline]
    pub fn formula_lateral(&self, alpha: f64, gamma: f64, f_z: f64) -> (f64, f64) {
        formula_lateral(&self.params, alpha, gamma, f_z)
    }

    /// Longitudinal force under combined slip, N, from the slip `kappa` (`s`, not negated), the
    /// slip angle `alpha` (rad) and the pure-slip force `f0_x` (N).
    /// `formula_longitudinal_comb`.
    #[must_use]
    #[inline]
    pub fn formula_longitudinal_comb(&self, kappa: f64, alpha: f64, f0_x: f64) -> f64 {
        formula_longitudinal_comb(&self.params, kappa, alpha, f0_x)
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
        lateral_comb_force(
            p,
            kappa,
            lateral_comb_peaks(p, alpha, gamma, mu_y, f_z, f0_y),
        )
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
        forces_of(&self.params, slip, slip_angle, camber, load)
    }

    /// The forces and their exact slip derivatives (forward-mode dual numbers through the same
    /// text); the forces are bit for bit [`TireModel::forces`].
    #[inline]
    fn slip_response(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> SlipResponse {
        response_of(&self.params, slip, slip_angle, camber, load)
    }

    /// The same text on lanes: every lane bit for bit [`TireModel::forces`].
    #[inline]
    fn forces_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> TireForces<L> {
        forces_of(&self.params, slip, slip_angle, camber, load)
    }

    /// The same text on lanes: every lane bit for bit [`TireModel::slip_response`].
    #[inline]
    fn slip_response_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> SlipResponse<L> {
        response_of(&self.params, slip, slip_angle, camber, load)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetics2d_math::{Lanes, Two};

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
        let r = tire.slip_response(-0.1, 0.1, 0.0, -5.0);
        assert_eq!((r.forces, r.slip_slopes), Default::default());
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
        assert!(series_applies(p.r_by1, p.r_cy1, p.r_ey1, p.r_hy1));
        assert!(!series_applies(p.r_bx1, p.r_cx1, p.r_ex1, p.r_hx1));
        for b in [0.0, 0.5, 3.0, 7.1433] {
            for x in [p.r_hy1, -p.r_hy1, 1e-9] {
                let series = cos_shape(b, p.r_cy1, p.r_ey1, x, true);
                let full = shape(b, p.r_cy1, p.r_ey1, x).cos();
                assert!((series - full).abs() <= 2.0 * f64::EPSILON, "{b} {x}");
            }
        }
    }

    /// Inputs over the drift model's range: slips, slip angles, cambers, loads.
    fn grid() -> Vec<[f64; 4]> {
        let mut out = Vec::new();
        for s in [-40.0, -3.0, -0.2, -0.01, 0.0, 0.003, 0.03, 0.5, 1.0] {
            for a in [-1.2, -0.1, 0.0, 0.02, 0.4] {
                for g in [0.0, 0.01, -0.03] {
                    for load in [-5.0, 0.0, 800.0, 6000.0] {
                        out.push([s, a, g, load]);
                    }
                }
            }
        }
        out
    }

    #[test]
    fn lanes_and_slip_response_give_the_bits_of_forces() {
        let tire = MagicFormula::default();
        let cases = grid();
        for w in cases.chunks_exact(4) {
            let lane = |k: usize| Lanes::<4>(core::array::from_fn(|i| w[i][k]));
            let f = tire.forces_lanes(lane(0), lane(1), lane(2), lane(3));
            let r = tire.slip_response_lanes(lane(0), lane(1), lane(2), lane(3));
            let pair = |k: usize| Two(w[0][k], w[1][k]);
            let two = tire.slip_response_lanes(pair(0), pair(1), pair(2), pair(3));
            for (i, c) in w.iter().enumerate() {
                let want = tire.forces(c[0], c[1], c[2], c[3]);
                let one = tire.slip_response(c[0], c[1], c[2], c[3]);
                let bits = |x: f64| x.to_bits();
                assert_eq!(bits(f.fx.0[i]), bits(want.fx), "{c:?}");
                assert_eq!(bits(f.fy.0[i]), bits(want.fy), "{c:?}");
                assert_eq!(bits(one.forces.fx), bits(want.fx), "{c:?}");
                assert_eq!(bits(one.forces.fy), bits(want.fy), "{c:?}");
                assert_eq!(bits(r.forces.fx.0[i]), bits(want.fx), "{c:?}");
                assert_eq!(
                    bits(r.slip_slopes.fx.0[i]),
                    bits(one.slip_slopes.fx),
                    "{c:?}"
                );
                assert_eq!(
                    bits(r.slip_slopes.fy.0[i]),
                    bits(one.slip_slopes.fy),
                    "{c:?}"
                );
                if i < 2 {
                    let (sx, sy) = if i == 0 {
                        (two.slip_slopes.fx.0, two.slip_slopes.fy.0)
                    } else {
                        (two.slip_slopes.fx.1, two.slip_slopes.fy.1)
                    };
                    assert_eq!(bits(sx), bits(one.slip_slopes.fx), "{c:?}");
                    assert_eq!(bits(sy), bits(one.slip_slopes.fy), "{c:?}");
                }
            }
        }
    }

    #[test]
    fn slip_slopes_are_the_derivatives() {
        let tire = MagicFormula::default();
        for c in grid() {
            let [s, a, g, load] = c;
            if load <= 0.0 {
                continue;
            }
            let r = tire.slip_response(s, a, g, load);
            let h = 1e-6 * s.abs().max(1.0);
            let (p, m) = (
                tire.forces(s + h, a, g, load),
                tire.forces(s - h, a, g, load),
            );
            let dfx = (p.fx - m.fx) / (2.0 * h);
            let dfy = (p.fy - m.fy) / (2.0 * h);
            let tol = |d: f64| 1e-5 * d.abs() + 1e-4 * load;
            assert!(
                (r.slip_slopes.fx - dfx).abs() <= tol(dfx),
                "{c:?}: {} {dfx}",
                r.slip_slopes.fx
            );
            assert!(
                (r.slip_slopes.fy - dfy).abs() <= tol(dfy),
                "{c:?}: {} {dfy}",
                r.slip_slopes.fy
            );
        }
        // Near zero slip the slope is the slip stiffness -p_kx1 F_z (within the combined-slip
        // reduction and the shifts).
        let r = tire.slip_response(0.0, 0.0, 0.0, 5000.0);
        assert!(
            (r.slip_slopes.fx / (-22.303 * 5000.0) - 1.0).abs() < 0.05,
            "{r:?}"
        );
    }
}
