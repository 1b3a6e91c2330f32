//! Point-mass model of a pedestrian (tactics2d's `PointMass`, fixed).
//!
//! State: position, velocity vector and heading. Action: an acceleration vector `(ax, ay)` in
//! m/s², held for the interval. Two backends:
//! - [`PointMassBackend::Newton`] (default): the closed-form constant-acceleration solution over the whole
//!   interval. When the speed would leave `speed_range` during the interval, the time at which
//!   it reaches the limit is solved for, and from there the velocity is frozen at that limit.
//! - [`PointMassBackend::Euler`]: forward Euler on the velocity per `delta_t` sub-step, position by the
//!   trapezoid rule (exact for a constant acceleration); a clipped speed takes the limit speed
//!   along the previous heading.
//!
//! Differences from tactics2d (each tested, listed in `docs/deviations.md`): the acceleration
//! is clipped to `accel_range` by its norm keeping its direction; the speed limit is checked
//! during the interval, not only at its end; an initial speed outside the range is first
//! clamped onto it; a stopped point mass keeps its heading; heading is in `[0, 2π)`.
//!
//! [`BatchStep::step_batch`] steps many agents held in a structure-of-arrays [`PointMassBatch`],
//! bit for bit as the scalar step (`step_batch_par` with the `parallel` feature splits the batch
//! across rayon's threads). Everything a user of this crate alone needs is re-exported here.
//!
//! ```
//! use kinetics2d_point_mass::{DVec2, PhysicsModel, PointMass, PointMassParams, State};
//!
//! let model = PointMass::new(PointMassParams {
//!     speed_range: 5.0.into(),  // [0, 5] m/s
//!     accel_range: 2.0.into(),  // [0, 2] m/s²
//!     ..PointMassParams::default()
//! })
//! .unwrap();
//! let start = State::new(0, 0.0, 0.0, 0.0, 1.0);
//! let step = model.step(&start, DVec2::new(3.0, 0.0), None).unwrap();
//! assert_eq!(step.action, DVec2::new(2.0, 0.0)); // clipped by norm
//! assert_eq!(step.state.frame, 100);
//! assert!((step.state.speed - 1.2).abs() < 1e-12);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

use kinetics2d_integrate::{DEFAULT_INTERVAL_MS, Schedule, newton};
use kinetics2d_state::{ModelCore, RangeKind, advance_frame, resolve_interval, wrap_to_two_pi};

mod batch;
mod verify;

pub use batch::PointMassBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, PointMassBackend};
pub use kinetics2d_state::{
    Bounds, DVec2, Error, PhysicsModel, RangeRule, RangeSpec, Result, State, Step, Trajectory,
    VehicleLimits,
};
pub use kinetics2d_verify::{
    Check, Decision, Inferred, Noise, Report, Summary, Tolerance, Transition, Verifier, Violation,
    report_with,
};

/// Tolerance of the euler backend's "was the speed clipped" test, m/s (as tactics2d).
const CLIP_EPS: f64 = 1e-12;

/// Parameters of a [`PointMass`], by the seed's names.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct PointMassParams {
    /// Speed range, m/s: a number `f` means `[0, f]`; a pair is raised to 0 at each end; a
    /// negative number or an empty pair means no constraint. Default: no constraint.
    pub speed_range: RangeSpec,
    /// Range of the acceleration's norm, m/s², read like `speed_range`. Default: no constraint.
    pub accel_range: RangeSpec,
    /// Default step interval, ms (whole number ≥ 1). Default: 100.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "kinetics2d_state::serde_fields::interval")
    )]
    pub interval: u32,
    /// Requested sub-step of the euler backend, ms: `max(delta_t, 1)` then `min(·, interval)`;
    /// `None` means 5 ms. The newton backend does not sub-step. Default: `None`.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "kinetics2d_state::serde_fields::delta_t")
    )]
    pub delta_t: Option<i64>,
    /// [`PointMassBackend::Newton`] (default) or [`PointMassBackend::Euler`].
    pub backend: PointMassBackend,
}

impl Default for PointMassParams {
    fn default() -> Self {
        Self {
            speed_range: RangeSpec::Unbounded,
            accel_range: RangeSpec::Unbounded,
            interval: DEFAULT_INTERVAL_MS,
            delta_t: None,
            backend: PointMassBackend::Newton,
        }
    }
}

/// A point mass (pedestrian) model. Build it with [`PhysicsModel::new`] or
/// [`PhysicsModel::new_strict`]; its speed and acceleration ranges bound magnitudes
/// ([`VehicleLimits::speed`], [`VehicleLimits::accel`]; it has no steering range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    core: ModelCore<PointMassParams>,
    tolerance: Tolerance,
}

impl PointMass {
    /// The same model with other verification tolerances.
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: Tolerance) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// The acceleration clipped to `accel_range` by its norm, keeping its direction. A zero
    /// vector has no direction and stays zero.
    #[must_use]
    pub fn clip_accel(&self, accel: DVec2) -> DVec2 {
        let Some(range) = self.limits().accel else {
            return accel;
        };
        let norm = norm(accel);
        if norm == 0.0 || range.contains(norm) {
            return accel;
        }
        accel / norm * range.clamp(norm)
    }

    /// The velocity with its speed clamped onto `speed_range`, along its own direction (or along
    /// `heading` when it is zero and the range's minimum is positive).
    #[must_use]
    pub fn clamp_velocity(&self, velocity: DVec2, heading: f64) -> DVec2 {
        let Some(range) = self.limits().speed else {
            return velocity;
        };
        let speed = norm(velocity);
        if range.contains(speed) {
            return velocity;
        }
        let limit = range.clamp(speed);
        if speed == 0.0 {
            DVec2::new(limit * heading.cos(), limit * heading.sin())
        } else {
            velocity / speed * limit
        }
    }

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
            PointMassBackend::Euler => self.euler(position, v0, heading, accel, schedule),
            PointMassBackend::Newton => {
                let t = f64::from(schedule.interval_ms()) / 1000.0;
                let (p, v) = self.newton(position, v0, accel, t);
                (p, v, heading_of(v, heading))
            }
        }
    }

    /// Closed-form motion over `t` seconds: returns (position, velocity).
    fn newton(&self, position: DVec2, velocity: DVec2, accel: DVec2, t: f64) -> (DVec2, DVec2) {
        let t1 = self
            .limits()
            .speed
            .map_or(t, |range| limit_time(velocity, accel, t, range));
        let (p1, v1) = newton::constant_acceleration(position, velocity, accel, t1);
        (p1 + v1 * (t - t1), v1)
    }

    /// Forward Euler sub-steps with trapezoid positions: returns (position, velocity, heading).
    ///
    /// The heading is only needed where a clipped speed is redirected along the direction of
    /// motion, so it is carried as the unit vector of the velocity and turned into an angle
    /// once at the end; the speed is compared squared and only computed when it is out of range.
    fn euler(
        &self,
        mut position: DVec2,
        mut velocity: DVec2,
        heading: f64,
        accel: DVec2,
        schedule: Schedule,
    ) -> (DVec2, DVec2, f64) {
        // Squared thresholds of the "was the speed clipped" test (tactics2d's 1e-12 m/s).
        let limits = self.limits().speed.map(|r| {
            let hi = r.max() + CLIP_EPS;
            let lo = (r.min() - CLIP_EPS).max(0.0);
            // Squares of limits beyond 1.3e154 overflow: cap them so that such speeds take the
            // exact (norm) path instead of being waved through.
            (r, lo * lo, (hi * hi).min(f64::MAX))
        });
        for h in schedule {
            let mut next = velocity + accel * h;
            if let Some((range, lo2, hi2)) = limits {
                let s2 = next.length_squared();
                if s2 > hi2 || s2 < lo2 {
                    let speed = norm(next);
                    // A clipped speed takes the limit along the previous direction of motion
                    // (the state's heading when starting from rest).
                    next = direction(velocity, heading) * range.clamp(speed);
                }
            }
            position += 0.5 * (velocity + next) * h;
            velocity = next;
        }
        (position, velocity, heading_of(velocity, heading))
    }
}

/// The Euclidean norm `√(x² + y²)` of `v` (a speed or an acceleration's magnitude): the square
/// root of the sum of squares where that can neither overflow nor lose precision to underflow
/// (within about 1 ulp, as `hypot`), else `f64::hypot`, which scales. About a fifth of the
/// instructions of glibc's `hypot` on the common path; NaN and ±∞ take the `hypot` path.
#[inline]
pub(crate) fn norm(v: DVec2) -> f64 {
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
        let a2 = a.length_squared();
        let s_min = if a2 > 0.0 {
            (-a.dot(v) / a2).clamp(0.0, t)
        } else {
            0.0
        };
        let lowest = v + a * s_min;
        if norm(lowest) < range.min() {
            if let Some(s) = newton::time_to_speed(v, a, range.min(), false) {
                first = first.min(s);
            }
        }
    }
    first.clamp(0.0, t)
}

impl PhysicsModel for PointMass {
    type Action = DVec2;
    type Params = PointMassParams;

    const NAME: &'static str = "point_mass";

    /// # Errors
    /// [`Error::NonFinite`] for a non-finite range end, [`Error::InvalidMilliseconds`] for an
    /// interval of 0, and with [`RangeRule::Strict`] [`Error::InvalidRange`] wherever the lenient
    /// rule would drop or change a range (a negative number, a negative end, an empty pair).
    fn build(params: PointMassParams, rule: RangeRule) -> Result<Self> {
        let ranges = [RangeSpec::Unbounded, params.speed_range, params.accel_range];
        Ok(Self {
            core: ModelCore::new(
                params,
                (RangeKind::Magnitude, rule),
                ranges,
                params.interval,
                params.delta_t,
            )?,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<PointMassParams> {
        &self.core
    }

    fn step(&self, state: &State, action: DVec2, interval: Option<u32>) -> Result<Step<DVec2>> {
        state.validate()?;
        kinetics2d_state::Action::validate(&action)?;
        let interval = resolve_interval(interval, self.interval())?;
        let frame = advance_frame(state.frame, interval)?;
        let accel = self.clip_accel(action);
        let schedule = Schedule::with_delta_t(interval, self.delta_t())?;
        let (position, velocity, heading) = self.motion(
            state.position,
            state.velocity,
            state.heading,
            accel,
            schedule,
        );
        let out = State {
            frame,
            position,
            heading: wrap_to_two_pi(heading),
            velocity,
            speed: norm(velocity),
            accel: norm(accel),
            acceleration: accel,
            yaw_rate: None,
            slip_angle: None,
            omega_front: None,
            omega_rear: None,
        };
        Ok(Step {
            state: out.validate_output()?,
            action: accel,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `norm` against `hypot`: within 1 ulp where the sum of squares is safe, `hypot` itself
    /// (bit for bit) beyond, and ±∞ / NaN as `hypot` gives them.
    #[test]
    fn norm_is_hypot_to_an_ulp() {
        let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed
        };
        let mut values: Vec<f64> = (0..200_000)
            .map(|_| {
                let bits = next();
                // Sign, and an exponent over most of the f64 range.
                let e = i32::try_from(bits % 1200).unwrap_or(0) - 600;
                let m = 1.0 + f64::from(u32::try_from(bits >> 40).unwrap_or(0)) / 16_777_216.0;
                if bits & 1 == 0 {
                    m * 2f64.powi(e)
                } else {
                    -m * 2f64.powi(e)
                }
            })
            .collect();
        values.extend([
            0.0,
            -0.0,
            1e-300,
            1e300,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ]);
        for w in values.windows(2) {
            let (x, y) = (w[0], w[1]);
            let (fast, exact) = (norm(DVec2::new(x, y)), x.hypot(y));
            let ulps = (fast.to_bits()).abs_diff(exact.to_bits());
            assert!(ulps <= 1, "norm({x:e}, {y:e}) = {fast:e}, hypot {exact:e}");
        }
        for (x, y) in [
            (f64::INFINITY, f64::NAN),
            (f64::NAN, 1.0),
            (f64::NEG_INFINITY, 0.0),
        ] {
            let (fast, exact) = (norm(DVec2::new(x, y)), x.hypot(y));
            assert_eq!(fast.is_nan(), exact.is_nan());
            if !exact.is_nan() {
                assert_eq!(fast, exact);
            }
        }
    }
}
