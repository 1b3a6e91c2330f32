//! Speed envelopes of models whose speed follows a held acceleration, clipped to a speed range.
//!
//! The kinematic and the dynamic single-track models share the longitudinal law `v̇ = a` with
//! `a` held for the interval, an initial speed outside the range first clamped onto it, and a
//! speed limit reached exactly inside a sub-step and then ridden (`crossing_time`). The speed is
//! therefore `v_a(t) = clamp(v₀ + a t, range)` for every backend (linear `v` is integrated
//! exactly by Euler and RK4 alike), and:
//! - the recorded end speed `v₁` pins `a` down to an interval ([`held_accel`]): exactly
//!   `(v₁ − v₀)/T` when `v₁` is strictly inside the range, and a half-line when `v₁` sits on
//!   a limit; intersected with the acceleration range, an empty interval proves infeasibility;
//! - for every admissible `a` in that interval and every `t`, `|v_a(t)| ≤ w(t) =
//!   max(|v_lo(t)|, |v_hi(t)|)` (`|clamp(v₀ + a t)|` is quasi-convex in `a`), so the travel
//!   and the integral of `|v|` are bounded by `∫₀ᵀ w` ([`SpeedEnvelope::abs_speed_integral`]),
//!   computed exactly on the pieces where both ends are linear.

use kinetics2d_state::{Bounds, DVec2};

use crate::check::{Check, Tolerance, Violation};

/// Relative floating-point slack of speeds: comparisons of speeds allow
/// `ROUNDING · (1 + |v₀| + |v₁|)` beyond the tolerance, for the rounding of a few hundred
/// sub-steps (measured: below 1e-13).
pub const ROUNDING: f64 = 1e-12;

/// The accelerations consistent with a transition, and the speeds they reach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedEnvelope {
    /// Initial speed, clamped onto the speed range, m/s.
    pub v0: f64,
    /// Smallest consistent acceleration, m/s² (may be −∞ when the speed sits on the bottom of
    /// the range and no acceleration range is set).
    pub a_lo: f64,
    /// Largest consistent acceleration, m/s² (may be +∞ likewise).
    pub a_hi: f64,
    /// Interval, s.
    pub dt: f64,
    /// Speed range, m/s.
    pub range: Option<Bounds>,
    /// Whether the recorded end speed sits on a limit of the speed range (within tolerance):
    /// then the speed was clipped inside the interval and `a` is not `(v₁ − v₀)/T`.
    pub limit_touched: bool,
}

impl SpeedEnvelope {
    /// The speed at `t` s under acceleration `a` (infinite `a` reaches the limit at once).
    #[must_use]
    #[inline]
    pub fn speed(&self, a: f64, t: f64) -> f64 {
        if t <= 0.0 {
            return self.v0;
        }
        let v = self.v0 + a * t;
        match self.range {
            Some(r) => r.clamp(v),
            None => v,
        }
    }

    /// The largest `|v|` over the interval.
    #[must_use]
    pub fn max_abs_speed(&self) -> f64 {
        self.v0
            .abs()
            .max(self.speed(self.a_lo, self.dt).abs())
            .max(self.speed(self.a_hi, self.dt).abs())
    }

    /// The largest `|a|` of the consistent accelerations (finite ones; ∞ otherwise).
    #[must_use]
    pub fn max_abs_accel(&self) -> f64 {
        self.a_lo.abs().max(self.a_hi.abs())
    }

    /// Whether some consistent acceleration makes the speed change sign inside the interval.
    #[must_use]
    pub fn crosses_zero(&self) -> bool {
        (self.v0 > 0.0 && self.speed(self.a_lo, self.dt) < 0.0)
            || (self.v0 < 0.0 && self.speed(self.a_hi, self.dt) > 0.0)
    }

    /// `∫₀ᵀ max(|v_lo(t)|, |v_hi(t)|) dt`, m: an upper bound of `∫|v| dt` for every consistent
    /// acceleration, exact (to rounding) on the pieces where both speeds are linear.
    #[must_use]
    pub fn abs_speed_integral(&self) -> f64 {
        let t_end = self.dt;
        let mut points = [0.0f64; 10];
        let mut n = 0;
        let mut add = |t: f64| {
            if t > 0.0 && t < t_end && n < points.len() {
                points[n] = t;
                n += 1;
            }
        };
        for a in [self.a_lo, self.a_hi] {
            if a != 0.0 && a.is_finite() {
                add(-self.v0 / a);
                if let Some(r) = self.range {
                    add((r.min() - self.v0) / a);
                    add((r.max() - self.v0) / a);
                }
            }
        }
        let inner = &mut points[..n];
        inner.sort_by(f64::total_cmp);
        let w = |t: f64| {
            (
                self.speed(self.a_lo, t).abs(),
                self.speed(self.a_hi, t).abs(),
            )
        };
        let mut total = 0.0;
        let mut t0 = 0.0;
        let (mut lo0, mut hi0) = (self.v0.abs(), self.v0.abs());
        // An infinite acceleration jumps onto the limit right after 0: start from there.
        if !self.a_lo.is_finite() || !self.a_hi.is_finite() {
            let tiny = t_end * 1e-12;
            (lo0, hi0) = w(tiny);
        }
        for &t1 in inner.iter().chain(core::iter::once(&t_end)) {
            let (lo1, hi1) = w(t1);
            let (d0, d1) = (hi0 - lo0, hi1 - lo1);
            if d0 * d1 < 0.0 {
                // The two speeds' magnitudes cross inside the piece: split at the crossing.
                let tc = t0 + (t1 - t0) * d0 / (d0 - d1);
                let wc = lo0 + (lo1 - lo0) * (tc - t0) / (t1 - t0);
                total += 0.5 * (tc - t0) * (lo0.max(hi0) + wc);
                total += 0.5 * (t1 - tc) * (wc + lo1.max(hi1));
            } else {
                total += 0.5 * (t1 - t0) * (lo0.max(hi0) + lo1.max(hi1));
            }
            (t0, lo0, hi0) = (t1, lo1, hi1);
        }
        total
    }
}

impl SpeedEnvelope {
    /// The largest change of speed over the interval, m/s.
    #[must_use]
    pub fn max_speed_change(&self) -> f64 {
        (self.speed(self.a_lo, self.dt) - self.v0)
            .abs()
            .max((self.speed(self.a_hi, self.dt) - self.v0).abs())
    }

    /// An upper bound, m, of `Σ h_k |v|` as a backend integrates `∫|v| dt` over sub-steps of at
    /// most `h` s (limits reached exactly inside a sub-step): [`Self::abs_speed_integral`] plus
    /// the discretisation slack. Euler (`left_sums`) overshoots a decreasing `|v|` by at most
    /// `h · max |Δv|` over each of its (at most two) monotone pieces; RK4 is exact on linear `v`
    /// (Simpson's rule) except in the one sub-step where `v` changes sign, where it is at most
    /// the trapezoid, `h · max |Δv|` above the integral.
    #[must_use]
    pub fn abs_speed_sum_bound(&self, h: f64, left_sums: bool) -> f64 {
        let slack = if left_sums {
            2.0 * h * self.max_speed_change()
        } else if self.crosses_zero() {
            h * self.max_speed_change()
        } else {
            0.0
        };
        self.abs_speed_integral() + slack
    }
}

/// Relative rounding slack of positions and headings per sub-step (`f64::EPSILON` times a
/// safety factor of 4), times the magnitudes involved and the number of sub-steps.
pub const ROUND_PER_SUBSTEP: f64 = 4.0 * f64::EPSILON;

/// [`Check::Displacement`]: `|p₁ − p₀| ≤ limit`, widened by `tol.position` and the rounding
/// of `substeps` position updates of magnitude `|p|`.
#[must_use]
pub fn displacement_violation(
    from: DVec2,
    to: DVec2,
    limit: f64,
    substeps: u32,
    tol: &Tolerance,
) -> Option<Violation> {
    let scale = from.abs().max_element() + to.abs().max_element() + limit;
    crate::bound_violation(
        Check::Displacement,
        (to - from).length(),
        f64::NEG_INFINITY,
        limit,
        tol.position + f64::from(substeps + 2) * ROUND_PER_SUBSTEP * scale,
    )
}

/// [`Check::Heading`]: the folded heading change from `from` to `to` at most `limit` rad,
/// widened by `tol.heading` and the rounding of `substeps` heading updates.
#[must_use]
pub fn heading_violation(
    from: f64,
    to: f64,
    limit: f64,
    substeps: u32,
    tol: &Tolerance,
) -> Option<Violation> {
    let scale = from.abs() + to.abs() + core::f64::consts::TAU + limit;
    crate::bound_violation(
        Check::Heading,
        heading_change(from, to).abs(),
        f64::NEG_INFINITY,
        limit,
        tol.heading + f64::from(substeps + 2) * ROUND_PER_SUBSTEP * scale,
    )
}

/// Checks the longitudinal part of a transition of a held-acceleration model: the end speed
/// `v1` in the speed range ([`Check::Speed`]) and an acceleration in the acceleration range
/// that takes `v0` to `v1` over `dt` s ([`Check::Accel`], with the implied `(v₁ − v₀)/T` as the
/// value). Appends the violations to `out`; returns the envelope of the consistent
/// accelerations, or `None` when there is none.
///
/// `v0` is the previous state's speed as recorded (it is clamped onto the range here, as the
/// models do first).
#[must_use]
pub fn held_accel(
    v0: f64,
    v1: f64,
    dt: f64,
    speed_range: Option<Bounds>,
    accel_range: Option<Bounds>,
    tol: &Tolerance,
    out: &mut Vec<Violation>,
) -> Option<SpeedEnvelope> {
    let v0 = speed_range.map_or(v0, |r| r.clamp(v0));
    let slack = tol.speed + ROUNDING * (1.0 + v0.abs() + v1.abs());
    let mut limit_touched = false;
    let (mut lo, mut hi) = ((v1 - slack - v0) / dt, (v1 + slack - v0) / dt);
    if let Some(r) = speed_range {
        out.extend(crate::bound_violation(
            Check::Speed,
            v1,
            r.min(),
            r.max(),
            slack,
        ));
        if v1 >= r.max() - slack {
            hi = f64::INFINITY;
            limit_touched = true;
        }
        if v1 <= r.min() + slack {
            lo = f64::NEG_INFINITY;
            limit_touched = true;
        }
    }
    let implied = (v1 - v0) / dt;
    if let Some(a) = accel_range {
        let (amin, amax) = (a.min() - tol.accel, a.max() + tol.accel);
        if lo > amax {
            out.push(Violation {
                check: Check::Accel,
                value: implied,
                limit: amax + slack / dt,
            });
            return None;
        }
        if hi < amin {
            out.push(Violation {
                check: Check::Accel,
                value: implied,
                limit: amin - slack / dt,
            });
            return None;
        }
        lo = lo.max(amin);
        hi = hi.min(amax);
    }
    Some(SpeedEnvelope {
        v0,
        a_lo: lo,
        a_hi: hi,
        dt,
        range: speed_range,
        limit_touched,
    })
}

/// The heading change from `from` to `to` folded onto `(−π, π]`, rad.
///
/// ```
/// use kinetics2d_verify::heading_change;
/// assert!((heading_change(6.2, 0.1) - (0.1 + std::f64::consts::TAU - 6.2)).abs() < 1e-12);
/// assert!((heading_change(0.1, 6.2) + (0.1 + std::f64::consts::TAU - 6.2)).abs() < 1e-12);
/// ```
#[must_use]
#[inline]
pub fn heading_change(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(core::f64::consts::TAU);
    if d > core::f64::consts::PI {
        d - core::f64::consts::TAU
    } else {
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn bounds(a: f64, b: f64) -> Bounds {
        Bounds::new("r", a, b).unwrap()
    }

    #[test]
    fn integral_of_a_single_linear_speed() {
        let e = SpeedEnvelope {
            v0: 10.0,
            a_lo: 2.0,
            a_hi: 2.0,
            dt: 0.5,
            range: None,
            limit_touched: false,
        };
        assert!((e.abs_speed_integral() - (5.0 + 0.25)).abs() < 1e-12);
    }

    #[test]
    fn integral_through_zero_and_a_clamp() {
        // v from 1 at −4 m/s² over 0.5 s: 1 → −1, |v| integral 0.25; v_hi at +4: 1 → 3 clamped
        // at 2 after 0.25 s: 0.25·1.5 + 0.25·2 = 0.875. The max is v_hi all along.
        let e = SpeedEnvelope {
            v0: 1.0,
            a_lo: -4.0,
            a_hi: 4.0,
            dt: 0.5,
            range: Some(bounds(-5.0, 2.0)),
            limit_touched: false,
        };
        assert!((e.abs_speed_integral() - 0.875).abs() < 1e-12);
        assert!(e.crosses_zero());
        // Magnitudes crossing: v0 = 0.5, a in [−10, 1] over 0.2 s: |v_lo| overtakes v_hi.
        let e = SpeedEnvelope {
            v0: 0.5,
            a_lo: -10.0,
            a_hi: 1.0,
            dt: 0.2,
            range: None,
            limit_touched: false,
        };
        let exact = {
            // Fine midpoint sum of the max.
            let n = 200_000;
            let h = 0.2 / f64::from(n);
            (0..n)
                .map(|i| {
                    let t = (f64::from(i) + 0.5) * h;
                    (0.5 - 10.0 * t).abs().max((0.5 + t).abs()) * h
                })
                .sum::<f64>()
        };
        assert!((e.abs_speed_integral() - exact).abs() < 1e-9);
    }

    #[test]
    fn infinite_acceleration_rides_the_limit() {
        let mut out = Vec::new();
        // Speed at the top of [0, 30], no acceleration range: any a ≥ (30 − 20)/0.1.
        let e = held_accel(
            20.0,
            30.0,
            0.1,
            Some(bounds(0.0, 30.0)),
            None,
            &Tolerance::default(),
            &mut out,
        )
        .unwrap();
        assert!(out.is_empty() && e.limit_touched && e.a_hi.is_infinite());
        assert!(e.abs_speed_integral() <= 3.0 + 1e-9);
        assert!(e.abs_speed_integral() >= 2.5 - 1e-6);
    }

    #[test]
    fn accel_outside_the_range_is_reported() {
        let mut out = Vec::new();
        let e = held_accel(
            10.0,
            12.0,
            0.1,
            Some(bounds(0.0, 30.0)),
            Some(bounds(-8.0, 3.0)),
            &Tolerance::default(),
            &mut out,
        );
        assert!(e.is_none());
        assert_eq!(out[0].check, Check::Accel);
        assert!((out[0].value - 20.0).abs() < 1e-9);
    }
}
