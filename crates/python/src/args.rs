//! Conversions of Python arguments: ranges, milliseconds, pairs, backends, errors.
//!
//! A wrong Python type is a `TypeError` naming the parameter; a value the models refuse is a
//! `ValueError` carrying [`kinetics2d_state::Error`]'s message, which names the field.

use kinetics2d_state::{Bounds, Error};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyFloat, PyInt, PyString, PyTuple};

/// A model error as a Python `ValueError` (the message names the field).
pub fn value_error(error: &Error) -> PyErr {
    PyValueError::new_err(error.to_string())
}

/// The Python type name of `obj`, for messages.
pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "?".to_owned(), |n| n.to_string())
}

/// A float from any Python number (int, float, numpy scalar); `TypeError` naming `name`.
#[inline]
pub fn number(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    // The common case first: a Python float (an exact one is one pointer comparison).
    if let Ok(f) = obj.cast_exact::<PyFloat>() {
        return Ok(f.value());
    }
    number_slow(obj, name)
}

/// [`number`] for anything but an exact `float`: subclasses, ints, numpy scalars.
#[inline(never)]
fn number_slow(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<f64> {
    if let Ok(f) = obj.cast::<PyFloat>() {
        return Ok(f.value());
    }
    if obj.is_instance_of::<PyBool>() || obj.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!(
            "{name} must be a number, got {}",
            type_name(obj)
        )));
    }
    obj.extract::<f64>().map_err(|_| {
        PyTypeError::new_err(format!("{name} must be a number, got {}", type_name(obj)))
    })
}

/// A built range back as Python sees it: `None` or `(min, max)`.
pub fn bounds_tuple(bounds: Option<Bounds>) -> Option<(f64, f64)> {
    bounds.map(|b| (b.min(), b.max()))
}

/// A whole number of milliseconds of at least 1, for `interval`.
pub fn millis(value: i64, name: &'static str) -> PyResult<u32> {
    u32::try_from(value)
        .ok()
        .filter(|&v| v >= 1)
        .ok_or_else(|| value_error(&Error::InvalidMilliseconds { field: name, value }))
}

/// An optional step interval (omitted or None: the model's).
pub fn interval(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<u32>> {
    opt_integer(obj, "interval")?
        .map(|v| millis(v, "interval"))
        .transpose()
}

/// A pair of numbers from any sequence of two (tuple, list, numpy array).
#[inline]
pub fn pair(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(f64, f64)> {
    // The common case first: a tuple of two floats, read without new references.
    if let Ok(t) = obj.cast_exact::<PyTuple>() {
        if t.len() == 2 {
            let (a, b) = (t.get_borrowed_item(0)?, t.get_borrowed_item(1)?);
            if let (Ok(a), Ok(b)) = (a.cast_exact::<PyFloat>(), b.cast_exact::<PyFloat>()) {
                return Ok((a.value(), b.value()));
            }
        }
    }
    pair_slow(obj, name)
}

/// [`pair`] for anything but an exact tuple of two exact floats.
#[inline(never)]
fn pair_slow(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(f64, f64)> {
    let bad = || {
        PyTypeError::new_err(format!(
            "{name} must be a pair (x, y) of two numbers, got {}",
            type_name(obj)
        ))
    };
    if let Ok(t) = obj.cast::<PyTuple>() {
        if t.len() == 2 {
            return Ok((
                number(&t.get_item(0)?, name)?,
                number(&t.get_item(1)?, name)?,
            ));
        }
        return Err(bad());
    }
    if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(bad());
    }
    match obj.len() {
        Ok(2) => Ok((
            number(&obj.get_item(0).map_err(|_| bad())?, name)?,
            number(&obj.get_item(1).map_err(|_| bad())?, name)?,
        )),
        _ => Err(bad()),
    }
}

/// A float argument with a default when omitted or None.
pub fn number_or(obj: Option<&Bound<'_, PyAny>>, name: &str, default: f64) -> PyResult<f64> {
    match obj.filter(|o| !o.is_none()) {
        Some(o) => number(o, name),
        None => Ok(default),
    }
}

/// An optional float argument (omitted or None: `None`).
pub fn opt_number(obj: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<f64>> {
    obj.filter(|o| !o.is_none())
        .map(|o| number(o, name))
        .transpose()
}

/// An integer argument (a Python int or numpy integer; a float is a `TypeError`).
pub fn integer(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<i64> {
    let bad = || {
        PyTypeError::new_err(format!(
            "{name} must be an integer (milliseconds), got {}",
            type_name(obj)
        ))
    };
    if let Ok(i) = obj.cast_exact::<PyInt>() {
        return i.extract::<i64>().map_err(|_| bad());
    }
    if obj.is_instance_of::<PyFloat>() || obj.is_instance_of::<PyString>() {
        return Err(bad());
    }
    obj.extract::<i64>().map_err(|_| bad())
}

/// An optional integer argument (omitted or None: `None`).
pub fn opt_integer(obj: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<i64>> {
    obj.filter(|o| !o.is_none())
        .map(|o| integer(o, name))
        .transpose()
}
