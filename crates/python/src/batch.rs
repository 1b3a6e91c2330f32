//! The in-place batch steps over float64 numpy columns.
//!
//! Each column is borrowed as a contiguous `&mut [f64]` (a `TypeError` names a column that is
//! not a one-dimensional float64 numpy array, a `ValueError` one that is not writable,
//! not contiguous, aliased to another column, or of the wrong length). The agents are then
//! stepped with the GIL released, in parallel over rayon's threads with the `parallel` feature:
//! the kinematic and dynamic models through their vectorized structure-of-arrays
//! `step_batch_par` (which validates every agent before stepping), the point mass and the drift
//! model with [`run`] over the scalar step. On an error (which names the lowest agent index and
//! the field) no column is changed, except for an overflow found while stepping a Rust batch,
//! which leaves the columns stepped (as the model crates document).

use kinetics2d_state::{Error, State};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray1, PyReadwriteArray1};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::type_name;

/// Agents below this count are stepped on the calling thread (a rayon task costs more).
#[cfg(feature = "parallel")]
const MIN_PARALLEL: usize = 512;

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

/// Steps agents `0..n` with `step` (reading its inputs by index), returning the new states in
/// order or the lowest agent's error as a `ValueError` naming the agent and the field.
pub fn run<F>(py: Python<'_>, n: usize, step: F) -> PyResult<Vec<State>>
where
    F: Fn(usize) -> Result<State, Error> + Sync + Send,
{
    let results: Vec<Result<State, Error>> = py.detach(|| {
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            if n >= MIN_PARALLEL {
                return (0..n)
                    .into_par_iter()
                    .with_min_len(MIN_PARALLEL / 2)
                    .map(&step)
                    .collect();
            }
        }
        (0..n).map(&step).collect()
    });
    let mut states = Vec::with_capacity(n);
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(s) => states.push(s),
            Err(e) => return Err(PyValueError::new_err(format!("agent {i}: {e}"))),
        }
    }
    Ok(states)
}
