//! The batch step against the scalar step: bit-for-bit equal for every agent, on random
//! batches with limit-touching, stopped and out-of-range agents, for both backends.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_point_mass::BatchStep as _;
use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassBatch, PointMassParams};
use kinetics2d_state::{DVec2, Error, PhysicsModel, RangeSpec, State};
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

/// Columns `x, y, vx, vy, heading, ax, ay` of `n` agents.
fn agents(n: usize, seed: u64) -> [Vec<f64>; 7] {
    let mut rng = Rng(seed);
    let mut cols: [Vec<f64>; 7] = Default::default();
    for i in 0..n {
        let (v, a) = match i % 4 {
            0 => (rng.range(0.0, 2.0), rng.range(0.0, 3.0)),
            1 => (rng.range(0.0, 0.3), rng.range(2.0, 6.0)),
            2 => (0.0, if rng.next() < 0.5 { 0.0 } else { 1.0 }),
            _ => (rng.range(0.0, 6.0), rng.range(0.0, 8.0)),
        };
        let (dv, da) = (rng.range(-4.0, 4.0), rng.range(-4.0, 4.0));
        let row = [
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
            v * dv.cos(),
            v * dv.sin(),
            rng.range(-7.0, 7.0),
            a * da.cos(),
            a * da.sin(),
        ];
        for (c, x) in cols.iter_mut().zip(row) {
            c.push(x);
        }
    }
    cols
}

#[rstest]
#[case::newton_bounded(PointMassBackend::Newton, RangeSpec::Pair(0.5, 3.0), None)]
#[case::newton_unbounded(PointMassBackend::Newton, RangeSpec::Unbounded, None)]
#[case::euler_bounded(PointMassBackend::Euler, RangeSpec::Pair(0.5, 3.0), None)]
#[case::euler_capped(PointMassBackend::Euler, RangeSpec::Scalar(2.0), Some(7))]
fn batch_equals_scalar_bit_for_bit(
    #[case] backend: PointMassBackend,
    #[case] speed_range: RangeSpec,
    #[case] delta_t: Option<i64>,
) {
    let model = PointMass::new(PointMassParams {
        speed_range,
        accel_range: RangeSpec::Scalar(4.0),
        delta_t,
        backend,
        ..PointMassParams::default()
    })
    .unwrap();
    let n = 150;
    let [mut x, mut y, mut vx, mut vy, mut heading, ax, ay] = agents(n, 17);
    let before: Vec<State> = (0..n)
        .map(|i| {
            let mut s =
                State::new(0, x[i], y[i], heading[i], 0.0).with_velocity(DVec2::new(vx[i], vy[i]));
            s.heading = heading[i];
            s
        })
        .collect();
    for _ in 0..3 {
        let mut batch = PointMassBatch::new([&mut x, &mut y, &mut vx, &mut vy, &mut heading]);
        model
            .step_batch(&mut batch, ActionColumns::new(&ax, &ay), Some(90))
            .unwrap();
    }
    for (i, start) in before.iter().enumerate() {
        let mut s = *start;
        for _ in 0..3 {
            s = model
                .step(&s, DVec2::new(ax[i], ay[i]), Some(90))
                .unwrap()
                .state;
        }
        let got = [x[i], y[i], vx[i], vy[i], heading[i]].map(f64::to_bits);
        let want = [
            s.position.x,
            s.position.y,
            s.velocity.x,
            s.velocity.y,
            s.heading,
        ]
        .map(f64::to_bits);
        assert_eq!(got, want, "agent {i}");
    }
}

#[test]
fn bad_agent_is_named_and_nothing_moves() {
    let model = PointMass::new(PointMassParams::default()).unwrap();
    let [mut x, mut y, mut vx, mut vy, mut heading, mut ax, ay] = agents(20, 1);
    ax[12] = f64::INFINITY;
    let copy = (x.clone(), vx.clone());
    let mut batch = PointMassBatch::new([&mut x, &mut y, &mut vx, &mut vy, &mut heading]);
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&ax, &ay), None)
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "agent 12: ax must be a finite number, got inf"
    );
    assert_eq!(
        model.step_batch(&mut batch, ActionColumns::new(&ax, &ay[..3]), None),
        Err(Error::BatchLength {
            field: "ay",
            expected: 20,
            got: 3
        })
    );
    assert!(!batch.is_empty());
    assert_eq!((x, vx), copy);
}
