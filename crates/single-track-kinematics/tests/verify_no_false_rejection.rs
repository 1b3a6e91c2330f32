//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range, on its limits too) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps, backends and ranges, are all accepted;
//! most of them by a reproducing inferred action (the rest passed the bounds with a speed limit
//! touched inside the interval, where a failed solve proves nothing).

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted};
use kinetics2d_testkit::verify::{random_delta_t, random_interval, start_at};

fn model(rng: &mut Rng) -> SingleTrackKinematics {
    let steer_range = rng.pick(&[
        RangeSpec::Pair(-0.5, 0.5),
        RangeSpec::Pair(-1.066, 1.066),
        RangeSpec::Unbounded,
    ]);
    let speed_range = rng.pick(&[
        RangeSpec::Pair(0.0, 30.0),
        RangeSpec::Pair(-5.0, 30.0),
        RangeSpec::Pair(-13.9, 50.8),
        RangeSpec::Unbounded,
    ]);
    let accel_range = rng.pick(&[
        RangeSpec::Pair(-8.0, 3.0),
        RangeSpec::Pair(1.0, 3.0),
        RangeSpec::Unbounded,
    ]);
    let delta_t = random_delta_t(rng, 80);
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range,
        speed_range,
        accel_range,
        interval: 100,
        delta_t,
        backend: rng.pick(&[SingleTrackBackend::Rk4, SingleTrackBackend::Euler]),
        ..SingleTrackKinematicsParams::bmw_320i()
    })
    .unwrap()
}

fn draw(rng: &mut Rng, m: &SingleTrackKinematics) -> Draw<VehicleAction> {
    let interval = random_interval(rng, 400);
    let (v_lo, v_hi) = ends(m.limits().speed, (-20.0, 50.0));
    let v0 = match rng.below(8) {
        0 => 0.0,
        1 => v_hi,
        2 => v_lo,
        _ => rng.uniform(v_lo, v_hi),
    };
    let (a_lo, a_hi) = ends(m.limits().accel, (-15.0, 15.0));
    let a = match rng.below(8) {
        0 => 0.0,
        _ => rng.uniform(a_lo * 1.5 - 1.0, a_hi * 1.5 + 1.0),
    };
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
