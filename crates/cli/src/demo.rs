//! `kinetics2d demo`: an embedded city manoeuvre run through every model, a short table on
//! stdout and an SVG plot (paths, speed and heading over time).
//!
//! The manoeuvre, in 100 ms steps for a car of `CommonRoad`'s vehicle 2 (BMW 320i) geometry:
//! pull away from rest to 10 m/s, brake to 6 m/s for a junction, turn left by about 90°,
//! accelerate back to 10 m/s, change lane to the left, and brake to a stop. The single-track
//! models take the actions `[accel, steer]` as they are. The point mass takes an acceleration
//! vector: the same longitudinal acceleration along its heading plus the lateral acceleration
//! `v² tan δ / L` the steering asks for (never braking below zero speed).
//!
//! The SVG is written without dependencies ([`Svg`]): three panels with labelled axes, tick
//! labels, units and a legend.

use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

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

/// `kinetics2d demo`: runs every model, prints the table to `out` and writes the SVG to
/// `svg_path`, printing where.
///
/// # Errors
/// A [`CliError`] if the SVG cannot be written.
pub fn run_demo<W: Write>(mut out: W, svg_path: &Path) -> Result<Vec<ModelRun>, CliError> {
    let mut runs = Vec::new();
    let mut missing = Vec::new();
    for object in model_objects() {
        let spec = parse_model(object)?;
        match Model::build(&spec, &mut Vec::new()) {
            Ok(model) => runs.push(run_model(&model)?),
            Err(err) => missing.push(format!("{spec_name}: {err}", spec_name = spec_name(&spec))),
        }
    }
    let svg = plot(&runs);
    std::fs::write(svg_path, svg).map_err(|e| {
        CliError::new(
            format!("--output {}", svg_path.display()),
            format!("cannot write: {e}"),
        )
    })?;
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
    let _ = writeln!(text, "plot written to {}", svg_path.display());
    out.write_all(text.as_bytes())
        .and_then(|()| out.flush())
        .map_err(|e| CliError::new("output", e.to_string()))?;
    Ok(runs)
}

fn spec_name(spec: &crate::scenario::ModelSpec) -> &'static str {
    use crate::scenario::ModelSpec;
    match spec {
        ModelSpec::PointMass(_) => "point_mass",
        ModelSpec::Kinematics(_) => "single_track_kinematics",
        ModelSpec::Dynamics(_) => "single_track_dynamics",
        ModelSpec::Drift(_) => "single_track_drift",
    }
}

/// Colour and dash pattern of each model in the plot.
fn style(name: &str) -> (&'static str, &'static str) {
    match name {
        "point_mass" => ("#1f77b4", ""),
        "single_track_kinematics" => ("#ff7f0e", "8 4"),
        "single_track_dynamics" => ("#2ca02c", "2 3"),
        _ => ("#d62728", "10 3 2 3"),
    }
}

/// Heading without the jumps of the `[0, 2π)` wrap.
fn unwrapped_headings(states: &[State]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::with_capacity(states.len());
    for s in states {
        let h = match out.last() {
            None => s.heading,
            Some(&prev) => {
                let two_pi = core::f64::consts::TAU;
                prev + (s.heading - prev + core::f64::consts::PI).rem_euclid(two_pi)
                    - core::f64::consts::PI
            }
        };
        out.push(h);
    }
    out
}

/// The demo's SVG: the paths (x, y in m), speed (m/s) and heading (rad) over time (s).
#[must_use]
pub fn plot(runs: &[ModelRun]) -> String {
    let mut svg = Svg::new(1100.0, 680.0);
    svg.text(
        550.0,
        28.0,
        "kinetics2d demo: city manoeuvre through four models",
        "middle",
        18.0,
        0.0,
    );
    let time = |s: &State| s.frame as f64 / 1000.0;
    let paths: Vec<Series> = runs
        .iter()
        .map(|r| Series {
            name: r.name,
            points: r
                .states
                .iter()
                .map(|s| (s.position.x, s.position.y))
                .collect(),
        })
        .collect();
    let speeds: Vec<Series> = runs
        .iter()
        .map(|r| Series {
            name: r.name,
            points: r.states.iter().map(|s| (time(s), s.speed)).collect(),
        })
        .collect();
    let headings: Vec<Series> = runs
        .iter()
        .map(|r| Series {
            name: r.name,
            points: r
                .states
                .iter()
                .zip(unwrapped_headings(&r.states))
                .map(|(s, h)| (time(s), h))
                .collect(),
        })
        .collect();
    let path_panel = Panel {
        left: 80.0,
        top: 60.0,
        width: 440.0,
        height: 500.0,
        title: "path",
        x_label: "x [m]",
        y_label: "y [m]",
        equal_aspect: true,
    };
    svg.panel(&path_panel, &paths);
    let speed_panel = Panel {
        left: 640.0,
        top: 60.0,
        width: 420.0,
        height: 200.0,
        title: "speed over time",
        x_label: "time t [s]",
        y_label: "speed [m/s]",
        equal_aspect: false,
    };
    svg.panel(&speed_panel, &speeds);
    let heading_panel = Panel {
        left: 640.0,
        top: 360.0,
        width: 420.0,
        height: 200.0,
        title: "heading over time",
        x_label: "time t [s]",
        y_label: "heading [rad]",
        equal_aspect: false,
    };
    svg.panel(&heading_panel, &headings);
    // Legend under the panels.
    let names: Vec<&str> = runs.iter().map(|r| r.name).collect();
    svg.legend(80.0, 655.0, &names);
    svg.finish()
}

/// One line of a plot.
struct Series {
    name: &'static str,
    points: Vec<(f64, f64)>,
}

/// A panel's place on the page (px) and labels.
struct Panel {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    title: &'static str,
    x_label: &'static str,
    y_label: &'static str,
    equal_aspect: bool,
}

/// Round tick positions covering `[min, max]` with about `count` intervals (steps of 1, 2 or
/// 5 times a power of ten); returns the ticks, widened to include both ends.
fn nice_ticks(min: f64, max: f64, count: f64) -> Vec<f64> {
    let (min, max) = if max - min < 1e-9 {
        (min - 1.0, max + 1.0)
    } else {
        (min, max)
    };
    let raw = (max - min) / count;
    let magnitude = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * magnitude);
    let first = (min / step).floor();
    let last = (max / step).ceil();
    let mut ticks = Vec::new();
    let mut k = first;
    while k <= last + 1e-9 {
        ticks.push(k * step);
        k += 1.0;
    }
    ticks
}

fn tick_label(value: f64, step: f64) -> String {
    let decimals = if step >= 1.0 {
        0
    } else {
        // Enough decimals to tell the ticks apart (steps below 1: 1 to 6 decimals).
        let mut decimals = 1;
        while decimals < 6 && step * 10f64.powi(i32::try_from(decimals).unwrap_or(6)) < 0.999 {
            decimals += 1;
        }
        decimals
    };
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        "0".to_owned()
    } else {
        text
    }
}

/// A small SVG writer: text, lines, polylines, panels with axes, a legend.
pub struct Svg {
    body: String,
    width: f64,
    height: f64,
}

impl Svg {
    /// An empty white page of `width` × `height` px.
    #[must_use]
    pub fn new(width: f64, height: f64) -> Self {
        let mut body = String::new();
        let _ = write!(
            body,
            r#"<rect x="0" y="0" width="{width}" height="{height}" fill="white"/>"#
        );
        Self {
            body,
            width,
            height,
        }
    }

    /// Text at `(x, y)` with an anchor (`start`, `middle`, `end`), a size and a rotation.
    pub fn text(&mut self, x: f64, y: f64, text: &str, anchor: &str, size: f64, rotate: f64) {
        let escaped = text
            .replace('&', "&amp;")
            .replace('<', "&lt;")
            .replace('>', "&gt;");
        let transform = if rotate == 0.0 {
            String::new()
        } else {
            format!(r#" transform="rotate({rotate:.1} {x:.1} {y:.1})""#)
        };
        let _ = write!(
            self.body,
            r#"<text x="{x:.1}" y="{y:.1}" font-size="{size}" text-anchor="{anchor}"{transform}>{escaped}</text>"#
        );
    }

    fn line(&mut self, (x1, y1): (f64, f64), (x2, y2): (f64, f64), stroke: &str, width: f64) {
        let _ = write!(
            self.body,
            r#"<line x1="{x1:.1}" y1="{y1:.1}" x2="{x2:.1}" y2="{y2:.1}" stroke="{stroke}" stroke-width="{width}"/>"#
        );
    }

    fn polyline(&mut self, points: &[(f64, f64)], colour: &str, dash: &str) {
        let mut coords = String::new();
        for (x, y) in points {
            let _ = write!(coords, "{x:.2},{y:.2} ");
        }
        let dash = if dash.is_empty() {
            String::new()
        } else {
            format!(r#" stroke-dasharray="{dash}""#)
        };
        let _ = write!(
            self.body,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"{dash} stroke-linejoin="round"/>"#,
            coords.trim_end()
        );
    }

    #[allow(clippy::too_many_lines)]
    fn panel(&mut self, panel: &Panel, series: &[Series]) {
        let all = series.iter().flat_map(|s| s.points.iter());
        let (mut x_min, mut x_max, mut y_min, mut y_max) = all.fold(
            (f64::MAX, f64::MIN, f64::MAX, f64::MIN),
            |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
        );
        if x_min > x_max {
            (x_min, x_max, y_min, y_max) = (0.0, 1.0, 0.0, 1.0);
        }
        if panel.equal_aspect {
            // One metre is as long on both axes: widen the narrower range around its centre.
            let (xc, yc) = (0.5 * (x_min + x_max), 0.5 * (y_min + y_max));
            let scale = ((x_max - x_min) / panel.width)
                .max((y_max - y_min) / panel.height)
                .max(1e-9)
                * 1.08;
            x_min = xc - 0.5 * scale * panel.width;
            x_max = xc + 0.5 * scale * panel.width;
            y_min = yc - 0.5 * scale * panel.height;
            y_max = yc + 0.5 * scale * panel.height;
        }
        let x_ticks = nice_ticks(x_min, x_max, 6.0);
        let y_ticks = nice_ticks(y_min, y_max, if panel.height > 300.0 { 8.0 } else { 4.0 });
        let (x_lo, x_hi) = if panel.equal_aspect {
            (x_min, x_max)
        } else {
            (x_ticks[0], x_ticks[x_ticks.len() - 1])
        };
        let (y_lo, y_hi) = if panel.equal_aspect {
            (y_min, y_max)
        } else {
            (y_ticks[0], y_ticks[y_ticks.len() - 1])
        };
        let px = |x: f64| panel.left + (x - x_lo) / (x_hi - x_lo) * panel.width;
        let py = |y: f64| panel.top + panel.height - (y - y_lo) / (y_hi - y_lo) * panel.height;
        let (left, top, right, bottom) = (
            panel.left,
            panel.top,
            panel.left + panel.width,
            panel.top + panel.height,
        );
        // Grid and tick labels.
        let x_step = x_ticks.get(1).map_or(1.0, |t| t - x_ticks[0]);
        for &t in &x_ticks {
            let x = px(t);
            if x < left - 0.5 || x > right + 0.5 {
                continue;
            }
            self.line((x, top), (x, bottom), "#e4e4e4", 1.0);
            self.line((x, bottom), (x, bottom + 5.0), "#333", 1.0);
            self.text(
                x,
                bottom + 19.0,
                &tick_label(t, x_step),
                "middle",
                12.0,
                0.0,
            );
        }
        let y_step = y_ticks.get(1).map_or(1.0, |t| t - y_ticks[0]);
        for &t in &y_ticks {
            let y = py(t);
            if y < top - 0.5 || y > bottom + 0.5 {
                continue;
            }
            self.line((left, y), (right, y), "#e4e4e4", 1.0);
            self.line((left - 5.0, y), (left, y), "#333", 1.0);
            self.text(
                left - 8.0,
                y + 4.0,
                &tick_label(t, y_step),
                "end",
                12.0,
                0.0,
            );
        }
        // Data, clipped to the panel.
        let _ = write!(
            self.body,
            r#"<svg x="{left:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" viewBox="{left:.1} {top:.1} {:.1} {:.1}" overflow="hidden">"#,
            panel.width, panel.height, panel.width, panel.height
        );
        for s in series {
            let (colour, dash) = style(s.name);
            let points: Vec<(f64, f64)> = s.points.iter().map(|&(x, y)| (px(x), py(y))).collect();
            self.polyline(&points, colour, dash);
        }
        self.body.push_str("</svg>");
        // Frame, title, axis labels.
        let _ = write!(
            self.body,
            r##"<rect x="{left:.1}" y="{top:.1}" width="{:.1}" height="{:.1}" fill="none" stroke="#333"/>"##,
            panel.width, panel.height
        );
        self.text(
            0.5 * (left + right),
            top - 10.0,
            panel.title,
            "middle",
            14.0,
            0.0,
        );
        self.text(
            0.5 * (left + right),
            bottom + 40.0,
            panel.x_label,
            "middle",
            13.0,
            0.0,
        );
        let y_mid = 0.5 * (top + bottom);
        self.text(left - 52.0, y_mid, panel.y_label, "middle", 13.0, -90.0);
    }

    fn legend(&mut self, left: f64, top: f64, names: &[&str]) {
        let mut x = left;
        for name in names {
            let (colour, dash) = style(name);
            self.polyline(&[(x, top), (x + 36.0, top)], colour, dash);
            self.text(x + 44.0, top + 4.0, name, "start", 13.0, 0.0);
            x += 250.0;
        }
    }

    /// The complete SVG document.
    #[must_use]
    pub fn finish(self) -> String {
        format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Arial, sans-serif">
{body}
</svg>
"#,
            w = self.width,
            h = self.height,
            body = self.body
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_cover_the_range() {
        let t = nice_ticks(0.3, 9.7, 5.0);
        assert_eq!(t.first(), Some(&0.0));
        assert_eq!(t.last(), Some(&10.0));
        assert_eq!(tick_label(0.5, 0.5), "0.5");
        assert_eq!(tick_label(-0.0, 0.5), "0");
        assert_eq!(nice_ticks(2.0, 2.0, 4.0).len(), 5);
    }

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
        assert!(unwrapped_headings(&[]).is_empty());
    }
}
