//! The test kit's harnesses on the dynamic model: the batch step equals the scalar step bit
//! for bit (random batches of limit-touching, stopped, low-speed (blended, stiff), reversing
//! and fast agents, and spinning ones whose angle increments are too large for the rotor) and
//! refuses bad columns; the parallel batch equals the serial one on 1 to 4 threads, its result
//! pinned; the model's own random trajectories are accepted by `verify_states`.

use kinetics2d_single_track_dynamics::{
    RangeSpec, SingleTrackBackend, SingleTrackDynamics, SingleTrackDynamicsParams, State,
    VehicleAction,
};
use kinetics2d_testkit::batch::{single_track_speed_accel, start_within_100_m};
use kinetics2d_testkit::{Rng, batch};

/// The dynamic agents: cruising, braking to a stop, riding the top speed, reversing, walking
/// pace, standing and out-of-range starts; every ninth spins (a yaw rate of hundreds of rad/s,
/// angle increments too large for the rotor: the fast kernel takes the full sines and cosines).
fn agent(i: usize, rng: &mut Rng) -> (State, VehicleAction) {
    let (speed, accel) = single_track_speed_accel(i, rng, 3.0, true);
    let yaw = if i % 9 == 8 {
        rng.uniform(150.0, 400.0).copysign(rng.uniform(-1.0, 1.0))
    } else {
        rng.uniform(-1.0, 1.0)
    };
    let start = start_within_100_m(rng, speed)
        .with_yaw_rate(yaw)
        .with_slip_angle(rng.uniform(-0.2, 0.2));
    (start, VehicleAction::new(accel, rng.uniform(-1.2, 1.2)))
}

// `batch_model` (the BMW 320i, steer ±0.5 rad, accel [−10, 8] m/s²) and
// the shared batch cases, then this model's own.
kinetics2d_testkit::single_track_batch_tests! {
    model: SingleTrackDynamics = SingleTrackDynamicsParams::bmw_320i(), steer 0.5;
    agent: agent;
    cases: {
        #[case::rk4_coarse(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(20), 100)]
        #[case::euler_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Euler, Some(1), 100)]
    }
}

#[test]
fn bad_batch_input_is_refused() {
    let m = batch_model(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None);
    // The yaw rate is checked before the slip angle, as `State::validate` checks them.
    let bad = [
        ("slip_angle", 40, f64::NEG_INFINITY),
        ("yaw_rate", 40, f64::NAN),
    ];
    batch::assert_refuses_bad_columns(&m, agent, 100, &bad, (40, "yaw_rate"));
}

/// The pinned parallel runs: five steps of 5 000 agents, the single-track agents
/// ([`kinetics2d_testkit::parallel::single_track_agent`]) with a yaw rate and a slip angle from
/// kinetics2d-math's sin.
#[cfg(feature = "parallel")]
fn pinned_run() -> kinetics2d_testkit::parallel::Run<6> {
    use kinetics2d_math::sin;
    use kinetics2d_testkit::parallel::{Run, single_track_agent};
    let agent = |i| {
        let ([x, y, heading, speed], action) = single_track_agent(i);
        let t = f64::from(i);
        let (yaw, slip) = (sin(t * 0.21) * 0.3, sin(t * 0.17) * 0.05);
        ([x, y, heading, speed, yaw, slip], action)
    };
    Run::from_fn(5000, agent, 5, &[1, 6, 2500, 4999])
}

kinetics2d_testkit::parallel_pinned_test! {
    /// Steer ±0.5 rad, speed [−5, 30] m/s, the default parameters otherwise.
    single_track: SingleTrackDynamics;
    run: pinned_run();
}

kinetics2d_testkit::own_trajectories_test! {
    /// The model's own trajectories (40 of 25 steps per case, starting without and carrying a yaw
    /// rate and slip angle) are accepted whole.
    cases: {
        #[case::forward([RangeSpec::Pair(-0.6, 0.6), RangeSpec::Pair(0.0, 45.0), RangeSpec::Pair(-8.0, 3.0)])]
        #[case::reversing_min_accel([RangeSpec::Pair(-0.6, 0.6), RangeSpec::Pair(-5.0, 30.0), RangeSpec::Pair(1.0, 3.0)])]
        #[case::unbounded([RangeSpec::Pair(-0.6, 0.6), RangeSpec::Unbounded, RangeSpec::Unbounded])]
    }
    single_track: SingleTrackDynamics = SingleTrackDynamicsParams::bmw_320i();
    count: 40, steps: 25, seed: 0x5EED_0016;
}
