//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range; with and without carried yaw rate and slip angle, low speeds
//! and reversing included) with random actions (clipped, so every limit is touched), over random
//! intervals, sub-steps and backends, are all accepted, nearly all reproduced by the search.

use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::RangeSpec::{Pair, Unbounded};
use kinetics2d_state::{PhysicsModel, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::models::{BACKENDS, single_track};
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted};
use kinetics2d_testkit::verify::{
    random_accel, random_delta_t, random_interval, random_speed, start_at,
};

/// The BMW 320i, steer ±0.6 rad, a speed range of three and an accel range of three, a
/// random sub-step of up to 40 ms, RK4 or Euler.
fn model(rng: &mut Rng) -> SingleTrackDynamics {
    let speed = rng.pick(&[Pair(0.0, 45.0), Pair(-5.0, 30.0), Unbounded]);
    let accel = rng.pick(&[Pair(-8.0, 3.0), Pair(1.0, 3.0), Unbounded]);
    let delta_t = random_delta_t(rng, 40);
    let p = SingleTrackDynamicsParams::bmw_320i();
    single_track(
        p,
        [Pair(-0.6, 0.6), speed, accel],
        rng.pick(&BACKENDS),
        delta_t,
    )
}

fn draw(rng: &mut Rng, m: &SingleTrackDynamics) -> Draw<VehicleAction> {
    let interval = random_interval(rng, 300);
    // At rest, the top speed or below 1.5 m/s (three times in eight), or any.
    let v0 = random_speed(
        rng,
        ends(m.limits().speed, (-5.0, 45.0)),
        [
            |_, _, _| 0.0,
            |_, _, hi| hi,
            |rng, lo, hi| rng.uniform(0.0, 1.5).clamp(lo, hi),
        ],
    );
    let a = random_accel(rng, ends(m.limits().accel, (-15.0, 15.0)));
    let mut start = start_at(rng, &[0, 1_000, -40], v0);
    if rng.chance(0.5) {
        start = start
            .with_yaw_rate(rng.uniform(-1.5, 1.5))
            .with_slip_angle(rng.uniform(-0.2, 0.2));
    }
    Draw::new(
        start,
        VehicleAction::new(a, rng.uniform(-0.9, 0.9)),
        interval,
    )
}

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let cases = Cases::exact(0x5EED_0006, 10_000);
    assert_noisy_own_transitions_accepted(cases, model, draw, 1, 9_000);
}
