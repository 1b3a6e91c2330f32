//! Malformed inputs: each exits 2 with exactly one stderr line naming the field, nothing on
//! stdout, and never a panic.

mod common;

use rstest::rstest;

const STATE: &str = r#"{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}"#;

/// A point-mass scenario with `model` extra fields, and `actions`.
fn pm(model_extra: &str, actions: &str) -> String {
    format!(
        r#"{{"model": {{"type": "point_mass"{model_extra}}}, "initial_state": {STATE}, "actions": {actions}}}"#
    )
}

/// A scenario of another model type with the given model fields.
fn model(fields: &str) -> String {
    format!(r#"{{"model": {{{fields}}}, "initial_state": {STATE}, "actions": [[1, 0]]}}"#)
}

const DYN: &str = r#""type": "single_track_dynamics", "lf": 1.2, "lr": 1.4, "mass_height": 0.5"#;

#[rstest]
#[case::not_json("hello", "input")]
#[case::empty_input("", "input")]
#[case::truncated_json(pm("", "[[1, 0], [2"), "actions[1]")]
#[case::trailing_garbage(format!("{} x", pm("", "[[1, 0]]")), "input")]
#[case::top_level_array("[1, 2]", "input")]
#[case::model_not_an_object(format!(r#"{{"model": 3, "initial_state": {STATE}, "actions": [[1, 0]]}}"#), "model")]
#[case::wrong_type_range(pm(r#", "speed_range": "wide""#, "[[1, 0]]"), "model.speed_range")]
#[case::wrong_type_lf(
    model(r#""type": "single_track_kinematics", "lf": "long", "lr": 1"#),
    "model.lf"
)]
#[case::unknown_model_type(model(r#""type": "car""#), "model.type")]
#[case::missing_model_type(model(r#""lf": 1"#), "model.type")]
#[case::unknown_backend(pm(r#", "backend": "rk5""#, "[[1, 0]]"), "model.backend")]
#[case::backend_not_offered(pm(r#", "backend": "rk4""#, "[[1, 0]]"), "model.backend")]
#[case::unknown_model_field(pm(r#", "lf": 1.4"#, "[[1, 0]]"), "model.lf")]
#[case::unknown_top_field(format!(r#"{{"model": {{"type": "point_mass"}}, "initial_state": {STATE}, "actions": [[1, 0]], "fps": 10}}"#), "fps")]
#[case::unknown_state_field(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1, "z": 0}, "actions": [[1, 0]]}"#, "initial_state.z")]
#[case::missing_lf(model(r#""type": "single_track_kinematics", "lr": 1.4"#), "model.lf")]
#[case::missing_lr(model(r#""type": "single_track_kinematics", "lf": 1.4"#), "model.lr")]
#[case::missing_mass(model(DYN), "model.mass")]
#[case::missing_mass_drift(
    model(r#""type": "single_track_drift", "lf": 1.2, "lr": 1.4, "mass_height": 0.5"#),
    "model.mass"
)]
#[case::missing_initial_state(
    r#"{"model": {"type": "point_mass"}, "actions": [[1, 0]]}"#,
    "initial_state"
)]
#[case::missing_speed(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0}, "actions": [[1, 0]]}"#, "initial_state.speed")]
#[case::nan_as_string(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": "NaN", "speed": 1}, "actions": [[1, 0]]}"#, "initial_state.heading")]
#[case::infinity_as_string(pm("", r#"[[1, "Infinity"]]"#), "actions[0][1]")]
#[case::nan_literal(pm("", "[[NaN, 0]]"), "actions[0][0]")]
#[case::infinity_literal(pm(r#", "accel_range": Infinity"#, "[[1, 0]]"), "model.accel_range")]
#[case::huge_literal(pm("", "[[1e999, 0]]"), "actions[0][0]")]
#[case::huge_literal_in_state(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": -1e400, "y": 0, "heading": 0, "speed": 1}, "actions": [[1, 0]]}"#, "initial_state.x")]
#[case::interval_zero(pm(r#", "interval": 0"#, "[[1, 0]]"), "model.interval")]
#[case::interval_negative(pm(r#", "interval": -100"#, "[[1, 0]]"), "model.interval")]
#[case::interval_fractional(pm(r#", "interval": 33.5"#, "[[1, 0]]"), "model.interval")]
#[case::step_interval_zero(
    pm("", r#"[[1, 0], {"action": [1, 0], "interval": 0}]"#),
    "actions[1].interval"
)]
#[case::step_interval_string(
    pm("", r#"[{"action": [1, 0], "interval": "33"}]"#),
    "actions[0].interval"
)]
#[case::step_unknown_field(pm("", r#"[{"action": [1, 0], "dt": 33}]"#), "actions[0].dt")]
#[case::frame_fractional(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0.5, "x": 0, "y": 0, "heading": 0, "speed": 1}, "actions": [[1, 0]]}"#, "initial_state.frame")]
#[case::delta_t_fractional(pm(r#", "delta_t": 2.5"#, "[[1, 0]]"), "model.delta_t")]
#[case::empty_actions(pm("", "[]"), "actions")]
#[case::actions_not_a_list(pm("", "{}"), "actions")]
#[case::action_arity_three(pm("", "[[1, 0], [1, 2, 3]]"), "actions[1]")]
#[case::action_arity_one(pm("", "[[1]]"), "actions[0]")]
#[case::action_a_number(pm("", "[5]"), "actions[0]")]
#[case::range_of_three(pm(r#", "accel_range": [0, 1, 2]"#, "[[1, 0]]"), "model.accel_range")]
#[case::vx_without_vy(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1, "vx": 1}, "actions": [[1, 0]]}"#, "initial_state.vy")]
#[case::overflow_mid_run(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 0, "x": 1.7e308, "y": 0, "heading": 0, "speed": 1e308}, "actions": [[0, 0], [0, 0]]}"#, "actions[0]")]
#[case::frame_overflow(r#"{"model": {"type": "point_mass"}, "initial_state": {"frame": 9223372036854775800, "x": 0, "y": 0, "heading": 0, "speed": 1}, "actions": [[0, 0]]}"#, "actions[0]")]
fn simulate_refuses(#[case] input: String, #[case] field: &str) {
    let out = common::simulate(&input);
    assert_bad_input(&out, field);
}

#[rstest]
#[case::states_out_of_order(
    r#"{"model": {"type": "point_mass"}, "states": [
    {"frame": 100, "x": 0, "y": 0, "heading": 0, "speed": 1},
    {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#,
    "states[1].frame"
)]
#[case::states_same_frame(
    r#"{"model": {"type": "point_mass"}, "states": [
    {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
    {"frame": 100, "x": 0, "y": 0, "heading": 0, "speed": 1},
    {"frame": 100, "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#,
    "states[2].frame"
)]
#[case::initial_state_after_states(
    r#"{"model": {"type": "point_mass"},
    "initial_state": {"frame": 100, "x": 0, "y": 0, "heading": 0, "speed": 1},
    "states": [{"frame": 100, "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#,
    "states[0].frame"
)]
#[case::frame_gap_too_long(
    r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4}, "states": [
    {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
    {"frame": 5000000000, "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#,
    "states[1].frame"
)]
#[case::empty_states(r#"{"model": {"type": "point_mass"}, "states": []}"#, "states")]
#[case::actions_in_verify(
    r#"{"model": {"type": "point_mass"}, "actions": [[1, 0]], "states": []}"#,
    "actions"
)]
#[case::state_wrong_type(r#"{"model": {"type": "point_mass"}, "states": [{"frame": "0", "x": 0, "y": 0, "heading": 0, "speed": 1}]}"#, "states[0].frame")]
fn verify_refuses(#[case] input: String, #[case] field: &str) {
    let out = common::verify(&input);
    assert_bad_input(&out, field);
}

#[rstest]
#[case::missing_file(&["simulate", "/nonexistent/kinetics2d/scenario.json"], "FILE /nonexistent/kinetics2d/scenario.json")]
#[case::directory_simulate(&["simulate", "/"], "FILE /")]
#[case::directory_verify(&["verify", "/tmp"], "FILE /tmp")]
fn unreadable_files(#[case] args: &[&str], #[case] field: &str) {
    let out = common::run(args, b"");
    assert_bad_input(&out, field);
}

#[test]
fn unreadable_path_through_a_file() {
    // As root every file is readable, so make one that cannot be: a path through a file.
    let path = common::temp_path("not-a-dir");
    std::fs::write(&path, "{}").unwrap();
    let inner = path.join("scenario.json");
    let inner = inner.to_str().unwrap();
    let out = common::run(&["simulate", inner], b"");
    std::fs::remove_file(&path).unwrap();
    assert_bad_input(&out, &format!("FILE {inner}"));
}

#[rstest]
#[case::no_subcommand(&[])]
#[case::unknown_subcommand(&["run", "x.json"])]
#[case::missing_file_argument(&["simulate"])]
#[case::unknown_flag(&["simulate", "--fast", "x.json"])]
fn usage_errors_exit_2(#[case] args: &[&str]) {
    let out = common::run(args, b"");
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty(), "{out:?}");
    assert!(!out.stderr.contains("panicked"), "{out:?}");
    assert!(!out.stderr.is_empty());
}

fn assert_bad_input(out: &common::Output, field: &str) {
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty(), "stdout not empty: {out:?}");
    assert!(!out.stderr.contains("panicked"), "{out:?}");
    let lines: Vec<&str> = out.stderr.lines().collect();
    assert_eq!(lines.len(), 1, "not one stderr line: {out:?}");
    let expected = format!("error: {field}: ");
    assert!(
        lines[0].starts_with(&expected),
        "stderr does not start with `{expected}`: {}",
        lines[0]
    );
}
