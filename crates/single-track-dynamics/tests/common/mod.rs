//! Loading of the reference vectors copied into `tests/data` (tactics2d 0.1.9 scenarios trimmed
//! to the fields the tests use, `CommonRoad` 3.0.2 ST right-hand sides and vehicle parameters;
//! the numbers are the reference files' own, written with Python's round-trip repr).

#![allow(dead_code, unreachable_pub)]

use std::path::PathBuf;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::PhysicsModel as _;
use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{RangeSpec, State};
use serde::Deserialize;

/// The constructor arguments of a reference scenario.
#[derive(Debug, Deserialize)]
pub struct Kwargs {
    pub lf: f64,
    pub lr: f64,
    pub mass: f64,
    pub mass_height: f64,
    pub steer_range: Option<[f64; 2]>,
    pub speed_range: Option<[f64; 2]>,
    pub accel_range: Option<[f64; 2]>,
    pub interval: u32,
    pub delta_t: Option<i64>,
}

/// The class attributes of the reference model (the defaults tactics2d 0.1.9 applied).
#[derive(Debug, Deserialize)]
pub struct Attributes {
    pub mu: f64,
    #[serde(rename = "I_z")]
    pub i_z: f64,
    pub cf: f64,
    pub cr: f64,
}

/// A reference state.
#[derive(Debug, Clone, Deserialize)]
pub struct RefState {
    pub frame: i64,
    pub x: f64,
    pub y: f64,
    pub heading: f64,
    pub speed: f64,
    pub yaw_rate: Option<f64>,
    pub slip_angle: Option<f64>,
}

impl RefState {
    pub fn to_state(&self) -> State {
        let mut s = State::new(self.frame, self.x, self.y, self.heading, self.speed);
        s.yaw_rate = self.yaw_rate;
        s.slip_angle = self.slip_angle;
        s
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
    pub model_attributes: Attributes,
    pub initial_state: RefState,
    pub steps: Vec<RefStep>,
}

/// The manifest's figures for one file.
#[derive(Debug, Deserialize)]
pub struct Flags {
    pub numerically_unstable: bool,
    pub max_abs_yaw_rate: f64,
    pub max_heading_jump_per_step: f64,
}

pub fn data_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data")
}

pub fn read<T: serde::de::DeserializeOwned>(relative: &str) -> T {
    let path = data_dir().join(relative);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

pub fn load_scenario(name: &str) -> Scenario {
    read(&format!("tactics2d-0.1.9/{name}.json"))
}

pub fn flags(name: &str) -> Flags {
    let mut all: std::collections::HashMap<String, Flags> = read("tactics2d-0.1.9/manifest.json");
    all.remove(&format!("{name}.json")).unwrap()
}

fn range(r: Option<[f64; 2]>) -> RangeSpec {
    r.map_or(RangeSpec::Unbounded, |[a, b]| RangeSpec::Pair(a, b))
}

pub fn params(
    kwargs: &Kwargs,
    attributes: &Attributes,
    backend: SingleTrackBackend,
) -> SingleTrackDynamicsParams {
    SingleTrackDynamicsParams {
        lf: kwargs.lf,
        lr: kwargs.lr,
        mass: kwargs.mass,
        mass_height: kwargs.mass_height,
        mu: attributes.mu,
        i_z: attributes.i_z,
        cf: attributes.cf,
        cr: attributes.cr,
        steer_range: range(kwargs.steer_range),
        speed_range: range(kwargs.speed_range),
        accel_range: range(kwargs.accel_range),
        interval: kwargs.interval,
        delta_t: kwargs.delta_t,
        backend,
    }
}

pub fn model(scenario: &Scenario) -> SingleTrackDynamics {
    SingleTrackDynamics::new(params(
        &scenario.constructor_kwargs,
        &scenario.model_attributes,
        SingleTrackBackend::Rk4,
    ))
    .unwrap()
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

/// The kinematic heading after `t` s at constant speed `v` and steering `delta` from heading 0:
/// `v t cos β tan δ / L` (exact for the kinematic model).
pub fn kinematic_heading(lf: f64, lr: f64, v: f64, delta: f64, t: f64) -> f64 {
    let l = lf + lr;
    let beta = (lr / l * delta.tan()).atan();
    v * t * beta.cos() * delta.tan() / l
}

/// tactics2d 0.1.9's `SingleTrackDynamics.step`, written from the behaviour described in the
/// project's research report (§5): RK4 on `(x, y, φ, v, φ̇, β)` per sub-step with a hard switch
/// at `|v| = 0.1` evaluated at every stage, its low-speed branch, the speed clipped after every
/// sub-step, and `β = atan(lr/lf · tan δ)`, `φ̇ = v tan δ / L` when the state has none. Used only
/// to show, next to kinetics2d, what tactics2d does where it blows up; checked against the
/// reference files in `tests/low_speed.rs`.
pub fn tactics2d_step(
    p: &kinetics2d_single_track_dynamics::SingleTrackDynamicsParams,
    speed_range: Option<[f64; 2]>,
    state: &RefState,
    accel: f64,
    delta: f64,
    interval: u32,
    delta_t: u32,
) -> RefState {
    let g = 9.81;
    let (lf, lr, h) = (p.lf, p.lr, p.mass_height);
    let l = lf + lr;
    let ff = (g * lr - accel * h) / l;
    let fr = (g * lf + accel * h) / l;
    let f = |s: &[f64; 6]| -> [f64; 6] {
        let (v, yaw, beta) = (s[3], s[4], s[5]);
        let vs = if v.abs() > 1e-6 {
            v
        } else if v >= 0.0 {
            1e-6
        } else {
            -1e-6
        };
        let (yaw_acc, slip_rate) = if v.abs() >= 0.1 {
            (
                p.mu * p.mass / p.i_z
                    * (lf * p.cf * ff * delta + (lr * p.cr * fr - lf * p.cf * ff) * beta
                        - (lf * lf * p.cf * ff + lr * lr * p.cr * fr) * yaw / vs),
                p.mu / vs
                    * (p.cf * ff * delta - (p.cr * fr + p.cf * ff) * beta
                        + (lr * p.cr * fr - lf * p.cf * ff) * yaw / vs)
                    - yaw,
            )
        } else {
            let c2 = delta.cos().powi(2);
            let t = delta.tan();
            let slip_rate = lr / (1.0 + t * lr / l).powi(2) / l / c2 * delta;
            let yaw_acc = 1.0 / l
                * (accel * beta.cos() * t - v * beta.sin() * t * slip_rate
                    + v * beta.cos() / c2 * delta);
            (yaw_acc, slip_rate)
        };
        [
            v * (s[2] + beta).cos(),
            v * (s[2] + beta).sin(),
            yaw,
            accel,
            yaw_acc,
            slip_rate,
        ]
    };
    let yaw0 = state.yaw_rate.unwrap_or(state.speed / l * delta.tan());
    let beta0 = state.slip_angle.unwrap_or((lr / lf * delta.tan()).atan());
    let mut x = [state.x, state.y, state.heading, state.speed, yaw0, beta0];
    let mut steps = vec![f64::from(delta_t) / 1000.0; (interval / delta_t) as usize];
    if interval % delta_t > 0 {
        steps.push(f64::from(interval % delta_t) / 1000.0);
    }
    for hs in steps {
        let k1 = f(&x);
        let x2: [f64; 6] = core::array::from_fn(|i| x[i] + 0.5 * hs * k1[i]);
        let k2 = f(&x2);
        let x3: [f64; 6] = core::array::from_fn(|i| x[i] + 0.5 * hs * k2[i]);
        let k3 = f(&x3);
        let x4: [f64; 6] = core::array::from_fn(|i| x[i] + hs * k3[i]);
        let k4 = f(&x4);
        x = core::array::from_fn(|i| x[i] + hs / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if let Some([lo, hi]) = speed_range {
            x[3] = x[3].clamp(lo, hi);
        }
    }
    RefState {
        frame: state.frame + i64::from(interval),
        x: x[0],
        y: x[1],
        heading: x[2].rem_euclid(std::f64::consts::TAU),
        speed: x[3],
        yaw_rate: Some(x[4]),
        slip_angle: Some(x[5]),
    }
}

/// The largest kinematic yaw rate per unit speed over steering angles up to `steer_max`, 1/m.
pub fn max_yaw_per_speed(lf: f64, lr: f64, steer_max: f64) -> f64 {
    let l = lf + lr;
    let beta = (lr / l * steer_max.tan()).atan();
    steer_max.tan() * beta.cos() / l
}
