//! Loading of the tactics2d reference vectors copied into `tests/data` (trimmed to the fields the
//! tests use; the numbers are the reference files' own, written with Python's round-trip repr).

#![allow(dead_code, unreachable_pub)]

use std::path::PathBuf;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::PhysicsModel as _;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::{RangeSpec, State};
use serde::Deserialize;

/// The constructor arguments of a reference scenario.
#[derive(Debug, Deserialize)]
pub struct Kwargs {
    pub lf: f64,
    pub lr: f64,
    pub steer_range: Option<[f64; 2]>,
    pub speed_range: Option<[f64; 2]>,
    pub accel_range: Option<[f64; 2]>,
    pub interval: u32,
    pub delta_t: Option<i64>,
}

/// A reference state (only the fields the tests use).
#[derive(Debug, Clone, Deserialize)]
pub struct RefState {
    pub frame: i64,
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub speed: f64,
}

impl RefState {
    pub fn to_state(&self) -> State {
        State::new(self.frame, self.x, self.y, self.heading, self.speed)
    }
}

/// One reference step.
#[derive(Debug, Deserialize)]
pub struct RefStep {
    pub action: [f64; 2],
    pub interval: u32,
    pub applied_accel: f64,
    pub applied_delta: f64,
    pub state: RefState,
}

/// A reference scenario file.
#[derive(Debug, Deserialize)]
pub struct Scenario {
    pub constructor_kwargs: Kwargs,
    pub initial_state: RefState,
    pub steps: Vec<RefStep>,
}

/// The manifest's stability flags of one file.
#[derive(Debug, Deserialize)]
pub struct Flags {
    pub numerically_unstable: bool,
}

pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

pub fn load_scenario(implementation: &str, name: &str) -> Scenario {
    let path = data_dir().join(implementation).join(format!("{name}.json"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

pub fn is_flagged_unstable(implementation: &str, name: &str) -> bool {
    let path = data_dir().join(implementation).join("manifest.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let flags: std::collections::HashMap<String, Flags> = serde_json::from_str(&text).unwrap();
    flags[&format!("{name}.json")].numerically_unstable
}

fn range(r: Option<[f64; 2]>) -> RangeSpec {
    r.map_or(RangeSpec::Unbounded, |[a, b]| RangeSpec::Pair(a, b))
}

pub fn params(kwargs: &Kwargs, backend: SingleTrackBackend) -> SingleTrackKinematicsParams {
    SingleTrackKinematicsParams {
        lf: kwargs.lf,
        lr: kwargs.lr,
        steer_range: range(kwargs.steer_range),
        speed_range: range(kwargs.speed_range),
        accel_range: range(kwargs.accel_range),
        interval: kwargs.interval,
        delta_t: kwargs.delta_t,
        backend,
    }
}

pub fn model(kwargs: &Kwargs, backend: SingleTrackBackend) -> SingleTrackKinematics {
    SingleTrackKinematics::new(params(kwargs, backend)).unwrap()
}

/// `|a - b| / max(1, |b|)`.
pub fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// The difference of two headings folded onto `[0, π]`.
pub fn heading_err(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// Whether the reference speed after a step sits on an end of the scenario's speed range
/// (then tactics2d clipped it inside that step).
pub fn clipped(kwargs: &Kwargs, speed: f64) -> bool {
    kwargs
        .speed_range
        .is_some_and(|[lo, hi]| speed <= lo || speed >= hi)
}
