//! The test kit's harnesses on the kinematic model: the batch step equals the scalar step bit
//! for bit (random batches of cruising, braking-to-stop, top-speed, reversing, standing,
//! low-speed and out-of-range agents) and refuses bad columns; the parallel batch equals the
//! serial one on 1 to 4 threads, its result pinned; the model's own random trajectories are
//! accepted by `verify_states`.

use kinetics2d_single_track_kinematics::{
    RangeSpec, SingleTrackBackend, SingleTrackKinematics, SingleTrackKinematicsParams, State,
    VehicleAction,
};
use kinetics2d_testkit::batch::{single_track_speed_accel, start_within_100_m};
use kinetics2d_testkit::models::single_track;
use kinetics2d_testkit::{Rng, batch};
use rstest::rstest;

/// The kinematic agents: cruising, braking to a stop, riding the top speed, reversing,
/// standing, low-speed and out-of-range starts.
fn agent(i: usize, rng: &mut Rng) -> (State, VehicleAction) {
    let (speed, accel) = single_track_speed_accel(i, rng, 0.0, false);
    let start = start_within_100_m(rng, speed);
    (start, VehicleAction::new(accel, rng.uniform(-1.2, 1.2)))
}

// `batch_model` (the BMW 320i, steer ±0.9 rad, accel [−10, 8] m/s²) and
// the shared batch cases, then this model's own.
kinetics2d_testkit::single_track_batch_tests! {
    model: SingleTrackKinematics = SingleTrackKinematicsParams::bmw_320i(), steer 0.9;
    agent: agent;
    cases: {
        #[case::rk4_large_substeps(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(50), 100)]
        #[case::rk4_long_interval(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 1000)]
        #[case::euler_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Euler, None, 100)]
        #[case::euler_large_substep(RangeSpec::Unbounded, SingleTrackBackend::Euler, Some(100), 100)]
    }
}

/// tactics2d 0.1.9's grip limit (μ = 0.85: the yaw rate of the faster, harder-steered agents is
/// capped inside the step, so their lanes take the reference sub-step): still bit for bit.
#[rstest]
fn batch_with_a_grip_limit_equals_scalar_bit_for_bit(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let p = SingleTrackKinematicsParams {
        mu: Some(0.85),
        ..SingleTrackKinematicsParams::bmw_320i()
    };
    let ranges = [
        RangeSpec::Pair(-0.9, 0.9),
        RangeSpec::Pair(-13.9, 30.0),
        RangeSpec::Pair(-10.0, 8.0),
    ];
    let m: SingleTrackKinematics = single_track(p, ranges, backend, None);
    batch::assert_matches_scalar(&m, Some(100), agent);
}

#[test]
fn bad_batch_input_is_refused() {
    let m = batch_model(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None);
    let bad = [("steer", 71, f64::NAN), ("speed", 80, f64::INFINITY)];
    batch::assert_refuses_bad_columns(&m, agent, 100, &bad, (71, "steer"));
}

#[test]
fn overflow_names_the_agent() {
    let m = batch_model(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None);
    let agents = [
        (
            State::new(0, 0.0, 0.0, 0.0, 1.0),
            VehicleAction::new(0.0, 0.0),
        ),
        (
            State::new(0, 0.0, 0.0, 0.0, 1e308),
            VehicleAction::new(1e308, 0.0),
        ),
    ];
    batch::assert_error_is_scalars(&m, &agents, None);
}

/// The pinned parallel runs: five steps of 5 000 agents
/// ([`kinetics2d_testkit::parallel::single_track_agent`]).
#[cfg(feature = "parallel")]
fn pinned_run() -> kinetics2d_testkit::parallel::Run<4> {
    use kinetics2d_testkit::parallel::{Run, single_track_agent};
    Run::from_fn(5000, single_track_agent, 5, &[1, 6, 2500, 4999])
}

kinetics2d_testkit::parallel_pinned_test! {
    /// Steer ±0.5 rad, speed [−5, 30] m/s, the default lf = lr = 1.4 m.
    single_track: SingleTrackKinematics;
    run: pinned_run();
}

kinetics2d_testkit::own_trajectories_test! {
    /// The model's own trajectories (40 of 25 steps per case) are accepted whole.
    cases: {
        #[case::reference([RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(0.0, 30.0), RangeSpec::Pair(-8.0, 3.0)])]
        #[case::reversing_min_accel([RangeSpec::Pair(-1.066, 1.066), RangeSpec::Pair(-13.9, 50.8), RangeSpec::Pair(1.0, 3.0)])]
        #[case::unbounded([RangeSpec::Unbounded; 3])]
    }
    single_track: SingleTrackKinematics = SingleTrackKinematicsParams::bmw_320i();
    count: 40, steps: 25, seed: 0x5EED_0015;
}
