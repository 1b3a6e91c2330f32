//! The structure-of-arrays batch step, written once for every model: the column checks, the
//! block loop, and the serial and parallel drivers. A model supplies only its block kernel
//! ([`BatchStep::step_block`]).
//!
//! A batch holds `N` state columns ([`Batch`]) and two action columns ([`ActionColumns`]),
//! plain `f64` slices a caller hands over from its own buffers (numpy arrays, `Vec`s) without
//! copying. [`BatchStep::step_batch`] validates every column before it steps, cuts the agents
//! into blocks of at most [`LANES`] and hands each block to the model's kernel, then checks that
//! every output is finite. [`BatchStep::step_batch_par`] (feature `parallel`) shares chunks of
//! [`PARALLEL_CHUNK`](crate::PARALLEL_CHUNK) agents across rayon's threads; which block an agent
//! lands in depends only on its index, so the results are the same on any number of threads.

use kinetics2d_state::{Error, PhysicsModel, Result, resolve_interval};

use crate::Schedule;
#[cfg(feature = "parallel")]
use crate::chunks::Columns;

/// Agents per block of a batch step: the width of the models' lane loops.
pub const LANES: usize = 64;

/// The states of a batch of agents, one column per state field, updated in place. Agent `i`
/// is row `i` of every column; the columns' meaning is the model's
/// ([`BatchStep::STATE_COLUMNS`]).
#[derive(Debug)]
pub struct Batch<'a, const N: usize> {
    columns: [&'a mut [f64]; N],
}

impl<'a, const N: usize> Batch<'a, N> {
    /// The batch of `columns` (of equal length, checked when stepping), in the order of the
    /// model's [`BatchStep::STATE_COLUMNS`].
    #[must_use]
    pub fn new(columns: [&'a mut [f64]; N]) -> Self {
        Self { columns }
    }

    /// The number of agents (the length of the first column).
    #[must_use]
    pub fn len(&self) -> usize {
        self.columns.first().map_or(0, |c| c.len())
    }

    /// Whether the batch has no agent.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Column `index`.
    ///
    /// # Panics
    /// If `index >= N`.
    #[must_use]
    pub fn column(&self, index: usize) -> &[f64] {
        self.columns[index]
    }

    /// Every column, read only.
    #[must_use]
    pub fn columns(&self) -> [&[f64]; N] {
        self.columns.each_ref().map(|c| &**c)
    }

    /// Every column, mutably.
    pub fn columns_mut(&mut self) -> [&mut [f64]; N] {
        self.columns.each_mut().map(|c| &mut **c)
    }
}

/// The actions of a batch, one column per action field (agent `i` is `(first[i], second[i])`):
/// `accel` and `steer` for the single-track models, `ax` and `ay` for the point mass, each held
/// for the step.
#[derive(Debug, Clone, Copy)]
pub struct ActionColumns<'a> {
    columns: [&'a [f64]; 2],
}

impl<'a> ActionColumns<'a> {
    /// The two columns, in the order of the model's [`BatchStep::ACTION_COLUMNS`].
    #[must_use]
    pub fn new(first: &'a [f64], second: &'a [f64]) -> Self {
        Self {
            columns: [first, second],
        }
    }

    /// Both columns.
    #[must_use]
    pub fn columns(&self) -> [&'a [f64]; 2] {
        self.columns
    }

    /// Agents `[start, end)`.
    ///
    /// # Panics
    /// If the range is out of bounds.
    #[must_use]
    pub fn range(&self, start: usize, end: usize) -> Self {
        Self {
            columns: self.columns.map(|c| &c[start..end]),
        }
    }
}

/// A model's batch step over `N` state columns. A model implements the block kernel; the
/// checks and the drivers are provided.
pub trait BatchStep<const N: usize>: PhysicsModel + Sync {
    /// The names of the state columns, in the order of [`Batch::new`] (as the scalar step's
    /// errors name the fields).
    const STATE_COLUMNS: [&'static str; N];

    /// The names of the two action columns.
    const ACTION_COLUMNS: [&'static str; 2];

    /// The order in which an agent's state columns are checked for finite numbers: the order
    /// of [`kinetics2d_state::State::validate`], so that a batch names the field stepping that
    /// agent alone would name. Default: the column order.
    const CHECK_ORDER: [usize; N] = {
        let mut order = [0; N];
        let mut i = 0;
        while i < N {
            order[i] = i;
            i += 1;
        }
        order
    };

    /// Agents per chunk of a parallel batch. Default: [`crate::PARALLEL_CHUNK`].
    const PARALLEL_CHUNK: usize = crate::PARALLEL_CHUNK;

    /// Steps one block of at most [`LANES`] agents in place, every agent bit for bit as the
    /// scalar [`PhysicsModel::step`] would step it alone. The columns are valid and of equal
    /// length.
    fn step_block(&self, states: [&mut [f64]; N], actions: [&[f64]; 2], schedule: Schedule);

    /// Steps every agent of `batch` by one interval (`None`: the model's) under its action, in
    /// place. Each agent's new state is bit for bit what [`PhysicsModel::step`] returns for it
    /// alone, on one thread or many ([`BatchStep::step_batch_par`]).
    ///
    /// # Errors
    /// Before stepping, with every state unchanged: [`Error::BatchLength`] when a column's
    /// length differs from the first's; [`Error::Agent`] naming the lowest agent index with a
    /// non-finite number and the field (as [`PhysicsModel::step`] names it);
    /// [`Error::InvalidMilliseconds`] for an interval of 0. After stepping: [`Error::Agent`]
    /// with [`Error::Overflow`] when an agent's finite input overflowed (magnitudes near
    /// `f64::MAX`); the columns then hold every agent's stepped state, the overflowing agent's
    /// non-finite.
    fn step_batch(
        &self,
        batch: &mut Batch<'_, N>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = prepare(self, batch, actions, interval)?;
        step_blocks(self, batch.columns_mut(), actions.columns(), schedule);
        check_output(self, batch)
    }

    /// [`BatchStep::step_batch`] with the agents split into chunks of
    /// [`BatchStep::PARALLEL_CHUNK`] across the threads of the current rayon pool.
    /// The results are bit for bit those of `step_batch` on any number of threads.
    ///
    /// # Errors
    /// As [`BatchStep::step_batch`].
    #[cfg(feature = "parallel")]
    fn step_batch_par(
        &self,
        batch: &mut Batch<'_, N>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = prepare(self, batch, actions, interval)?;
        crate::par_for_each_chunk(
            Work {
                states: batch.columns_mut(),
                actions: actions.columns(),
            },
            Self::PARALLEL_CHUNK,
            &|work: Work<'_, N>| step_blocks(self, work.states, work.actions, schedule),
        );
        check_output(self, batch)
    }
}

/// The columns with their names, in `order`.
fn named<'a, const N: usize>(
    names: [&'static str; N],
    order: [usize; N],
    columns: &[&'a [f64]; N],
) -> Vec<(&'static str, &'a [f64])> {
    order.iter().map(|&i| (names[i], columns[i])).collect()
}

/// Validation after stepping: an agent whose finite input overflowed (the state columns in
/// the model's check order).
fn check_output<M: BatchStep<N>, const N: usize>(_model: &M, batch: &Batch<'_, N>) -> Result<()> {
    check_output_columns(&named(M::STATE_COLUMNS, M::CHECK_ORDER, &batch.columns()))
}

/// Validation before stepping: lengths, finiteness (state columns, then actions), the schedule.
fn prepare<M: BatchStep<N>, const N: usize>(
    model: &M,
    batch: &Batch<'_, N>,
    actions: ActionColumns<'_>,
    interval: Option<u32>,
) -> Result<Schedule> {
    let n = batch.len();
    let states = batch.columns();
    let actions = actions.columns();
    let lengths = M::STATE_COLUMNS
        .iter()
        .zip(states.iter().map(|c| c.len()))
        .chain(
            M::ACTION_COLUMNS
                .iter()
                .zip(actions.iter().map(|c| c.len())),
        );
    for (&field, got) in lengths {
        if got != n {
            return Err(Error::BatchLength {
                field,
                expected: n,
                got,
            });
        }
    }
    let mut columns = named(M::STATE_COLUMNS, M::CHECK_ORDER, &states);
    columns.extend(M::ACTION_COLUMNS.into_iter().zip(actions));
    check_finite_columns(&columns)?;
    Schedule::with_delta_t(
        resolve_interval(interval, model.interval())?,
        model.delta_t(),
    )
}

/// The block loop: consecutive blocks of at most [`LANES`] agents through the model's kernel.
fn step_blocks<M: BatchStep<N>, const N: usize>(
    model: &M,
    mut states: [&mut [f64]; N],
    actions: [&[f64]; 2],
    schedule: Schedule,
) {
    let n = states.first().map_or(0, |c| c.len());
    let mut start = 0;
    while start < n {
        let end = (start + LANES).min(n);
        let block = states.each_mut().map(|c| &mut c[start..end]);
        model.step_block(block, actions.map(|c| &c[start..end]), schedule);
        start = end;
    }
}

/// A chunk of a batch: its states and their actions.
#[cfg(feature = "parallel")]
struct Work<'a, const N: usize> {
    states: [&'a mut [f64]; N],
    actions: [&'a [f64]; 2],
}

#[cfg(feature = "parallel")]
impl<const N: usize> Columns for Work<'_, N> {
    fn len(&self) -> usize {
        self.states.first().map_or(0, |c| c.len())
    }

    fn split_at(self, mid: usize) -> (Self, Self) {
        let mut right: [&mut [f64]; N] = core::array::from_fn(|_| -> &mut [f64] { &mut [] });
        let mut i = 0;
        let left = self.states.map(|c| {
            let (l, r) = c.split_at_mut(mid);
            right[i] = r;
            i += 1;
            l
        });
        (
            Work {
                states: left,
                actions: self.actions.map(|c| &c[..mid]),
            },
            Work {
                states: right,
                actions: self.actions.map(|c| &c[mid..]),
            },
        )
    }
}

/// Checks that every number of every column is finite.
///
/// The error names the lowest agent index with a non-finite number and, for that agent, the
/// first such column in the order given (the order the scalar `validate` checks its fields, so
/// that the field matches what stepping that agent alone reports).
///
/// # Errors
/// [`Error::Agent`] wrapping [`Error::NonFinite`].
pub fn check_finite_columns(columns: &[(&'static str, &[f64])]) -> Result<()> {
    // A fast pass that vectorizes: most batches are clean.
    if columns
        .iter()
        .all(|(_, c)| c.iter().fold(true, |ok, v| ok & v.is_finite()))
    {
        return Ok(());
    }
    let index = columns
        .iter()
        .filter_map(|(_, c)| c.iter().position(|v| !v.is_finite()))
        .min()
        .unwrap_or(0);
    for &(field, column) in columns {
        let value = column[index];
        if !value.is_finite() {
            return Err(Error::Agent {
                index,
                source: Box::new(Error::NonFinite { field, value }),
            });
        }
    }
    Ok(())
}

/// Checks that every number of the columns a step wrote is finite, the batch counterpart of
/// [`kinetics2d_state::State::validate_output`].
///
/// # Errors
/// [`Error::Agent`] wrapping [`Error::Overflow`] for the lowest agent index with a
/// non-finite output.
pub fn check_output_columns(columns: &[(&'static str, &[f64])]) -> Result<()> {
    check_finite_columns(columns).map_err(|e| match e {
        Error::Agent { index, source } => match *source {
            Error::NonFinite { field, .. } => Error::Agent {
                index,
                source: Box::new(Error::Overflow { field }),
            },
            other => Error::Agent {
                index,
                source: Box::new(other),
            },
        },
        other => other,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_lowest_agent_then_first_field() {
        let x = [0.0, 1.0, f64::NAN, 3.0];
        let y = [0.0, f64::INFINITY, 2.0, 3.0];
        let err = check_finite_columns(&[("x", &x), ("y", &y)]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "agent 1: y must be a finite number, got inf"
        );
        let err = check_output_columns(&[("x", &x), ("y", &[0.0; 4])]).unwrap_err();
        assert!(matches!(
            err,
            Error::Agent { index: 2, ref source } if **source == Error::Overflow { field: "x" }
        ));
        assert_eq!(check_finite_columns(&[("x", &[1.0, 2.0])]), Ok(()));
    }

    #[test]
    fn batch_views() {
        let (mut a, mut b) = ([1.0, 2.0], [3.0, 4.0]);
        let mut batch = Batch::new([&mut a, &mut b]);
        assert_eq!(batch.len(), 2);
        batch.columns_mut()[1][0] = 5.0;
        assert_eq!(batch.column(1), &[5.0, 4.0]);
        let actions = ActionColumns::new(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0]).range(1, 3);
        assert_eq!(actions.columns(), [&[2.0, 3.0][..], &[5.0, 6.0][..]]);
    }
}
