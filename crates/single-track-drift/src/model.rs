//! The drift model: construction, the State and seed step forms (the integrator: `scheme.rs`;
//! verification: `verify.rs`).

use kinetics2d_integrate::{Schedule, SingleTrackBackend, begin_step, check_axles, check_mass};
use kinetics2d_math::scalar;
use kinetics2d_state::{
    G, ModelCore, PhysicsModel, RangeRule, Result, State, Step, VehicleAction, check_finite,
    check_non_negative, check_positive, clamp_opt,
};
use kinetics2d_tire::{MagicFormula, TireModel};
use kinetics2d_verify::Tolerance;

use crate::SingleTrackDriftParams;
use crate::rhs::{Consts, Held, rolling_wheel_speeds};
use crate::scheme::{ARK4, IMEX_EULER, Scalar};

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
    /// (the wheels are implicit, so the slip stiffness does not enter).
    pub(crate) body_stiffness: f64,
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
        let action = VehicleAction::new(accel, delta);
        let (frame, schedule) = begin_step(self, state, &action, interval)?;
        let VehicleAction {
            accel,
            steer: delta,
        } = self.limits().clip(action);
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
        let (motion, along) = (scalar::sin_cos(psi + beta), scalar::sin_cos(psi));
        let x = [px, py, psi, v];
        let out = State::single_track(frame, x, motion, along, accel, [psi_dot, beta])?
            .with_wheels(omega_f, omega_r)?;
        Ok(DriftStep {
            state: out,
            omega_front: omega_f,
            omega_rear: omega_r,
            action: VehicleAction::new(accel, delta),
        })
    }

    /// The motion of one step from `x` (speed already clamped, wheel speeds not negative)
    /// under the held action, per the backend: the scalar kernel of the step and of the
    /// batch's lanes that its lane kernel does not cover.
    #[inline]
    pub(crate) fn motion(&self, x: [f64; 8], held: &Held, schedule: Schedule) -> [f64; 8] {
        let mut ride = None;
        let mut scalar = self.scalar(held, &mut ride);
        match self.params().backend {
            SingleTrackBackend::Euler => scalar.motion(&IMEX_EULER, x, schedule),
            SingleTrackBackend::Rk4 => scalar.motion(&ARK4, x, schedule),
        }
    }

    /// The scalar sub-step of this model under `held`.
    #[inline]
    pub(crate) fn scalar<'a>(
        &'a self,
        held: &'a Held,
        ride: &'a mut Option<Held>,
    ) -> Scalar<'a, T> {
        Scalar {
            c: &self.consts,
            tire: &self.params().tire,
            held,
            ride,
            range: self.limits().speed,
            body_stiffness: self.body_stiffness,
        }
    }

    /// The held quantities of a clipped action `(accel, delta)`.
    #[inline]
    pub(crate) fn held(&self, accel: f64, delta: f64) -> Held {
        Held::new(&self.consts, delta, accel, 0.0)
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
        check_axles(p.lf, p.lr)?;
        check_mass(p.mass, p.mass_height)?;
        check_positive("radius", p.radius)?;
        check_non_negative("T_sb", p.t_sb)?;
        check_non_negative("T_se", p.t_se)?;
        check_positive("I_z", p.i_z)?;
        check_positive("I_yw", p.i_yw)?;
        p.tire.validate()?;
        let consts = Consts::new(p);
        let (body_stiffness, force_ratio) = tire_figures(&consts, &p.tire);
        Ok(Self {
            core: params.model_core(rule)?,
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
