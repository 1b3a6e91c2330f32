//! The in-place batch steps over float64 numpy columns.
//!
//! Each column is borrowed as a contiguous `&mut [f64]` (a `TypeError` names a column that is
//! not a one-dimensional float64 numpy array, a `ValueError` one that is not writable,
//! not contiguous, aliased to another column, or of the wrong length). The agents are then
//! stepped with the GIL released, in parallel over rayon's threads with the `parallel` feature,
//! through every model's structure-of-arrays `step_batch_par` (vectorized for the kinematic and
//! dynamic models; it validates every agent before stepping). On an error (which names the
//! lowest agent index and the field) no column is changed, except for an overflow found while
//! stepping, which leaves the columns stepped (as the model crates document).

use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadwriteArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::type_name;

fn array<'a, 'py>(
    obj: &'a Bound<'py, PyAny>,
    name: &str,
) -> PyResult<&'a Bound<'py, PyArray1<f64>>> {
    obj.cast::<PyArray1<f64>>().map_err(|_| {
        let dtype = obj
            .getattr("dtype")
            .map_or_else(|_| String::new(), |d| format!(" of dtype {d}"));
        PyTypeError::new_err(format!(
            "{name} must be a one-dimensional float64 numpy array, got {}{dtype}",
            type_name(obj)
        ))
    })
}

/// A state column, borrowed for writing.
pub fn column_mut<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
) -> PyResult<PyReadwriteArray1<'py, f64>> {
    let a = array(obj, name)?;
    let rw = a.try_readwrite().map_err(|e| {
        PyValueError::new_err(format!(
            "{name} cannot be written in place ({e}): pass a writable array, distinct from the \
             other columns"
        ))
    })?;
    if rw.as_slice().is_err() {
        return Err(PyValueError::new_err(format!(
            "{name} must be contiguous (use numpy.ascontiguousarray)"
        )));
    }
    Ok(rw)
}

/// An action column, borrowed for reading.
pub fn column<'py>(obj: &Bound<'py, PyAny>, name: &str) -> PyResult<PyReadonlyArray1<'py, f64>> {
    let a = array(obj, name)?;
    let ro = a.try_readonly().map_err(|e| {
        PyValueError::new_err(format!(
            "{name} cannot be read ({e}): it is written elsewhere"
        ))
    })?;
    if ro.as_slice().is_err() {
        return Err(PyValueError::new_err(format!(
            "{name} must be contiguous (use numpy.ascontiguousarray)"
        )));
    }
    Ok(ro)
}

/// Checks that every column has the length of the first.
pub fn check_lengths(columns: &[(&str, usize)]) -> PyResult<usize> {
    let (first, n) = columns[0];
    for &(name, len) in &columns[1..] {
        if len != n {
            return Err(PyValueError::new_err(format!(
                "{name} has length {len}, expected {n} (the length of {first})"
            )));
        }
    }
    Ok(n)
}

/// Borrows the state columns `states` for writing and the action columns `actions` for
/// reading (each named for errors, in this order), checks that they all have the length of
/// the first, and calls `f` on their slices.
///
/// # Errors
/// A `TypeError` or `ValueError` naming the first bad column ([`column_mut`], [`column`],
/// [`check_lengths`]).
pub fn in_place<'py, const S: usize, const A: usize, R>(
    states: [(&Bound<'py, PyAny>, &str); S],
    actions: [(&Bound<'py, PyAny>, &str); A],
    f: impl FnOnce([&mut [f64]; S], [&[f64]; A]) -> R,
) -> PyResult<R> {
    let mut written = Vec::with_capacity(S);
    for (obj, name) in states {
        written.push(column_mut(obj, name)?);
    }
    let mut read = Vec::with_capacity(A);
    for (obj, name) in actions {
        read.push(column(obj, name)?);
    }
    let mut state_slices = Vec::with_capacity(S);
    for rw in &mut written {
        state_slices.push(rw.as_slice_mut()?);
    }
    let mut action_slices = Vec::with_capacity(A);
    for ro in &read {
        action_slices.push(ro.as_slice()?);
    }
    let lengths: Vec<(&str, usize)> = states
        .iter()
        .map(|&(_, name)| name)
        .zip(state_slices.iter().map(|c| c.len()))
        .chain(
            actions
                .iter()
                .map(|&(_, name)| name)
                .zip(action_slices.iter().map(|c| c.len())),
        )
        .collect();
    check_lengths(&lengths)?;
    let counted = || PyValueError::new_err("internal error: a column was lost");
    let state_slices: [&mut [f64]; S] = state_slices.try_into().map_err(|_| counted())?;
    let action_slices: [&[f64]; A] = action_slices.try_into().map_err(|_| counted())?;
    Ok(f(state_slices, action_slices))
}
