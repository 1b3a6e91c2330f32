//! The batch step against the scalar step: bit-for-bit equal for every agent, on random
//! batches with limit-touching, stopped, low-speed and reversing agents, for both backends.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::BatchStep as _;
use kinetics2d_single_track_kinematics::{
    KinematicBatch, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{Error, PhysicsModel, RangeSpec, State, VehicleAction};
use rstest::rstest;

/// A deterministic xorshift64* stream of uniform numbers in `[0, 1)`.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// Columns of `n` agents: a mix of cruising, braking to a stop, riding the top speed,
/// reversing, standing, low-speed and out-of-range starts.
fn agents(n: usize, seed: u64) -> [Vec<f64>; 6] {
    let mut rng = Rng(seed);
    let mut cols: [Vec<f64>; 6] = Default::default();
    for i in 0..n {
        let (speed, accel) = match i % 6 {
            0 => (rng.range(0.0, 30.0), rng.range(-3.0, 3.0)),
            1 => (rng.range(0.0, 0.5), rng.range(-12.0, -1.0)),
            2 => (rng.range(29.0, 30.0), rng.range(1.0, 12.0)),
            3 => (rng.range(-14.0, 0.0), rng.range(-5.0, 5.0)),
            4 => (0.0, if rng.next() < 0.5 { 0.0 } else { -4.0 }),
            _ => (rng.range(-40.0, 60.0), rng.range(-20.0, 20.0)),
        };
        let row = [
            rng.range(-100.0, 100.0),
            rng.range(-100.0, 100.0),
            rng.range(-20.0, 20.0),
            speed,
            accel,
            rng.range(-1.2, 1.2),
        ];
        for (c, v) in cols.iter_mut().zip(row) {
            c.push(v);
        }
    }
    cols
}

fn model(
    speed_range: RangeSpec,
    backend: SingleTrackBackend,
    delta_t: Option<i64>,
) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.9, 0.9),
        speed_range,
        accel_range: RangeSpec::Pair(-10.0, 8.0),
        delta_t,
        backend,
        ..SingleTrackKinematicsParams::bmw_320i()
    })
    .unwrap()
}

#[rstest]
#[case::rk4_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_unbounded(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_remainder(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(7), 33)]
#[case::rk4_large_substeps(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(50), 100)]
#[case::rk4_long_interval(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 1000)]
#[case::euler_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Euler, None, 100)]
#[case::euler_large_substep(RangeSpec::Unbounded, SingleTrackBackend::Euler, Some(100), 100)]
#[case::euler_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Euler, Some(3), 50)]
fn batch_equals_scalar_bit_for_bit(
    #[case] speed_range: RangeSpec,
    #[case] backend: SingleTrackBackend,
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
) {
    let model = model(speed_range, backend, delta_t);
    // 1, a partial block, several blocks and a ragged end.
    for n in [1, 63, 64, 200] {
        let [mut x, mut y, mut heading, mut speed, accel, steer] = agents(n, 7 + n as u64);
        let before: Vec<State> = (0..n)
            .map(|i| State::new(0, x[i], y[i], heading[i], speed[i]))
            .collect();
        for _ in 0..3 {
            let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
            model
                .step_batch(
                    &mut batch,
                    ActionColumns::new(&accel, &steer),
                    Some(interval),
                )
                .unwrap();
        }
        for (i, start) in before.iter().enumerate() {
            let mut s = *start;
            for _ in 0..3 {
                s = model
                    .step(&s, VehicleAction::new(accel[i], steer[i]), Some(interval))
                    .unwrap()
                    .state;
            }
            let got = [x[i], y[i], heading[i], speed[i]].map(f64::to_bits);
            let want = [s.position.x, s.position.y, s.heading, s.speed].map(f64::to_bits);
            assert_eq!(got, want, "agent {i} of {n}");
        }
    }
}

#[test]
fn bad_agent_is_named_and_nothing_moves() {
    let model = model(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None);
    let [mut x, mut y, mut heading, mut speed, accel, mut steer] = agents(100, 3);
    steer[71] = f64::NAN;
    speed[80] = f64::INFINITY;
    let copy = (x.clone(), y.clone(), heading.clone(), speed.clone());
    let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
        .unwrap_err();
    assert!(
        matches!(&err, Error::Agent { index: 71, source } if matches!(**source, Error::NonFinite { field: "steer", .. })),
        "{err}"
    );
    assert_eq!(
        err.to_string(),
        "agent 71: steer must be a finite number, got NaN"
    );
    assert_eq!((x, y, heading, speed), copy);
}

#[test]
fn mismatched_columns_and_zero_interval_are_refused() {
    let model = model(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None);
    let [mut x, mut y, mut heading, mut speed, accel, steer] = agents(10, 5);
    let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel[..9], &steer), None)
        .unwrap_err();
    assert_eq!(
        err,
        Error::BatchLength {
            field: "accel",
            expected: 10,
            got: 9
        }
    );
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel, &steer), Some(0))
        .unwrap_err();
    assert!(matches!(err, Error::InvalidMilliseconds { .. }));
    // An empty batch is a no-op.
    let mut empty = KinematicBatch::new([&mut [], &mut [], &mut [], &mut []]);
    assert!(empty.is_empty());
    assert_eq!(
        model.step_batch(&mut empty, ActionColumns::new(&[], &[]), None),
        Ok(())
    );
}

#[test]
fn overflow_names_the_agent() {
    let model = model(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None);
    let (mut x, mut y, mut heading, mut speed) = (
        vec![0.0, 0.0],
        vec![0.0, 0.0],
        vec![0.0, 0.0],
        vec![1.0, 1e308],
    );
    let (accel, steer) = ([0.0, 1e308], [0.0, 0.0]);
    let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
        .unwrap_err();
    let scalar = model
        .step(
            &State::new(0, 0.0, 0.0, 0.0, 1e308),
            VehicleAction::new(1e308, 0.0),
            None,
        )
        .unwrap_err();
    assert!(matches!(err, Error::Agent { index: 1, source } if *source == scalar));
}
