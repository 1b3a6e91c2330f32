//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range; with and without carried yaw rate, slip angle and wheel
//! speeds; launch from rest, low speeds, high speeds) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps and backends, all pass the necessary
//! conditions (which are the verdict); the full verdict with the search for a reproducing
//! action (costly with this model) runs on every 25th and reproduces most of them.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::{Decision, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_verify::Verifier;

/// `SplitMix64`: a tiny seeded generator, so that the 10 000 cases are the same on every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in `[lo, hi)`.
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        #[allow(clippy::cast_precision_loss)]
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        #[allow(clippy::cast_possible_truncation)]
        let i = (self.next() % items.len() as u64) as usize;
        items[i]
    }
    fn below(&mut self, n: u32) -> u32 {
        #[allow(clippy::cast_possible_truncation)]
        let v = (self.next() % u64::from(n)) as u32;
        v
    }
}

const SPEED: [RangeSpec; 3] = [
    RangeSpec::Pair(0.0, 45.0),
    RangeSpec::Pair(0.0, 20.0),
    RangeSpec::Unbounded,
];
const ACCEL: [RangeSpec; 2] = [RangeSpec::Pair(-11.5, 11.5), RangeSpec::Pair(-8.0, 3.0)];

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let mut rng = Rng(0x5EED_0007);
    let mut reproduced = 0;
    for case in 0..10_000 {
        let interval = match rng.below(4) {
            0 => rng.pick(&[100, 33, 9, 50, 4, 1]),
            _ => 1 + rng.below(100),
        };
        let delta_t = match rng.below(3) {
            0 => None,
            1 => Some(i64::from(rng.pick(&[1, 3, 5, 10]))),
            _ => Some(i64::from(1 + rng.below(20))),
        };
        let m = SingleTrackDrift::new(SingleTrackDriftParams {
            speed_range: rng.pick(&SPEED),
            accel_range: rng.pick(&ACCEL),
            delta_t,
            backend: rng.pick(&[SingleTrackBackend::Rk4, SingleTrackBackend::Euler]),
            ..SingleTrackDriftParams::bmw_320i()
        })
        .unwrap();
        let v_hi = m.limits().speed.map_or(45.0, kinetics2d_state::Bounds::max);
        let v0 = match rng.below(6) {
            0 => 0.0,
            1 => rng.uniform(0.0, 1.0),
            2 => v_hi,
            _ => rng.uniform(0.0, v_hi),
        };
        let (a_lo, a_hi) = m
            .limits()
            .accel
            .map_or((-11.5, 11.5), |r| (r.min(), r.max()));
        let a = rng.uniform(a_lo * 1.5, a_hi * 1.5);
        let d = rng.uniform(-1.3, 1.3);
        let mut start = State::new(
            rng.pick(&[0, 1_000, -40]),
            rng.uniform(-1e4, 1e4),
            rng.uniform(-1e4, 1e4),
            rng.uniform(-10.0, 10.0),
            v0,
        );
        if rng.below(2) == 0 {
            let roll = v0 / m.params().radius;
            start = start
                .with_yaw_rate(rng.uniform(-1.0, 1.0))
                .with_slip_angle(rng.uniform(-0.2, 0.2))
                .with_wheel_speeds(roll * rng.uniform(0.8, 1.2), roll * rng.uniform(0.8, 1.2));
        }
        let next = m
            .step(&start, VehicleAction::new(a, d), Some(interval))
            .unwrap()
            .state;
        let mut out = Vec::new();
        m.check_bounds(&next, &start, interval, &mut out).unwrap();
        assert!(
            out.is_empty(),
            "case {case}: {:?}\nstart {start:?}\naction ({a}, {d}) over {interval} ms\n{out:?}",
            m.params()
        );
        if case % 25 == 0 {
            let t = m.check_transition(&next, &start, None).unwrap();
            assert!(t.valid, "case {case}: {t:?}");
            if t.decided_by == Decision::Reproduced {
                reproduced += 1;
            }
            assert!(m.verify_state(&next, &start, Some(interval)).unwrap());
        }
    }
    eprintln!("reproduced {reproduced}");
    assert!(reproduced > 300, "{reproduced} of 400");
}
