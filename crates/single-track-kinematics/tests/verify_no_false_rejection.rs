//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range, on its limits too) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps, backends and ranges, are all accepted;
//! most of them by a reproducing inferred action.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::Verifier as _;
use kinetics2d_single_track_kinematics::{
    Decision, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
// The seeded SplitMix64 generator, so that the 10 000 cases are the same on every run.
use kinetics2d_testkit::Rng;

const STEER: [RangeSpec; 3] = [
    RangeSpec::Pair(-0.5, 0.5),
    RangeSpec::Pair(-1.066, 1.066),
    RangeSpec::Unbounded,
];
const SPEED: [RangeSpec; 4] = [
    RangeSpec::Pair(0.0, 30.0),
    RangeSpec::Pair(-5.0, 30.0),
    RangeSpec::Pair(-13.9, 50.8),
    RangeSpec::Unbounded,
];
const ACCEL: [RangeSpec; 3] = [
    RangeSpec::Pair(-8.0, 3.0),
    RangeSpec::Pair(1.0, 3.0),
    RangeSpec::Unbounded,
];

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let mut rng = Rng(0x5EED_0005);
    let mut by_inference = 0;
    for case in 0..10_000 {
        let steer = rng.pick(&STEER);
        let speed = rng.pick(&SPEED);
        let accel = rng.pick(&ACCEL);
        let interval = match rng.below(4) {
            0 => rng.pick(&[100, 33, 9, 50, 4, 1]),
            _ => 1 + rng.below(400),
        };
        let delta_t = match rng.below(3) {
            0 => None,
            1 => Some(i64::from(rng.pick(&[1, 3, 5, 10]))),
            _ => Some(i64::from(1 + rng.below(80))),
        };
        let backend = rng.pick(&[SingleTrackBackend::Rk4, SingleTrackBackend::Euler]);
        let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
            steer_range: steer,
            speed_range: speed,
            accel_range: accel,
            interval: 100,
            delta_t,
            backend,
            ..SingleTrackKinematicsParams::bmw_320i()
        })
        .unwrap();
        let (v_lo, v_hi) = m
            .limits()
            .speed
            .map_or((-20.0, 50.0), |r| (r.min(), r.max()));
        let v0 = match rng.below(8) {
            0 => 0.0,
            1 => v_hi,
            2 => v_lo,
            _ => rng.uniform(v_lo, v_hi),
        };
        let (a_lo, a_hi) = m
            .limits()
            .accel
            .map_or((-15.0, 15.0), |r| (r.min(), r.max()));
        let a = match rng.below(8) {
            0 => 0.0,
            _ => rng.uniform(a_lo * 1.5 - 1.0, a_hi * 1.5 + 1.0),
        };
        let d = match rng.below(8) {
            0 => 0.0,
            _ => rng.uniform(-1.6, 1.6),
        };
        let start = State::new(
            rng.pick(&[0, 1_000, -40, 1_700_000_000_000]),
            rng.uniform(-1e4, 1e4),
            rng.uniform(-1e4, 1e4),
            rng.uniform(-10.0, 10.0),
            v0,
        );
        let next = m
            .step(&start, VehicleAction::new(a, d), Some(interval))
            .unwrap()
            .state;
        let t = m.check_transition(&next, &start, None).unwrap();
        assert!(
            t.valid,
            "case {case}: {m:?}\nstart {start:?}\naction ({a}, {d}) over {interval} ms\n{t:?}"
        );
        if t.decided_by == Decision::Reproduced {
            by_inference += 1;
        }
        assert!(m.verify_state(&next, &start, Some(interval)).unwrap());
    }
    // The inference reproduces nearly every transition; the rest passed the bounds with a
    // speed limit touched inside the interval, where a failed solve proves nothing.
    assert!(by_inference > 9_500, "{by_inference}");
}
