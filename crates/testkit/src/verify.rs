//! No false rejection, for any model with a verifier: what the model itself produces is
//! accepted.
//!
//! - [`assert_own_trajectories_accepted`]: seeded random trajectories of the model (random
//!   starts, random actions reaching beyond the ranges, random intervals) are each accepted
//!   whole by `Verifier::verify_states`;
//! - [`one_step`]: a legal transition; [`legal_at_10_m_s`]: the verification tests' legal
//!   transition; [`assert_reproduced`]: one reproduced by the action that made it;
//! - [`assert_accepted`]: one transition accepted by the full check and by `verify_state`;
//!   [`rejected_by`]: the checks that reject one; [`assert_spoiled_rejected`]: a legal
//!   transition with its end state changed is rejected by the check of the changed quantity;
//! - [`assert_frames_must_increase`]: a repeated frame is an error, not a verdict;
//! - [`assert_report_over_gaps`]: the report of a trajectory with uneven intervals, and of the
//!   same with one state spoiled;
//! - [`legal_transition_tests!`](crate::legal_transition_tests): these as a model's tests of
//!   its legal transition, with its cases.

use kinetics2d_state::{PhysicsModel, Trajectory};
/// The types [`legal_transition_tests!`](crate::legal_transition_tests) names.
#[doc(hidden)]
pub use kinetics2d_state::{State, VehicleAction};
use kinetics2d_verify::{Check, Decision, Verifier, bounds_only, report, transition_interval};

use crate::Rng;
use crate::columns::ActionRow;

/// `last → state` (over the frame difference) is valid by the model's full check and by
/// `verify_state`; returns the verdict for further checks.
pub fn assert_accepted<M: Verifier>(
    model: &M,
    state: &State,
    last: &State,
) -> kinetics2d_verify::Transition<M::Action> {
    let interval = transition_interval(state, last, None).unwrap_or_else(|e| panic!("{e}"));
    let t = model
        .check_transition(state, last, interval)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(t.valid, "rejected {last:?} -> {state:?}: {t:?}");
    assert_eq!(model.verify_state(state, last, None), Ok(true));
    t
}

/// The model's step from `start` under `action` over its default interval: `(start, next)`.
pub fn one_step<M: PhysicsModel>(model: &M, start: State, action: M::Action) -> (State, State) {
    let next = model
        .step(&start, action, None)
        .unwrap_or_else(|e| panic!("{e}"))
        .state;
    (start, next)
}

/// The legal transition of a model's verification tests: the model's step from the origin,
/// heading 0, at 10 m/s under `action` over its default interval, with the model:
/// `(model, start, next)`.
pub fn legal_at_10_m_s<M: PhysicsModel>(model: M, action: M::Action) -> (M, State, State) {
    let (last, next) = one_step(&model, State::new(0, 0.0, 0.0, 0.0, 10.0), action);
    (model, last, next)
}

/// `last → state` is accepted by the full check without a violation, decided by a reproducing
/// action within `tol` of `action` in each column.
pub fn assert_reproduced<M>(model: &M, state: &State, last: &State, action: M::Action, tol: f64)
where
    M: Verifier,
    M::Action: ActionRow,
{
    let t = model
        .check_transition(state, last, None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(t.valid && t.violations.is_empty(), "{t:?}");
    assert_eq!(t.decided_by, Decision::Reproduced, "{t:?}");
    let got = t.inferred.unwrap_or_else(|| panic!("{t:?}")).action;
    let (g, w) = (got.row(), action.row());
    assert!(
        (g[0] - w[0]).abs() < tol && (g[1] - w[1]).abs() < tol,
        "{got:?}"
    );
}

/// A random start: frame 0, 1 000 or −40 ms, position within 10 km, heading within ±10 rad,
/// speed at rest, on either end of the model's speed range or up to 2 m/s beyond it (within
/// [−5, 30] m/s for an unbounded range).
pub fn random_start<M: PhysicsModel>(model: &M, rng: &mut Rng) -> State {
    let (lo, hi) = model
        .limits()
        .speed
        .map_or((-5.0, 30.0), |b| (b.min(), b.max()));
    // At rest, on either end of the range (three times in eight), or anywhere near it.
    let speed = [0.0, lo, hi]
        .get(rng.index(8))
        .copied()
        .unwrap_or_else(|| rng.uniform(lo - 2.0, hi + 2.0));
    start_at(rng, &[0, 1_000, -40], speed)
}

/// A start at speed `speed`: a frame of `frames`, position within 10 km, heading within ±10 rad.
pub fn start_at(rng: &mut Rng, frames: &[i64], speed: f64) -> State {
    State::new(
        rng.pick(frames),
        rng.uniform(-1e4, 1e4),
        rng.uniform(-1e4, 1e4),
        rng.uniform(-10.0, 10.0),
        speed,
    )
}

/// A random interval, ms: one time in four one of 100, 33, 9, 50, 4 and 1 ms, otherwise 1 to
/// `max` ms.
pub fn random_interval(rng: &mut Rng, max: u32) -> u32 {
    match rng.below(4) {
        0 => rng.pick(&[100, 33, 9, 50, 4, 1]),
        _ => 1 + rng.below(max),
    }
}

/// A speed of a range with the ends `(lo, hi)`, m/s: one time in eight each the speed
/// `special[k](rng, lo, hi)` (drawn only when picked: rest, an end, a low speed), otherwise
/// uniform in the range.
pub fn random_speed(
    rng: &mut Rng,
    (lo, hi): (f64, f64),
    special: [fn(&mut Rng, f64, f64) -> f64; 3],
) -> f64 {
    match rng.below(8) {
        k @ 0..=2 => special[k as usize](rng, lo, hi),
        _ => rng.uniform(lo, hi),
    }
}

/// A random acceleration command for a model whose accel range has the ends `(lo, hi)` (m/s²):
/// one time in eight 0, otherwise uniform in `[1.5 lo − 1, 1.5 hi + 1]` (often beyond the range,
/// so that the clip is exercised).
pub fn random_accel(rng: &mut Rng, (lo, hi): (f64, f64)) -> f64 {
    match rng.below(8) {
        0 => 0.0,
        _ => rng.uniform(lo * 1.5 - 1.0, hi * 1.5 + 1.0),
    }
}

/// A random requested sub-step, ms: one time in three none (the model's default), one of 1, 3,
/// 5 and 10 ms, or 1 to `max` ms.
pub fn random_delta_t(rng: &mut Rng, max: u32) -> Option<i64> {
    match rng.below(3) {
        0 => None,
        1 => Some(i64::from(rng.pick(&[1, 3, 5, 10]))),
        _ => Some(i64::from(1 + rng.below(max))),
    }
}

/// `count` trajectories of `steps` steps each, seeded by `seed`: from the model's step of a
/// [`random_start`] (so from a state of the model), each step under an [`ActionRow::random`] action over a random interval (one of 100, 33, 9, 50, 4
/// and 1 ms, or 1 to 300 ms); every trajectory accepted whole by `verify_states` (the model's
/// own output: a rejection is a false one). A rejection panics naming the first rejected
/// transition.
pub fn assert_own_trajectories_accepted<M>(model: &M, count: usize, steps: usize, seed: u64)
where
    M: PhysicsModel + Verifier + core::fmt::Debug,
    <M as PhysicsModel>::Action: ActionRow,
{
    let mut rng = Rng::new(seed);
    for run in 0..count {
        // The generated start may lie outside the speed range (the step clamps it), and a
        // recorded state outside the range is rightly refused (docs/verification.md: true
        // states are states of the model): the trajectory starts at the model's first output.
        let start = random_start(model, &mut rng);
        let action = <M as PhysicsModel>::Action::random(model.limits(), &mut rng);
        let mut state = model
            .step(&start, action, Some(1 + rng.below(300)))
            .unwrap_or_else(|e| panic!("run {run}: {e}"))
            .state;
        let mut trajectory = Trajectory::with_capacity(steps + 1);
        trajectory.push(state).unwrap_or_else(|e| panic!("{e}"));
        let mut actions = Vec::with_capacity(steps);
        for _ in 0..steps {
            let action = <M as PhysicsModel>::Action::random(model.limits(), &mut rng);
            let interval = random_interval(&mut rng, 300);
            state = model
                .step(&state, action, Some(interval))
                .unwrap_or_else(|e| panic!("run {run}: {e}"))
                .state;
            trajectory.push(state).unwrap_or_else(|e| panic!("{e}"));
            actions.push((action, interval));
        }
        if model.verify_states(&trajectory) != Ok(true) {
            let r = report(model, &trajectory).unwrap_or_else(|e| panic!("{e}"));
            let k = r.transitions.iter().position(|t| !t.valid);
            panic!(
                "run {run} of seed {seed:#x}: the model's own trajectory is rejected at transition {k:?}\n{model:?}\nstates {:?}\nactions {:?}\n{:?}",
                k.map(|k| &trajectory.states()[k..=k + 1]),
                k.map(|k| actions[k]),
                r.first_invalid()
            );
        }
    }
}

/// The checks that reject `last → state` (over the frame difference), deciding first; asserts
/// that the transition is rejected, by the full check and by `verify_state`.
pub fn rejected_by<M: Verifier>(model: &M, state: &State, last: &State) -> Vec<Check> {
    let t = model
        .check_transition(state, last, None)
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(!t.valid && t.decided_by == Decision::Rejected, "{t:?}");
    assert_eq!(model.verify_state(state, last, None), Ok(false));
    t.violations.iter().map(|v| v.check).collect()
}

/// The legal `last → next` with its end state changed by `spoil` is rejected
/// ([`rejected_by`]: by the full check and by `verify_state`), `check` among the checks that
/// reject it.
pub fn assert_spoiled_rejected<M: Verifier>(
    model: &M,
    last: &State,
    next: &State,
    spoil: impl FnOnce(&mut State),
    check: Check,
) {
    let mut next = *next;
    spoil(&mut next);
    let checks = rejected_by(model, &next, last);
    assert!(checks.contains(&check), "{check:?} not in {checks:?}");
}

/// A transition whose frame does not increase is an error (not a verdict), for the full check,
/// for `verify_state` and for a trajectory.
pub fn assert_frames_must_increase<M: Verifier>(model: &M, last: &State, next: &State) {
    let mut next = *next;
    next.frame = last.frame;
    assert!(model.check_transition(&next, last, None).is_err());
    assert!(model.verify_state(&next, last, None).is_err());
    assert!(Trajectory::from_states(vec![*last, next]).is_err());
}

/// The model's trajectory from `start` under `steps` (an action and its interval, ms, each;
/// the intervals uneven, with gaps) is accepted whole: by `verify_states`, by the necessary
/// conditions alone and by the report, one transition per step, each over its own interval and
/// frame, every one reproduced. Then the state after step `spoiled` is changed by `spoil`: the
/// report's first invalid transition is that one, rejected by `check`. Returns the states.
pub fn assert_report_over_gaps<M>(
    model: &M,
    start: State,
    steps: &[(<M as PhysicsModel>::Action, u32)],
    spoiled: usize,
    spoil: impl FnOnce(&mut State),
    check: Check,
) -> Vec<State>
where
    M: PhysicsModel + Verifier,
{
    let mut states = vec![start];
    let mut s = start;
    for &(action, interval) in steps {
        s = model
            .step(&s, action, Some(interval))
            .unwrap_or_else(|e| panic!("{e}"))
            .state;
        states.push(s);
    }
    let t = Trajectory::from_states(states.clone()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.verify_states(&t), Ok(true));
    assert_eq!(bounds_only(model, &t), Ok(true));
    let r = report(model, &t).unwrap_or_else(|e| panic!("{e}"));
    assert!(r.valid && r.transitions.len() == steps.len(), "{r:?}");
    for (k, (t, &(_, interval))) in r.transitions.iter().zip(steps).enumerate() {
        assert_eq!((t.frame, t.interval), (states[k + 1].frame, interval));
        assert_eq!(t.decided_by, Decision::Reproduced, "transition {k}: {t:?}");
    }
    let mut bad = states.clone();
    spoil(&mut bad[spoiled]);
    let t = Trajectory::from_states(bad).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.verify_states(&t), Ok(false));
    let r = report(model, &t).unwrap_or_else(|e| panic!("{e}"));
    let first = r.first_invalid().unwrap_or_else(|| panic!("{r:?}"));
    assert_eq!(first.frame, states[spoiled].frame);
    assert!(
        first.violations.iter().any(|v| v.check == check),
        "{first:?}"
    );
    states
}

/// Declares the test `own_trajectories_are_accepted`: for each case given (`#[case::name(ranges)]`,
/// of the type `$ranges`) and each backend of `backends` (of the type `$backend`), the model
/// `model(ranges, backend)` passes [`assert_own_trajectories_accepted`] with `count`
/// trajectories of `steps` steps seeded by `seed`; for a single-track model
/// (`cases: { .. } single_track: Model = params;`) both backends and
/// [`single_track`](crate::models::single_track) of `params` with the case's ranges. The docs
/// given go to the test. A macro, as
/// rstest's cases and values are attributes of the test function; the caller depends on rstest.
#[macro_export]
macro_rules! own_trajectories_test {
    // A single-track model: both backends, the model of `params` with the case's ranges.
    (
        $(#[$doc:meta])*
        cases: { $(#[case $($case:tt)*])+ }
        single_track: $model:ty = $params:expr;
        count: $count:expr, steps: $steps:expr, seed: $seed:expr;
    ) => {
        $crate::own_trajectories_test! {
            $(#[$doc])*
            cases: [$crate::models::RangeSpec; 3] { $(#[case $($case)*])+ }
            backends: $crate::models::SingleTrackBackend = [
                $crate::models::SingleTrackBackend::Rk4,
                $crate::models::SingleTrackBackend::Euler,
            ];
            model: |ranges, backend| {
                $crate::models::single_track::<$model>($params, ranges, backend, None)
            };
            count: $count, steps: $steps, seed: $seed;
        }
    };
    (
        $(#[$doc:meta])*
        cases: $ranges:ty { $(#[case $($case:tt)*])+ }
        backends: $backend:ty = [$($value:expr),+ $(,)?];
        model: $model:expr;
        count: $count:expr, steps: $steps:expr, seed: $seed:expr;
    ) => {
        $(#[$doc])*
        #[::rstest::rstest]
        $(#[case $($case)*])+
        fn own_trajectories_are_accepted(
            #[case] ranges: $ranges,
            #[values($($value),+)] backend: $backend,
        ) {
            let model = ($model)(ranges, backend);
            $crate::verify::assert_own_trajectories_accepted(&model, $count, $steps, $seed);
        }
    };
}

/// Declares a model's tests of its legal transition (the model's step from the origin at
/// 10 m/s under `action`, [`legal_at_10_m_s`]):
/// - `$reproduced` (the name given): [`assert_reproduced`] by `action` within `tol`;
/// - `rejects`: one rstest case per `#[case::name(spoil, check)]` given,
///   [`assert_spoiled_rejected`] (the end state changed by `spoil: fn(&mut State)` is rejected
///   by `check`, of the type `$check`);
/// - `rejects_frame_that_does_not_increase`: [`assert_frames_must_increase`];
/// - `report_over_a_trajectory_with_gaps`: [`assert_report_over_gaps`] from 12 m/s (frame 0,
///   the origin, heading 0) under a = −2 m/s², δ = 0.1 rad over 100, 250, 40, 100 and 33 ms,
///   the state after step `spoiled` changed by `spoil`, rejected by `rejected_by`.
///
/// `model` is an expression evaluated afresh in each test. A macro, as rstest's cases are
/// attributes of the test function; the caller depends on rstest.
#[macro_export]
macro_rules! legal_transition_tests {
    (
        model: $model:expr,
        action: $action:expr;
        $reproduced:ident within $tol:expr;
        rejects: $check:ty { $(#[case $($case:tt)*])+ }
        gaps: $spoiled:expr, $spoil:expr, $rejected_by:expr;
    ) => {
        #[test]
        fn $reproduced() {
            let (m, last, next) = $crate::verify::legal_at_10_m_s($model, $action);
            $crate::verify::assert_reproduced(&m, &next, &last, $action, $tol);
        }

        /// The legal transition with its end state changed: rejected by that quantity's check.
        #[::rstest::rstest]
        $(#[case $($case)*])+
        fn rejects(#[case] spoil: fn(&mut $crate::verify::State), #[case] check: $check) {
            let (m, last, next) = $crate::verify::legal_at_10_m_s($model, $action);
            $crate::verify::assert_spoiled_rejected(&m, &last, &next, spoil, check);
        }

        #[test]
        fn rejects_frame_that_does_not_increase() {
            let (m, last, next) = $crate::verify::legal_at_10_m_s($model, $action);
            $crate::verify::assert_frames_must_increase(&m, &last, &next);
        }

        #[test]
        fn report_over_a_trajectory_with_gaps() {
            let action = $crate::verify::VehicleAction::new(-2.0, 0.1);
            let steps = [100, 250, 40, 100, 33].map(|i| (action, i));
            let start = $crate::verify::State::new(0, 0.0, 0.0, 0.0, 12.0);
            $crate::verify::assert_report_over_gaps(
                &$model,
                start,
                &steps,
                $spoiled,
                $spoil,
                $rejected_by,
            );
        }
    };
}
