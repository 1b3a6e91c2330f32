//! The JSON documents `simulate` and `verify` print, streamed with `serde_json`'s serializer.
//!
//! Nothing is built as a JSON value tree: the states are written straight from the `Vec` the
//! simulation filled, through a `BufWriter`, so the output costs one pass. Floats use
//! `serde_json`'s shortest round-trip representation: parsing the output gives back the same
//! bits. [`write_simulate`] writes the simulate document with `serde_json`'s number formatter and
//! constant keys; [`SimulateDoc`] is the same document through serde (the tests check that the
//! two agree byte for byte).
//!
//! Shapes (docs/semantics.md §7):
//! - `simulate`: `{"model": {...}, "states": [state, ...], "applied_actions": [[a, b], ...]}`,
//!   the model object first (every parameter, as [`ModelSpec`] serializes it), each state
//!   `{"frame", "x", "y", "heading", "speed", "vx", "vy", "accel"}` plus, by model,
//!   `"yaw_rate", "slip_angle"` (single-track models) and `"omega_front", "omega_rear"` (drift);
//!   an optional value the state does not have (an initial state without a yaw rate) is `null`.
//! - `verify` of one trajectory: `{"valid": bool, "transitions": [{"frame", "valid",
//!   "decided_by", "inferred": {"action": [a, b], "residual"} | null, "violations": [{"check",
//!   "value", "limit"}]}]}`; of many tracks: `{"tracks": [{"id", "valid", "transitions"}],
//!   "summary": {...}, "valid"}` ([`crate::tracks`]).
//! - `simulate --format csv` ([`write_simulate_csv`]): a header with units (`frame_ms, x_m,
//!   y_m, heading_rad, speed_m_s, vx_m_s, vy_m_s, accel_m_s2`, then by model `yaw_rate_rad_s,
//!   slip_angle_rad`, `omega_front_rad_s, omega_rear_rad_s`, and the applied action's two
//!   columns), one row per state; a value the state lacks (the initial state's yaw rate, the
//!   initial state's applied action) is an empty cell.

use std::io::Write;

use kinetics2d::state::State;
use serde::Serialize;
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};
use serde_json::ser::{CompactFormatter, Formatter};

use crate::models::{Extras, Run, Transition};
use crate::progress::Progress;
use crate::scenario::ModelSpec;

/// The numbers every state prints after its `frame`, in order: the JSON key and the value.
fn numbers(s: &State) -> [(&'static str, f64); 7] {
    [
        ("x", s.position.x),
        ("y", s.position.y),
        ("heading", s.heading),
        ("speed", s.speed),
        ("vx", s.velocity.x),
        ("vy", s.velocity.y),
        ("accel", s.accel),
    ]
}

/// The optional numbers the model's states print after [`numbers`] (yaw rate and slip angle,
/// wheel speeds, as `extras` says): the JSON key and the value (`None` where the state lacks it).
fn optional_numbers(
    s: &State,
    extras: Extras,
) -> impl Iterator<Item = (&'static str, Option<f64>)> {
    let yaw_and_slip = [("yaw_rate", s.yaw_rate), ("slip_angle", s.slip_angle)];
    let wheels = [("omega_front", s.omega_front), ("omega_rear", s.omega_rear)];
    let take = |n: bool| if n { 2 } else { 0 };
    (yaw_and_slip.into_iter().take(take(extras.yaw_and_slip)))
        .chain(wheels.into_iter().take(take(extras.wheels)))
}

/// One state with the model's field set.
struct StateRow<'a> {
    state: &'a State,
    extras: Extras,
}

impl Serialize for StateRow<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.state;
        let len =
            8 + 2 * usize::from(self.extras.yaw_and_slip) + 2 * usize::from(self.extras.wheels);
        let mut row = serializer.serialize_struct("State", len)?;
        row.serialize_field("frame", &s.frame)?;
        for (key, value) in numbers(s) {
            row.serialize_field(key, &value)?;
        }
        for (key, value) in optional_numbers(s, self.extras) {
            row.serialize_field(key, &value)?;
        }
        row.end()
    }
}

struct States<'a> {
    states: &'a [State],
    extras: Extras,
}

impl Serialize for States<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(self.states.len()))?;
        for state in self.states {
            seq.serialize_element(&StateRow {
                state,
                extras: self.extras,
            })?;
        }
        seq.end()
    }
}

/// The `simulate` document.
pub struct SimulateDoc<'a> {
    /// The model that ran.
    pub model: &'a ModelSpec,
    /// The run to print.
    pub run: &'a Run,
    /// The model's field set.
    pub extras: Extras,
}

impl Serialize for SimulateDoc<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut doc = serializer.serialize_struct("Simulation", 3)?;
        doc.serialize_field("model", self.model)?;
        doc.serialize_field(
            "states",
            &States {
                states: &self.run.states,
                extras: self.extras,
            },
        )?;
        doc.serialize_field("applied_actions", &self.run.applied_actions)?;
        doc.end()
    }
}

/// The `verify` document.
#[derive(Serialize)]
pub struct VerifyDoc<'a> {
    /// Whether every transition is valid.
    pub valid: bool,
    /// Each transition's verdict.
    pub transitions: &'a [Transition],
}

/// Writes the `simulate` document for `run` as one line, then a newline, and flushes.
///
/// The document is the one [`SimulateDoc`] serializes, byte for byte; it is written here with
/// `serde_json`'s own number formatter (`CompactFormatter`: shortest round-trip floats) and the
/// keys as constant bytes, which skips `serde_json`'s per-key escaping and halves the writing
/// time of a large run.
///
/// # Errors
/// The writer's I/O error.
pub fn write_simulate<W: Write>(
    out: W,
    model: &ModelSpec,
    run: &Run,
    extras: Extras,
) -> std::io::Result<()> {
    write_simulate_with(out, model, run, extras, &mut Progress::hidden())
}

/// [`write_simulate`], reporting each state written to `progress`.
///
/// # Errors
/// The writer's I/O error.
pub fn write_simulate_with<W: Write>(
    out: W,
    model: &ModelSpec,
    run: &Run,
    extras: Extras,
    progress: &mut Progress,
) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
    let mut f = CompactFormatter;
    out.write_all(b"{\"model\":")?;
    serde_json::to_writer(&mut out, model).map_err(std::io::Error::from)?;
    out.write_all(b",\"states\":[")?;
    for (i, s) in run.states.iter().enumerate() {
        progress.set(i);
        out.write_all(if i == 0 {
            b"{\"frame\":"
        } else {
            b",{\"frame\":"
        })?;
        f.write_i64(&mut out, s.frame)?;
        for (key, value) in [
            (&b",\"x\":"[..], s.position.x),
            (b",\"y\":", s.position.y),
            (b",\"heading\":", s.heading),
            (b",\"speed\":", s.speed),
            (b",\"vx\":", s.velocity.x),
            (b",\"vy\":", s.velocity.y),
            (b",\"accel\":", s.accel),
        ] {
            out.write_all(key)?;
            write_number(&mut out, &mut f, value)?;
        }
        let mut optional = |out: &mut std::io::BufWriter<W>, key: &[u8], value: Option<f64>| {
            out.write_all(key)?;
            match value {
                Some(v) => write_number(out, &mut f, v),
                None => out.write_all(b"null"),
            }
        };
        if extras.yaw_and_slip {
            optional(&mut out, b",\"yaw_rate\":", s.yaw_rate)?;
            optional(&mut out, b",\"slip_angle\":", s.slip_angle)?;
        }
        if extras.wheels {
            optional(&mut out, b",\"omega_front\":", s.omega_front)?;
            optional(&mut out, b",\"omega_rear\":", s.omega_rear)?;
        }
        out.write_all(b"}")?;
    }
    out.write_all(b"],\"applied_actions\":[")?;
    for (i, [a, b]) in run.applied_actions.iter().enumerate() {
        out.write_all(if i == 0 { b"[" } else { b",[" })?;
        write_number(&mut out, &mut f, *a)?;
        out.write_all(b",")?;
        write_number(&mut out, &mut f, *b)?;
        out.write_all(b"]")?;
    }
    out.write_all(b"]}\n")?;
    out.flush()
}

/// A number as `serde_json` writes it: shortest round-trip, `null` if not finite (the models
/// never return one).
fn write_number<W: Write>(
    out: &mut W,
    f: &mut CompactFormatter,
    value: f64,
) -> std::io::Result<()> {
    if value.is_finite() {
        f.write_f64(out, value)
    } else {
        out.write_all(b"null")
    }
}

/// The header of `simulate --format csv`: the state's columns with units, then
/// `action_headers`.
#[must_use]
pub fn csv_header(extras: Extras, action_headers: [&'static str; 2]) -> Vec<&'static str> {
    let mut header = vec![
        "frame_ms",
        "x_m",
        "y_m",
        "heading_rad",
        "speed_m_s",
        "vx_m_s",
        "vy_m_s",
        "accel_m_s2",
    ];
    if extras.yaw_and_slip {
        header.extend(["yaw_rate_rad_s", "slip_angle_rad"]);
    }
    if extras.wheels {
        header.extend(["omega_front_rad_s", "omega_rear_rad_s"]);
    }
    header.extend(action_headers);
    header
}

/// Writes `run` as CSV (the `csv` crate's writer): [`csv_header`], then one row per state,
/// numbers in `serde_json`'s shortest round-trip form, empty cells for values a state lacks;
/// row `i > 0` ends with the action applied in step `i`.
///
/// # Errors
/// The writer's I/O error.
pub fn write_simulate_csv<W: Write>(
    out: W,
    run: &Run,
    extras: Extras,
    action_headers: [&'static str; 2],
    progress: &mut Progress,
) -> std::io::Result<()> {
    let mut csv = csv::WriterBuilder::new()
        .buffer_capacity(1 << 16)
        .from_writer(out);
    let io = |e: csv::Error| std::io::Error::other(e.to_string());
    csv.write_record(csv_header(extras, action_headers))
        .map_err(io)?;
    let mut cell = Vec::with_capacity(32);
    let mut number = |csv: &mut csv::Writer<W>, value: Option<f64>| {
        cell.clear();
        if let Some(v) = value.filter(|v| v.is_finite()) {
            CompactFormatter.write_f64(&mut cell, v)?;
        }
        csv.write_field(&cell).map_err(io)
    };
    for (i, s) in run.states.iter().enumerate() {
        progress.set(i);
        csv.write_field(s.frame.to_string()).map_err(io)?;
        for (_, v) in numbers(s) {
            number(&mut csv, Some(v))?;
        }
        for (_, v) in optional_numbers(s, extras) {
            number(&mut csv, v)?;
        }
        let applied = i.checked_sub(1).and_then(|k| run.applied_actions.get(k));
        number(&mut csv, applied.map(|a| a[0]))?;
        number(&mut csv, applied.map(|a| a[1]))?;
        csv.write_record(std::iter::empty::<&[u8]>()).map_err(io)?;
    }
    csv.flush()
}

/// Writes `doc` as one line of compact JSON, then a newline, and flushes.
///
/// # Errors
/// The writer's I/O error.
pub fn write_document<W: Write, T: Serialize>(out: W, doc: &T) -> std::io::Result<()> {
    let mut out = std::io::BufWriter::with_capacity(1 << 16, out);
    serde_json::to_writer(&mut out, doc).map_err(std::io::Error::from)?;
    out.write_all(b"\n")?;
    out.flush()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_writer_matches_serde() {
        let mut a = State::new(0, 0.1, -2.5e-300, 6.2, 1.0 / 3.0);
        a.yaw_rate = Some(0.25);
        let mut b = State::new(100, 1e300, 7.0, 0.0, -0.0);
        b.omega_front = Some(3.5);
        b.accel = f64::from(u32::MAX);
        let run = Run {
            states: vec![a, b],
            applied_actions: vec![[1.5, -0.1]],
        };
        let models = [
            ModelSpec::PointMass(kinetics2d::point_mass::PointMassParams::default()),
            ModelSpec::Kinematics(
                kinetics2d::single_track_kinematics::SingleTrackKinematicsParams::bmw_320i(),
            ),
            ModelSpec::Drift(Box::default()),
        ];
        for (model, (yaw_and_slip, wheels)) in
            models
                .iter()
                .zip([(false, false), (true, false), (true, true)])
        {
            let extras = Extras {
                yaw_and_slip,
                wheels,
            };
            let mut fast = Vec::new();
            write_simulate(&mut fast, model, &run, extras).unwrap();
            let mut slow = Vec::new();
            write_document(
                &mut slow,
                &SimulateDoc {
                    model,
                    run: &run,
                    extras,
                },
            )
            .unwrap();
            assert_eq!(
                String::from_utf8(fast).unwrap(),
                String::from_utf8(slow).unwrap()
            );
        }
        let mut empty = Vec::new();
        let model = ModelSpec::PointMass(kinetics2d::point_mass::PointMassParams::default());
        write_simulate(
            &mut empty,
            &model,
            &Run::default(),
            Extras {
                yaw_and_slip: false,
                wheels: false,
            },
        )
        .unwrap();
        assert_eq!(
            String::from_utf8(empty).unwrap(),
            "{\"model\":{\"type\":\"point_mass\",\"speed_range\":null,\"accel_range\":null,\
             \"interval\":100,\"delta_t\":null,\"backend\":\"newton\"},\"states\":[],\
             \"applied_actions\":[]}\n"
        );
    }
}
