//! Where a linearly changing quantity reaches a bound inside a sub-step.

use kinetics2d_state::Bounds;

/// For `value + rate·s` over `s ∈ [0, h]`, the first `s` at which it reaches an end of
/// `bounds` on its way out, with that end; `None` if it stays inside for the whole sub-step.
///
/// A value that starts outside the bounds returns `(0, clamped value)`. This lets a model with
/// `v' = a` stop exactly at the bottom of its speed range (or ride its top) within a sub-step,
/// instead of letting the intermediate RK4 stages go past it and clipping afterwards.
///
/// ```
/// use kinetics2d_integrate::crossing_time;
/// use kinetics2d_state::Bounds;
/// let speed = Bounds::new("speed_range", 0.0, 30.0).unwrap();
/// assert_eq!(crossing_time(0.02, -8.0, 0.005, speed), Some((0.0025, 0.0)));
/// assert_eq!(crossing_time(10.0, 1.0, 0.005, speed), None);
/// ```
#[must_use]
#[inline]
pub fn crossing_time(value: f64, rate: f64, h: f64, bounds: Bounds) -> Option<(f64, f64)> {
    let (lo, hi) = (bounds.min(), bounds.max());
    if value < lo {
        return Some((0.0, lo));
    }
    if value > hi {
        return Some((0.0, hi));
    }
    let end = value + rate * h;
    if rate < 0.0 && end < lo {
        Some((((lo - value) / rate).clamp(0.0, h), lo))
    } else if rate > 0.0 && end > hi {
        Some((((hi - value) / rate).clamp(0.0, h), hi))
    } else {
        None
    }
}

/// Whether [`crossing_time`] returns `Some` for these arguments, as straight-line comparisons
/// (no early return) so that a loop over agents asking it vectorizes.
///
/// ```
/// use kinetics2d_integrate::{crossing_time, crosses};
/// use kinetics2d_state::Bounds;
/// let speed = Bounds::new("speed_range", 0.0, 30.0).unwrap();
/// for (v, a) in [(0.02, -8.0), (10.0, 1.0), (29.99, 3.0), (-1.0, 0.0), (0.0, 0.0)] {
///     assert_eq!(crosses(v, a, 0.005, speed), crossing_time(v, a, 0.005, speed).is_some());
/// }
/// ```
#[must_use]
#[inline]
// Bitwise on purpose: no short-circuit branch, so a loop over agents asking it vectorizes.
#[allow(clippy::needless_bitwise_bool)]
pub fn crosses(value: f64, rate: f64, h: f64, bounds: Bounds) -> bool {
    let (lo, hi) = (bounds.min(), bounds.max());
    let end = value + rate * h;
    (value < lo) | (value > hi) | ((rate < 0.0) & (end < lo)) | ((rate > 0.0) & (end > hi))
}
