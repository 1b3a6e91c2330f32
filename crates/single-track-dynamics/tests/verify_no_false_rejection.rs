//! No false rejection: 10 000 transitions the model itself produces, from random states of the
//! model (speeds inside the range; with and without carried yaw rate and slip angle, low speeds
//! and reversing included) with random actions (clipped, so every limit is touched), over random
//! intervals, sub-steps and backends, are all accepted, nearly all reproduced by the search.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::noise::{Cases, Draw, assert_noisy_own_transitions_accepted};
use kinetics2d_testkit::verify::{random_delta_t, random_interval, start_at};

fn model(rng: &mut Rng) -> SingleTrackDynamics {
    let speed_range = rng.pick(&[
        RangeSpec::Pair(0.0, 45.0),
        RangeSpec::Pair(-5.0, 30.0),
        RangeSpec::Unbounded,
    ]);
    let accel_range = rng.pick(&[
        RangeSpec::Pair(-8.0, 3.0),
        RangeSpec::Pair(1.0, 3.0),
        RangeSpec::Unbounded,
    ]);
    let delta_t = random_delta_t(rng, 40);
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.6, 0.6),
        speed_range,
        accel_range,
        delta_t,
        backend: rng.pick(&[SingleTrackBackend::Rk4, SingleTrackBackend::Euler]),
        ..SingleTrackDynamicsParams::bmw_320i()
    })
    .unwrap()
}

fn draw(rng: &mut Rng, m: &SingleTrackDynamics) -> Draw<VehicleAction> {
    let interval = random_interval(rng, 300);
    let (v_lo, v_hi) = ends(m.limits().speed, (-5.0, 45.0));
    let v0 = match rng.below(8) {
        0 => 0.0,
        1 => v_hi,
        2 => rng.uniform(0.0, 1.5).clamp(v_lo, v_hi),
        _ => rng.uniform(v_lo, v_hi),
    };
    let (a_lo, a_hi) = ends(m.limits().accel, (-15.0, 15.0));
    let a = match rng.below(8) {
        0 => 0.0,
        _ => rng.uniform(a_lo * 1.5 - 1.0, a_hi * 1.5 + 1.0),
    };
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
