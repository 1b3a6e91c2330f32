//! A driver for instruction-count profiles (`valgrind --tool=callgrind`): steps the BMW 320i
//! drift model N times from the benchmark's state (12 m/s, rk4 unless `euler` is given, or
//! `rest` for the launch from rest, or `batch` for a batch of 4096 agents); `traffic` steps the
//! batch benchmark's traffic mix (4096 agents, 5–25 m/s, steering up to ±0.3 rad, from rolling
//! wheels) as a batch, `traffic-scalar` the same agents one by one with the scalar step.
//!
//! `cargo run --release -p kinetics2d-single-track-drift --example profile_step -- rk4 1000`
//! (a third argument `time` prints the best time per step of five rounds).

use std::hint::black_box;

use kinetics2d_integrate::ActionColumns;
use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::BatchStep as _;
use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};

/// The benchmark's traffic mix (`crates/kinetics2d/benches/traffic/mod.rs`, shared with
/// `crates/kinetics2d/benches/main.rs`).
#[path = "../../kinetics2d/benches/traffic/mod.rs"]
mod traffic;
use traffic::traffic;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mode = args.get(1).map_or("rk4", String::as_str);
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1000);
    let backend = if mode == "euler" {
        SingleTrackBackend::Euler
    } else {
        SingleTrackBackend::Rk4
    };
    let Ok(model) = SingleTrackDrift::new(SingleTrackDriftParams {
        backend,
        ..SingleTrackDriftParams::bmw_320i()
    }) else {
        return;
    };
    let start = State::new(0, 0.0, 0.0, 0.3, 12.0);
    let action = VehicleAction::new(1.5, 0.08);
    let Ok(warm) = model.step(&start, VehicleAction::new(1.0, 0.05), None) else {
        return;
    };
    let state = if mode == "rest" {
        State::new(0, 0.0, 0.0, 0.0, 0.0)
    } else {
        warm.state
    };
    let action = if mode == "rest" {
        VehicleAction::new(2.5, 0.0)
    } else {
        action
    };
    if mode == "traffic" || mode == "traffic-scalar" {
        run_traffic(&model, mode == "traffic", n);
        return;
    }
    if mode == "batch" {
        let m: u32 = 4096;
        let mut cols: [Vec<f64>; 8] = Default::default();
        let (mut accel, mut steer) = (Vec::new(), Vec::new());
        for i in 0..m {
            let t = f64::from(i);
            let v = 12.0 + (t * 0.7).sin() * 4.0;
            let row = [0.0, 0.0, 0.3, v, 0.0, 0.0, v / 0.344, v / 0.344];
            for (c, x) in cols.iter_mut().zip(row) {
                c.push(x);
            }
            accel.push((t * 1.3).cos() * 1.5);
            steer.push((t * 0.37).sin() * 0.08);
        }
        for _ in 0..n {
            let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
            if model
                .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
                .is_err()
            {
                return;
            }
        }
        println!("{}", cols[0].iter().sum::<f64>());
        return;
    }
    let mut acc = 0.0;
    // With a third argument `time`: five rounds of n steps, the best time per step.
    let rounds = if args.get(3).is_some_and(|a| a == "time") {
        5
    } else {
        1
    };
    let mut best = f64::INFINITY;
    for _ in 0..rounds {
        let t = std::time::Instant::now();
        for _ in 0..n {
            if let Ok(out) = model.step(black_box(&state), black_box(action), None) {
                acc += out.state.position.x;
            }
        }
        best = best.min(t.elapsed().as_secs_f64() / n as f64);
    }
    if rounds > 1 {
        println!(
            "{mode}: {:.2} µs per step (best of {rounds} rounds of {n})",
            best * 1e6
        );
    }
    println!("{acc}");
}

/// `n` steps of the traffic mix: as a batch, or agent by agent.
fn run_traffic(model: &SingleTrackDrift, batch: bool, n: usize) {
    let n_agents = 4096;
    let cols = traffic(n_agents);
    for _ in 0..n {
        let mut work = cols.clone();
        let [.., speed, _, _, front, rear] = &mut work;
        for ((f, r), v) in front.iter_mut().zip(rear.iter_mut()).zip(speed.iter()) {
            (*f, *r) = (v / 0.344, v / 0.344);
        }
        if batch {
            let mut cols_batch = DriftBatch::new(work.each_mut().map(|c| &mut c[..]));
            if model
                .step_batch(
                    &mut cols_batch,
                    ActionColumns::new(&cols[6], &cols[7]),
                    None,
                )
                .is_err()
            {
                return;
            }
        } else {
            for i in 0..n_agents {
                let s = State {
                    yaw_rate: Some(work[4][i]),
                    slip_angle: Some(work[5][i]),
                    ..State::new(0, work[0][i], work[1][i], work[2][i], work[3][i])
                }
                .with_wheel_speeds(work[6][i], work[7][i]);
                let a = VehicleAction::new(cols[6][i], cols[7][i]);
                if let Ok(out) = model.step(&s, a, None) {
                    work[0][i] = out.state.position.x;
                }
            }
        }
        println!("{}", work[0].iter().sum::<f64>());
    }
}
