//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range, on its limits too) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps, backends and ranges, are all accepted;
//! most of them by a reproducing inferred action (the rest passed the bounds with a speed limit
//! touched inside the interval, where a failed solve proves nothing).

use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::RangeSpec::{self, Pair, Unbounded};
use kinetics2d_state::{PhysicsModel, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::models::{BACKENDS, pick_ranges, single_track};
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted};
use kinetics2d_testkit::verify::{
    random_accel, random_delta_t, random_interval, random_speed, start_at,
};

/// The steer, speed and accel ranges the random models draw from.
const RANGES: [&[RangeSpec]; 3] = [
    &[Pair(-0.5, 0.5), Pair(-1.066, 1.066), Unbounded],
    &[
        Pair(0.0, 30.0),
        Pair(-5.0, 30.0),
        Pair(-13.9, 50.8),
        Unbounded,
    ],
    &[Pair(-8.0, 3.0), Pair(1.0, 3.0), Unbounded],
];

/// The BMW 320i (interval 100 ms) with ranges of [`RANGES`], a random sub-step of up to 80 ms,
/// RK4 or Euler.
fn model(rng: &mut Rng) -> SingleTrackKinematics {
    let ranges = pick_ranges(rng, RANGES);
    let delta_t = random_delta_t(rng, 80);
    let p = SingleTrackKinematicsParams {
        interval: 100,
        ..SingleTrackKinematicsParams::bmw_320i()
    };
    single_track(p, ranges, rng.pick(&BACKENDS), delta_t)
}

fn draw(rng: &mut Rng, m: &SingleTrackKinematics) -> Draw<VehicleAction> {
    let interval = random_interval(rng, 400);
    // At rest or on either end (three times in eight), or any.
    let v0 = random_speed(
        rng,
        ends(m.limits().speed, (-20.0, 50.0)),
        [|_, _, _| 0.0, |_, _, hi| hi, |_, lo, _| lo],
    );
    let a = random_accel(rng, ends(m.limits().accel, (-15.0, 15.0)));
    let d = match rng.below(8) {
        0 => 0.0,
        _ => rng.uniform(-1.6, 1.6),
    };
    let start = start_at(rng, &[0, 1_000, -40, 1_700_000_000_000], v0);
    Draw::new(start, VehicleAction::new(a, d), interval)
}

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let cases = Cases::exact(0x5EED_0005, 10_000);
    assert_noisy_own_transitions_accepted(cases, model, draw, 1, 9_500);
}
