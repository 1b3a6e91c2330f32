//! Criterion benchmark of the command line's `simulate` on a large scenario: one million
//! actions of the kinematic model (parse, simulate, write the JSON document into a sink), so the
//! report shows whether the model or the JSON dominates. Run with `cargo xtask bench`.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};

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

criterion_group!(benches, simulate);
criterion_main!(benches);
