//! Properties every single-track model has: finite output from any finite input (random
//! inputs with proptest), and braking to rest without creeping backwards; the proptest
//! strategies of their random models ([`backend`], [`range`]) and the worst case of a measure
//! over drawn inputs ([`worst_of`]).

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_state::RangeSpec;
use kinetics2d_state::{Error, PhysicsModel, State, VehicleAction};
use proptest::prelude::{Just, Strategy, prop_oneof};
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// The largest `measure` over `count` values of `strategy`, drawn by proptest's deterministic
/// runner (the same values on every run; no shrinking).
pub fn worst_of<S: Strategy>(
    strategy: S,
    count: usize,
    mut measure: impl FnMut(S::Value) -> f64,
) -> f64 {
    use proptest::strategy::ValueTree as _;
    let mut runner = TestRunner::deterministic();
    let mut worst: f64 = 0.0;
    for _ in 0..count {
        let value = strategy
            .new_tree(&mut runner)
            .unwrap_or_else(|e| panic!("{e}"))
            .current();
        worst = worst.max(measure(value));
    }
    worst
}

/// Either single-track backend.
pub fn backend() -> impl Strategy<Value = SingleTrackBackend> {
    prop_oneof![
        Just(SingleTrackBackend::Rk4),
        Just(SingleTrackBackend::Euler)
    ]
}

/// A range given as nothing (unbounded), a pair `[a, b]` with `a` in `[lo, 0)` and `b` in
/// `[0, hi)`, or a single number in `[0, hi)`.
pub fn range(lo: f64, hi: f64) -> impl Strategy<Value = RangeSpec> {
    prop_oneof![
        Just(RangeSpec::Unbounded),
        (lo..0.0, 0.0..hi).prop_map(|(a, b)| RangeSpec::Pair(a, b)),
        (0.0..hi).prop_map(RangeSpec::Scalar),
    ]
}

/// `params`, whose range `field` (`"steer_range"`, `"speed_range"` or `"accel_range"`) the
/// lenient rule drops: the lenient constructor builds the model without that limit, the strict
/// one refuses with [`Error::InvalidRange`] naming `field`.
pub fn assert_strict_refuses_what_lenient_drops<M>(params: M::Params, field: &str)
where
    M: PhysicsModel,
    M::Params: Clone,
{
    let lenient = M::new(params.clone()).unwrap_or_else(|e| panic!("{field}: {e}"));
    let limits = lenient.limits();
    let dropped = match field {
        "steer_range" => limits.steer,
        "speed_range" => limits.speed,
        "accel_range" => limits.accel,
        _ => panic!("no range {field}"),
    };
    assert_eq!(dropped, None, "{field}");
    match M::new_strict(params) {
        Err(Error::InvalidRange { field: f, .. }) if f == field => {}
        other => panic!("{field}: the strict constructor gave {:?}", other.err()),
    }
}

/// [`assert_finite_or_overflow`] on the model of the default parameters.
pub fn assert_default_finite_or_overflow<M>(cases: u32)
where
    M: PhysicsModel<Action = VehicleAction>,
    M::Params: Default,
{
    let model = M::new(M::Params::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_finite_or_overflow(&model, cases);
}

/// Any finite input, of any magnitude (positions, headings, speeds and accelerations up to
/// ±1e300, steering up to ±1e3 rad, intervals 1 to 999 ms), gives a finite output or a typed
/// error (`Error::Overflow` when the magnitudes are too large for f64): never NaN, never a
/// panic. `cases` random inputs (proptest, shrinking a failure to a small one).
pub fn assert_finite_or_overflow<M>(model: &M, cases: u32)
where
    M: PhysicsModel<Action = VehicleAction>,
{
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let inputs = (
        -1e300f64..1e300,
        -1e300f64..1e300,
        -1e300f64..1e300,
        -1e300f64..1e300,
        -1e3f64..1e3,
        1u32..1000,
    );
    let result = TestRunner::new(config).run(&inputs, |(x, heading, speed, accel, steer, ms)| {
        let state = State::new(0, x, -x, heading, speed);
        match model.step(&state, VehicleAction::new(accel, steer), Some(ms)) {
            Ok(step) => step
                .state
                .validate()
                .map_err(|e| TestCaseError::fail(format!("{e}: {:?}", step.state))),
            Err(Error::Overflow { .. }) => Ok(()),
            Err(e) => Err(TestCaseError::fail(format!("{e}"))),
        }
    });
    if let Err(e) = result {
        panic!("{e}");
    }
}

/// Braking from `start` under `action`: `steps` steps, each moving forward along the velocity
/// it starts with (no creep backwards), the speed then 0, and one more step moving nothing
/// (position and heading held). Returns the states, `start` first.
pub fn assert_brakes_to_rest_without_creep<M>(
    model: &M,
    start: State,
    action: VehicleAction,
    steps: usize,
) -> Vec<State>
where
    M: PhysicsModel<Action = VehicleAction>,
{
    let step = |s: &State| {
        model
            .step(s, action, None)
            .unwrap_or_else(|e| panic!("{e}"))
            .state
    };
    let mut states = vec![start];
    for _ in 0..steps {
        let last = states[states.len() - 1];
        let next = step(&last);
        let forward = (next.position - last.position).dot(last.velocity);
        assert!(forward >= 0.0, "creeps backwards: {last:?} -> {next:?}");
        states.push(next);
    }
    let stopped = states[steps];
    assert_eq!(stopped.speed, 0.0, "not stopped after {steps} steps");
    let held = step(&stopped);
    assert_eq!(
        (held.position, held.heading),
        (stopped.position, stopped.heading),
        "moves after the stop"
    );
    states
}
