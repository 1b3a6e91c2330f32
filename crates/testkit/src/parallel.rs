//! The parallel batch step against the serial one: the same bits on any number of threads.
//!
//! The kit enables no `parallel` feature: the caller, compiled with its crate's feature,
//! hands `step_batch_par` over as a closure, `|m, batch, actions| m.step_batch_par(batch,
//! actions, None)`.

use std::path::Path;

/// `BatchStep`, the trait of `step_batch_par` (with the `parallel` feature of a model crate),
/// for [`parallel_pinned_test!`](crate::parallel_pinned_test).
#[doc(hidden)]
pub use kinetics2d_integrate::BatchStep;
use kinetics2d_integrate::{ActionColumns, Batch};
use kinetics2d_state::Result;

use crate::batch::bits;
use crate::snapshot::assert_pinned_file;

/// The input of a pinned parallel run: the state and action columns, the number of steps (of
/// the model's interval), and the agents whose final states the pin prints.
#[derive(Debug, Clone)]
pub struct Run<const N: usize> {
    /// The state columns, in the model's order.
    pub states: [Vec<f64>; N],
    /// The action columns.
    pub actions: [Vec<f64>; 2],
    /// Steps of the model's default interval.
    pub steps: usize,
    /// The agents printed in the pin.
    pub agents: Vec<usize>,
}

impl<const N: usize> Run<N> {
    /// `steps` steps of `states` under `actions`, pinning the final states of `agents`.
    #[must_use]
    pub fn new(
        states: [Vec<f64>; N],
        actions: [Vec<f64>; 2],
        steps: usize,
        agents: &[usize],
    ) -> Self {
        let agents = agents.to_vec();
        Self {
            states,
            actions,
            steps,
            agents,
        }
    }
}

impl<const N: usize> Run<N> {
    /// `steps` steps of `count` agents, agent `i`'s state and action `agent(i)`, pinning the
    /// final states of `agents`.
    #[must_use]
    pub fn from_fn(
        count: u32,
        agent: impl Fn(u32) -> ([f64; N], [f64; 2]),
        steps: usize,
        agents: &[usize],
    ) -> Self {
        let rows: Vec<_> = (0..count).map(agent).collect();
        let states = core::array::from_fn(|k| rows.iter().map(|r| r.0[k]).collect());
        let actions = core::array::from_fn(|k| rows.iter().map(|r| r.1[k]).collect());
        Self::new(states, actions, steps, agents)
    }
}

/// Agent `i` of the single-track models' pinned runs: `[x, y, heading, speed]` and `[accel,
/// steer]` from kinetics2d-math's sin and cos (not libm's, so that the pins are portable);
/// every sixth agent brakes to a stop inside the step.
#[must_use]
pub fn single_track_agent(i: u32) -> ([f64; 4], [f64; 2]) {
    use kinetics2d_math::{cos, sin};
    let t = f64::from(i);
    let braking = i % 6 == 0;
    let speed = if braking { 0.3 } else { sin(t * 0.7) * 20.0 };
    let accel = if braking { -6.0 } else { cos(t * 1.3) * 4.0 };
    let state = [sin(t * 0.37) * 50.0, cos(t * 0.11) * 50.0, t * 0.013, speed];
    (state, [accel, sin(t * 0.9) * 0.6])
}

/// The thread counts of [`assert_matches_serial`].
pub const THREADS: [usize; 4] = [1, 2, 3, 4];

/// Steps the columns `steps` times with the serial `step_batch` (the model's interval), then
/// the same input `steps` times with `parallel` on rayon pools of 1, 2, 3 and 4 threads: every
/// bit of every column equal to the serial result. Returns the serial result.
pub fn assert_matches_serial<M, const N: usize>(
    model: &M,
    states: &[Vec<f64>; N],
    actions: &[Vec<f64>; 2],
    steps: usize,
    parallel: impl Fn(&M, &mut Batch<'_, N>, ActionColumns<'_>) -> Result<()> + Sync,
) -> [Vec<f64>; N]
where
    M: BatchStep<N>,
{
    let actions = ActionColumns::new(&actions[0], &actions[1]);
    let mut serial = states.clone();
    for _ in 0..steps {
        let mut batch = Batch::new(serial.each_mut().map(|c| &mut c[..]));
        model
            .step_batch(&mut batch, actions, None)
            .unwrap_or_else(|e| panic!("serial: {e}"));
    }
    let want = bits(&serial);
    for threads in THREADS {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap_or_else(|e| panic!("a pool of {threads} threads: {e}"));
        let mut cols = states.clone();
        for _ in 0..steps {
            let mut batch = Batch::new(cols.each_mut().map(|c| &mut c[..]));
            pool.install(|| parallel(model, &mut batch, actions))
                .unwrap_or_else(|e| panic!("{threads} threads: {e}"));
        }
        let got = bits(&cols);
        for (k, name) in M::STATE_COLUMNS.iter().enumerate() {
            if let Some(i) = (0..got[k].len()).find(|&i| got[k][i] != want[k][i]) {
                panic!(
                    "{threads} threads: agent {i}, {name}: {:?}, serial {:?}",
                    cols[k][i], serial[k][i]
                );
            }
        }
    }
    serial
}

/// [`assert_matches_serial`] on `run`, and the serial result equal to the pin in the file at
/// `pinned` ([`crate::snapshot::assert_pinned_file`]: the printed states of `run.agents` and the
/// hash of every column).
pub fn assert_pinned<M, const N: usize>(
    model: &M,
    run: &Run<N>,
    pinned: impl AsRef<Path>,
    parallel: impl Fn(&M, &mut Batch<'_, N>, ActionColumns<'_>) -> Result<()> + Sync,
) where
    M: BatchStep<N>,
{
    let out = assert_matches_serial(model, &run.states, &run.actions, run.steps, parallel);
    assert_pinned_file(M::STATE_COLUMNS, &out, &run.agents, pinned);
}

/// [`assert_pinned`] of `model` (a reference) on `run` (a reference), the parallel step the
/// model's `step_batch_par` at its own interval, the pin the calling crate's
/// `tests/data/pinned/parallel_{backend}.txt`. A macro, as the path is the calling crate's and
/// `step_batch_par` exists only with the calling crate's `parallel` feature (which the kit does
/// not enable); the caller has the model's `BatchStep` trait in scope.
#[macro_export]
macro_rules! assert_parallel_pinned {
    ($model:expr, $run:expr, $backend:expr) => {{
        let file = $crate::data!("pinned").join(format!("parallel_{}.txt", $backend));
        $crate::parallel::assert_pinned($model, $run, file, |m, b, a| m.step_batch_par(b, a, None));
    }};
}

/// Declares the test `parallel_equals_serial_on_any_thread_count_and_is_pinned` (with the
/// calling crate's `parallel` feature), one case per backend of `backends` (of the type
/// `$backend`): [`assert_parallel_pinned!`](crate::assert_parallel_pinned) of the model
/// `model(backend)` on `run` against `tests/data/pinned/parallel_{backend}.txt`; for a
/// single-track model (`single_track: Model;`) both backends and
/// [`parallel_case`](crate::models::parallel_case). The docs given go to the test. A macro, as rstest's values are an attribute of the test function.
#[macro_export]
macro_rules! parallel_pinned_test {
    // A single-track model: both backends, the model `parallel_case::<$model>`.
    (
        $(#[$doc:meta])*
        single_track: $model:ty;
        run: $run:expr;
    ) => {
        $crate::parallel_pinned_test! {
            $(#[$doc])*
            backends: $crate::models::SingleTrackBackend = [
                $crate::models::SingleTrackBackend::Rk4,
                $crate::models::SingleTrackBackend::Euler,
            ];
            model: $crate::models::parallel_case::<$model>;
            run: $run;
        }
    };
    (
        $(#[$doc:meta])*
        backends: $backend:ty = [$($value:expr),+ $(,)?];
        model: $model:expr;
        run: $run:expr;
    ) => {
        $(#[$doc])*
        #[cfg(feature = "parallel")]
        #[::rstest::rstest]
        fn parallel_equals_serial_on_any_thread_count_and_is_pinned(
            #[values($($value),+)] backend: $backend,
        ) {
            use $crate::parallel::BatchStep as _;
            let model = ($model)(backend);
            $crate::assert_parallel_pinned!(&model, &$run, backend);
        }
    };
}
