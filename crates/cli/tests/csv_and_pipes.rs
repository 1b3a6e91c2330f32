//! CSV both ways (`simulate --format csv`, `--actions FILE.csv`) and pipes
//! (`simulate | verify -`, `verify --model FILE`) through the built binary, as a user types
//! them.

mod common;

use rstest::rstest;
use serde_json::Value;

const KINEMATIC: &str = r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
    "steer_range": [-0.5, 0.5], "speed_range": [0, 30], "accel_range": [-8, 3]},
    "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10},
    "actions": [[1.0, 0.1], {"action": [0.5, 0.05], "interval": 50}, [-9, 0.7]]}"#;

/// The same scenario without actions, and its actions as CSV.
const KINEMATIC_NO_ACTIONS: &str = r#"{"model": {"type": "single_track_kinematics",
    "lf": 1.4, "lr": 1.4, "steer_range": [-0.5, 0.5], "speed_range": [0, 30],
    "accel_range": [-8, 3]},
    "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10}}"#;
const KINEMATIC_CSV: &str = "accel,steer,interval\n1.0,0.1,\n0.5,0.05,50\n-9,0.7,\n";

fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

#[test]
fn csv_output_has_units_and_the_json_numbers_bit_for_bit() {
    let json = common::simulate(KINEMATIC);
    let csv = common::run(&["simulate", "-", "--format", "csv"], KINEMATIC.as_bytes());
    assert_eq!(
        (json.code, csv.code),
        (Some(0), Some(0)),
        "{json:?} {csv:?}"
    );
    let mut lines = csv.stdout.lines();
    assert_eq!(
        lines.next(),
        Some(
            "frame_ms,x_m,y_m,heading_rad,speed_m_s,vx_m_s,vy_m_s,accel_m_s2,yaw_rate_rad_s,\
             slip_angle_rad,applied_accel_m_s2,applied_steer_rad"
        )
    );
    let doc = common::json(&json.stdout);
    let states = doc["states"].as_array().unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), states.len());
    let keys = [
        "frame",
        "x",
        "y",
        "heading",
        "speed",
        "vx",
        "vy",
        "accel",
        "yaw_rate",
        "slip_angle",
    ];
    for (i, (row, state)) in rows.iter().zip(states).enumerate() {
        assert_eq!(row.len(), 12);
        for (cell, key) in row.iter().zip(keys) {
            match state[key].as_f64() {
                Some(v) => assert_eq!(cell.parse::<f64>().unwrap().to_bits(), v.to_bits()),
                None => assert!(cell.is_empty(), "row {i} {key}: {cell}"),
            }
        }
        // The applied action of the step into the state (none for the first).
        if i == 0 {
            assert_eq!((row[10], row[11]), ("", ""));
        } else {
            let applied = &doc["applied_actions"][i - 1];
            assert_eq!(
                row[10].parse::<f64>().unwrap(),
                applied[0].as_f64().unwrap()
            );
            assert_eq!(
                row[11].parse::<f64>().unwrap(),
                applied[1].as_f64().unwrap()
            );
        }
    }
    // The last action was clipped to the ranges: -9 → -8, 0.7 → 0.5.
    assert_eq!((rows[3][10], rows[3][11]), ("-8.0", "0.5"));
    // The point mass's columns.
    let pm = common::run(
        &["simulate", "-", "--format", "csv"],
        br#"{"model": {"type": "point_mass"},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 0},
            "actions": [[1, 0]]}"#,
    );
    assert_eq!(
        pm.stdout,
        "frame_ms,x_m,y_m,heading_rad,speed_m_s,vx_m_s,vy_m_s,accel_m_s2,applied_ax_m_s2,applied_ay_m_s2\n\
         0,0.0,0.0,0.0,0.0,0.0,0.0,0.0,,\n\
         100,0.005000000000000001,0.0,0.0,0.1,0.1,0.0,1.0,1.0,0.0\n"
    );
}

#[test]
fn csv_actions_give_the_same_run_as_json_actions() {
    let dir = common::temp_dir("csv-actions");
    let scenario = write(&dir, "s.json", KINEMATIC_NO_ACTIONS);
    let actions = write(&dir, "a.csv", KINEMATIC_CSV);
    let from_csv = common::run(&["simulate", &scenario, "--actions", &actions], b"");
    let from_json = common::simulate(KINEMATIC);
    assert_eq!(from_csv.code, Some(0), "{from_csv:?}");
    assert_eq!(from_csv.stdout, from_json.stdout);
    // Columns in any order, spaces around cells, CRLF line ends, and the CSV replacing the
    // scenario's own actions.
    let shuffled = write(
        &dir,
        "b.csv",
        "interval , steer,accel\r\n,0.1,1.0\r\n 50 ,0.05,0.5\r\n,0.7,-9\r\n",
    );
    let replaced = common::run(
        &["simulate", "-", "--actions", &shuffled],
        KINEMATIC.as_bytes(),
    );
    assert_eq!(replaced.stdout, from_json.stdout, "{replaced:?}");
    // Actions from standard input, the scenario from a file.
    let piped = common::run(
        &["simulate", &scenario, "--actions", "-"],
        KINEMATIC_CSV.as_bytes(),
    );
    assert_eq!(piped.stdout, from_json.stdout, "{piped:?}");
    // The point mass reads ax, ay.
    let pm = write(
        &dir,
        "pm.json",
        r#"{"model": {"type": "point_mass", "speed_range": 2},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 0}}"#,
    );
    let out = common::run(&["simulate", &pm, "--actions", "-"], b"ax,ay\n1,0\n0,1\n");
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(
        common::json(&out.stdout)["applied_actions"],
        serde_json::json!([[1.0, 0.0], [0.0, 1.0]])
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[rstest]
#[case::not_a_number(
    "accel,steer\n1,0\n1,fast\n",
    "a.csv row 3, column steer",
    "\"fast\" is not a number"
)]
#[case::empty_cell("accel,steer\n1,\n", "a.csv row 2, column steer", "empty")]
#[case::nan(
    "accel,steer\nNaN,0\n",
    "a.csv row 2, column accel",
    "not a finite number"
)]
#[case::infinite(
    "accel,steer\n1,inf\n",
    "a.csv row 2, column steer",
    "not a finite number"
)]
#[case::interval_zero(
    "accel,steer,interval\n1,0,0\n",
    "a.csv row 2, column interval",
    ">= 1"
)]
#[case::interval_fraction(
    "accel,steer,interval\n1,0,33.5\n",
    "a.csv row 2, column interval",
    "whole number"
)]
#[case::too_many_fields(
    "accel,steer\n1,0\n1,0,3\n",
    "a.csv row 3",
    "3 fields, but the header has 2"
)]
#[case::unknown_column("accel,stear\n1,0\n", "a.csv row 1", "unknown column `stear`")]
#[case::point_mass_columns_for_a_car("ax,ay\n1,0\n", "a.csv row 1", "unknown column `ax`")]
#[case::missing_column("accel\n1\n", "a.csv row 1", "no column `steer`")]
#[case::duplicate_column("accel,steer,steer\n1,0,0\n", "a.csv row 1", "appears twice")]
#[case::header_only("accel,steer\n", "a.csv", "no actions")]
#[case::empty_file("", "a.csv row 1", "empty")]
fn csv_action_errors_name_the_row_and_column(
    #[case] csv: &str,
    #[case] field: &str,
    #[case] words: &str,
) {
    static CASE: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let case = CASE.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = common::temp_dir(&format!("csv-bad-{case}"));
    write(&dir, "s.json", KINEMATIC_NO_ACTIONS);
    write(&dir, "a.csv", csv);
    let out = common::shell("kinetics2d simulate s.json --actions a.csv", &dir);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty(), "{out:?}");
    let lines: Vec<&str> = out.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{out:?}");
    assert!(
        lines[0].starts_with(&format!("error: {field}: ")),
        "{}",
        lines[0]
    );
    assert!(lines[0].contains(words), "{}", lines[0]);
}

#[test]
fn a_scenario_without_actions_needs_the_csv() {
    let out = common::simulate(KINEMATIC_NO_ACTIONS);
    out.assert_usage_error("error: actions: missing");
    assert!(out.stderr.contains("--actions FILE.csv"), "{out:?}");
    let out = common::run(&["simulate", "-", "--actions", "-"], b"");
    out.assert_usage_error("error: --actions -: standard input is already read for FILE");
    let out = common::run(
        &["simulate", "-", "--actions", "/nonexistent/a.csv"],
        KINEMATIC.as_bytes(),
    );
    out.assert_usage_error("error: --actions /nonexistent/a.csv: cannot read");
}

#[test]
fn simulate_pipes_into_verify_with_its_own_model_and_ranges() {
    let dir = common::temp_dir("pipe");
    // A pedestrian limited to 2 m/s and 1.5 m/s².
    write(
        &dir,
        "walk.json",
        r#"{"model": {"type": "point_mass", "speed_range": 2, "accel_range": 1.5},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
            "actions": [[1, 0], [1, 0.5], [0.5, 1], [3, 0], [0, 0]]}"#,
    );
    let out = common::shell("kinetics2d simulate walk.json | kinetics2d verify -", &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    let report = common::json(&out.stdout);
    assert_eq!(report["valid"], true);
    assert_eq!(report["transitions"].as_array().unwrap().len(), 5);
    // Every range is set: no word of unchecked checks.
    assert!(out.stderr.is_empty(), "{out:?}");

    // The output carries the model: a state pushed to 2.5 m/s breaks the scenario's speed
    // range (which verify knows only from the piped document).
    let run = common::shell("kinetics2d simulate walk.json > walk.out.json", &dir);
    assert_eq!(run.code, Some(0), "{run:?}");
    let mut doc = common::json(&std::fs::read_to_string(dir.join("walk.out.json")).unwrap());
    assert_eq!(doc["model"]["speed_range"], 2.0);
    let last = doc["states"].as_array_mut().unwrap().last_mut().unwrap();
    let (vx, vy) = (last["vx"].as_f64().unwrap(), last["vy"].as_f64().unwrap());
    let k = 2.5 / vx.hypot(vy);
    last["vx"] = Value::from(vx * k);
    last["vy"] = Value::from(vy * k);
    let tampered = doc.to_string();
    let out = common::verify(&tampered);
    assert_eq!(out.code, Some(1), "{out:?}");
    let report = common::json(&out.stdout);
    let bad = &report["transitions"][4];
    assert_eq!(bad["valid"], false);
    assert!(
        bad["violations"]
            .as_array()
            .unwrap()
            .iter()
            .any(|v| v["check"] == "speed"),
        "{bad}"
    );

    // --model: a recording without a model, checked under the scenario's.
    let states = serde_json::json!({"states": doc["states"]});
    write(&dir, "recorded.json", &states.to_string());
    let out = common::shell("kinetics2d verify --model walk.json recorded.json", &dir);
    assert_eq!(out.code, Some(1), "{out:?}");
    assert_eq!(common::json(&out.stdout)["transitions"][4]["valid"], false);
    // A bare model object works as --model too, and --model replaces the file's own.
    write(&dir, "loose.json", r#"{"type": "point_mass"}"#);
    let out = common::shell("kinetics2d verify --model loose.json walk.out.json", &dir);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert!(out.stderr.contains("no speed_range"), "{out:?}");
    let out = common::shell("kinetics2d verify recorded.json", &dir);
    out.assert_usage_error("error: model: missing");
    assert!(out.stderr.contains("--model FILE"), "{out:?}");
    write(&dir, "nothing.json", r#"{"states": []}"#);
    let out = common::shell("kinetics2d verify --model nothing.json recorded.json", &dir);
    out.assert_usage_error("error: --model nothing.json: neither");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[rstest]
#[case::point_mass(r#"{"type": "point_mass", "speed_range": [0.5, 6], "accel_range": 2, "backend": "euler", "delta_t": 7}"#)]
#[case::kinematics(r#"{"type": "single_track_kinematics", "lf": 1.2, "lr": 1.6, "steer_range": 0.4, "interval": 50, "backend": "euler"}"#)]
#[case::dynamics(r#"{"type": "single_track_dynamics", "lf": 1.2, "lr": 1.6, "mass": 1200, "mass_height": 0.5, "I_z": 1700, "speed_range": [0, 25], "accel_range": [-6, 2]}"#)]
#[case::drift(r#"{"type": "single_track_drift", "lf": 1.2, "lr": 1.6, "mass": 1200, "mass_height": 0.5, "steer_range": 0.5, "speed_range": [0, 25], "accel_range": [-6, 2], "tire": {"p_cx1": 1.7}}"#)]
fn every_model_round_trips_through_the_pipe(#[case] model: &str) {
    let scenario = format!(
        r#"{{"model": {model}, "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 5}},
            "actions": [[1, 0.1], [0.5, 0.2], [-1, -0.1], [0, 0]]}}"#
    );
    let first = common::simulate(&scenario);
    assert_eq!(first.code, Some(0), "{first:?}");
    let doc = common::json(&first.stdout);
    // The printed model reads back as the same model: simulating with it gives the same run.
    let again = format!(
        r#"{{"model": {}, "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 5}},
            "actions": [[1, 0.1], [0.5, 0.2], [-1, -0.1], [0, 0]]}}"#,
        doc["model"]
    );
    let second = common::simulate(&again);
    assert_eq!(first.stdout, second.stdout);
    // And verify takes the output as it is.
    let checked = common::verify(&first.stdout);
    assert_eq!(checked.code, Some(0), "{checked:?}");
    assert_eq!(common::json(&checked.stdout)["valid"], true);
}

#[test]
fn verify_checks_the_applied_actions_shape() {
    let out = common::verify(
        r#"{"model": {"type": "point_mass"},
            "states": [{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}],
            "applied_actions": [[1, 2, 3]]}"#,
    );
    out.assert_usage_error("error: applied_actions[0]: ");
}

#[test]
fn verify_help_shows_the_pipe() {
    let out = common::run(&["verify", "--help"], b"");
    assert_eq!(out.code, Some(0), "{out:?}");
    assert!(
        out.stdout
            .contains("kinetics2d simulate s.json | kinetics2d verify -"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("--model <FILE>"), "{}", out.stdout);
}
