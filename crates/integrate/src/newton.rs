//! The `newton` backend: closed-form motion under a constant acceleration.

use kinetics2d_state::DVec2;

/// Position and velocity after `t` seconds from `position` (m) and `velocity` (m/s) under a
/// constant `accel` (m/s²): `(p + v t + a t²/2, v + a t)`. Exact.
///
/// ```
/// use kinetics2d_integrate::newton::constant_acceleration;
/// use kinetics2d_state::DVec2;
/// let (p, v) = constant_acceleration(DVec2::ZERO, DVec2::new(1.0, 0.0), DVec2::new(0.0, 2.0), 2.0);
/// assert_eq!(p, DVec2::new(2.0, 4.0));
/// assert_eq!(v, DVec2::new(1.0, 4.0));
/// ```
#[must_use]
#[inline]
pub fn constant_acceleration(
    position: DVec2,
    velocity: DVec2,
    accel: DVec2,
    t: f64,
) -> (DVec2, DVec2) {
    let p = position + velocity * t + accel * (0.5 * (t * t));
    (p, velocity + accel * t)
}

/// The first time `t ≥ 0` at which the speed `|v + a t|` equals `limit` (m/s), for a speed that
/// starts on the allowed side of it, or `None` when it never does.
///
/// Solves `|a|² t² + 2 (a·v) t + |v|² − limit² = 0`. With `rising = true` the speed starts below
/// `limit` and the root where it rises through it is returned; with `rising = false` the speed
/// starts above `limit` and the root where it falls through it is returned. A speed that is
/// already past the limit gives `Some(0.0)`.
///
/// Speeds and accelerations of any finite magnitude: where the quadratic's terms (fourth
/// powers of the magnitudes) would overflow or underflow, all three are first divided by one
/// power of two ([`scaled_for_squares`]), which leaves the crossing time as it is.
#[must_use]
pub fn time_to_speed(velocity: DVec2, accel: DVec2, limit: f64, rising: bool) -> Option<f64> {
    const SUM_HI: f64 = 3.273_390_607_896_142e150; // 2^500
    const SUM_LO: f64 = 3.054_936_363_499_605e-151; // 2^-500
    let (a2, v2, l2) = (
        accel.length_squared(),
        velocity.length_squared(),
        limit * limit,
    );
    // (A sum of 0 may be squares that underflowed: scaled too, where all zero is the identity.)
    if (SUM_LO..=SUM_HI).contains(&(a2 + v2 + l2)) {
        crossing(a2, 2.0 * accel.dot(velocity), v2 - l2, rising)
    } else {
        let (v, a, limit) = scaled_for_squares(velocity, accel, limit);
        let c = v.length_squared() - limit * limit;
        crossing(a.length_squared(), 2.0 * a.dot(v), c, rising)
    }
}

/// The crossing time of [`time_to_speed`] from the quadratic's coefficients `a2 = |a|²`,
/// `b = 2 a·v`, `c = |v|² − limit²` (finite, their products too).
#[inline]
fn crossing(a2: f64, b: f64, c: f64, rising: bool) -> Option<f64> {
    if (rising && c >= 0.0) || (!rising && c <= 0.0) {
        return Some(0.0);
    }
    if a2 == 0.0 {
        return None;
    }
    let disc = b * b - 4.0 * a2 * c;
    if disc < 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    // Numerically stable roots: q = -(b + sign(b) sq) / 2, t = q / a2 and c / q.
    let q = -0.5 * (b + sq.copysign(b));
    let (r1, r2) = if q == 0.0 {
        (0.0, 0.0)
    } else {
        (q / a2, c / q)
    };
    let (lo, hi) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
    if rising {
        // c < 0: one negative and one positive root; the positive one is the crossing.
        Some(hi.max(0.0))
    } else {
        // c > 0 (speed above the limit): the speed falls to the limit at the smaller
        // positive root, if the minimum of the speed reaches it at all.
        [lo, hi].into_iter().find(|&t| t >= 0.0)
    }
}

/// `velocity` (m/s), `accel` (m/s²) and `limit` (m/s) divided by one power of two, so that the
/// squares and products of a crossing time ([`time_to_speed`]: fourth powers of the magnitudes)
/// neither overflow nor underflow: unchanged where they cannot (the largest magnitude in
/// `[2^-250, 2^250]`, or all zero), else scaled to bring the largest near 1. A common scale of the speeds and the accelerations keeps
/// every time at which `|v + a t|` equals the limit, and a power of two scales exactly (but for
/// components that become subnormal, negligible beside the largest).
///
/// ```
/// use kinetics2d_integrate::newton::scaled_for_squares;
/// use kinetics2d_state::DVec2;
/// let (v, a, limit) = scaled_for_squares(DVec2::new(-1e300, 0.0), DVec2::new(2e303, 0.0), 1e300);
/// assert!(v.length_squared().is_finite() && a.length_squared().is_finite());
/// assert_eq!(limit / v.x, -1.0); // the ratios are exact
/// let small = (DVec2::new(3.0, 4.0), DVec2::new(0.0, 1.0), 5.0);
/// assert_eq!(scaled_for_squares(small.0, small.1, small.2), small);
/// ```
#[must_use]
#[inline]
pub fn scaled_for_squares(velocity: DVec2, accel: DVec2, limit: f64) -> (DVec2, DVec2, f64) {
    const HI: f64 = 1.809_251_394_333_065_6e75; // 2^250
    const LO: f64 = 5.527_147_875_260_445e-76; // 2^-250
    let m = velocity
        .abs()
        .max_element()
        .max(accel.abs().max_element())
        .max(limit.abs());
    if !(m > HI || (m > 0.0 && m < LO)) {
        return (velocity, accel, limit);
    }
    // m = f·2^e with f in [1, 2) (subnormals are below 2^-1022): divide by 2^e, e kept where
    // 2^-e is a normal number.
    let biased = i64::try_from((m.to_bits() >> 52) & 0x7ff).unwrap_or(0);
    let e = (biased - 1023).clamp(-1022, 1022);
    let factor = f64::from_bits(u64::try_from(1023 - e).unwrap_or(1023) << 52);
    (velocity * factor, accel * factor, limit * factor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rising_crossing() {
        // From rest along x with a = 2: speed 5 at t = 2.5.
        let t = time_to_speed(DVec2::ZERO, DVec2::new(2.0, 0.0), 5.0, true).unwrap();
        assert!((t - 2.5).abs() < 1e-15);
        // Already above.
        assert_eq!(
            time_to_speed(DVec2::new(6.0, 0.0), DVec2::X, 5.0, true),
            Some(0.0)
        );
        // No acceleration: never.
        assert_eq!(
            time_to_speed(DVec2::new(1.0, 0.0), DVec2::ZERO, 5.0, true),
            None
        );
    }

    #[test]
    fn crossings_of_huge_and_tiny_speeds() {
        // Speeds whose squares or fourth powers overflow or underflow: the same crossing time
        // as the unit problem, 3 m/s braking at 1 m/s² to 1 m/s after 2 s.
        for scale in [1e300, 1e-200, 1e154, 1e100, 1e-60] {
            let v = DVec2::new(3.0 * scale, 0.0);
            let a = DVec2::new(-scale, 0.0);
            let t = time_to_speed(v, a, scale, false).unwrap();
            assert!((t - 2.0).abs() < 1e-12, "{scale}: {t}");
            let t = time_to_speed(DVec2::ZERO, 2.0 * a, 5.0 * scale, true).unwrap();
            assert!((t - 2.5).abs() < 1e-12, "{scale}: {t}");
        }
        // Already on the limit and turning below it: now.
        let t = time_to_speed(
            DVec2::new(-1e300, 0.0),
            DVec2::new(2e303, 0.0),
            1e300,
            false,
        );
        assert_eq!(t, Some(0.0));
        // The largest finite acceleration from a huge speed: a finite time, never NaN.
        let t = time_to_speed(
            DVec2::new(1e300, 0.0),
            DVec2::new(f64::MAX, 0.0),
            f64::MAX,
            true,
        );
        assert!(t.is_some_and(|t| t.is_finite() && t >= 0.0), "{t:?}");
    }

    #[test]
    fn falling_crossing() {
        // 3 m/s braking at 1 m/s²: reaches 1 m/s after 2 s.
        let t = time_to_speed(DVec2::new(3.0, 0.0), DVec2::new(-1.0, 0.0), 1.0, false).unwrap();
        assert!((t - 2.0).abs() < 1e-15);
        // Perpendicular acceleration only raises the speed: it never falls to 1.
        assert_eq!(
            time_to_speed(DVec2::new(3.0, 0.0), DVec2::new(0.0, 1.0), 1.0, false),
            None
        );
        // Falling to zero.
        let t = time_to_speed(DVec2::new(3.0, 0.0), DVec2::new(-1.5, 0.0), 0.0, false).unwrap();
        assert!((t - 2.0).abs() < 1e-12);
    }
}
