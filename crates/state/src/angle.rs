//! Angle normalisation: every model reports its heading in `[0, 2π)`.

use core::f64::consts::TAU;

/// Wraps an angle in radians onto `[0, 2π)`.
///
/// Unlike a plain `rem_euclid` (or Python's `%`, which tactics2d uses), this never returns
/// `2π` itself: `rem_euclid(-1e-17, 2π)` rounds to exactly `2π`, which is mapped to `0`.
/// Non-finite input is returned unchanged (callers validate their input first).
///
/// ```
/// use kinetics2d_state::wrap_to_two_pi;
/// use std::f64::consts::{PI, TAU};
/// assert_eq!(wrap_to_two_pi(-PI / 2.0), 1.5 * PI);
/// assert_eq!(wrap_to_two_pi(-1e-17), 0.0);
/// assert!(wrap_to_two_pi(7.0 * TAU + 0.5) < TAU);
/// ```
#[must_use]
#[inline]
pub fn wrap_to_two_pi(angle: f64) -> f64 {
    let wrapped = angle.rem_euclid(TAU);
    if wrapped >= TAU { 0.0 } else { wrapped }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn always_in_range(angle in -1e12f64..1e12) {
            let wrapped = wrap_to_two_pi(angle);
            prop_assert!((0.0..TAU).contains(&wrapped));
        }

        #[test]
        fn identity_inside_range(angle in 0.0f64..TAU) {
            prop_assert_eq!(wrap_to_two_pi(angle), angle);
        }
    }
}
