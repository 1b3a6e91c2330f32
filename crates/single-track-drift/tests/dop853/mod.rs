//! The issue-15 accuracy references (`tests/data/std_dop853_reference.json`, made by
//! `tests/data/generate_dop853.py`: `CommonRoad` 3.0.2 STD, DOP853 at rtol = atol = 1e-12, the
//! action held per 100 ms interval) and the error measures the accuracy tests take against
//! them: the largest deviation over the 61 samples (every 100 ms, 6 s) of the position, the
//! speed and the wheel speeds (and, reported only, the heading, yaw rate and slip angle).

#![allow(dead_code)]

use kinetics2d_single_track_drift::SingleTrackDriftParams;
use serde_json::Value;

const DATA: &str = include_str!("../data/std_dop853_reference.json");

/// One reference run: its actions `(a, δ)` per 100 ms interval and the states
/// `[x, y, φ, v, φ̇, β, ω_f, ω_r]` at `t = 0.1 k s`, `k = 0..=60`.
pub struct Scenario {
    pub name: String,
    pub vehicle: u64,
    pub actions: Vec<(f64, f64)>,
    pub states: Vec<[f64; 8]>,
    /// The reference's own error estimate: its largest difference from a DOP853 solution at
    /// rtol = atol = 1e-10, per state component.
    pub check: [f64; 8],
}

impl Scenario {
    /// `cruise_8`, `cruise_15`, `cruise_25` (the tighter targets apply), or `launch`,
    /// `braking`.
    pub fn is_cruise(&self) -> bool {
        self.name.starts_with("cruise")
    }

    /// `veh1 cruise_8` etc.
    pub fn tag(&self) -> String {
        format!("veh{} {}", self.vehicle, self.name)
    }
}

fn num(v: &Value) -> f64 {
    v.as_f64().expect("number")
}

fn row8(v: &Value) -> [f64; 8] {
    let r: Vec<f64> = v.as_array().expect("row").iter().map(num).collect();
    r.try_into().expect("8 numbers")
}

/// The preset of a `CommonRoad` vehicle id (1 Ford Escort, 2 BMW 320i).
pub fn preset(vehicle: u64) -> SingleTrackDriftParams {
    match vehicle {
        1 => SingleTrackDriftParams::ford_escort(),
        2 => SingleTrackDriftParams::bmw_320i(),
        other => panic!("no preset for vehicle {other}"),
    }
}

/// Every scenario of the file, after checking that the presets carry the parameter values the
/// references were made with, bit for bit.
pub fn scenarios() -> Vec<Scenario> {
    let data: Value = serde_json::from_str(DATA).expect("JSON");
    assert_eq!(data["rtol"].as_f64(), Some(1e-12));
    assert_eq!(data["interval_s"].as_f64(), Some(0.1));
    for (id, v) in data["vehicles"].as_object().expect("vehicles") {
        let p = preset(id.parse().expect("id"));
        let q = &v["params"];
        let pairs = [
            ("a", p.lf),
            ("b", p.lr),
            ("m", p.mass),
            ("h_s", p.mass_height),
            ("I_z", p.i_z),
            ("R_w", p.radius),
            ("I_y_w", p.i_yw),
            ("T_sb", p.t_sb),
            ("T_se", p.t_se),
        ];
        for (key, ours) in pairs {
            assert_eq!(num(&q[key]), ours, "vehicle {id} {key}");
        }
    }
    let list = data["scenarios"].as_array().expect("scenarios");
    let out: Vec<Scenario> = list
        .iter()
        .map(|s| Scenario {
            name: s["name"].as_str().expect("name").to_owned(),
            vehicle: s["vehicle"].as_u64().expect("vehicle"),
            actions: s["actions"]
                .as_array()
                .expect("actions")
                .iter()
                .map(|a| (num(&a[0]), num(&a[1])))
                .collect(),
            states: s["states"]
                .as_array()
                .expect("states")
                .iter()
                .map(row8)
                .collect(),
            check: row8(&s["check_max_abs_diff"]),
        })
        .collect();
    assert_eq!(out.len(), 10);
    for s in &out {
        assert_eq!((s.actions.len(), s.states.len()), (60, 61), "{}", s.tag());
    }
    out
}

/// Largest deviations from a reference over 6 s.
#[derive(Debug, Clone, Copy, Default)]
pub struct Errors {
    /// Position, m (Euclidean).
    pub position: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Wheel speeds, rad/s (the worse of the two wheels).
    pub wheels: f64,
    /// Heading, rad (wrapped difference).
    pub heading: f64,
    /// Yaw rate, rad/s.
    pub yaw_rate: f64,
    /// Slip angle, rad.
    pub slip_angle: f64,
}

impl Errors {
    /// The errors of the states `got[k]` (same order and samples as the reference).
    pub fn of(got: &[[f64; 8]], reference: &[[f64; 8]]) -> Self {
        assert_eq!(got.len(), reference.len());
        let mut e = Self::default();
        for (g, r) in got.iter().zip(reference) {
            let dh = (g[2] - r[2]).rem_euclid(std::f64::consts::TAU);
            let dh = dh.min(std::f64::consts::TAU - dh);
            e.position = e.position.max((g[0] - r[0]).hypot(g[1] - r[1]));
            e.heading = e.heading.max(dh);
            e.speed = e.speed.max((g[3] - r[3]).abs());
            e.yaw_rate = e.yaw_rate.max((g[4] - r[4]).abs());
            e.slip_angle = e.slip_angle.max((g[5] - r[5]).abs());
            e.wheels = e.wheels.max((g[6] - r[6]).abs()).max((g[7] - r[7]).abs());
        }
        e
    }

    /// The element-wise maximum.
    pub fn max(self, o: Self) -> Self {
        Self {
            position: self.position.max(o.position),
            speed: self.speed.max(o.speed),
            wheels: self.wheels.max(o.wheels),
            heading: self.heading.max(o.heading),
            yaw_rate: self.yaw_rate.max(o.yaw_rate),
            slip_angle: self.slip_angle.max(o.slip_angle),
        }
    }
}

/// Runs a scenario with `step(x, a, δ)` (one 100 ms interval from the state `x`) and returns the
/// 61 states.
pub fn run(s: &Scenario, mut step: impl FnMut(&[f64; 8], f64, f64) -> [f64; 8]) -> Vec<[f64; 8]> {
    let mut x = s.states[0];
    let mut out = vec![x];
    for &(a, d) in &s.actions {
        x = step(&x, a, d);
        assert!(x.iter().all(|v| v.is_finite()), "{}: {x:?}", s.tag());
        assert!(
            x[6] >= 0.0 && x[7] >= 0.0,
            "{}: negative wheel speed",
            s.tag()
        );
        out.push(x);
    }
    out
}

/// The issue-15 targets: `(position m, speed m/s, wheels rad/s)` over 6 s, for the cruise cases
/// and for the launch and braking (whose speed has no target of its own).
pub const TARGET_CRUISE: (f64, f64, f64) = (2e-5, 1e-5, 1e-3);
/// See [`TARGET_CRUISE`].
pub const TARGET_LAUNCH_BRAKING: (f64, f64, f64) = (1e-4, f64::INFINITY, 1e-2);

impl Scenario {
    /// The errors below which a comparison with this reference says nothing about the scheme:
    /// ten times the reference's own error estimate ([`Scenario::check`]), as `(position m,
    /// speed m/s, wheels rad/s)`.
    pub fn floor(&self) -> (f64, f64, f64) {
        let c = &self.check;
        (10.0 * c[0].hypot(c[1]), 10.0 * c[3], 10.0 * c[6].max(c[7]))
    }
}
