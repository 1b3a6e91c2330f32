//! Replay of every tactics2d 0.1.9 point-mass scenario (both backends; a test per file of
//! `tests/data/PointMass_newton` and `tests/data/PointMass_euler`, found by glob).
//!
//! Each step is replayed from the reference state that precedes it. A step is compared to the
//! reference unless one of kinetics2d's documented deviations applies to it (docs/deviations.md,
//! rows P1–P5, each with its own test in `deviations.rs`):
//! - the action's norm is outside `accel_range` (P1: kinetics2d clips it by norm);
//! - the input speed is outside `speed_range` (P3: kinetics2d clamps it first);
//! - the speed leaves the range inside the interval but not at its end (P2, newton);
//! - the new velocity is zero, where only the heading differs (P4: kinetics2d keeps it).
//!
//! Tolerance: `|ours − reference| ≤ 1e-12 · max(1, |reference|)` on x, y, vx, vy, speed, and
//! 1e-12 rad on the heading compared modulo 2π (P5: kinetics2d reports `[0, 2π)`). Scenarios in
//! which no deviation applies to any step are also replayed as whole trajectories from their
//! initial state, to 1e-9 relative.

use std::path::{Path, PathBuf};

use kinetics2d_point_mass::{
    DVec2, PhysicsModel, PointMass, PointMassBackend, PointMassParams, RangeSpec, State,
};
use kinetics2d_testkit::measure::{heading_err, rel_err};
use kinetics2d_testkit::reference;
use rstest::rstest;
use serde_json::Value;

const STEP_TOL: f64 = 1e-12;
const TRAJECTORY_TOL: f64 = 1e-9;

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

fn range(v: &Value) -> RangeSpec {
    match v {
        Value::Null => RangeSpec::Unbounded,
        Value::Array(a) => RangeSpec::Pair(num(&a[0]), num(&a[1])),
        other => RangeSpec::Scalar(num(other)),
    }
}

/// The model of a scenario's `constructor_kwargs`.
fn model(kwargs: &Value) -> PointMass {
    let backend = match kwargs["backend"].as_str().unwrap() {
        "newton" => PointMassBackend::Newton,
        "euler" => PointMassBackend::Euler,
        other => panic!("backend {other}"),
    };
    PointMass::new(PointMassParams {
        speed_range: range(&kwargs["speed_range"]),
        accel_range: range(&kwargs["accel_range"]),
        interval: u32::try_from(kwargs["interval"].as_u64().unwrap()).unwrap(),
        delta_t: kwargs["delta_t"].as_i64(),
        backend,
    })
    .unwrap()
}

/// A reference state as a kinetics2d State: the velocity is `(vx, vy)` when set, otherwise
/// speed along the heading (tactics2d's `State.velocity`).
fn state(v: &Value) -> State {
    let frame = v["frame"].as_i64().unwrap();
    let heading = num(&v["heading"]);
    let s = State::new(frame, num(&v["x"]), num(&v["y"]), heading, 0.0);
    if let (Some(vx), Some(vy)) = (v["vx"].as_f64(), v["vy"].as_f64()) {
        s.with_velocity(DVec2::new(vx, vy))
    } else {
        State::new(frame, s.x(), s.y(), heading, num(&v["speed"]))
    }
}

fn action(v: &Value) -> DVec2 {
    DVec2::new(num(&v[0]), num(&v[1]))
}

fn interval(v: &Value) -> u32 {
    u32::try_from(v["interval"].as_u64().unwrap()).unwrap()
}

/// Whether a documented deviation applies to stepping `input` under `act`.
fn deviation_applies(model: &PointMass, input: &State, act: DVec2, interval: u32) -> bool {
    if model.clip_accel(act) != act {
        return true;
    }
    if model.clamp_velocity(input.velocity, input.heading) != input.velocity {
        return true;
    }
    if let Some(range) = model.limits().speed {
        // Newton: does the speed leave the range strictly inside the interval? Sample finely;
        // a crossing that returns by the end is where tactics2d (end check only) differs.
        let t = f64::from(interval) / 1000.0;
        let end = input.velocity + act * t;
        let end_inside = range.contains(end.length());
        let dips = (1..1000).any(|i| {
            let v = input.velocity + act * (t * f64::from(i) / 1000.0);
            !range.contains(v.length())
        });
        if dips && end_inside {
            return true;
        }
    }
    false
}

fn compare(ours: &State, reference: &Value, tol: f64, what: &str) {
    let r = state(reference);
    let v = DVec2::new(
        num(&reference["velocity"][0]),
        num(&reference["velocity"][1]),
    );
    for (name, a, b) in [
        ("x", ours.x(), r.x()),
        ("y", ours.y(), r.y()),
        ("vx", ours.velocity.x, v.x),
        ("vy", ours.velocity.y, v.y),
        ("speed", ours.speed, num(&reference["speed"])),
    ] {
        assert!(
            rel_err(a, b) <= tol,
            "{what}: {name} ours {a} reference {b} (rel {})",
            rel_err(a, b)
        );
    }
    assert_eq!(ours.frame, r.frame, "{what}: frame");
    if ours.velocity.length() > 0.0 {
        let d = heading_err(ours.heading, r.heading);
        assert!(
            d <= tol,
            "{what}: heading ours {} reference {} (diff {d})",
            ours.heading,
            r.heading
        );
    }
    assert!(
        (0.0..std::f64::consts::TAU).contains(&ours.heading),
        "{what}: heading {} not in [0, 2π)",
        ours.heading
    );
}

/// Replays one file; returns (steps compared, steps in the file).
fn replay(path: &Path) -> (usize, usize) {
    let name = reference::name(path);
    let data: Value = reference::read_json(path);
    let (mut total, mut compared) = (0, 0);
    if name == "single_substep_grid" {
        for (i, case) in data["cases"].as_array().unwrap().iter().enumerate() {
            let model = model(&case["constructor_kwargs"]);
            let input = state(&case["initial_state"]);
            let act = action(&case["action"]);
            total += 1;
            if deviation_applies(&model, &input, act, interval(case)) {
                continue;
            }
            let out = model.step(&input, act, Some(interval(case))).unwrap().state;
            compare(&out, &case["state"], STEP_TOL, &format!("{name}[{i}]"));
            compared += 1;
        }
        return (compared, total);
    }
    let model = model(&data["constructor_kwargs"]);
    let steps = data["steps"].as_array().unwrap();
    let mut input = state(&data["initial_state"]);
    let mut clean = true;
    for step in steps {
        let act = action(&step["action"]);
        total += 1;
        if deviation_applies(&model, &input, act, interval(step)) {
            clean = false;
        } else {
            let out = model.step(&input, act, Some(interval(step))).unwrap().state;
            let what = format!("{name} step {}", step["k"]);
            compare(&out, &step["state"], STEP_TOL, &what);
            compared += 1;
        }
        input = state(&step["state"]);
    }
    if clean {
        // Whole trajectory from the initial state, our states feeding our next steps.
        let mut s = state(&data["initial_state"]);
        for step in steps {
            s = model
                .step(&s, action(&step["action"]), Some(interval(step)))
                .unwrap()
                .state;
            let what = format!("{name} trajectory step {}", step["k"]);
            compare(&s, &step["state"], TRAJECTORY_TOL, &what);
        }
    }
    eprintln!("{name}: compared {compared} of {total} steps, clean trajectory = {clean}");
    (compared, total)
}

#[rstest]
fn replays_tactics2d_0_1_9(#[files("tests/data/PointMass_*/*.json")] path: PathBuf) {
    let (_, total) = replay(&path);
    assert!(total > 0, "{}: no steps", path.display());
}

/// Most steps are outside every deviation; a replay that skips most of them proves little.
#[rstest]
#[case::newton("newton")]
#[case::euler("euler")]
fn most_steps_are_compared(#[case] backend: &str) {
    let folder = kinetics2d_testkit::data!().join(format!("PointMass_{backend}"));
    let (mut compared, mut total) = (0, 0);
    for path in reference::json_files(&folder) {
        let (c, t) = replay(&path);
        compared += c;
        total += t;
    }
    eprintln!("{backend}: compared {compared} of {total} steps");
    assert!(
        compared * 10 >= total * 7,
        "{backend}: only {compared} of {total} steps compared"
    );
}
