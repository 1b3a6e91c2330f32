//! Speed, acceleration and steering ranges: the documented lenient rule and a strict one.
//!
//! The seed API (tactics2d) accepts a range as a number, a pair `(min, max)`, or nothing:
//! - nothing means no constraint;
//! - a number `f` means `[0, f]` for the point mass (its speed and acceleration are magnitudes,
//!   [`RangeKind::Magnitude`]) and `[-f, f]` for the single-track models
//!   ([`RangeKind::Symmetric`]); a negative number means no constraint;
//! - a pair is kept as given for the single-track models, and for the point mass each end is
//!   first raised to 0; a pair whose min is not below its max means no constraint.
//!
//! [`RangeSpec::lenient`] implements exactly that rule. [`RangeSpec::strict`] returns an
//! [`Error::InvalidRange`] wherever the lenient rule would silently drop the constraint.
//! Both refuse non-finite numbers.

use crate::error::{Compact, Error, Result, check_finite};

/// A closed interval `[min, max]` of finite numbers with `min <= max`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(try_from = "[f64; 2]", into = "[f64; 2]"))]
pub struct Bounds {
    min: f64,
    max: f64,
}

impl Bounds {
    /// Builds `[min, max]`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] if an end is not finite, [`Error::InvalidRange`] if `min > max`.
    pub fn new(field: &'static str, min: f64, max: f64) -> Result<Self> {
        check_finite(field, min)?;
        check_finite(field, max)?;
        if min > max {
            return Err(Error::InvalidRange {
                field,
                min,
                max,
                extra: "",
            });
        }
        Ok(Self { min, max })
    }

    /// The lower end.
    #[must_use]
    #[inline]
    pub fn min(self) -> f64 {
        self.min
    }

    /// The upper end.
    #[must_use]
    #[inline]
    pub fn max(self) -> f64 {
        self.max
    }

    /// Clamps `value` onto the interval (NaN stays NaN; callers validate first).
    #[must_use]
    #[inline]
    pub fn clamp(self, value: f64) -> f64 {
        // `f64::clamp` without its `min <= max` assertion (the constructor guarantees it): the
        // same result, and no panic path inside the models' vectorized lane loops.
        let v = if value < self.min { self.min } else { value };
        if v > self.max { self.max } else { v }
    }

    /// Whether `value` lies in `[min, max]`.
    #[must_use]
    #[inline]
    pub fn contains(self, value: f64) -> bool {
        self.min <= value && value <= self.max
    }
}

impl TryFrom<[f64; 2]> for Bounds {
    type Error = Error;
    fn try_from([min, max]: [f64; 2]) -> Result<Self> {
        Self::new("range", min, max)
    }
}

impl From<Bounds> for [f64; 2] {
    fn from(bounds: Bounds) -> Self {
        [bounds.min, bounds.max]
    }
}

/// Clamps `value` onto `bounds` when there are bounds.
#[must_use]
#[inline]
pub fn clamp_opt(bounds: Option<Bounds>, value: f64) -> f64 {
    match bounds {
        Some(b) => b.clamp(value),
        None => value,
    }
}

/// How a single number `f` is read as a range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RangeKind {
    /// `[0, f]`: the point mass's speed and acceleration magnitudes. Pairs are raised to 0.
    Magnitude,
    /// `[-f, f]`: the single-track models' speed, acceleration and steering.
    Symmetric,
}

/// A range as a user writes it: nothing, one number, or a pair.
///
/// With the `serde` feature it reads and writes `null`, a number or a pair `[min, max]`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum RangeSpec {
    /// No constraint.
    #[default]
    Unbounded,
    /// One number `f`: `[0, f]` or `[-f, f]` by [`RangeKind`].
    Scalar(f64),
    /// A pair `(min, max)`.
    Pair(f64, f64),
}

impl From<f64> for RangeSpec {
    fn from(value: f64) -> Self {
        Self::Scalar(value)
    }
}

impl From<(f64, f64)> for RangeSpec {
    fn from((min, max): (f64, f64)) -> Self {
        Self::Pair(min, max)
    }
}

impl From<[f64; 2]> for RangeSpec {
    fn from([min, max]: [f64; 2]) -> Self {
        Self::Pair(min, max)
    }
}

impl<T: Into<RangeSpec>> From<Option<T>> for RangeSpec {
    fn from(value: Option<T>) -> Self {
        value.map_or(Self::Unbounded, Into::into)
    }
}

impl RangeSpec {
    /// The documented tactics2d rule: a negative number or an empty pair means no constraint.
    ///
    /// # Errors
    /// [`Error::NonFinite`] when a number is NaN or infinite (never silently dropped).
    ///
    /// ```
    /// use kinetics2d_state::{RangeKind, RangeSpec};
    /// let speed = RangeSpec::Scalar(5.0).lenient("speed_range", RangeKind::Magnitude).unwrap();
    /// assert_eq!(speed.map(|b| (b.min(), b.max())), Some((0.0, 5.0)));
    /// let steer = RangeSpec::Pair(0.5, -0.5).lenient("steer_range", RangeKind::Symmetric).unwrap();
    /// assert_eq!(steer, None);
    /// ```
    pub fn lenient(self, field: &'static str, kind: RangeKind) -> Result<Option<Bounds>> {
        match self.finite(field)? {
            Self::Unbounded => Ok(None),
            Self::Scalar(f) if f < 0.0 => Ok(None),
            Self::Scalar(f) => {
                let min = match kind {
                    RangeKind::Magnitude => 0.0,
                    RangeKind::Symmetric => -f,
                };
                Bounds::new(field, min, f).map(Some)
            }
            Self::Pair(lo, hi) => {
                let (lo, hi) = match kind {
                    RangeKind::Magnitude => (lo.max(0.0), hi.max(0.0)),
                    RangeKind::Symmetric => (lo, hi),
                };
                if lo >= hi {
                    Ok(None)
                } else {
                    Bounds::new(field, lo, hi).map(Some)
                }
            }
        }
    }

    /// `self` if every number of it is finite (a pair's `min` checked first).
    ///
    /// # Errors
    /// [`Error::NonFinite`] naming `field`.
    fn finite(self, field: &'static str) -> Result<Self> {
        match self {
            Self::Unbounded => {}
            Self::Scalar(f) => {
                check_finite(field, f)?;
            }
            Self::Pair(lo, hi) => {
                check_finite(field, lo)?;
                check_finite(field, hi)?;
            }
        }
        Ok(self)
    }

    /// Like [`RangeSpec::lenient`], but an error wherever the lenient rule would drop the
    /// constraint or change the numbers given: a negative scalar, a pair with `min >= max`, and
    /// for a magnitude range a negative end.
    ///
    /// # Errors
    /// [`Error::NonFinite`] or [`Error::InvalidRange`].
    ///
    /// ```
    /// use kinetics2d_state::{RangeKind, RangeSpec};
    /// assert!(RangeSpec::Pair(3.0, 1.0).strict("accel_range", RangeKind::Symmetric).is_err());
    /// assert!(RangeSpec::Scalar(-1.0).strict("speed_range", RangeKind::Magnitude).is_err());
    /// ```
    pub fn strict(self, field: &'static str, kind: RangeKind) -> Result<Option<Bounds>> {
        let invalid = |min, max, extra| {
            Err(Error::InvalidRange {
                field,
                min,
                max,
                extra,
            })
        };
        match self.finite(field)? {
            Self::Scalar(f) if f < 0.0 => invalid(-f, f, ""),
            Self::Pair(lo, hi) if kind == RangeKind::Magnitude && lo < 0.0 => {
                invalid(lo, hi, " and min >= 0")
            }
            Self::Pair(lo, hi) if lo >= hi => invalid(lo, hi, ""),
            _ => self.lenient(field, kind),
        }
    }

    /// Whether the lenient rule turns this specification into "no constraint" although the
    /// user wrote one (a negative number, or an empty pair). The command line warns then.
    #[must_use]
    pub fn is_dropped_by_lenient_rule(self, kind: RangeKind) -> bool {
        !matches!(self, Self::Unbounded) && matches!(self.lenient("range", kind), Ok(None))
    }

    /// The words of the warning the command line and Python give when the lenient rule drops
    /// this range (`None` when it does not): e.g. "`speed_range [30, 0]` means no constraint
    /// (min not below max)".
    ///
    /// ```
    /// use kinetics2d_state::{RangeKind, RangeSpec};
    /// let note = RangeSpec::Pair(30.0, 0.0).dropped_note("speed_range", RangeKind::Symmetric);
    /// assert_eq!(note.as_deref(), Some("speed_range [30, 0] means no constraint (min not below max)"));
    /// assert_eq!(RangeSpec::Scalar(3.0).dropped_note("accel_range", RangeKind::Symmetric), None);
    /// ```
    #[must_use]
    pub fn dropped_note(self, field: &str, kind: RangeKind) -> Option<String> {
        if !self.is_dropped_by_lenient_rule(kind) {
            return None;
        }
        Some(match self {
            Self::Scalar(f) => format!(
                "{field} {} means no constraint (negative number)",
                Compact(f)
            ),
            Self::Pair(lo, hi) if kind == RangeKind::Magnitude && (lo < 0.0 || hi < 0.0) => {
                format!(
                    "{field} [{}, {}] means no constraint (min not below max once negative ends are \
                 raised to 0)",
                    Compact(lo),
                    Compact(hi)
                )
            }
            Self::Pair(lo, hi) => format!(
                "{field} [{}, {}] means no constraint (min not below max)",
                Compact(lo),
                Compact(hi)
            ),
            Self::Unbounded => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamp_opt_passes_through_without_bounds() {
        assert_eq!(clamp_opt(None, 7.0), 7.0);
        let b = Bounds::new("r", 0.0, 5.0).unwrap();
        assert_eq!(clamp_opt(Some(b), 7.0), 5.0);
        assert_eq!(clamp_opt(Some(b), -1.0), 0.0);
    }

    #[test]
    fn dropped_detection() {
        assert!(RangeSpec::Scalar(-1.0).is_dropped_by_lenient_rule(RangeKind::Symmetric));
        assert!(RangeSpec::Pair(2.0, 2.0).is_dropped_by_lenient_rule(RangeKind::Symmetric));
        assert!(!RangeSpec::Unbounded.is_dropped_by_lenient_rule(RangeKind::Symmetric));
        assert!(!RangeSpec::Scalar(1.0).is_dropped_by_lenient_rule(RangeKind::Magnitude));
        assert!(RangeSpec::Pair(-5.0, -1.0).is_dropped_by_lenient_rule(RangeKind::Magnitude));
    }

    #[test]
    fn bounds_refuse_nan_and_reversed() {
        assert!(Bounds::new("r", f64::NAN, 1.0).is_err());
        assert!(Bounds::new("r", 2.0, 1.0).is_err());
        assert!(Bounds::new("r", 1.0, 1.0).is_ok());
    }
}
