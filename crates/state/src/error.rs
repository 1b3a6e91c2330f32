//! The typed error of the workspace: every bad input names the field it came from.

/// An input that a model, a range or a trajectory refuses.
///
/// Every variant names the offending field (as the seed API and the command line call it), so
/// that a message alone tells the user what to fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A number that must be finite is NaN or infinite.
    #[error("{field} must be a finite number, got {}", Compact(*.value))]
    NonFinite {
        /// The field's name, e.g. `"speed"` or `"lf"`.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must be strictly positive (a mass, a length, an inertia) is not.
    #[error("{field} must be greater than zero, got {}", Compact(*.value))]
    NotPositive {
        /// The field's name.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A quantity that must not be negative is negative.
    #[error("{field} must not be negative, got {}", Compact(*.value))]
    Negative {
        /// The field's name.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A range that the strict constructor refuses (min not below max, or a negative magnitude).
    #[error(
        "{field} must be a pair (min, max) with min < max{extra}, got ({}, {})",
        Compact(*.min),
        Compact(*.max)
    )]
    InvalidRange {
        /// The field's name, e.g. `"speed_range"`.
        field: &'static str,
        /// The lower end given.
        min: f64,
        /// The upper end given.
        max: f64,
        /// Extra condition text, e.g. `" and min >= 0"`.
        extra: &'static str,
    },
    /// A millisecond field (interval, `delta_t`, a frame difference) that is not a whole
    /// number of at least 1 ms.
    #[error("{field} must be a whole number of milliseconds >= 1, got {value}")]
    InvalidMilliseconds {
        /// The field's name, e.g. `"interval"`.
        field: &'static str,
        /// The value given.
        value: i64,
    },
    /// A state whose frame does not increase over its predecessor's.
    #[error("frame {frame} (state {index}) does not increase over the previous frame {previous}")]
    NonIncreasingFrame {
        /// Index of the refused state in the sequence.
        index: usize,
        /// Its frame, ms.
        frame: i64,
        /// The previous state's frame, ms.
        previous: i64,
    },
    /// A step whose result is not finite although its input was: the input magnitudes are too
    /// large for f64 arithmetic (e.g. speeds near `f64::MAX`).
    #[error("{field} overflowed: the input magnitudes are too large for f64 arithmetic")]
    Overflow {
        /// The output field that is not finite.
        field: &'static str,
    },
    /// Columns of a batch (structure-of-arrays step) that differ in length.
    #[error("batch column {field} has {got} entries, expected {expected} (one per agent)")]
    BatchLength {
        /// The column's name, e.g. `"speed"` or `"steer"`.
        field: &'static str,
        /// The number of agents (the length of the first column).
        expected: usize,
        /// The column's length.
        got: usize,
    },
    /// An error of one agent of a batch: `source` names the field, `index` the agent.
    #[error("agent {index}: {source}")]
    Agent {
        /// The agent's index in the batch.
        index: usize,
        /// What is wrong with it.
        source: Box<Error>,
    },
    /// A frame that would leave the range of `i64` milliseconds.
    #[error("frame {frame} plus interval {interval} ms overflows")]
    FrameOverflow {
        /// The frame, ms.
        frame: i64,
        /// The interval, ms.
        interval: u32,
    },
}

/// The result type of the workspace.
pub type Result<T> = core::result::Result<T, Error>;

/// An f64 shown for a message: as `Display` writes it (`-3`, `0.25`), but in exponent form
/// (`-1e308`, `5e-324`) where `Display` would write more than 17 digits, so that an absurd input
/// still gives a one-line message of reasonable length.
#[derive(Debug, Clone, Copy)]
pub struct Compact(pub f64);

impl core::fmt::Display for Compact {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let v = self.0;
        let a = v.abs();
        if a.is_finite() && a != 0.0 && !(1e-5..1e16).contains(&a) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// Returns `value` if it is finite, otherwise [`Error::NonFinite`] naming `field`.
///
/// # Errors
/// [`Error::NonFinite`] for NaN and ±∞.
#[inline]
pub fn check_finite(field: &'static str, value: f64) -> Result<f64> {
    value
        .is_finite()
        .then_some(value)
        .ok_or(Error::NonFinite { field, value })
}

/// Returns `value` if it is at least 1 ms: the check of every interval and sub-step.
///
/// # Errors
/// [`Error::InvalidMilliseconds`] for 0 ms.
#[inline]
pub fn check_milliseconds(field: &'static str, value: u32) -> Result<u32> {
    (value > 0)
        .then_some(value)
        .ok_or(Error::InvalidMilliseconds { field, value: 0 })
}

/// Returns `value` if it is finite and greater than zero.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::NotPositive`].
#[inline]
pub fn check_positive(field: &'static str, value: f64) -> Result<f64> {
    check_finite(field, value)?;
    (value > 0.0)
        .then_some(value)
        .ok_or(Error::NotPositive { field, value })
}

/// Returns `value` if it is finite and not negative.
///
/// # Errors
/// [`Error::NonFinite`] or [`Error::Negative`].
#[inline]
pub fn check_non_negative(field: &'static str, value: f64) -> Result<f64> {
    check_finite(field, value)?;
    (value >= 0.0)
        .then_some(value)
        .ok_or(Error::Negative { field, value })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_field() {
        let err = check_positive("mass", -1.0).unwrap_err();
        assert_eq!(err.to_string(), "mass must be greater than zero, got -1");
        assert_eq!(
            check_positive("mass", -1e308).unwrap_err().to_string(),
            "mass must be greater than zero, got -1e308"
        );
        assert_eq!(
            check_non_negative("T_sb", -0.25).unwrap_err().to_string(),
            "T_sb must not be negative, got -0.25"
        );
        assert_eq!(Compact(5e-324).to_string(), "5e-324");
        assert_eq!(Compact(-3.0).to_string(), "-3");
        assert_eq!(Compact(f64::INFINITY).to_string(), "inf");
        let err = check_finite("lf", f64::NAN).unwrap_err();
        assert!(err.to_string().starts_with("lf must be a finite number"));
        let err = check_non_negative("mass_height", -0.5).unwrap_err();
        assert!(err.to_string().contains("mass_height"));
        assert_eq!(check_non_negative("mass_height", 0.0), Ok(0.0));
        assert!(check_positive("I_z", f64::INFINITY).is_err());
    }
}
