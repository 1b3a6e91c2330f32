//! The equations: the right-hand side of `CommonRoad`'s STD (vehiclemodels 3.0.2,
//! `vehicle_dynamics_std`) with the steering angle held, in the pieces the integrator evaluates
//! (kinematics, body rates from the tire forces, wheel rates), and the public pure function
//! [`derivatives`] composed of them.
//!
//! State order: `[x, y, φ, v, φ̇, β, ω_f, ω_r]` (m, m, rad, m/s, rad/s, rad, rad/s, rad/s).
//! `CommonRoad`'s state has the steering angle δ as its third entry, driven by a steering rate;
//! here δ is held over an interval (the action) and is an argument, as is the steering rate
//! (0 in the model; `CommonRoad`'s low-speed kinematic branch uses it).
//!
//! The pieces are written once, generic over the lane type ([`Lane`]): the scalar step evaluates
//! them on `f64` (one vehicle, its two axles as the two lanes of a vector), the batch on lanes of
//! vehicles, every lane bit for bit the scalar evaluation.

use kinetics2d_math::{Real, scalar};
use kinetics2d_state::G;
use kinetics2d_tire::{TireForces, TireModel};

use crate::SingleTrackDriftParams;
use crate::lane::Lane;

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
/// torques and the kinematic model's pieces (of one vehicle, or lanes of vehicles).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Held<R: Lane = f64> {
    pub delta: R,
    pub sin_d: R,
    pub cos_d: R,
    pub tan_d: R,
    /// Steering rate u0, rad/s.
    pub steer_rate: R,
    /// Acceleration u1, m/s².
    pub accel: R,
    /// Axle loads `(F_zf, F_zr)`, N.
    pub load: R::Axles,
    /// Drive/brake torques `(T_sb T_B + T_se T_E, (1 − T_sb) T_B + (1 − T_se) T_E)`, N·m.
    pub torque: R::Axles,
    /// Kinematic slip angle `atan(tan δ lr / l)`.
    pub beta_k: R,
    /// `cos β_k`.
    pub cos_bk: R,
    /// `cos² δ`.
    pub cos2_d: R,
    /// The kinematic β̇ (`d_beta_ks`), rad/s.
    pub d_beta_ks: R,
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
            load: f64::axles(
                c.m * (-accel * c.h_s + G * c.lr) / (c.lr + c.lf),
                c.m * (accel * c.h_s + G * c.lf) / (c.lr + c.lf),
            ),
            torque: f64::axles(
                c.t_sb * t_b + c.t_se * t_e,
                (1.0 - c.t_sb) * t_b + (1.0 - c.t_se) * t_e,
            ),
            beta_k,
            cos_bk: scalar::cos(beta_k),
            cos2_d,
            d_beta_ks: (c.lr * steer_rate) / (c.l * cos2_d * (1.0 + t * t)),
        }
    }
}

impl<L: Lane> Held<L> {
    /// The lanes `lane(0), lane(1), ...` side by side.
    pub(crate) fn gather(lane: impl Fn(usize) -> Held) -> Self {
        let pick = |g: &dyn Fn(&Held) -> f64| L::from_fn(|i| g(&lane(i)));
        Self {
            delta: pick(&|h| h.delta),
            sin_d: pick(&|h| h.sin_d),
            cos_d: pick(&|h| h.cos_d),
            tan_d: pick(&|h| h.tan_d),
            steer_rate: pick(&|h| h.steer_rate),
            accel: pick(&|h| h.accel),
            load: L::axles(pick(&|h| f64::front(h.load)), pick(&|h| f64::rear(h.load))),
            torque: L::axles(
                pick(&|h| f64::front(h.torque)),
                pick(&|h| f64::rear(h.torque)),
            ),
            beta_k: pick(&|h| h.beta_k),
            cos_bk: pick(&|h| h.cos_bk),
            cos2_d: pick(&|h| h.cos2_d),
            d_beta_ks: pick(&|h| h.d_beta_ks),
        }
    }
}

/// The blend weight of the dynamic model, `0.5 (tanh((v − v_s)/v_b) + 1)`.
#[inline(always)]
pub(crate) fn blend_weight<R: Real>(v: R) -> R {
    let z = (v - V_S) / V_B;
    // tanh(z) rounds to exactly 1 for z > 19.1: skip the call there (same bits).
    R::choose(
        z.gt(R::splat(20.0)),
        || R::splat(1.0),
        || (z.tanh() + 1.0) * 0.5,
    )
}

/// Per-axle kinematic quantities of a body state: slip angles and wheel-centre speeds.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Kinematics<R: Lane> {
    pub sin_b: R,
    pub cos_b: R,
    /// `(α_f, α_r)`, rad.
    pub alpha: R::Axles,
    /// Wheel-centre speeds `(u_wf, u_wr)`, m/s (not negative).
    pub u: R::Axles,
}

/// The [`Kinematics`] at speed `v`, yaw rate `psi_dot` and slip angle `beta`.
#[inline(always)]
pub(crate) fn kinematics<R: Lane>(
    c: &Consts,
    h: &Held<R>,
    v: R,
    psi_dot: R,
    beta: R,
) -> Kinematics<R> {
    let (sin_b, cos_b) = beta.sin_cos();
    let moving = v.gt(R::splat(V_MIN));
    let along = v * cos_b;
    let across = v * sin_b;
    // Both arctangents side by side (at or below v_min their arguments may be NaN: selected
    // away).
    let t = (R::axles(across + psi_dot * c.lf, across - psi_dot * c.lr) / R::axles(along, along))
        .atan();
    let alpha = R::Axles::select(
        R::on_axles(moving),
        t - R::axles(h.delta, R::splat(0.0)),
        R::Axles::splat(0.0),
    );
    let u = R::axles(along * h.cos_d + (across + psi_dot * c.lf) * h.sin_d, along);
    Kinematics {
        sin_b,
        cos_b,
        alpha,
        u: u.max(R::Axles::splat(0.0)),
    }
}

/// The longitudinal slip `1 − R ω / max(u_w, v_min)` of both axles.
#[inline(always)]
pub(crate) fn slip<A: Real>(c: &Consts, omega: A, u: A) -> A {
    A::splat(1.0) - omega * c.r / u.max(A::splat(V_MIN))
}

/// The time derivatives of the heading, speed, yaw rate and slip angle (the body's rates; the
/// positions move along `v (cos(φ + β), sin(φ + β))`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct BodyRates<R> {
    pub heading: R,
    pub speed: R,
    pub yaw_rate: R,
    pub slip: R,
}

/// The body rates at speed `v`, yaw rate `psi_dot`, kinematics `k` and the tire forces
/// `(front, rear)` in `f` (`CommonRoad`'s dynamic part blended with its kinematic one).
#[inline(always)]
pub(crate) fn body_rates<R: Lane>(
    c: &Consts,
    h: &Held<R>,
    v: R,
    psi_dot: R,
    k: &Kinematics<R>,
    f: &TireForces<R::Axles>,
) -> BodyRates<R> {
    let (f_xf, f_xr) = (R::front(f.fx), R::rear(f.fx));
    let (f_yf, f_yr) = (R::front(f.fy), R::rear(f.fy));
    let (sin_b, cos_b) = (k.sin_b, k.cos_b);
    // sin(δ − β), cos(δ − β) from the held sin δ, cos δ (equal to rounding, two calls fewer).
    let sin_db = h.sin_d * cos_b - h.cos_d * sin_b;
    let cos_db = h.cos_d * cos_b + h.sin_d * sin_b;
    let d_v = (-f_yf * sin_db + f_yr * sin_b + f_xr * cos_b + f_xf * cos_db) * c.inv_m;
    let dd_psi = (f_yf * h.cos_d * c.lf - f_yr * c.lr + f_xf * h.sin_d * c.lf) * c.inv_i_z;
    let zero = R::splat(0.0);
    let d_beta = R::select(
        v.gt(R::splat(V_MIN)),
        -psi_dot
            + R::splat(1.0) / (v * c.m)
                * (f_yf * cos_db + f_yr * cos_b - f_xr * sin_b + f_xf * sin_db),
        zero,
    );
    // Kinematic model (CommonRoad's KS_cog and its low-speed β̇, ψ̈).
    let yaw_ks = v * h.cos_bk * h.tan_d / c.l;
    let dd_psi_ks = (h.accel * cos_b * h.tan_d - v * sin_b * h.d_beta_ks * h.tan_d
        + v * cos_b * h.steer_rate / h.cos2_d)
        * c.inv_l;
    let w = blend_weight(v);
    let w_ks = R::splat(1.0) - w;
    BodyRates {
        heading: w * psi_dot + w_ks * yaw_ks,
        speed: w * d_v + w_ks * h.accel,
        yaw_rate: w * dd_psi + w_ks * dd_psi_ks,
        slip: w * d_beta + w_ks * h.d_beta_ks,
    }
}

/// Both axles' wheel-speed derivatives ω̇ and their derivatives with respect to ω, ∂ω̇/∂ω
/// (1/s² and 1/s), at the blend weight `w`, wheel-centre speeds `u`, torques and the tire's
/// longitudinal forces `f_x` and slopes `∂F_x/∂s` at the slip [`slip`]`(c, omega, u)`.
///
/// The dynamic part is zero for a negative ω and the kinematic relaxation uses `max(ω, 0)`, as
/// in `CommonRoad`.
#[inline(always)]
pub(crate) fn wheel_rates<R: Lane>(
    c: &Consts,
    w: R,
    omega: R::Axles,
    u: R::Axles,
    torque: R::Axles,
    f_x: R::Axles,
    slope: R::Axles,
) -> (R::Axles, R::Axles) {
    let zero = R::Axles::splat(0.0);
    let spinning = omega.ge(zero);
    let denom = u.max(R::Axles::splat(V_MIN));
    let dyn_rate = R::Axles::select(spinning, (-f_x * c.r + torque) * c.inv_i_yw, zero);
    let dyn_jac = R::Axles::select(spinning, slope * (c.r * c.r) / (denom * c.i_yw), zero);
    let ks_rate = (u / c.r - omega.max(zero)) * (1.0 / WHEEL_RELAXATION);
    let w = R::axles(w, w);
    let w_ks = R::Axles::splat(1.0) - w;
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
    let [_, _, psi, v, psi_dot, beta, omega_f, omega_r] = *x;
    let k = kinematics(&c, &h, v, psi_dot, beta);
    let omega = f64::axles(omega_f, omega_r);
    let s = slip(&c, omega, k.u);
    // TireModel::forces of both axles (exactly as CommonRoad composes the four formulas).
    let tire = &params.tire;
    let f = tire.forces_lanes(s, k.alpha, Real::splat(0.0), h.load);
    let rates = body_rates(&c, &h, v, psi_dot, &k, &f);
    let (sin_m, cos_m) = scalar::sin_cos(beta + psi);
    let w = blend_weight(v);
    let (d_omega, _) = wheel_rates(&c, w, omega, k.u, h.torque, f.fx, Real::splat(0.0));
    [
        v * cos_m,
        v * sin_m,
        rates.heading,
        rates.speed,
        rates.yaw_rate,
        rates.slip,
        f64::front(d_omega),
        f64::rear(d_omega),
    ]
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
