//! The right-hand side of `CommonRoad`'s STD (vehiclemodels 3.0.2, `vehicle_dynamics_std`) with
//! the steering angle held, as a pure function, and the pieces the integrator reuses.
//!
//! State order: `[x, y, φ, v, φ̇, β, ω_f, ω_r]` (m, m, rad, m/s, rad/s, rad, rad/s, rad/s).
//! `CommonRoad`'s state has the steering angle δ as its third entry, driven by a steering rate;
//! here δ is held over an interval (the action) and is an argument, as is the steering rate
//! (0 in the model; `CommonRoad`'s low-speed kinematic branch uses it).

use kinetics2d_math::scalar;
use kinetics2d_state::G;
use kinetics2d_tire::{PreparedSlip, TireForces, TireModel};

use crate::SingleTrackDriftParams;

/// Speed below which the slip angles and β̇ of the dynamic part are zero, and the floor of
/// the wheel-speed denominator of the slip, m/s (`CommonRoad`'s `v_min = v_s / 2`).
pub const V_MIN: f64 = 0.1;
/// Centre of the tanh blend between the dynamic and the kinematic model, m/s (`v_s`).
pub const V_S: f64 = 0.2;
/// Width of the tanh blend, m/s (`v_b`).
pub const V_B: f64 = 0.05;
/// Relaxation time of the wheel speeds towards rolling in the kinematic part, s.
pub const WHEEL_RELAXATION: f64 = 0.02;

/// Vehicle constants, computed once per model.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Consts {
    pub lf: f64,
    pub lr: f64,
    pub l: f64,
    pub m: f64,
    pub h_s: f64,
    pub r: f64,
    pub i_z: f64,
    pub i_yw: f64,
    pub t_sb: f64,
    pub t_se: f64,
    /// `1/m`, `1/I_z`, `1/L`, `1/I_yw` (the same bits as `CommonRoad`'s `1 / m * (…)`).
    pub inv_m: f64,
    pub inv_i_z: f64,
    pub inv_l: f64,
    pub inv_i_yw: f64,
}

impl Consts {
    pub(crate) fn new<T>(p: &SingleTrackDriftParams<T>) -> Self {
        Self {
            lf: p.lf,
            lr: p.lr,
            l: p.lf + p.lr,
            m: p.mass,
            h_s: p.mass_height,
            r: p.radius,
            i_z: p.i_z,
            i_yw: p.i_yw,
            t_sb: p.t_sb,
            t_se: p.t_se,
            inv_m: 1.0 / p.mass,
            inv_i_z: 1.0 / p.i_z,
            inv_l: 1.0 / (p.lf + p.lr),
            inv_i_yw: 1.0 / p.i_yw,
        }
    }
}

/// Everything that is constant while the action is held: steering trigonometry, loads,
/// torques and the kinematic model's pieces.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Held {
    pub delta: f64,
    pub sin_d: f64,
    pub cos_d: f64,
    pub tan_d: f64,
    /// Steering rate u0, rad/s.
    pub steer_rate: f64,
    /// Acceleration u1, m/s².
    pub accel: f64,
    pub f_zf: f64,
    pub f_zr: f64,
    /// `T_sb T_B + T_se T_E`, N·m.
    pub torque_f: f64,
    /// `(1 − T_sb) T_B + (1 − T_se) T_E`, N·m.
    pub torque_r: f64,
    /// Kinematic slip angle `atan(tan δ lr / l)`.
    pub beta_k: f64,
    /// `cos β_k`.
    pub cos_bk: f64,
    /// `cos² δ`.
    pub cos2_d: f64,
    /// The kinematic β̇ (`d_beta_ks`), rad/s.
    pub d_beta_ks: f64,
}

impl Held {
    pub(crate) fn new(c: &Consts, delta: f64, accel: f64, steer_rate: f64) -> Self {
        let (sin_d, cos_d) = scalar::sin_cos(delta);
        let tan_d = delta.tan();
        let (t_b, t_e) = if accel > 0.0 {
            (0.0, c.m * c.r * accel)
        } else {
            (c.m * c.r * accel, 0.0)
        };
        let beta_k = scalar::atan(tan_d * c.lr / c.l);
        let cos2_d = cos_d * cos_d;
        let t = tan_d * tan_d * c.lr / c.l;
        Self {
            delta,
            sin_d,
            cos_d,
            tan_d,
            steer_rate,
            accel,
            f_zf: c.m * (-accel * c.h_s + G * c.lr) / (c.lr + c.lf),
            f_zr: c.m * (accel * c.h_s + G * c.lf) / (c.lr + c.lf),
            torque_f: c.t_sb * t_b + c.t_se * t_e,
            torque_r: (1.0 - c.t_sb) * t_b + (1.0 - c.t_se) * t_e,
            beta_k,
            cos_bk: scalar::cos(beta_k),
            cos2_d,
            d_beta_ks: (c.lr * steer_rate) / (c.l * cos2_d * (1.0 + t * t)),
        }
    }
}

/// The blend weight of the dynamic model, `0.5 (tanh((v − v_s)/v_b) + 1)`.
#[inline]
pub(crate) fn blend_weight(v: f64) -> f64 {
    let z = (v - V_S) / V_B;
    // tanh(z) rounds to exactly 1 for z > 19.1: skip the call there (same bits).
    if z > 20.0 {
        1.0
    } else {
        0.5 * (z.tanh() + 1.0)
    }
}

/// Per-axle kinematic quantities of a body state: slip angles and wheel-centre speeds.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kinematics {
    pub sin_b: f64,
    pub cos_b: f64,
    pub alpha_f: f64,
    pub alpha_r: f64,
    pub u_wf: f64,
    pub u_wr: f64,
}

#[inline]
pub(crate) fn kinematics(c: &Consts, h: &Held, v: f64, psi_dot: f64, beta: f64) -> Kinematics {
    let (sin_b, cos_b) = scalar::sin_cos(beta);
    let (alpha_f, alpha_r) = if v > V_MIN {
        (
            scalar::atan((v * sin_b + psi_dot * c.lf) / (v * cos_b)) - h.delta,
            scalar::atan((v * sin_b - psi_dot * c.lr) / (v * cos_b)),
        )
    } else {
        (0.0, 0.0)
    };
    Kinematics {
        sin_b,
        cos_b,
        alpha_f,
        alpha_r,
        u_wf: (v * cos_b * h.cos_d + (v * sin_b + c.lf * psi_dot) * h.sin_d).max(0.0),
        u_wr: (v * cos_b).max(0.0),
    }
}

/// The longitudinal slip `1 − R ω / max(u_w, v_min)`.
#[inline]
pub(crate) fn slip(c: &Consts, omega: f64, u_w: f64) -> f64 {
    1.0 - c.r * omega / u_w.max(V_MIN)
}

/// The derivatives of the six body states `[x, y, φ, v, φ̇, β]` at the body state `b`, whose
/// [`kinematics`] are `k`, and the longitudinal slips prepared with the axle loads
/// (`tire.prepare(s, 0, F_z)`).
#[inline]
pub(crate) fn body<T: TireModel>(
    c: &Consts,
    h: &Held,
    tire: &T,
    b: &[f64; 6],
    k: &Kinematics,
    front: &PreparedSlip,
    rear: &PreparedSlip,
) -> [f64; 6] {
    body_with(c, h, b, k, |alpha_f, alpha_r| {
        let [f, r] = tire.forces_prepared_pair(&[*front, *rear], [alpha_f, alpha_r]);
        (f, r)
    })
}

/// [`body`] with the tire forces `(front, rear)` from the slip angles `(α_f, α_r)`.
#[inline]
fn body_with(
    c: &Consts,
    h: &Held,
    b: &[f64; 6],
    k: &Kinematics,
    forces: impl FnOnce(f64, f64) -> (TireForces, TireForces),
) -> [f64; 6] {
    let [_, _, psi, v, psi_dot, beta] = *b;
    // Independent of the tire forces: first, so that the processor overlaps it with them.
    let (sin_m, cos_m) = scalar::sin_cos(beta + psi);
    let (ff, fr) = forces(k.alpha_f, k.alpha_r);
    let (f_xf, f_yf, f_xr, f_yr) = (ff.fx, ff.fy, fr.fx, fr.fy);
    // sin(δ − β), cos(δ − β) from the held sin δ, cos δ (equal to rounding, two calls fewer).
    let sin_db = h.sin_d * k.cos_b - h.cos_d * k.sin_b;
    let cos_db = h.cos_d * k.cos_b + h.sin_d * k.sin_b;
    let d_v = c.inv_m * (-f_yf * sin_db + f_yr * k.sin_b + f_xr * k.cos_b + f_xf * cos_db);
    let dd_psi = c.inv_i_z * (f_yf * h.cos_d * c.lf - f_yr * c.lr + f_xf * h.sin_d * c.lf);
    let d_beta = if v > V_MIN {
        -psi_dot
            + 1.0 / (c.m * v) * (f_yf * cos_db + f_yr * k.cos_b - f_xr * k.sin_b + f_xf * sin_db)
    } else {
        0.0
    };
    // Kinematic model (CommonRoad's KS_cog and its low-speed β̇, ψ̈).
    let yaw_ks = v * h.cos_bk * h.tan_d / c.l;
    let dd_psi_ks = c.inv_l
        * (h.accel * k.cos_b * h.tan_d - v * k.sin_b * h.d_beta_ks * h.tan_d
            + v * k.cos_b * h.steer_rate / h.cos2_d);
    let w = blend_weight(v);
    let w_ks = 1.0 - w;
    [
        v * cos_m,
        v * sin_m,
        w * psi_dot + w_ks * yaw_ks,
        w * d_v + w_ks * h.accel,
        w * dd_psi + w_ks * dd_psi_ks,
        w * d_beta + w_ks * h.d_beta_ks,
    ]
}

/// One axle's wheel-speed derivative ω̇ and its derivative with respect to ω, ∂ω̇/∂ω (1/s²
/// and 1/s), at the blend weight `w`, the axle's slip angle, wheel-centre speed, load and
/// drive/brake torque.
///
/// The dynamic part is zero for a negative ω and the kinematic relaxation uses `max(ω, 0)`, as
/// in `CommonRoad`.
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn wheel<T: TireModel>(
    c: &Consts,
    tire: &T,
    w: f64,
    omega: f64,
    alpha: f64,
    u_w: f64,
    f_z: f64,
    torque: f64,
) -> (f64, f64) {
    let s = slip(c, omega, u_w);
    let (f_x, slope) = tire.longitudinal_force_and_slope(s, alpha, 0.0, f_z);
    wheel_rate(c, w, omega, u_w, torque, f_x, slope)
}

/// [`wheel`] from the tire's longitudinal force `f_x` (N) and slope `∂F_x/∂s` (N) at the slip
/// [`slip`]`(c, omega, u_w)`.
#[inline]
pub(crate) fn wheel_rate(
    c: &Consts,
    w: f64,
    omega: f64,
    u_w: f64,
    torque: f64,
    f_x: f64,
    slope: f64,
) -> (f64, f64) {
    let denom = u_w.max(V_MIN);
    let (dyn_rate, dyn_jac) = if omega >= 0.0 {
        (
            c.inv_i_yw * (-c.r * f_x + torque),
            c.r * c.r * slope / (c.i_yw * denom),
        )
    } else {
        (0.0, 0.0)
    };
    let ks_rate = (1.0 / WHEEL_RELAXATION) * (u_w / c.r - omega.max(0.0));
    let w_ks = 1.0 - w;
    (
        w * dyn_rate + w_ks * ks_rate,
        w * dyn_jac - w_ks / WHEEL_RELAXATION,
    )
}

/// The right-hand side of the drift model: `CommonRoad` 3.0.2 STD with the steering angle
/// `steer` (rad) held, the acceleration `accel` (m/s², already clipped: no constraint is
/// applied here) and the steering rate `steer_rate` (rad/s; 0 in the model, where δ is held).
///
/// `x = [x, y, φ, v, φ̇, β, ω_f, ω_r]`; the result is its time derivative in the same order.
/// The parameters are used as given (no validation): lf, lr, mass, `mass_height` (`CommonRoad`'s
/// `h_s`), radius, `t_sb`, `t_se`, tire, `i_z`, `i_yw`. Pure: `x` is not modified (`CommonRoad`
/// writes `max(0, ω)` back into its argument).
///
/// ```
/// use kinetics2d_single_track_drift::{SingleTrackDriftParams, derivatives};
/// let p = SingleTrackDriftParams::bmw_320i();
/// // Rolling straight at 10 m/s without throttle: the speed barely changes.
/// let x = [0.0, 0.0, 0.0, 10.0, 0.0, 0.0, 10.0 / 0.344, 10.0 / 0.344];
/// let f = derivatives(&p, &x, 0.0, 0.0, 0.0);
/// assert!((f[0] - 10.0).abs() < 1e-12 && f[3].abs() < 1.0);
/// ```
#[must_use]
pub fn derivatives<T: TireModel>(
    params: &SingleTrackDriftParams<T>,
    x: &[f64; 8],
    steer: f64,
    accel: f64,
    steer_rate: f64,
) -> [f64; 8] {
    let c = Consts::new(params);
    let h = Held::new(&c, steer, accel, steer_rate);
    let b = [x[0], x[1], x[2], x[3], x[4], x[5]];
    let k = kinematics(&c, &h, x[3], x[4], x[5]);
    let tire = &params.tire;
    let (s_f, s_r) = (slip(&c, x[6], k.u_wf), slip(&c, x[7], k.u_wr));
    // TireModel::forces, exactly as CommonRoad composes the four formulas.
    let fb = body_with(&c, &h, &b, &k, |alpha_f, alpha_r| {
        (
            tire.forces(s_f, alpha_f, 0.0, h.f_zf),
            tire.forces(s_r, alpha_r, 0.0, h.f_zr),
        )
    });
    let w = blend_weight(x[3]);
    let (d_wf, _) = wheel(
        &c,
        &params.tire,
        w,
        x[6],
        k.alpha_f,
        k.u_wf,
        h.f_zf,
        h.torque_f,
    );
    let (d_wr, _) = wheel(
        &c,
        &params.tire,
        w,
        x[7],
        k.alpha_r,
        k.u_wr,
        h.f_zr,
        h.torque_r,
    );
    [fb[0], fb[1], fb[2], fb[3], fb[4], fb[5], d_wf, d_wr]
}

/// The wheel speeds of rolling without slip, rad/s (`CommonRoad`'s `init_std`):
/// `ω_f = v cos β cos δ / R`, `ω_r = v cos β / R`, floored at 0 (wheels never spin backwards
/// in this model).
#[must_use]
pub fn rolling_wheel_speeds(speed: f64, slip_angle: f64, steer: f64, radius: f64) -> (f64, f64) {
    let vc = speed * scalar::cos(slip_angle);
    (
        (vc * scalar::cos(steer) / radius).max(0.0),
        (vc / radius).max(0.0),
    )
}
