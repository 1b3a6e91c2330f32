//! Checks, violations and the numerical floor of every comparison.

use core::fmt;

/// A condition a transition must meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Check {
    /// The frame must increase.
    Frame,
    /// The new speed must lie in the speed range.
    Speed,
    /// The implied acceleration must lie in the acceleration range.
    Accel,
    /// The implied steering angle must lie in the steering range.
    Steer,
    /// The heading change must not exceed what the maximum steer at the reachable speeds allows.
    Heading,
    /// The yaw rate must not exceed what the tyres or the geometry allow.
    YawRate,
    /// The displacement must not exceed the maximum travel over the interval.
    Displacement,
    /// The velocity change must not exceed the maximum acceleration over the interval.
    VelocityChange,
    /// The positions and velocities disagree beyond what any admissible motion within the noise
    /// explains (the point mass: the mean velocity over the interval is not between the two end
    /// velocities as a held acceleration makes it).
    Reproduction,
    /// The direction of travel is not the heading turned by a slip angle the steering range
    /// allows (the single-track models: `β + Δφ/2` off the start heading, within the noise).
    Direction,
}

impl Check {
    /// The check's name, as reports and the command line spell it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Frame => "frame",
            Self::Speed => "speed",
            Self::Accel => "accel",
            Self::Steer => "steer",
            Self::Heading => "heading",
            Self::YawRate => "yaw_rate",
            Self::Displacement => "displacement",
            Self::VelocityChange => "velocity_change",
            Self::Reproduction => "reproduction",
            Self::Direction => "direction",
        }
    }

    /// Every check, in a fixed order (that of [`Check::index`]).
    pub const ALL: [Self; 10] = [
        Self::Frame,
        Self::Speed,
        Self::Accel,
        Self::Steer,
        Self::Heading,
        Self::YawRate,
        Self::Displacement,
        Self::VelocityChange,
        Self::Reproduction,
        Self::Direction,
    ];

    /// The position of the check in [`Check::ALL`].
    #[must_use]
    pub const fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Check {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// One failed check: the value found and the limit it broke (tolerance included).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Violation {
    /// The check.
    pub check: Check,
    /// The value found (unit of the check: m/s, m/s², rad, m, …).
    pub value: f64,
    /// The limit it broke, tolerance included.
    pub limit: f64,
}

/// Checks `value` against `[min − slack, max + slack]`; a NaN value is always a violation.
///
/// ```
/// use kinetics2d_verify::{Check, bound_violation};
/// assert!(bound_violation(Check::Speed, 5.0, 0.0, 5.0, 1e-9).is_none());
/// let v = bound_violation(Check::Speed, 5.1, 0.0, 5.0, 1e-9).unwrap();
/// assert_eq!((v.value, v.limit), (5.1, 5.0 + 1e-9));
/// assert!(bound_violation(Check::Speed, f64::NAN, 0.0, 5.0, 1e-9).is_some());
/// ```
#[must_use]
#[inline]
pub fn bound_violation(
    check: Check,
    value: f64,
    min: f64,
    max: f64,
    slack: f64,
) -> Option<Violation> {
    if value.is_nan() || value > max + slack {
        Some(Violation {
            check,
            value,
            limit: max + slack,
        })
    } else if value < min - slack {
        Some(Violation {
            check,
            value,
            limit: min - slack,
        })
    } else {
        None
    }
}

/// The numerical floor of every check, explicit and documented: what the comparisons allow
/// beyond the measurement noise ([`crate::Noise`]), for the integrators' own errors.
///
/// Bound checks widen each limit by the absolute slack of its unit (plus the floating-point
/// rounding of the quantities they are computed from, which each model adds) on top of what the
/// noise allows. The action search accepts a reproduction when the model's state is within the
/// noise plus these of the recorded one.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default))]
pub struct Tolerance {
    /// Position, m. Default: 1e-6 (1 µm: far above the integrators' rounding, far below any
    /// physical effect; loosen it for measured data).
    pub position: f64,
    /// Heading, rad. Default: 1e-6.
    pub heading: f64,
    /// Speed, m/s. Default: 1e-6.
    pub speed: f64,
    /// Yaw rate and slip angle, rad/s and rad. Default: 1e-6.
    pub yaw_rate: f64,
    /// Acceleration, m/s² (implied accelerations in bound checks). Default: 1e-6.
    pub accel: f64,
    /// Steering angle, rad (implied steer in bound checks). Default: 1e-6.
    pub steer: f64,
}

impl Default for Tolerance {
    fn default() -> Self {
        Self {
            position: 1e-6,
            heading: 1e-6,
            speed: 1e-6,
            yaw_rate: 1e-6,
            accel: 1e-6,
            steer: 1e-6,
        }
    }
}

impl Tolerance {
    /// Every tolerance multiplied by `factor` (e.g. 1e3 for measured data at the mm level).
    #[must_use]
    pub fn scaled(self, factor: f64) -> Self {
        Self {
            position: self.position * factor,
            heading: self.heading * factor,
            speed: self.speed * factor,
            yaw_rate: self.yaw_rate * factor,
            accel: self.accel * factor,
            steer: self.steer * factor,
        }
    }
}
