//! Determinism across thread counts: `step_batch_par` on rayon pools of 1, 2 and 4 threads
//! equals the serial `step_batch` bit for bit, and a hash of the result is pinned.

use kinetics2d_integrate::SingleTrackBackend;
// The inputs use kinetics2d-math's sin and cos (not libm's) so the pinned hash is portable.
use kinetics2d_integrate::ActionColumns;
use kinetics2d_math::{cos, sin};
use kinetics2d_single_track_dynamics::{BatchStep as _, PhysicsModel as _};
use kinetics2d_single_track_dynamics::{
    DynamicBatch, SingleTrackDynamics, SingleTrackDynamicsParams,
};
use kinetics2d_state::RangeSpec;

fn columns(n: usize) -> [Vec<f64>; 8] {
    let mut cols: [Vec<f64>; 8] = Default::default();
    for i in 0..n {
        let t = i as f64;
        let row = [
            sin(t * 0.37) * 50.0,
            cos(t * 0.11) * 50.0,
            t * 0.013,
            // Every sixth agent brakes to a stop inside the step.
            if i % 6 == 0 { 0.3 } else { sin(t * 0.7) * 20.0 },
            if i % 6 == 0 { -6.0 } else { cos(t * 1.3) * 4.0 },
            sin(t * 0.9) * 0.6,
            sin(t * 0.21) * 0.3,
            sin(t * 0.17) * 0.05,
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
    }
    cols
}

/// FNV-1a over the bit patterns.
fn hash(cols: &[&[f64]]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for c in cols {
        for v in *c {
            for b in v.to_bits().to_le_bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

/// The hash of the RK4 result: a change in any bit of any agent changes it.
const PINNED_RK4: u64 = 0x12d3_22e6_3788_b617;

fn run(model: &SingleTrackDynamics, threads: Option<usize>) -> u64 {
    let [
        mut x,
        mut y,
        mut heading,
        mut speed,
        accel,
        steer,
        mut yaw,
        mut slip,
    ] = columns(5000);
    for _ in 0..5 {
        let mut batch = DynamicBatch::new([
            &mut x,
            &mut y,
            &mut heading,
            &mut speed,
            &mut yaw,
            &mut slip,
        ]);
        let actions = ActionColumns::new(&accel, &steer);
        match threads {
            None => model.step_batch(&mut batch, actions, None).unwrap(),
            Some(t) => rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap()
                .install(|| model.step_batch_par(&mut batch, actions, None))
                .unwrap(),
        }
    }
    hash(&[&x, &y, &heading, &speed, &yaw, &slip])
}

#[test]
fn parallel_equals_serial_on_any_thread_count() {
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
            steer_range: RangeSpec::Pair(-0.5, 0.5),
            speed_range: RangeSpec::Pair(-5.0, 30.0),
            backend,
            ..SingleTrackDynamicsParams::default()
        })
        .unwrap();
        let serial = run(&model, None);
        for threads in [1, 2, 4] {
            assert_eq!(
                run(&model, Some(threads)),
                serial,
                "{backend} on {threads} threads"
            );
        }
        if backend == SingleTrackBackend::Rk4 {
            assert_eq!(serial, PINNED_RK4, "pinned hash: got {serial:#x}");
        }
    }
}
