//! The models the command line runs: one enum over the built models, dispatching `step` and
//! `verify` once per run (the loops inside are generic over the model).
//!
//! Verification goes through each model's `kinetics2d_verify::Verifier`; the mapping of its
//! violations to the JSON of `verify` is kept here, in one place (`check_with`).

use kinetics2d::integrate::DEFAULT_INTERVAL_MS;
use kinetics2d::point_mass::{PointMass, PointMassParams};
use kinetics2d::single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d::single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d::single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d::state::{
    Compact, DVec2, Error, PhysicsModel, RangeKind, RangeSpec, State, VehicleAction, frame_interval,
};
use kinetics2d::tire::{MagicFormula, PacejkaParams};

use kinetics2d_verify::Verifier;

use crate::scenario::{ActionInput, ModelSpec, RangeInput};
use crate::{CliError, scenario};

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

/// One failed check of a transition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Violation {
    /// The check's name, as the verify crate spells it (`speed`, `accel`, `velocity_change`,
    /// `heading`, `displacement`, `reproduction`, ...).
    pub check: &'static str,
    /// The value found (`None` when the model does not say, or it is not a number).
    pub value: Option<f64>,
    /// The limit it broke (`None` when the model does not say).
    pub limit: Option<f64>,
}

/// The verdict on one transition.
#[derive(Debug, Clone, PartialEq)]
pub struct Transition {
    /// The frame of the later state, ms.
    pub frame: i64,
    /// Whether the model accepts the transition.
    pub valid: bool,
    /// The checks that failed (empty when valid).
    pub violations: Vec<Violation>,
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

fn warn_dropped(field: &str, range: RangeInput, kind: RangeKind, warnings: &mut Vec<String>) {
    let spec = range.0;
    if !spec.is_dropped_by_lenient_rule(kind) {
        return;
    }
    let text = match spec {
        RangeSpec::Scalar(f) => format!(
            "{field} {} means no constraint (negative number)",
            Compact(f)
        ),
        RangeSpec::Pair(lo, hi) if kind == RangeKind::Magnitude && (lo < 0.0 || hi < 0.0) => {
            format!(
                "{field} [{}, {}] means no constraint (min not below max once negative ends \
                 are raised to 0)",
                Compact(lo),
                Compact(hi)
            )
        }
        RangeSpec::Pair(lo, hi) => {
            format!(
                "{field} [{}, {}] means no constraint (min not below max)",
                Compact(lo),
                Compact(hi)
            )
        }
        RangeSpec::Unbounded => return,
    };
    warnings.push(format!("warning: {text}"));
}

impl Model {
    /// Builds the model of a parsed `model` object with the lenient range rule, pushing one
    /// warning line per range that the rule drops.
    ///
    /// # Errors
    /// A [`CliError`] naming the parameter the model refuses.
    pub fn build(spec: &ModelSpec, warnings: &mut Vec<String>) -> Result<Self, CliError> {
        match spec {
            ModelSpec::PointMass(p) => {
                warn_dropped("speed_range", p.speed_range, RangeKind::Magnitude, warnings);
                warn_dropped("accel_range", p.accel_range, RangeKind::Magnitude, warnings);
                let defaults = PointMassParams::default();
                let params = PointMassParams {
                    speed_range: p.speed_range.0,
                    accel_range: p.accel_range.0,
                    interval: p.interval.map_or(defaults.interval, |i| i.0),
                    delta_t: p.delta_t.map(|d| d.0),
                    backend: p.backend,
                };
                PointMass::new(params)
                    .map(Model::PointMass)
                    .map_err(|e| model_error("model", &e))
            }
            ModelSpec::Kinematics(p) => {
                let (steer_range, speed_range, accel_range) =
                    vehicle_ranges(p.steer_range, p.speed_range, p.accel_range, warnings);
                let params = SingleTrackKinematicsParams {
                    lf: p.lf,
                    lr: p.lr,
                    steer_range,
                    speed_range,
                    accel_range,
                    interval: p.interval.map_or(DEFAULT_INTERVAL_MS, |i| i.0),
                    delta_t: p.delta_t.map(|d| d.0),
                    backend: p.backend,
                };
                SingleTrackKinematics::new(params)
                    .map(Model::Kinematics)
                    .map_err(|e| model_error("model", &e))
            }
            ModelSpec::Dynamics(p) => {
                let (steer_range, speed_range, accel_range) =
                    vehicle_ranges(p.steer_range, p.speed_range, p.accel_range, warnings);
                let params = SingleTrackDynamicsParams {
                    lf: p.lf,
                    lr: p.lr,
                    mass: p.mass,
                    mass_height: p.mass_height,
                    mu: p.mu,
                    i_z: p.i_z,
                    cf: p.cf,
                    cr: p.cr,
                    steer_range,
                    speed_range,
                    accel_range,
                    interval: p.interval.map_or(DEFAULT_INTERVAL_MS, |i| i.0),
                    delta_t: p.delta_t.map(|d| d.0),
                    backend: p.backend,
                };
                SingleTrackDynamics::new(params)
                    .map(Model::Dynamics)
                    .map_err(|e| model_error("model", &e))
            }
            ModelSpec::Drift(p) => {
                let (steer_range, speed_range, accel_range) =
                    vehicle_ranges(p.steer_range, p.speed_range, p.accel_range, warnings);
                let tire = match &p.tire {
                    None => PacejkaParams::default(),
                    Some(map) => serde_path_to_error::deserialize::<_, PacejkaParams>(
                        serde_json::Value::Object(map.clone()),
                    )
                    .map_err(|e| scenario::path_error("model.tire", &e))?,
                };
                let tire = MagicFormula::new(tire).map_err(|e| model_error("model", &e))?;
                let params = SingleTrackDriftParams {
                    lf: p.lf,
                    lr: p.lr,
                    mass: p.mass,
                    mass_height: p.mass_height,
                    radius: p.radius,
                    t_sb: p.t_sb,
                    t_se: p.t_se,
                    tire,
                    i_z: p.i_z,
                    i_yw: p.i_yw,
                    steer_range,
                    speed_range,
                    accel_range,
                    interval: p.interval.map_or(DEFAULT_INTERVAL_MS, |i| i.0),
                    delta_t: p.delta_t.map(|d| d.0),
                    backend: p.backend,
                };
                SingleTrackDrift::new(params)
                    .map(|m| Model::Drift(Box::new(m)))
                    .map_err(|e| model_error("model", &e))
            }
        }
    }

    /// The model's name, as `type` spells it.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            Model::PointMass(_) => <PointMass as PhysicsModel>::NAME,
            Model::Kinematics(_) => <SingleTrackKinematics as PhysicsModel>::NAME,
            Model::Dynamics(_) => <SingleTrackDynamics as PhysicsModel>::NAME,
            Model::Drift(_) => <SingleTrackDrift as PhysicsModel>::NAME,
        }
    }

    /// The optional fields the model's states carry.
    #[must_use]
    pub fn extras(&self) -> Extras {
        match self {
            Model::PointMass(_) => Extras {
                yaw_and_slip: false,
                wheels: false,
            },
            Model::Kinematics(_) | Model::Dynamics(_) => Extras {
                yaw_and_slip: true,
                wheels: false,
            },
            Model::Drift(_) => Extras {
                yaw_and_slip: true,
                wheels: true,
            },
        }
    }

    /// Steps `initial` through every action.
    ///
    /// # Errors
    /// A [`CliError`] at `actions[i]` for the first step the model refuses (e.g. an overflow).
    pub fn simulate(&self, initial: &State, actions: &[ActionInput]) -> Result<Run, CliError> {
        match self {
            Model::PointMass(m) => simulate(m, initial, actions),
            Model::Kinematics(m) => simulate(m, initial, actions),
            Model::Dynamics(m) => simulate(m, initial, actions),
            Model::Drift(m) => simulate(m.as_ref(), initial, actions),
        }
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
        match self {
            Model::PointMass(m) => step(m, state, action, interval, field),
            Model::Kinematics(m) => step(m, state, action, interval, field),
            Model::Dynamics(m) => step(m, state, action, interval, field),
            Model::Drift(m) => step(m.as_ref(), state, action, interval, field),
        }
    }

    /// Checks one transition `last → state` over its frame difference.
    ///
    /// # Errors
    /// A [`CliError`] at `field` when the model refuses the states.
    pub fn check(&self, last: &State, state: &State, field: &str) -> Result<Transition, CliError> {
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
        match self {
            Model::PointMass(m) => check_with(m, last, state, interval, field),
            Model::Kinematics(m) => check_with(m, last, state, interval, field),
            Model::Dynamics(m) => check_with(m, last, state, interval, field),
            Model::Drift(m) => check_with(m.as_ref(), last, state, interval, field),
        }
    }

    /// Whether the model accepts every transition of `states` (as [`Verifier::verify_states`]
    /// over consecutive pairs).
    ///
    /// # Errors
    /// As [`Model::check`].
    pub fn verify_all(&self, states: &[State]) -> Result<Vec<Transition>, CliError> {
        states
            .windows(2)
            .enumerate()
            .map(|(i, pair)| self.check(&pair[0], &pair[1], &format!("states[{}]", i + 1)))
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
    field: &str,
) -> Result<Transition, CliError> {
    let t = verifier
        .check_transition(state, last, interval)
        .map_err(|e| model_error(field, &e))?;
    Ok(Transition {
        frame: t.frame,
        valid: t.valid,
        violations: t
            .violations
            .iter()
            .map(|v| Violation {
                check: v.check.name(),
                value: Some(v.value).filter(|x| x.is_finite()),
                limit: Some(v.limit).filter(|x| x.is_finite()),
            })
            .collect(),
    })
}

/// The three ranges of a single-track model (a number `f` is `[-f, f]`), with a warning for
/// each that the lenient rule drops.
fn vehicle_ranges(
    steer: RangeInput,
    speed: RangeInput,
    accel: RangeInput,
    warnings: &mut Vec<String>,
) -> (RangeSpec, RangeSpec, RangeSpec) {
    warn_dropped("steer_range", steer, RangeKind::Symmetric, warnings);
    warn_dropped("speed_range", speed, RangeKind::Symmetric, warnings);
    warn_dropped("accel_range", accel, RangeKind::Symmetric, warnings);
    (steer.0, speed.0, accel.0)
}

/// The simulation loop, generic over the model so that the dispatch happens once.
fn simulate<M>(model: &M, initial: &State, actions: &[ActionInput]) -> Result<Run, CliError>
where
    M: PhysicsModel,
    M::Action: PairAction,
{
    let mut states = Vec::with_capacity(actions.len() + 1);
    let mut applied = Vec::with_capacity(actions.len());
    states.push(*initial);
    let mut state = *initial;
    for (i, input) in actions.iter().enumerate() {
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
