//! Sound outer bounds of one drift-model transition, bounded by the tire's friction limit.
//!
//! With `μ̂ = 1.5 ×` (the tire's largest force per unit load over a grid of slips, slip angles
//! and loads, sampled at construction) `+ 0.1`:
//! - **speed**: the end speed lies in `speed_range`;
//! - **accel**: the dynamic part's `v̇` is a sum of tire forces over `m`, at most
//!   `μ̂ (F_zf + F_zr)/m = μ̂ g` in magnitude (load transfer moves load between the axles, the sum
//!   stays `m g`); the kinematic part's `v̇` is the command `a`; the blend is a convex
//!   combination. So `|v̇| ≤ A = a_max + μ̂ g` with `a_max` the largest `|a|` of `accel_range`
//!   (without a range, the applied `|accel|` the model records in the new state), and
//!   `|v₁ − clamp(v₀)| ≤ A T` (clipping onto the range is a contraction);
//! - **displacement**: `|Δp| ≤ V T`, `V = max(|v₀|, |v₁|) + A T`, capped by the speed range's
//!   largest `|v|` plus `A h` (an RK4 stage inside a sub-step `h` may exceed the range by that);
//! - **heading** (with a steering range inside ±π/2; beyond, `tan δ` is unbounded and no
//!   heading bound is checked): `|Δφ| ≤ (max(|φ̇₀|, V tan δ_max / L) + B T) T`,
//!   `B = μ̂ m g (2 lf + lr)/I_z + a_max tan δ_max / L`: the yaw acceleration of the dynamic
//!   part is at most the largest tire moment over `I_z`, the kinematic part's yaw rate is
//!   `v tan δ / L`-bounded (`φ̇₀` the recorded yaw rate, the kinematic value when missing).
//!
//! The convexity argument holds for the `euler` backend; the `rk4` backend's `ARK4(3)6L[2]SA`
//! has a negative weight (`b₅ = −2260/8211`, `Σ|bᵢ| = 1.55`), so for it these bounds are
//! measured (the acceptance tests), not proven (docs/verification.md).
//!
//! A pass is [`kinetics2d_verify::Decision::OuterBounds`]: not proven feasible, only not proven
//! impossible.

use core::f64::consts::FRAC_PI_2;

use kinetics2d_state::{G, PhysicsModel, VehicleAction, clamp_opt};
use kinetics2d_tire::TireModel;
use kinetics2d_verify::{
    Check, Inferred, Recorded, Verifier, Violation, bound_violation, consider,
    displacement_violation, heading_change, heading_violation, optional_residual, refine,
    replay_allowances, replay_rates,
};

use crate::SingleTrackDrift;

/// Relative widening of the travel and heading bounds (rounding of the integrated values).
const RELATIVE_SLACK: f64 = 1e-9;

impl<T: TireModel + Copy> SingleTrackDrift<T> {
    /// The friction bound `μ̂` (dimensionless) of the verification: 1.5 × the tire's largest
    /// sampled force per unit load, plus 0.1.
    #[must_use]
    pub fn friction_bound(&self) -> f64 {
        1.5 * self.force_ratio + 0.1
    }
}

impl<T: TireModel + Copy + core::fmt::Debug> Verifier for SingleTrackDrift<T> {
    type Action = VehicleAction;
    type Found = [f64; 4];

    /// Without `speed_range` no speed is checked; without `accel_range` speed changes are
    /// bounded only by the tires' friction limit plus each state's recorded `accel`; headings
    /// are bounded only with a steering range inside ±π/2.
    fn unchecked_notes(&self) -> Vec<String> {
        kinetics2d_verify::coverage::RangeNotes {
            no_accel: "no accel_range: accelerations are checked only against the tires' \
                       friction limit plus each state's recorded accel",
            no_steer: Some("no steer_range: headings are not checked"),
            wide_steer: Some("steer_range reaches ±π/2: headings are not checked"),
        }
        .notes(self.limits())
    }

    /// The necessary conditions under `noise`; the speed bands when they all hold.
    #[allow(clippy::too_many_lines)]
    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<[f64; 4]> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let tol = self.tolerance();
        let t = f64::from(interval) / 1000.0;
        let c = &self.consts;
        // The true speeds: within the noise of the recorded ones, inside the speed range.
        let slack =
            tol.speed + kinetics2d_verify::ROUNDING * (1.0 + last.speed.abs() + state.speed.abs());
        let band = |v: f64| {
            let (mut lo, mut hi) = (v - noise.speed - slack, v + noise.speed + slack);
            if let Some(r) = self.limits().speed {
                lo = lo.max(r.min());
                hi = hi.min(r.max());
            }
            (lo, hi)
        };
        let ((v0_lo, v0_hi), (v1_lo, v1_hi)) = (band(last.speed), band(state.speed));
        if let Some(r) = self.limits().speed {
            for (v, lo, hi) in [(last.speed, v0_lo, v0_hi), (state.speed, v1_lo, v1_hi)] {
                if lo > hi {
                    out.extend(bound_violation(
                        Check::Speed,
                        v,
                        r.min(),
                        r.max(),
                        noise.speed + slack,
                    ));
                }
            }
            if !out.is_empty() {
                return None;
            }
        }
        let mu = self.friction_bound();
        let a_cmd = self
            .limits()
            .accel
            .map_or(state.accel.abs(), |r| r.min().abs().max(r.max().abs()));
        let a_max = a_cmd + mu * G + tol.accel;
        let implied = (state.speed - last.speed) / t;
        if v1_lo - v0_hi > a_max * t {
            out.push(Violation {
                check: Check::Accel,
                value: implied,
                limit: a_max + ((state.speed - v1_lo) + (v0_hi - last.speed)) / t,
            });
        } else if v0_lo - v1_hi > a_max * t {
            out.push(Violation {
                check: Check::Accel,
                value: implied,
                limit: -a_max - ((v1_hi - state.speed) + (last.speed - v0_lo)) / t,
            });
        }
        let fastest = v0_lo
            .abs()
            .max(v0_hi.abs())
            .max(v1_lo.abs())
            .max(v1_hi.abs());
        let reach = fastest + a_max * t;
        // The speed range caps the speed after every sub-step, but an RK4 stage inside a
        // sub-step of h may run up to A h beyond it (found by the no-false-rejection test).
        let h = f64::from(self.delta_t().min(interval)) / 1000.0;
        let v_max = match self.limits().speed {
            Some(r) => reach.min(r.min().abs().max(r.max().abs()) + a_max * h),
            None => reach,
        };
        let substeps = interval.saturating_mul(64);
        out.extend(displacement_violation(
            last.position,
            state.position,
            v_max * t * (1.0 + RELATIVE_SLACK),
            substeps,
            tol.position + 2.0 * noise.position,
        ));
        // Beyond ±π/2 a steering range holds angles of any |tan δ| (the kinematic part's ψ̈
        // grows with it): no heading bound then.
        let steer_max = self
            .limits()
            .steer
            .map(|r| r.min().abs().max(r.max().abs()))
            .filter(|&d| d < FRAC_PI_2);
        if let Some(steer_max) = steer_max {
            let tan_max = steer_max.tan();
            let yaw_kin = v_max * tan_max / c.l;
            let yaw0 = last
                .yaw_rate
                .map_or(yaw_kin, |r| r.abs() + noise.yaw_rate + tol.yaw_rate);
            let yaw_acc = mu * c.m * G * (2.0 * c.lf + c.lr) / c.i_z + a_cmd * tan_max / c.l;
            let yaw_max = (yaw0 + yaw_acc * t).max(yaw_kin);
            out.extend(heading_violation(
                last.heading,
                state.heading,
                yaw_max * t * (1.0 + RELATIVE_SLACK),
                substeps,
                tol.heading + 2.0 * noise.heading,
            ));
        }
        out.is_empty().then_some([v0_lo, v0_hi, v1_lo, v1_hi])
    }

    /// The admissible action that best reproduces `last → state` from a true start within the
    /// noise, searched over `[accel, steer, start speed offset, start heading offset]`: the
    /// recorded applied acceleration (or the speed change) and a secant in the steering on the
    /// heading change, then a short Levenberg–Marquardt refinement with the model's own step.
    #[allow(clippy::too_many_lines)]
    fn reproduce(&self, t: Recorded<'_>, found: &[f64; 4]) -> Option<Inferred<VehicleAction>> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let transition = t;
        let bands = *found;
        let tol = self.tolerance();
        let t = f64::from(interval) / 1000.0;
        let [v0_lo, v0_hi, ..] = bands;
        let v0 = last.speed.clamp(v0_lo, v0_hi);
        let a_rec = if state.accel == 0.0 {
            (state.speed - v0) / t
        } else {
            state.accel
        };
        let cap = 10.0 * a_rec.abs() + 1e3;
        let (a_min, a_max) = self
            .limits()
            .accel
            .map_or((a_rec - cap, a_rec + cap), |r| (r.min(), r.max()));
        let (d_min, d_max) = kinetics2d_verify::steer_box(self.limits().steer);
        let position_slack = tol.position + 2.0 * noise.position;
        let substeps = interval.saturating_mul(64);
        let allow = replay_allowances(transition, position_slack, substeps, &tol);
        let recorded = |rec: Option<f64>| rec.filter(|_| noise.wheel_speed.is_finite());
        let (front, rear) = (recorded(state.omega_front), recorded(state.omega_rear));
        let w_allow = noise.wheel_speed + tol.speed;
        let run = |x: [f64; 4]| -> Option<[f64; 8]> {
            let (next, [px, py, h, v, yaw, slip]) = replay_rates(self, transition, x, allow, &tol)?;
            Some([
                px,
                py,
                h,
                v,
                yaw,
                slip,
                optional_residual(front, next.omega_front, w_allow),
                optional_residual(rear, next.omega_rear, w_allow),
            ])
        };
        let mut best = ([0.0; 4], f64::INFINITY);
        let c = &self.consts;
        let turn = heading_change(last.heading, state.heading);
        let travel = 0.5 * (v0 + state.speed) * t;
        let steer0 = if travel.abs() > 1e-9 {
            (turn * c.l / travel).atan()
        } else {
            0.0
        }
        .clamp(d_min, d_max);
        // Secants: the steering on the heading residual, then the acceleration on the speed
        // residual (the tire forces make v̇ differ from the command).
        let mut x = [a_rec.clamp(a_min, a_max), steer0, v0 - last.speed, 0.0];
        for (k, (lo, hi, residual)) in [(d_min, d_max, 2), (a_min, a_max, 3), (d_min, d_max, 2)]
            .into_iter()
            .enumerate()
        {
            let var = usize::from(k != 1);
            let Some(r1) = consider(run, x, &mut best) else {
                break;
            };
            if best.1 <= 1.0 {
                break;
            }
            let step = if var == 0 { 0.5 } else { 0.05 };
            let mut x2 = x;
            x2[var] = if x[var] + step <= hi {
                x[var] + step
            } else {
                x[var] - step
            };
            let Some(r2) = consider(run, x2, &mut best) else {
                break;
            };
            let slope = (r2[residual] - r1[residual]) / (x2[var] - x[var]);
            if best.1 <= 1.0 || !slope.is_finite() || slope == 0.0 {
                break;
            }
            x[var] = (x[var] - r1[residual] / slope).clamp(lo, hi);
        }
        consider(run, x, &mut best);
        if best.1 > 1.0 && best.1.is_finite() {
            let lo = [a_min, d_min, v0_lo - last.speed, -noise.heading];
            let hi = [a_max, d_max, v0_hi - last.speed, noise.heading];
            refine(run, &mut best, [lo, hi], 6);
        }
        Some(Inferred {
            action: VehicleAction::new(
                clamp_opt(self.limits().accel, best.0[0]),
                clamp_opt(self.limits().steer, best.0[1]),
            ),
            residual: best.1,
        })
    }
}
