//! The single-track models through the built binary: bit-exact round trips against the
//! library for every backend, the state shapes, simulate/verify agreement, the drift model's
//! wheel speeds and tire parameters, and their parameter errors.

mod common;

use kinetics2d::prelude::*;
use kinetics2d::single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d::tire::{MagicFormula, PacejkaParams};
use rstest::rstest;
use serde_json::Value;

const LF: f64 = 1.156;
const LR: f64 = 1.422;

/// The model object of `kind` with `backend`, the same car for every model.
fn model_json(kind: &str, backend: &str) -> String {
    let extra = match kind {
        "single_track_kinematics" => String::new(),
        "single_track_dynamics" => {
            r#", "mass": 1093.3, "mass_height": 0.614, "I_z": 1791.6"#.to_owned()
        }
        _ => r#", "mass": 1093.3, "mass_height": 0.614, "I_z": 1791.6, "T_se": 0"#.to_owned(),
    };
    format!(
        r#"{{"type": "{kind}", "lf": {LF}, "lr": {LR}{extra}, "steer_range": 0.5,
            "speed_range": [-5, 30], "accel_range": [-8, 4], "delta_t": 4,
            "backend": "{backend}"}}"#
    )
}

/// One library step: state, action, interval.
type Stepper = Box<dyn Fn(&State, VehicleAction, Option<u32>) -> Step<VehicleAction>>;

/// The library model `$model` of the car with the fields given, the ranges, interval and
/// sub-step of [`model_json`] and `backend`, as a [`Stepper`].
macro_rules! library_stepper {
    ($model:ident, $params:ident { $($field:ident: $value:expr),* $(,)? }, $backend:expr) => {{
        let m = $model::new($params {
            lf: LF,
            lr: LR,
            $($field: $value,)*
            steer_range: RangeSpec::Scalar(0.5),
            speed_range: RangeSpec::Pair(-5.0, 30.0),
            accel_range: RangeSpec::Pair(-8.0, 4.0),
            interval: 100,
            delta_t: Some(4),
            backend: $backend,
        })
        .unwrap();
        Box::new(move |s: &State, a, i| m.step(s, a, i).unwrap()) as Stepper
    }};
}

fn library_model(kind: &str, backend: SingleTrackBackend) -> Stepper {
    match kind {
        "single_track_kinematics" => library_stepper!(
            SingleTrackKinematics,
            SingleTrackKinematicsParams { mu: None },
            backend
        ),
        "single_track_dynamics" => library_stepper!(
            SingleTrackDynamics,
            SingleTrackDynamicsParams {
                mass: 1093.3,
                mass_height: 0.614,
                mu: 0.7,
                friction_ellipse: false,
                i_z: 1791.6,
                cf: 20.89,
                cr: 20.89,
            },
            backend
        ),
        _ => library_stepper!(
            SingleTrackDrift,
            SingleTrackDriftParams {
                mass: 1093.3,
                mass_height: 0.614,
                radius: 0.344,
                t_sb: 0.76,
                t_se: 0.0,
                tire: MagicFormula::default(),
                i_z: 1791.6,
                i_yw: 1.7,
            },
            backend
        ),
    }
}

fn actions() -> Vec<(f64, f64, Option<u32>)> {
    (0..30)
        .map(|k| {
            let t = f64::from(k) * 0.2;
            let interval = (k % 7 == 3).then_some(33);
            (3.0 * t.cos(), 0.3 * (0.8 * t).sin(), interval)
        })
        .collect()
}

fn actions_json() -> String {
    let list: Vec<String> = actions()
        .iter()
        .map(|(a, d, i)| match i {
            Some(i) => format!(r#"{{"action": [{a:?}, {d:?}], "interval": {i}}}"#),
            None => format!("[{a:?}, {d:?}]"),
        })
        .collect();
    format!("[{}]", list.join(", "))
}

fn number(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is a number in {v}"))
}

fn optional(v: &Value, key: &str) -> Option<f64> {
    assert!(v.get(key).is_some(), "{key} is printed in {v}");
    v[key].as_f64()
}

#[rstest]
fn round_trips_bit_for_bit(
    #[values(
        "single_track_kinematics",
        "single_track_dynamics",
        "single_track_drift"
    )]
    kind: &str,
    #[values("rk4", "euler")] backend: &str,
) {
    let scenario = format!(
        r#"{{"model": {}, "initial_state": {{"frame": 0, "x": 1, "y": 2, "heading": 0.5, "speed": 8}},
            "actions": {}}}"#,
        model_json(kind, backend),
        actions_json()
    );
    let out = common::simulate(&scenario);
    assert_eq!(out.code, Some(0), "{out:?}");
    let doc = common::json(&out.stdout);
    let states = doc["states"].as_array().unwrap();
    let applied = doc["applied_actions"].as_array().unwrap();
    let step = library_model(kind, backend.parse().unwrap());
    let mut state = State::new(0, 1.0, 2.0, 0.5, 8.0);
    let wheels = kind == "single_track_drift";
    let keys = 10 + 2 * usize::from(wheels);
    assert_eq!(states[0].as_object().unwrap().len(), keys);
    assert_eq!(optional(&states[0], "yaw_rate"), None);
    for (i, (a, d, interval)) in actions().into_iter().enumerate() {
        let next = step(&state, VehicleAction::new(a, d), interval);
        state = next.state;
        let printed = &states[i + 1];
        assert_eq!(printed["frame"].as_i64(), Some(state.frame));
        for (key, value) in [
            ("x", state.position.x),
            ("y", state.position.y),
            ("heading", state.heading),
            ("speed", state.speed),
            ("vx", state.velocity.x),
            ("vy", state.velocity.y),
            ("accel", state.accel),
        ] {
            assert_eq!(
                number(printed, key).to_bits(),
                value.to_bits(),
                "{key} at step {i}"
            );
        }
        let carried = [
            ("yaw_rate", state.yaw_rate, false),
            ("slip_angle", state.slip_angle, false),
            ("omega_front", state.omega_front, true),
            ("omega_rear", state.omega_rear, true),
        ];
        // The wheel speeds only for the drift model, which always carries them.
        for (key, value, wheel) in carried.into_iter().filter(|c| wheels || !c.2) {
            assert_eq!(
                optional(printed, key).map(f64::to_bits),
                value.map(f64::to_bits)
            );
            assert!(!wheel || value.is_some());
        }
        let pair = applied[i].as_array().unwrap();
        assert_eq!(
            pair[0].as_f64().unwrap().to_bits(),
            next.action.accel.to_bits()
        );
        assert_eq!(
            pair[1].as_f64().unwrap().to_bits(),
            next.action.steer.to_bits()
        );
    }
    // Actions 3, 10, 17 and 24 have their own 33 ms interval.
    assert_eq!(states[30]["frame"], 26 * 100 + 4 * 33);
}

#[rstest]
fn simulate_and_verify_agree(
    #[values(
        "single_track_kinematics",
        "single_track_dynamics",
        "single_track_drift"
    )]
    kind: &str,
) {
    let model = model_json(kind, "rk4");
    let scenario = format!(
        r#"{{"model": {model}, "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 5}},
            "actions": {}}}"#,
        actions_json()
    );
    let out = common::simulate(&scenario);
    assert_eq!(out.code, Some(0), "{out:?}");
    let doc = common::json(&out.stdout);
    let file = format!(r#"{{"model": {model}, "states": {}}}"#, doc["states"]);
    let checked = common::verify(&file);
    assert_eq!(checked.code, Some(0), "{checked:?}");
    let report = common::json(&checked.stdout);
    assert_eq!(report["valid"], true);
    assert_eq!(report["transitions"].as_array().unwrap().len(), 30);

    // Teleport one state 50 m: refused.
    let mut tampered = doc["states"].clone();
    let x = tampered[12]["x"].as_f64().unwrap();
    tampered[12]["x"] = Value::from(x + 50.0);
    let file = format!(r#"{{"model": {model}, "states": {tampered}}}"#);
    let checked = common::verify(&file);
    assert_eq!(checked.code, Some(1), "{checked:?}");
    let report = common::json(&checked.stdout);
    assert_eq!(report["valid"], false);
    assert_eq!(report["transitions"][11]["valid"], false);
    assert!(
        !report["transitions"][11]["violations"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    assert_eq!(report["transitions"][10]["valid"], true);
}

#[test]
fn drift_takes_wheel_speeds_and_tire_coefficients() {
    let scenario = |tire: &str, wheels: &str| {
        format!(
            r#"{{"model": {{"type": "single_track_drift", "lf": {LF}, "lr": {LR}, "mass": 1093.3,
                "mass_height": 0.614{tire}}},
                "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10{wheels}}},
                "actions": [[2, 0.1], [2, 0.1], [0, 0.2]]}}"#
        )
    };
    let plain = common::json(&common::simulate(&scenario("", "")).stdout);
    let low_grip = common::simulate(&scenario(r#", "tire": {"p_dy1": 0.5, "p_dx1": 0.6}"#, ""));
    assert_eq!(low_grip.code, Some(0), "{low_grip:?}");
    let low_grip = common::json(&low_grip.stdout);
    assert_ne!(plain["states"][3]["y"], low_grip["states"][3]["y"]);

    // The library with the same tire gives the same bits.
    let tire = MagicFormula::new(PacejkaParams {
        p_dy1: 0.5,
        p_dx1: 0.6,
        ..PacejkaParams::default()
    })
    .unwrap();
    let model = SingleTrackDrift::new(SingleTrackDriftParams {
        lf: LF,
        lr: LR,
        mass: 1093.3,
        mass_height: 0.614,
        ..SingleTrackDriftParams::with_tire(tire)
    })
    .unwrap();
    let first = model
        .step(
            &State::new(0, 0.0, 0.0, 0.0, 10.0),
            VehicleAction::new(2.0, 0.1),
            None,
        )
        .unwrap()
        .state;
    assert_eq!(
        low_grip["states"][1]["y"].as_f64().unwrap().to_bits(),
        first.position.y.to_bits()
    );

    // Wheel speeds given in the initial state are used (spinning wheels change the result).
    let spinning = common::json(
        &common::simulate(&scenario("", r#", "omega_front": 40, "omega_rear": 40"#)).stdout,
    );
    assert_eq!(spinning["states"][0]["omega_front"], 40.0);
    assert_ne!(plain["states"][1]["x"], spinning["states"][1]["x"]);
    assert_eq!(plain["states"][0]["omega_front"], Value::Null);
    assert!(plain["states"][1]["omega_front"].as_f64().unwrap() > 0.0);
}

#[rstest]
#[case::negative_mass(
    r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": -1000, "mass_height": 0.5"#,
    "model.mass"
)]
#[case::zero_mass(
    r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": 0, "mass_height": 0.5"#,
    "model.mass"
)]
#[case::zero_mass_drift(
    r#""type": "single_track_drift", "lf": 1, "lr": 1, "mass": 0, "mass_height": 0.5"#,
    "model.mass"
)]
#[case::negative_lf(
    r#""type": "single_track_kinematics", "lf": -1.4, "lr": 1.4"#,
    "model.lf"
)]
#[case::zero_lr(r#""type": "single_track_kinematics", "lf": 1.4, "lr": 0"#, "model.lr")]
#[case::negative_inertia(r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "I_z": -5"#, "model.I_z")]
#[case::missing_mass_height(
    r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": 1000"#,
    "model.mass_height"
)]
#[case::newton_for_a_vehicle(
    r#""type": "single_track_kinematics", "lf": 1.4, "lr": 1.4, "backend": "newton""#,
    "model.backend"
)]
#[case::point_mass_field(
    r#""type": "single_track_kinematics", "lf": 1.4, "lr": 1.4, "mass": 1000"#,
    "model.mass"
)]
#[case::drift_field_on_dynamics(r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "T_sb": 0.5"#, "model.T_sb")]
#[case::lowercase_i_z(r#""type": "single_track_dynamics", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "i_z": 1500"#, "model.i_z")]
#[case::unknown_tire_field(r#""type": "single_track_drift", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "tire": {"p_zz1": 1}"#, "model.tire.p_zz1")]
#[case::tire_not_an_object(r#""type": "single_track_drift", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "tire": 3"#, "model.tire")]
#[case::tire_nan_string(r#""type": "single_track_drift", "lf": 1, "lr": 1, "mass": 1000, "mass_height": 0.5, "tire": {"p_dx1": "NaN"}"#, "model.tire.p_dx1")]
fn vehicle_parameters_refused(#[case] fields: &str, #[case] field: &str) {
    let out = common::simulate(&format!(
        r#"{{"model": {{{fields}}}, "initial_state": {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1}}, "actions": [[1, 0]]}}"#
    ));
    assert_eq!(out.code, Some(2), "{out:?}");
    assert!(out.stdout.is_empty(), "{out:?}");
    assert!(!out.stderr.contains("panicked"), "{out:?}");
    assert_eq!(out.stderr.lines().count(), 1, "{out:?}");
    assert!(
        out.stderr.starts_with(&format!("error: {field}: ")),
        "expected the field {field}: {}",
        out.stderr
    );
}

#[test]
fn symmetric_ranges_warn() {
    let out = common::simulate(
        r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
            "steer_range": -1, "speed_range": [30, 0]},
            "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 1},
            "actions": [[1, 2]]}"#,
    );
    assert_eq!(out.code, Some(0), "{out:?}");
    assert_eq!(
        out.stderr.lines().collect::<Vec<_>>(),
        [
            "warning: steer_range -1 means no constraint (negative number)",
            "warning: speed_range [30, 0] means no constraint (min not below max)",
        ]
    );
    // The steering of 2 rad is not clipped.
    assert_eq!(common::json(&out.stdout)["applied_actions"][0][1], 2.0);
}

#[rstest]
fn a_speed_outside_the_range_is_named(
    #[values(
        "single_track_kinematics",
        "single_track_dynamics",
        "single_track_drift"
    )]
    kind: &str,
) {
    let file = format!(
        r#"{{"model": {}, "states": [
            {{"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 29}},
            {{"frame": 100, "x": 2.9, "y": 0, "heading": 0, "speed": 31}}]}}"#,
        model_json(kind, "rk4")
    );
    let out = common::verify(&file);
    assert_eq!(out.code, Some(1), "{out:?}");
    let report = common::json(&out.stdout);
    let violation = &report["transitions"][0]["violations"][0];
    assert_eq!(violation["check"], "speed");
    assert_eq!(violation["value"], 31.0);
    // The limit is the range's end widened by the verification tolerance (1e-6 m/s plus
    // rounding slack), as the verify crate reports it.
    let limit = violation["limit"].as_f64().unwrap();
    assert!((30.0..30.0 + 1e-5).contains(&limit), "limit {limit}");
}
