//! The batch step against the scalar step, for any model implementing `BatchStep<N>`.
//!
//! - [`assert_matches_scalar`]: random batches of 1, `LANES − 1`, `LANES` and `3 LANES + 8`
//!   agents (one agent, a partial block, a full block, several blocks and a ragged end),
//!   stepped [`STEPS`] times as a batch and each agent alone: bit for bit equal in every
//!   column.
//! - [`assert_refuses_bad_input`]: every column with a non-finite number, in the model's check
//!   order, at the lowest bad agent; every column of the wrong length; a zero interval; each
//!   refused with the typed error naming agent and column, every column left unchanged; an
//!   empty batch is a no-op.
//! - [`assert_refused`], [`assert_error_is_scalars`]: one named case of the two above.
//! - [`single_track_speed_accel`], [`start_within_100_m`]: the single-track agents the batch
//!   cases draw.

use kinetics2d_integrate::{ActionColumns, Batch, BatchStep, LANES};
use kinetics2d_state::{Compact, Error, State};

use crate::Rng;
use crate::columns::{self, ActionRow};

/// Steps of every batch of [`assert_matches_scalar`].
pub const STEPS: usize = 3;

/// The batch sizes of [`assert_matches_scalar`].
pub const SIZES: [usize; 4] = [1, LANES - 1, LANES, 3 * LANES + 8];

/// The speed (m/s) and acceleration command (m/s²) of single-track batch agent `i`, which
/// cycles through: cruising (speed uniform in `[cruise_from, 30)`, accel in `[−3, 3)`), braking
/// to a stop (`[0, 0.5)`, `[−12, −1)`), riding the top speed (`[29, 30)`, `[1, 12)`), reversing
/// (`[−14, 0)`, `[−5, 5)`), with `walking` walking pace (`[0.05, 2.5)`, `[−1, 1)`), standing
/// (0, accel 0 or −4 one time in two each) and out of range (`[−40, 60)`, `[−20, 20)`); the
/// speed drawn first.
pub fn single_track_speed_accel(
    i: usize,
    rng: &mut Rng,
    cruise_from: f64,
    walking: bool,
) -> (f64, f64) {
    let kind = if walking {
        i % 7
    } else {
        [0, 1, 2, 3, 5, 6][i % 6]
    };
    match kind {
        0 => (rng.uniform(cruise_from, 30.0), rng.uniform(-3.0, 3.0)),
        1 => (rng.uniform(0.0, 0.5), rng.uniform(-12.0, -1.0)),
        2 => (rng.uniform(29.0, 30.0), rng.uniform(1.0, 12.0)),
        3 => (rng.uniform(-14.0, 0.0), rng.uniform(-5.0, 5.0)),
        4 => (rng.uniform(0.05, 2.5), rng.uniform(-1.0, 1.0)),
        5 => (0.0, if rng.chance(0.5) { 0.0 } else { -4.0 }),
        _ => (rng.uniform(-40.0, 60.0), rng.uniform(-20.0, 20.0)),
    }
}

/// A start at `speed`: frame 0, `x` then `y` uniform within 100 m, heading within ±20 rad.
pub fn start_within_100_m(rng: &mut Rng, speed: f64) -> State {
    let (x, y) = (rng.uniform(-100.0, 100.0), rng.uniform(-100.0, 100.0));
    State::new(0, x, y, rng.uniform(-20.0, 20.0), speed)
}

/// `n` agents drawn by `agent(i, rng)` from a fixed seed.
pub fn agents<A>(n: usize, agent: impl Fn(usize, &mut Rng) -> A) -> Vec<A> {
    let mut rng = Rng::new(0xA6E7_5000 + n as u64);
    (0..n).map(|i| agent(i, &mut rng)).collect()
}

/// The state columns and action columns of `agents`.
pub fn agent_columns<M: BatchStep<N>, const N: usize>(
    agents: &[(State, M::Action)],
) -> ([Vec<f64>; N], [Vec<f64>; 2])
where
    M::Action: ActionRow,
{
    let rows: Vec<[f64; N]> = agents
        .iter()
        .map(|(s, _)| columns::row(M::STATE_COLUMNS, s))
        .collect();
    let actions: Vec<[f64; 2]> = agents.iter().map(|(_, a)| a.row()).collect();
    (columns::transpose(&rows), columns::transpose(&actions))
}

/// `model.step_batch` over the columns.
///
/// # Errors
/// The batch step's.
pub fn step<M: BatchStep<N>, const N: usize>(
    model: &M,
    states: &mut [Vec<f64>; N],
    actions: &[Vec<f64>; 2],
    interval: Option<u32>,
) -> kinetics2d_state::Result<()> {
    let n = states[0].len();
    let mut batch = Batch::new(states.each_mut().map(|c| &mut c[..]));
    assert_eq!((batch.len(), batch.is_empty()), (n, n == 0));
    model.step_batch(
        &mut batch,
        ActionColumns::new(&actions[0], &actions[1]),
        interval,
    )
}

/// The bit patterns of columns, to compare them exactly (NaN included).
#[must_use]
pub fn bits<const N: usize>(columns: &[Vec<f64>; N]) -> [Vec<u64>; N] {
    columns
        .each_ref()
        .map(|c| c.iter().map(|v| v.to_bits()).collect())
}

/// Random batches of every size in [`SIZES`], their agents drawn by `agent(i, rng)` (agent
/// `i` of the batch), stepped [`STEPS`] times by `interval` (`None`: the model's) as a batch
/// and each alone with the scalar step, from the state its row stands for
/// ([`columns::state`]): every column of every agent bit for bit equal.
pub fn assert_matches_scalar<M, const N: usize>(
    model: &M,
    interval: Option<u32>,
    agent: impl Fn(usize, &mut Rng) -> (State, M::Action),
) where
    M: BatchStep<N> + core::fmt::Debug,
    M::Action: ActionRow,
{
    for n in SIZES {
        let agents = agents(n, &agent);
        let (mut states, actions) = agent_columns::<M, N>(&agents);
        for _ in 0..STEPS {
            step(model, &mut states, &actions, interval)
                .unwrap_or_else(|e| panic!("batch of {n}: {e}\n{model:?}"));
        }
        for (i, (start, action)) in agents.iter().enumerate() {
            let start_row = columns::row(M::STATE_COLUMNS, start);
            let mut s = columns::state(M::STATE_COLUMNS, &start_row);
            for _ in 0..STEPS {
                s = model
                    .step(&s, *action, interval)
                    .unwrap_or_else(|e| panic!("agent {i} of {n}: {e}"))
                    .state;
            }
            let want = columns::row(M::STATE_COLUMNS, &s);
            for (k, name) in M::STATE_COLUMNS.iter().enumerate() {
                assert_eq!(
                    states[k][i].to_bits(),
                    want[k].to_bits(),
                    "agent {i} of {n}, {name}: batch {:?}, scalar {:?}\nstart {start:?}, action {action:?}, interval {interval:?}\n{model:?}",
                    states[k][i],
                    want[k]
                );
            }
        }
    }
}

/// The batch of `agents` with `bad` (column name, agent, value) written into it: refused with
/// [`Error::Agent`] naming agent `index` and [`Error::NonFinite`] naming `field` with the value
/// written there (`agent i: field must be a finite number, got v`), every column unchanged.
pub fn assert_refused<M, const N: usize>(
    model: &M,
    agents: &[(State, M::Action)],
    bad: &[(&str, usize, f64)],
    (index, field): (usize, &str),
) where
    M: BatchStep<N>,
    M::Action: ActionRow,
{
    let (mut states, mut actions) = agent_columns::<M, N>(agents);
    for &(name, i, value) in bad {
        let column = column_mut(
            &mut states,
            &mut actions,
            M::STATE_COLUMNS,
            M::ACTION_COLUMNS,
            name,
        );
        *column.get_mut(i).unwrap_or_else(|| panic!("no agent {i}")) = value;
    }
    let value = bad
        .iter()
        .find(|&&(name, i, _)| (i, name) == (index, field))
        .map_or(f64::NAN, |b| b.2);
    let message = format!(
        "agent {index}: {field} must be a finite number, got {}",
        Compact(value)
    );
    let before = (bits(&states), bits(&actions));
    let err = step(model, &mut states, &actions, None).expect_err(&message);
    assert_eq!(err.to_string(), message);
    assert!(
        matches!(&err, Error::Agent { index: i, source } if *i == index
            && matches!(**source, Error::NonFinite { field: f, .. } if f == field)),
        "{err:?}"
    );
    assert_eq!(
        (bits(&states), bits(&actions)),
        before,
        "{message}: a column moved"
    );
}

/// Every way a batch can be refused ([`assert_refuses_bad_input`]), then the batch of `n`
/// agents drawn by `agent` with `bad` written into it refused naming `first`
/// ([`assert_refused`]).
pub fn assert_refuses_bad_columns<M, const N: usize>(
    model: &M,
    agent: impl Fn(usize, &mut Rng) -> (State, M::Action),
    n: usize,
    bad: &[(&str, usize, f64)],
    first: (usize, &str),
) where
    M: BatchStep<N>,
    M::Action: ActionRow,
{
    assert_refuses_bad_input(model, &agent);
    assert_refused(model, &agents(n, &agent), bad, first);
}

fn column_mut<'a, const N: usize>(
    states: &'a mut [Vec<f64>; N],
    actions: &'a mut [Vec<f64>; 2],
    state_names: [&str; N],
    action_names: [&str; 2],
    name: &str,
) -> &'a mut Vec<f64> {
    if let Some(k) = state_names.iter().position(|&n| n == name) {
        &mut states[k]
    } else if let Some(k) = action_names.iter().position(|&n| n == name) {
        &mut actions[k]
    } else {
        panic!("no column {name} in {state_names:?} {action_names:?}")
    }
}

/// Every way a batch can be refused, on a batch of 100 agents drawn by `agent`:
/// - each column (state columns in the model's `CHECK_ORDER`, then the action columns) made
///   non-finite at one agent, together with every column after it at the same agent and with
///   the columns before it at a later agent: refused naming that agent and that column
///   (`agent i: name must be a finite number, got v`), nothing moved;
/// - the same column bad at a later agent and an earlier agent bad in the last column checked:
///   the earlier agent is named;
/// - each column one agent short: [`Error::BatchLength`] naming it (for the first column, which
///   sets the batch's length, the second), nothing moved;
/// - an interval of 0 ms: [`Error::InvalidMilliseconds`], nothing moved;
/// - an empty batch: `Ok`.
pub fn assert_refuses_bad_input<M, const N: usize>(
    model: &M,
    agent: impl Fn(usize, &mut Rng) -> (State, M::Action),
) where
    M: BatchStep<N>,
    M::Action: ActionRow,
{
    let n = 100;
    let agents = agents(n, agent);
    let order: Vec<&str> = M::CHECK_ORDER
        .iter()
        .map(|&k| M::STATE_COLUMNS[k])
        .chain(M::ACTION_COLUMNS)
        .collect();
    let values = [f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
    for (k, &name) in order.iter().enumerate() {
        let (i, value) = (17 + 5 * k, values[k % 3]);
        // This column and every later one bad at agent i, the earlier ones at agent i + 1.
        let mut bad: Vec<_> = order[k..].iter().map(|&c| (c, i, f64::NAN)).collect();
        bad[0].2 = value;
        bad.extend(order[..k].iter().map(|&c| (c, i + 1, f64::NAN)));
        assert_refused(model, &agents, &bad, (i, name));
        // The lowest agent wins over the check order.
        let last = order[order.len() - 1];
        let bad = [(name, i, value), (last, i - 3, f64::NAN)];
        assert_refused(model, &agents, &bad, (i - 3, last));
    }

    let (states, actions) = agent_columns::<M, N>(&agents);
    let names: Vec<&str> = M::STATE_COLUMNS
        .iter()
        .chain(&M::ACTION_COLUMNS)
        .copied()
        .collect();
    for (k, &name) in names.iter().enumerate() {
        let (mut s, mut a) = (states.clone(), actions.clone());
        column_mut(&mut s, &mut a, M::STATE_COLUMNS, M::ACTION_COLUMNS, name).pop();
        let before = (bits(&s), bits(&a));
        let expected = if k == 0 {
            Error::BatchLength {
                field: names[1],
                expected: n - 1,
                got: n,
            }
        } else {
            Error::BatchLength {
                field: name,
                expected: n,
                got: n - 1,
            }
        };
        assert_eq!(step(model, &mut s, &a, None), Err(expected), "{name} short");
        assert_eq!((bits(&s), bits(&a)), before, "{name} short: a column moved");
    }

    let mut s = states.clone();
    let err = step(model, &mut s, &actions, Some(0)).expect_err("interval 0");
    assert!(
        matches!(
            err,
            Error::InvalidMilliseconds {
                field: "interval",
                value: 0
            }
        ),
        "{err}"
    );
    assert_eq!(bits(&s), bits(&states), "interval 0: a column moved");

    let mut empty: [Vec<f64>; N] = core::array::from_fn(|_| Vec::new());
    assert_eq!(step(model, &mut empty, &[vec![], vec![]], None), Ok(()));
}

/// The batch of `agents` fails as the scalar step of its lowest failing agent does:
/// [`Error::Agent`] with that index and the scalar step's error (an overflow, say). At least
/// one agent must fail alone.
pub fn assert_error_is_scalars<M, const N: usize>(
    model: &M,
    agents: &[(State, M::Action)],
    interval: Option<u32>,
) where
    M: BatchStep<N>,
    M::Action: ActionRow,
{
    let (index, scalar) = agents
        .iter()
        .enumerate()
        .find_map(|(i, (s, a))| {
            let start = columns::state(M::STATE_COLUMNS, &columns::row(M::STATE_COLUMNS, s));
            model.step(&start, *a, interval).err().map(|e| (i, e))
        })
        .expect("an agent whose scalar step fails");
    let (mut states, actions) = agent_columns::<M, N>(agents);
    let err = step(model, &mut states, &actions, interval).expect_err("the batch fails");
    assert_eq!(
        err,
        Error::Agent {
            index,
            source: Box::new(scalar)
        }
    );
}

/// Declares a single-track model's batch tests: `fn batch_model(speed, backend, delta_t)`, the
/// model `$model` of `params` with steer `[-steer, steer]` rad, the speed range `speed` and
/// accel [−10, 8] m/s² ([`batch_case`](crate::models::batch_case)), for the file's other
/// tests; and `batch_equals_scalar_bit_for_bit`, [`assert_matches_scalar`] of
/// `batch_model(speed, backend, delta_t)` over `interval` with `agent`, for the cases
/// `(speed, backend, delta_t, interval)` every single-track model runs (`rk4_bounded`: [0, 30]
/// m/s, RK4, the default sub-step, 100 ms; `rk4_reversing`: [−13.9, 30] m/s; `rk4_unbounded`;
/// `rk4_remainder`: 7 ms sub-steps over 33 ms), then the model's own `cases`, then
/// `euler_reversing` ([−13.9, 30] m/s, Euler, 3 ms over 50 ms). A macro, as the cases are
/// rstest attributes; the caller depends on rstest and names the kit `kinetics2d_testkit`.
#[macro_export]
macro_rules! single_track_batch_tests {
    (
        model: $model:ty = $params:expr, steer $steer:expr;
        agent: $agent:expr;
        cases: { $(#[case $($case:tt)*])* }
    ) => {
        /// The batch cases' model ([`batch_case`](kinetics2d_testkit::models::batch_case)).
        fn batch_model(
            speed: $crate::models::RangeSpec,
            backend: $crate::models::SingleTrackBackend,
            delta_t: Option<i64>,
        ) -> $model {
            $crate::models::batch_case($params, $steer, speed, backend, delta_t)
        }

        #[::rstest::rstest]
        #[case::rk4_bounded(
            ::kinetics2d_testkit::models::RangeSpec::Pair(0.0, 30.0),
            ::kinetics2d_testkit::models::SingleTrackBackend::Rk4,
            None,
            100
        )]
        #[case::rk4_reversing(
            ::kinetics2d_testkit::models::RangeSpec::Pair(-13.9, 30.0),
            ::kinetics2d_testkit::models::SingleTrackBackend::Rk4,
            None,
            100
        )]
        #[case::rk4_unbounded(
            ::kinetics2d_testkit::models::RangeSpec::Unbounded,
            ::kinetics2d_testkit::models::SingleTrackBackend::Rk4,
            None,
            100
        )]
        #[case::rk4_remainder(
            ::kinetics2d_testkit::models::RangeSpec::Pair(0.0, 30.0),
            ::kinetics2d_testkit::models::SingleTrackBackend::Rk4,
            Some(7),
            33
        )]
        $(#[case $($case)*])*
        #[case::euler_reversing(
            ::kinetics2d_testkit::models::RangeSpec::Pair(-13.9, 30.0),
            ::kinetics2d_testkit::models::SingleTrackBackend::Euler,
            Some(3),
            50
        )]
        fn batch_equals_scalar_bit_for_bit(
            #[case] speed_range: $crate::models::RangeSpec,
            #[case] backend: $crate::models::SingleTrackBackend,
            #[case] delta_t: Option<i64>,
            #[case] interval: u32,
        ) {
            let model = batch_model(speed_range, backend, delta_t);
            $crate::batch::assert_matches_scalar(&model, Some(interval), $agent);
        }
    };
}
