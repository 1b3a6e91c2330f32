//! The models the command line runs: one enum over the built models, dispatching `step` and
//! `verify` once per run (the loops inside are generic over the model).
//!
//! Verification goes through each model's `kinetics2d_verify::Verifier`; the mapping of its
//! violations to the JSON of `verify` is kept here, in one place (`check_with`).

use kinetics2d::point_mass::PointMass;
use kinetics2d::single_track_drift::SingleTrackDrift;
use kinetics2d::single_track_dynamics::SingleTrackDynamics;
use kinetics2d::single_track_kinematics::SingleTrackKinematics;
use kinetics2d::state::{DVec2, Error, PhysicsModel, State, VehicleAction, frame_interval};
use kinetics2d::tire::MagicFormula;

use kinetics2d_verify::derive::MotionBounds;
use kinetics2d_verify::{Check, Decision, Noise, Summary, Track, Verifier, report_track_with};

use serde::Serialize;

use crate::CliError;
use crate::progress::Progress;
use crate::scenario::{ActionInput, ModelSpec, TrackId};

/// Which optional state fields a model reports (the JSON shape of its states).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Extras {
    /// `yaw_rate` and `slip_angle`.
    pub yaw_and_slip: bool,
    /// `omega_front` and `omega_rear`.
    pub wheels: bool,
}

/// A built model.
#[derive(Debug, Clone)]
pub enum Model {
    /// `point_mass`.
    PointMass(PointMass),
    /// `single_track_kinematics`.
    Kinematics(SingleTrackKinematics),
    /// `single_track_dynamics`.
    Dynamics(SingleTrackDynamics),
    /// `single_track_drift`, with the Pacejka Magic Formula tire (boxed: its coefficients make
    /// it several times larger than the other models).
    Drift(Box<SingleTrackDrift<MagicFormula>>),
}

/// One failed check of a transition, as `verify` prints it: `{"check", "value", "limit"}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Violation {
    /// The check (its name, as the verify crate spells it: `speed`, `accel`,
    /// `velocity_change`, `heading`, `displacement`, `reproduction`, ...).
    pub check: Check,
    /// The value found (`None` when the model does not say, or it is not a number).
    pub value: Option<f64>,
    /// The limit it broke (`None` when the model does not say).
    pub limit: Option<f64>,
}

/// The action a transition was reproduced with (or the best one found), as `verify` prints
/// it: `{"action": [a, b], "residual"}` (a number that is not finite prints as `null`, as
/// `serde_json` writes every one).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct InferredAction {
    /// `[ax, ay]` (m/s², point mass) or `[accel, steer]` (m/s², rad).
    pub action: [f64; 2],
    /// The largest end-state error over what the noise allows (≤ 1: reproduced).
    pub residual: f64,
}

/// The verdict on one transition, as `verify` prints it: `{"frame", "valid", "decided_by",
/// "inferred", "violations"}`, the check and the decision by their names.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transition {
    /// The frame of the later state, ms.
    pub frame: i64,
    /// Whether the model accepts the transition.
    pub valid: bool,
    /// How the verdict was reached: reproduced, outer bounds, rejected.
    pub decided_by: Decision,
    /// The reproducing action (or the best found), if the search ran.
    pub inferred: Option<InferredAction>,
    /// The checks that failed (empty when valid), the deciding one first.
    pub violations: Vec<Violation>,
}

/// The verdicts of one track and their counts.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackVerdict {
    /// Every transition's verdict, in frame order.
    pub transitions: Vec<Transition>,
    /// Their counts (one track).
    pub summary: Summary,
}

/// What a simulation produced: `N + 1` states and `N` applied (clipped) actions.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Run {
    /// The states, the initial one first.
    pub states: Vec<State>,
    /// The actions after clipping, as pairs.
    pub applied_actions: Vec<[f64; 2]>,
}

/// An action type read from and written as a pair of numbers.
pub trait PairAction: Copy {
    /// From `[a, b]`.
    fn from_pair(pair: [f64; 2]) -> Self;
    /// To `[a, b]`.
    fn to_pair(self) -> [f64; 2];
}

impl PairAction for DVec2 {
    fn from_pair([x, y]: [f64; 2]) -> Self {
        DVec2::new(x, y)
    }
    fn to_pair(self) -> [f64; 2] {
        [self.x, self.y]
    }
}

impl PairAction for VehicleAction {
    fn from_pair([accel, steer]: [f64; 2]) -> Self {
        VehicleAction::new(accel, steer)
    }
    fn to_pair(self) -> [f64; 2] {
        [self.accel, self.steer]
    }
}

/// The model's error as a [`CliError`] under `prefix` (`model`, `actions[3]`, ...).
#[must_use]
pub fn model_error(prefix: &str, err: &Error) -> CliError {
    let field = match err {
        Error::NonFinite { field, .. }
        | Error::NotPositive { field, .. }
        | Error::Negative { field, .. }
        | Error::InvalidRange { field, .. }
        | Error::InvalidMilliseconds { field, .. }
        | Error::Overflow { field } => Some(*field),
        _ => None,
    };
    let field = match field {
        Some(name) if prefix == "model" => format!("model.{name}"),
        _ => prefix.to_owned(),
    };
    CliError::new(field, err.to_string())
}

/// `$body` with `$m` bound to the model inside `$model` (a `&Model`), whichever it is: the one
/// dispatch over the four models, each arm calling the same generic code.
macro_rules! with_model {
    ($model:expr, $m:ident => $body:expr) => {
        match $model {
            Model::PointMass($m) => $body,
            Model::Kinematics($m) => $body,
            Model::Dynamics($m) => $body,
            Model::Drift(boxed) => {
                let $m = boxed.as_ref();
                $body
            }
        }
    };
}

impl Model {
    /// Builds the model of a parsed `model` object with the lenient range rule, pushing one
    /// warning line per range that the rule drops ([`PhysicsModel::range_notes`]).
    ///
    /// # Errors
    /// A [`CliError`] naming the parameter the model refuses.
    pub fn build(spec: &ModelSpec, warnings: &mut Vec<String>) -> Result<Self, CliError> {
        fn built<M: PhysicsModel>(
            params: M::Params,
            warnings: &mut Vec<String>,
        ) -> Result<M, CliError> {
            let model = M::new(params).map_err(|e| model_error("model", &e))?;
            warnings.extend(
                model
                    .range_notes()
                    .into_iter()
                    .map(|n| format!("warning: {n}")),
            );
            Ok(model)
        }
        Ok(match spec {
            ModelSpec::PointMass(p) => Model::PointMass(built(*p, warnings)?),
            ModelSpec::Kinematics(p) => Model::Kinematics(built(*p, warnings)?),
            ModelSpec::Dynamics(p) => Model::Dynamics(built(*p, warnings)?),
            ModelSpec::Drift(p) => Model::Drift(Box::new(built(**p, warnings)?)),
        })
    }

    /// The model's name, as `type` spells it.
    #[must_use]
    pub fn name(&self) -> &'static str {
        fn name_of<M: PhysicsModel>(_: &M) -> &'static str {
            M::NAME
        }
        with_model!(self, m => name_of(m))
    }

    /// The optional fields the model's states carry.
    #[must_use]
    pub fn extras(&self) -> Extras {
        Extras {
            yaw_and_slip: !matches!(self, Model::PointMass(_)),
            wheels: matches!(self, Model::Drift(_)),
        }
    }

    /// The names of the two numbers of an action, as the actions CSV's columns spell them:
    /// `ax, ay` for the point mass, `accel, steer` for the single-track models.
    #[must_use]
    pub fn action_names(&self) -> [&'static str; 2] {
        match self {
            Model::PointMass(_) => ["ax", "ay"],
            _ => ["accel", "steer"],
        }
    }

    /// The headers of the applied action's columns in `simulate --format csv`, with units.
    #[must_use]
    pub fn applied_action_headers(&self) -> [&'static str; 2] {
        match self {
            Model::PointMass(_) => ["applied_ax_m_s2", "applied_ay_m_s2"],
            _ => ["applied_accel_m_s2", "applied_steer_rad"],
        }
    }

    /// What the model's verification cannot check for want of a range (or at all), in the
    /// verify crate's words ([`Verifier::unchecked_notes`]), each as a `warning:` line.
    #[must_use]
    pub fn unchecked_notes(&self) -> Vec<String> {
        let notes = with_model!(self, m => m.unchecked_notes());
        notes.into_iter().map(|n| format!("warning: {n}")).collect()
    }

    /// Steps `initial` through every action, reporting to `progress`.
    ///
    /// # Errors
    /// A [`CliError`] at `actions[i]` for the first step the model refuses (e.g. an overflow).
    pub fn simulate(
        &self,
        initial: &State,
        actions: &[ActionInput],
        progress: &mut Progress,
    ) -> Result<Run, CliError> {
        with_model!(self, m => simulate(m, initial, actions, progress))
    }

    /// One step of `state` under `action` (`[a, b]`), for callers that decide each action from
    /// the last state (the demo's point-mass driver).
    ///
    /// # Errors
    /// A [`CliError`] at `field` when the model refuses the step.
    pub fn step(
        &self,
        state: &State,
        action: [f64; 2],
        interval: Option<u32>,
        field: &str,
    ) -> Result<(State, [f64; 2]), CliError> {
        with_model!(self, m => step(m, state, action, interval, field))
    }

    /// What every motion of the model allows of its path, for derived headings and speeds
    /// ([`Verifier::motion_bounds`]).
    #[must_use]
    pub fn motion_bounds(&self) -> MotionBounds {
        with_model!(self, m => m.motion_bounds())
    }

    /// Verifies every track under `noise` (plus each track's per-state noise), in parallel
    /// over rayon's threads, the verdicts in the tracks' order.
    ///
    /// # Errors
    /// The first failing track's index and error.
    pub fn verify_tracks(
        &self,
        tracks: &[Track<TrackId>],
        noise: &Noise,
    ) -> Result<Vec<TrackVerdict>, (usize, Error)> {
        with_model!(self, m => verify_tracks(m, tracks, noise))
    }

    /// Checks one transition `last → state` over its frame difference under `noise`.
    ///
    /// # Errors
    /// A [`CliError`] at `field` when the model refuses the states.
    pub fn check_with(
        &self,
        last: &State,
        state: &State,
        noise: &Noise,
        field: &str,
    ) -> Result<Transition, CliError> {
        let gap = state.frame.saturating_sub(last.frame);
        if gap > i64::from(u32::MAX) {
            return Err(CliError::new(
                format!("{field}.frame"),
                format!(
                    "frame {} is {gap} ms after the previous state's; the longest interval is {} ms",
                    state.frame,
                    u32::MAX
                ),
            ));
        }
        let interval = frame_interval(last, state).map_err(|e| model_error(field, &e))?;
        with_model!(self, m => check_with(m, last, state, interval, noise, field))
    }

    /// Whether the model accepts every transition of `states` (as [`Verifier::verify_states`]
    /// over consecutive pairs).
    ///
    /// # Errors
    /// As [`Model::check_with`].
    pub fn verify_all(&self, states: &[State]) -> Result<Vec<Transition>, CliError> {
        self.verify_all_noisy(states, &|_| Noise::NONE, &mut Progress::hidden())
    }

    /// [`Model::verify_all`] under `noise(i)` for the transition into state `i`, reporting each
    /// transition to `progress`.
    ///
    /// # Errors
    /// As [`Model::check_with`].
    pub fn verify_all_noisy(
        &self,
        states: &[State],
        noise: &dyn Fn(usize) -> Noise,
        progress: &mut Progress,
    ) -> Result<Vec<Transition>, CliError> {
        states
            .windows(2)
            .enumerate()
            .map(|(i, pair)| {
                progress.set(i);
                self.check_with(
                    &pair[0],
                    &pair[1],
                    &noise(i + 1),
                    &format!("states[{}]", i + 1),
                )
            })
            .collect()
    }
}

fn step<M>(
    model: &M,
    state: &State,
    action: [f64; 2],
    interval: Option<u32>,
    field: &str,
) -> Result<(State, [f64; 2]), CliError>
where
    M: PhysicsModel,
    M::Action: PairAction,
{
    let step = model
        .step(state, M::Action::from_pair(action), interval)
        .map_err(|e| model_error(field, &e))?;
    Ok((step.state, step.action.to_pair()))
}

/// The verdict of a model's [`Verifier`], mapped to the JSON violations (the one place where
/// the verify crate's checks meet the command line's shape).
fn check_with<V: Verifier>(
    verifier: &V,
    last: &State,
    state: &State,
    interval: u32,
    noise: &Noise,
    field: &str,
) -> Result<Transition, CliError>
where
    V::Action: PairAction,
{
    let t = verifier
        .check_transition_with(state, last, interval, noise)
        .map_err(|e| model_error(field, &e))?;
    Ok(transition(&t))
}

/// A verify crate transition in the command line's shape.
fn transition<A: PairAction>(t: &kinetics2d_verify::Transition<A>) -> Transition {
    Transition {
        frame: t.frame,
        valid: t.valid,
        decided_by: t.decided_by,
        inferred: t.inferred.map(|i| InferredAction {
            action: i.action.to_pair(),
            residual: i.residual,
        }),
        violations: t
            .violations
            .iter()
            .map(|v| Violation {
                check: v.check,
                value: Some(v.value).filter(|x| x.is_finite()),
                limit: Some(v.limit).filter(|x| x.is_finite()),
            })
            .collect(),
    }
}

/// The tracks' verdicts under one model, in parallel (rayon), in the tracks' order.
fn verify_tracks<V>(
    verifier: &V,
    tracks: &[Track<TrackId>],
    noise: &Noise,
) -> Result<Vec<TrackVerdict>, (usize, Error)>
where
    V: Verifier + Sync,
    V::Action: PairAction + Send,
{
    use rayon::prelude::*;
    tracks
        .par_iter()
        .enumerate()
        .map(|(i, track)| {
            let report = report_track_with(verifier, track, noise).map_err(|e| (i, e))?;
            let mut summary = Summary::default();
            summary.add_report(&report);
            Ok(TrackVerdict {
                transitions: report.transitions.iter().map(transition).collect(),
                summary,
            })
        })
        .collect()
}

/// The simulation loop, generic over the model so that the dispatch happens once.
fn simulate<M>(
    model: &M,
    initial: &State,
    actions: &[ActionInput],
    progress: &mut Progress,
) -> Result<Run, CliError>
where
    M: PhysicsModel,
    M::Action: PairAction,
{
    let mut states = Vec::with_capacity(actions.len() + 1);
    let mut applied = Vec::with_capacity(actions.len());
    states.push(*initial);
    let mut state = *initial;
    for (i, input) in actions.iter().enumerate() {
        progress.set(i);
        let step = model
            .step(&state, M::Action::from_pair(input.action), input.interval)
            .map_err(|e| model_error(&format!("actions[{i}]"), &e))?;
        state = step.state;
        states.push(state);
        applied.push(step.action.to_pair());
    }
    Ok(Run {
        states,
        applied_actions: applied,
    })
}
