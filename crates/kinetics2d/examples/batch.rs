//! A dense scene: 10 000 cars on the dynamic single-track model stepped together for 10 s with
//! `step_batch_par`, the states held in plain columns (as a numpy user would hold them).
//!
//! Run with `cargo run --release -p kinetics2d --features parallel --example batch`.

use std::time::Instant;

use kinetics2d::prelude::*;

fn main() -> Result<(), Error> {
    let model = SingleTrackDynamics::new(SingleTrackDynamicsParams::bmw_320i())?;
    let n = 10_000;
    let lane = |i: usize| (i % 100) as f64;
    let mut x: Vec<f64> = (0..n).map(|i| 8.0 * (i / 100) as f64).collect();
    let mut y: Vec<f64> = (0..n).map(|i| 3.5 * lane(i)).collect();
    let mut heading = vec![0.0; n];
    let mut speed: Vec<f64> = (0..n).map(|i| 5.0 + 0.2 * lane(i)).collect();
    let (mut yaw_rate, mut slip_angle) = (vec![0.0; n], vec![0.0; n]);
    let accel: Vec<f64> = (0..n)
        .map(|i| if i % 3 == 0 { 1.0 } else { -0.5 })
        .collect();
    let steer: Vec<f64> = (0..n).map(|i| 0.002 * (lane(i) - 50.0)).collect();

    let start = Instant::now();
    let steps = 100; // 10 s of 100 ms steps
    for _ in 0..steps {
        let mut batch = DynamicBatch::new([
            &mut x,
            &mut y,
            &mut heading,
            &mut speed,
            &mut yaw_rate,
            &mut slip_angle,
        ]);
        model.step_batch_par(&mut batch, ActionColumns::new(&accel, &steer), None)?;
    }
    let elapsed = start.elapsed().as_secs_f64();
    let sub_steps = (n * steps * 20) as f64;
    println!(
        "{n} agents x {steps} steps in {elapsed:.3} s on {} threads: {:.1} ns per agent-sub-step",
        rayon::current_num_threads(),
        elapsed / sub_steps * 1e9
    );
    println!(
        "agent 0: x {:.2} m, v {:.2} m/s; agent {}: x {:.2} m, heading {:.3} rad",
        x[0],
        speed[0],
        n - 1,
        x[n - 1],
        heading[n - 1]
    );
    Ok(())
}
