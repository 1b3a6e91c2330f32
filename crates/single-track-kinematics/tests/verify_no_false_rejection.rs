//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range, on its limits too) with random actions (clipped, so every
//! limit is touched), over random intervals, sub-steps, backends and ranges, are all accepted;
//! most of them by a reproducing inferred action (the rest passed the bounds with a speed limit
//! touched inside the interval, where a failed solve proves nothing).

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{
    Noise, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted, exact};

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
    let delta_t = match rng.below(3) {
        0 => None,
        1 => Some(i64::from(rng.pick(&[1, 3, 5, 10]))),
        _ => Some(i64::from(1 + rng.below(80))),
    };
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
    let interval = match rng.below(4) {
        0 => rng.pick(&[100, 33, 9, 50, 4, 1]),
        _ => 1 + rng.below(400),
    };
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
    Draw {
        start,
        action: VehicleAction::new(a, d),
        interval,
        rates_recorded: true,
    }
}

#[test]
fn ten_thousand_own_transitions_are_accepted() {
    let cases = Cases {
        seed: 0x5EED_0005,
        count: 10_000,
        levels: &[Noise::NONE],
        perturb: exact,
    };
    assert_noisy_own_transitions_accepted(cases, model, draw, 1, 9_500);
}
