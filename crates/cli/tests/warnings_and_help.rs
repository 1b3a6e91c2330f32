//! Warnings that tell the truth and help generated from the params structs (issue 17 item 5):
//! `verify` names each check a missing range disables, in the verify crate's words; `simulate
//! --help` and `verify --help` list every parameter of every model with its kind and default.

mod common;

use kinetics2d::prelude::*;
use kinetics2d_verify::Verifier;
use rstest::rstest;

const STATE0: &str = r#"{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10}"#;

#[test]
fn a_jump_without_accel_range_is_valid_and_says_nothing_was_checked() {
    // The issue's case: +3 m/s in 100 ms, no accel_range.
    let file = format!(
        r#"{{"model": {{"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
            "steer_range": 0.5, "speed_range": [0, 30]}},
            "states": [{STATE0}, {{"frame": 100, "x": 1.15, "y": 0, "heading": 0, "speed": 13}}]}}"#
    );
    let out = common::verify(&file);
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(common::json(&out.stdout)["valid"], true);
    assert_eq!(
        out.stderr,
        "warning: no accel_range: accelerations are not checked\n"
    );
    // With the range, the same jump is refused and nothing is left unchecked.
    let file = file.replace(
        r#""speed_range": [0, 30]"#,
        r#""speed_range": [0, 30], "accel_range": [-8, 3]"#,
    );
    let out = common::verify(&file);
    assert_eq!(out.code, Some(1), "{out:?}");
    assert!(out.stderr.is_empty(), "{out:?}");
}

/// The stderr lines verify prints for `model` are the verify crate's notes for the same
/// model, prefixed `warning: `: the words live in one place.
#[rstest]
#[case::point_mass_bare(r#"{"type": "point_mass"}"#)]
#[case::point_mass_full(r#"{"type": "point_mass", "speed_range": 3, "accel_range": 2}"#)]
#[case::kinematics_bare(r#"{"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4}"#)]
#[case::kinematics_wide_steer(r#"{"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4, "steer_range": 2, "speed_range": 30, "accel_range": 8}"#)]
#[case::dynamics(r#"{"type": "single_track_dynamics", "lf": 1.2, "lr": 1.4, "mass": 1200, "mass_height": 0.5, "steer_range": 0.5, "speed_range": [0, 30]}"#)]
#[case::drift_bare(
    r#"{"type": "single_track_drift", "lf": 1.2, "lr": 1.4, "mass": 1200, "mass_height": 0.5}"#
)]
#[case::drift_full(r#"{"type": "single_track_drift", "lf": 1.2, "lr": 1.4, "mass": 1200, "mass_height": 0.5, "steer_range": 0.5, "speed_range": [0, 30], "accel_range": [-8, 3]}"#)]
fn verify_warns_the_verify_crates_words(#[case] model: &str) {
    let out = common::verify(&format!(r#"{{"model": {model}, "states": [{STATE0}]}}"#));
    assert_eq!(out.code, Some(0), "{out:?}");
    let spec = kinetics2d_cli::scenario::parse_model(serde_json::from_str(model).unwrap()).unwrap();
    let notes = match spec {
        kinetics2d_cli::scenario::ModelSpec::PointMass(p) => {
            PointMass::new(p).unwrap().unchecked_notes()
        }
        kinetics2d_cli::scenario::ModelSpec::Kinematics(p) => {
            SingleTrackKinematics::new(p).unwrap().unchecked_notes()
        }
        kinetics2d_cli::scenario::ModelSpec::Dynamics(p) => {
            SingleTrackDynamics::new(p).unwrap().unchecked_notes()
        }
        kinetics2d_cli::scenario::ModelSpec::Drift(p) => {
            SingleTrackDrift::new(*p).unwrap().unchecked_notes()
        }
    };
    let expected: Vec<String> = notes.iter().map(|n| format!("warning: {n}")).collect();
    let printed: Vec<&str> = out.stderr.lines().collect();
    assert_eq!(printed, expected);
    // Each missing range is named.
    let value: serde_json::Value = serde_json::from_str(model).unwrap();
    for range in ["speed_range", "accel_range"] {
        let named = out.stderr.contains(&format!("no {range}: "));
        assert_eq!(named, value.get(range).is_none(), "{range}: {}", out.stderr);
    }
}

#[test]
fn a_dropped_range_warns_twice_over() {
    // The lenient rule drops [30, 0]; verify says so and says what that leaves unchecked.
    let out = common::verify(&format!(
        r#"{{"model": {{"type": "point_mass", "speed_range": [30, 0], "accel_range": 2}},
            "states": [{STATE0}]}}"#
    ));
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(
        out.stderr.lines().collect::<Vec<_>>(),
        [
            "warning: speed_range [30, 0] means no constraint (min not below max)",
            "warning: no speed_range: speeds are not checked",
        ]
    );
}

#[test]
fn help_lists_every_parameter_from_the_params_structs() {
    for sub in ["simulate", "verify"] {
        let out = common::run(&[sub, "--help"], b"");
        assert_eq!(out.code, Some(0), "{out:?}");
        let help = &out.stdout;
        assert!(help.contains("Model parameters"), "{sub}: {help}");
        for (model, parameters) in kinetics2d_cli::params_help::models() {
            let section = help
                .split(&format!("\n  {model}\n"))
                .nth(1)
                .unwrap_or_else(|| panic!("{sub}: no section {model}"));
            for p in &parameters {
                let status = if p.required {
                    "required".to_owned()
                } else {
                    p.default
                        .as_ref()
                        .map_or("optional".to_owned(), |d| format!("default {d}"))
                };
                let line = format!("    {}  ({}, {status})", p.name, p.kind);
                assert!(section.contains(&line), "{sub} {model}: no `{line}`");
            }
        }
        // Units and defaults come with the parameters.
        for words in [
            "m/s²",
            "kg·m²",
            "1/rad",
            "(number, required)",
            "default 100)",
            r#"default "rk4""#,
        ] {
            assert!(help.contains(words), "{sub}: no `{words}`");
        }
    }
    // The short help stays short.
    let out = common::run(&["simulate", "-h"], b"");
    assert!(!out.stdout.contains("Model parameters"), "{}", out.stdout);
}

#[test]
fn the_listed_defaults_are_what_the_parser_uses() {
    // Every model built from its required fields alone equals one built with every listed
    // default written out: the help's defaults are the parser's.
    for (model, parameters) in kinetics2d_cli::params_help::models() {
        let mut minimal = serde_json::Map::new();
        minimal.insert("type".into(), model.into());
        let mut full = minimal.clone();
        for p in &parameters {
            if p.required {
                minimal.insert(p.name.clone(), 1.5.into());
                full.insert(p.name.clone(), 1.5.into());
            } else if let Some(d) = &p.default {
                full.insert(p.name.clone(), d.clone());
            }
        }
        let a = kinetics2d_cli::scenario::parse_model(minimal.into()).unwrap();
        let b = kinetics2d_cli::scenario::parse_model(full.into()).unwrap();
        assert_eq!(a, b, "{model}");
    }
}
