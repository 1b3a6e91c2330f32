//! Timing of the issue-15 prototype integrators (`scheme_lab`, research only) in the
//! benchmark's scenario (BMW 320i, 12 m/s, action (1.5, 0.08) after a warm-up step with
//! (1.0, 0.05), 100 ms steps of 5 ms sub-steps), each against the model's own step in the same
//! run, rounds interleaved.
//!
//! `cargo run --release -p kinetics2d-single-track-drift --example scheme_lab` prints the best
//! time per step of each scheme (`-- N` steps per round, default 2000); `-- N SCHEME` steps only
//! that scheme N times (for `valgrind --tool=callgrind`): `step` (the model's
//! `PhysicsModel::step`), `current`, `ros2`, `ros34pw2`, `ark324`, `ark1newton`, `ark436`, `ars222`, `rk4split`.

use std::hint::black_box;
use std::time::Instant;

use kinetics2d_single_track_drift::scheme_lab::{Lab, Scheme};
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};

fn scheme_of(name: &str) -> Option<Scheme> {
    Some(match name {
        "current" => Scheme::Current,
        "ros2" => Scheme::Ros2Coupled,
        "ros34pw2" => Scheme::Ros34pw2Coupled,
        "ark324" => Scheme::Ark324 { accept_log10: -6 },
        "ars222" => Scheme::Ars222,
        "ark1newton" => Scheme::Ark324OneNewton { fallback_log10: -3 },
        "ark436" => Scheme::Ark436,
        "rk4split" => Scheme::Rk4Split { max_pieces: 16 },
        _ => return None,
    })
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(2000);
    let Ok(model) = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()) else {
        return;
    };
    let mut lab = Lab::new(model);
    // Time the one-Newton ARK without the lab's finite difference of ∂F_y/∂s (a fused tire
    // kernel would give it with the forces).
    lab.fy_slope = false;
    let start = State::new(0, 0.0, 0.0, 0.3, 12.0);
    let Ok(warm) = model.step(&start, VehicleAction::new(1.0, 0.05), None) else {
        return;
    };
    let s = warm.state;
    let x = [
        s.position.x,
        s.position.y,
        s.heading,
        s.speed,
        s.yaw_rate.unwrap_or(0.0),
        s.slip_angle.unwrap_or(0.0),
        s.omega_front.unwrap_or(0.0),
        s.omega_rear.unwrap_or(0.0),
    ];
    let action = VehicleAction::new(1.5, 0.08);
    let mut acc = 0.0;
    if let Some(name) = args.get(2) {
        if name == "step" {
            for _ in 0..n {
                if let Ok(out) = model.step(black_box(&s), black_box(action), None) {
                    acc += out.state.position.x;
                }
            }
        } else if let Some(scheme) = scheme_of(name) {
            for _ in 0..n {
                if let Ok(y) = lab.step(scheme, black_box(x), 1.5, 0.08, 100, 5) {
                    acc += y[0];
                }
            }
        }
        println!("{acc}");
        return;
    }
    let names = [
        "current",
        "ros2",
        "ros34pw2",
        "ark324",
        "ark1newton",
        "ark436",
        "ars222",
        "rk4split",
    ];
    let mut best = [f64::INFINITY; 9];
    for _ in 0..7 {
        let t = Instant::now();
        for _ in 0..n {
            if let Ok(out) = model.step(black_box(&s), black_box(action), None) {
                acc += out.state.position.x;
            }
        }
        best[0] = best[0].min(t.elapsed().as_secs_f64() / n as f64);
        for (k, name) in names.iter().enumerate() {
            let Some(scheme) = scheme_of(name) else {
                continue;
            };
            let t = Instant::now();
            for _ in 0..n {
                if let Ok(y) = lab.step(scheme, black_box(x), 1.5, 0.08, 100, 5) {
                    acc += y[0];
                }
            }
            best[k + 1] = best[k + 1].min(t.elapsed().as_secs_f64() / n as f64);
        }
    }
    println!(
        "model step (PhysicsModel::step): {:.2} µs per 100 ms step (best of 7 rounds of {n})",
        best[0] * 1e6
    );
    for (k, name) in names.iter().enumerate() {
        println!(
            "{name:9}: {:6.2} µs, {:.2}x the model step",
            best[k + 1] * 1e6,
            best[k + 1] / best[0]
        );
    }
    println!("{acc}");
}
