//! The JSON documents `simulate` and `verify` print, streamed with serde_json's serializer.
//!
//! Nothing is built as a JSON value tree: the states are serialized straight from the `Vec`
//! the simulation filled, through a `BufWriter`, so the output costs one pass. Floats use
//! serde_json's shortest round-trip representation (ryu): parsing the output gives back the
//! same bits.
//!
//! Shapes (SEMANTICS §7):
//! - `simulate`: `{"states": [state, ...], "applied_actions": [[a, b], ...]}`, each state
//!   `{"frame", "x", "y", "heading", "speed", "vx", "vy", "accel"}` plus, by model,
//!   `"yaw_rate", "slip_angle"` (single-track models) and `"omega_front", "omega_rear"` (drift);
//!   an optional value the state does not have (an initial state without a yaw rate) is `null`.
//! - `verify`: `{"valid": bool, "transitions": [{"frame", "valid", "violations":
//!   [{"check", "value", "limit"}]}]}`.

use std::io::Write;

use kinetics2d::state::State;
use serde::Serialize;
use serde::ser::{SerializeSeq, SerializeStruct, Serializer};

use crate::models::{Extras, Run, Transition, Violation};

/// One state with the model's field set.
struct StateRow<'a> {
    state: &'a State,
    extras: Extras,
}

impl Serialize for StateRow<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.state;
        let len = 8 + 2 * usize::from(self.extras.yaw_and_slip) + 2 * usize::from(self.extras.wheels);
        let mut row = serializer.serialize_struct("State", len)?;
        row.serialize_field("frame", &s.frame)?;
        row.serialize_field("x", &s.position.x)?;
        row.serialize_field("y", &s.position.y)?;
        row.serialize_field("heading", &s.heading)?;
        row.serialize_field("speed", &s.speed)?;
        row.serialize_field("vx", &s.velocity.x)?;
        row.serialize_field("vy", &s.velocity.y)?;
        row.serialize_field("accel", &s.accel)?;
        if self.extras.yaw_and_slip {
            row.serialize_field("yaw_rate", &s.yaw_rate)?;
            row.serialize_field("slip_angle", &s.slip_angle)?;
        }
        if self.extras.wheels {
            row.serialize_field("omega_front", &s.omega_front)?;
            row.serialize_field("omega_rear", &s.omega_rear)?;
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
    /// The run to print.
    pub run: &'a Run,
    /// The model's field set.
    pub extras: Extras,
}

impl Serialize for SimulateDoc<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut doc = serializer.serialize_struct("Simulation", 2)?;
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

impl Serialize for Violation {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut v = serializer.serialize_struct("Violation", 3)?;
        v.serialize_field("check", self.check)?;
        v.serialize_field("value", &self.value)?;
        v.serialize_field("limit", &self.limit)?;
        v.end()
    }
}

impl Serialize for Transition {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut t = serializer.serialize_struct("Transition", 3)?;
        t.serialize_field("frame", &self.frame)?;
        t.serialize_field("valid", &self.valid)?;
        t.serialize_field("violations", &self.violations)?;
        t.end()
    }
}

/// The `verify` document.
pub struct VerifyDoc<'a> {
    /// Whether every transition is valid.
    pub valid: bool,
    /// Each transition's verdict.
    pub transitions: &'a [Transition],
}

impl Serialize for VerifyDoc<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut doc = serializer.serialize_struct("Verification", 2)?;
        doc.serialize_field("valid", &self.valid)?;
        doc.serialize_field("transitions", self.transitions)?;
        doc.end()
    }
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
