//! Building the models the tests run, for any single-track model (its params implement
//! [`SingleTrackParams`]): given ranges, backend and sub-step ([`single_track`], the batch
//! cases' [`batch_case`], the pinned parallel runs' [`parallel_case`]), ranges and sub-step
//! drawn from lists ([`random_single_track`], [`pick_ranges`]), and the bounded ranges of the
//! tighter-never-accepts-more cases ([`bounded`]).

/// The types the kit's macros name for a single-track model.
#[doc(hidden)]
pub use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_integrate::SingleTrackParams;
use kinetics2d_state::PhysicsModel;
#[doc(hidden)]
pub use kinetics2d_state::RangeSpec;

use crate::Rng;

/// Any single-track model: built from params that implement [`SingleTrackParams`].
pub trait SingleTrackModel: PhysicsModel<Params: SingleTrackParams> {}

impl<M: PhysicsModel<Params: SingleTrackParams>> SingleTrackModel for M {}

/// The model built from `params` with the ranges `[steer, speed, accel]` (rad, m/s, m/s²),
/// `backend` and the requested sub-step `delta_t` (ms).
pub fn single_track<M: SingleTrackModel>(
    params: M::Params,
    ranges: [RangeSpec; 3],
    backend: SingleTrackBackend,
    delta_t: Option<i64>,
) -> M {
    M::new(
        params
            .with_ranges(ranges)
            .with_integration(backend, delta_t),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

/// The batch cases' model: `params` with steer `[-steer, steer]` rad, the speed range `speed`,
/// accel [−10, 8] m/s², `backend` and `delta_t`.
pub fn batch_case<M: SingleTrackModel>(
    params: M::Params,
    steer: f64,
    speed: RangeSpec,
    backend: SingleTrackBackend,
    delta_t: Option<i64>,
) -> M {
    let ranges = [
        RangeSpec::Pair(-steer, steer),
        speed,
        RangeSpec::Pair(-10.0, 8.0),
    ];
    single_track(params, ranges, backend, delta_t)
}

/// A random model: the steer, speed and accel ranges, the sub-step and the backend drawn from
/// `ranges`, `delta_t` and `backend` with [`Rng::pick`] (in this order), then its params from
/// `base` (which may draw too).
pub fn random_single_track<M: SingleTrackModel>(
    rng: &mut Rng,
    [steer, speed, accel]: [&[RangeSpec]; 3],
    delta_t: &[Option<i64>],
    backend: &[SingleTrackBackend],
    base: impl FnOnce(&mut Rng) -> M::Params,
) -> M {
    let ranges = pick_ranges(rng, [steer, speed, accel]);
    let (delta_t, backend) = (rng.pick(delta_t), rng.pick(backend));
    single_track(base(rng), ranges, backend, delta_t)
}

/// The steer, speed and accel ranges drawn from `ranges` with [`Rng::pick`], in this order.
pub fn pick_ranges(rng: &mut Rng, ranges: [&[RangeSpec]; 3]) -> [RangeSpec; 3] {
    ranges.map(|r| rng.pick(r))
}

/// The model of `base` with steer `[-steer, steer]` rad, speed `[0, speed]` m/s and accel
/// `[accel.0, accel.1]` m/s², its backend and sub-step as `base` has them.
pub fn bounded<M: SingleTrackModel>(
    base: M::Params,
    steer: f64,
    speed: f64,
    accel: (f64, f64),
) -> M {
    let ranges = [
        RangeSpec::Pair(-steer, steer),
        RangeSpec::Pair(0.0, speed),
        RangeSpec::Pair(accel.0, accel.1),
    ];
    M::new(base.with_ranges(ranges)).unwrap_or_else(|e| panic!("{e}"))
}

/// The model of the single-track models' pinned parallel runs: the default parameters with
/// steer ±0.5 rad, speed [−5, 30] m/s, no accel range, `backend` and the default sub-step.
#[must_use]
pub fn parallel_case<M: SingleTrackModel<Params: Default>>(backend: SingleTrackBackend) -> M {
    let ranges = [
        RangeSpec::Pair(-0.5, 0.5),
        RangeSpec::Pair(-5.0, 30.0),
        RangeSpec::Unbounded,
    ];
    single_track(M::Params::default(), ranges, backend, None)
}

/// Both single-track backends, for [`random_single_track`]: each one time in two.
pub const BACKENDS: [SingleTrackBackend; 2] = [SingleTrackBackend::Rk4, SingleTrackBackend::Euler];

/// The single-track backends for [`random_single_track`]: RK4 two times in three, Euler one
/// time in three.
pub const MOSTLY_RK4: [SingleTrackBackend; 3] = [
    SingleTrackBackend::Rk4,
    SingleTrackBackend::Rk4,
    SingleTrackBackend::Euler,
];
