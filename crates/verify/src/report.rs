//! The `Verifier` trait and reports over whole trajectories.

use kinetics2d_state::{Result, State, Trajectory, frame_interval, resolve_interval};

use crate::check::Violation;

/// An action recovered from a transition, with how well it reproduces the recorded state.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Inferred<A> {
    /// The admissible action that best reproduces the transition.
    pub action: A,
    /// The largest reproduction error divided by its tolerance (≤ 1: reproduced).
    pub residual: f64,
}

/// Which kind of check decided a transition's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Decision {
    /// A necessary bound failed: no admissible action can produce the transition.
    Bounds,
    /// An admissible action was inferred and reproduces the transition (or none does).
    Inference,
    /// Only necessary bounds exist for this model (the dynamic models): the transition passed
    /// them. A pass is "not proven impossible", a failure is proven.
    OuterBound,
}

/// The verdict on one transition `last → state`.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition<A> {
    /// The frame of the new state, ms.
    pub frame: i64,
    /// The interval checked, ms.
    pub interval: u32,
    /// Whether the transition is feasible.
    pub valid: bool,
    /// The checks it breaks (empty when valid).
    pub violations: Vec<Violation>,
    /// The inferred action, where the model infers one.
    pub inferred: Option<Inferred<A>>,
    /// Which check decided.
    pub decided_by: Decision,
}

/// Per-transition verdicts of a whole trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct Report<A> {
    /// Whether every transition is feasible.
    pub valid: bool,
    /// One entry per consecutive pair, in frame order.
    pub transitions: Vec<Transition<A>>,
}

impl<A> Report<A> {
    /// The first infeasible transition, if any.
    #[must_use]
    pub fn first_invalid(&self) -> Option<&Transition<A>> {
        self.transitions.iter().find(|t| !t.valid)
    }
}

/// The interval of a transition: `interval` when given (≥ 1 ms), else the frame difference.
/// Both states are validated first.
///
/// # Errors
/// [`kinetics2d_state::Error::NonFinite`] naming a non-finite field, [`kinetics2d_state::Error::InvalidMilliseconds`] when the
/// interval is 0 or the frames do not increase.
pub fn transition_interval(state: &State, last: &State, interval: Option<u32>) -> Result<u32> {
    last.validate()?;
    state.validate()?;
    match interval {
        Some(i) => resolve_interval(Some(i), 1),
        None => frame_interval(last, state),
    }
}

/// A model's verification: cheap necessary bounds and a full verdict.
pub trait Verifier {
    /// The model's action.
    type Action: Copy + core::fmt::Debug;

    /// Appends to `out` every necessary condition that `last → state` over `interval` ms breaks:
    /// conditions that no admissible action can break (speed range, acceleration bounds, maximum
    /// yaw, maximum travel, …). Sound: never appends for a transition the model can produce.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for non-finite states.
    fn check_bounds(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        out: &mut Vec<Violation>,
    ) -> Result<()>;

    /// The full verdict. The default runs the bounds only ([`Decision::OuterBound`] on a
    /// pass); models that can infer their action override it.
    ///
    /// # Errors
    /// As [`Verifier::check_bounds`].
    fn check_transition(
        &self,
        state: &State,
        last: &State,
        interval: u32,
    ) -> Result<Transition<Self::Action>> {
        let mut violations = Vec::new();
        self.check_bounds(state, last, interval, &mut violations)?;
        let valid = violations.is_empty();
        Ok(Transition {
            frame: state.frame,
            interval,
            valid,
            violations,
            inferred: None,
            decided_by: if valid {
                Decision::OuterBound
            } else {
                Decision::Bounds
            },
        })
    }

    /// What this model's verification cannot check with its ranges, one sentence per check
    /// (`no accel_range: accelerations are not checked`): the words the command line prints
    /// and Python warns ([`crate::unchecked_notes`] of the model's name and limits).
    fn unchecked_notes(&self) -> Vec<String>
    where
        Self: kinetics2d_state::PhysicsModel + Sized,
    {
        crate::unchecked_notes(Self::NAME, self.limits())
    }

    /// Whether `last → state` is feasible (the verdict of [`Verifier::check_transition`]).
    ///
    /// # Errors
    /// As [`Verifier::check_bounds`].
    fn is_feasible(&self, state: &State, last: &State, interval: u32) -> Result<bool> {
        Ok(self.check_transition(state, last, interval)?.valid)
    }

    /// The seed's `verify_state`: whether `state` can follow `last_state` after `interval` ms
    /// (by default the frame difference) under the model and its ranges.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for non-finite states,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms.
    fn verify_state(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<bool> {
        let interval = transition_interval(state, last_state, interval)?;
        self.is_feasible(state, last_state, interval)
    }

    /// The seed's `verify_states`: whether every state of `trajectory` can follow its
    /// predecessor (each pair over its own frame difference; no fps is needed and gaps are
    /// fine). Stops at the first infeasible pair.
    ///
    /// # Errors
    /// As [`Verifier::verify_state`].
    fn verify_states(&self, trajectory: &Trajectory) -> Result<bool> {
        for (last, state) in trajectory.pairs() {
            if !self.is_feasible(state, last, frame_interval(last, state)?)? {
                return Ok(false);
            }
        }
        Ok(true)
    }
}

/// The report of every consecutive pair of `trajectory`, each over its own frame difference.
///
/// # Errors
/// As [`Verifier::check_bounds`]; [`kinetics2d_state::Error::InvalidMilliseconds`] for frame gaps above `u32::MAX`
/// ms.
pub fn report<V: Verifier>(verifier: &V, trajectory: &Trajectory) -> Result<Report<V::Action>> {
    let mut transitions = Vec::with_capacity(trajectory.len().saturating_sub(1));
    let mut valid = true;
    for (last, state) in trajectory.pairs() {
        let interval = frame_interval(last, state)?;
        let t = verifier.check_transition(state, last, interval)?;
        valid &= t.valid;
        transitions.push(t);
    }
    Ok(Report { valid, transitions })
}

/// Whether every consecutive pair passes the necessary bounds (no inference); stops at the
/// first that does not. The fast screen for large datasets.
///
/// # Errors
/// As [`report`].
pub fn bounds_only<V: Verifier>(verifier: &V, trajectory: &Trajectory) -> Result<bool> {
    let mut buffer = Vec::new();
    for (last, state) in trajectory.pairs() {
        verifier.check_bounds(state, last, frame_interval(last, state)?, &mut buffer)?;
        if !buffer.is_empty() {
            return Ok(false);
        }
    }
    Ok(true)
}
