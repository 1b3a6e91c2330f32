//! The `Verifier` trait, per-transition verdicts and reports over whole trajectories.

use kinetics2d_state::{Result, State, Trajectory, frame_interval, resolve_interval};

use crate::check::{Check, Violation};
use crate::noise::Noise;

/// An admissible action that reproduces a transition, with how well it does.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Inferred<A> {
    /// The admissible action (inside the model's ranges) found by the search.
    pub action: A,
    /// The largest end-state error of the model's own step from the chosen true start, each
    /// divided by what the noise and the numerical floor allow (≤ 1: reproduced).
    pub residual: f64,
}

/// How a transition's verdict was reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Decision {
    /// Valid, proven: the model's own step from a true start within the noise, under the
    /// admissible action in [`Transition::inferred`], ends within the noise of the recorded
    /// state.
    Reproduced,
    /// Valid, not proven: every necessary condition holds, but no reproducing action was found
    /// (not proven impossible).
    OuterBounds,
    /// Invalid, proven: a necessary condition fails, named by the first of
    /// [`Transition::violations`] with its value and limit.
    Rejected,
}

impl Decision {
    /// The decision's name, as reports and the command line spell it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Reproduced => "reproduced",
            Self::OuterBounds => "outer_bounds",
            Self::Rejected => "rejected",
        }
    }

    /// A small integer code (0 reproduced, 1 outer bounds, 2 rejected), for columnar outputs.
    #[must_use]
    pub const fn code(self) -> u8 {
        match self {
            Self::Reproduced => 0,
            Self::OuterBounds => 1,
            Self::Rejected => 2,
        }
    }
}

/// The verdict on one transition `last → state`.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition<A> {
    /// The frame of the new state, ms.
    pub frame: i64,
    /// The interval checked, ms.
    pub interval: u32,
    /// Whether the transition is feasible (not [`Decision::Rejected`]).
    pub valid: bool,
    /// The necessary conditions it breaks (empty when valid), the deciding one first.
    pub violations: Vec<Violation>,
    /// The reproducing action, where one was found.
    pub inferred: Option<Inferred<A>>,
    /// How the verdict was reached.
    pub decided_by: Decision,
}

impl<A> Transition<A> {
    /// A rejection by `violations` (not empty: the first decides).
    #[must_use]
    pub fn rejected(frame: i64, interval: u32, violations: Vec<Violation>) -> Self {
        Self {
            frame,
            interval,
            valid: false,
            violations,
            inferred: None,
            decided_by: Decision::Rejected,
        }
    }

    /// An acceptance: [`Decision::Reproduced`] when `inferred` reproduces (residual ≤ 1),
    /// [`Decision::OuterBounds`] otherwise (`inferred` is then the best action found, if any).
    #[must_use]
    pub fn accepted(frame: i64, interval: u32, inferred: Option<Inferred<A>>) -> Self {
        let decided_by = if inferred.as_ref().is_some_and(|i| i.residual <= 1.0) {
            Decision::Reproduced
        } else {
            Decision::OuterBounds
        };
        Self {
            frame,
            interval,
            valid: true,
            violations: Vec::new(),
            inferred,
            decided_by,
        }
    }

    /// The check that rejected the transition, with its value and limit.
    #[must_use]
    pub fn rejected_by(&self) -> Option<&Violation> {
        if self.valid {
            None
        } else {
            self.violations.first()
        }
    }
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

/// Counts over many transitions (of one or many reports): accepted and rejected, per decision
/// and per deciding check, and the tracks (reports) they came from.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Summary {
    /// Tracks (reports) counted by [`Summary::add_report`].
    pub tracks: u64,
    /// Those whose every transition is valid.
    pub valid_tracks: u64,
    /// Transitions counted.
    pub transitions: u64,
    /// Valid ones.
    pub accepted: u64,
    /// Invalid ones.
    pub rejected: u64,
    /// Per [`Decision`]: reproduced, outer bounds, rejected (indexed by [`Decision::code`]).
    pub by_decision: [u64; 3],
    /// Rejections per deciding check, in [`Check::ALL`] order.
    pub by_check: [u64; Check::ALL.len()],
}

impl Summary {
    /// Counts one transition.
    pub fn add<A>(&mut self, t: &Transition<A>) {
        self.transitions += 1;
        if t.valid {
            self.accepted += 1;
        } else {
            self.rejected += 1;
        }
        self.by_decision[usize::from(t.decided_by.code())] += 1;
        if let Some(v) = t.rejected_by() {
            self.by_check[v.check.index()] += 1;
        }
    }

    /// Counts every transition of `report`, and the report as one track.
    pub fn add_report<A>(&mut self, report: &Report<A>) {
        self.tracks += 1;
        self.valid_tracks += u64::from(report.valid);
        for t in &report.transitions {
            self.add(t);
        }
    }

    /// Adds the counts of `other` (summaries of parts of a dataset, counted apart).
    pub fn merge(&mut self, other: &Self) {
        self.tracks += other.tracks;
        self.valid_tracks += other.valid_tracks;
        self.transitions += other.transitions;
        self.accepted += other.accepted;
        self.rejected += other.rejected;
        for (a, b) in self.by_decision.iter_mut().zip(other.by_decision) {
            *a += b;
        }
        for (a, b) in self.by_check.iter_mut().zip(other.by_check) {
            *a += b;
        }
    }

    /// The rejections decided by `check`.
    #[must_use]
    pub fn rejected_by(&self, check: Check) -> u64 {
        self.by_check[check.index()]
    }

    /// The transitions decided by `decision`.
    #[must_use]
    pub fn decided(&self, decision: Decision) -> u64 {
        self.by_decision[usize::from(decision.code())]
    }

    /// The accepted share, 0 to 1 (1 for no transitions).
    #[must_use]
    pub fn accepted_share(&self) -> f64 {
        if self.transitions == 0 {
            1.0
        } else {
            self.accepted as f64 / self.transitions as f64
        }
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

/// One recorded transition as a model's checks see it: `last → state` over `interval` ms under
/// the measurement noise `noise` (valid: the provided methods of [`Verifier`] validate it).
#[derive(Clone, Copy, Debug)]
pub struct Recorded<'a> {
    /// The later recorded state.
    pub state: &'a State,
    /// The earlier recorded state.
    pub last: &'a State,
    /// The interval between them, ms (≥ 1).
    pub interval: u32,
    /// The measurement noise of both.
    pub noise: &'a Noise,
}

impl<'a> Recorded<'a> {
    /// `last → state` over `interval` ms under `noise`.
    #[must_use]
    pub fn new(state: &'a State, last: &'a State, interval: u32, noise: &'a Noise) -> Self {
        Self {
            state,
            last,
            interval,
            noise,
        }
    }
}

/// A model's verification: sound necessary conditions and a full verdict, under measurement
/// noise.
///
/// A model implements [`Verifier::bounds`] (the sound necessary conditions, which decide the
/// verdict) and, where it searches for a reproducing action, [`Verifier::reproduce`] (which says
/// how an acceptance was reached); the checks with and without noise, `verify_state` and
/// `verify_states` are provided.
pub trait Verifier {
    /// The model's action.
    type Action: Copy + core::fmt::Debug;

    /// What the necessary conditions found that the search starts from (the sectors, the
    /// bands of the unknowns, ...); `()` for a model without a search.
    type Found;

    /// Appends to `out` every cheap necessary condition that the recorded transition `t` breaks,
    /// and returns what the conditions found when none failed. Sound: never appends for a transition some
    /// admissible motion within the noise explains.
    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<Self::Found>;

    /// The admissible action that best reproduces `t` (which passed every condition of
    /// [`Verifier::bounds`], with what they `found`), with its residual; `None` (the
    /// default) for a model without a search, whose acceptances are then
    /// [`Decision::OuterBounds`].
    fn reproduce(&self, t: Recorded<'_>, found: &Self::Found) -> Option<Inferred<Self::Action>> {
        let _ = (t, found);
        None
    }

    /// Appends to `out` every necessary condition that `last → state` over `interval` ms breaks
    /// under `noise` ([`Verifier::bounds`]).
    ///
    /// # Errors
    /// An error naming the field for an invalid noise ([`Noise::validate`]).
    fn check_bounds_with(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        noise: &Noise,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        noise.validate()?;
        let _ = self.bounds(Recorded::new(state, last, interval, noise), out);
        Ok(())
    }

    /// The full verdict on `last → state` over `interval` ms (a number, `Some`, or `None` for
    /// the frame difference) under `noise`: valid iff no necessary condition fails, and then the
    /// reproducing action where the model searches for one.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms,
    /// an error naming the field for an invalid noise ([`Noise::validate`]).
    fn check_transition_with(
        &self,
        state: &State,
        last: &State,
        interval: impl Into<Option<u32>>,
        noise: &Noise,
    ) -> Result<Transition<Self::Action>> {
        let interval = transition_interval(state, last, interval.into())?;
        noise.validate()?;
        let mut violations = Vec::new();
        let t = Recorded::new(state, last, interval, noise);
        let Some(found) = self.bounds(t, &mut violations) else {
            return Ok(Transition::rejected(state.frame, interval, violations));
        };
        if !violations.is_empty() {
            return Ok(Transition::rejected(state.frame, interval, violations));
        }
        let inferred = self.reproduce(t, &found);
        Ok(Transition::accepted(state.frame, interval, inferred))
    }

    /// [`Verifier::check_bounds_with`] without measurement noise.
    ///
    /// # Errors
    /// As [`Verifier::check_bounds_with`].
    fn check_bounds(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        self.check_bounds_with(state, last, interval, &Noise::NONE, out)
    }

    /// [`Verifier::check_transition_with`] without measurement noise.
    ///
    /// # Errors
    /// As [`Verifier::check_bounds_with`].
    fn check_transition(
        &self,
        state: &State,
        last: &State,
        interval: impl Into<Option<u32>>,
    ) -> Result<Transition<Self::Action>> {
        self.check_transition_with(state, last, interval, &Noise::NONE)
    }

    /// What this model's verification cannot check with its ranges (or at all), one sentence
    /// per check, starting with the missing range's name (`no accel_range: accelerations are
    /// not checked`): the words the command line prints and Python warns. The default is
    /// [`crate::coverage::generic_notes`]; each model crate's `verify.rs` overrides it with the
    /// truth about its own checks.
    fn unchecked_notes(&self) -> Vec<String>
    where
        Self: kinetics2d_state::PhysicsModel + Sized,
    {
        crate::coverage::generic_notes(self.limits())
    }

    /// What every motion of the model allows of its reference point's path (a bound on
    /// `|p''|`, the angle between heading and direction of travel), for speeds and headings
    /// derived from positions ([`crate::derive`]). The default knows nothing
    /// ([`crate::derive::MotionBounds::UNKNOWN`]).
    fn motion_bounds(&self) -> crate::derive::MotionBounds {
        crate::derive::MotionBounds::UNKNOWN
    }

    /// Whether `last → state` is feasible (the verdict of [`Verifier::check_transition`]).
    ///
    /// # Errors
    /// As [`Verifier::check_bounds_with`].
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
    fn verify_states(&self, trajectory: &Trajectory) -> Result<bool>
    where
        Self: Sized,
    {
        verify_all_with(self, trajectory, &Noise::NONE)
    }
}

/// The report of every consecutive pair of `trajectory` under `noise`, each over its own frame
/// difference.
///
/// # Errors
/// As [`Verifier::check_bounds_with`]; [`kinetics2d_state::Error::InvalidMilliseconds`] for
/// frame gaps above `u32::MAX` ms.
pub fn report_with<V: Verifier>(
    verifier: &V,
    trajectory: &Trajectory,
    noise: &Noise,
) -> Result<Report<V::Action>> {
    noise.validate()?;
    let mut transitions = Vec::with_capacity(trajectory.len().saturating_sub(1));
    let mut valid = true;
    for (last, state) in trajectory.pairs() {
        let interval = frame_interval(last, state)?;
        let t = verifier.check_transition_with(state, last, interval, noise)?;
        valid &= t.valid;
        transitions.push(t);
    }
    Ok(Report { valid, transitions })
}

/// [`report_with`] without measurement noise.
///
/// # Errors
/// As [`report_with`].
pub fn report<V: Verifier>(verifier: &V, trajectory: &Trajectory) -> Result<Report<V::Action>> {
    report_with(verifier, trajectory, &Noise::NONE)
}

/// Whether every consecutive pair is feasible under `noise`; stops at the first that is not.
///
/// # Errors
/// As [`report_with`].
pub fn verify_all_with<V: Verifier>(
    verifier: &V,
    trajectory: &Trajectory,
    noise: &Noise,
) -> Result<bool> {
    noise.validate()?;
    for (last, state) in trajectory.pairs() {
        let interval = frame_interval(last, state)?;
        if !verifier
            .check_transition_with(state, last, interval, noise)?
            .valid
        {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Whether every consecutive pair passes the cheap necessary conditions under `noise` (no
/// action search); stops at the first that does not. The fast screen for large datasets.
///
/// # Errors
/// As [`report_with`].
pub fn bounds_only_with<V: Verifier>(
    verifier: &V,
    trajectory: &Trajectory,
    noise: &Noise,
) -> Result<bool> {
    noise.validate()?;
    let mut buffer = Vec::new();
    for (last, state) in trajectory.pairs() {
        let interval = frame_interval(last, state)?;
        verifier.check_bounds_with(state, last, interval, noise, &mut buffer)?;
        if !buffer.is_empty() {
            return Ok(false);
        }
    }
    Ok(true)
}

/// [`bounds_only_with`] without measurement noise.
///
/// # Errors
/// As [`report_with`].
pub fn bounds_only<V: Verifier>(verifier: &V, trajectory: &Trajectory) -> Result<bool> {
    bounds_only_with(verifier, trajectory, &Noise::NONE)
}
