//! The library behind the `kinetics2d` command line (docs/semantics.md §7): `simulate` and `verify` of
//! JSON scenario files, and a demo that plots the four models.
//!
//! The binary is a thin layer over [`run_simulate`], [`run_verify`] and [`demo::run_demo`];
//! each takes the input bytes and writers, so tests and benches call them directly.
//!
//! - [`scenario`]: the input types (serde, unknown fields refused, errors naming the field);
//! - [`models`]: one enum over the built models, dispatching `step` and the checks;
//! - [`output`]: the JSON documents, streamed;
//! - [`demo`]: the embedded city manoeuvre, its table and its SVG plot.
//!
//! Exit codes of the binary: 0 success (verify: valid), 1 verify found an invalid transition,
//! 2 bad input, with one line `error: <field>: <message>` on stderr and nothing on stdout. The
//! whole input is parsed and validated, and the whole simulation run, before anything is
//! printed, so an error never leaves a partial document on stdout.
//!
//! ```
//! let scenario = br#"{
//!   "model": {"type": "point_mass", "speed_range": 2.5},
//!   "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
//!   "actions": [[1, 0], {"action": [0, 1], "interval": 50}]
//! }"#;
//! let mut out = Vec::new();
//! let mut diag = Vec::new();
//! kinetics2d_cli::run_simulate(scenario, &mut out, &mut diag, false).unwrap();
//! let doc: serde_json::Value = serde_json::from_slice(&out).unwrap();
//! assert_eq!(doc["states"].as_array().unwrap().len(), 3);
//! assert_eq!(doc["states"][2]["frame"], 150);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

use core::fmt;
use std::io::{Read, Write};
use std::path::Path;
use std::time::{Duration, Instant};

pub mod demo;
pub mod models;
pub mod output;
pub mod plot;
pub mod scenario;

use models::Model;
use scenario::{SimulateFile, VerifyFile};

/// A bad input: the field (a JSON path such as `model.lf`, or the file) and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CliError {
    /// The field, e.g. `model.lf`, `actions[3]`, `states[2].frame`, `input`.
    pub field: String,
    /// What is wrong with it (one line).
    pub message: String,
}

impl CliError {
    /// An error at `field`.
    pub fn new(field: impl Into<String>, message: impl Into<String>) -> Self {
        // One line on stderr, whatever the message.
        let message: String = message.into();
        Self {
            field: field.into(),
            message: message.replace(['\n', '\r'], " "),
        }
    }

    fn output(err: &std::io::Error) -> Self {
        Self::new("output", err.to_string())
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.field, self.message)
    }
}

impl std::error::Error for CliError {}

/// Reads `FILE` (`-` is standard input) whole.
///
/// # Errors
/// A [`CliError`] naming the file when it cannot be read (missing, a directory, no permission).
pub fn read_input(file: &str) -> Result<Vec<u8>, CliError> {
    let mut bytes = Vec::new();
    if file == "-" {
        std::io::stdin()
            .lock()
            .read_to_end(&mut bytes)
            .map_err(|e| CliError::new("FILE -", format!("cannot read standard input: {e}")))?;
    } else {
        let path = Path::new(file);
        if path.is_dir() {
            return Err(CliError::new(
                format!("FILE {file}"),
                "is a directory, not a scenario file",
            ));
        }
        bytes = std::fs::read(path)
            .map_err(|e| CliError::new(format!("FILE {file}"), format!("cannot read: {e}")))?;
    }
    Ok(bytes)
}

/// How long each phase of `simulate` took.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timings {
    /// Parsing and validating the input.
    pub parse: Duration,
    /// Running the model.
    pub simulate: Duration,
    /// Serializing and writing the output.
    pub write: Duration,
    /// Number of steps.
    pub steps: usize,
}

impl fmt::Display for Timings {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let ms = |d: Duration| d.as_secs_f64() * 1e3;
        write!(
            f,
            "timings: {} steps, parse {:.1} ms, simulate {:.1} ms, write {:.1} ms",
            self.steps,
            ms(self.parse),
            ms(self.simulate),
            ms(self.write)
        )
    }
}

fn write_warnings<E: Write>(diag: &mut E, warnings: &[String]) {
    for warning in warnings {
        // A diagnostic that cannot be written is not worth failing the run for.
        let _ = writeln!(diag, "{warning}");
    }
}

/// `kinetics2d simulate`: parses the scenario `input`, runs it, and writes the document to
/// `out`; warnings (and, with `timings`, one timing line) go to `diag`.
///
/// # Errors
/// A [`CliError`] for bad input (nothing is written to `out` then) or an output error.
pub fn run_simulate<W: Write, E: Write>(
    input: &[u8],
    out: W,
    mut diag: E,
    timings: bool,
) -> Result<Timings, CliError> {
    let start = Instant::now();
    let file: SimulateFile = scenario::parse_document(input)?;
    let spec = scenario::parse_model(file.model)?;
    let mut warnings = Vec::new();
    let model = Model::build(&spec, &mut warnings)?;
    let initial = file.initial_state.to_state("initial_state")?;
    if file.actions.is_empty() {
        return Err(CliError::new(
            "actions",
            "must hold at least one action ([a, b] per step)",
        ));
    }
    let parsed = Instant::now();
    let run = model.simulate(&initial, &file.actions)?;
    // Only a run that succeeds warns: bad input gets its one error line alone.
    write_warnings(&mut diag, &warnings);
    drop(file.actions);
    let simulated = Instant::now();
    output::write_simulate(out, &run, model.extras()).map_err(|e| CliError::output(&e))?;
    let written = Instant::now();
    let t = Timings {
        parse: parsed - start,
        simulate: simulated - parsed,
        write: written - simulated,
        steps: run.applied_actions.len(),
    };
    if timings {
        let _ = writeln!(diag, "{t}");
    }
    Ok(t)
}

/// `kinetics2d verify`: parses the file `input` (model and states), checks each consecutive
/// pair, and writes the document to `out`. Returns whether every transition is valid.
///
/// # Errors
/// A [`CliError`] for bad input, including states whose frames do not increase.
pub fn run_verify<W: Write, E: Write>(input: &[u8], out: W, mut diag: E) -> Result<bool, CliError> {
    let file: VerifyFile = scenario::parse_document(input)?;
    let spec = scenario::parse_model(file.model)?;
    let mut warnings = Vec::new();
    let model = Model::build(&spec, &mut warnings)?;
    let mut states = Vec::with_capacity(file.states.len() + 1);
    if let Some(first) = &file.initial_state {
        states.push(first.to_state("initial_state")?);
    }
    let offset = states.len();
    for (i, s) in file.states.iter().enumerate() {
        let state = s.to_state(&format!("states[{i}]"))?;
        if let Some(last) = states.last() {
            if state.frame <= last.frame {
                let previous = if i == 0 {
                    "initial_state".to_owned()
                } else {
                    format!("states[{}]", i - 1)
                };
                return Err(CliError::new(
                    format!("states[{i}].frame"),
                    format!(
                        "frame {} does not increase over {previous}'s frame {}",
                        state.frame, last.frame
                    ),
                ));
            }
        }
        states.push(state);
    }
    if file.states.is_empty() {
        return Err(CliError::new("states", "must hold at least one state"));
    }
    let transitions = model.verify_all(&states).map_err(|e| {
        // Re-index errors onto `states` when an initial state came first.
        if offset == 1 { renumber(e) } else { e }
    })?;
    write_warnings(&mut diag, &warnings);
    let valid = transitions.iter().all(|t| t.valid);
    output::write_document(
        out,
        &output::VerifyDoc {
            valid,
            transitions: &transitions,
        },
    )
    .map_err(|e| CliError::output(&e))?;
    Ok(valid)
}

/// `states[i]` of the combined list is `states[i - 1]` of the file when `initial_state` came
/// first.
fn renumber(err: CliError) -> CliError {
    let field = err
        .field
        .strip_prefix("states[")
        .and_then(|rest| rest.split_once(']'))
        .and_then(|(index, rest)| {
            let i: usize = index.parse().ok()?;
            Some(format!("states[{}]{rest}", i.checked_sub(1)?))
        })
        .unwrap_or(err.field);
    CliError {
        field,
        message: err.message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renumbering() {
        let e = renumber(CliError::new("states[3]", "x"));
        assert_eq!(e.field, "states[2]");
        let e = renumber(CliError::new("model.lf", "x"));
        assert_eq!(e.field, "model.lf");
    }

    #[test]
    fn errors_are_one_line() {
        let e = CliError::new("input", "a\nb");
        assert_eq!(e.to_string(), "input: a b");
    }

    #[test]
    fn nothing_on_stdout_when_a_step_fails() {
        let scenario = br#"{"model": {"type": "point_mass"},
            "initial_state": {"frame": 0, "x": 1.7e308, "y": 0, "heading": 0, "speed": 1e308},
            "actions": [[1e308, 1e308], [1e308, 1e308]]}"#;
        let mut out = Vec::new();
        let err = run_simulate(scenario, &mut out, Vec::new(), false).unwrap_err();
        assert!(err.field.starts_with("actions["), "{err}");
        assert!(out.is_empty());
    }
}
