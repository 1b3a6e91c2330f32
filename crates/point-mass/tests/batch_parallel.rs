//! Determinism across thread counts: `step_batch_par` on rayon pools of 1, 2 and 4 threads
//! equals the serial `step_batch` bit for bit.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_math::{cos, sin};
use kinetics2d_point_mass::{BatchStep as _, PhysicsModel as _};
use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassBatch, PointMassParams};
use kinetics2d_state::RangeSpec;

fn run(model: &PointMass, threads: Option<usize>) -> Vec<u64> {
    let n: usize = 5000;
    let col = |f: &dyn Fn(f64) -> f64| (0..n).map(|i| f(i as f64)).collect::<Vec<f64>>();
    let (mut x, mut y) = (col(&|t| sin(t * 0.3) * 20.0), col(&|t| cos(t * 0.2) * 20.0));
    let (mut vx, mut vy) = (col(&|t| sin(t * 0.7) * 2.0), col(&|t| cos(t * 0.5)));
    let mut heading = col(&|t| t * 0.01);
    let (ax, ay) = (col(&|t| sin(t * 1.1) * 3.0), col(&|t| cos(t * 1.7) * 3.0));
    for _ in 0..5 {
        let mut batch = PointMassBatch::new([&mut x, &mut y, &mut vx, &mut vy, &mut heading]);
        match threads {
            None => model
                .step_batch(&mut batch, ActionColumns::new(&ax, &ay), None)
                .unwrap(),
            Some(t) => rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap()
                .install(|| model.step_batch_par(&mut batch, ActionColumns::new(&ax, &ay), None))
                .unwrap(),
        }
    }
    [x, y, vx, vy, heading]
        .iter()
        .flatten()
        .map(|v| v.to_bits())
        .collect()
}

#[test]
fn parallel_equals_serial_on_any_thread_count() {
    for backend in [PointMassBackend::Newton, PointMassBackend::Euler] {
        let model = PointMass::new(PointMassParams {
            speed_range: RangeSpec::Pair(0.3, 2.5),
            accel_range: RangeSpec::Scalar(2.0),
            backend,
            ..PointMassParams::default()
        })
        .unwrap();
        let serial = run(&model, None);
        for threads in [1, 2, 4] {
            assert!(
                run(&model, Some(threads)) == serial,
                "{backend} on {threads} threads"
            );
        }
    }
}
