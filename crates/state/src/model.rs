//! The trait every kinetics2d model implements, and the actions models take.
//!
//! It lives in the state crate because its signature speaks only of [`State`], [`ModelCore`]
//! and [`Error`]: a crate of its own would hold this one file and be a dependency of exactly
//! the crates that already depend on this one.

use glam::DVec2;

use crate::error::{Error, Result, check_finite};
use crate::state::State;
use crate::vehicle::{ModelCore, RangeRule, VehicleLimits};

/// An action a model takes for one step. It validates itself, naming the offending field.
pub trait Action: Copy + core::fmt::Debug {
    /// Checks that every number is finite.
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming the field.
    fn validate(&self) -> Result<()>;
}

/// The point mass's action: an acceleration vector `(ax, ay)` in m/s².
impl Action for DVec2 {
    fn validate(&self) -> Result<()> {
        check_finite("ax", self.x)?;
        check_finite("ay", self.y)?;
        Ok(())
    }
}

/// The single-track models' action, held for one interval.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VehicleAction {
    /// Longitudinal acceleration command, m/s².
    pub accel: f64,
    /// Front-wheel steering angle δ, rad.
    pub steer: f64,
}

impl VehicleAction {
    /// An action of `accel` (m/s²) and `steer` (rad).
    #[must_use]
    pub const fn new(accel: f64, steer: f64) -> Self {
        Self { accel, steer }
    }
}

impl Action for VehicleAction {
    fn validate(&self) -> Result<()> {
        check_finite("accel", self.accel)?;
        check_finite("steer", self.steer)?;
        Ok(())
    }
}

/// What one step returns: the new state and the action actually applied (after clipping).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step<A> {
    /// The state at `frame + interval`.
    pub state: State,
    /// The action after clipping to the model's ranges.
    pub action: A,
}

/// Resolves a step's interval: `interval` if given, the model's default otherwise.
///
/// # Errors
/// [`Error::InvalidMilliseconds`] for an interval of 0 ms.
pub fn resolve_interval(interval: Option<u32>, default: u32) -> Result<u32> {
    crate::check_milliseconds("interval", interval.unwrap_or(default))
}

/// A physics model of a traffic participant: built from its parameters, it steps a [`State`]
/// under an action (the seed's `step`). Verification (`verify_state`, `verify_states`) is the
/// `Verifier` trait of the verify crate, which every model also implements.
///
/// A model implements [`PhysicsModel::build`], [`PhysicsModel::core`] and
/// [`PhysicsModel::step`]; the constructors and the accessors are provided.
pub trait PhysicsModel: Sized {
    /// What the model takes for one step.
    type Action: Action;

    /// The parameters the model is built from.
    type Params;

    /// The model's name, as the command line spells it (e.g. `"point_mass"`).
    const NAME: &'static str;

    /// Builds the model from `params`, reading its ranges by `rule`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] / [`Error::NotPositive`] naming a parameter,
    /// [`Error::InvalidMilliseconds`] for an interval of 0, and with [`RangeRule::Strict`]
    /// [`Error::InvalidRange`].
    fn build(params: Self::Params, rule: RangeRule) -> Result<Self>;

    /// The parameters, limits and timing the model was built with.
    fn core(&self) -> &ModelCore<Self::Params>;

    /// Advances `state` by `interval` ms (the model's default when `None`) under `action`.
    /// The action is clipped to the model's ranges once; the clipped action is returned.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite number in the state or the action,
    /// [`Error::InvalidMilliseconds`] for a zero interval, [`Error::FrameOverflow`].
    fn step(
        &self,
        state: &State,
        action: Self::Action,
        interval: Option<u32>,
    ) -> Result<Step<Self::Action>>;

    /// Builds the model with the lenient range rule of docs/semantics.md §1 (a negative number
    /// or an empty pair means no constraint).
    ///
    /// # Errors
    /// As [`PhysicsModel::build`].
    fn new(params: Self::Params) -> Result<Self> {
        Self::build(params, RangeRule::Lenient)
    }

    /// Builds the model, refusing with [`Error::InvalidRange`] every range the lenient rule
    /// would drop or change.
    ///
    /// # Errors
    /// As [`PhysicsModel::build`].
    fn new_strict(params: Self::Params) -> Result<Self> {
        Self::build(params, RangeRule::Strict)
    }

    /// The parameters the model was built from.
    #[must_use]
    fn params(&self) -> &Self::Params {
        self.core().params()
    }

    /// The normalised ranges.
    #[must_use]
    fn limits(&self) -> &VehicleLimits {
        self.core().limits()
    }

    /// The default step interval, ms (100 unless set at construction).
    #[must_use]
    fn interval(&self) -> u32 {
        self.core().interval()
    }

    /// The normalised sub-step, ms.
    #[must_use]
    fn delta_t(&self) -> u32 {
        self.core().delta_t()
    }

    /// One line per range the lenient rule dropped although one was given (e.g. "`speed_range
    /// [30, 0]` means no constraint (min not below max)"): what the command line prints as a
    /// warning and Python warns.
    #[must_use]
    fn range_notes(&self) -> Vec<String> {
        self.core().range_notes()
    }
}

/// The frame difference `state.frame - last.frame` as a step interval in ms.
///
/// # Errors
/// [`Error::InvalidMilliseconds`] if it is not in `1..=u32::MAX`.
pub fn frame_interval(last: &State, state: &State) -> Result<u32> {
    let diff = state.frame.saturating_sub(last.frame);
    u32::try_from(diff)
        .ok()
        .filter(|&d| d >= 1)
        .ok_or(Error::InvalidMilliseconds {
            field: "interval",
            value: diff,
        })
}

/// `frame + interval`, refusing overflow.
///
/// # Errors
/// [`Error::FrameOverflow`].
pub fn advance_frame(frame: i64, interval: u32) -> Result<i64> {
    frame
        .checked_add(i64::from(interval))
        .ok_or(Error::FrameOverflow { frame, interval })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interval_resolution() {
        assert_eq!(resolve_interval(None, 100), Ok(100));
        assert_eq!(resolve_interval(Some(33), 100), Ok(33));
        assert!(resolve_interval(Some(0), 100).is_err());
    }

    #[test]
    fn frame_helpers() {
        let a = State::new(0, 0.0, 0.0, 0.0, 0.0);
        let b = State::new(40, 0.0, 0.0, 0.0, 0.0);
        assert_eq!(frame_interval(&a, &b), Ok(40));
        assert!(frame_interval(&b, &a).is_err());
        assert!(frame_interval(&a, &a).is_err());
        assert!(advance_frame(i64::MAX, 1).is_err());
        assert_eq!(advance_frame(5, 10), Ok(15));
    }

    #[test]
    fn actions_validate() {
        assert!(VehicleAction::new(1.0, f64::NAN).validate().is_err());
        assert!(DVec2::new(f64::INFINITY, 0.0).validate().is_err());
        assert!(VehicleAction::new(1.0, 0.1).validate().is_ok());
    }
}
