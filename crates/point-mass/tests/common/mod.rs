//! Loading the tactics2d 0.1.9 point-mass reference vectors copied into `tests/data`.

#![allow(
    dead_code,
    reason = "each test file uses a different part of this module"
)]

use std::path::PathBuf;

use kinetics2d_point_mass::PhysicsModel as _;
use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, RangeSpec, State};
use serde_json::Value;

/// The scenarios of one backend's folder, in file-name order.
pub fn scenario_files(backend: &str) -> Vec<PathBuf> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(format!("PointMass_{backend}"));
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
}

pub fn load(path: &PathBuf) -> Value {
    let text = std::fs::read_to_string(path).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

pub fn range(v: &Value) -> RangeSpec {
    match v {
        Value::Null => RangeSpec::Unbounded,
        Value::Array(a) => RangeSpec::Pair(num(&a[0]), num(&a[1])),
        other => RangeSpec::Scalar(num(other)),
    }
}

/// The model of a scenario's `constructor_kwargs`.
pub fn model(kwargs: &Value) -> PointMass {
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
pub fn state(v: &Value) -> State {
    let frame = v["frame"].as_i64().unwrap();
    let heading = num(&v["heading"]);
    let s = State::new(frame, num(&v["x"]), num(&v["y"]), heading, 0.0);
    if let (Some(vx), Some(vy)) = (v["vx"].as_f64(), v["vy"].as_f64()) {
        s.with_velocity(DVec2::new(vx, vy))
    } else {
        State::new(frame, s.x(), s.y(), heading, num(&v["speed"]))
    }
}

pub fn action(v: &Value) -> DVec2 {
    DVec2::new(num(&v[0]), num(&v[1]))
}

/// The velocity a reference state reports (`velocity` property).
pub fn velocity(v: &Value) -> DVec2 {
    DVec2::new(num(&v["velocity"][0]), num(&v["velocity"][1]))
}

/// Relative difference with an absolute floor of 1: `|a − b| / max(1, |b|)`.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// Smallest difference between two angles, rad.
pub fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}
