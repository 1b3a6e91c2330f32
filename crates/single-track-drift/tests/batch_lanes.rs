//! The batch's lane kernel (`src/fast/lanes.rs`) against the scalar step, bit for bit, where it
//! differs from the plain path: batches of 1 to 9 agents (full lane groups and padded last
//! groups), groups in which every lane is stepped again by the scalar sub-step (every agent
//! stopped and braking: a range crossing; every agent at walking pace: a split sub-step; every
//! agent locking its wheels: the bracketed wheel solve), and a user's tire whose lane forms
//! are the trait's defaults.

use kinetics2d_integrate::{ActionColumns, SingleTrackBackend};
use kinetics2d_single_track_drift::{
    BatchStep as _, DriftBatch, LinearTire, SingleTrackDrift, SingleTrackDriftParams, TireForces,
    TireModel,
};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::columns::row;

/// Steps `rows` (`[x, y, heading, speed, yaw, slip, omega_f, omega_r, accel, steer]`) twice as a
/// batch and every agent twice alone, and compares the bits.
fn check<T: TireModel + Copy + Sync>(model: &SingleTrackDrift<T>, rows: &[[f64; 10]], tag: &str) {
    let mut cols: [Vec<f64>; 8] = core::array::from_fn(|k| rows.iter().map(|r| r[k]).collect());
    let accel: Vec<f64> = rows.iter().map(|r| r[8]).collect();
    let steer: Vec<f64> = rows.iter().map(|r| r[9]).collect();
    for _ in 0..2 {
        let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
        model
            .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
            .expect("batch");
    }
    for (i, r) in rows.iter().enumerate() {
        let mut s = State::new(0, r[0], r[1], r[2], r[3])
            .with_yaw_rate(r[4])
            .with_slip_angle(r[5])
            .with_wheel_speeds(r[6], r[7]);
        for _ in 0..2 {
            s = model
                .step(&s, VehicleAction::new(r[8], r[9]), None)
                .expect("step")
                .state;
        }
        // The batch's columns of the scalar step's state (each optional field must be set).
        let want = row(SingleTrackDrift::<T>::STATE_COLUMNS, &s).map(f64::to_bits);
        let got: [u64; 8] = core::array::from_fn(|k| cols[k][i].to_bits());
        assert_eq!(got, want, "{tag}: agent {i} of {}", rows.len());
    }
}

/// A cruising agent `i`: varied speeds, steering and throttle.
fn cruising(i: usize) -> [f64; 10] {
    let t = i as f64;
    let v = 6.0 + 3.0 * t;
    [
        t,
        -t,
        0.3 * t,
        v,
        0.01 * t,
        -0.002 * t,
        v / 0.344,
        v / 0.344 * 1.001,
        1.5 - 0.7 * t,
        0.02 * t - 0.05,
    ]
}

fn models() -> Vec<(String, SingleTrackDrift)> {
    [SingleTrackBackend::Rk4, SingleTrackBackend::Euler]
        .into_iter()
        .map(|backend| {
            let m = SingleTrackDrift::new(SingleTrackDriftParams {
                backend,
                speed_range: (0.0, 40.0).into(),
                ..SingleTrackDriftParams::bmw_320i()
            })
            .expect("model");
            (backend.to_string(), m)
        })
        .collect()
}

#[test]
fn every_batch_size_and_padded_group() {
    for (name, m) in models() {
        for n in 1..=9 {
            let rows: Vec<[f64; 10]> = (0..n).map(cruising).collect();
            check(&m, &rows, &format!("{name} cruising"));
        }
    }
}

#[test]
fn groups_that_the_scalar_sub_step_takes_over() {
    for (name, m) in models() {
        // Every agent stopped and braking with the wheels steered: each sub-step crosses the
        // bottom of the range and rides it at rest.
        let stopped: Vec<[f64; 10]> = (0..8)
            .map(|i| {
                [
                    0.0,
                    0.0,
                    0.1 * f64::from(i),
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    0.0,
                    -6.0,
                    0.4,
                ]
            })
            .collect();
        check(&m, &stopped, &format!("{name} stopped"));
        // Walking pace, where the body's sub-step is split.
        let walking: Vec<[f64; 10]> = (0..8)
            .map(|i| {
                let v = 0.2 + 0.05 * f64::from(i);
                [0.0, 0.0, 0.0, v, 0.0, 0.0, v / 0.344, v / 0.344, 0.5, 0.1]
            })
            .collect();
        check(&m, &walking, &format!("{name} walking"));
        // Full brakes at speed: the rear wheels lock, the stage solves fall back.
        let locking: Vec<[f64; 10]> = (0..8)
            .map(|i| {
                let v = 15.0 + f64::from(i);
                [
                    0.0,
                    0.0,
                    0.0,
                    v,
                    0.0,
                    0.0,
                    v / 0.344,
                    v / 0.344,
                    -11.5,
                    0.05,
                ]
            })
            .collect();
        check(&m, &locking, &format!("{name} locking"));
        // All of it in one group, with cruising agents.
        let mixed = [stopped[1], cruising(2), walking[3], locking[4], cruising(5)];
        check(&m, &mixed, &format!("{name} mixed"));
    }
}

/// A tire of the user's own, with only `forces` written: the lane forms are the trait's
/// defaults (lane by lane), and the batch still equals the scalar step.
#[derive(Debug, Clone, Copy)]
struct Saturating(LinearTire);

impl TireModel for Saturating {
    fn forces(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> TireForces {
        let f = self.0.forces(slip, slip_angle, camber, load);
        let cap = 1.1 * load.max(0.0);
        let scale = (cap / f.fx.hypot(f.fy).max(1e-300)).min(1.0);
        TireForces {
            fx: f.fx * scale,
            fy: f.fy * scale,
        }
    }
}

#[test]
fn a_users_tire_in_the_batch() {
    let params = SingleTrackDriftParams::bmw_320i().map_tire(Saturating(LinearTire::default()));
    let m = SingleTrackDrift::new(params).expect("model");
    let rows: Vec<[f64; 10]> = (0..6).map(cruising).collect();
    check(&m, &rows, "saturating tire");
}
