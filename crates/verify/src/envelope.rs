//! Speed envelopes of models whose speed follows an acceleration held over the interval.
//!
//! The kinematic and the dynamic single-track models share the longitudinal law `v̇ = a` with
//! `a` held, and ride a speed limit they reach (`v̇ = 0` from there on). Verification admits one
//! more freedom (docs/verification.md, "Semantics"): the speed may be held from any moment `t_c`
//! on at a value inside the speed range, which is what a participant with a limit of its own
//! inside the model's range does, and what makes the verdict monotone in the limits. The true
//! speed profiles are therefore `v(t) = v₀' + a min(t, t_c)`: monotone from `v₀'` to `v₁'`, with
//! `a` in the acceleration range, `v₀'` and `v₁'` within the speed noise of the recorded speeds and
//! inside the speed range. So:
//! - the end speeds are consistent iff some `v₁' − v₀'` lies in `[min(a_min, 0) T, max(a_max, 0) T]`
//!   ([`held_accel`]; zero is always possible: hold from the start);
//! - every profile lies between the ramps `lower(t) = min(v₀_lo, max(v₀_lo + a↓ t, v₁_lo))` and
//!   `upper(t) = max(v₀_hi, min(v₀_hi + a↑ t, v₁_hi))` (`a↓ = min(a_min, 0)`, `a↑ = max(a_max, 0)`),
//!   so the signed travel `∫v` lies in `[∫lower, ∫upper]` and `∫|v| ≤ ∫max(upper, −lower)`
//!   ([`SpeedEnvelope`]), computed exactly on the linear pieces.

use kinetics2d_state::{Bounds, DVec2};

use crate::check::{Check, Tolerance, Violation};

/// Relative floating-point slack of speeds: comparisons of speeds allow
/// `ROUNDING · (1 + |v₀| + |v₁|)` beyond the tolerance, for the rounding of a few hundred
/// sub-steps (measured: below 1e-13).
pub const ROUNDING: f64 = 1e-12;

/// A ramp then a hold: `start + slope · t` until `kink`, then `end`. `slope` may be infinite
/// (the ramp is then instantaneous: `kink = 0`).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Ramp {
    start: f64,
    slope: f64,
    end: f64,
    kink: f64,
}

impl Ramp {
    /// From `start` towards `target` at `slope` (with the sign of `target − start`, or 0) and
    /// held there.
    fn new(start: f64, slope: f64, target: f64) -> Self {
        let rise = target - start;
        if rise == 0.0 || slope == 0.0 || (rise > 0.0) != (slope > 0.0) {
            return Self {
                start,
                slope: 0.0,
                end: start,
                kink: f64::INFINITY,
            };
        }
        let kink = if slope.is_finite() { rise / slope } else { 0.0 };
        Self {
            start,
            slope,
            end: target,
            kink,
        }
    }

    /// From `start` to `end` at a constant rate over `dt` s.
    fn linear(start: f64, end: f64, dt: f64) -> Self {
        Self {
            start,
            slope: (end - start) / dt,
            end,
            kink: dt,
        }
    }

    fn at(&self, t: f64) -> f64 {
        if t <= 0.0 {
            self.start
        } else if t >= self.kink {
            self.end
        } else {
            self.start + self.slope * t
        }
    }

    fn integral(&self, t_end: f64) -> f64 {
        let k = self.kink.min(t_end);
        let ramp = if k > 0.0 {
            self.start * k + 0.5 * self.slope * k * k
        } else {
            0.0
        };
        ramp + self.end * (t_end - k).max(0.0)
    }
}

/// The speed profiles consistent with a transition (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedEnvelope {
    /// Interval, s.
    pub dt: f64,
    /// Smallest true start speed, m/s.
    pub v0_lo: f64,
    /// Largest true start speed, m/s.
    pub v0_hi: f64,
    /// Smallest true end speed, m/s.
    pub v1_lo: f64,
    /// Largest true end speed, m/s.
    pub v1_hi: f64,
    /// Steepest decrease of the speed, m/s² (≤ 0; `−∞` without an acceleration range).
    pub a_down: f64,
    /// Steepest increase of the speed, m/s² (≥ 0; `+∞` without an acceleration range).
    pub a_up: f64,
    /// Speed range, m/s.
    pub range: Option<Bounds>,
}

impl SpeedEnvelope {
    /// Where an action search over a held acceleration starts: the recorded start speed moved
    /// into its band `v0`, the acceleration `(v1 − v0)/T` it implies, and the search's bounds
    /// on the acceleration (the range's, or without one that acceleration ± (10 |a| + 1000)
    /// m/s²).
    #[must_use]
    pub fn accel_start(&self, v0: f64, v1: f64, range: Option<Bounds>) -> (f64, f64, (f64, f64)) {
        let v0 = v0.clamp(self.v0_lo, self.v0_hi);
        let a = (v1 - v0) / self.dt;
        let cap = 10.0 * a.abs() + 1e3;
        (
            v0,
            a,
            range.map_or((a - cap, a + cap), |r| (r.min(), r.max())),
        )
    }

    /// The lowest profile: the fastest fall from `v0_lo` to `v1_lo`, or, when the speed must
    /// rise, the slowest rise (linear over the interval: a rise held for part of it is higher).
    fn lower(&self) -> Ramp {
        if self.v1_lo < self.v0_lo {
            Ramp::new(self.v0_lo, self.a_down, self.v1_lo)
        } else {
            Ramp::linear(self.v0_lo, self.v1_lo, self.dt)
        }
    }

    /// The highest profile: the fastest rise from `v0_hi` to `v1_hi`, or the slowest fall.
    fn upper(&self) -> Ramp {
        if self.v1_hi > self.v0_hi {
            Ramp::new(self.v0_hi, self.a_up, self.v1_hi)
        } else {
            Ramp::linear(self.v0_hi, self.v1_hi, self.dt)
        }
    }

    /// The smallest speed any consistent profile has at `t` s, m/s.
    #[must_use]
    pub fn lowest(&self, t: f64) -> f64 {
        self.lower().at(t)
    }

    /// The largest speed any consistent profile has at `t` s, m/s.
    #[must_use]
    pub fn highest(&self, t: f64) -> f64 {
        self.upper().at(t)
    }

    /// The largest `|v|` over the interval, m/s.
    #[must_use]
    pub fn max_abs_speed(&self) -> f64 {
        let (lo, hi) = (self.lower(), self.upper());
        lo.start
            .abs()
            .max(lo.end.abs())
            .max(hi.start.abs())
            .max(hi.end.abs())
    }

    /// The largest change of speed `|v₁' − v₀'|` of a consistent profile, m/s.
    #[must_use]
    pub fn max_speed_change(&self) -> f64 {
        let up = (self.v1_hi - self.v0_lo).max(0.0).min(self.a_up * self.dt);
        let down = (self.v0_hi - self.v1_lo)
            .max(0.0)
            .min(-self.a_down * self.dt);
        up.max(down)
    }

    /// Whether some consistent profile changes sign inside the interval.
    #[must_use]
    pub fn crosses_zero(&self) -> bool {
        (self.v0_hi > 0.0 && self.lowest(self.dt) < 0.0)
            || (self.v0_lo < 0.0 && self.highest(self.dt) > 0.0)
    }

    /// The signed travel `∫v dt` of every consistent profile lies in the returned interval, m.
    #[must_use]
    pub fn travel_range(&self) -> (f64, f64) {
        (
            self.lower().integral(self.dt),
            self.upper().integral(self.dt),
        )
    }

    /// The largest rise `v₁' − v₀'` and the largest fall `v₀' − v₁'` of a consistent profile,
    /// m/s (each ≥ 0).
    #[must_use]
    pub fn max_rise_and_fall(&self) -> (f64, f64) {
        (
            (self.v1_hi - self.v0_lo).max(0.0).min(self.a_up * self.dt),
            (self.v0_hi - self.v1_lo)
                .max(0.0)
                .min(-self.a_down * self.dt),
        )
    }

    /// The signed travel as a backend sums it over sub-steps of at most `h` s: RK4 integrates
    /// linear pieces exactly; Euler's left sums of a monotone profile are below the integral by
    /// at most `h` times its rise, above it by at most `h` times its fall.
    #[must_use]
    pub fn travel_sum_range(&self, h: f64, left_sums: bool) -> (f64, f64) {
        let (lo, hi) = self.travel_range();
        if left_sums {
            let (rise, fall) = self.max_rise_and_fall();
            (lo - h * rise, hi + h * fall)
        } else {
            (lo, hi)
        }
    }

    /// `∫₀ᵀ max(|lower(t)|, |upper(t)|) dt`, m: an upper bound of `∫|v| dt` for every consistent
    /// profile, exact (to rounding) on the linear pieces.
    #[must_use]
    pub fn abs_speed_integral(&self) -> f64 {
        // lower ≤ upper everywhere, so max(|lower|, |upper|) = max(upper, −lower).
        let (lo, hi) = (self.lower(), self.upper());
        let t_end = self.dt;
        let mut points = [0.0f64; 4];
        let mut n = 0;
        for k in [lo.kink, hi.kink] {
            if k > 0.0 && k < t_end {
                points[n] = k;
                n += 1;
            }
        }
        let inner = &mut points[..n];
        inner.sort_by(f64::total_cmp);
        let f = |t: f64| (hi.at(t), -lo.at(t));
        let mut total = 0.0;
        let mut t0 = 0.0;
        // An instantaneous ramp jumps right after 0: start each piece from its right limit.
        let right = |t: f64| f(t + (t_end * 1e-15).max(f64::MIN_POSITIVE));
        let (mut a0, mut b0) = right(0.0);
        for &t1 in inner.iter().chain(core::iter::once(&t_end)) {
            let (a1, b1) = f(t1);
            let (d0, d1) = (a0 - b0, a1 - b1);
            if d0 * d1 < 0.0 {
                let tc = t0 + (t1 - t0) * d0 / (d0 - d1);
                let wc = a0 + (a1 - a0) * (tc - t0) / (t1 - t0);
                total += 0.5 * (tc - t0) * (a0.max(b0) + wc);
                total += 0.5 * (t1 - tc) * (wc + a1.max(b1));
            } else {
                total += 0.5 * (t1 - t0) * (a0.max(b0) + a1.max(b1));
            }
            t0 = t1;
            (a0, b0) = right(t1);
        }
        total
    }

    /// An upper bound, m, of `Σ h_k |v|` as a backend integrates `∫|v| dt` over sub-steps of at
    /// most `h` s (limits reached exactly inside a sub-step): [`Self::abs_speed_integral`] plus
    /// the discretisation slack. Euler's left sums (`left_sums`) overshoot `∫|v|` only where `|v|`
    /// falls, by at most `h` times the fall (a monotone profile falls in `|v|` on one piece:
    /// towards zero); RK4 is exact on linear `v` (Simpson's rule) except in the one sub-step
    /// where `v` changes sign: Simpson's rule on `|c + a t|` over `[0, h]` with the kink at `τh`
    /// exceeds the integral by `|a| h² (τ/3 − τ²)`, at most `|a| h²/36` (at `τ = 1/6`).
    #[must_use]
    pub fn abs_speed_sum_bound(&self, h: f64, left_sums: bool) -> f64 {
        let slack = if left_sums {
            // |v| falls where a positive speed falls or a negative one rises.
            let (rise, fall) = self.max_rise_and_fall();
            let mut most = 0.0f64;
            if self.v0_hi > 0.0 {
                most = most.max(fall.min(self.v0_hi));
            }
            if self.v0_lo < 0.0 {
                most = most.max(rise.min(-self.v0_lo));
            }
            h * most
        } else if self.crosses_zero() {
            let per_step = ((-self.a_down).max(self.a_up) * h).min(self.max_speed_change());
            h * per_step / 36.0
        } else {
            0.0
        };
        self.abs_speed_integral() + slack
    }
}

/// Relative rounding slack of positions and headings per sub-step (`f64::EPSILON` times a
/// safety factor of 4), times the magnitudes involved and the number of sub-steps.
pub const ROUND_PER_SUBSTEP: f64 = 4.0 * f64::EPSILON;

/// The rounding slack, m, of `substeps` position updates of magnitude up to `scale`.
#[must_use]
#[inline]
pub fn position_rounding(scale: f64, substeps: u32) -> f64 {
    f64::from(substeps.saturating_add(2)) * ROUND_PER_SUBSTEP * scale
}

/// [`Check::Displacement`]: `|p₁ − p₀| ≤ limit`, widened by `slack` (the floor, the position
/// noise of both states, any discretisation bound) and the rounding of `substeps` position
/// updates of magnitude `|p|`.
#[must_use]
pub fn displacement_violation(
    from: DVec2,
    to: DVec2,
    limit: f64,
    substeps: u32,
    slack: f64,
) -> Option<Violation> {
    let scale = from.abs().max_element() + to.abs().max_element() + limit;
    crate::bound_violation(
        Check::Displacement,
        (to - from).length(),
        f64::NEG_INFINITY,
        limit,
        slack + position_rounding(scale, substeps),
    )
}

/// [`Check::Heading`]: the folded heading change from `from` to `to` at most `limit` rad,
/// widened by `slack` (the floor and the heading noise of both states) and the rounding of
/// `substeps` heading updates.
#[must_use]
pub fn heading_violation(
    from: f64,
    to: f64,
    limit: f64,
    substeps: u32,
    slack: f64,
) -> Option<Violation> {
    let scale = from.abs() + to.abs() + core::f64::consts::TAU + limit;
    crate::bound_violation(
        Check::Heading,
        heading_change(from, to).abs(),
        f64::NEG_INFINITY,
        limit,
        slack + position_rounding(scale, substeps),
    )
}

/// [`held_accel`] of the recorded transition `t` under a model's `limits` (its speed and
/// acceleration ranges) and the noise of its speeds.
#[must_use]
pub fn held_accel_of(
    t: crate::Recorded<'_>,
    limits: &kinetics2d_state::VehicleLimits,
    tol: &Tolerance,
    out: &mut Vec<Violation>,
) -> Option<SpeedEnvelope> {
    let dt = f64::from(t.interval) / 1000.0;
    let (v0, v1) = (t.last.speed, t.state.speed);
    held_accel(
        v0,
        v1,
        dt,
        limits.speed,
        limits.accel,
        t.noise.speed,
        tol,
        out,
    )
}

/// Checks the longitudinal part of a transition of a held-acceleration model under speed noise
/// `noise` (m/s): a true start speed within the noise of `v0` inside the speed range and a true
/// end speed within the noise of `v1` inside it ([`Check::Speed`], the value the recorded speed),
/// and a change between them that an acceleration of the range held for part of the interval
/// gives ([`Check::Accel`], with the recorded `(v₁ − v₀)/T` as the value). Appends the
/// violations to `out`; returns the envelope of the consistent profiles, or `None` when there is
/// none.
#[must_use]
#[allow(clippy::too_many_arguments)]
pub fn held_accel(
    v0: f64,
    v1: f64,
    dt: f64,
    speed_range: Option<Bounds>,
    accel_range: Option<Bounds>,
    noise: f64,
    tol: &Tolerance,
    out: &mut Vec<Violation>,
) -> Option<SpeedEnvelope> {
    let slack = tol.speed + ROUNDING * (1.0 + v0.abs() + v1.abs());
    let band = |v: f64| {
        let (mut lo, mut hi) = (v - noise - slack, v + noise + slack);
        if let Some(r) = speed_range {
            lo = lo.max(r.min());
            hi = hi.min(r.max());
        }
        (lo, hi)
    };
    let (v0_lo, v0_hi) = band(v0);
    let (v1_lo, v1_hi) = band(v1);
    let before = out.len();
    if let Some(r) = speed_range {
        for (v, lo, hi) in [(v0, v0_lo, v0_hi), (v1, v1_lo, v1_hi)] {
            if lo > hi {
                out.extend(crate::bound_violation(
                    Check::Speed,
                    v,
                    r.min(),
                    r.max(),
                    noise + slack,
                ));
            }
        }
    }
    if out.len() > before {
        return None;
    }
    let (a_down, a_up) = accel_range.map_or((f64::NEG_INFINITY, f64::INFINITY), |a| {
        (
            (a.min() - tol.accel).min(0.0),
            (a.max() + tol.accel).max(0.0),
        )
    });
    let implied = (v1 - v0) / dt;
    if v1_lo - v0_hi > a_up * dt {
        out.push(Violation {
            check: Check::Accel,
            value: implied,
            limit: a_up + ((v1 - v1_lo) + (v0_hi - v0)) / dt,
        });
        return None;
    }
    if v1_hi - v0_lo < a_down * dt {
        out.push(Violation {
            check: Check::Accel,
            value: implied,
            limit: a_down - ((v1_hi - v1) + (v0 - v0_lo)) / dt,
        });
        return None;
    }
    Some(SpeedEnvelope {
        dt,
        v0_lo,
        v0_hi,
        v1_lo,
        v1_hi,
        a_down,
        a_up,
        range: speed_range,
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

    fn env(
        v0: f64,
        v1: f64,
        dt: f64,
        speed: Option<Bounds>,
        accel: Option<Bounds>,
    ) -> SpeedEnvelope {
        let mut out = Vec::new();
        let tol = Tolerance {
            speed: 0.0,
            accel: 0.0,
            ..Tolerance::default()
        };
        held_accel(v0, v1, dt, speed, accel, 0.0, &tol, &mut out).unwrap()
    }

    /// A fine midpoint sum of `f` over `[0, t]`.
    fn quad(f: impl Fn(f64) -> f64, t: f64) -> f64 {
        let n = 200_000;
        let h = t / f64::from(n);
        (0..n).map(|i| f((f64::from(i) + 0.5) * h) * h).sum()
    }

    #[test]
    fn an_accelerating_profile_may_ramp_then_hold() {
        // 10 → 10.2 m/s in 0.1 s with a ≤ 4: the fastest profile ramps at 4 m/s² for 0.05 s and
        // holds 10.2; the slowest is the linear one (hold only at the end).
        let e = env(10.0, 10.2, 0.1, None, Some(bounds(-8.0, 4.0)));
        let (lo, hi) = e.travel_range();
        assert!((lo - 1.01).abs() < 1e-9, "{lo}");
        assert!(
            (hi - (10.0 * 0.05 + 2.0 * 0.05 * 0.05 + 10.2 * 0.05)).abs() < 1e-9,
            "{hi}"
        );
        assert!((e.abs_speed_integral() - hi).abs() < 1e-9);
        assert!((e.max_speed_change() - 0.2).abs() < 1e-9);
    }

    #[test]
    fn integral_through_zero() {
        // v from 1 towards −1 at up to −4 m/s² over 0.5 s (range [−5, 2]), upper 1 → 1 held.
        let e = env(
            1.0,
            -1.0,
            0.5,
            Some(bounds(-5.0, 2.0)),
            Some(bounds(-4.0, 4.0)),
        );
        assert!(e.crosses_zero());
        let exact = quad(|t| e.highest(t).abs().max(e.lowest(t).abs()), 0.5);
        assert!((e.abs_speed_integral() - exact).abs() < 1e-9);
        // Magnitudes crossing: a profile falling fast through zero overtakes the held one.
        let e = SpeedEnvelope {
            dt: 0.2,
            v0_lo: 0.5,
            v0_hi: 0.5,
            v1_lo: -1.5,
            v1_hi: 0.7,
            a_down: -10.0,
            a_up: 1.0,
            range: None,
        };
        let exact = quad(|t| e.highest(t).abs().max(e.lowest(t).abs()), 0.2);
        assert!((e.abs_speed_integral() - exact).abs() < 1e-9, "{exact}");
    }

    #[test]
    fn no_accel_range_jumps_at_once() {
        let e = env(20.0, 30.0, 0.1, Some(bounds(0.0, 30.0)), None);
        assert!(e.a_up.is_infinite());
        assert!((e.abs_speed_integral() - 3.0).abs() < 1e-9);
        assert!((e.travel_range().0 - 2.5).abs() < 1e-9);
    }

    #[test]
    fn accel_outside_the_range_is_reported_with_the_noise() {
        let tol = Tolerance {
            speed: 0.0,
            accel: 0.0,
            ..Tolerance::default()
        };
        let (speed, accel) = (Some(bounds(0.0, 30.0)), Some(bounds(-8.0, 3.0)));
        let mut out = Vec::new();
        assert!(held_accel(10.0, 12.0, 0.1, speed, accel, 0.0, &tol, &mut out).is_none());
        assert_eq!(out[0].check, Check::Accel);
        assert!((out[0].value - 20.0).abs() < 1e-9 && (out[0].limit - 3.0).abs() < 1e-9);
        // 0.85 m/s of noise on each end: 2 − 1.7 = 0.3 m/s in 0.1 s is reachable.
        out.clear();
        assert!(held_accel(10.0, 12.0, 0.1, speed, accel, 0.85, &tol, &mut out).is_some());
        out.clear();
        assert!(held_accel(10.0, 12.0, 0.1, speed, accel, 0.84, &tol, &mut out).is_none());
        assert!((out[0].limit - (3.0 + 16.8)).abs() < 1e-9, "{out:?}");
    }

    #[test]
    fn speeds_outside_the_range_are_reported_for_either_state() {
        let tol = Tolerance::default();
        let r = Some(bounds(0.0, 30.0));
        let mut out = Vec::new();
        assert!(held_accel(31.0, 29.0, 0.1, r, None, 0.5, &tol, &mut out).is_none());
        assert_eq!((out[0].check, out[0].value), (Check::Speed, 31.0));
        out.clear();
        assert!(held_accel(31.0, 29.9, 0.1, r, None, 1.5, &tol, &mut out).is_some());
    }
}
