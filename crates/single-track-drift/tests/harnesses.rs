//! The test kit's harnesses on the drift model: the batch step equals the scalar step bit for
//! bit (cruising, launching from rest, braking to a stop, fast, out-of-range speeds, wheels
//! spinning or locking against the road) and refuses bad columns; the parallel batch equals
//! the serial one on 1 to 4 threads, its result pinned; the model's own random trajectories
//! are accepted by `verify_states`.

use kinetics2d_single_track_drift::{
    RangeSpec, SingleTrackBackend, SingleTrackDrift, SingleTrackDriftParams, State, VehicleAction,
};
use kinetics2d_testkit::models::single_track;
use kinetics2d_testkit::{Rng, batch};
use rstest::rstest;

/// The drift agents: cruising, launching from rest, braking to a stop, fast, and out-of-range
/// speeds, their wheels within 10 % of rolling (the wheel radius is 0.344 m).
fn agent(i: usize, rng: &mut Rng) -> (State, VehicleAction) {
    let (speed, accel) = match i % 5 {
        0 => (rng.uniform(2.0, 14.0), rng.uniform(-2.0, 2.0)),
        1 => (0.0, 2.5),
        2 => (0.4, -6.0),
        3 => (25.0, 1.0),
        _ => (rng.uniform(-60.0, 60.0), rng.uniform(-8.0, 8.0)),
    };
    let roll = speed.abs() / 0.344;
    let (x, y) = (rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
    let start = State::new(0, x, y, rng.uniform(-3.0, 3.0), speed)
        .with_yaw_rate(rng.uniform(-0.3, 0.3))
        .with_slip_angle(rng.uniform(-0.05, 0.05))
        .with_wheel_speeds(roll * rng.uniform(0.95, 1.05), roll * rng.uniform(0.9, 1.1));
    (start, VehicleAction::new(accel, rng.uniform(-0.4, 0.4)))
}

/// The BMW 320i with its own ranges (steer ±1.066 rad, speed [−13.9, 50.8] m/s, accel ±11.5
/// m/s²).
fn bmw_320i(backend: SingleTrackBackend, delta_t: Option<i64>) -> SingleTrackDrift {
    let p = SingleTrackDriftParams::bmw_320i();
    let ranges = [p.steer_range, p.speed_range, p.accel_range];
    single_track(p, ranges, backend, delta_t)
}

#[rstest]
#[case::rk4(SingleTrackBackend::Rk4, None, 100)]
#[case::euler(SingleTrackBackend::Euler, None, 100)]
#[case::rk4_remainder(SingleTrackBackend::Rk4, Some(7), 33)]
fn batch_equals_scalar_bit_for_bit(
    #[case] backend: SingleTrackBackend,
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
) {
    batch::assert_matches_scalar(&bmw_320i(backend, delta_t), Some(interval), agent);
}

#[test]
fn bad_batch_input_is_refused() {
    let m = bmw_320i(SingleTrackBackend::Rk4, None);
    let bad = [("omega_rear", 6, f64::NAN)];
    batch::assert_refuses_bad_columns(&m, agent, 10, &bad, (6, "omega_rear"));
}

/// The pinned parallel runs: three steps of 160 agents (ten chunks of a parallel drift batch),
/// the eight state columns and `[accel, steer]` from kinetics2d-math's sin and cos (not
/// libm's, so that the pins are portable).
#[cfg(feature = "parallel")]
fn pinned_run() -> kinetics2d_testkit::parallel::Run<8> {
    use kinetics2d_math::{cos, sin};
    let agent = |i| {
        let t = f64::from(i);
        let s = sin(t * 0.3).abs();
        let state = [t, 0.0, t * 0.01, s * 20.0, 0.0, 0.0, s * 60.0, s * 65.0];
        (state, [cos(t * 1.7) * 3.0, sin(t * 0.7) * 0.3])
    };
    kinetics2d_testkit::parallel::Run::from_fn(160, agent, 3, &[1, 80, 159])
}

kinetics2d_testkit::parallel_pinned_test! {
    /// The BMW 320i.
    backends: SingleTrackBackend = [SingleTrackBackend::Rk4, SingleTrackBackend::Euler];
    model: |backend| bmw_320i(backend, None);
    run: pinned_run();
}

kinetics2d_testkit::own_trajectories_test! {
    /// The model's own trajectories (20 of 20 steps per case, from rolling wheels, then carrying
    /// yaw rate, slip angle and wheel speeds) are accepted whole.
    cases: {
        #[case::fast([RangeSpec::Scalar(1.066), RangeSpec::Pair(0.0, 45.0), RangeSpec::Scalar(11.5)])]
        #[case::slow_and_soft([RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(0.0, 20.0), RangeSpec::Pair(-8.0, 3.0)])]
    }
    single_track: SingleTrackDrift = SingleTrackDriftParams::bmw_320i();
    count: 20, steps: 20, seed: 0x5EED_0017;
}
