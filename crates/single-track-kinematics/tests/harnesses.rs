//! The test kit's harnesses on the kinematic model: the batch step equals the scalar step bit
//! for bit (random batches of cruising, braking-to-stop, top-speed, reversing, standing,
//! low-speed and out-of-range agents) and refuses bad columns; the parallel batch equals the
//! serial one on 1 to 4 threads, its result pinned; the model's own random trajectories are
//! accepted by `verify_states`.

use kinetics2d_single_track_kinematics::{
    PhysicsModel, RangeSpec, SingleTrackBackend, SingleTrackKinematics,
    SingleTrackKinematicsParams, SingleTrackParams as _, State, VehicleAction,
};
use kinetics2d_testkit::{Rng, batch, verify};
use rstest::rstest;

/// The kinematic agents: cruising, braking to a stop, riding the top speed, reversing,
/// standing, low-speed and out-of-range starts.
fn agent(i: usize, rng: &mut Rng) -> (State, VehicleAction) {
    let (speed, accel) = match i % 6 {
        0 => (rng.uniform(0.0, 30.0), rng.uniform(-3.0, 3.0)),
        1 => (rng.uniform(0.0, 0.5), rng.uniform(-12.0, -1.0)),
        2 => (rng.uniform(29.0, 30.0), rng.uniform(1.0, 12.0)),
        3 => (rng.uniform(-14.0, 0.0), rng.uniform(-5.0, 5.0)),
        4 => (0.0, if rng.chance(0.5) { 0.0 } else { -4.0 }),
        _ => (rng.uniform(-40.0, 60.0), rng.uniform(-20.0, 20.0)),
    };
    let (x, y) = (rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
    let start = State::new(0, x, y, rng.uniform(-20.0, 20.0), speed);
    (start, VehicleAction::new(accel, rng.uniform(-1.2, 1.2)))
}

/// `base` with the ranges `[steer, speed, accel]`, `backend` and `delta_t`.
fn model(
    p: SingleTrackKinematicsParams,
    ranges: [RangeSpec; 3],
    backend: SingleTrackBackend,
    delta_t: Option<i64>,
) -> SingleTrackKinematics {
    SingleTrackKinematics::new(p.with_ranges(ranges).with_integration(backend, delta_t)).unwrap()
}

/// The batch cases' model: the BMW 320i, steer ±0.9 rad, accel [−10, 8] m/s².
fn batch_model(
    speed: RangeSpec,
    backend: SingleTrackBackend,
    delta_t: Option<i64>,
) -> SingleTrackKinematics {
    let ranges = [
        RangeSpec::Pair(-0.9, 0.9),
        speed,
        RangeSpec::Pair(-10.0, 8.0),
    ];
    model(
        SingleTrackKinematicsParams::bmw_320i(),
        ranges,
        backend,
        delta_t,
    )
}

#[rstest]
#[case::rk4_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_unbounded(RangeSpec::Unbounded, SingleTrackBackend::Rk4, None, 100)]
#[case::rk4_remainder(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(7), 33)]
#[case::rk4_large_substeps(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, Some(50), 100)]
#[case::rk4_long_interval(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Rk4, None, 1000)]
#[case::euler_bounded(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Euler, None, 100)]
#[case::euler_large_substep(RangeSpec::Unbounded, SingleTrackBackend::Euler, Some(100), 100)]
#[case::euler_reversing(RangeSpec::Pair(-13.9, 30.0), SingleTrackBackend::Euler, Some(3), 50)]
fn batch_equals_scalar_bit_for_bit(
    #[case] speed_range: RangeSpec,
    #[case] backend: SingleTrackBackend,
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
) {
    batch::assert_matches_scalar(
        &batch_model(speed_range, backend, delta_t),
        Some(interval),
        agent,
    );
}

/// tactics2d 0.1.9's grip limit (μ = 0.85: the yaw rate of the faster, harder-steered agents is
/// capped inside the step, so their lanes take the reference sub-step): still bit for bit.
#[rstest]
fn batch_with_a_grip_limit_equals_scalar_bit_for_bit(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let ranges = [
        RangeSpec::Pair(-0.9, 0.9),
        RangeSpec::Pair(-13.9, 30.0),
        RangeSpec::Pair(-10.0, 8.0),
    ];
    let p = SingleTrackKinematicsParams {
        mu: Some(0.85),
        ..SingleTrackKinematicsParams::bmw_320i()
    };
    batch::assert_matches_scalar(&model(p, ranges, backend, None), Some(100), agent);
}

#[test]
fn bad_batch_input_is_refused() {
    let m = batch_model(RangeSpec::Pair(0.0, 30.0), SingleTrackBackend::Rk4, None);
    batch::assert_refuses_bad_input(&m, agent);
    let bad = [("steer", 71, f64::NAN), ("speed", 80, f64::INFINITY)];
    batch::assert_refused(&m, &batch::agents(100, agent), &bad, (71, "steer"));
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

/// Steer ±0.5 rad, speed [−5, 30] m/s, the default lf = lr = 1.4 m.
#[cfg(feature = "parallel")]
#[rstest]
fn parallel_equals_serial_on_any_thread_count_and_is_pinned(
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    use kinetics2d_single_track_kinematics::BatchStep as _;
    let ranges = [
        RangeSpec::Pair(-0.5, 0.5),
        RangeSpec::Pair(-5.0, 30.0),
        RangeSpec::Unbounded,
    ];
    let m = model(
        SingleTrackKinematicsParams::default(),
        ranges,
        backend,
        None,
    );
    let file = kinetics2d_testkit::data!("pinned").join(format!("parallel_{backend}.txt"));
    kinetics2d_testkit::parallel::assert_pinned(&m, &pinned_run(), file, |m, b, a| {
        m.step_batch_par(b, a, None)
    });
}

/// The model's own trajectories (40 of 25 steps per case) are accepted whole.
#[rstest]
#[case::reference([RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(0.0, 30.0), RangeSpec::Pair(-8.0, 3.0)])]
#[case::reversing_min_accel([RangeSpec::Pair(-1.066, 1.066), RangeSpec::Pair(-13.9, 50.8), RangeSpec::Pair(1.0, 3.0)])]
#[case::unbounded([RangeSpec::Unbounded; 3])]
fn own_trajectories_are_accepted(
    #[case] ranges: [RangeSpec; 3],
    #[values(SingleTrackBackend::Rk4, SingleTrackBackend::Euler)] backend: SingleTrackBackend,
) {
    let m = model(
        SingleTrackKinematicsParams::bmw_320i(),
        ranges,
        backend,
        None,
    );
    verify::assert_own_trajectories_accepted(&m, 40, 25, 0x5EED_0015);
}
