//! Sound feasibility checks of one kinematic single-track transition, and action inference.
//!
//! Bounds (necessary conditions, [`Verifier::check_bounds`]):
//! - speed and acceleration: [`kinetics2d_verify::held_accel`] (`v̇ = a` held, clipped to the
//!   speed range with the limit reached exactly inside a sub-step);
//! - displacement: `|p₁ − p₀| ≤ ∫ max |v| dt` over the consistent accelerations
//!   ([`SpeedEnvelope::abs_speed_integral`]), plus the discretisation slack of the backend
//!   (Euler's left sums overshoot a decreasing `|v|` by at most `h · max |Δv|` per monotone
//!   piece; RK4 is exact on linear `v` except in the one sub-step where `v` changes sign);
//! - heading: `|Δφ| ≤ g_max · ∫|v| dt` with `g = cos β tan δ / L = tan δ / (L √(1 + k² tan² δ))`
//!   (`k = lr/L`), which increases with `|tan δ|`: its maximum over the steering range is at the
//!   largest `|δ|`, and `1/lr` (its supremum) without a range or beyond ±π/2.
//!
//! Inference: `a` from the speed change, `δ` in closed form from the heading change
//! (`tan δ = c / √(1 − k² c²)`, `c = Δφ L / s`, `s` the backend's own `∫ v dt`), refined by
//! least squares over the model's own step. See docs/verification.md for when a failed
//! reproduction proves infeasibility.

use core::f64::consts::{FRAC_PI_2, TAU};

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_state::{Bounds, PhysicsModel, Result, State, VehicleAction};
use kinetics2d_verify::infer::{Options, Solution, solve};
use kinetics2d_verify::{
    Check, Decision, Inferred, SpeedEnvelope, Transition, Verifier, Violation,
    displacement_violation, heading_change, heading_violation, held_accel,
};

use crate::SingleTrackKinematics;
use crate::rhs::KinematicInput;

/// The largest `|δ|` (rad) the inference searches: just inside ±π/2, where `tan δ` is finite.
const STEER_LIMIT: f64 = FRAC_PI_2 - 1e-9;

/// The largest `|cos β tan δ| / L` over `steer_range` for axle distances `lf`, `lr`, 1/m.
pub(crate) fn max_yaw_per_speed(lf: f64, lr: f64, steer_range: Option<Bounds>) -> f64 {
    match steer_range {
        Some(r) if r.min().abs().max(r.max().abs()) < FRAC_PI_2 => {
            let steer = r.min().abs().max(r.max().abs());
            KinematicInput::new(lf, lr, 0.0, steer).yaw_per_speed.abs()
        }
        _ => 1.0 / lr,
    }
}

/// What [`SingleTrackKinematics::bounds`] found: the envelope and the heading bound.
struct Envelope {
    speed: SpeedEnvelope,
    /// The largest heading change the bounds allow, rad (before tolerance).
    heading_limit: f64,
}

impl SingleTrackKinematics {
    /// The verdict on `last_state → state` over `interval` ms (by default the frame difference):
    /// the violated bounds, the inferred action `(accel, steer)` with its residual, and which
    /// check decided.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms
    /// (frames that do not increase).
    pub fn check_transition(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<Transition<VehicleAction>> {
        let interval = kinetics2d_verify::transition_interval(state, last_state, interval)?;
        Verifier::check_transition(self, state, last_state, interval)
    }

    /// The sub-step `h` (s) and the number of sub-steps of an interval.
    fn substeps(&self, interval: u32) -> (f64, u32) {
        let dt = self.delta_t().min(interval);
        (
            f64::from(dt) / 1000.0,
            interval / dt + u32::from(interval % dt > 0),
        )
    }

    fn bounds(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        out: &mut Vec<Violation>,
    ) -> Option<Envelope> {
        let tol = self.tolerance();
        let dt = f64::from(interval) / 1000.0;
        let speed = held_accel(
            last.speed,
            state.speed,
            dt,
            self.limits().speed,
            self.limits().accel,
            &tol,
            out,
        )?;
        let (h, n) = self.substeps(interval);
        let euler = self.params().backend == SingleTrackBackend::Euler;
        let travel = speed.abs_speed_sum_bound(h, euler);
        out.extend(displacement_violation(
            last.position,
            state.position,
            travel,
            n,
            &tol,
        ));
        // Δφ = g ∫v dt; RK4 integrates the signed ∫v exactly (Simpson on linear v), so only
        // Euler's left sums need the slack.
        let heading_limit = self.max_yaw_per_speed()
            * if euler {
                travel
            } else {
                speed.abs_speed_integral()
            };
        out.extend(heading_violation(
            last.heading,
            state.heading,
            heading_limit,
            n,
            &tol,
        ));
        Some(Envelope {
            speed,
            heading_limit,
        })
    }

    /// The backend's own `∫ v dt` over the interval under acceleration `a` (s), m: RK4 integrates
    /// the linear speed exactly; Euler takes left sums. With a speed limit reached, the continuous
    /// integral (a start value only).
    fn travel(&self, env: &SpeedEnvelope, a: f64, interval: u32) -> f64 {
        let dt = env.dt;
        let v1 = env.speed(a, dt);
        let free = env.v0 + a * dt;
        if v1 != free {
            // A limit was reached at tc: linear until there, then ridden.
            let tc = if a == 0.0 {
                dt
            } else {
                ((v1 - env.v0) / a).clamp(0.0, dt)
            };
            return env.v0 * tc + 0.5 * a * tc * tc + v1 * (dt - tc);
        }
        if self.params().backend == SingleTrackBackend::Euler {
            // Σ h_k t_k over the schedule: n sub-steps of h, then the remainder r.
            let (h, _) = self.substeps(interval);
            let delta_t = self.delta_t().min(interval);
            let full = f64::from(interval / delta_t);
            let r = f64::from(interval % delta_t) / 1000.0;
            let sum_ht = h * h * full * (full - 1.0) * 0.5 + r * full * h;
            env.v0 * dt + a * sum_ht
        } else {
            env.v0 * dt + 0.5 * a * dt * dt
        }
    }

    /// The closed-form steering angle that turns the heading by `turn` over a signed travel `s`.
    fn steer_for(&self, turn: f64, s: f64) -> f64 {
        if s == 0.0 {
            return 0.0;
        }
        let l = self.params().wheel_base();
        let k = self.params().lr / l;
        let c = turn * l / s;
        let q = 1.0 - k * k * c * c;
        if q <= 0.0 {
            return STEER_LIMIT.copysign(c);
        }
        (c / q.sqrt()).atan()
    }

    /// The admissible action that best reproduces `last → state`, and whether a failure to
    /// reproduce is a proof of infeasibility.
    fn infer(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        env: &Envelope,
    ) -> (Inferred<VehicleAction>, bool) {
        let tol = self.tolerance();
        let speed = &env.speed;
        let dt = speed.dt;
        let a0 = (state.speed - speed.v0) / dt;
        let cap = 10.0 * a0.abs() + 1e3;
        let (a_min, a_max) = self.limits().accel.map_or_else(
            || (speed.a_lo.max(a0 - cap), speed.a_hi.min(a0 + cap)),
            |r| (r.min(), r.max()),
        );
        let (d_min, d_max, steer_proof) = match self.limits().steer {
            // A range that lies wholly beyond ±π/2 has no point in (−π/2, π/2): the search
            // runs over the range as given (tan δ of such angles is what the model steps
            // with), and a failure is no proof.
            Some(r) if r.min() > STEER_LIMIT || r.max() < -STEER_LIMIT => (r.min(), r.max(), false),
            Some(r) => (
                r.min().max(-STEER_LIMIT),
                r.max().min(STEER_LIMIT),
                r.min() > -FRAC_PI_2 && r.max() < FRAC_PI_2,
            ),
            None => (-STEER_LIMIT, STEER_LIMIT, true),
        };
        let residual = |x: [f64; 2]| -> Option<[f64; 4]> {
            let next = self
                .step(last, VehicleAction::new(x[0], x[1]), Some(interval))
                .ok()?
                .state;
            Some([
                (next.position.x - state.position.x) / tol.position,
                (next.position.y - state.position.y) / tol.position,
                heading_change(state.heading, next.heading) / tol.heading,
                (next.speed - state.speed) / tol.speed,
            ])
        };
        // Starts: a from the speed change (and, at a limit, the end of the consistent range);
        // δ from each heading change Δφ + 2πk the bounds allow.
        let mut accels = [a0, f64::NAN];
        if speed.limit_touched {
            let edge = if state.speed >= speed.v0 {
                a_max
            } else {
                a_min
            };
            accels[1] = edge;
        }
        let turn = heading_change(last.heading, state.heading);
        let windings = (env.heading_limit / TAU).ceil().min(3.0);
        let mut proof = steer_proof
            && !speed.limit_touched
            && speed.v0 * state.speed >= 0.0
            && env.heading_limit <= 3.0 * TAU;
        let mut best: Option<Solution> = None;
        'starts: for a in accels.into_iter().filter(|a| a.is_finite()) {
            let a = a.clamp(a_min, a_max);
            let s = self.travel(speed, a, interval);
            let mut k = -windings;
            while k <= windings {
                let target = turn + k * TAU;
                k += 1.0;
                if target.abs() > env.heading_limit + 2.0 * tol.heading {
                    continue;
                }
                let d = self.steer_for(target, s).clamp(d_min, d_max);
                let sol = solve(
                    residual,
                    [a, d],
                    [a_min, d_min],
                    [a_max, d_max],
                    Options::default(),
                );
                if best.is_none_or(|b| sol.residual < b.residual) {
                    best = Some(sol);
                }
                if sol.residual <= 1.0 {
                    break 'starts;
                }
            }
        }
        let sol = best.unwrap_or_else(|| {
            proof = false;
            solve(
                residual,
                [a0.clamp(a_min, a_max), 0.0],
                [a_min, d_min],
                [a_max, d_max],
                Options::default(),
            )
        });
        (
            Inferred {
                action: self.limits().clip(VehicleAction::new(sol.x[0], sol.x[1])),
                residual: sol.residual,
            },
            proof,
        )
    }
}

impl Verifier for SingleTrackKinematics {
    type Action = VehicleAction;

    fn check_bounds(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        let _ = self.bounds(state, last, interval, out);
        Ok(())
    }

    fn check_transition(
        &self,
        state: &State,
        last: &State,
        interval: u32,
    ) -> Result<Transition<VehicleAction>> {
        let mut violations = Vec::new();
        let env = self.bounds(state, last, interval, &mut violations);
        let Some(env) = env.filter(|_| violations.is_empty()) else {
            return Ok(Transition {
                frame: state.frame,
                interval,
                valid: false,
                violations,
                inferred: None,
                decided_by: Decision::Bounds,
            });
        };
        let (inferred, proof) = self.infer(state, last, interval, &env);
        let (valid, decided_by) = if inferred.residual <= 1.0 {
            (true, Decision::Inference)
        } else if proof {
            violations.push(Violation {
                check: Check::Reproduction,
                value: inferred.residual,
                limit: 1.0,
            });
            (false, Decision::Inference)
        } else {
            (true, Decision::OuterBound)
        };
        Ok(Transition {
            frame: state.frame,
            interval,
            valid,
            violations,
            inferred: Some(inferred),
            decided_by,
        })
    }
}
