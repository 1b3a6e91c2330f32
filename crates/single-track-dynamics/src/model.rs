//! The dynamic single-track model: construction and `step` (the equations: `rhs.rs`; the
//! textbook step with stiffness-aware sub-stepping: `reference.rs`; its optimized form, which
//! `step` runs: `fast/`; verification: `verify.rs`).

use kinetics2d_integrate::{
    Euler, Rk4, Schedule, SingleTrackBackend, begin_step, check_axles, check_mass,
};
use kinetics2d_math::sin_cos;
use kinetics2d_state::{
    ModelCore, PhysicsModel, RangeRule, Result, State, Step, VehicleAction, check_non_negative,
    check_positive,
};
use kinetics2d_verify::Tolerance;

use crate::rhs::DynamicInput;
use crate::{SingleTrackDynamicsParams, fast};

/// The dynamic single-track model (`CommonRoad` ST, chapter 7) with load transfer, blended
/// continuously into the kinematic model at low speed and when reversing (docs/semantics.md §4).
///
/// The state carries the yaw rate and the slip angle from step to step; a state without them
/// starts from the kinematic values `β = atan(lr/L · tan δ)`, `φ̇ = v cos β tan δ / L`.
///
/// ```
/// use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
/// use kinetics2d_state::{PhysicsModel, State, VehicleAction};
///
/// let model = SingleTrackDynamics::new(SingleTrackDynamicsParams::bmw_320i()).unwrap();
/// let mut state = State::new(0, 0.0, 0.0, 0.0, 15.0);
/// for _ in 0..20 {
///     state = model.step(&state, VehicleAction::new(0.0, 0.05), None).unwrap().state;
/// }
/// assert!(state.yaw_rate.unwrap() > 0.0 && state.slip_angle.is_some());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrackDynamics {
    core: ModelCore<SingleTrackDynamicsParams>,
    tolerance: Tolerance,
}

impl SingleTrackDynamics {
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

    /// The step constants of `action` (already clipped).
    #[must_use]
    pub fn input(&self, action: VehicleAction) -> DynamicInput {
        DynamicInput::new(self.params(), action.accel, action.steer)
    }

    /// The step around an integration of `[x, y, φ, v, φ̇, β]` over the schedule under the
    /// step's constants: validation, clipping, the schedule, the start's yaw rate and slip angle
    /// and the output state, written once for [`PhysicsModel::step`] (`crate::fast`) and the
    /// reference step (`crate::reference`).
    pub(crate) fn step_with(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
        integrate: impl FnOnce(&mut [f64; 6], Schedule, &DynamicInput),
    ) -> Result<Step<VehicleAction>> {
        let (frame, schedule) = begin_step(self, state, &action, interval)?;
        let action = self.limits().clip(action);
        let input = self.input(action);
        let v = state.speed;
        let beta = state.slip_angle.unwrap_or(input.beta_k);
        let yaw_rate = state
            .yaw_rate
            .unwrap_or_else(|| input.kinematic_yaw_rate(v));
        let mut x = [state.x(), state.y(), state.heading, v, yaw_rate, beta];
        integrate(&mut x, schedule, &input);
        let [px, py, heading, v, yaw_rate, beta] = x;
        let (motion, along) = (sin_cos(heading + beta), sin_cos(heading));
        let x = [px, py, heading, v];
        let state = State::single_track(frame, x, motion, along, action.accel, [yaw_rate, beta])?;
        Ok(Step { state, action })
    }
}

impl PhysicsModel for SingleTrackDynamics {
    type Action = VehicleAction;
    type Params = SingleTrackDynamicsParams;

    const NAME: &'static str = "single_track_dynamics";

    /// # Errors
    /// [`Error::NotPositive`] / [`Error::NonFinite`] for `lf`, `lr`, `mass`, `I_z`;
    /// [`Error::Negative`] for `mass_height`, `mu`, `cf`, `cr`; [`Error::NonFinite`] for a
    /// range end; [`Error::InvalidMilliseconds`] for an interval of 0; with
    /// [`RangeRule::Strict`] [`Error::InvalidRange`].
    ///
    /// [`Error::NotPositive`]: kinetics2d_state::Error::NotPositive
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::Negative`]: kinetics2d_state::Error::Negative
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::InvalidRange`]: kinetics2d_state::Error::InvalidRange
    fn build(params: SingleTrackDynamicsParams, rule: RangeRule) -> Result<Self> {
        check_axles(params.lf, params.lr)?;
        check_mass(params.mass, params.mass_height)?;
        check_non_negative("mu", params.mu)?;
        check_positive("I_z", params.i_z)?;
        check_non_negative("cf", params.cf)?;
        check_non_negative("cr", params.cr)?;
        Ok(Self {
            core: params.model_core(rule)?,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<SingleTrackDynamicsParams> {
        &self.core
    }

    fn step(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        self.step_with(state, action, interval, |x, schedule, input| {
            match self.params().backend {
                SingleTrackBackend::Euler => fast::integrate::<Euler>(self, x, input, schedule),
                SingleTrackBackend::Rk4 => fast::integrate::<Rk4>(self, x, input, schedule),
            }
        })
    }
}
