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
#[must_use]
pub fn time_to_speed(velocity: DVec2, accel: DVec2, limit: f64, rising: bool) -> Option<f64> {
    let a2 = accel.length_squared();
    let b = 2.0 * accel.dot(velocity);
    let c = velocity.length_squared() - limit * limit;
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
