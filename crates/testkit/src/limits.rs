//! A model's limits as the numbers the tests draw with: the ends of a range, or stand-ins where
//! the range is unbounded.

use kinetics2d_state::Bounds;

/// The ends `(min, max)` of `bounds`, or `unbounded` where there is no range.
#[must_use]
pub fn ends(bounds: Option<Bounds>, unbounded: (f64, f64)) -> (f64, f64) {
    bounds.map_or(unbounded, |r| (r.min(), r.max()))
}

/// The largest magnitude in `bounds` (`max(|min|, |max|)`), infinite where there is no range.
#[must_use]
pub fn magnitude(bounds: Option<Bounds>) -> f64 {
    bounds.map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()))
}
