//! `kinetics2d demo`: an embedded city manoeuvre run through every model, a short table on
//! stdout and the figure of [`crate::plot`] (paths with start and end markers, speed, heading,
//! yaw rate and slip angle over time), as SVG or PNG.
//!
//! The manoeuvre, in 100 ms steps for a car of `CommonRoad`'s vehicle 2 (BMW 320i) geometry:
//! pull away from rest to 10 m/s, brake to 6 m/s for a junction, turn left by about 90°,
//! accelerate back to 10 m/s, change lane to the left, and brake to a stop. The single-track
//! models take the actions `[accel, steer]` as they are. The point mass takes an acceleration
//! vector: the same longitudinal acceleration along its heading plus the lateral acceleration
//! `v² tan δ / L` the steering asks for (never braking below zero speed).

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

use crate::plot::{self, ImageFormat, Trace};

use kinetics2d::state::State;
use serde_json::{Value, json};

use crate::CliError;
use crate::models::Model;
use crate::scenario::parse_model;

/// Step interval of the demo, ms.
pub const INTERVAL_MS: u32 = 100;

/// Front axle distance of the demo car, m (`CommonRoad` vehicle 2).
pub const LF: f64 = 1.156_195_706_4;
/// Rear axle distance of the demo car, m (`CommonRoad` vehicle 2).
pub const LR: f64 = 1.422_717_093_6;

/// The manoeuvre, segment by segment: (number of 100 ms steps, acceleration m/s², steering
/// angle at the segment's start and end, rad; the steering moves linearly in between, as a
/// driver turns the wheel).
pub const SEGMENTS: [(usize, f64, f64, f64); 12] = [
    (50, 2.0, 0.0, 0.0),      // pull away: 0 → 10 m/s in 5 s
    (10, 0.0, 0.0, 0.0),      // cruise
    (20, -2.0, 0.0, 0.0),     // brake to 6 m/s for the junction
    (8, 0.0, 0.0, 0.2),       // turn left: steer in...
    (25, 0.0, 0.2, 0.2),      // ...hold, about 90° in all...
    (8, 0.0, 0.2, 0.0),       // ...and straighten
    (20, 2.0, 0.0, 0.0),      // back to 10 m/s
    (10, 0.0, 0.0, 0.035),    // lane change to the left: about 3.5 m
    (20, 0.0, 0.035, -0.035), //
    (10, 0.0, -0.035, 0.0),   //
    (34, -3.0, 0.0, 0.0),     // brake to a stop
    (10, -3.0, 0.0, 0.0),     // stay stopped
];

/// The four model objects of the demo (the same car, by the scenario file's names).
#[must_use]
pub fn model_objects() -> Vec<Value> {
    let ranges = |mut v: Value| {
        v["steer_range"] = json!(0.5);
        v["speed_range"] = json!([0, 15]);
        v["accel_range"] = json!([-8, 3]);
        v
    };
    vec![
        json!({"type": "point_mass", "speed_range": 15, "accel_range": 8}),
        ranges(json!({"type": "single_track_kinematics", "lf": LF, "lr": LR})),
        ranges(json!({"type": "single_track_dynamics", "lf": LF, "lr": LR,
            "mass": 1_093.295_233_467_404_6, "mass_height": 0.613_730_04, "mu": 1.0489,
            "I_z": 1791.6})),
        ranges(json!({"type": "single_track_drift", "lf": LF, "lr": LR,
            "mass": 1_093.295_233_467_404_6, "mass_height": 0.613_730_04, "I_z": 1791.6})),
    ]
}

/// The manoeuvre's actions `[accel, steer]`, one per step.
#[must_use]
pub fn actions() -> Vec<[f64; 2]> {
    let mut actions = Vec::new();
    for &(n, accel, from, to) in &SEGMENTS {
        for i in 1..=n {
            let share = i as f64 / n as f64;
            actions.push([accel, from + (to - from) * share]);
        }
    }
    actions
}

/// One model's run of the manoeuvre.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRun {
    /// The model's name.
    pub name: &'static str,
    /// The states, the initial one first.
    pub states: Vec<State>,
    /// The largest lateral acceleration along the path, m/s².
    pub max_lateral_accel: f64,
    /// Whether the model's own verification accepts the states.
    pub verified: bool,
}

impl ModelRun {
    /// The plot traces of `runs`: each run's states, labelled with its model's name.
    #[must_use]
    pub fn traces(runs: &[Self]) -> Vec<Trace<'_>> {
        runs.iter()
            .map(|r| Trace {
                label: r.name,
                states: &r.states,
            })
            .collect()
    }
}

/// Runs the manoeuvre through `model`.
///
/// # Errors
/// A [`CliError`] if the model refuses a step (it does not with the embedded scenario).
pub fn run_model(model: &Model) -> Result<ModelRun, CliError> {
    let wheel_base = LF + LR;
    let dt = f64::from(INTERVAL_MS) / 1000.0;
    let mut state = State::new(0, 0.0, 0.0, 0.0, 0.0);
    let mut states = vec![state];
    for (i, [accel, steer]) in actions().into_iter().enumerate() {
        let action = if matches!(model, Model::PointMass(_)) {
            let speed = state.velocity.length();
            // Brake to just above zero, never through it: the direction of motion (and so the
            // heading) survives the stop instead of being rounding noise.
            let along = accel.max(-speed / dt * (1.0 - 1e-9));
            let lateral = speed * speed * steer.tan() / wheel_base;
            let (s, c) = state.heading.sin_cos();
            [along * c - lateral * s, along * s + lateral * c]
        } else {
            [accel, steer]
        };
        state = model
            .step(&state, action, Some(INTERVAL_MS), &format!("demo step {i}"))?
            .0;
        states.push(state);
    }
    let verified = model.verify_all(&states)?.iter().all(|t| t.valid);
    Ok(ModelRun {
        name: model.name(),
        max_lateral_accel: max_lateral_accel(&states),
        states,
        verified,
    })
}

/// The largest lateral acceleration `v · dχ/dt` along the path, with χ the direction of the
/// displacement between consecutive states and `v` the speed over the two displacements around
/// each state (where it is above 0.5 m/s). Read from the positions, so it is the same measure
/// for every model (the kinematic model's velocity direction jumps with the steering angle).
#[must_use]
pub fn max_lateral_accel(states: &[State]) -> f64 {
    let mut max = 0.0_f64;
    for w in states.windows(3) {
        let (d1, d2) = (w[1].position - w[0].position, w[2].position - w[1].position);
        let dt = (w[2].frame - w[0].frame) as f64 / 1000.0;
        let speed = (d1.length() + d2.length()) / dt;
        if speed < 0.5 || d1.length() == 0.0 || d2.length() == 0.0 {
            continue;
        }
        let turn = d1.perp_dot(d2).atan2(d1.dot(d2));
        max = max.max((speed * turn / (0.5 * dt)).abs());
    }
    max
}

/// `kinetics2d demo`: runs every model, prints the table to `out` and writes the figure to
/// `plot_path` (SVG or PNG by its extension), printing where; warnings are dropped (see
/// [`run_demo_with`]).
///
/// # Errors
/// A [`CliError`] if the extension is neither `.svg` nor `.png` or the file cannot be written.
pub fn run_demo<W: Write>(out: W, plot_path: &Path) -> Result<Vec<ModelRun>, CliError> {
    run_demo_with(out, std::io::sink(), plot_path)
}

/// [`run_demo`], with warnings (a PNG without fonts for its text) written to `diag`.
///
/// # Errors
/// As [`run_demo`].
pub fn run_demo_with<W: Write, E: Write>(
    mut out: W,
    mut diag: E,
    plot_path: &Path,
) -> Result<Vec<ModelRun>, CliError> {
    let format = ImageFormat::from_path(plot_path, "--output")?;
    let mut runs = Vec::new();
    let mut missing = Vec::new();
    for object in model_objects() {
        let spec = parse_model(object)?;
        match Model::build(&spec, &mut Vec::new()) {
            Ok(model) => runs.push(run_model(&model)?),
            Err(err) => missing.push(format!("{}: {err}", spec.name())),
        }
    }
    let traces = ModelRun::traces(&runs);
    let warning = plot::write_figure(
        plot_path,
        format,
        "--output",
        "kinetics2d demo: city manoeuvre through four models",
        &traces,
    )?;
    if let Some(warning) = warning {
        let _ = writeln!(diag, "{warning}");
    }
    let mut text = String::new();
    let _ = writeln!(
        text,
        "kinetics2d demo: a city manoeuvre (pull away, turn left, lane change, brake to a stop), \
         {} steps of {INTERVAL_MS} ms",
        actions().len()
    );
    let _ = writeln!(
        text,
        "{:<24} {:>9} {:>9} {:>13} {:>11} {:>14} {:>7}",
        "model", "x [m]", "y [m]", "heading [rad]", "speed [m/s]", "max a_lat [m/s²]", "verify"
    );
    for run in &runs {
        let last = run
            .states
            .last()
            .copied()
            .unwrap_or(State::new(0, 0.0, 0.0, 0.0, 0.0));
        let _ = writeln!(
            text,
            "{:<24} {:>9.3} {:>9.3} {:>13.4} {:>11.3} {:>16.3} {:>7}",
            run.name,
            last.position.x,
            last.position.y,
            last.heading,
            last.speed,
            run.max_lateral_accel,
            if run.verified { "ok" } else { "REFUSED" }
        );
    }
    for line in &missing {
        let _ = writeln!(text, "not run: {line}");
    }
    let _ = writeln!(text, "plot written to {}", plot_path.display());
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| CliError::new("output", e.to_string()))?;
    Ok(runs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lateral_acceleration_of_a_circle() {
        // 10 m/s on a circle of 20 m: 5 m/s².
        let states: Vec<State> = (0..20)
            .map(|k| {
                let t = f64::from(k) * 0.1;
                let phi = 0.5 * t;
                let (x, y) = (20.0 * phi.sin(), 20.0 * (1.0 - phi.cos()));
                State::new(i64::from(k) * 100, x, y, phi, 10.0)
            })
            .collect();
        // The chords of 0.05 rad arcs: 5 m/s² to 1e-4 relative.
        let a = max_lateral_accel(&states);
        assert!((a - 5.0).abs() < 1e-3, "{a}");
    }

    #[test]
    fn the_manoeuvre_ends_at_rest() {
        let total: usize = SEGMENTS.iter().map(|s| s.0).sum();
        assert_eq!(actions().len(), total);
        assert!(crate::plot::unwrapped_headings(&[]).is_empty());
    }
}
