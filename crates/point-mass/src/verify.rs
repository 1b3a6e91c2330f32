//! Sound feasibility checks of one point-mass transition.
//!
//! A transition `last → state` over `dt` seconds is refused only when no admissible action
//! can produce it. With the velocity `v0` of `last` (clamped onto the speed range, as `step`
//! does), the implied constant acceleration is `a = 2 (Δp − v0 dt) / dt²`. Every backend keeps
//! `|a| ≤ max accel` (the newton backend's frozen velocity and the euler backend's trapezoid
//! positions only lower it), and the velocity change `|v1 − v0| ≤ max accel · dt`. The speed of
//! `state` must lie in the speed range. A positive minimum acceleration is not checked: a
//! velocity frozen at a speed limit lowers the implied acceleration below it legitimately.

use kinetics2d_state::{DVec2, Result, State, frame_interval};

use crate::PointMass;

/// Tolerances of the point mass's `verify_state`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerifyTolerance {
    /// Absolute slack on speeds, m/s. Default: 1e-9.
    pub speed: f64,
    /// Absolute slack on accelerations, m/s². Default: 1e-9.
    pub accel: f64,
    /// Relative floating-point slack on positions, used to widen the acceleration bound by
    /// the rounding of `Δp` (`rel · (|p0| + |p1| + |v0| dt) · 2 / dt²`). Default: 1e-13.
    pub position_rel: f64,
}

impl Default for VerifyTolerance {
    fn default() -> Self {
        Self {
            speed: 1e-9,
            accel: 1e-9,
            position_rel: 1e-13,
        }
    }
}

/// Which check a transition failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Check {
    /// The speed of the new state is outside the speed range.
    Speed,
    /// The implied acceleration's norm exceeds the acceleration range.
    Accel,
    /// The velocity changed by more than the maximum acceleration allows.
    VelocityChange,
}

/// One failed check: the value found and the limit it broke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Violation {
    /// The check.
    pub check: Check,
    /// The value found.
    pub value: f64,
    /// The limit, tolerance included.
    pub limit: f64,
}

impl PointMass {
    /// The checks that the transition `last_state → state` fails (empty when feasible).
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval (by default the frame
    /// difference) is not at least 1 ms.
    pub fn check_transition(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<Vec<Violation>> {
        state.validate()?;
        last_state.validate()?;
        let interval = match interval {
            Some(i) => kinetics2d_state::resolve_interval(Some(i), self.interval)?,
            None => frame_interval(last_state, state)?,
        };
        let tol = self.tolerance;
        let dt = f64::from(interval) / 1000.0;
        let mut violations = Vec::new();
        let speed = state.velocity.x.hypot(state.velocity.y);
        if let Some(range) = self.speed_range {
            if speed > range.max() + tol.speed {
                violations.push(Violation {
                    check: Check::Speed,
                    value: speed,
                    limit: range.max() + tol.speed,
                });
            } else if speed < range.min() - tol.speed {
                violations.push(Violation {
                    check: Check::Speed,
                    value: speed,
                    limit: range.min() - tol.speed,
                });
            }
        }
        if let Some(range) = self.accel_range {
            let v0 = self.clamp_velocity(last_state.velocity, last_state.heading);
            let dp = state.position - last_state.position;
            let implied: DVec2 = (dp - v0 * dt) * (2.0 / (dt * dt));
            let scale = last_state.position.abs().max_element()
                + state.position.abs().max_element()
                + v0.abs().max_element() * dt;
            let slack = tol.accel + tol.position_rel * scale * 2.0 / (dt * dt);
            let norm = implied.x.hypot(implied.y);
            // NaN (from inputs too large for f64) counts as a violation, never as a pass.
            if norm.is_nan() || norm > range.max() + slack {
                violations.push(Violation {
                    check: Check::Accel,
                    value: norm,
                    limit: range.max() + slack,
                });
            }
            let dv = state.velocity - v0;
            let dv_norm = dv.x.hypot(dv.y);
            let dv_limit = range.max() * dt + tol.speed;
            if dv_norm.is_nan() || dv_norm > dv_limit {
                violations.push(Violation {
                    check: Check::VelocityChange,
                    value: dv_norm,
                    limit: dv_limit,
                });
            }
        }
        Ok(violations)
    }
}
