//! The right-hand sides of the dynamic single-track model over `[x, y, φ, v, φ̇, β]`: the
//! `CommonRoad` ST equations ([`dynamic_rhs`]), the kinematic model they blend into at low
//! speed, and the blended model kinetics2d integrates ([`rhs`]). ST's coefficients
//! ([`StCoefficients`]) and yaw and slip rates ([`st_rates`]) are written once, here: the fast
//! kernel (`crate::fast`) calls the same function, and the stiffness estimate
//! ([`DynamicInput::spectral_radius`], [`DynamicInput::fast_speed`]) uses their Jacobian
//! ([`DynamicInput::jacobian`]).
//!
//! The trigonometry and the blend's tanh are `kinetics2d-math`'s (within 2 ulp of std,
//! vectorizable), so the scalar step and the structure-of-arrays batch run the same kernels.

use kinetics2d_math::{atan, cos, sin_cos, tan, tanh};
use kinetics2d_state::G;

use crate::SingleTrackDynamicsParams;

/// Index of x (m) in the state array.
pub const X: usize = 0;
/// Index of y (m) in the state array.
pub const Y: usize = 1;
/// Index of the heading φ (rad).
pub const HEADING: usize = 2;
/// Index of the signed speed v of the centre of gravity (m/s).
pub const SPEED: usize = 3;
/// Index of the yaw rate φ̇ (rad/s).
pub const YAW_RATE: usize = 4;
/// Index of the slip angle β (rad).
pub const SLIP: usize = 5;

/// Centre of the blend from the kinematic to the dynamic model, m/s (`CommonRoad` STD's `v_s`).
pub const BLEND_SPEED: f64 = 0.2;
/// Width of the blend, m/s (`CommonRoad` STD's `v_b`).
pub const BLEND_WIDTH: f64 = 0.05;
/// Above this speed (m/s) the blend weight is exactly 1 in `f64` (`tanh(20)` rounds to 1) and
/// the model is `CommonRoad` ST bit for bit.
pub const DYNAMIC_SPEED: f64 = BLEND_SPEED + 20.0 * BLEND_WIDTH;
/// The smallest speed (m/s) the dynamic part is evaluated at inside the blend: below it the
/// dynamic part (weight < 0.02) uses this speed, which keeps its `1/v` terms bounded.
pub const DYNAMIC_SPEED_FLOOR: f64 = 0.1;
/// The bound on `ρ h` that [`DynamicInput::fast_speed`] guarantees (below
/// [`crate::MAX_RHO_H`] = 1, with room for rounding).
pub const FAST_RHO_H: f64 = 0.999;

/// Time constant (s) with which the kinematic part pulls the carried yaw rate and slip angle
/// onto their kinematic values (the wheel relaxation time of `CommonRoad` STD).
pub const RELAXATION_TIME: f64 = 0.02;

/// The weight of the dynamic model at signed speed `v` (m/s):
/// `w = ½ (tanh((v − 0.2)/0.05) + 1) · clamp(v / 0.05, 0, 1)`.
///
/// `CommonRoad` STD's tanh blend, multiplied by a ramp that makes it exactly 0 at standstill
/// and when reversing (where the dynamic model is unstable in continuous time), so a stopped
/// vehicle is exactly the kinematic model. Continuous; exactly 1 above [`DYNAMIC_SPEED`].
///
/// ```
/// use kinetics2d_single_track_dynamics::blend_weight;
/// assert_eq!(blend_weight(0.0), 0.0);
/// assert_eq!(blend_weight(-3.0), 0.0);
/// assert_eq!(blend_weight(0.2), 0.5);
/// assert_eq!(blend_weight(1.2), 1.0);
/// ```
#[must_use]
#[inline]
pub fn blend_weight(v: f64) -> f64 {
    if v >= DYNAMIC_SPEED {
        1.0
    } else if v <= 0.0 {
        0.0
    } else {
        0.5 * (tanh((v - BLEND_SPEED) / BLEND_WIDTH) + 1.0) * (v / BLEND_WIDTH).min(1.0)
    }
}

/// ST's coefficients under a step's load transfer, the one form every path uses them in
/// ([`st_rates`], [`DynamicInput::jacobian`], [`DynamicInput::fast_speed`]), with
/// `F_f = (g lr − a h)/L` and `F_r = (g lf + a h)/L` the axle loads per unit mass (m/s²).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct StCoefficients {
    /// `μ m / I_z`, 1/m².
    pub mu_m_iz: f64,
    /// `lf cf F_f δ`.
    pub front_steer: f64,
    /// `lr cr F_r − lf cf F_f`.
    pub cross: f64,
    /// `lf² cf F_f + lr² cr F_r`.
    pub yaw_damping: f64,
    /// μ.
    pub mu: f64,
    /// `cf F_f δ`.
    pub front_force: f64,
    /// `cr F_r + cf F_f`.
    pub slip_damping: f64,
}

/// The friction coefficient of the tire forces at the (held) acceleration `accel`: μ, or with
/// the friction ellipse `μ √max(0, 1 − (a / (μ g))²)` (tactics2d 0.1.9's `friction_ellipse`;
/// only for μ > 0).
#[must_use]
#[inline]
pub fn lateral_mu(params: &SingleTrackDynamicsParams, accel: f64) -> f64 {
    let mu = params.mu;
    if params.friction_ellipse && mu > 0.0 {
        let share = accel / (mu * G);
        mu * (1.0 - share * share).max(0.0).sqrt()
    } else {
        mu
    }
}

/// ST's yaw acceleration and slip-angle rate (the `φ̈`, `β̇` of [`dynamic_rhs`]), the one text
/// of these equations, where `per_v(x)` is `x / v`: a division in [`dynamic_rhs`] and [`rhs`],
/// a product with the stage's reciprocal speed in the fast kernel (three divisions per RK4
/// sub-step instead of twelve), which rounds differently (`tests/fast_path.rs` bounds the
/// difference of the steps).
#[inline(always)]
pub(crate) fn st_rates(
    c: &StCoefficients,
    per_v: impl Fn(f64) -> f64,
    yaw_rate: f64,
    beta: f64,
) -> (f64, f64) {
    let yaw_acc = c.mu_m_iz * (c.front_steer + c.cross * beta - per_v(c.yaw_damping * yaw_rate));
    let slip_rate = per_v(c.mu)
        * (c.front_force - c.slip_damping * beta + per_v(c.cross * yaw_rate))
        - yaw_rate;
    (yaw_acc, slip_rate)
}

/// The quantities of the right-hand side that are constant over a step (the action is held):
/// the ST coefficients with the load transfer of the step's acceleration, and the kinematic
/// slip angle and yaw rate per unit speed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DynamicInput {
    /// Longitudinal acceleration `v̇`, m/s² (also drives the load transfer).
    pub accel: f64,
    /// Steering angle δ, rad.
    pub steer: f64,
    /// Kinematic slip angle `β_k = atan(lr / L · tan δ)`, rad.
    pub beta_k: f64,
    /// Kinematic yaw rate per unit speed, `cos β_k · tan δ / L`, 1/m.
    pub yaw_per_speed_k: f64,
    /// The ST coefficients.
    pub(crate) st: StCoefficients,
}

impl DynamicInput {
    /// The step constants for `params`, acceleration `accel` (m/s²) and steering `steer` (rad).
    #[must_use]
    #[inline(always)]
    pub fn new(params: &SingleTrackDynamicsParams, accel: f64, steer: f64) -> Self {
        let (lf, lr, h) = (params.lf, params.lr, params.mass_height);
        let wheel_base = lf + lr;
        let ff = (G * lr - accel * h) / wheel_base;
        let fr = (G * lf + accel * h) / wheel_base;
        let tan_steer = tan(steer);
        let beta_k = atan(lr / wheel_base * tan_steer);
        let (lf_cf_ff, lr_cr_fr) = (lf * params.cf * ff, lr * params.cr * fr);
        let (cf_ff, cr_fr) = (params.cf * ff, params.cr * fr);
        let mu = lateral_mu(params, accel);
        Self {
            accel,
            steer,
            beta_k,
            yaw_per_speed_k: tan_steer * cos(beta_k) / wheel_base,
            st: StCoefficients {
                mu_m_iz: mu * params.mass / params.i_z,
                front_steer: lf_cf_ff * steer,
                cross: lr_cr_fr - lf_cf_ff,
                yaw_damping: lf * lf * params.cf * ff + lr * lr * params.cr * fr,
                mu,
                front_force: cf_ff * steer,
                slip_damping: cr_fr + cf_ff,
            },
        }
    }

    /// The speed (m/s) from which on a sub-step of at most `h` seconds is provably neither
    /// blended nor stiff: for every speed `v ≥ fast_speed(h)`, [`blend_weight`] is 1 (so
    /// [`rhs`] is [`dynamic_rhs`]) and `spectral_radius(v) · h ≤ 0.999`, so
    /// [`crate::SingleTrackDynamics::pieces`] is 1. `+∞` when no such speed exists.
    ///
    /// The spectral radius is bounded by the ∞-norm of the 2×2 block `A(v)` after a diagonal
    /// similarity `diag(1, s)` (which leaves ρ unchanged); its entries are bounded by
    /// `|a11| = c1/v`, `s |a12| = s c12`, `|a21| / s ≤ (c3/v² + 1) / s`, `|a22| = c2/v`, so
    /// `ρ(v) ≤ B(v) = max(c1/v + s c12, (c3/v² + 1)/s + c2/v)`, which falls with `v`. This solves
    /// `B(v) = 0.999/h` (numerically stable roots) and adds a relative margin of 1e-6, three
    /// orders of magnitude more than the rounding of the scalar path's exact `ρ` (at worst
    /// about 1e-8 relative, where the discriminant cancels). It needs no monotonicity of ρ
    /// itself. Computed once per step; the batch and the scalar step use it to skip the
    /// spectral radius, which never changes a result (`tests/fast_path.rs` checks it).
    #[must_use]
    pub fn fast_speed(&self, h: f64) -> f64 {
        let target = FAST_RHO_H / h;
        let StCoefficients {
            mu_m_iz,
            cross,
            yaw_damping,
            mu,
            slip_damping,
            ..
        } = self.st;
        let c1 = (mu_m_iz * yaw_damping).abs();
        let c2 = (mu * slip_damping).abs();
        // The diagonal similarity diag(1, s) leaves ρ unchanged and scales a12 by s and a21 by
        // 1/s; s = 1/√max(c12, 1) balances a large coupling a12 against |a21| ≈ 1.
        let c12 = (mu_m_iz * cross).abs();
        let s = 1.0 / c12.max(1.0).sqrt();
        let (c12, c3, one) = (c12 * s, (mu * cross).abs() / s, 1.0 / s);
        let rest = target - one;
        if !(target > c12 && rest > 0.0) {
            return f64::INFINITY;
        }
        // Row 1: c1/v + c12 <= target.
        let v1 = c1 / (target - c12);
        // Row 2: c3 u² + c2 u <= rest with u = 1/v, i.e. u <= 2 rest / (c2 + sqrt(c2² + 4 c3 rest)).
        let v2 = (c2 + (c2 * c2 + 4.0 * c3 * rest).sqrt()) / (2.0 * rest);
        let v = v1.max(v2) * (1.0 + 1e-6);
        // NaN (from non-finite inputs) becomes +∞: never fast.
        if v.is_nan() {
            f64::INFINITY
        } else {
            v.max(DYNAMIC_SPEED)
        }
    }

    /// The kinematic yaw rate at speed `v`, rad/s.
    #[must_use]
    #[inline]
    pub fn kinematic_yaw_rate(&self, v: f64) -> f64 {
        v * self.yaw_per_speed_k
    }

    /// The kinematic part's yaw acceleration and slip-angle rate: the derivative of the
    /// kinematic yaw rate under the held action, plus a relaxation of the carried values onto
    /// the kinematic ones with [`RELAXATION_TIME`].
    #[inline]
    fn kinematic_rates(&self, v: f64, yaw_rate: f64, beta: f64) -> (f64, f64) {
        (
            self.accel * self.yaw_per_speed_k
                + (self.kinematic_yaw_rate(v) - yaw_rate) / RELAXATION_TIME,
            (self.beta_k - beta) / RELAXATION_TIME,
        )
    }

    /// The Jacobian of [`dynamic_rhs`]'s `(φ̈, β̇)` over `(φ̇, β)` at speed `v` (they are affine
    /// in them): `[∂φ̈/∂φ̇, ∂φ̈/∂β, ∂β̇/∂φ̇, ∂β̇/∂β]`, the 2×2 block `A(v)` of
    /// [`DynamicInput::spectral_radius`] (`tests/fast_path.rs` checks it against differences of
    /// [`dynamic_rhs`]).
    #[must_use]
    #[inline]
    pub fn jacobian(&self, v: f64) -> [f64; 4] {
        let c = &self.st;
        [
            -c.mu_m_iz * c.yaw_damping / v,
            c.mu_m_iz * c.cross,
            c.mu * c.cross / (v * v) - 1.0,
            -c.mu * c.slip_damping / v,
        ]
    }

    /// An upper bound of the spectral radius (1/s) of the Jacobian of [`rhs`] at speed `v`.
    ///
    /// The Jacobian is block triangular: x, y and φ do not feed back and `v̇ = a` is constant,
    /// so its eigenvalues are 0 and those of the 2×2 block over `(φ̇, β)`,
    /// `w · A(v_d) − (1 − w)/τ · I`, computed here exactly.
    #[must_use]
    #[inline]
    pub fn spectral_radius(&self, v: f64) -> f64 {
        let w = blend_weight(v);
        let relax = (1.0 - w) / RELAXATION_TIME;
        if w == 0.0 {
            return relax;
        }
        let [a11, a12, a21, a22] = self.jacobian(v.max(DYNAMIC_SPEED_FLOOR));
        let (m11, m12, m21, m22) = (w * a11 - relax, w * a12, w * a21, w * a22 - relax);
        let half_trace = 0.5 * (m11 + m22);
        let det = m11 * m22 - m12 * m21;
        let disc = half_trace * half_trace - det;
        if disc >= 0.0 {
            half_trace.abs() + disc.sqrt()
        } else {
            det.abs().sqrt()
        }
    }
}

/// `CommonRoad` ST (vehiclemodels 3.0.2, its `|v| ≥ 0.1` branch) with the steering angle held:
/// `d/dt [x, y, φ, v, φ̇, β] = [v cos(φ+β), v sin(φ+β), φ̇, a, φ̈, β̇]` with
///
/// `φ̈ = μ m / I_z · (lf cf F_f δ + (lr cr F_r − lf cf F_f) β − (lf² cf F_f + lr² cr F_r) φ̇ / v)`,
/// `β̇ = μ / v · (cf F_f δ − (cr F_r + cf F_f) β + (lr cr F_r − lf cf F_f) φ̇ / v) − φ̇`,
///
/// `F_f = (g lr − a h)/L`, `F_r = (g lf + a h)/L`. The signed speed is used as is: singular at
/// `v = 0` and unstable for `v < 0`, as in `CommonRoad`; [`rhs`] is what the model integrates.
#[must_use]
#[inline(always)]
pub fn dynamic_rhs(state: &[f64; 6], input: &DynamicInput) -> [f64; 6] {
    let v = state[SPEED];
    let (sin, cos) = sin_cos(state[HEADING] + state[SLIP]);
    let (yaw_acc, slip_rate) = st_rates(&input.st, |x| x / v, state[YAW_RATE], state[SLIP]);
    [
        v * cos,
        v * sin,
        state[YAW_RATE],
        input.accel,
        yaw_acc,
        slip_rate,
    ]
}

/// The kinematic single-track model (`CommonRoad`'s `KS_cog`) in the dynamic state, with the
/// carried yaw rate and slip angle relaxing onto their kinematic values:
/// `[v cos(φ+β), v sin(φ+β), v cos β_k tan δ / L, a, φ̈_k, β̇_k]`.
#[must_use]
#[inline]
pub fn kinematic_rhs(state: &[f64; 6], input: &DynamicInput) -> [f64; 6] {
    let v = state[SPEED];
    let (sin, cos) = sin_cos(state[HEADING] + state[SLIP]);
    let (yaw_acc, slip_rate) = input.kinematic_rates(v, state[YAW_RATE], state[SLIP]);
    [
        v * cos,
        v * sin,
        input.kinematic_yaw_rate(v),
        input.accel,
        yaw_acc,
        slip_rate,
    ]
}

/// The model kinetics2d integrates: `w · dynamic + (1 − w) · kinematic` with
/// `w = `[`blend_weight`]`(v)`, the dynamic part evaluated at `max(v, 0.1)`. Positions always
/// move along the carried `φ + β`. Above [`DYNAMIC_SPEED`] this is [`dynamic_rhs`] bit for bit;
/// at standstill and when reversing it is [`kinematic_rhs`] bit for bit.
#[must_use]
#[inline]
pub fn rhs(state: &[f64; 6], input: &DynamicInput) -> [f64; 6] {
    let v = state[SPEED];
    let w = blend_weight(v);
    if w == 1.0 {
        return dynamic_rhs(state, input);
    }
    if w == 0.0 {
        return kinematic_rhs(state, input);
    }
    let (yaw_rate, beta) = (state[YAW_RATE], state[SLIP]);
    let (sin, cos) = sin_cos(state[HEADING] + beta);
    let vd = v.max(DYNAMIC_SPEED_FLOOR);
    let (dyn_acc, dyn_slip) = st_rates(&input.st, |x| x / vd, yaw_rate, beta);
    let (kin_acc, kin_slip) = input.kinematic_rates(v, yaw_rate, beta);
    let k = 1.0 - w;
    [
        v * cos,
        v * sin,
        w * yaw_rate + k * input.kinematic_yaw_rate(v),
        input.accel,
        w * dyn_acc + k * kin_acc,
        w * dyn_slip + k * kin_slip,
    ]
}
