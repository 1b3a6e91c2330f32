//! The library behind the `kinetics2d` command line (docs/semantics.md §7): `simulate`,
//! `verify` and `plot` of your own scenarios and trajectories (JSON or CSV), and a demo that
//! plots the four models.
//!
//! The binary is a thin layer over [`run_simulate_with`], [`run_verify_with`], [`run_plot`]
//! and [`demo::run_demo_with`]; each takes the input bytes and writers, so tests and benches
//! call them directly ([`run_simulate`] and [`run_verify`] are the plain forms).
//!
//! - [`scenario`]: the input types (serde, unknown fields refused, errors naming the field) and
//!   the actions CSV;
//! - [`table`]: CSV input, columns by name, streamed, errors naming the row and column;
//! - [`trajectory`]: the files `plot` draws (JSON or CSV states);
//! - [`models`]: one enum over the built models, dispatching `step` and the checks;
//! - [`output`]: the JSON and CSV documents, streamed;
//! - [`plot`]: the one figure of every command, SVG or PNG;
//! - [`progress`]: the progress bar of long work on a terminal;
//! - [`params_help`]: the model parameters of `--help`, from the params structs' schemas;
//! - [`demo`]: the embedded city manoeuvre and its table.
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

pub mod dataset;
pub mod demo;
pub mod models;
pub mod output;
pub mod params_help;
pub mod plot;
pub mod progress;
pub mod scenario;
pub mod stats;
pub mod table;
pub mod tracks;
pub mod trajectory;

use kinetics2d::verify::Noise;
use models::Model;
use progress::Progress;
use scenario::{ModelSpec, SimulateFile, VerifyFile};
pub use stats::StatsOptions;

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
    read_file("FILE", file)
}

/// Reads the file of an argument or option (`flag`: `FILE`, `--actions`, `--model`) whole,
/// `-` being standard input.
///
/// # Errors
/// A [`CliError`] at `{flag} {file}` when it cannot be read.
pub fn read_file(flag: &str, file: &str) -> Result<Vec<u8>, CliError> {
    let what = if flag == "FILE" {
        "a scenario file"
    } else {
        "a file"
    };
    let (mut reader, size) = open(flag, file, what)?;
    let mut bytes = Vec::with_capacity(size.and_then(|s| usize::try_from(s).ok()).unwrap_or(0));
    reader.read_to_end(&mut bytes).map_err(|e| match file {
        "-" => CliError::new(
            format!("{flag} -"),
            format!("cannot read standard input: {e}"),
        ),
        _ => CliError::new(format!("{flag} {file}"), format!("cannot read: {e}")),
    })?;
    Ok(bytes)
}

/// Opens `FILE` (`-` is standard input) for reading as a stream, with its size when known
/// (for the progress bar).
///
/// # Errors
/// A [`CliError`] at `FILE {file}` when it cannot be opened (missing, a directory, no
/// permission).
pub fn open_input(file: &str) -> Result<(Box<dyn Read>, Option<u64>), CliError> {
    open("FILE", file, "a file")
}

/// Opens the file of `flag` (`-`: standard input), with its size when known; a directory is
/// an error saying it is not `what`.
fn open(flag: &str, file: &str, what: &str) -> Result<(Box<dyn Read>, Option<u64>), CliError> {
    if file == "-" {
        return Ok((Box::new(std::io::stdin()), None));
    }
    let path = Path::new(file);
    if path.is_dir() {
        let message = format!("is a directory, not {what}");
        return Err(CliError::new(format!("{flag} {file}"), message));
    }
    let f = std::fs::File::open(path)
        .map_err(|e| CliError::new(format!("{flag} {file}"), format!("cannot read: {e}")))?;
    let size = f.metadata().ok().map(|m| m.len());
    Ok((Box::new(f), size))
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

/// The format of `simulate`'s standard output (`--format`; each `help` is its `--help` text).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Format {
    /// One JSON document (`{"model", "states", "applied_actions"}`).
    #[default]
    #[value(help = "One JSON document")]
    Json,
    /// CSV, one row per state, a header with units ([`output::write_simulate_csv`]).
    #[value(help = "CSV, one row per state, a header with units")]
    Csv,
}

/// A file given by a flag, read whole: its name (for errors) and bytes.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The name errors give it (the path as given, or `-`).
    pub name: &'a str,
    /// Its contents.
    pub bytes: &'a [u8],
}

/// What `simulate` does besides running the scenario.
#[derive(Debug, Clone, Copy, Default)]
pub struct SimulateOptions<'a> {
    /// Print one timing line on `diag`.
    pub timings: bool,
    /// The format of the output.
    pub format: Format,
    /// Actions from CSV (`--actions FILE.csv`), replacing the scenario's.
    pub actions: Option<Source<'a>>,
    /// Write the figure of the run here (`--plot PATH`, `.svg` or `.png`).
    pub plot: Option<&'a Path>,
    /// The scenario's name for the figure's title (the file as given).
    pub scenario_name: &'a str,
    /// Draw a progress bar on stderr when the run takes long ([`progress`]); the binary
    /// sets it when stderr is a terminal and `--quiet` is not given.
    pub progress: bool,
}

/// `kinetics2d simulate`: parses the scenario `input`, runs it, and writes the document to
/// `out`; warnings (and, with `timings`, one timing line) go to `diag`.
///
/// # Errors
/// A [`CliError`] for bad input (nothing is written to `out` then) or an output error.
pub fn run_simulate<W: Write, E: Write>(
    input: &[u8],
    out: W,
    diag: E,
    timings: bool,
) -> Result<Timings, CliError> {
    run_simulate_with(
        input,
        &SimulateOptions {
            timings,
            ..SimulateOptions::default()
        },
        out,
        diag,
    )
}

/// [`run_simulate`] with every option: the output format, actions from CSV, a plot of the
/// run and a progress bar. The plot is written before anything goes to `out`, so a plot that
/// cannot be written leaves stdout empty too.
///
/// # Errors
/// A [`CliError`] for bad input (an unknown plot extension is found before the run), an
/// unwritable plot, or an output error.
pub fn run_simulate_with<W: Write, E: Write>(
    input: &[u8],
    options: &SimulateOptions<'_>,
    out: W,
    mut diag: E,
) -> Result<Timings, CliError> {
    let start = Instant::now();
    let plot_format = options
        .plot
        .map(|path| plot::ImageFormat::from_path(path, "--plot"))
        .transpose()?;
    let file: SimulateFile = scenario::parse_document(input)?;
    let spec = scenario::parse_model(file.model)?;
    let mut warnings = Vec::new();
    let model = Model::build(&spec, &mut warnings)?;
    let initial = file.initial_state.to_state("initial_state")?;
    let actions = match (options.actions, file.actions) {
        (Some(csv), _) => scenario::read_actions_csv(csv.bytes, csv.name, model.action_names())?,
        (None, Some(actions)) => actions,
        (None, None) => {
            return Err(CliError::new(
                "actions",
                "missing: the scenario has no `actions` (or give --actions FILE.csv)",
            ));
        }
    };
    if actions.is_empty() {
        return Err(CliError::new(
            "actions",
            "must hold at least one action ([a, b] per step)",
        ));
    }
    let parsed = Instant::now();
    let mut progress = Progress::since("steps", actions.len(), options.progress, start);
    let run = model.simulate(&initial, &actions, &mut progress)?;
    progress.finish();
    drop(actions);
    let simulated = Instant::now();
    if let (Some(path), Some(format)) = (options.plot, plot_format) {
        let title = format!(
            "kinetics2d simulate: {} ({})",
            model.name(),
            display_name(options.scenario_name)
        );
        let trace = plot::Trace {
            label: model.name(),
            states: &run.states,
        };
        warnings.extend(plot::write_figure(
            path,
            format,
            "--plot",
            &title,
            &[trace],
        )?);
    }
    // Only a run that succeeds warns: bad input gets its one error line alone.
    write_warnings(&mut diag, &warnings);
    let mut progress = Progress::since("states written", run.states.len(), options.progress, start);
    match options.format {
        Format::Json => {
            output::write_simulate_with(out, &spec, &run, model.extras(), &mut progress)
        }
        Format::Csv => output::write_simulate_csv(
            out,
            &run,
            model.extras(),
            model.applied_action_headers(),
            &mut progress,
        ),
    }
    .map_err(|e| CliError::output(&e))?;
    progress.finish();
    let written = Instant::now();
    let t = Timings {
        parse: parsed - start,
        simulate: simulated - parsed,
        write: written - simulated,
        steps: run.applied_actions.len(),
    };
    if options.timings {
        let _ = writeln!(diag, "{t}");
    }
    Ok(t)
}

/// A file's name for titles and legends: `standard input` for `-`, the path otherwise.
pub(crate) fn display_name(name: &str) -> &str {
    match name {
        "-" => "standard input",
        "" => "scenario",
        other => other,
    }
}

/// The format of `verify`'s (and `stats`') input (`--format`; each `help` is its `--help`
/// text).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum InputFormat {
    /// By the file's extension: `.jsonl` or `.ndjson` JSON Lines, `.csv` CSV, otherwise (and
    /// standard input) JSON.
    #[default]
    #[value(
        help = "By the file's extension: .jsonl or .ndjson JSON Lines, .csv CSV, otherwise JSON"
    )]
    Auto,
    /// One JSON document: `{"model", "states"}` or `{"model", "tracks"}`.
    #[value(help = "One JSON document (states or tracks)")]
    Json,
    /// JSON Lines: one track `{"id", "states"}` a line; the model from `--model FILE`.
    #[value(help = "JSON Lines: one track {\"id\", \"states\"} a line")]
    Jsonl,
    /// CSV: one state a row, columns by `--columns`; the model from `--model FILE`.
    #[value(help = "CSV: one state a row")]
    Csv,
}

impl InputFormat {
    /// The format of the file called `name` (resolving [`InputFormat::Auto`] by extension).
    #[must_use]
    // The name is lowercased first: the extension comparison is case-insensitive.
    #[allow(clippy::case_sensitive_file_extension_comparisons)]
    pub fn resolve(self, name: &str) -> Self {
        match self {
            Self::Auto => {
                let lower = name.to_ascii_lowercase();
                if lower.ends_with(".jsonl") || lower.ends_with(".ndjson") {
                    Self::Jsonl
                } else if lower.ends_with(".csv") {
                    Self::Csv
                } else {
                    Self::Json
                }
            }
            other => other,
        }
    }
}

/// The `--noise-*` flags of `verify`: each replaces the file's field (the doc comments are the
/// flags' `--help` texts).
#[derive(Debug, Clone, Copy, PartialEq, Default, clap::Args)]
pub struct NoiseFlags {
    /// Position noise of the recordings, m (Euclidean): replaces the file's `noise.position`.
    #[arg(long = "noise-position", value_name = "M")]
    pub position: Option<f64>,
    /// Heading noise, rad (point mass: the velocity's direction).
    #[arg(long = "noise-heading", value_name = "RAD")]
    pub heading: Option<f64>,
    /// Speed noise, m/s (point mass: the velocity's norm).
    #[arg(long = "noise-speed", value_name = "M/S")]
    pub speed: Option<f64>,
    /// Yaw-rate noise, rad/s, where states carry a yaw rate (`inf`: not measured).
    #[arg(long = "noise-yaw-rate", value_name = "RAD/S")]
    pub yaw_rate: Option<f64>,
    /// Slip-angle noise, rad, where states carry a slip angle.
    #[arg(long = "noise-slip-angle", value_name = "RAD")]
    pub slip_angle: Option<f64>,
    /// Wheel-speed noise, rad/s, where states carry wheel speeds.
    #[arg(long = "noise-wheel-speed", value_name = "RAD/S")]
    pub wheel_speed: Option<f64>,
}

impl NoiseFlags {
    /// `base` with every flag given replacing its field, validated.
    ///
    /// # Errors
    /// A [`CliError`] at the flag for a NaN or negative value, at `noise.FIELD` for a file's
    /// negative bound.
    pub fn apply(&self, base: Noise) -> Result<Noise, CliError> {
        base.validate().map_err(|e| state_error(&e))?;
        let mut noise = base;
        for (flag, value, slot) in [
            ("--noise-position", self.position, &mut noise.position),
            ("--noise-heading", self.heading, &mut noise.heading),
            ("--noise-speed", self.speed, &mut noise.speed),
            ("--noise-yaw-rate", self.yaw_rate, &mut noise.yaw_rate),
            ("--noise-slip-angle", self.slip_angle, &mut noise.slip_angle),
            (
                "--noise-wheel-speed",
                self.wheel_speed,
                &mut noise.wheel_speed,
            ),
        ] {
            if let Some(v) = value {
                if v.is_nan() || v < 0.0 {
                    return Err(CliError::new(
                        flag,
                        format!("must be a number >= 0 (inf: not measured), got {v}"),
                    ));
                }
                *slot = v;
            }
        }
        Ok(noise)
    }
}

/// A model-crate error as a [`CliError`] at the field it names (`noise.position`).
fn state_error(err: &kinetics2d::state::Error) -> CliError {
    use kinetics2d::state::Error;
    let field = match err {
        Error::NonFinite { field, .. } | Error::Negative { field, .. } => (*field).to_owned(),
        _ => "input".to_owned(),
    };
    CliError::new(field, err.to_string())
}

/// What `verify` does besides checking the file.
#[derive(Debug, Clone, Copy, Default)]
pub struct VerifyOptions<'a> {
    /// The model from another file (`--model FILE`: a model object, or any document with a
    /// `model`, such as the scenario, and then also its `noise`), replacing the file's own.
    pub model: Option<Source<'a>>,
    /// Draw a progress bar on stderr when the verification takes long.
    pub progress: bool,
    /// The input's name, for errors and to resolve [`InputFormat::Auto`] (`-`: standard
    /// input; empty: `input`).
    pub name: &'a str,
    /// The input's format.
    pub format: InputFormat,
    /// The `--noise-*` flags.
    pub noise: NoiseFlags,
    /// CSV: `--columns key=header,...` ([`dataset::ColumnMap`]).
    pub columns: Option<&'a str>,
    /// CSV: the time column's unit (`--time-unit`).
    pub time_unit: dataset::TimeUnit,
    /// Make headings and speeds from the positions (`--derive`).
    pub derive: bool,
    /// The participant's largest `|p''|`, m/s², for the noise of derived values
    /// (`--derive-accel`; default: the model's own bound).
    pub derive_accel: Option<f64>,
    /// Leave the tracks out of a many-track output (`--summary-only`).
    pub summary_only: bool,
}

/// `kinetics2d verify`: parses the file `input` (model and states), checks each consecutive
/// pair, and writes the document to `out`. Returns whether every transition is valid.
/// Warnings (dropped ranges, and the checks that cannot fire for want of a range) go to
/// `diag`.
///
/// # Errors
/// A [`CliError`] for bad input, including states whose frames do not increase.
pub fn run_verify<W: Write, E: Write>(input: &[u8], out: W, diag: E) -> Result<bool, CliError> {
    run_verify_with(input, &VerifyOptions::default(), out, diag)
}

/// [`run_verify`] with every option (a model from another file, noise, the input's format,
/// derived headings and speeds, a progress bar).
///
/// # Errors
/// As [`run_verify`], and for a `--model` file without a model.
pub fn run_verify_with<W: Write, E: Write>(
    input: &[u8],
    options: &VerifyOptions<'_>,
    out: W,
    diag: E,
) -> Result<bool, CliError> {
    run_verify_reader(input, None, options, out, diag)
}

/// A reader that counts the bytes read, for the progress of a stream.
struct Counting<R> {
    inner: R,
    count: std::rc::Rc<std::cell::Cell<usize>>,
}

impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.count.set(self.count.get() + n);
        Ok(n)
    }
}

/// [`run_verify_with`] on a reader: JSON is read whole, JSON Lines and CSV stream (a file
/// larger than memory works), `size` (bytes, when known) sizing the progress bar.
///
/// # Errors
/// As [`run_verify_with`].
#[allow(clippy::too_many_lines)]
pub fn run_verify_reader<R: Read, W: Write, E: Write>(
    input: R,
    size: Option<u64>,
    options: &VerifyOptions<'_>,
    out: W,
    mut diag: E,
) -> Result<bool, CliError> {
    let start = Instant::now();
    let (name, format, columns) = dataset::input(options.name, options.format, options.columns)?;
    let from_file = options.model.map(model_from_file).transpose()?;
    let mut warnings = Vec::new();
    let derive = dataset::Derive(options.derive);
    let file_noise = from_file.as_ref().and_then(|f| f.1);
    let settings = |noise: Option<Noise>| -> Result<tracks::Settings, CliError> {
        let base = noise.or(file_noise).unwrap_or(Noise::NONE);
        Ok(tracks::Settings {
            noise: options.noise.apply(base)?,
            derive: options.derive.then_some(options.derive_accel),
            summary_only: options.summary_only,
        })
    };
    let count = std::rc::Rc::new(std::cell::Cell::new(0usize));
    let reader = Counting {
        inner: input,
        count: count.clone(),
    };
    let position = || count.get();
    let stream_progress = || {
        Progress::since(
            "bytes",
            size.and_then(|s| usize::try_from(s).ok()).unwrap_or(0),
            options.progress && size.is_some(),
            start,
        )
    };
    let valid = match format {
        InputFormat::Jsonl | InputFormat::Csv => {
            let Some((spec, _)) = &from_file else {
                return Err(CliError::new(
                    "--model",
                    "missing: JSON Lines and CSV hold no model (give --model FILE)",
                ));
            };
            let model = Model::build(spec, &mut warnings)?;
            let settings = settings(None)?;
            let prepared = tracks::Prepared::new(&model, &settings, &mut warnings)?;
            let mut progress = stream_progress();
            let csv = format == InputFormat::Csv;
            let mut source =
                dataset::stream(reader, name, csv, &columns, options.time_unit, derive)?;
            let valid = tracks::run(
                &model,
                source.as_mut(),
                &prepared,
                options.summary_only,
                out,
                &mut progress,
                &position,
            )?;
            progress.finish();
            warnings.extend(model.unchecked_notes());
            valid
        }
        InputFormat::Json | InputFormat::Auto => {
            let mut file: VerifyFile = scenario::read_document(reader, name)?;
            let spec = match (from_file, file.model.take()) {
                (Some((spec, _)), _) => spec,
                (None, Some(model)) => scenario::parse_model(model)?,
                (None, None) => {
                    return Err(CliError::new(
                        "model",
                        "missing: the file has no `model` (or give --model FILE)",
                    ));
                }
            };
            let model = Model::build(&spec, &mut warnings)?;
            let settings = settings(file.noise)?;
            let prepared = tracks::Prepared::new(&model, &settings, &mut warnings)?;
            let recorded =
                file.take_recorded("give either `states` (one trajectory) or `tracks`, not both")?;
            let valid = match recorded {
                scenario::Recorded::Tracks(list) => {
                    if file.initial_state.is_some() {
                        return Err(CliError::new(
                            "initial_state",
                            "goes with `states`, not with `tracks`",
                        ));
                    }
                    if list.is_empty() {
                        return Err(CliError::new("tracks", "must hold at least one track"));
                    }
                    let mut source = dataset::DocumentTracks::new(list, derive);
                    let mut progress = Progress::hidden();
                    tracks::run(
                        &model,
                        &mut source,
                        &prepared,
                        options.summary_only,
                        out,
                        &mut progress,
                        &|| 0,
                    )?
                }
                scenario::Recorded::States(states) => verify_one(
                    &model,
                    file.initial_state.as_ref(),
                    &states,
                    &prepared,
                    derive,
                    options.progress,
                    start,
                    out,
                )?,
            };
            warnings.extend(model.unchecked_notes());
            valid
        }
    };
    write_warnings(&mut diag, &warnings);
    Ok(valid)
}

/// The one-trajectory form of `verify`: `{"valid", "transitions"}`.
#[allow(clippy::too_many_arguments)]
fn verify_one<W: Write>(
    model: &Model,
    initial: Option<&scenario::RecordedState>,
    recorded: &[scenario::RecordedState],
    prepared: &tracks::Prepared,
    derive: dataset::Derive,
    progress: bool,
    start: Instant,
    out: W,
) -> Result<bool, CliError> {
    if recorded.is_empty() {
        return Err(CliError::new("states", "must hold at least one state"));
    }
    let mut states = Vec::with_capacity(recorded.len() + 1);
    let mut from_velocity = Vec::with_capacity(recorded.len() + 1);
    if let Some(first) = initial {
        let (state, made) = dataset::to_state(first, derive, &|f| format!("initial_state.{f}"))?;
        states.push(state);
        from_velocity.push(made);
    }
    for (i, r) in recorded.iter().enumerate() {
        let (state, made) = dataset::to_state(r, derive, &|f| format!("states[{i}].{f}"))?;
        let previous = if i == 0 {
            "initial_state".to_owned()
        } else {
            format!("states[{}]", i - 1)
        };
        if let Some(last) = states.last() {
            if state.frame <= last.frame {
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
        from_velocity.push(made);
    }
    let offset = usize::from(initial.is_some());
    let extra = prepared.state_noise(&mut states, &from_velocity);
    let base = prepared.noise();
    let noise = |i: usize| match &extra {
        Some(e) => base.plus(&e[i - 1].max(&e[i])),
        None => base,
    };
    let mut progress = Progress::since("transitions", states.len() - 1, progress, start);
    let transitions = model
        .verify_all_noisy(&states, &noise, &mut progress)
        .map_err(|e| {
            // Re-index errors onto `states` when an initial state came first.
            if offset == 1 { renumber(e) } else { e }
        })?;
    progress.finish();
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

/// The model of a `--model FILE` (a model object with a `type`, or a document with a
/// `model`: a scenario, a `simulate` output), and the document's `noise` if it has one.
fn model_from_file(source: Source<'_>) -> Result<(ModelSpec, Option<Noise>), CliError> {
    let field = format!("--model {}", source.name);
    let within = |e: CliError| CliError::new(format!("{field}: {}", e.field), e.message);
    let value: serde_json::Value = scenario::parse_document(source.bytes).map_err(within)?;
    let (model, noise) = match value {
        serde_json::Value::Object(mut map) if !map.contains_key("type") => {
            let model = map.remove("model").ok_or_else(|| {
                CliError::new(
                    &field,
                    "neither a model object (no `type`) nor a file with a `model`",
                )
            })?;
            let noise = match map.remove("noise") {
                None => None,
                Some(v) => Some(
                    serde_path_to_error::deserialize::<_, Noise>(v)
                        .map_err(|e| within(scenario::path_error("noise", &e)))?,
                ),
            };
            (model, noise)
        }
        other => (other, None),
    };
    let spec = scenario::parse_model(model).map_err(within)?;
    Ok((spec, noise))
}

/// `kinetics2d plot`: draws the states of every `inputs` file (a `simulate` output, a
/// verify-style file of states, or `simulate --format csv` output) over each other and writes
/// the figure to `path` (`.svg` or `.png`); prints where on `out`, warnings on `diag`.
///
/// # Errors
/// A [`CliError`] naming the file (and its field, row or column) for bad input, an unknown
/// extension, or a figure that cannot be written.
pub fn run_plot<W: Write, E: Write>(
    inputs: &[Source<'_>],
    path: &Path,
    mut out: W,
    mut diag: E,
) -> Result<(), CliError> {
    let format = plot::ImageFormat::from_path(path, "--output")?;
    let mut runs = Vec::with_capacity(inputs.len());
    for source in inputs {
        runs.push(trajectory::read(source)?);
    }
    let labels: Vec<String> = runs
        .iter()
        .zip(inputs)
        .map(|(run, source)| match run.model {
            Some(model) => format!("{} ({model})", display_name(source.name)),
            None => display_name(source.name).to_owned(),
        })
        .collect();
    let traces: Vec<plot::Trace<'_>> = runs
        .iter()
        .zip(&labels)
        .map(|(run, label)| plot::Trace {
            label,
            states: &run.states,
        })
        .collect();
    let title = match labels.as_slice() {
        [one] => format!("kinetics2d plot: {one}"),
        many => format!("kinetics2d plot: {} trajectories", many.len()),
    };
    let warning = plot::write_figure(path, format, "--output", &title, &traces)?;
    write_warnings(&mut diag, &warning.into_iter().collect::<Vec<_>>());
    writeln!(out, "plot written to {}", path.display())
        .and_then(|()| out.flush())
        .map_err(|e| CliError::output(&e))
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
