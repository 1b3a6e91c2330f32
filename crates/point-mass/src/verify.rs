//! Sound feasibility checks of one point-mass transition, and action inference.
//!
//! Bounds (necessary conditions): with the velocity `v0` of `last` clamped onto the speed range
//! (as `step` does), the implied constant acceleration is `a = 2 (Δp − v0 T) / T²`. Every backend
//! keeps `|a| ≤ max accel` (the newton backend's frozen velocity and the euler backend's
//! trapezoid positions only lower it) and the velocity change `|v1 − v0| ≤ max accel · T`; the
//! new speed lies in the speed range. A positive minimum acceleration is not a bound: a velocity
//! frozen at a speed limit lowers the implied acceleration below it legitimately.
//!
//! Inference: the acceleration that reproduces `(p1, v1)` is solved for by least squares over
//! the model's own step, starting from `(v1 − v0) / T` (exact when no limit is touched).

use kinetics2d_state::{DVec2, PhysicsModel, Result, State};
use kinetics2d_verify::infer::{Options, solve};
use kinetics2d_verify::{
    Check, Decision, Inferred, Transition, Verifier, Violation, bound_violation,
};

use crate::{PointMass, norm};

/// Relative floating-point slack of positions, used to widen the acceleration bound by the
/// rounding of `Δp` (`rel · (|p0| + |p1| + |v0| T) · 2 / T²`).
const POSITION_REL: f64 = 1e-13;

impl PointMass {
    /// The verdict on `last_state → state` over `interval` ms (by default the frame difference):
    /// the violated bounds, and the inferred acceleration with its residual.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms.
    pub fn check_transition(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<Transition<DVec2>> {
        let interval = kinetics2d_verify::transition_interval(state, last_state, interval)?;
        Verifier::check_transition(self, state, last_state, interval)
    }
}

impl Verifier for PointMass {
    type Action = DVec2;

    fn check_bounds(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        let tol = self.tolerance;
        let dt = f64::from(interval) / 1000.0;
        if let Some(range) = self.limits().speed {
            let speed = norm(state.velocity);
            out.extend(bound_violation(
                Check::Speed,
                speed,
                range.min(),
                range.max(),
                tol.speed,
            ));
        }
        if let Some(range) = self.limits().accel {
            let v0 = self.clamp_velocity(last.velocity, last.heading);
            let implied = (state.position - last.position - v0 * dt) * (2.0 / (dt * dt));
            let scale = last.position.abs().max_element()
                + state.position.abs().max_element()
                + v0.abs().max_element() * dt;
            let slack = tol.accel + POSITION_REL * scale * 2.0 / (dt * dt);
            let magnitude = norm(implied);
            out.extend(bound_violation(
                Check::Accel,
                magnitude,
                f64::NEG_INFINITY,
                range.max(),
                slack,
            ));
            let dv = state.velocity - v0;
            out.extend(bound_violation(
                Check::VelocityChange,
                norm(dv),
                f64::NEG_INFINITY,
                range.max() * dt,
                tol.speed,
            ));
        }
        Ok(())
    }

    fn check_transition(
        &self,
        state: &State,
        last: &State,
        interval: u32,
    ) -> Result<Transition<DVec2>> {
        let mut violations = Vec::new();
        self.check_bounds(state, last, interval, &mut violations)?;
        if !violations.is_empty() {
            return Ok(Transition {
                frame: state.frame,
                interval,
                valid: false,
                violations,
                inferred: None,
                decided_by: Decision::Bounds,
            });
        }
        let inferred = self.infer(state, last, interval);
        if inferred.residual <= 1.0 {
            return Ok(Transition {
                frame: state.frame,
                interval,
                valid: true,
                violations,
                inferred: Some(inferred),
                decided_by: Decision::Inference,
            });
        }
        // When no speed limit is touched, both backends give v1 = v0 + a T exactly, so the
        // first start, (v1 − v0) / T, is the action itself and reproduces the state. A residual
        // above tolerance therefore proves infeasibility unless a limit was reachable within the
        // interval: there the clipping makes the map piecewise and the solve may stall, and the
        // bounds (passed) decide.
        if self.limit_reachable(last, interval) {
            return Ok(Transition {
                frame: state.frame,
                interval,
                valid: true,
                violations,
                inferred: Some(inferred),
                decided_by: Decision::OuterBound,
            });
        }
        violations.push(Violation {
            check: Check::Reproduction,
            value: inferred.residual,
            limit: 1.0,
        });
        Ok(Transition {
            frame: state.frame,
            interval,
            valid: false,
            violations,
            inferred: Some(inferred),
            decided_by: Decision::Inference,
        })
    }
}

impl PointMass {
    /// Whether some admissible acceleration can bring the speed of `last` onto an end of the
    /// speed range within `interval` ms.
    fn limit_reachable(&self, last: &State, interval: u32) -> bool {
        let Some(range) = self.limits().speed else {
            return false;
        };
        let Some(accel) = self.limits().accel else {
            return true;
        };
        let dt = f64::from(interval) / 1000.0;
        let tol = self.tolerance.speed;
        let v0 = self.clamp_velocity(last.velocity, last.heading);
        let speed = norm(v0);
        let reach = accel.max() * dt;
        speed + reach >= range.max() - tol
            || (range.min() > 0.0 && speed - reach <= range.min() + tol)
    }

    /// The admissible acceleration that best reproduces `last → state`.
    fn infer(&self, state: &State, last: &State, interval: u32) -> Inferred<DVec2> {
        let dt = f64::from(interval) / 1000.0;
        let tol = self.tolerance;
        let v0 = self.clamp_velocity(last.velocity, last.heading);
        // Starts: the velocity-implied and the position-implied constant accelerations (equal
        // when no limit is touched); a limit hit inside the interval lies between them.
        let from_velocity = (state.velocity - v0) / dt;
        let from_position = (state.position - last.position - v0 * dt) * (2.0 / (dt * dt));
        let max = self.limits().accel.map_or_else(
            || {
                from_velocity
                    .abs()
                    .max_element()
                    .max(from_position.abs().max_element())
                    * 4.0
                    + 100.0
            },
            kinetics2d_state::Bounds::max,
        );
        let residual = |a: [f64; 2]| -> Option<[f64; 4]> {
            let next = self
                .step(last, DVec2::new(a[0], a[1]), Some(interval))
                .ok()?
                .state;
            Some([
                (next.position.x - state.position.x) / tol.position,
                (next.position.y - state.position.y) / tol.position,
                (next.velocity.x - state.velocity.x) / tol.speed,
                (next.velocity.y - state.velocity.y) / tol.speed,
            ])
        };
        let mut best = None::<kinetics2d_verify::infer::Solution>;
        for start in [
            from_velocity,
            from_position,
            (from_velocity + from_position) * 0.5,
        ] {
            let start = self.clip_accel(start);
            let s = solve(
                residual,
                [start.x, start.y],
                [-max, -max],
                [max, max],
                Options::default(),
            );
            if best.is_none_or(|b| s.residual < b.residual) {
                best = Some(s);
            }
            if s.residual <= 1.0 {
                break;
            }
        }
        let s = best.unwrap_or(kinetics2d_verify::infer::Solution {
            x: [0.0; 2],
            residual: f64::INFINITY,
            iterations: 0,
        });
        Inferred {
            action: self.clip_accel(DVec2::new(s.x[0], s.x[1])),
            residual: s.residual,
        }
    }
}
