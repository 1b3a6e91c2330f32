//! The kinematic single-track model: construction and `step` (verification: `verify.rs`).

use kinetics2d_integrate::{
    Backend, Euler, Integrator, Rk4, Schedule, crossing_time, normalize_delta_t,
};
use kinetics2d_state::{
    Bounds, DVec2, Error, PhysicsModel, RangeKind, RangeSpec, Result, State, Step, VehicleAction,
    advance_frame, check_positive, clamp_opt, resolve_interval, wrap_to_two_pi,
};
use kinetics2d_verify::Tolerance;

use kinetics2d_math::sin_cos;

use crate::SingleTrackKinematicsParams;
use crate::rhs::{HEADING, KinematicInput, SPEED, X, Y, rhs};

/// The kinematic single-track (bicycle) model of Kong et al. 2015, reference point at the
/// geometry centre (SEMANTICS §3).
///
/// ```
/// use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
/// use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
///
/// let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
///     steer_range: RangeSpec::Scalar(0.5),
///     speed_range: RangeSpec::Pair(0.0, 30.0),
///     ..SingleTrackKinematicsParams::seed_defaults(1.4, 1.4)
/// })
/// .unwrap();
/// let step = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(1.0, 0.8), None).unwrap();
/// assert_eq!(step.action.steer, 0.5); // clipped
/// assert_eq!(step.state.frame, 100);
/// assert!((step.state.speed - 10.1).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrackKinematics {
    params: SingleTrackKinematicsParams,
    steer_range: Option<Bounds>,
    speed_range: Option<Bounds>,
    accel_range: Option<Bounds>,
    delta_t: u32,
    tolerance: Tolerance,
    /// The largest `|cos β tan δ| / L` over the steering range, 1/m (for the heading bound).
    max_yaw_per_speed: f64,
}

impl SingleTrackKinematics {
    /// Builds the model with the lenient range rule of SEMANTICS §1.
    ///
    /// # Errors
    /// [`Error::NotPositive`] / [`Error::NonFinite`] for `lf`, `lr`; [`Error::NonFinite`] for a
    /// range end; [`Error::InvalidMilliseconds`] for an interval of 0;
    /// [`Error::UnsupportedBackend`] for `newton`.
    pub fn new(params: SingleTrackKinematicsParams) -> Result<Self> {
        Self::build(params, RangeSpec::lenient)
    }

    /// Like [`SingleTrackKinematics::new`], but a range the lenient rule would drop (a negative
    /// number, a pair with `min >= max`) is an [`Error::InvalidRange`].
    ///
    /// # Errors
    /// As [`SingleTrackKinematics::new`], plus [`Error::InvalidRange`].
    pub fn new_strict(params: SingleTrackKinematicsParams) -> Result<Self> {
        Self::build(params, RangeSpec::strict)
    }

    fn build(
        params: SingleTrackKinematicsParams,
        rule: fn(RangeSpec, &'static str, RangeKind) -> Result<Option<Bounds>>,
    ) -> Result<Self> {
        check_positive("lf", params.lf)?;
        check_positive("lr", params.lr)?;
        if params.interval == 0 {
            return Err(Error::InvalidMilliseconds {
                field: "interval",
                value: 0,
            });
        }
        if params.backend == Backend::Newton {
            return Err(Error::UnsupportedBackend {
                model: <Self as PhysicsModel>::NAME,
                backend: params.backend.name(),
                supported: "rk4, euler",
            });
        }
        let steer_range = rule(params.steer_range, "steer_range", RangeKind::Symmetric)?;
        Ok(Self {
            max_yaw_per_speed: crate::verify::max_yaw_per_speed(params.lf, params.lr, steer_range),
            steer_range,
            speed_range: rule(params.speed_range, "speed_range", RangeKind::Symmetric)?,
            accel_range: rule(params.accel_range, "accel_range", RangeKind::Symmetric)?,
            delta_t: normalize_delta_t(params.delta_t, params.interval),
            tolerance: Tolerance::default(),
            params,
        })
    }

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

    /// The largest yaw rate per unit speed `|cos β tan δ| / L` over the steering range, 1/m:
    /// at the largest `|δ|` (it increases with `|tan δ|`), `1/lr` without a range or with one
    /// reaching ±π/2.
    #[must_use]
    pub fn max_yaw_per_speed(&self) -> f64 {
        self.max_yaw_per_speed
    }

    /// The parameters the model was built from.
    #[must_use]
    pub fn params(&self) -> &SingleTrackKinematicsParams {
        &self.params
    }

    /// The normalised steering range, rad (`None`: unconstrained).
    #[must_use]
    pub fn steer_range(&self) -> Option<Bounds> {
        self.steer_range
    }

    /// The normalised speed range, m/s.
    #[must_use]
    pub fn speed_range(&self) -> Option<Bounds> {
        self.speed_range
    }

    /// The normalised acceleration range, m/s².
    #[must_use]
    pub fn accel_range(&self) -> Option<Bounds> {
        self.accel_range
    }

    /// The normalised sub-step, ms.
    #[must_use]
    pub fn delta_t(&self) -> u32 {
        self.delta_t
    }

    /// Clips an action to the ranges: the acceleration, then the steering angle.
    #[must_use]
    pub fn clip_action(&self, action: VehicleAction) -> VehicleAction {
        VehicleAction {
            accel: clamp_opt(self.accel_range, action.accel),
            steer: clamp_opt(self.steer_range, action.steer),
        }
    }

    /// The step's constants of an (already clipped) action.
    #[must_use]
    #[inline]
    pub fn input(&self, action: VehicleAction) -> KinematicInput {
        KinematicInput::new(self.params.lf, self.params.lr, action.accel, action.steer)
    }

    fn integrate<I: Integrator>(
        &self,
        x: &mut [f64; 4],
        schedule: Schedule,
        input: KinematicInput,
    ) {
        let hold = input.with_accel(0.0);
        // An initial speed outside the range is clamped onto it first (not held there for the
        // first sub-step, as a crossing at t = 0 would).
        x[SPEED] = clamp_opt(self.speed_range, x[SPEED]);
        for h in schedule {
            substep::<I>(x, &input, &hold, h, self.speed_range);
        }
    }
}

/// One sub-step of `h` seconds without a speed limit inside it: the integrator's step, then the
/// speed clipped onto the range. The kernel both the scalar step and the batch lanes run.
#[inline(always)]
pub(crate) fn plain_substep<I: Integrator>(
    x: &mut [f64; 4],
    input: &KinematicInput,
    h: f64,
    speed_range: Option<Bounds>,
) {
    *x = I::step(|s: &[f64; 4]| rhs(s, input), x, h);
    x[SPEED] = clamp_opt(speed_range, x[SPEED]);
}

/// One sub-step of `h` seconds, a speed limit reached inside it included: integrate to the
/// crossing, set the speed to the limit and ride it with `hold` (the input with `a = 0`).
#[inline]
pub(crate) fn substep<I: Integrator>(
    x: &mut [f64; 4],
    input: &KinematicInput,
    hold: &KinematicInput,
    h: f64,
    speed_range: Option<Bounds>,
) {
    match speed_range.and_then(|b| crossing_time(x[SPEED], input.accel, h, b)) {
        None => plain_substep::<I>(x, input, h, speed_range),
        Some((t, limit)) => {
            // The speed reaches a limit after `t`: integrate to there, then ride it.
            if t > 0.0 {
                *x = I::step(|s: &[f64; 4]| rhs(s, input), x, t);
            }
            x[SPEED] = limit;
            let rest = h - t;
            if rest > 0.0 {
                *x = I::step(|s: &[f64; 4]| rhs(s, hold), x, rest);
            }
            x[SPEED] = clamp_opt(speed_range, x[SPEED]);
        }
    }
}

impl PhysicsModel for SingleTrackKinematics {
    type Action = VehicleAction;

    const NAME: &'static str = "single_track_kinematics";

    fn interval(&self) -> u32 {
        self.params.interval
    }

    fn step(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        use kinetics2d_state::Action as _;
        state.validate()?;
        action.validate()?;
        let interval = resolve_interval(interval, self.params.interval)?;
        let frame = advance_frame(state.frame, interval)?;
        let schedule = Schedule::with_delta_t(interval, self.delta_t)?;
        let action = self.clip_action(action);
        let input = self.input(action);

        let mut x = [state.x(), state.y(), state.heading, state.speed];
        match self.params.backend {
            Backend::Euler => self.integrate::<Euler>(&mut x, schedule, input),
            _ => self.integrate::<Rk4>(&mut x, schedule, input),
        }

        let v = x[SPEED];
        let (sin_m, cos_m) = sin_cos(x[HEADING] + input.beta);
        let (sin_h, cos_h) = sin_cos(x[HEADING]);
        let out = State {
            frame,
            position: DVec2::new(x[X], x[Y]),
            heading: wrap_to_two_pi(x[HEADING]),
            velocity: DVec2::new(v * cos_m, v * sin_m),
            speed: v,
            accel: action.accel,
            acceleration: DVec2::new(action.accel * cos_h, action.accel * sin_h),
            yaw_rate: Some(v * input.yaw_per_speed),
            slip_angle: Some(input.beta),
            omega_front: None,
            omega_rear: None,
        };
        Ok(Step {
            state: out.validate_output()?,
            action,
        })
    }

    /// Whether `state` can follow `last_state`: the verdict of
    /// [`SingleTrackKinematics::check_transition`] (sound bounds, then action inference).
    fn verify_state(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<bool> {
        let interval = kinetics2d_verify::transition_interval(state, last_state, interval)?;
        kinetics2d_verify::Verifier::is_feasible(self, state, last_state, interval)
    }

    fn verify_states(&self, trajectory: &kinetics2d_state::Trajectory) -> Result<bool> {
        kinetics2d_verify::verify_all(self, trajectory)
    }
}
