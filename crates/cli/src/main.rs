//! The `kinetics2d` binary: argument parsing (clap) and exit codes over `kinetics2d_cli`.
//!
//! Exit codes: 0 success (verify: every transition valid), 1 verify found an invalid
//! transition, 2 bad input or a usage error, with one line `error: <field>: <message>` on
//! stderr and nothing on stdout.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

const EXAMPLES: &str = "\
Examples:
  kinetics2d demo                              # run the four models, write kinetics2d-demo.svg
  kinetics2d simulate scenario.json > out.json
  cat scenario.json | kinetics2d simulate -
  kinetics2d verify recorded.json              # exit 0 valid, 1 invalid, 2 bad input

A scenario file:
  {\"model\": {\"type\": \"single_track_kinematics\", \"lf\": 1.4, \"lr\": 1.4,
             \"steer_range\": [-0.5, 0.5], \"speed_range\": [0, 30], \"accel_range\": [-8, 3]},
   \"initial_state\": {\"frame\": 0, \"x\": 0, \"y\": 0, \"heading\": 0, \"speed\": 10},
   \"actions\": [[1.0, 0.1], {\"action\": [0.5, 0.05], \"interval\": 50}]}";

const ABOUT: &str = "Physics models for traffic participants: simulate and verify JSON scenarios";

const LONG_ABOUT: &str = "\
Physics models for traffic participants: simulate and verify JSON scenarios.

Models: point_mass, single_track_kinematics, single_track_dynamics, single_track_drift.
Exit codes: 0 ok, 1 verify found an invalid transition, 2 bad input (one line on stderr naming
the field, nothing on stdout).";

const SIMULATE_ABOUT: &str = "\
Step a model through a scenario's actions and print every state as JSON.

Reads {\"model\": {...}, \"initial_state\": {...}, \"actions\": [[a, b], ...]} and prints
{\"states\": [N+1 states], \"applied_actions\": [[a, b], ...]} on one line. Actions are [ax, ay]
for the point mass and [accel, steer] for the single-track models; an action may carry its own
interval: {\"action\": [a, b], \"interval\": 33}.";

const VERIFY_ABOUT: &str = "\
Check that each state of a trajectory can follow its predecessor under the model.

Reads {\"model\": {...}, \"states\": [...]} (an optional \"initial_state\" comes first) and prints
{\"valid\": bool, \"transitions\": [{\"frame\", \"valid\", \"violations\"}]}. Exit code 0 when
every transition is valid, 1 otherwise.";

const DEMO_ABOUT: &str = "\
Run an embedded city manoeuvre through all four models, print a table and write an SVG plot.

The manoeuvre pulls away from rest, turns left at a junction, changes lane and brakes to a stop.
The table gives each model's final position, heading and speed, its largest lateral acceleration
and whether its own verify accepts the trajectory; the SVG shows the paths (m), the speed (m/s)
and the heading (rad) over time (s), with a legend.";

#[derive(Debug, Parser)]
#[command(name = "kinetics2d", version, about = ABOUT, long_about = LONG_ABOUT, after_help = EXAMPLES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    #[command(
        about = SIMULATE_ABOUT.lines().next(),
        long_about = SIMULATE_ABOUT,
        after_help = "Example:\n  kinetics2d simulate scenario.json | python3 -m json.tool"
    )]
    Simulate {
        /// The scenario file (JSON); `-` reads standard input.
        #[arg(value_name = "FILE")]
        file: String,
        /// Print the time spent parsing, simulating and writing to stderr.
        #[arg(long)]
        timings: bool,
    },
    #[command(
        about = VERIFY_ABOUT.lines().next(),
        long_about = VERIFY_ABOUT,
        after_help = "Example:\n  kinetics2d simulate s.json | jq '{model: {type: \"point_mass\"}, states: .states}' | kinetics2d verify -"
    )]
    Verify {
        /// The file (JSON); `-` reads standard input.
        #[arg(value_name = "FILE")]
        file: String,
    },
    #[command(
        about = DEMO_ABOUT.lines().next(),
        long_about = DEMO_ABOUT,
        after_help = "Example:\n  kinetics2d demo --output /tmp/demo.svg"
    )]
    Demo {
        /// Where to write the SVG plot.
        #[arg(
            long,
            short,
            value_name = "PATH",
            default_value = "kinetics2d-demo.svg"
        )]
        output: PathBuf,
    },
}

fn main() -> ExitCode {
    // clap prints help and --version with exit 0 and usage errors with exit 2.
    let cli = Cli::parse();
    let stdout = std::io::stdout();
    let stderr = std::io::stderr();
    let result = match cli.command {
        Command::Simulate { file, timings } => {
            kinetics2d_cli::read_input(&file).and_then(|bytes| {
                kinetics2d_cli::run_simulate(&bytes, stdout.lock(), stderr.lock(), timings)
                    .map(|_| ExitCode::SUCCESS)
            })
        }
        Command::Verify { file } => kinetics2d_cli::read_input(&file).and_then(|bytes| {
            kinetics2d_cli::run_verify(&bytes, stdout.lock(), stderr.lock()).map(|valid| {
                if valid {
                    ExitCode::SUCCESS
                } else {
                    ExitCode::from(1)
                }
            })
        }),
        Command::Demo { output } => {
            kinetics2d_cli::demo::run_demo_with(stdout.lock(), stderr.lock(), &output)
                .map(|_| ExitCode::SUCCESS)
        }
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            let _ = writeln!(stderr.lock(), "error: {err}");
            ExitCode::from(2)
        }
    }
}
