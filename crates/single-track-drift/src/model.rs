//! The drift model: construction, the stiff-aware sub-step loop, the State and seed step forms
//! (verification: `verify.rs`).

use kinetics2d_integrate::{Euler, Integrator, Rk4, Schedule, SingleTrackBackend, crossing_time};
use kinetics2d_math::scalar;
use kinetics2d_state::{
    DVec2, G, ModelCore, PhysicsModel, RangeKind, RangeRule, Result, State, Step, VehicleAction,
    advance_frame, check_finite, check_non_negative, check_positive, clamp_opt, resolve_interval,
    wrap_to_two_pi,
};
use kinetics2d_tire::{MagicFormula, PreparedSlip, TireModel};
use kinetics2d_verify::Tolerance;

use crate::SingleTrackDriftParams;
use crate::rhs::{
    Consts, Held, Kinematics, V_MIN, blend_weight, body, kinematics, rolling_wheel_speeds, slip,
    wheel, wheel_rate,
};

/// Largest number of pieces a sub-step is cut into where the body states are stiff.
const MAX_SPLIT: u32 = 64;

/// What one step of the seed form returns (the seed's 5-tuple
/// `(state, omega_wf, omega_wr, accel, delta)`, named).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriftStep {
    /// The state at `frame + interval`; it carries the wheel speeds as well.
    pub state: State,
    /// Front wheel speed at the end of the step, rad/s (never negative).
    pub omega_front: f64,
    /// Rear wheel speed at the end of the step, rad/s (never negative).
    pub omega_rear: f64,
    /// The action applied (clipped to `accel_range` and `steer_range`).
    pub action: VehicleAction,
}

impl DriftStep {
    /// The seed's tuple `(state, omega_wf, omega_wr, accel, delta)`.
    #[must_use]
    pub fn into_tuple(self) -> (State, f64, f64, f64, f64) {
        (
            self.state,
            self.omega_front,
            self.omega_rear,
            self.action.accel,
            self.action.steer,
        )
    }
}

/// `CommonRoad`'s single-track drift model (STD), with the steering angle held per interval.
///
/// See the crate documentation for the equations and for how the stiff wheel dynamics are
/// integrated.
#[derive(Debug, Clone, Copy)]
pub struct SingleTrackDrift<T = MagicFormula> {
    core: ModelCore<SingleTrackDriftParams<T>>,
    pub(crate) consts: Consts,
    /// `g · c_y · max(1, m lf lr / I_z)`, m/s²: the body's lateral stiffness times the speed
    /// (the longitudinal slips are held within a body step, so the slip stiffness does not
    /// enter).
    body_stiffness: f64,
    /// The largest force per unit load the tire gave over a grid of slips (for verification).
    pub(crate) force_ratio: f64,
    tolerance: Tolerance,
}

/// The tire's cornering stiffness per unit load at the static loads (for the stiffness
/// estimate) and its largest force per unit load over a grid (for `verify_state`).
fn tire_figures<T: TireModel>(c: &Consts, tire: &T) -> (f64, f64) {
    let loads = [c.m * G * c.lr / c.l, c.m * G * c.lf / c.l];
    let eps = 1e-4;
    let (mut c_y, mut ratio) = (0.0f64, 0.0f64);
    for f_z in loads {
        let dy = tire.forces(0.0, eps, 0.0, f_z).fy - tire.forces(0.0, -eps, 0.0, f_z).fy;
        c_y = c_y.max((dy / (2.0 * eps * f_z)).abs());
        for s in [
            -1e4, -1e3, -100.0, -10.0, -3.0, -1.0, -0.5, -0.3, -0.15, -0.1, -0.05, 0.0, 0.05, 0.1,
            0.15, 0.3, 0.5, 1.0,
        ] {
            for a in [
                0.0, 0.05, -0.05, 0.15, -0.15, 0.3, -0.3, 0.6, -0.6, 1.0, -1.0, 1.5, -1.5,
            ] {
                for scale in [0.5, 1.0, 2.0] {
                    let f = tire.forces(s, a, 0.0, f_z * scale);
                    let r = f.fx.hypot(f.fy) / (f_z * scale);
                    if r.is_finite() {
                        ratio = ratio.max(r);
                    }
                }
            }
        }
    }
    let k_yaw = (c.m * c.lf * c.lr / c.i_z).max(1.0);
    (G * c_y * k_yaw, ratio)
}

impl<T: TireModel + Copy> SingleTrackDrift<T> {
    /// The same model with other verification tolerances (default: [`Tolerance::default`]).
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: Tolerance) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// The verification tolerances.
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        self.tolerance
    }

    /// The seed form `step(state, omega_wf, omega_wr, accel, delta, interval)`: the wheel
    /// speeds given here (rad/s) are used instead of the state's; a negative one is read as 0
    /// (as `CommonRoad` does). The returned state carries the new wheel speeds as well.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the field, [`Error::InvalidMilliseconds`] for a zero
    /// interval, [`Error::FrameOverflow`], [`Error::Overflow`] for inputs too large for f64.
    ///
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::FrameOverflow`]: kinetics2d_state::Error::FrameOverflow
    /// [`Error::Overflow`]: kinetics2d_state::Error::Overflow
    pub fn step_with_wheels(
        &self,
        state: &State,
        omega_wf: f64,
        omega_wr: f64,
        accel: f64,
        delta: f64,
        interval: Option<u32>,
    ) -> Result<DriftStep> {
        check_finite("omega_wf", omega_wf)?;
        check_finite("omega_wr", omega_wr)?;
        self.step_impl(state, Some((omega_wf, omega_wr)), accel, delta, interval)
    }

    fn step_impl(
        &self,
        state: &State,
        wheels: Option<(f64, f64)>,
        accel: f64,
        delta: f64,
        interval: Option<u32>,
    ) -> Result<DriftStep> {
        state.validate()?;
        check_finite("accel", accel)?;
        check_finite("steer", delta)?;
        let interval = resolve_interval(interval, self.interval())?;
        let frame = advance_frame(state.frame, interval)?;
        let schedule = Schedule::with_delta_t(interval, self.delta_t())?;
        let VehicleAction {
            accel,
            steer: delta,
        } = self.limits().clip(VehicleAction::new(accel, delta));
        let c = &self.consts;
        let held = self.held(accel, delta);

        let v = clamp_opt(self.limits().speed, state.speed);
        let beta = state.slip_angle.unwrap_or(held.beta_k);
        let psi_dot = state
            .yaw_rate
            .unwrap_or_else(|| v * held.cos_bk * held.tan_d / c.l);
        let (roll_f, roll_r) = rolling_wheel_speeds(v, beta, delta, c.r);
        let (omega_f, omega_r) = match wheels {
            Some(w) => w,
            None => (
                state.omega_front.unwrap_or(roll_f),
                state.omega_rear.unwrap_or(roll_r),
            ),
        };
        let x = [
            state.position.x,
            state.position.y,
            state.heading,
            v,
            psi_dot,
            beta,
            omega_f.max(0.0),
            omega_r.max(0.0),
        ];
        let [px, py, psi, v, psi_dot, beta, omega_f, omega_r] = self.motion(x, &held, schedule);
        let (sin_m, cos_m) = scalar::sin_cos(psi + beta);
        let (sin_h, cos_h) = scalar::sin_cos(psi);
        let out = State {
            frame,
            position: DVec2::new(px, py),
            heading: wrap_to_two_pi(psi),
            velocity: DVec2::new(v * cos_m, v * sin_m),
            speed: v,
            accel,
            acceleration: DVec2::new(accel * cos_h, accel * sin_h),
            yaw_rate: Some(psi_dot),
            slip_angle: Some(beta),
            omega_front: Some(omega_f),
            omega_rear: Some(omega_r),
        }
        .validate_output()?;
        Ok(DriftStep {
            state: out,
            omega_front: omega_f,
            omega_rear: omega_r,
            action: VehicleAction::new(accel, delta),
        })
    }

    /// Integrates the full state over one step's schedule.
    /// The motion of one step from `x` (speed already clamped, wheel speeds non-negative) under
    /// the held action, per the backend: the kernel the scalar step and every agent of the batch
    /// step run.
    #[inline]
    pub(crate) fn motion(&self, x: [f64; 8], held: &Held, schedule: Schedule) -> [f64; 8] {
        match self.params().backend {
            SingleTrackBackend::Euler => self.advance::<Euler>(x, held, schedule),
            SingleTrackBackend::Rk4 => self.advance::<Rk4>(x, held, schedule),
        }
    }

    /// The held quantities of a clipped action `(accel, delta)`.
    #[inline]
    pub(crate) fn held(&self, accel: f64, delta: f64) -> Held {
        Held::new(&self.consts, delta, accel, 0.0)
    }

    fn advance<I: Integrator>(&self, x: [f64; 8], held: &Held, schedule: Schedule) -> [f64; 8] {
        // RK4 is monotone and stable on the negative real axis up to |λ h| ≈ 2.78, Euler up
        // to 1 (monotone) and 2 (stable).
        let limit = if I::ORDER >= 4 { 2.0 } else { 1.0 };
        let mut b = [x[0], x[1], x[2], x[3], x[4], x[5]];
        let (mut wf, mut wr) = (x[6], x[7]);
        for h in schedule {
            let rho = blend_weight(b[3]) * self.body_stiffness / b[3].abs().max(V_MIN);
            let pieces = split_count(rho * h / limit);
            let hh = h / f64::from(pieces);
            for _ in 0..pieces {
                let (s_f, s_r, k);
                (wf, wr, (s_f, s_r), k) = self.wheel_step(held, &b, wf, wr, hh);
                let tire = &self.params().tire;
                let [front, rear] =
                    tire.prepare_pair([s_f, s_r], [0.0, 0.0], [held.f_zf, held.f_zr]);
                let slips = (front, rear);
                b = self.body_step::<I>(held, &b, &k, &slips, hh);
            }
        }
        [b[0], b[1], b[2], b[3], b[4], b[5], wf, wr]
    }

    /// One explicit step of the body states with the longitudinal slips held (the wheels
    /// settle on their slip much faster than the body moves), stopping the speed at the end of
    /// its range inside the step. `k0` are the [`kinematics`] of `b` (the wheel step computed
    /// them): the first stage reuses them.
    #[inline]
    fn body_step<I: Integrator>(
        &self,
        held: &Held,
        b: &[f64; 6],
        k0: &Kinematics,
        (front, rear): &(PreparedSlip, PreparedSlip),
        h: f64,
    ) -> [f64; 6] {
        let c = &self.consts;
        let tire = &self.params().tire;
        let at = |s: &[f64; 6]| kinematics(c, held, s[3], s[4], s[5]);
        // The first evaluation is at `b`, whose kinematics are known.
        let mut first = Some(*k0);
        let mut f = |s: &[f64; 6]| {
            let k = first.take().unwrap_or_else(|| at(s));
            body(c, held, tire, s, &k, front, rear)
        };
        let next = I::step(&mut f, b, h);
        let Some(range) = self.limits().speed else {
            return next;
        };
        if range.contains(next[3]) && range.contains(b[3]) {
            return next;
        }
        // The speed leaves its range within this sub-step: integrate up to the crossing (the
        // speed taken as linear over the sub-step), then hold the speed at the limit.
        let v0 = range.clamp(b[3]);
        let rate = (next[3] - v0) / h;
        let Some((t_cross, limit)) = crossing_time(v0, rate, h, range) else {
            let mut next = next;
            next[3] = range.clamp(next[3]);
            return next;
        };
        let mut s = *b;
        s[3] = v0;
        if t_cross > 0.0 {
            s = I::step(&mut f, &s, t_cross);
        }
        s[3] = limit;
        let rest = h - t_cross;
        if rest > 0.0 {
            let pinned = |s: &[f64; 6]| {
                let mut d = body(c, held, tire, s, &at(s), front, rear);
                d[3] = 0.0;
                d
            };
            s = I::step(pinned, &s, rest);
        }
        s[3] = limit;
        s
    }

    /// The backward-Euler update of both wheel speeds over `h` with the body state `b` held
    /// (see [`backward_euler_wheels`]), the slips at the new wheel speeds, and the kinematics of
    /// `b`.
    #[inline]
    fn wheel_step(
        &self,
        held: &Held,
        b: &[f64; 6],
        wf: f64,
        wr: f64,
        h: f64,
    ) -> (f64, f64, (f64, f64), Kinematics) {
        let c = &self.consts;
        let tire = &self.params().tire;
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let w = blend_weight(b[3]);
        let u = [k.u_wf, k.u_wr];
        let alpha = [k.alpha_f, k.alpha_r];
        let load = [held.f_zf, held.f_zr];
        let torque = [held.torque_f, held.torque_r];
        // Both wheels' tire evaluations side by side (each lane is the single evaluation).
        let rates = |om: [f64; 2]| {
            let s = [slip(c, om[0], u[0]), slip(c, om[1], u[1])];
            let fs = tire.longitudinal_force_and_slope_pair(s, alpha, [0.0, 0.0], load);
            [0, 1].map(|i| wheel_rate(c, w, om[i], u[i], torque[i], fs[i].0, fs[i].1))
        };
        let at_zero = |i: usize| wheel(c, tire, w, 0.0, alpha[i], u[i], load[i], torque[i]).0;
        let [wf, wr] = backward_euler_wheels([wf, wr], h, [u[0] / c.r, u[1] / c.r], rates, at_zero);
        (wf, wr, (slip(c, wf, k.u_wf), slip(c, wr, k.u_wr)), k)
    }
}

/// Largest number of iterations of the wheel-speed solve.
const WHEEL_ITERATIONS: u32 = 40;
/// A Newton step of the wheel solve smaller than this times the wheel-speed scale is accepted
/// without another evaluation.
const WHEEL_ACCEPT: f64 = 1e-3;

/// Solves the backward-Euler equations `ω = ω_n + h ω̇(ω)` of both wheels on `ω ≥ 0`, with the
/// body state held; `rates(ω)` returns `(ω̇, ∂ω̇/∂ω)` of both wheels, `rate_at_zero(i)` wheel
/// `i`'s `ω̇(0)` (the same bits as its lane of `rates`), `rolling` the rolling speeds (rad/s,
/// the scales of the tolerances).
///
/// Each wheel runs its own Newton iteration (see [`WheelSolve`]); the two run in lockstep only
/// so that their tire evaluations can be made side by side, and a wheel that has converged
/// keeps its result: each result is that of solving the wheel alone.
#[inline]
fn backward_euler_wheels(
    omega_n: [f64; 2],
    h: f64,
    rolling: [f64; 2],
    rates: impl Fn([f64; 2]) -> [(f64, f64); 2],
    rate_at_zero: impl Fn(usize) -> f64,
) -> [f64; 2] {
    let mut solve = [0, 1].map(|i| WheelSolve::new(omega_n[i], rolling[i]));
    let mut done = [None, None];
    for _ in 0..WHEEL_ITERATIONS {
        if done[0].is_some() && done[1].is_some() {
            break;
        }
        let r = rates([solve[0].w, solve[1].w]);
        for i in 0..2 {
            if done[i].is_none() {
                done[i] = solve[i].iterate(h, r[i], || rate_at_zero(i));
            }
        }
    }
    [0, 1].map(|i| done[i].unwrap_or(solve[i].w.max(0.0)))
}

/// One wheel's backward-Euler solve: Newton's method from `ω_n`, kept inside a bracket of the
/// root and falling back to bisection (or doubling, while no upper end is known) where a
/// Newton step would leave it: the tire curve is not monotone beyond its peak, so a plain (or
/// one-step, linearly implicit) Newton update can jump past the peak and lock the wheel. When
/// the residual is already positive at `ω = 0` (a brake torque stronger than the road can turn
/// back), the wheel is held at 0: wheel speeds never go negative.
#[derive(Debug, Clone, Copy)]
struct WheelSolve {
    omega_n: f64,
    rolling: f64,
    tol: f64,
    accept: f64,
    /// The residual is negative at `lo` once `lo_checked`.
    lo: f64,
    lo_checked: bool,
    /// The residual is positive at `hi`.
    hi: f64,
    /// The current iterate.
    w: f64,
}

impl WheelSolve {
    fn new(omega_n: f64, rolling: f64) -> Self {
        let scale = omega_n.max(rolling).max(1.0);
        Self {
            omega_n,
            rolling,
            tol: 1e-10 * scale,
            accept: WHEEL_ACCEPT * scale,
            lo: 0.0,
            lo_checked: false,
            hi: f64::INFINITY,
            w: omega_n.max(0.0),
        }
    }

    /// One iteration from the rate `(f, j)` at the current iterate: the solution if it has
    /// converged, else `None` with the next iterate set.
    #[inline]
    fn iterate(
        &mut self,
        h: f64,
        (f, j): (f64, f64),
        rate_at_zero: impl FnOnce() -> f64,
    ) -> Option<f64> {
        let (w, omega_n, rolling) = (self.w, self.omega_n, self.rolling);
        let g = w - omega_n - h * f;
        if g > 0.0 {
            self.hi = self.hi.min(w);
        } else {
            self.lo = self.lo.max(w);
            self.lo_checked = true;
        }
        let (lo, hi) = (self.lo, self.hi);
        let gp = 1.0 - h * j;
        let newton = w - g / gp;
        let mut next = if gp > 0.0 && newton > lo && newton < hi {
            newton
        } else if hi.is_finite() {
            0.5 * (lo + hi)
        } else {
            2.0 * w.max(rolling).max(1.0)
        };
        if next <= 0.0 || (g > 0.0 && !self.lo_checked && newton <= 0.0) {
            // The root may be at ω = 0: hold the wheel there if the residual is not negative.
            let f0 = rate_at_zero();
            if -omega_n - h * f0 >= 0.0 {
                return Some(0.0);
            }
            self.lo = 0.0;
            self.lo_checked = true;
            if next <= 0.0 {
                next = 0.5 * hi.min(2.0 * w.max(rolling).max(1.0));
            }
        }
        // A Newton step this small from a point in the bracket is as good as the root for a
        // first-order method (its error is second order in the step): accept it.
        if (next - w).abs() <= self.tol || (next == newton && (next - w).abs() <= self.accept) {
            return Some(next.max(0.0));
        }
        self.w = next;
        None
    }
}

/// `ceil(x)` pieces, at least 1 and at most [`MAX_SPLIT`].
#[inline]
fn split_count(x: f64) -> u32 {
    if x <= 1.0 {
        1
    } else if x >= f64::from(MAX_SPLIT) || x.is_nan() {
        MAX_SPLIT
    } else {
        // 1 < x < MAX_SPLIT: the cast is exact.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = x.ceil() as u32;
        n
    }
}

impl<T: TireModel + Copy> PhysicsModel for SingleTrackDrift<T> {
    type Action = VehicleAction;
    type Params = SingleTrackDriftParams<T>;

    const NAME: &'static str = "single_track_drift";

    /// # Errors
    /// [`Error::NotPositive`] for `lf`, `lr`, `mass`, `radius`, `I_z`, `I_yw`;
    /// [`Error::Negative`] for `mass_height`, `T_sb`, `T_se`; [`Error::NonFinite`] for any
    /// non-finite number (the tire's included); [`Error::InvalidMilliseconds`] for an interval
    /// of 0; with [`RangeRule::Strict`] [`Error::InvalidRange`].
    ///
    /// [`Error::NotPositive`]: kinetics2d_state::Error::NotPositive
    /// [`Error::Negative`]: kinetics2d_state::Error::Negative
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::InvalidRange`]: kinetics2d_state::Error::InvalidRange
    fn build(params: SingleTrackDriftParams<T>, rule: RangeRule) -> Result<Self> {
        let p = &params;
        check_positive("lf", p.lf)?;
        check_positive("lr", p.lr)?;
        check_positive("mass", p.mass)?;
        check_non_negative("mass_height", p.mass_height)?;
        check_positive("radius", p.radius)?;
        check_non_negative("T_sb", p.t_sb)?;
        check_non_negative("T_se", p.t_se)?;
        check_positive("I_z", p.i_z)?;
        check_positive("I_yw", p.i_yw)?;
        p.tire.validate()?;
        let ranges = [p.steer_range, p.speed_range, p.accel_range];
        let consts = Consts::new(p);
        let (body_stiffness, force_ratio) = tire_figures(&consts, &p.tire);
        let (interval, delta_t) = (p.interval, p.delta_t);
        Ok(Self {
            core: ModelCore::new(
                params,
                (RangeKind::Symmetric, rule),
                ranges,
                interval,
                delta_t,
            )?,
            consts,
            body_stiffness,
            force_ratio,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<SingleTrackDriftParams<T>> {
        &self.core
    }

    /// The State form: wheel speeds are read from `state.omega_front/omega_rear` (rolling
    /// without slip when absent) and written to the output state.
    fn step(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        let out = self.step_impl(state, None, action.accel, action.steer, interval)?;
        Ok(Step {
            state: out.state,
            action: out.action,
        })
    }
}
