//! Criterion benchmarks of the command line, run with `cargo xtask bench`:
//! - `cli_simulate`: `simulate` on a large scenario, one million actions of the kinematic model
//!   (parse, simulate, write the JSON document into a sink), so the report shows whether the
//!   model or the JSON dominates;
//! - `cli_verify`: `verify --format jsonl` end to end on a multi-track file (2 000 noisy
//!   kinematic car tracks of 50 transitions at 100 ms, the recommended noise 0.1 m / 0.05 rad /
//!   0.5 m/s given as flags): parse, verify across the cores, write the document into a sink.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

/// The kinematic car of the noisy tracks (shared with `crates/kinetics2d/benches/main.rs`).
#[path = "../../kinetics2d/benches/cars/mod.rs"]
mod cars;
/// The benchmarks' random source (shared with `crates/kinetics2d/benches/main.rs`).
#[path = "../../kinetics2d/benches/traffic/mod.rs"]
mod traffic;

/// A scenario of `n` actions: a smooth accelerate, steer, brake cycle.
fn scenario(n: usize) -> Vec<u8> {
    let mut s = String::with_capacity(n * 24 + 400);
    s.push_str(
        r#"{"model": {"type": "single_track_kinematics", "lf": 1.4, "lr": 1.4,
           "steer_range": [-0.5, 0.5], "speed_range": [0, 30], "accel_range": [-8, 3]},
         "initial_state": {"frame": 0, "x": 0, "y": 0, "heading": 0, "speed": 10},
         "actions": ["#,
    );
    for i in 0..n {
        let t = i as f64 * 0.1;
        let accel = 1.5 * (0.05 * t).sin();
        let steer = 0.2 * (0.13 * t).sin();
        if i > 0 {
            s.push(',');
        }
        let _ = write!(s, "[{accel:.6},{steer:.6}]");
    }
    s.push_str("]}");
    s.into_bytes()
}

fn simulate(c: &mut Criterion) {
    let n = 1_000_000;
    let input = scenario(n);
    let mut group = c.benchmark_group("cli_simulate");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(30));
    group.throughput(Throughput::Elements(n as u64));
    group.bench_function("kinematics_rk4_1m_actions", |b| {
        b.iter(|| {
            kinetics2d_cli::run_simulate(black_box(&input), std::io::sink(), std::io::sink(), false)
                .expect("the scenario is valid")
        });
    });
    group.finish();
}

/// `n` noisy tracks of the kinematic car (its own motion, perturbed inside the recommended
/// noise) as JSON Lines.
fn tracks_jsonl(n: usize, steps: usize) -> Vec<u8> {
    use kinetics2d::prelude::*;
    let car = cars::noisy_track_car();
    let mut unit = traffic::unit_uniform();
    let mut uniform = move |lo: f64, hi: f64| lo + (hi - lo) * unit();
    let mut out = String::new();
    for id in 0..n {
        let mut s = State::new(
            0,
            uniform(-500.0, 500.0),
            uniform(-500.0, 500.0),
            uniform(0.0, core::f64::consts::TAU),
            uniform(3.0, 25.0),
        );
        let _ = write!(out, r#"{{"id":{id},"states":["#);
        for k in 0..=steps {
            if k > 0 {
                let a = VehicleAction::new(uniform(-3.0, 2.0), uniform(-0.2, 0.2));
                s = car.step(&s, a, None).expect("finite").state;
                out.push(',');
            }
            let (r, a) = (uniform(0.0, 0.07), uniform(0.0, core::f64::consts::TAU));
            let _ = write!(
                out,
                r#"{{"frame":{},"x":{:?},"y":{:?},"heading":{:?},"speed":{:?}}}"#,
                s.frame,
                s.position.x + r * a.cos(),
                s.position.y + r * a.sin(),
                s.heading + uniform(-0.04, 0.04),
                (s.speed + uniform(-0.4, 0.4)).max(0.0)
            );
        }
        out.push_str("]}\n");
    }
    out.into_bytes()
}

fn verify(c: &mut Criterion) {
    let (n, steps) = (2_000, 50);
    let input = tracks_jsonl(n, steps);
    let model = br#"{"type": "single_track_kinematics", "lf": 1.3, "lr": 1.5,
        "steer_range": 0.6, "speed_range": [0, 50], "accel_range": [-9, 4]}"#;
    let options = kinetics2d_cli::VerifyOptions {
        model: Some(kinetics2d_cli::Source {
            name: "car.json",
            bytes: model,
        }),
        name: "tracks.jsonl",
        format: kinetics2d_cli::InputFormat::Jsonl,
        noise: kinetics2d_cli::NoiseFlags {
            position: Some(0.1),
            heading: Some(0.05),
            speed: Some(0.5),
            ..kinetics2d_cli::NoiseFlags::default()
        },
        ..kinetics2d_cli::VerifyOptions::default()
    };
    let run = || {
        kinetics2d_cli::run_verify_reader(
            black_box(&input[..]),
            None,
            &options,
            std::io::sink(),
            std::io::sink(),
        )
        .expect("the tracks are valid input")
    };
    // Noise inside the bounds: every transition is accepted.
    assert!(run(), "the noisy tracks verify as valid");
    let mut group = c.benchmark_group("cli_verify");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    group.throughput(Throughput::Elements((n * steps) as u64));
    group.bench_function("jsonl_kinematics_2000_tracks", |b| b.iter(run));
    group.finish();
}

criterion_group!(benches, simulate, verify);
criterion_main!(benches);
