//! What every model is built from: the timing rules (interval, sub-step), the normalised
//! limits, and [`ModelCore`], which holds them beside the model's parameters.
//!
//! These are the common rules of docs/semantics.md §1, written once: every model's constructor
//! reads its ranges through [`VehicleLimits::new`] and its interval and sub-step through
//! [`ModelCore::new`], and [`crate::PhysicsModel`] answers `params`, `limits`, `interval` and
//! `delta_t` from the core.

#[cfg(doc)]
use crate::error::Error;
use crate::error::Result;
use crate::model::VehicleAction;
use crate::range::{Bounds, RangeKind, RangeSpec, clamp_opt};

/// Default sub-step, ms (tactics2d's `_DELTA_T`).
pub const DEFAULT_DELTA_T_MS: u32 = 5;
/// Smallest sub-step, ms (tactics2d's `_MIN_DELTA_T`).
pub const MIN_DELTA_T_MS: u32 = 1;
/// Default step interval, ms.
pub const DEFAULT_INTERVAL_MS: u32 = 100;

/// Normalises a requested sub-step the way the seed API does: `None` is the default 5 ms;
/// otherwise `max(delta_t, 1)` then `min(·, interval)`.
///
/// A `None` is not clipped to the interval (as the seed), which changes nothing: the schedule
/// of an interval shorter than `delta_t` is one sub-step of the interval.
///
/// ```
/// use kinetics2d_state::normalize_delta_t;
/// assert_eq!(normalize_delta_t(None, 3), 5);
/// assert_eq!(normalize_delta_t(Some(0), 100), 1);
/// assert_eq!(normalize_delta_t(Some(-3), 100), 1);
/// assert_eq!(normalize_delta_t(Some(200), 100), 100);
/// ```
#[must_use]
pub fn normalize_delta_t(delta_t: Option<i64>, interval: u32) -> u32 {
    match delta_t {
        None => DEFAULT_DELTA_T_MS,
        Some(dt) => {
            let dt = dt
                .max(i64::from(MIN_DELTA_T_MS))
                .min(i64::from(interval.max(MIN_DELTA_T_MS)));
            // In range 1..=interval, so it fits in u32.
            u32::try_from(dt).unwrap_or(interval)
        }
    }
}

/// How a model's constructor reads a range the seed's rule would drop (docs/semantics.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum RangeRule {
    /// The documented tactics2d rule: a negative number or an empty pair means no constraint
    /// ([`RangeSpec::lenient`]).
    #[default]
    Lenient,
    /// An [`Error::InvalidRange`] wherever the lenient rule would drop or change a range
    /// ([`RangeSpec::strict`]).
    Strict,
}

impl RangeRule {
    /// `spec` read by this rule.
    ///
    /// # Errors
    /// [`Error::NonFinite`], and with [`RangeRule::Strict`] [`Error::InvalidRange`].
    pub fn apply(
        self,
        spec: RangeSpec,
        field: &'static str,
        kind: RangeKind,
    ) -> Result<Option<Bounds>> {
        match self {
            Self::Lenient => spec.lenient(field, kind),
            Self::Strict => spec.strict(field, kind),
        }
    }
}

/// A model's normalised ranges (`None`: no constraint). The point mass has no steering range,
/// and its speed and acceleration ranges bound magnitudes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct VehicleLimits {
    /// Front-wheel steering angle δ, rad.
    pub steer: Option<Bounds>,
    /// Speed, m/s (signed for the single-track models, a magnitude for the point mass).
    pub speed: Option<Bounds>,
    /// Acceleration, m/s² (longitudinal, or the norm of the point mass's vector).
    pub accel: Option<Bounds>,
}

impl VehicleLimits {
    /// The limits of the three ranges as given (`steer_range`, `speed_range`, `accel_range`),
    /// a single number read by `kind`, dropped ranges by `rule`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite end, and with [`RangeRule::Strict`]
    /// [`Error::InvalidRange`], each naming the range.
    pub fn new(
        kind: RangeKind,
        rule: RangeRule,
        [steer, speed, accel]: [RangeSpec; 3],
    ) -> Result<Self> {
        Ok(Self {
            steer: rule.apply(steer, "steer_range", kind)?,
            speed: rule.apply(speed, "speed_range", kind)?,
            accel: rule.apply(accel, "accel_range", kind)?,
        })
    }

    /// A single-track action clipped to the ranges: the acceleration, then the steering angle
    /// (docs/semantics.md §1).
    #[must_use]
    #[inline]
    pub fn clip(&self, action: VehicleAction) -> VehicleAction {
        VehicleAction {
            accel: clamp_opt(self.accel, action.accel),
            steer: clamp_opt(self.steer, action.steer),
        }
    }
}

/// What every model holds besides its own caches: the parameters it was built from, its
/// ranges as given and normalised, its default interval and its normalised sub-step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelCore<P> {
    params: P,
    ranges: [RangeSpec; 3],
    kind: RangeKind,
    limits: VehicleLimits,
    interval: u32,
    delta_t: u32,
}

impl<P> ModelCore<P> {
    /// The core of a model with the ranges `[steer_range, speed_range, accel_range]` as given
    /// (read by `kind` and `rule`, [`VehicleLimits::new`]), default interval `interval` (ms,
    /// ≥ 1) and requested sub-step `delta_t` (ms, normalised by [`normalize_delta_t`]).
    ///
    /// # Errors
    /// [`Error::InvalidMilliseconds`] for an interval of 0; as [`VehicleLimits::new`].
    pub fn new(
        params: P,
        (kind, rule): (RangeKind, RangeRule),
        ranges: [RangeSpec; 3],
        interval: u32,
        delta_t: Option<i64>,
    ) -> Result<Self> {
        crate::check_milliseconds("interval", interval)?;
        let limits = VehicleLimits::new(kind, rule, ranges)?;
        Ok(Self {
            params,
            ranges,
            kind,
            limits,
            interval,
            delta_t: normalize_delta_t(delta_t, interval),
        })
    }

    /// One line per range the lenient rule dropped although one was given
    /// ([`RangeSpec::dropped_note`]): what the command line prints and Python warns.
    #[must_use]
    pub fn range_notes(&self) -> Vec<String> {
        ["steer_range", "speed_range", "accel_range"]
            .into_iter()
            .zip(self.ranges)
            .filter_map(|(field, spec)| spec.dropped_note(field, self.kind))
            .collect()
    }

    /// The parameters the model was built from.
    #[must_use]
    #[inline]
    pub fn params(&self) -> &P {
        &self.params
    }

    /// The normalised limits.
    #[must_use]
    #[inline]
    pub fn limits(&self) -> &VehicleLimits {
        &self.limits
    }

    /// The default step interval, ms.
    #[must_use]
    #[inline]
    pub fn interval(&self) -> u32 {
        self.interval
    }

    /// The normalised sub-step, ms.
    #[must_use]
    #[inline]
    pub fn delta_t(&self) -> u32 {
        self.delta_t
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;

    #[test]
    fn limits_by_rule() {
        let specs = [
            RangeSpec::Scalar(0.5),
            RangeSpec::Pair(3.0, 1.0),
            RangeSpec::Unbounded,
        ];
        let lenient = VehicleLimits::new(RangeKind::Symmetric, RangeRule::Lenient, specs).unwrap();
        assert_eq!(lenient.steer.map(|b| (b.min(), b.max())), Some((-0.5, 0.5)));
        assert_eq!((lenient.speed, lenient.accel), (None, None));
        let err = VehicleLimits::new(RangeKind::Symmetric, RangeRule::Strict, specs).unwrap_err();
        assert!(matches!(
            err,
            Error::InvalidRange {
                field: "speed_range",
                ..
            }
        ));
        assert_eq!(
            lenient.clip(VehicleAction::new(9.0, -2.0)),
            VehicleAction::new(9.0, -0.5)
        );
    }

    #[test]
    fn core_checks_the_interval_and_notes_dropped_ranges() {
        let rule = (RangeKind::Symmetric, RangeRule::Lenient);
        let none = [RangeSpec::Unbounded; 3];
        assert!(ModelCore::new((), rule, none, 0, None).is_err());
        let core = ModelCore::new((), rule, none, 40, Some(100)).unwrap();
        assert_eq!((core.interval(), core.delta_t()), (40, 40));
        assert!(core.range_notes().is_empty());
        let dropped = [
            RangeSpec::Scalar(-1.0),
            RangeSpec::Unbounded,
            RangeSpec::Pair(2.0, 1.0),
        ];
        let core = ModelCore::new((), rule, dropped, 100, None).unwrap();
        assert_eq!(
            core.range_notes(),
            [
                "steer_range -1 means no constraint (negative number)",
                "accel_range [2, 1] means no constraint (min not below max)"
            ]
        );
    }
}
