//! The test kit's harnesses on the point mass: the batch step equals the scalar step bit for
//! bit (random batches with limit-touching, stopped and out-of-range agents) and refuses bad
//! columns; the parallel batch equals the serial one on 1 to 4 threads, its result pinned; the
//! model's own random trajectories are accepted by `verify_states`.

use kinetics2d_point_mass::{
    DVec2, PhysicsModel, PointMass, PointMassBackend, PointMassParams, RangeSpec, State,
};
use kinetics2d_testkit::{Rng, batch};
use rstest::rstest;

/// The point-mass agents: walking, slow and accelerating hard, standing, and fast (beyond
/// the speed and acceleration limits).
fn agent(i: usize, rng: &mut Rng) -> (State, DVec2) {
    let (v, a) = match i % 4 {
        0 => (rng.uniform(0.0, 2.0), rng.uniform(0.0, 3.0)),
        1 => (rng.uniform(0.0, 0.3), rng.uniform(2.0, 6.0)),
        2 => (0.0, if rng.chance(0.5) { 0.0 } else { 1.0 }),
        _ => (rng.uniform(0.0, 6.0), rng.uniform(0.0, 8.0)),
    };
    let (dv, da) = (rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0));
    let (x, y) = (rng.uniform(-50.0, 50.0), rng.uniform(-50.0, 50.0));
    let start = State::new(0, x, y, rng.uniform(-7.0, 7.0), 0.0)
        .with_velocity(DVec2::new(v * dv.cos(), v * dv.sin()));
    (start, DVec2::new(a * da.cos(), a * da.sin()))
}

/// The point mass with `speed` and `accel` ranges, `backend` and `delta_t`.
fn model(
    [speed, accel]: [RangeSpec; 2],
    backend: PointMassBackend,
    delta_t: Option<i64>,
) -> PointMass {
    let mut p = PointMassParams::default();
    (p.speed_range, p.accel_range, p.backend, p.delta_t) = (speed, accel, backend, delta_t);
    PointMass::new(p).unwrap()
}

#[rstest]
#[case::newton_bounded(PointMassBackend::Newton, RangeSpec::Pair(0.5, 3.0), None)]
#[case::newton_unbounded(PointMassBackend::Newton, RangeSpec::Unbounded, None)]
#[case::euler_bounded(PointMassBackend::Euler, RangeSpec::Pair(0.5, 3.0), None)]
#[case::euler_capped(PointMassBackend::Euler, RangeSpec::Scalar(2.0), Some(7))]
fn batch_equals_scalar_bit_for_bit(
    #[case] backend: PointMassBackend,
    #[case] speed_range: RangeSpec,
    #[case] delta_t: Option<i64>,
) {
    let model = model([speed_range, RangeSpec::Scalar(4.0)], backend, delta_t);
    batch::assert_matches_scalar(&model, Some(90), agent);
}

#[test]
fn bad_batch_input_is_refused() {
    let model = PointMass::new(PointMassParams::default()).unwrap();
    let bad = [("ax", 12, f64::INFINITY)];
    batch::assert_refuses_bad_columns(&model, agent, 20, &bad, (12, "ax"));
}

/// The pinned parallel runs: five steps of 5 000 agents, `[x, y, vx, vy, heading]` and
/// `[ax, ay]` from kinetics2d-math's sin and cos (not libm's, so that the pins are portable).
#[cfg(feature = "parallel")]
fn pinned_run() -> kinetics2d_testkit::parallel::Run<5> {
    use kinetics2d_math::{cos, sin};
    let agent = |i| {
        let t = f64::from(i);
        let (x, y) = (sin(t * 0.3) * 20.0, cos(t * 0.2) * 20.0);
        let (vx, vy, heading) = (sin(t * 0.7) * 2.0, cos(t * 0.5), t * 0.01);
        (
            [x, y, vx, vy, heading],
            [sin(t * 1.1) * 3.0, cos(t * 1.7) * 3.0],
        )
    };
    kinetics2d_testkit::parallel::Run::from_fn(5000, agent, 5, &[1, 6, 2500, 4999])
}

kinetics2d_testkit::parallel_pinned_test! {
    /// Speed [0.3, 2.5] m/s, acceleration norm up to 2 m/s².
    backends: PointMassBackend = [PointMassBackend::Newton, PointMassBackend::Euler];
    model: |backend| model([RangeSpec::Pair(0.3, 2.5), RangeSpec::Scalar(2.0)], backend, None);
    run: pinned_run();
}

kinetics2d_testkit::own_trajectories_test! {
    /// The model's own trajectories (40 of 25 steps per case) are accepted whole.
    cases: [RangeSpec; 2] {
        #[case::pedestrian([RangeSpec::Pair(0.0, 5.0), RangeSpec::Pair(0.0, 2.0)])]
        #[case::minimum_speed([RangeSpec::Pair(0.5, 3.0), RangeSpec::Scalar(4.0)])]
        #[case::unbounded([RangeSpec::Unbounded, RangeSpec::Unbounded])]
    }
    backends: PointMassBackend = [PointMassBackend::Newton, PointMassBackend::Euler];
    model: |ranges, backend| model(ranges, backend, None);
    count: 40, steps: 25, seed: 0x5EED_0014;
}
