//! Determinism across thread counts: `step_batch_par` on rayon pools of 1, 2 and 4 threads
//! equals the serial `step_batch` bit for bit.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_single_track_drift::{BatchStep as _, PhysicsModel as _};
use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};

fn run(model: &SingleTrackDrift, threads: Option<usize>) -> Vec<u64> {
    let n = 300;
    let t = |i: usize| i as f64;
    let mut cols: [Vec<f64>; 8] = [
        (0..n).map(t).collect(),
        vec![0.0; n],
        (0..n).map(|i| t(i) * 0.01).collect(),
        (0..n).map(|i| (t(i) * 0.3).sin().abs() * 20.0).collect(),
        vec![0.0; n],
        vec![0.0; n],
        (0..n).map(|i| (t(i) * 0.3).sin().abs() * 60.0).collect(),
        (0..n).map(|i| (t(i) * 0.3).sin().abs() * 65.0).collect(),
    ];
    let accel: Vec<f64> = (0..n).map(|i| (t(i) * 1.7).cos() * 3.0).collect();
    let steer: Vec<f64> = (0..n).map(|i| (t(i) * 0.7).sin() * 0.3).collect();
    for _ in 0..3 {
        let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
        let actions = ActionColumns::new(&accel, &steer);
        match threads {
            None => model.step_batch(&mut batch, actions, None).unwrap(),
            Some(k) => rayon::ThreadPoolBuilder::new()
                .num_threads(k)
                .build()
                .unwrap()
                .install(|| model.step_batch_par(&mut batch, actions, None))
                .unwrap(),
        }
    }
    cols.iter().flatten().map(|v| v.to_bits()).collect()
}

#[test]
fn parallel_equals_serial_on_any_thread_count() {
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).unwrap();
    let serial = run(&model, None);
    for threads in [1, 2, 4] {
        assert!(run(&model, Some(threads)) == serial, "{threads} threads");
    }
}
