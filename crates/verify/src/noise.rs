//! Measurement noise: a bound per recorded quantity, in physical units.
//!
//! A transition `s₀ → s₁` over `T` is accepted under a [`Noise`] iff there are true states
//! `s₀'`, `s₁'` within the noise of the recorded ones (each quantity on its own: positions within
//! `position` in Euclidean distance, headings within `heading`, speeds within `speed`, and the
//! yaw rate, slip angle and wheel speeds within theirs where the states carry them) such that
//! the model, under an admissible action held over the interval, goes from `s₀'` to `s₁'`
//! (docs/verification.md, "Measurement noise"). Every check of every model widens its limit by
//! exactly what the noise allows; [`Noise::NONE`] (the default) is the exact check, with only the
//! numerical floor of [`crate::Tolerance`].
//!
//! The noise is passed to each check ([`crate::Verifier::check_transition_with`],
//! [`crate::report_with`]) rather than stored in a model: one model verifies datasets of
//! different quality, and the command line and Python hand it over per call.

use kinetics2d_state::{Error, Result};

/// Bounds of the measurement error of each recorded quantity (all ≥ 0; `f64::INFINITY` means
/// "not measured": any true value).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct Noise {
    /// Position, m: the true reference point lies within this Euclidean distance of the recorded
    /// one. Default: 0.
    pub position: f64,
    /// Heading, rad (for the point mass: the direction of the recorded velocity). Default: 0.
    pub heading: f64,
    /// Speed, m/s (for the point mass: the norm of the recorded velocity). Default: 0.
    pub speed: f64,
    /// Yaw rate, rad/s, where a state carries one (dynamic and drift models). Default: 0.
    pub yaw_rate: f64,
    /// Slip angle, rad, where a state carries one. Default: 0.
    pub slip_angle: f64,
    /// Wheel speeds, rad/s, where a state carries them (drift model). Default: 0.
    pub wheel_speed: f64,
}

impl Default for Noise {
    fn default() -> Self {
        Self::NONE
    }
}

impl Noise {
    /// No measurement noise: the exact check (with the numerical floor of
    /// [`crate::Tolerance`]).
    pub const NONE: Self = Self {
        position: 0.0,
        heading: 0.0,
        speed: 0.0,
        yaw_rate: 0.0,
        slip_angle: 0.0,
        wheel_speed: 0.0,
    };

    /// Noise on the position (m), the heading (rad) and the speed (m/s); none elsewhere.
    ///
    /// ```
    /// use kinetics2d_verify::Noise;
    /// let n = Noise::new(0.1, 0.05, 0.5);
    /// assert_eq!((n.position, n.heading, n.speed, n.yaw_rate), (0.1, 0.05, 0.5, 0.0));
    /// assert!(n.validate().is_ok());
    /// assert!(Noise::new(-0.1, 0.0, 0.0).validate().is_err());
    /// ```
    #[must_use]
    pub const fn new(position: f64, heading: f64, speed: f64) -> Self {
        Self {
            position,
            heading,
            speed,
            ..Self::NONE
        }
    }

    /// Every bound multiplied by `factor` (≥ 0).
    #[must_use]
    pub fn scaled(self, factor: f64) -> Self {
        self.zip_with(&self, |bound, _| bound * factor)
    }

    /// The sum of two noises, field by field: `self` widened by `other` (for example the noise
    /// propagated into derived speeds and headings, [`crate::derive`]).
    ///
    /// ```
    /// use kinetics2d_verify::Noise;
    /// let n = Noise::new(0.1, 0.05, 0.5).plus(&Noise { speed: 0.25, ..Noise::NONE });
    /// assert_eq!((n.position, n.heading, n.speed), (0.1, 0.05, 0.75));
    /// ```
    #[must_use]
    pub fn plus(&self, other: &Self) -> Self {
        self.zip_with(other, |a, b| a + b)
    }

    /// The larger of two noises, field by field (the noise of a transition whose two states
    /// carry different bounds: checking both under the larger is sound, since every check is
    /// monotone in the noise).
    #[must_use]
    pub fn max(&self, other: &Self) -> Self {
        self.zip_with(other, f64::max)
    }

    /// `f` of the two bounds of each quantity, field by field (what [`Noise::scaled`],
    /// [`Noise::plus`] and [`Noise::max`] are made of).
    #[inline]
    fn zip_with(&self, other: &Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Self {
            position: f(self.position, other.position),
            heading: f(self.heading, other.heading),
            speed: f(self.speed, other.speed),
            yaw_rate: f(self.yaw_rate, other.yaw_rate),
            slip_angle: f(self.slip_angle, other.slip_angle),
            wheel_speed: f(self.wheel_speed, other.wheel_speed),
        }
    }

    /// Whether every bound is zero.
    #[must_use]
    pub fn is_none(&self) -> bool {
        *self == Self::NONE
    }

    /// Checks every bound: not NaN and not negative (`+∞` is allowed: "not measured").
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a NaN, [`Error::Negative`] for a negative bound, naming the
    /// field (`noise.position`, `noise.heading`, ...).
    pub fn validate(&self) -> Result<()> {
        for (field, value) in [
            ("noise.position", self.position),
            ("noise.heading", self.heading),
            ("noise.speed", self.speed),
            ("noise.yaw_rate", self.yaw_rate),
            ("noise.slip_angle", self.slip_angle),
            ("noise.wheel_speed", self.wheel_speed),
        ] {
            if value.is_nan() {
                return Err(Error::NonFinite { field, value });
            }
            if value < 0.0 {
                return Err(Error::Negative { field, value });
            }
        }
        Ok(())
    }
}
