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
    // Within one turn of the range `rem_euclid` is exact and equals these (the remainder of
    // |angle| < 2π is the angle itself): skip its `fmod` call. −0 stays −0, as there.
    if (0.0..TAU).contains(&angle) {
        return angle;
    }
    if angle > -TAU && angle < 0.0 {
        let wrapped = angle + TAU;
        return if wrapped >= TAU { 0.0 } else { wrapped };
    }
    let wrapped = angle.rem_euclid(TAU);
    if wrapped >= TAU { 0.0 } else { wrapped }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The plain `rem_euclid` form the fast paths must reproduce bit for bit.
    fn reference(angle: f64) -> f64 {
        let wrapped = angle.rem_euclid(TAU);
        if wrapped >= TAU { 0.0 } else { wrapped }
    }

    #[test]
    fn fast_paths_are_rem_euclid() {
        let near = |x: f64| {
            (0..200u64).flat_map(move |i| {
                [
                    f64::from_bits(x.to_bits() + i),
                    f64::from_bits(x.to_bits() - i),
                ]
            })
        };
        let mut cases: Vec<f64> = [
            0.0,
            -0.0,
            5e-324,
            -5e-324,
            -1e-17,
            1e-300,
            f64::NAN,
            f64::INFINITY,
        ]
        .into_iter()
        .chain(near(TAU))
        .chain(near(-TAU))
        .chain(near(core::f64::consts::PI))
        .chain(near(2.0 * TAU))
        .chain(near(-2.0 * TAU))
        .collect();
        cases.extend((0..20_000).map(|i| (f64::from(i) - 10_000.0) * 0.001_234_567));
        for a in cases {
            let (fast, slow) = (wrap_to_two_pi(a), reference(a));
            assert!(
                fast.to_bits() == slow.to_bits() || (fast.is_nan() && slow.is_nan()),
                "{a:e}: {fast:e} against {slow:e}"
            );
        }
    }

    proptest! {
        #[test]
        fn matches_rem_euclid(angle in -1e3f64..1e3) {
            prop_assert_eq!(wrap_to_two_pi(angle).to_bits(), reference(angle).to_bits());
        }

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
