//! The kinematic single-track model: construction and `step` (the equations: `rhs.rs`; the
//! textbook step: `reference.rs`; its optimized form, which `step` runs: `fast/`;
//! verification: `verify.rs`).

use kinetics2d_integrate::{Euler, Rk4, Schedule, SingleTrackBackend, begin_step, check_axles};
use kinetics2d_math::sin_cos;
use kinetics2d_state::{
    G, ModelCore, PhysicsModel, RangeRule, Result, State, Step, VehicleAction, check_non_negative,
};
use kinetics2d_verify::Tolerance;

use crate::rhs::{HEADING, KinematicInput, SPEED};
use crate::{SingleTrackKinematicsParams, fast};

/// The kinematic single-track (bicycle) model of Kong et al. 2015, reference point at the
/// geometry centre (docs/semantics.md §3).
///
/// ```
/// use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
/// use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
///
/// let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
///     steer_range: RangeSpec::Scalar(0.5),
///     speed_range: RangeSpec::Pair(0.0, 30.0),
///     ..SingleTrackKinematicsParams::tactics2d_defaults(1.4, 1.4)
/// })
/// .unwrap();
/// let step = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(1.0, 0.8), None).unwrap();
/// assert_eq!(step.action.steer, 0.5); // clipped
/// assert_eq!(step.state.frame, 100);
/// assert!((step.state.speed - 10.1).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrackKinematics {
    core: ModelCore<SingleTrackKinematicsParams>,
    tolerance: Tolerance,
    /// The largest `|cos β tan δ| / L` over the steering range, 1/m (for the heading bound).
    max_yaw_per_speed: f64,
}

impl SingleTrackKinematics {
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

    /// The step's constants of an (already clipped) action.
    #[must_use]
    #[inline]
    pub fn input(&self, action: VehicleAction) -> KinematicInput {
        let p = self.params();
        let grip = p.mu.map_or(f64::INFINITY, |mu| mu * G);
        KinematicInput::new(p.lf, p.lr, action.accel, action.steer).with_grip(grip)
    }

    /// The step around an integration of `[x, y, φ, v]` over the schedule under the step's
    /// constants: validation, clipping, the schedule and the output state, written once for
    /// [`PhysicsModel::step`] (`crate::fast`) and the reference step (`crate::reference`).
    pub(crate) fn step_with(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
        integrate: impl FnOnce(&mut [f64; 4], Schedule, &KinematicInput),
    ) -> Result<Step<VehicleAction>> {
        let (frame, schedule) = begin_step(self, state, &action, interval)?;
        let action = self.limits().clip(action);
        let input = self.input(action);
        let mut x = [state.x(), state.y(), state.heading, state.speed];
        integrate(&mut x, schedule, &input);
        let (motion, along) = (sin_cos(x[HEADING] + input.beta), sin_cos(x[HEADING]));
        let rates = [input.yaw_rate(x[SPEED]), input.beta];
        let state = State::single_track(frame, x, motion, along, action.accel, rates)?;
        Ok(Step { state, action })
    }
}

impl PhysicsModel for SingleTrackKinematics {
    type Action = VehicleAction;
    type Params = SingleTrackKinematicsParams;

    const NAME: &'static str = "single_track_kinematics";

    /// # Errors
    /// [`Error::NotPositive`] / [`Error::NonFinite`] for `lf`, `lr`; [`Error::NonFinite`] for a
    /// range end; [`Error::InvalidMilliseconds`] for an interval of 0; with
    /// [`RangeRule::Strict`] [`Error::InvalidRange`].
    ///
    /// [`Error::NotPositive`]: kinetics2d_state::Error::NotPositive
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::InvalidRange`]: kinetics2d_state::Error::InvalidRange
    fn build(params: SingleTrackKinematicsParams, rule: RangeRule) -> Result<Self> {
        check_axles(params.lf, params.lr)?;
        if let Some(mu) = params.mu {
            check_non_negative("mu", mu)?;
        }
        let core = params.model_core(rule)?;
        Ok(Self {
            max_yaw_per_speed: crate::verify::max_yaw_per_speed(
                params.lf,
                params.lr,
                core.limits().steer,
            ),
            core,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<SingleTrackKinematicsParams> {
        &self.core
    }

    fn step(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        let range = self.limits().speed;
        self.step_with(state, action, interval, |x, schedule, input| {
            match self.params().backend {
                SingleTrackBackend::Euler => fast::integrate::<Euler>(x, input, schedule, range),
                SingleTrackBackend::Rk4 => fast::integrate::<Rk4>(x, input, schedule, range),
            }
        })
    }
}
