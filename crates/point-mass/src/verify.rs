//! Sound feasibility checks of one point-mass transition under measurement noise, and the search
//! for a reproducing acceleration.
//!
//! The true velocities lie in annular sectors ([`Sector`]: speed within `noise.speed`, direction
//! within `noise.heading`, inside the speed range), the true positions within `noise.position`.
//! A true motion is an acceleration `a` (`|a|` at most the range's maximum) held until some
//! `t_c ≤ T`, then the velocity held (what the model does at a speed limit; allowed at any speed,
//! which keeps the verdict monotone in the limits): `v₁' = v₀' + a t_c`,
//! `Δp'/T = (v₀' + v₁')/2 + μ (v₁' − v₀')` with `μ = (1 − t_c/T)/2 ∈ [0, ½ − |v₁' − v₀'|/(2 a_max T)]`.
//! Necessary conditions (docs/verification.md):
//! - **speed**: each recorded speed within the noise of the speed range;
//! - **velocity change**: the distance between the two sectors at most `a_max T`;
//! - **accel**: `2 dist(Δp/T, S₀)/T` and `2 dist(Δp/T, S₁)/T` (the least position-implied
//!   accelerations from either end) at most `a_max + 4 δp/T²`;
//! - **displacement**: `|Δp| ≤ ∫₀ᵀ min(v_max, |v₀|_max + a_max t) dt + 2 δp`;
//! - **reproduction**: `Δp/T − (v₀ + v₁)/2` within `max(R₀, R₁) + 2 δp/T` of the segment
//!   `{μ (v₁ − v₀) : 0 ≤ μ ≤ μ_max}` (`R` the sectors' radii about the recorded velocities).
//!
//! The search: the model's own step from the recorded start shifted inside its sector, under
//! the acceleration of the velocity change; a reproduction within the noise proves feasibility.

use kinetics2d_state::{DVec2, PhysicsModel, Result, State};
use kinetics2d_verify::derive::MotionBounds;
use kinetics2d_verify::infer::{Options, solve};
use kinetics2d_verify::window::curvature_violation;
use kinetics2d_verify::{
    Check, Inferred, Recorded, Sector, Tolerance, Verifier, Violation, WindowSpan, WindowVerifier,
    bound_violation, position_rounding,
};

use crate::{PointMass, PointMassBackend, norm};

/// Relative floating-point slack of positions, used to widen the acceleration bound by the
/// rounding of `Δp` (`rel · (|p0| + |p1| + |v0| T) · 2 / T²`).
const POSITION_REL: f64 = 1e-13;

/// What the bound checks found, for the search.
pub struct Geometry {
    dt: f64,
    s0: Sector,
    s1: Sector,
    /// The recorded velocities moved radially into their sectors.
    v0: DVec2,
    v1: DVec2,
    /// The recorded velocities as they are: the centres of the reproduction condition, which
    /// do not depend on the limits (so that tighter limits only shrink its radii and its
    /// segment, and never accept more).
    c0: DVec2,
    c1: DVec2,
    /// The position slack of the reproduction, m (noise of both ends, floor, rounding).
    position_slack: f64,
}

impl PointMass {
    /// The tolerance the checks use as their floor.
    fn floor(&self) -> Tolerance {
        self.tolerance
    }

    /// The largest acceleration the checks allow (the range's top plus `tol.accel`) and the
    /// top speed, each ∞ without its range.
    fn tops(&self, tol: &Tolerance) -> (f64, f64) {
        let limits = self.limits();
        (
            limits.accel.map_or(f64::INFINITY, |r| r.max() + tol.accel),
            limits
                .speed
                .map_or(f64::INFINITY, kinetics2d_state::Bounds::max),
        )
    }

    /// [`Check::Reproduction`]: the mean velocity against the segment of the held-then-frozen
    /// motions (module documentation). Euler's radial clip at a limit moves the mean by at most
    /// `a_max h` from such a motion.
    fn reproduction_violation(
        &self,
        g: &Geometry,
        mean: DVec2,
        a_max: f64,
        position_slack: f64,
    ) -> Option<Violation> {
        // The farthest sector points from the recorded velocities (on the bisectors, possibly
        // beyond the speed range by up to the noise).
        let r0 = g.s0.farthest_from_bisector(norm(g.c0));
        let r1 = g.s1.farthest_from_bisector(norm(g.c1));
        let clip = match (self.params().backend, self.limits().speed) {
            (PointMassBackend::Euler, Some(_)) if a_max.is_finite() => {
                a_max * f64::from(self.delta_t()) / 1000.0
            }
            (PointMassBackend::Euler, Some(_)) => return None,
            _ => 0.0,
        };
        let w = g.c1 - g.c0;
        let mu_max = if a_max.is_finite() && a_max > 0.0 {
            (0.5 - (norm(w) - r0 - r1 - clip).max(0.0) / (2.0 * a_max * g.dt)).clamp(0.0, 0.5)
        } else {
            0.5
        };
        let r = mean - (g.c0 + g.c1) * 0.5;
        let ww = w.length_squared();
        let mu = if ww > 0.0 {
            (r.dot(w) / ww).clamp(0.0, mu_max)
        } else {
            0.0
        };
        bound_violation(
            Check::Reproduction,
            norm(r - w * mu),
            f64::NEG_INFINITY,
            r0.max(r1) + position_slack / g.dt + clip,
            0.0,
        )
    }

    /// The model's own step from the recorded start moved to `v0` under `accel`, and its
    /// residual against `state` (≤ 1: reproduced).
    fn attempt(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        g: &Geometry,
        v0: DVec2,
        accel: DVec2,
    ) -> Option<(f64, DVec2)> {
        let start = State {
            velocity: v0,
            speed: norm(v0),
            ..*last
        };
        let step = self.step(&start, accel, Some(interval)).ok()?;
        let end = step.state;
        let position = (end.position - state.position).length() / g.position_slack;
        let tol = self.floor();
        let radius = g.s1.farthest_from_bisector(norm(g.v1)) + tol.speed;
        let velocity = (end.velocity - g.v1).length() / radius;
        let outside = g.s1.distance_to_point(end.velocity) > tol.speed;
        let residual = position.max(velocity);
        Some((
            if outside {
                residual.max(1.0 + velocity)
            } else {
                residual
            },
            step.action,
        ))
    }
}

impl Verifier for PointMass {
    type Action = DVec2;
    type Found = Geometry;

    /// Without `speed_range` no speed is checked; without `accel_range` neither the
    /// acceleration nor the velocity change is (only the reproduction condition with a jump of
    /// the velocity allowed, and the travel at the top speed).
    fn unchecked_notes(&self) -> Vec<String> {
        kinetics2d_verify::coverage::RangeNotes {
            no_accel: "no accel_range: accelerations and velocity changes are not checked (any \
                       acceleration that reproduces the state is accepted)",
            no_steer: None,
            wide_steer: None,
        }
        .notes(self.limits())
    }

    /// The point mass moves on a once continuously differentiable path with `|p''|` at most the
    /// acceleration limit (both backends, a held speed included), along its heading.
    fn motion_bounds(&self) -> MotionBounds {
        MotionBounds {
            accel: self.limits().accel.map(|r| r.max() + self.floor().accel),
            direction_offset: Some(0.0),
        }
    }

    #[allow(clippy::too_many_lines)]
    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<Geometry> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let tol = self.floor();
        let dt = f64::from(interval) / 1000.0;
        let speed_noise = noise.speed + tol.speed;
        let dir_noise = noise.heading + tol.heading;
        let sector = |s: &State| {
            Sector::around(
                s.velocity,
                s.heading,
                speed_noise,
                dir_noise,
                self.limits().speed,
            )
        };
        let (s0, s1) = (sector(last), sector(state));
        let (Some(s0), Some(s1)) = (s0, s1) else {
            let range = self.limits().speed?;
            for (s, sector) in [(last, s0), (state, s1)] {
                if sector.is_none() {
                    out.extend(bound_violation(
                        Check::Speed,
                        norm(s.velocity),
                        range.min(),
                        range.max(),
                        speed_noise,
                    ));
                }
            }
            return None;
        };
        let inside = |s: &Sector, v: DVec2| s.on_bisector(norm(v).clamp(s.r_lo, s.r_hi));
        let (v0, v1) = (inside(&s0, last.velocity), inside(&s1, state.velocity));
        let dp = state.position - last.position;
        let mean = dp / dt;
        let substeps = match self.params().backend {
            PointMassBackend::Euler => interval.div_ceil(self.delta_t()),
            PointMassBackend::Newton => 1,
        };
        let scale = last.position.abs().max_element()
            + state.position.abs().max_element()
            + (norm(v0) + norm(v1)) * dt;
        let rounding = POSITION_REL * scale + position_rounding(scale, substeps);
        let position_slack = 2.0 * noise.position + rounding;
        let geometry = Geometry {
            dt,
            s0,
            s1,
            v0,
            v1,
            c0: last.velocity,
            c1: state.velocity,
            position_slack: position_slack + tol.position,
        };
        let Some(range) = self.limits().accel else {
            // Any acceleration: the speed limit's travel and the reproduction condition with μ
            // up to ½ (a jump, held).
            if let Some(r) = self.limits().speed {
                out.extend(bound_violation(
                    Check::Displacement,
                    norm(dp),
                    f64::NEG_INFINITY,
                    r.max() * dt,
                    position_slack + tol.position,
                ));
            }
            out.extend(self.reproduction_violation(&geometry, mean, f64::INFINITY, position_slack));
            return out.is_empty().then_some(geometry);
        };
        let a_max = range.max() + tol.accel;
        out.extend(bound_violation(
            Check::VelocityChange,
            s0.distance_to(&s1),
            f64::NEG_INFINITY,
            a_max * dt,
            0.0,
        ));
        let accel_slack = 2.0 * position_slack / (dt * dt);
        let implied = 2.0 * s0.distance_to_point(mean).max(s1.distance_to_point(mean)) / dt;
        out.extend(bound_violation(
            Check::Accel,
            implied,
            f64::NEG_INFINITY,
            a_max,
            accel_slack,
        ));
        // The travel (after the acceleration checks, which name a jump first): |v(t)| ≤ min(v_max, |v₀'| + a_max t) (Euler's trapezoid of this concave
        // bound is below its integral).
        let (a_top, v_top) = self.tops(&tol);
        let travel = if a_top.is_infinite() {
            v_top * dt
        } else {
            let t_top = ((v_top - s0.r_hi) / a_top).clamp(0.0, dt);
            s0.r_hi * t_top
                + 0.5 * a_top * t_top * t_top
                + (s0.r_hi + a_top * t_top).min(v_top) * (dt - t_top)
        };
        if travel.is_finite() {
            out.extend(bound_violation(
                Check::Displacement,
                norm(dp),
                f64::NEG_INFINITY,
                travel,
                position_slack + tol.position,
            ));
        }
        out.extend(self.reproduction_violation(&geometry, mean, a_max, position_slack));
        out.is_empty().then_some(geometry)
    }

    /// The admissible acceleration that best reproduces `last → state` from a start inside the
    /// start's sector: first the acceleration of the velocity change with both ends shifted
    /// alike (which moves the mean velocity without changing the acceleration), then the
    /// position-implied ones, then a short least-squares refinement.
    fn reproduce(&self, t: Recorded<'_>, g: &Geometry) -> Option<Inferred<DVec2>> {
        let (state, last, interval) = (t.state, t.last, t.interval);
        let dt = g.dt;
        let mean = (state.position - last.position) / dt;
        let r = mean - (g.v0 + g.v1) * 0.5;
        let room =
            g.s0.inscribed_radius(norm(g.v0))
                .min(g.s1.inscribed_radius(norm(g.v1)));
        let shift = if norm(r) > room {
            r * (room / norm(r))
        } else {
            r
        };
        let from_velocity = (g.v1 - g.v0) / dt;
        let mut best = Inferred {
            action: self.clip_accel(from_velocity),
            residual: f64::INFINITY,
        };
        let consider = |v0: DVec2, accel: DVec2, best: &mut Inferred<DVec2>| {
            if let Some((residual, action)) = self.attempt(state, last, interval, g, v0, accel) {
                if residual < best.residual {
                    *best = Inferred { action, residual };
                }
            }
            best.residual <= 1.0
        };
        for v0 in [g.v0 + shift, g.v0] {
            if consider(v0, from_velocity, &mut best) {
                return Some(best);
            }
        }
        let from_position = (mean - g.v0) * (2.0 / dt);
        for accel in [from_position, (from_position + from_velocity) * 0.5] {
            if consider(g.v0, accel, &mut best) {
                return Some(best);
            }
        }
        // A limit reached inside the interval: refine the acceleration from the best start.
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
        let v0 = g.v0 + shift;
        let tol = self.floor();
        let residual = |a: [f64; 2]| -> Option<[f64; 4]> {
            let start = State {
                velocity: v0,
                speed: norm(v0),
                ..*last
            };
            let next = self
                .step(&start, DVec2::new(a[0], a[1]), Some(interval))
                .ok()?
                .state;
            let dv = next.velocity - g.v1;
            let radius = g.s1.inscribed_radius(norm(g.v1)).max(tol.speed);
            Some([
                (next.position.x - state.position.x) / g.position_slack,
                (next.position.y - state.position.y) / g.position_slack,
                dv.x / radius,
                dv.y / radius,
            ])
        };
        let start = best.action;
        let s = solve(
            residual,
            [start.x, start.y],
            [-max, -max],
            [max, max],
            Options {
                max_iterations: 8,
                target: 0.5,
                ..Options::default()
            },
        );
        consider(v0, DVec2::new(s.x[0], s.x[1]), &mut best);
        Some(best)
    }
}

impl WindowVerifier for PointMass {
    /// The transitions' conditions, and over the window: the velocity change between the first
    /// and the last state (`dist(S_first, S_last) ≤ a_max W`), the travel (`|Δp| ≤` the sum of the
    /// intervals' travel bounds `+ 2δp`), and the curvature of the path (the point mass moves on
    /// a once continuously differentiable path with `|p''| ≤ a_max`:
    /// [`kinetics2d_verify::window::curvature_violation`]).
    fn check_span(&self, window: WindowSpan<'_>, out: &mut Vec<Violation>) -> Result<()> {
        let (states, intervals) = (window.states, window.intervals);
        let (first, last, noise) = (window.first, window.last, window.noise);
        let tol = self.floor();
        let sector = |s: &State| {
            Sector::around(
                s.velocity,
                s.heading,
                noise.speed + tol.speed,
                noise.heading + tol.heading,
                self.limits().speed,
            )
        };
        let span: f64 = intervals.iter().sum();
        let (a_max, v_top) = self.tops(&tol);
        let scale = first.position.abs().max_element() + last.position.abs().max_element();
        let substeps = u32::try_from(states.len())
            .unwrap_or(u32::MAX)
            .saturating_mul(2);
        let rounding = POSITION_REL * scale + position_rounding(scale, substeps);
        if let (Some(s0), Some(s1)) = (sector(first), sector(last)) {
            out.extend(bound_violation(
                Check::VelocityChange,
                s0.distance_to(&s1),
                f64::NEG_INFINITY,
                a_max * span,
                0.0,
            ));
        }
        // The travel: `∫ min(v_max, r + a_max t)` from a speed `r`, per interval from each
        // state's, and over the whole window from the first's (or, backwards, the last's).
        let ramp = |r: f64, dt: f64| {
            let r = r.min(v_top);
            if a_max.is_infinite() {
                v_top * dt
            } else {
                let t_top = ((v_top - r) / a_max).clamp(0.0, dt);
                r * t_top
                    + 0.5 * a_max * t_top * t_top
                    + (r + a_max * t_top).min(v_top) * (dt - t_top)
            }
        };
        let fastest = |s: &State| norm(s.velocity) + noise.speed + tol.speed;
        let per_interval: f64 = states
            .iter()
            .zip(intervals)
            .map(|(s, &dt)| ramp(fastest(s), dt))
            .sum();
        let travel = per_interval
            .min(ramp(fastest(first), span))
            .min(ramp(fastest(last), span));
        if travel.is_finite() {
            out.extend(bound_violation(
                Check::Displacement,
                norm(last.position - first.position),
                f64::NEG_INFINITY,
                travel,
                2.0 * noise.position + tol.position + rounding,
            ));
        }
        out.extend(curvature_violation(
            states,
            a_max,
            noise.position + rounding,
        ));
        Ok(())
    }
}
