//! The `kinetics2d` binary: argument parsing (clap) and exit codes over `kinetics2d_cli`.
//!
//! Exit codes: 0 success (verify: every transition valid), 1 verify found an invalid
//! transition, 2 bad input or a usage error, with one line `error: <field>: <message>` on
//! stderr and nothing on stdout.

use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use kinetics2d_cli::dataset::TimeUnit;
use kinetics2d_cli::{
    CliError, Format, InputFormat, NoiseFlags, SimulateOptions, Source, StatsOptions, VerifyOptions,
};

const EXAMPLES: &str = "\
Examples:
  kinetics2d demo                              # run the four models, write kinetics2d-demo.svg
  kinetics2d simulate scenario.json > out.json
  kinetics2d simulate scenario.json --plot run.png --format csv > run.csv
  cat scenario.json | kinetics2d simulate -
  kinetics2d simulate scenario.json | kinetics2d verify -
  kinetics2d verify recorded.json              # exit 0 valid, 1 invalid, 2 bad input
  kinetics2d stats tracks.jsonl                # a recording's consistency, to choose the noise
  kinetics2d verify --model car.json --noise-position 0.1 tracks.jsonl
  kinetics2d plot out.json recorded.json -o compare.svg

A scenario file:
  {\"model\": {\"type\": \"single_track_kinematics\", \"lf\": 1.4, \"lr\": 1.4,
             \"steer_range\": [-0.5, 0.5], \"speed_range\": [0, 30], \"accel_range\": [-8, 3]},
   \"initial_state\": {\"frame\": 0, \"x\": 0, \"y\": 0, \"heading\": 0, \"speed\": 10},
   \"actions\": [[1.0, 0.1], {\"action\": [0.5, 0.05], \"interval\": 50}]}";

const ABOUT: &str =
    "Physics models for traffic participants: simulate, verify and plot your scenarios";

const LONG_ABOUT: &str = "\
Physics models for traffic participants: simulate, verify and plot JSON scenarios.

Models: point_mass, single_track_kinematics, single_track_dynamics, single_track_drift.
Exit codes: 0 ok, 1 verify found an invalid transition, 2 bad input (one line on stderr naming
the field, nothing on stdout).";

const SIMULATE_ABOUT: &str = "\
Step a model through a scenario's actions and print every state as JSON or CSV.

Reads {\"model\": {...}, \"initial_state\": {...}, \"actions\": [[a, b], ...]} and prints
{\"model\": {...}, \"states\": [N+1 states], \"applied_actions\": [[a, b], ...]} on one line (the
model with every parameter the run used, so that `verify -` reads the output as it is).
Actions are [ax, ay] for the point mass and [accel, steer] for the single-track models; an
action may carry its own interval: {\"action\": [a, b], \"interval\": 33}. --actions FILE.csv
reads them from CSV instead; --format csv prints one row per state with units in the header;
--plot PATH writes the figure of the run.";

const SIMULATE_EXAMPLES: &str = "\
Examples:
  kinetics2d simulate scenario.json | python3 -m json.tool
  kinetics2d simulate scenario.json --actions actions.csv --format csv > states.csv
  kinetics2d simulate scenario.json --plot run.svg > run.json
  kinetics2d simulate scenario.json | kinetics2d verify -

An actions CSV (one row per step; an empty interval is the model's):
  accel,steer,interval
  1.0,0.1,
  0.5,0.05,50";

const VERIFY_ABOUT: &str = "\
Check that each state of a trajectory, or of many tracks, can follow its predecessor under the
model, within the recording's measurement noise.

Reads {\"model\": {...}, \"states\": [...]} (an optional \"initial_state\" comes first; a
`simulate` output is such a file as it is) and prints {\"valid\": bool, \"transitions\":
[{\"frame\", \"valid\", \"decided_by\", \"inferred\", \"violations\"}]}: decided_by is
reproduced (an admissible action, in inferred with its residual, explains the transition),
outer_bounds (not proven impossible) or rejected (the first violation names the check, its
value and limit). {\"model\", \"tracks\": [{\"id\", \"states\"}]}, JSON Lines (one track a line)
and CSV (one state a row, --columns) print {\"tracks\": [{\"id\", \"valid\", \"transitions\"}],
\"summary\": {...}, \"valid\"}, the tracks verified in parallel; JSON Lines and CSV stream and
take the model from --model FILE. \"noise\": {\"position\": m, \"heading\": rad, \"speed\": m/s}
(or --noise-*) is the recording's measurement noise (default none); `kinetics2d stats FILE`
helps choose it. Exit code 0 when every transition is valid, 1 otherwise, 2 on bad input.
Stderr says which checks cannot fire because a range is missing (\"no accel_range:
accelerations are not checked\"): valid then means valid under the checks that ran.";

const VERIFY_EXAMPLES: &str = "\
Examples:
  kinetics2d simulate s.json | kinetics2d verify -      # the scenario's own model and ranges
  kinetics2d verify --model s.json recorded.json         # a recording under the scenario's model
  kinetics2d verify --model car.json --format jsonl --noise-position 0.1 \\
      --noise-heading 0.05 --noise-speed 0.5 tracks.jsonl
  kinetics2d verify --model walker.json --derive --noise-position 0.05 \\
      --columns id=track_id,time=timestamp_ms,x=x,y=y --summary-only tracks.csv";

const STATS_ABOUT: &str = "\
Print a recording's own consistency statistics, to choose verify's noise bounds.

Per transition: positions against velocities |dp - (v0+v1) T/2|, the mean speed the positions
imply against the recorded speeds, the direction of travel against the mean heading, the speed
change |dv|/T and the acceleration 2|dp - v0 T|/T^2 the positions imply, each as p50, p90, p99
and max; then a starting noise. Reads what verify reads (JSON, JSON Lines, CSV with --columns);
no model is needed.";

const STATS_EXAMPLES: &str = "\
Examples:
  kinetics2d stats tracks.jsonl
  kinetics2d stats --columns id=track_id,time=timestamp_ms,heading=psi_rad,vx=vx,vy=vy tracks.csv";

const PLOT_ABOUT: &str = "\
Draw one or more trajectories over each other: the figure of `simulate --plot`.

Each FILE is a `simulate` output (JSON or --format csv) or a verify-style file of states (a
recording). The figure shows the paths (equal scales on both axes, a circle at each start and
a square at each end), speed and heading over time, and yaw rate and slip angle over time when
a file has them. SVG or PNG by the extension of --output.";

const PLOT_EXAMPLES: &str = "\
Example:
  kinetics2d simulate a.json > a.out.json && kinetics2d simulate b.json > b.out.json
  kinetics2d plot a.out.json b.out.json --output compare.png";

const DEMO_ABOUT: &str = "\
Run an embedded city manoeuvre through all four models, print a table and write a plot.

The manoeuvre pulls away from rest, turns left at a junction, changes lane and brakes to a stop.
The table gives each model's final position, heading and speed, its largest lateral acceleration
and whether its own verify accepts the trajectory; the figure (SVG or PNG by the extension)
shows the paths (m), the speed (m/s), heading (rad), yaw rate (rad/s) and slip angle (rad) over
time (s), with a legend.";

const DEMO_EXAMPLES: &str = "\
Example:
  kinetics2d demo --output /tmp/demo.svg
  kinetics2d demo --output demo.png";

#[derive(Debug, Parser)]
#[command(name = "kinetics2d", version, about = ABOUT, long_about = LONG_ABOUT, after_help = EXAMPLES)]
struct Cli {
    /// No progress bar (one is drawn on stderr only when it is a terminal and the work runs
    /// for over a second).
    #[arg(long, short, global = true)]
    quiet: bool,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    Simulate {
        /// The scenario file (JSON); `-` reads standard input.
        #[arg(value_name = "FILE")]
        file: String,
        /// The output: `json` (one document) or `csv` (one row per state).
        #[arg(long, value_enum, default_value = "json", value_name = "FORMAT")]
        format: Format,
        /// Read the actions from a CSV file instead of the scenario's `actions`: a header
        /// `accel,steer` (single-track models) or `ax,ay` (point mass), optionally `interval`
        /// (ms), and one row per step; `-` reads standard input.
        #[arg(long, value_name = "FILE.csv")]
        actions: Option<String>,
        /// Also write the figure of the run (path with start and end markers, speed, heading,
        /// yaw rate and slip over time) to PATH, SVG or PNG by its extension.
        #[arg(long, value_name = "PATH")]
        plot: Option<PathBuf>,
        /// Print the time spent parsing, simulating and writing to stderr.
        #[arg(long)]
        timings: bool,
    },
    Verify {
        /// The file: a `simulate` output or a model with states or tracks (JSON), JSON Lines
        /// (one track a line) or CSV (one state a row); `-` reads standard input.
        #[arg(value_name = "FILE")]
        file: String,
        /// Take the model from this file instead: a model object, or any file with a `model`
        /// (the scenario, a `simulate` output; its `noise`, if any, too). Required for JSON
        /// Lines and CSV.
        #[arg(long, value_name = "FILE")]
        model: Option<String>,
        /// The input's format; `auto`: by the extension (.jsonl/.ndjson, .csv, else JSON).
        #[arg(long, value_enum, default_value = "auto", value_name = "FORMAT")]
        format: InputFormat,
        #[command(flatten)]
        noise: NoiseFlags,
        /// CSV columns as key=header pairs (keys: id, time, x, y, heading, speed, vx, vy,
        /// accel, yaw_rate, slip_angle, omega_front, omega_rear; default: each key's own name,
        /// time in `frame`), e.g. id=track_id,time=timestamp_ms,heading=psi_rad.
        // The text is the --help text: plain names, as the user types them.
        #[allow(clippy::doc_markdown)]
        #[arg(long, value_name = "KEY=COLUMN,...")]
        columns: Option<String>,
        /// The unit of the CSV time column.
        #[arg(long, value_enum, default_value = "ms", value_name = "UNIT")]
        time_unit: TimeUnit,
        /// Make headings and speeds from the positions (central differences, the heading held
        /// below 0.2 m/s), their noise propagated from the position noise.
        #[arg(long)]
        derive: bool,
        /// With --derive: the participant's largest acceleration, lateral included, m/s²
        /// (default: the model's own bound).
        #[arg(long, value_name = "M/S2", requires = "derive")]
        derive_accel: Option<f64>,
        /// Print only the summary of a many-track run, not every transition.
        #[arg(long)]
        summary_only: bool,
        /// Threads verifying tracks (default: one per core).
        #[arg(long, value_name = "N")]
        threads: Option<usize>,
    },
    Stats {
        /// The recording: JSON (states or tracks), JSON Lines or CSV; `-` reads standard input.
        #[arg(value_name = "FILE")]
        file: String,
        /// The input's format; `auto`: by the extension.
        #[arg(long, value_enum, default_value = "auto", value_name = "FORMAT")]
        format: InputFormat,
        /// CSV columns as key=header pairs (as `verify --columns`).
        #[arg(long, value_name = "KEY=COLUMN,...")]
        columns: Option<String>,
        /// The unit of the CSV time column.
        #[arg(long, value_enum, default_value = "ms", value_name = "UNIT")]
        time_unit: TimeUnit,
        /// Make headings and speeds from the positions first (as `verify --derive`).
        #[arg(long)]
        derive: bool,
    },
    Plot {
        /// The files to draw: `simulate` outputs (JSON or CSV) or verify-style files of states;
        /// `-` reads standard input (once).
        #[arg(value_name = "FILE", required = true)]
        files: Vec<String>,
        /// Where to write the figure, SVG or PNG by its extension.
        #[arg(
            long,
            short,
            value_name = "PATH",
            default_value = "kinetics2d-plot.svg"
        )]
        output: PathBuf,
    },
    Demo {
        /// Where to write the figure, SVG or PNG by its extension.
        #[arg(
            long,
            short,
            value_name = "PATH",
            default_value = "kinetics2d-demo.svg"
        )]
        output: PathBuf,
    },
}

/// At most one of the files may be standard input.
fn one_stdin<'a>(files: impl IntoIterator<Item = (&'a str, &'a str)>) -> Result<(), CliError> {
    let mut seen: Option<&str> = None;
    for (flag, file) in files {
        if file == "-" {
            if let Some(first) = seen {
                return Err(CliError::new(
                    format!("{flag} -"),
                    format!("standard input is already read for {first}"),
                ));
            }
            seen = Some(flag);
        }
    }
    Ok(())
}

#[allow(clippy::too_many_lines)]
fn run(cli: Cli) -> Result<ExitCode, CliError> {
    let stdout = std::io::stdout();
    let stderr = std::io::stderr();
    let progress = !cli.quiet && stderr.is_terminal();
    match cli.command {
        Command::Simulate {
            file,
            format,
            actions,
            plot,
            timings,
        } => {
            one_stdin(
                [("FILE", file.as_str())]
                    .into_iter()
                    .chain(actions.as_deref().map(|a| ("--actions", a))),
            )?;
            let bytes = kinetics2d_cli::read_input(&file)?;
            let actions_bytes = actions
                .as_deref()
                .map(|a| kinetics2d_cli::read_file("--actions", a))
                .transpose()?;
            let options = SimulateOptions {
                timings,
                format,
                actions: actions
                    .as_deref()
                    .zip(actions_bytes.as_deref())
                    .map(|(name, bytes)| Source { name, bytes }),
                plot: plot.as_deref(),
                scenario_name: &file,
                progress,
            };
            kinetics2d_cli::run_simulate_with(&bytes, &options, stdout.lock(), stderr.lock())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Verify {
            file,
            model,
            format,
            noise,
            columns,
            time_unit,
            derive,
            derive_accel,
            summary_only,
            threads,
        } => {
            one_stdin(
                [("FILE", file.as_str())]
                    .into_iter()
                    .chain(model.as_deref().map(|m| ("--model", m))),
            )?;
            if let Some(n) = threads {
                if n == 0 {
                    return Err(CliError::new("--threads", "must be at least 1"));
                }
                // The first pool built in this process: it cannot already exist.
                let _ = rayon::ThreadPoolBuilder::new()
                    .num_threads(n)
                    .build_global();
            }
            let model_bytes = model
                .as_deref()
                .map(|m| kinetics2d_cli::read_file("--model", m))
                .transpose()?;
            let options = VerifyOptions {
                model: model
                    .as_deref()
                    .zip(model_bytes.as_deref())
                    .map(|(name, bytes)| Source { name, bytes }),
                progress,
                name: &file,
                format,
                noise,
                columns: columns.as_deref(),
                time_unit,
                derive,
                derive_accel,
                summary_only,
            };
            let (reader, size) = kinetics2d_cli::open_input(&file)?;
            let valid = kinetics2d_cli::run_verify_reader(
                reader,
                size,
                &options,
                stdout.lock(),
                stderr.lock(),
            )?;
            Ok(if valid {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Command::Stats {
            file,
            format,
            columns,
            time_unit,
            derive,
        } => {
            let options = StatsOptions {
                name: &file,
                format,
                columns: columns.as_deref(),
                time_unit,
                derive,
            };
            let (reader, _) = kinetics2d_cli::open_input(&file)?;
            kinetics2d_cli::stats::run_stats(reader, &options, stdout.lock())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Plot { files, output } => {
            one_stdin(files.iter().map(|f| ("FILE", f.as_str())))?;
            // The extension is checked before any file is read.
            kinetics2d_cli::plot::ImageFormat::from_path(&output, "--output")?;
            let contents = files
                .iter()
                .map(|f| kinetics2d_cli::read_input(f))
                .collect::<Result<Vec<_>, _>>()?;
            let sources: Vec<Source<'_>> = files
                .iter()
                .zip(&contents)
                .map(|(name, bytes)| Source { name, bytes })
                .collect();
            kinetics2d_cli::run_plot(&sources, &output, stdout.lock(), stderr.lock())?;
            Ok(ExitCode::SUCCESS)
        }
        Command::Demo { output } => {
            kinetics2d_cli::demo::run_demo_with(stdout.lock(), stderr.lock(), &output)?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

fn main() -> ExitCode {
    // clap prints help and --version with exit 0 and usage errors with exit 2.
    let matches = command().get_matches();
    let cli = match Cli::from_arg_matches(&matches) {
        Ok(cli) => cli,
        Err(err) => err.exit(),
    };
    match run(cli) {
        Ok(code) => code,
        Err(err) => {
            let _ = writeln!(std::io::stderr().lock(), "error: {err}");
            ExitCode::from(2)
        }
    }
}

/// The command with each subcommand's help: its about (the first line for `-h`), its
/// examples, and after the long help of `simulate` and `verify`, which read a model, the model
/// parameters (generated from the params structs).
fn command() -> clap::Command {
    let parameters = kinetics2d_cli::params_help::text();
    let mut command = Cli::command();
    for (name, about, examples, models) in [
        ("simulate", SIMULATE_ABOUT, SIMULATE_EXAMPLES, true),
        ("verify", VERIFY_ABOUT, VERIFY_EXAMPLES, true),
        ("stats", STATS_ABOUT, STATS_EXAMPLES, false),
        ("plot", PLOT_ABOUT, PLOT_EXAMPLES, false),
        ("demo", DEMO_ABOUT, DEMO_EXAMPLES, false),
    ] {
        command = command.mut_subcommand(name, |c| {
            let c = c.about(about.lines().next()).long_about(about);
            let c = c.after_help(examples);
            if models {
                c.after_long_help(format!("{examples}\n\n{parameters}"))
            } else {
                c
            }
        });
    }
    command
}
