//! The scenario files of `simulate` and `verify` (docs/semantics.md §7), parsed with serde.
//!
//! Every object refuses unknown fields; a field of type `Option` may be left out (serde's rule
//! for a missing `Option`: `None`). The `model` object is first read as a small JSON value
//! and then parsed by its `type`, so that each model refuses the fields it does not have.
//! Errors are [`CliError`]s naming the field by its JSON path (`model.lf`, `actions[3][1]`,
//! `states[2].frame`), tracked by `serde_path_to_error` through `serde_json`'s own parser, so
//! syntax errors and out-of-range literals (`1e999`) name the field too.
//!
//! Numbers: `serde_json` refuses `NaN` and `Infinity` literals and numbers out of the f64 range;
//! a string where a number is expected (`"NaN"`) is a type error. Millisecond fields
//! (`interval`, `delta_t`, `frame`) are whole numbers: `33` and `33.0` are both 33 ms, `33.5` is
//! an error. `interval` must be at least 1; `delta_t` may be anything whole (the models apply the
//! seed's `max(delta_t, 1)` then `min(·, interval)`).

use core::fmt;

use kinetics2d::point_mass::PointMassParams;
use kinetics2d::single_track_drift::SingleTrackDriftParams;
use kinetics2d::single_track_dynamics::SingleTrackDynamicsParams;
use kinetics2d::single_track_kinematics::SingleTrackKinematicsParams;
use kinetics2d::state::serde_fields::{Millis, read_pair};
use kinetics2d::state::{DVec2, State};
use kinetics2d::verify::Noise;
use serde::de::{self, DeserializeOwned, Deserializer, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Serialize};
use serde_json::Value;

use crate::CliError;

/// The model types, as the `type` field spells them.
pub const MODEL_TYPES: [&str; 4] = [
    "point_mass",
    "single_track_kinematics",
    "single_track_dynamics",
    "single_track_drift",
];

/// A step interval: a whole number of milliseconds ≥ 1 that fits in `u32`
/// ([`kinetics2d::state::serde_fields::interval`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Interval(pub u32);

impl<'de> Deserialize<'de> for Interval {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        kinetics2d::state::serde_fields::interval(deserializer).map(Interval)
    }
}

/// Two numbers `[a, b]`: an action, `[ax, ay]` for the point mass and `[accel, steer]` for the
/// single-track models.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair(pub [f64; 2]);

impl<'de> Deserialize<'de> for Pair {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let visitor = ActionVisitor {
            with_interval: false,
        };
        deserializer
            .deserialize_seq(visitor)
            .map(|a| Pair(a.action))
    }
}

/// One action: `[a, b]`, or `{"action": [a, b], "interval": 33}` with its own interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActionInput {
    /// The two numbers.
    pub action: [f64; 2],
    /// The step's interval, ms (`None`: the model's).
    pub interval: Option<u32>,
}

/// What a [`Pair`] must be.
const PAIR: &str = "an action of two numbers [a, b]";

/// The visitor of an [`ActionInput`] (`with_interval`: either form) and of a [`Pair`] (the
/// `[a, b]` form alone).
struct ActionVisitor {
    with_interval: bool,
}

impl<'de> Visitor<'de> for ActionVisitor {
    type Value = ActionInput;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.with_interval {
            "an action [a, b] or {\"action\": [a, b], \"interval\": ms}"
        } else {
            PAIR
        })
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<ActionInput, A::Error> {
        Ok(ActionInput {
            action: read_pair(seq, PAIR)?,
            interval: None,
        })
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ActionInput, A::Error> {
        if !self.with_interval {
            return Err(de::Error::invalid_type(de::Unexpected::Map, &self));
        }
        let mut action = None;
        let mut interval = None;
        while let Some(key) = map.next_key::<String>()? {
            match key.as_str() {
                "action" if action.is_none() => action = Some(map.next_value::<Pair>()?.0),
                "interval" if interval.is_none() => {
                    interval = Some(map.next_value::<Interval>()?.0);
                }
                "action" | "interval" => {
                    return Err(de::Error::custom(format!("duplicate field `{key}`")));
                }
                // Fail inside the value, so that the error's path names the unknown key.
                _ => match map.next_value_seed(UnknownField(key))? {},
            }
        }
        Ok(ActionInput {
            action: action.ok_or_else(|| de::Error::missing_field("action"))?,
            interval,
        })
    }
}

/// A seed that refuses the value of an unknown key, naming the key.
struct UnknownField(String);

impl<'de> de::DeserializeSeed<'de> for UnknownField {
    type Value = Never;

    fn deserialize<D: Deserializer<'de>>(self, _deserializer: D) -> Result<Never, D::Error> {
        Err(de::Error::unknown_field(&self.0, &["action", "interval"]))
    }
}

/// The error type of [`UnknownField`]'s seed: it never produces a value.
enum Never {}

impl<'de> Deserialize<'de> for ActionInput {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(ActionVisitor {
            with_interval: true,
        })
    }
}

/// A state struct of the input files: `frame`, `x`, `y`, the fields given, then the optional
/// velocity, acceleration, yaw rate, slip angle and wheel speeds that every state input shares
/// (serde's `flatten` does not go with `deny_unknown_fields`), and the two conversions of those
/// shared fields.
macro_rules! state_input {
    (
        $(#[$meta:meta])*
        pub struct $name:ident { $($(#[$fmeta:meta])* pub $field:ident: $ty:ty,)* }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            /// ms, a whole number.
            pub frame: Millis,
            /// m.
            pub x: f64,
            /// m.
            pub y: f64,
            $($(#[$fmeta])* pub $field: $ty,)*
            /// m/s; with `vy`, the velocity vector (default: `speed` along `heading`).
            pub vx: Option<f64>,
            /// m/s; see `vx`.
            pub vy: Option<f64>,
            /// m/s² (what the step that produced the state applied; default 0).
            pub accel: Option<f64>,
            /// rad/s.
            pub yaw_rate: Option<f64>,
            /// rad.
            pub slip_angle: Option<f64>,
            /// rad/s (drift model).
            pub omega_front: Option<f64>,
            /// rad/s (drift model).
            pub omega_rear: Option<f64>,
        }

        impl $name {
            /// The velocity `(vx, vy)`, or None when neither is given.
            ///
            /// # Errors
            /// A [`CliError`] at `field("vy")` (or `vx`) when only one of them is given.
            pub fn velocity(
                &self,
                field: &dyn Fn(&str) -> String,
            ) -> Result<Option<DVec2>, CliError> {
                let missing = |name| CliError::new(field(name), "missing: vx and vy go together");
                match (self.vx, self.vy) {
                    (Some(vx), Some(vy)) => Ok(Some(DVec2::new(vx, vy))),
                    (None, None) => Ok(None),
                    (Some(_), None) => Err(missing("vy")),
                    (None, Some(_)) => Err(missing("vx")),
                }
            }

            /// `state` with this input's acceleration (along the heading, default 0), yaw rate,
            /// slip angle and wheel speeds.
            pub fn complete(&self, mut state: State) -> State {
                state.accel = self.accel.unwrap_or(0.0);
                state.acceleration = DVec2::new(
                    state.accel * state.heading.cos(),
                    state.accel * state.heading.sin(),
                );
                state.yaw_rate = self.yaw_rate;
                state.slip_angle = self.slip_angle;
                state.omega_front = self.omega_front;
                state.omega_rear = self.omega_rear;
                state
            }
        }
    };
}

state_input! {
    /// A state as written in `initial_state` and `states` (the shape `simulate` prints).
    pub struct StateInput {
        /// rad.
        pub heading: f64,
        /// m/s (signed for the single-track models).
        pub speed: f64,
    }
}

impl StateInput {
    /// The state, or an error naming `vx`/`vy` when only one of them is given.
    ///
    /// # Errors
    /// A [`CliError`] at `{path}.vx` or `{path}.vy`.
    pub fn to_state(&self, path: &str) -> Result<State, CliError> {
        let mut state = State::new(self.frame.0, self.x, self.y, self.heading, self.speed);
        if let Some(v) = self.velocity(&|name| format!("{path}.{name}"))? {
            state.velocity = v;
        }
        Ok(self.complete(state))
    }
}

state_input! {
    /// A recorded state of `verify`: the shape of [`StateInput`], with `heading` and `speed`
    /// optional (made from `vx`, `vy` where those are given, or from the positions with
    /// `--derive`; [`crate::dataset`]).
    pub struct RecordedState {
        /// rad (default: the direction of `vx`, `vy`).
        pub heading: Option<f64>,
        /// m/s (default: the norm of `vx`, `vy`).
        pub speed: Option<f64>,
    }
}

/// A track's id as a dataset gives it: a whole number or a string, printed back as given.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Deserialize, Serialize)]
#[serde(untagged)]
pub enum TrackId {
    /// A whole number.
    Number(i64),
    /// A string.
    Text(String),
}

impl fmt::Display for TrackId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Number(n) => write!(f, "{n}"),
            Self::Text(t) => f.write_str(t),
        }
    }
}

/// One track of a verify document's `tracks`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackInput {
    /// The track's id (a whole number or a string).
    pub id: TrackId,
    /// Its states, in frame order.
    pub states: Vec<RecordedState>,
}

/// One line of a JSON Lines file of tracks: `{"id", "states", ...}`. Other keys (a dataset's
/// `source`, `kind`, ...) are ignored; the model comes from `--model FILE`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct TrackLine {
    /// The track's id (default: the line number).
    pub id: Option<TrackId>,
    /// Its states, in frame order.
    pub states: Vec<RecordedState>,
}

/// A `model` object parsed by its `type`: the model crates' own parameter structs, which
/// carry the schema (field names, which are required, the defaults, the millisecond and range
/// forms) once for the command line, serde and Python.
///
/// It serializes as the `model` object `simulate` prints: `{"type": ..., every parameter}`,
/// omitted ones with the defaults the run used, which [`parse_model`] reads back to the same
/// parameters (so `simulate | verify -` checks with the scenario's own model and ranges).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "type")]
pub enum ModelSpec {
    /// `point_mass`.
    #[serde(rename = "point_mass")]
    PointMass(PointMassParams),
    /// `single_track_kinematics`.
    #[serde(rename = "single_track_kinematics")]
    Kinematics(SingleTrackKinematicsParams),
    /// `single_track_dynamics`.
    #[serde(rename = "single_track_dynamics")]
    Dynamics(SingleTrackDynamicsParams),
    /// `single_track_drift` (boxed: the tire's coefficients make it several times larger).
    #[serde(rename = "single_track_drift")]
    Drift(Box<SingleTrackDriftParams>),
}

impl ModelSpec {
    /// The model's name, as `type` spells it.
    #[must_use]
    pub fn name(&self) -> &'static str {
        match self {
            ModelSpec::PointMass(_) => MODEL_TYPES[0],
            ModelSpec::Kinematics(_) => MODEL_TYPES[1],
            ModelSpec::Dynamics(_) => MODEL_TYPES[2],
            ModelSpec::Drift(_) => MODEL_TYPES[3],
        }
    }
}

/// The file of `simulate`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimulateFile {
    /// The model object, parsed by [`parse_model`].
    pub model: Value,
    /// The first state.
    pub initial_state: StateInput,
    /// One action per step (required unless the actions come from `--actions FILE.csv`).
    pub actions: Option<Vec<ActionInput>>,
}

/// The file of `verify`: `states`, optionally preceded by `initial_state`, or `tracks`; a
/// `simulate` output as it is (`model`, `states`, `applied_actions`) is one.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VerifyFile {
    /// The model object, parsed by [`parse_model`] (required unless `--model FILE` gives it).
    pub model: Option<Value>,
    /// The measurement noise of the recorded states (default: none; `--noise-*` flags
    /// override each field).
    pub noise: Option<Noise>,
    /// A first state placed before `states` (optional, so that a simulate file with its
    /// `actions` replaced by `states` verifies).
    pub initial_state: Option<RecordedState>,
    /// The states, in frame order (one trajectory).
    pub states: Option<Vec<RecordedState>>,
    /// Many tracks instead of `states`: `[{"id", "states"}]`.
    pub tracks: Option<Vec<TrackInput>>,
    /// The actions a `simulate` output lists; read (each must be a pair of numbers) and not
    /// used: verification infers what each transition needs.
    pub applied_actions: Option<Vec<Pair>>,
}

/// The recorded states of a [`VerifyFile`]: one trajectory or many tracks.
#[derive(Debug)]
pub enum Recorded {
    /// `states` (one trajectory).
    States(Vec<RecordedState>),
    /// `tracks`: each track's id, the path of its states for errors (`tracks[i].states`) and
    /// its states.
    Tracks(Vec<(TrackId, String, Vec<RecordedState>)>),
}

impl VerifyFile {
    /// The file's `states` or `tracks`, taken out of it.
    ///
    /// # Errors
    /// A [`CliError`] at `tracks` (with the message `both`) when the file has both, at `states`
    /// when it has neither.
    pub fn take_recorded(&mut self, both: &str) -> Result<Recorded, CliError> {
        match (self.states.take(), self.tracks.take()) {
            (Some(_), Some(_)) => Err(CliError::new("tracks", both)),
            (None, None) => Err(CliError::new(
                "states",
                "missing: the file has neither `states` nor `tracks`",
            )),
            (Some(states), None) => Ok(Recorded::States(states)),
            (None, Some(tracks)) => Ok(Recorded::Tracks(
                tracks
                    .into_iter()
                    .enumerate()
                    .map(|(i, t)| (t.id, format!("tracks[{i}].states"), t.states))
                    .collect(),
            )),
        }
    }
}

/// A file `plot` draws: a `simulate` output or a verify-style file of states.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlotFile {
    /// The model object; only its `type` is used (for the legend).
    pub model: Option<Value>,
    /// A first state placed before `states`.
    pub initial_state: Option<StateInput>,
    /// The states, in frame order (a scenario's `actions` are refused with a hint).
    pub states: Option<Vec<StateInput>>,
    /// The actions of a `simulate` output (not drawn).
    pub applied_actions: Option<de::IgnoredAny>,
    /// A scenario's actions: refused, with the command that plots a scenario.
    pub actions: Option<de::IgnoredAny>,
}

/// Reads actions from CSV: a header with `accel,steer` (single-track models) or `ax,ay` (point
/// mass), as `names` gives them, and optionally `interval` (whole ms ≥ 1; an empty cell is the
/// model's interval), one row per step. `source` names the file in errors, which name the row
/// and column (`actions.csv row 3, column steer`).
///
/// # Errors
/// A [`CliError`] for a missing or unknown column, a cell that is not a finite number, an
/// interval that is not a whole number of milliseconds ≥ 1, or a file without rows.
pub fn read_actions_csv<R: std::io::Read>(
    reader: R,
    source: &str,
    names: [&str; 2],
) -> Result<Vec<ActionInput>, CliError> {
    use crate::table::{Column, Others, Table};
    let columns = vec![
        Column::required(names[0]),
        Column::required(names[1]),
        Column::optional("interval"),
    ];
    let mut table = Table::new(reader, source, columns, Others::Refuse)?;
    let mut actions = Vec::new();
    while let Some(row) = table.next_row()? {
        let a = row.required_number(0)?;
        let b = row.required_number(1)?;
        let interval =
            match row.millis(2)? {
                None => None,
                Some(ms) => Some(u32::try_from(ms).ok().filter(|&ms| ms >= 1).ok_or_else(
                    || {
                        CliError::new(
                            row.field(2),
                            format!("must be a whole number of milliseconds >= 1, got {ms}"),
                        )
                    },
                )?),
            };
        actions.push(ActionInput {
            action: [a, b],
            interval,
        });
    }
    if actions.is_empty() {
        return Err(CliError::new(
            source,
            format!(
                "no actions: the file has a header and no rows (one row {}, {} per step)",
                names[0], names[1]
            ),
        ));
    }
    Ok(actions)
}

/// A document whose top level must be a JSON object (serde's derived structs would also take
/// an array of their fields in order).
struct Root<T>(T);

struct RootVisitor<T>(core::marker::PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for RootVisitor<T> {
    type Value = Root<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON object")
    }

    fn visit_map<M: MapAccess<'de>>(self, map: M) -> Result<Root<T>, M::Error> {
        T::deserialize(de::value::MapAccessDeserializer::new(map)).map(Root)
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Root<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(RootVisitor(core::marker::PhantomData))
    }
}

/// Turns a `serde_path_to_error` error into a [`CliError`] whose field is the JSON path under
/// `prefix` (and, for a missing field, the field itself).
pub(crate) fn path_error(
    prefix: &str,
    err: &serde_path_to_error::Error<serde_json::Error>,
) -> CliError {
    let path = err.path().to_string();
    let mut field = match (prefix.is_empty(), path == ".") {
        (true, true) => "input".to_owned(),
        (true, false) => path,
        (false, true) => prefix.to_owned(),
        (false, false) => format!("{prefix}.{path}"),
    };
    let message = err.inner().to_string();
    if let Some(rest) = message.strip_prefix("missing field `") {
        if let Some(name) = rest.split('`').next() {
            if field == "input" {
                name.clone_into(&mut field);
            } else {
                field = format!("{field}.{name}");
            }
        }
    }
    CliError::new(field, message)
}

/// Parses a whole document from bytes, naming the field of any error.
///
/// # Errors
/// A [`CliError`] naming the JSON path of the first problem.
pub fn parse_document<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CliError> {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let Root(value) = serde_path_to_error::deserialize(&mut de).map_err(|e| path_error("", &e))?;
    de.end()
        .map_err(|e| CliError::new("input", e.to_string()))?;
    Ok(value)
}

/// Reads the whole of `reader` and parses it as a document ([`parse_document`]).
///
/// # Errors
/// A [`CliError`] at `name` when it cannot be read, else as [`parse_document`].
pub fn read_document<T: DeserializeOwned>(
    mut reader: impl std::io::Read,
    name: &str,
) -> Result<T, CliError> {
    let mut bytes = Vec::new();
    reader
        .read_to_end(&mut bytes)
        .map_err(|e| CliError::new(name, format!("cannot read: {e}")))?;
    parse_document(&bytes)
}

/// Parses one JSON object from `text` (a line of JSON Lines), naming the field of any error
/// (`input` for the object itself).
///
/// # Errors
/// A [`CliError`] naming the JSON path of the first problem.
pub fn parse_object<T: DeserializeOwned>(text: &str) -> Result<T, CliError> {
    parse_document(text.as_bytes())
}

fn from_model_value<T: DeserializeOwned>(value: Value) -> Result<T, CliError> {
    serde_path_to_error::deserialize(value).map_err(|e| path_error("model", &e))
}

/// Parses the `model` object by its `type`.
///
/// # Errors
/// A [`CliError`] at `model`, `model.type` or the offending parameter.
pub fn parse_model(value: Value) -> Result<ModelSpec, CliError> {
    let Value::Object(mut map) = value else {
        return Err(CliError::new(
            "model",
            format!(
                "must be an object with a `type`, got {}",
                kind_of_value(&value)
            ),
        ));
    };
    let expected = MODEL_TYPES.join(", ");
    let name = match map.remove("type") {
        Some(Value::String(name)) => name,
        Some(other) => {
            return Err(CliError::new(
                "model.type",
                format!(
                    "must be a string, one of {expected}; got {}",
                    kind_of_value(&other)
                ),
            ));
        }
        None => {
            return Err(CliError::new(
                "model.type",
                format!("missing; expected one of {expected}"),
            ));
        }
    };
    let rest = Value::Object(map);
    match name.as_str() {
        "point_mass" => from_model_value(rest).map(ModelSpec::PointMass),
        "single_track_kinematics" => from_model_value(rest).map(ModelSpec::Kinematics),
        "single_track_dynamics" => from_model_value(rest).map(ModelSpec::Dynamics),
        "single_track_drift" => from_model_value(rest).map(|p| ModelSpec::Drift(Box::new(p))),
        other => Err(CliError::new(
            "model.type",
            format!("unknown model type `{other}`; expected one of {expected}"),
        )),
    }
}

fn kind_of_value(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse_any<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, CliError> {
        serde_path_to_error::deserialize(&mut serde_json::Deserializer::from_slice(bytes))
            .map_err(|e| path_error("", &e))
    }

    fn err<T: DeserializeOwned + fmt::Debug>(json: &str) -> CliError {
        parse_any::<T>(json.as_bytes()).unwrap_err()
    }

    #[test]
    fn intervals_are_whole_milliseconds_of_at_least_one() {
        assert!(err::<Interval>("0").message.contains(">= 1"));
        assert!(err::<Interval>("-3").message.contains(">= 1"));
        assert!(err::<Interval>("33.5").message.contains("whole number"));
        assert_eq!(parse_any::<Interval>(b"1").unwrap(), Interval(1));
        assert_eq!(parse_any::<Interval>(b"33.0").unwrap(), Interval(33));
    }

    #[test]
    fn actions_both_forms() {
        let a: Vec<ActionInput> =
            parse_any(br#"[[1, 0.5], {"action": [2, 0], "interval": 33}]"#).unwrap();
        assert_eq!(a[0].action, [1.0, 0.5]);
        assert_eq!(a[0].interval, None);
        assert_eq!(a[1].interval, Some(33));
        let e = err::<Vec<ActionInput>>("[[1, 2], [1, 2, 3]]");
        assert_eq!(e.field, "[1]");
        let e = err::<Vec<ActionInput>>(r#"[{"action": [1, 2], "dt": 3}]"#);
        assert!(e.message.contains("unknown field"), "{e}");
        let e = err::<Vec<ActionInput>>(r#"[{"interval": 3}]"#);
        assert!(e.field.ends_with("action"), "{e}");
    }

    #[test]
    fn model_by_type() {
        let m = parse_model(serde_json::json!({"type": "point_mass", "backend": "euler"})).unwrap();
        assert!(
            matches!(m, ModelSpec::PointMass(p) if p.backend == kinetics2d::integrate::PointMassBackend::Euler)
        );
        let e = parse_model(serde_json::json!({"type": "point_mass", "lf": 1})).unwrap_err();
        assert!(e.field.starts_with("model"), "{e}");
        assert!(e.message.contains("unknown field `lf`"), "{e}");
        let e = parse_model(serde_json::json!({"type": "single_track_kinematics", "lf": 1}))
            .unwrap_err();
        assert_eq!(e.field, "model.lr");
        let e = parse_model(serde_json::json!({"type": "car"})).unwrap_err();
        assert_eq!(e.field, "model.type");
        let e = parse_model(serde_json::json!({"lf": 1})).unwrap_err();
        assert_eq!(e.field, "model.type");
        let e = parse_model(serde_json::json!([1])).unwrap_err();
        assert_eq!(e.field, "model");
        let d = parse_model(serde_json::json!({"type": "single_track_dynamics", "lf": 1,
            "lr": 1, "mass": 1000, "mass_height": 0.5, "I_z": 2000}))
        .unwrap();
        assert!(matches!(d, ModelSpec::Dynamics(p) if p.i_z == 2000.0 && p.mu == 0.7));
    }

    #[test]
    fn state_velocity_pairs() {
        let s: StateInput =
            parse_document(br#"{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1, "vx": 1}"#)
                .unwrap();
        assert_eq!(
            s.to_state("initial_state").unwrap_err().field,
            "initial_state.vy"
        );
        let s: StateInput = parse_document(
            br#"{"frame": 5, "x": 1, "y": 2, "heading": 0, "speed": 1, "vx": 0.5, "vy": 0.5}"#,
        )
        .unwrap();
        let state = s.to_state("initial_state").unwrap();
        assert_eq!(state.velocity, DVec2::new(0.5, 0.5));
        assert_eq!(state.frame, 5);
    }

    #[test]
    fn documents_are_objects() {
        let e = parse_document::<StateInput>(b"[0, 0, 0, 0, 1]").unwrap_err();
        assert_eq!(e.field, "input");
        assert!(e.message.contains("a JSON object"), "{e}");
    }
}
