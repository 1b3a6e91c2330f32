//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range; with and without carried yaw rate, slip angle and wheel
//! speeds; launch from rest, low speeds, high speeds) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps and backends, all pass the necessary
//! conditions (which are the verdict); the full verdict with the search for a reproducing
//! action (costly with this model) runs on every 25th and reproduces most of them.

use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::RangeSpec::{Pair, Unbounded};
use kinetics2d_state::{PhysicsModel, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::models::{BACKENDS, single_track};
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted};
use kinetics2d_testkit::verify::{random_delta_t, random_interval, start_at};

/// The BMW 320i with its own steering range, a random sub-step of up to 20 ms, a speed range of
/// three and an accel range of two, RK4 or Euler.
fn model(rng: &mut Rng) -> SingleTrackDrift {
    let delta_t = random_delta_t(rng, 20);
    let speed = rng.pick(&[Pair(0.0, 45.0), Pair(0.0, 20.0), Unbounded]);
    let accel = rng.pick(&[Pair(-11.5, 11.5), Pair(-8.0, 3.0)]);
    let p = SingleTrackDriftParams::bmw_320i();
    single_track(
        p,
        [p.steer_range, speed, accel],
        rng.pick(&BACKENDS),
        delta_t,
    )
}

fn draw(rng: &mut Rng, m: &SingleTrackDrift) -> Draw<VehicleAction> {
    let interval = random_interval(rng, 100);
    let v_hi = m.limits().speed.map_or(45.0, kinetics2d_state::Bounds::max);
    let v0 = match rng.below(6) {
        0 => 0.0,
        1 => rng.uniform(0.0, 1.0),
        2 => v_hi,
        _ => rng.uniform(0.0, v_hi),
    };
    let (a_lo, a_hi) = ends(m.limits().accel, (-11.5, 11.5));
    let a = rng.uniform(a_lo * 1.5, a_hi * 1.5);
    let d = rng.uniform(-1.3, 1.3);
    let mut start = start_at(rng, &[0, 1_000, -40], v0);
    if rng.chance(0.5) {
        let roll = v0 / m.params().radius;
        start = start
            .with_yaw_rate(rng.uniform(-1.0, 1.0))
            .with_slip_angle(rng.uniform(-0.2, 0.2))
            .with_wheel_speeds(roll * rng.uniform(0.8, 1.2), roll * rng.uniform(0.8, 1.2));
    }
    Draw::new(start, VehicleAction::new(a, d), interval)
}

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let cases = Cases::exact(0x5EED_0007, 10_000);
    assert_noisy_own_transitions_accepted(cases, model, draw, 25, 300);
}
