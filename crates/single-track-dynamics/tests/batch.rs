//! The batch step against the scalar step: bit-for-bit equal for every agent, on random
//! batches with limit-touching, stopped, low-speed (blended, stiff), reversing and fast
//! agents, and spinning ones whose angle increments are too large for the rotor, for both
//! backends.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::BatchStep as _;
use kinetics2d_single_track_dynamics::{
    DynamicBatch, SingleTrackDynamics, SingleTrackDynamicsParams,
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

/// Columns `x, y, heading, speed, yaw_rate, slip, accel, steer` of `n` agents.
fn agents(n: usize, seed: u64) -> [Vec<f64>; 8] {
    let mut rng = Rng(seed);
    let mut cols: [Vec<f64>; 8] = Default::default();
    for i in 0..n {
        let (speed, accel) = match i % 7 {
            0 => (rng.range(3.0, 30.0), rng.range(-3.0, 3.0)),
            1 => (rng.range(0.0, 0.5), rng.range(-12.0, -1.0)),
            2 => (rng.range(29.0, 30.0), rng.range(1.0, 12.0)),
            3 => (rng.range(-14.0, 0.0), rng.range(-5.0, 5.0)),
            4 => (rng.range(0.05, 2.5), rng.range(-1.0, 1.0)),
            5 => (0.0, if rng.next() < 0.5 { 0.0 } else { -4.0 }),
            _ => (rng.range(-40.0, 60.0), rng.range(-20.0, 20.0)),
        };
        // Every ninth agent spins (a yaw rate of hundreds of rad/s): its angle increments are
        // too large for the rotor, and the fast kernel takes the full sines and cosines.
        let yaw = if i % 9 == 8 {
            rng.range(150.0, 400.0).copysign(rng.range(-1.0, 1.0))
        } else {
            rng.range(-1.0, 1.0)
        };
        let row = [
            rng.range(-100.0, 100.0),
            rng.range(-100.0, 100.0),
            rng.range(-20.0, 20.0),
            speed,
            yaw,
            rng.range(-0.2, 0.2),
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
) -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range,
        accel_range: RangeSpec::Pair(-10.0, 8.0),
        delta_t,
        backend,
        ..SingleTrackDynamicsParams::bmw_320i()
    })
    .unwrap()
}

#[rstest]
#[case::rk4_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_unbounded(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_remainder(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(7), 33)]
#[case::rk4_coarse(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(20), 100)]
#[case::euler_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Euler, Some(1), 100)]
#[case::euler_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Euler, Some(3), 50)]
fn batch_equals_scalar_bit_for_bit(
    #[case] speed_range: RangeSpec,
    #[case] backend: SingleTrackBackend,
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
) {
    let model = model(speed_range, backend, delta_t);
    for n in [1, 63, 64, 200] {
        let [
            mut x,
            mut y,
            mut heading,
            mut speed,
            mut yaw,
            mut slip,
            accel,
            steer,
        ] = agents(n, 11 + n as u64);
        let before: Vec<State> = (0..n)
            .map(|i| {
                State::new(0, x[i], y[i], heading[i], speed[i])
                    .with_yaw_rate(yaw[i])
                    .with_slip_angle(slip[i])
            })
            .collect();
        for _ in 0..3 {
            let mut batch = DynamicBatch::new([
                &mut x,
                &mut y,
                &mut heading,
                &mut speed,
                &mut yaw,
                &mut slip,
            ]);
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
            let got = [x[i], y[i], heading[i], speed[i], yaw[i], slip[i]].map(f64::to_bits);
            let want = [
                s.position.x,
                s.position.y,
                s.heading,
                s.speed,
                s.yaw_rate.unwrap(),
                s.slip_angle.unwrap(),
            ]
            .map(f64::to_bits);
            assert_eq!(got, want, "agent {i} of {n}");
        }
    }
}

#[test]
fn bad_agent_is_named_and_nothing_moves() {
    let model = model(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None);
    let [
        mut x,
        mut y,
        mut heading,
        mut speed,
        mut yaw,
        mut slip,
        accel,
        steer,
    ] = agents(100, 3);
    slip[40] = f64::NEG_INFINITY;
    yaw[40] = f64::NAN;
    let bits =
        |cols: [&Vec<f64>; 6]| cols.map(|c| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    let copy = bits([&x, &y, &heading, &speed, &yaw, &slip]);
    let mut batch = DynamicBatch::new([
        &mut x,
        &mut y,
        &mut heading,
        &mut speed,
        &mut yaw,
        &mut slip,
    ]);
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "agent 40: yaw_rate must be a finite number, got NaN"
    );
    assert_eq!(bits([&x, &y, &heading, &speed, &yaw, &slip]), copy);
    let (mut e, mut one) = ([[0.0; 0]; 5], [0.0]);
    let [e0, e1, e2, e3, e4] = &mut e;
    let mut batch = DynamicBatch::new([e0, e1, e2, &mut one, e3, e4]);
    assert_eq!(
        model.step_batch(&mut batch, ActionColumns::new(&[], &[]), None),
        Err(Error::BatchLength {
            field: "speed",
            expected: 0,
            got: 1
        })
    );
}
