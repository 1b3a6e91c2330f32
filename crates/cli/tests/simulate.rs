//! `kinetics2d simulate` and `verify` through the built binary: output shapes, bit-exact round
//! trips against the library's own steps, per-step intervals, every backend, and agreement of
//! simulate with verify.

mod common;

use kinetics2d::prelude::*;
use rstest::rstest;
use serde_json::Value;

/// A state of the output as a library `State` (the fields simulate prints).
fn state_of(v: &Value) -> (i64, [f64; 7]) {
    let f = |k: &str| {
        v[k].as_f64()
            .unwrap_or_else(|| panic!("{k} is a number in {v}"))
    };
    (
        v["frame"].as_i64().expect("frame is an integer"),
        [
            f("x"),
            f("y"),
            f("heading"),
            f("speed"),
            f("vx"),
            f("vy"),
            f("accel"),
        ],
    )
}

fn bits(s: &State) -> (i64, [f64; 7]) {
    (
        s.frame,
        [
            s.position.x,
            s.position.y,
            s.heading,
            s.speed,
            s.velocity.x,
            s.velocity.y,
            s.accel,
        ],
    )
}

fn assert_same_bits(printed: (i64, [f64; 7]), expected: (i64, [f64; 7])) {
    assert_eq!(printed.0, expected.0);
    for (a, b) in printed.1.iter().zip(expected.1) {
        assert_eq!(a.to_bits(), b.to_bits(), "{a} != {b}");
    }
}

const PM_ACTIONS: [[f64; 2]; 5] = [
    [1.0, 0.1],
    [0.3, -0.7],
    [-2.0, 0.25],
    [0.1, 0.123_456_789_012_345_67],
    [3.0, 3.0],
];

#[rstest]
#[case::newton("newton", PointMassBackend::Newton)]
#[case::euler("euler", PointMassBackend::Euler)]
fn point_mass_round_trips_bit_for_bit(#[case] name: &str, #[case] backend: PointMassBackend) {
    let actions: Vec<String> = PM_ACTIONS
        .iter()
        .enumerate()
        .map(|(i, [a, b])| {
            if i == 2 {
                format!(r#"{{"action": [{a:?}, {b:?}], "interval": 33}}"#)
            } else {
                format!("[{a:?}, {b:?}]")
            }
        })
        .collect();
    let scenario = format!(
        r#"{{"model": {{"type": "point_mass", "speed_range": 2.5, "accel_range": 1.5,
            "interval": 100, "delta_t": 3, "backend": "{name}"}},
            "initial_state": {{"frame": 10, "x": 0.1, "y": -0.2, "heading": 0.3, "speed": 1.1}},
            "actions": [{}]}}"#,
        actions.join(", ")
    );
    let out = common::simulate(&scenario);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert!(out.stderr.is_empty(), "{out:?}");
    let doc = common::json(&out.stdout);

    let model = PointMass::new(PointMassParams {
        speed_range: 2.5.into(),
        accel_range: 1.5.into(),
        interval: 100,
        delta_t: Some(3),
        backend,
    })
    .unwrap();
    let mut state = State::new(10, 0.1, -0.2, 0.3, 1.1);
    let states = doc["states"].as_array().unwrap();
    let applied = doc["applied_actions"].as_array().unwrap();
    assert_eq!(states.len(), PM_ACTIONS.len() + 1);
    assert_eq!(applied.len(), PM_ACTIONS.len());
    assert_same_bits(state_of(&states[0]), bits(&state));
    for (i, [a, b]) in PM_ACTIONS.iter().enumerate() {
        let interval = (i == 2).then_some(33);
        let step = model.step(&state, DVec2::new(*a, *b), interval).unwrap();
        state = step.state;
        assert_same_bits(state_of(&states[i + 1]), bits(&state));
        let pair = applied[i].as_array().unwrap();
        assert_eq!(pair[0].as_f64().unwrap().to_bits(), step.action.x.to_bits());
        assert_eq!(pair[1].as_f64().unwrap().to_bits(), step.action.y.to_bits());
    }
    // Per-step interval: 10 + 100 + 100 + 33 + 100 + 100.
    assert_eq!(states[5]["frame"], 443);
    // The point mass has no yaw rate, slip angle or wheel speeds.
    assert_eq!(states[1].as_object().unwrap().len(), 8);
}

#[test]
fn output_is_one_line_with_the_documented_keys() {
    let out = common::simulate(
        r#"{"model": {"type": "point_mass"},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 0},
            "actions": [[1, 0]]}"#,
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(out.stdout.lines().count(), 1);
    let doc = common::json(&out.stdout);
    // Key order as documented (serde_json's Value sorts keys, so read the text): the model
    // with every parameter the run used, then the states.
    assert!(out.stdout.starts_with(concat!(
        r#"{"model":{"type":"point_mass","speed_range":null,"accel_range":null,"interval":100,"delta_t":null,"backend":"newton"},"#,
        r#""states":[{"frame":0,"x":0.0,"y":0.0,"heading":0.0,"speed":0.0,"vx":0.0,"vy":0.0,"accel":0.0},"#
    )), "{}", out.stdout);
    assert!(
        out.stdout
            .trim_end()
            .ends_with(r#"],"applied_actions":[[1.0,0.0]]}"#),
        "{}",
        out.stdout
    );
    assert_eq!(doc.as_object().unwrap().len(), 3);
    assert_eq!(doc["states"][1].as_object().unwrap().len(), 8);
    // 1 m/s² for 0.1 s from rest: x = 0.005 m, printed in its shortest form.
    assert!(out.stdout.contains(r#""x":0.005"#), "{}", out.stdout);
}

#[test]
fn stdin_and_file_give_the_same_output() {
    let scenario = r#"{"model": {"type": "point_mass", "backend": "euler"},
        "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 1, "speed": 2},
        "actions": [[0.5, 0.5], [0, -1]]}"#;
    let path = common::temp_path("scenario.json");
    std::fs::write(&path, scenario).unwrap();
    let from_file = common::run(&["simulate", path.to_str().unwrap()], b"");
    std::fs::remove_file(&path).unwrap();
    let from_stdin = common::simulate(scenario);
    assert_eq!(from_file.code, Some(0), "{from_file:?}");
    assert_eq!(from_file.stdout, from_stdin.stdout);
}

#[test]
fn dropped_range_warns_on_stderr() {
    let out = common::simulate(
        r#"{"model": {"type": "point_mass", "speed_range": [3, 1], "accel_range": -1},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 5},
            "actions": [[1, 0]]}"#,
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    let lines: Vec<&str> = out.stderr.lines().collect();
    assert_eq!(
        lines,
        [
            "warning: speed_range [3, 1] means no constraint (min not below max)",
            "warning: accel_range -1 means no constraint (negative number)",
        ]
    );
    // No constraint: 5 m/s plus 0.1 m/s.
    let doc = common::json(&out.stdout);
    assert_eq!(doc["states"][1]["speed"], 5.1);
}

#[test]
fn timings_go_to_stderr() {
    let out = common::run(
        &["simulate", "--timings", "-"],
        br#"{"model": {"type": "point_mass"},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 0},
            "actions": [[1, 0], [1, 0]]}"#,
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    assert!(
        out.stderr.starts_with("timings: 2 steps, parse "),
        "{out:?}"
    );
    assert_eq!(common::json(&out.stdout)["states"][2]["frame"], 200);
}

/// The verify file of a simulate output: the model and the printed states.
fn verify_file(model: &str, states: &Value) -> String {
    format!(r#"{{"model": {model}, "states": {states}}}"#)
}

#[rstest]
#[case::newton(r#"{"type": "point_mass", "speed_range": 3, "accel_range": 2}"#)]
#[case::euler(
    r#"{"type": "point_mass", "speed_range": [0.5, 3], "accel_range": 2, "backend": "euler"}"#
)]
fn simulate_and_verify_agree(#[case] model: &str) {
    let actions: Vec<String> = (0..40)
        .map(|k| {
            let t = f64::from(k) * 0.3;
            format!("[{}, {}]", 3.0 * t.cos(), 2.0 * (0.7 * t).sin())
        })
        .collect();
    let scenario = format!(
        r#"{{"model": {model},
            "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}},
            "actions": [{}, {{"action": [1, 1], "interval": 250}}]}}"#,
        actions.join(", ")
    );
    let out = common::simulate(&scenario);
    assert_eq!(out.code, Some(0), "{out:?}");
    let doc = common::json(&out.stdout);

    let checked = common::verify(&verify_file(model, &doc["states"]));
    assert_eq!(checked.code, Some(0), "{checked:?}");
    let report = common::json(&checked.stdout);
    assert_eq!(report["valid"], true);
    let transitions = report["transitions"].as_array().unwrap();
    assert_eq!(transitions.len(), 41);
    assert_eq!(transitions[40]["frame"], 4250);
    assert!(
        transitions
            .iter()
            .all(|t| t["violations"] == Value::Array(vec![]))
    );

    // Move one state 5 m sideways: that transition is refused, and says why.
    let mut tampered = doc["states"].clone();
    let y = tampered[20]["y"].as_f64().unwrap();
    tampered[20]["y"] = Value::from(y + 5.0);
    let checked = common::verify(&verify_file(model, &tampered));
    assert_eq!(checked.code, Some(1), "{checked:?}");
    let report = common::json(&checked.stdout);
    assert_eq!(report["valid"], false);
    let bad = &report["transitions"][19];
    assert_eq!(bad["frame"], 2000);
    assert_eq!(bad["valid"], false);
    let violation = &bad["violations"][0];
    assert_eq!(violation["check"], "accel");
    assert!(violation["value"].as_f64().unwrap() > violation["limit"].as_f64().unwrap());
    assert_eq!(report["transitions"][18]["valid"], true);
}

#[test]
fn verify_takes_an_initial_state_first() {
    let out = common::verify(
        r#"{"model": {"type": "point_mass", "speed_range": 2},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
            "states": [{"frame": 100, "x": 0.1, "y": 0, "heading": 0, "speed": 1},
                       {"frame": 200, "x": 0.2, "y": 0, "heading": 0, "speed": 3}]}"#,
    );
    assert_eq!(out.code, Some(1), "{out:?}");
    let report = common::json(&out.stdout);
    assert_eq!(report["transitions"][0]["valid"], true);
    assert_eq!(report["transitions"][1]["frame"], 200);
    assert_eq!(report["transitions"][1]["violations"][0]["check"], "speed");
    assert_eq!(report["transitions"][1]["violations"][0]["value"], 3.0);
}

#[test]
fn a_single_state_is_valid() {
    let out = common::verify(
        r#"{"model": {"type": "point_mass"},
            "states": [{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#,
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(out.stdout.trim(), r#"{"valid":true,"transitions":[]}"#);
}
