//! Replay of every tactics2d 0.1.9 point-mass scenario (both backends).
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

mod common;

use common::{action, angle_diff, load, model, rel, state, velocity};
use kinetics2d_state::{PhysicsModel, State};
use rstest::rstest;
use serde_json::Value;

const STEP_TOL: f64 = 1e-12;
const TRAJECTORY_TOL: f64 = 1e-9;

/// Whether a documented deviation applies to stepping `input` under `act`.
fn deviation_applies(
    model: &kinetics2d_point_mass::PointMass,
    input: &State,
    act: kinetics2d_state::DVec2,
    interval: u32,
) -> bool {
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
    let v = velocity(reference);
    for (name, a, b) in [
        ("x", ours.x(), r.x()),
        ("y", ours.y(), r.y()),
        ("vx", ours.velocity.x, v.x),
        ("vy", ours.velocity.y, v.y),
        ("speed", ours.speed, reference["speed"].as_f64().unwrap()),
    ] {
        assert!(
            rel(a, b) <= tol,
            "{what}: {name} ours {a} reference {b} (rel {})",
            rel(a, b)
        );
    }
    assert_eq!(ours.frame, r.frame, "{what}: frame");
    if ours.velocity.length() > 0.0 {
        let d = angle_diff(ours.heading, r.heading);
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

fn replay(backend: &str) {
    let mut total = 0;
    let mut compared = 0;
    for path in common::scenario_files(backend) {
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        let data = load(&path);
        if name == "single_substep_grid" {
            for (i, case) in data["cases"].as_array().unwrap().iter().enumerate() {
                let model = model(&case["constructor_kwargs"]);
                let input = state(&case["initial_state"]);
                let act = action(&case["action"]);
                let interval = u32::try_from(case["interval"].as_u64().unwrap()).unwrap();
                total += 1;
                if deviation_applies(&model, &input, act, interval) {
                    continue;
                }
                let out = model.step(&input, act, Some(interval)).unwrap().state;
                compare(
                    &out,
                    &case["state"],
                    STEP_TOL,
                    &format!("{backend}/{name}[{i}]"),
                );
                compared += 1;
            }
            continue;
        }
        let model = model(&data["constructor_kwargs"]);
        let steps = data["steps"].as_array().unwrap();
        let mut input = state(&data["initial_state"]);
        let mut clean = true;
        for step in steps {
            let act = action(&step["action"]);
            let interval = u32::try_from(step["interval"].as_u64().unwrap()).unwrap();
            total += 1;
            if deviation_applies(&model, &input, act, interval) {
                clean = false;
            } else {
                let out = model.step(&input, act, Some(interval)).unwrap().state;
                compare(
                    &out,
                    &step["state"],
                    STEP_TOL,
                    &format!("{backend}/{name} step {}", step["k"]),
                );
                compared += 1;
            }
            input = state(&step["state"]);
        }
        if clean {
            // Whole trajectory from the initial state, our states feeding our next steps.
            let mut s = state(&data["initial_state"]);
            for step in steps {
                let interval = u32::try_from(step["interval"].as_u64().unwrap()).unwrap();
                s = model
                    .step(&s, action(&step["action"]), Some(interval))
                    .unwrap()
                    .state;
                compare(
                    &s,
                    &step["state"],
                    TRAJECTORY_TOL,
                    &format!("{backend}/{name} trajectory step {}", step["k"]),
                );
            }
        }
        eprintln!("{backend}/{name}: clean trajectory = {clean}");
    }
    eprintln!("{backend}: compared {compared} of {total} steps");
    // Most steps are outside every deviation; a replay that skips most of them proves little.
    assert!(
        compared * 10 >= total * 7,
        "{backend}: only {compared} of {total} steps compared"
    );
}

#[rstest]
#[case::newton("newton")]
#[case::euler("euler")]
fn replays_tactics2d_0_1_9(#[case] backend: &str) {
    replay(backend);
}
