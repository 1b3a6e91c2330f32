//! Shared pieces of the structure-of-arrays batch APIs: the action columns of the single-track
//! models and the validation every batch runs before it steps.

use crate::{Error, Result};

/// The actions of a batch of single-track agents, one column per field (agent `i` is
/// `(accel[i], steer[i])`), held for the step like [`crate::VehicleAction`].
#[derive(Debug, Clone, Copy)]
pub struct ActionColumns<'a> {
    /// Longitudinal acceleration per agent, m/s².
    pub accel: &'a [f64],
    /// Steering angle per agent, rad.
    pub steer: &'a [f64],
}

impl<'a> ActionColumns<'a> {
    /// The columns `accel` and `steer`.
    #[must_use]
    pub fn new(accel: &'a [f64], steer: &'a [f64]) -> Self {
        Self { accel, steer }
    }

    /// The columns in the order [`crate::Action::validate`] of [`crate::VehicleAction`] checks them.
    #[must_use]
    pub fn columns(&self) -> [(&'static str, &'a [f64]); 2] {
        [("accel", self.accel), ("steer", self.steer)]
    }

    /// Agents `[start, end)` of the columns.
    #[must_use]
    pub fn range(&self, start: usize, end: usize) -> Self {
        Self {
            accel: &self.accel[start..end],
            steer: &self.steer[start..end],
        }
    }
}

/// Checks that every column has `expected` entries.
///
/// # Errors
/// [`Error::BatchLength`] naming the first column that does not.
pub fn check_lengths(expected: usize, columns: &[(&'static str, usize)]) -> Result<()> {
    for &(field, got) in columns {
        if got != expected {
            return Err(Error::BatchLength {
                field,
                expected,
                got,
            });
        }
    }
    Ok(())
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
/// [`crate::State::validate_output`].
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
    fn lengths() {
        assert_eq!(check_lengths(2, &[("x", 2), ("y", 2)]), Ok(()));
        let err = check_lengths(2, &[("x", 2), ("steer", 3)]).unwrap_err();
        assert_eq!(
            err.to_string(),
            "batch column steer has 3 entries, expected 2 (one per agent)"
        );
    }
}
