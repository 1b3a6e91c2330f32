//! The motion of the point mass over one step: the closed-form newton backend with the time a
//! speed limit is reached solved for, and the euler backend's sub-steps; the norm they measure
//! speeds with.
//!
//! Two optimizations, each against its plain form in `tests/fast_path.rs`: [`norm`] is the
//! square root of the sum of squares where that is safe (within 1 ulp of `hypot`), and the
//! euler backend's "was the speed clipped" test compares squared speeds (no square root per
//! sub-step), which the reference step (`crate::reference`) does with the norm.

use kinetics2d_integrate::{PointMassBackend, Schedule, newton};
use kinetics2d_state::{Bounds, DVec2, PhysicsModel};

use crate::PointMass;

/// Tolerance of the euler backend's "was the speed clipped" test, m/s (as tactics2d).
const CLIP_EPS: f64 = 1e-12;

impl PointMass {
    /// The motion of one step from `(position, velocity, heading)` under the clipped `accel`
    /// over `schedule`: (position, velocity, heading before wrapping). The kernel the scalar
    /// step and every agent of the batch step run.
    #[inline]
    pub(crate) fn motion(
        &self,
        position: DVec2,
        velocity: DVec2,
        heading: f64,
        accel: DVec2,
        schedule: Schedule,
    ) -> (DVec2, DVec2, f64) {
        let v0 = self.clamp_velocity(velocity, heading);
        match self.params().backend {
            PointMassBackend::Newton => {
                let t = f64::from(schedule.interval_ms()) / 1000.0;
                let (p, v) = self.newton(position, v0, accel, t);
                (p, v, heading_of(v, heading))
            }
            PointMassBackend::Euler => {
                // The clip test on squared speeds. Squares of limits beyond 1.3e154 overflow:
                // capped, so that such speeds take the exact (norm) path instead of being waved
                // through.
                let (lo2, hi2) = self.limits().speed.map_or((0.0, 0.0), |range| {
                    let (lo, hi) = clip_thresholds(range);
                    (lo * lo, (hi * hi).min(f64::MAX))
                });
                let clipped = |v: DVec2| {
                    let s2 = v.length_squared();
                    s2 > hi2 || s2 < lo2
                };
                self.euler(position, v0, heading, accel, schedule, clipped)
            }
        }
    }

    /// Closed-form motion over `t` seconds from a velocity inside the speed range: (position,
    /// velocity), the velocity frozen from the first time the speed reaches a limit on
    /// ([`limit_time`]).
    fn newton(&self, position: DVec2, velocity: DVec2, accel: DVec2, t: f64) -> (DVec2, DVec2) {
        let t1 = self
            .limits()
            .speed
            .map_or(t, |range| limit_time(velocity, accel, t, range));
        let (p1, v1) = newton::constant_acceleration(position, velocity, accel, t1);
        (p1 + v1 * (t - t1), v1)
    }

    /// Forward Euler sub-steps with trapezoid positions from a velocity inside the speed
    /// range: (position, velocity, heading before wrapping). Where `clipped(v')` (the speed of
    /// the new velocity is outside the [`clip_thresholds`]), the new velocity is the limit speed
    /// along the previous direction of motion (the state's heading when starting from rest).
    /// The heading is turned into an angle once, at the end.
    #[inline]
    pub(crate) fn euler(
        &self,
        mut position: DVec2,
        mut velocity: DVec2,
        heading: f64,
        accel: DVec2,
        schedule: Schedule,
        clipped: impl Fn(DVec2) -> bool,
    ) -> (DVec2, DVec2, f64) {
        let range = self.limits().speed;
        for h in schedule {
            let mut next = velocity + accel * h;
            if let Some(range) = range {
                if clipped(next) {
                    next = direction(velocity, heading) * range.clamp(norm(next));
                }
            }
            position += 0.5 * (velocity + next) * h;
            velocity = next;
        }
        (position, velocity, heading_of(velocity, heading))
    }
}

/// The speeds (m/s) below and above which the euler backend clips the speed: the range's ends
/// widened by tactics2d's 1e-12 m/s, the lower one at least 0.
pub(crate) fn clip_thresholds(range: Bounds) -> (f64, f64) {
    ((range.min() - CLIP_EPS).max(0.0), range.max() + CLIP_EPS)
}

/// The Euclidean norm `√(x² + y²)` of `v` (a speed or an acceleration's magnitude): the square
/// root of the sum of squares where that can neither overflow nor lose precision to underflow
/// (within about 1 ulp, as `hypot`), else `f64::hypot`, which scales. About a fifth of the
/// instructions of glibc's `hypot` on the common path; NaN and ±∞ take the `hypot` path.
#[doc(hidden)]
#[must_use]
#[inline]
pub fn norm(v: DVec2) -> f64 {
    let s = v.x * v.x + v.y * v.y;
    if s > 1e-290 && s < 1e290 {
        s.sqrt()
    } else {
        v.x.hypot(v.y)
    }
}

/// The unit vector of `velocity`, or of `heading` when the velocity is zero.
fn direction(velocity: DVec2, heading: f64) -> DVec2 {
    let speed = norm(velocity);
    if speed > 0.0 {
        velocity / speed
    } else {
        DVec2::new(heading.cos(), heading.sin())
    }
}

/// The heading of `velocity`, or `previous` when it is zero (a stopped point mass keeps its
/// heading).
fn heading_of(velocity: DVec2, previous: f64) -> f64 {
    if velocity == DVec2::ZERO {
        previous
    } else {
        kinetics2d_math::scalar::atan2(velocity.y, velocity.x)
    }
}

/// The first time in `[0, t]` at which `|v + a s|` leaves `range` (or `t` if it never does).
/// `v` is inside the range.
#[inline]
fn limit_time(v: DVec2, a: DVec2, t: f64, range: Bounds) -> f64 {
    let mut first = t;
    // Above the maximum: |v(s)|² is convex, so it exceeds the maximum inside [0, t] iff it does
    // at the end.
    let end = v + a * t;
    if norm(end) > range.max() {
        if let Some(s) = newton::time_to_speed(v, a, range.max(), true) {
            first = first.min(s);
        }
    }
    // Below a positive minimum: check the speed at its minimum over [0, t].
    if range.min() > 0.0 {
        // The time of the lowest speed, `−a·v / |a|²` in `[0, t]` (0 without an acceleration);
        // NaN where both overflow (or both are 0): then on speeds scaled so that they do not,
        // which keeps the time.
        let s_min = -a.dot(v) / a.length_squared();
        let s_min = if s_min.is_nan() {
            let (vs, as_, _) = newton::scaled_for_squares(v, a, range.min());
            let a2 = as_.length_squared();
            if a2 > 0.0 { -as_.dot(vs) / a2 } else { 0.0 }
        } else {
            s_min
        };
        let s_min = s_min.clamp(0.0, t);
        let lowest = v + a * s_min;
        if norm(lowest) < range.min() {
            if let Some(s) = newton::time_to_speed(v, a, range.min(), false) {
                first = first.min(s);
            }
        }
    }
    first.clamp(0.0, t)
}
