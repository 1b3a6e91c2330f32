//! Sound feasibility checks of one dynamic single-track transition under measurement noise, and
//! the search for a reproducing action.
//!
//! Necessary conditions ([`Verifier::check_bounds_with`]; docs/verification.md):
//! - speed, acceleration: [`kinetics2d_verify::held_accel_of`] (`v̇ = a` exactly, the limit ridden);
//! - displacement: `|Δp| ≤` [`SpeedEnvelope::abs_speed_sum_bound`] `+ 2 δp` (the centre of
//!   gravity moves at `|v|` along `φ + β` in every stage);
//! - heading and direction, where every speed of the interval is in `CommonRoad` ST's regime
//!   (blend weight 1, no stiffness split: `v ≥` [`DynamicInput::fast_speed`]): there
//!   `(φ̇, β)` follows `ż = A(v, a) z + b(v, a) δ`, linear in `(φ̇, β, δ)`, and each RK4 sub-step
//!   is `z' = M z + N δ` with `M = I + h/6 (A₁ + 4A₂ + A₃) + h²/6 (A₂A₁ + A₂² + A₃A₂) + …`. With
//!   `Â` bounding `|A|` entrywise over the sub-step's speeds and the accelerations, the vector
//!   `u ≥ |z|` propagated by `u' = (|I + h[A]| + h²Â²/2 + h³Â³/6 + h⁴Â⁴/24) u + (h b̂ + h²Âb̂/2 +
//!   h³Â²b̂/6 + h⁴Â³b̂/24) |δ|_max` bounds the yaw rate and the slip angle (a componentwise
//!   majorant that keeps the contraction of the diagonal), the heading change is at most the
//!   sum of the sub-steps' `h u_φ̇ + h²/6 (K₁ + K₂ + K₃)_φ̇`, and the chord's direction lies within
//!   the largest `|φ − φ₀| + |β|` of the stages. A missing start yaw rate or slip angle is the
//!   model's own kinematic start, bounded over the steering range.
//!
//! The search: Levenberg–Marquardt over `(a, δ)` and the start's speed and heading offsets
//! within the noise, with the model's own step, from the kinematic closed form.

use core::f64::consts::{FRAC_PI_2, PI};

use kinetics2d_integrate::{Schedule, SingleTrackBackend};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_verify::{
    Check, Inferred, Noise, Recorded, SearchBox, SpeedEnvelope, Verifier, Violation,
    bound_violation, consider, displacement_violation, heading_change, heading_violation,
    held_accel_of, position_rounding, refine, replay_allowances, replay_rates,
};

use crate::rhs::StCoefficients;
use crate::{DYNAMIC_SPEED, DynamicInput, SingleTrackDynamics};

/// Relative widening of the majorant's heading and direction bounds (rounding).
const RELATIVE_SLACK: f64 = 1e-9;

/// An interval `[lo, hi]`.
#[derive(Debug, Clone, Copy)]
struct Iv(f64, f64);

impl Iv {
    fn of(a: f64, b: f64) -> Self {
        Self(a.min(b), a.max(b))
    }
    fn mul(self, o: Self) -> Self {
        let p = [self.0 * o.0, self.0 * o.1, self.1 * o.0, self.1 * o.1];
        Self(
            p.iter().copied().fold(f64::INFINITY, f64::min),
            p.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    }
    fn abs_max(self) -> f64 {
        self.0.abs().max(self.1.abs())
    }
}

type M2 = [[f64; 2]; 2];

fn mat_mul(a: &M2, b: &M2) -> M2 {
    [
        [
            a[0][0] * b[0][0] + a[0][1] * b[1][0],
            a[0][0] * b[0][1] + a[0][1] * b[1][1],
        ],
        [
            a[1][0] * b[0][0] + a[1][1] * b[1][0],
            a[1][0] * b[0][1] + a[1][1] * b[1][1],
        ],
    ]
}

fn mat_vec(a: &M2, v: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * v[0] + a[0][1] * v[1],
        a[1][0] * v[0] + a[1][1] * v[1],
    ]
}

fn add(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

fn scale(a: [f64; 2], s: f64) -> [f64; 2] {
    [a[0] * s, a[1] * s]
}

/// What the yaw majorant bounds over an interval.
struct YawBound {
    /// The largest `|Δφ|`, rad.
    heading: f64,
    /// The largest `|φ + β − φ₀|` of any stage (the direction of any position increment), rad.
    direction: f64,
}

/// The `(φ̇, β)` system's coefficients over the accelerations of the hold semantics (any
/// acceleration of the range, and 0 once the speed is held): intervals of each entry.
struct Coefficients {
    /// The input at the lowest acceleration (its geometry for the regime speed).
    lo: DynamicInput,
    /// The friction factors `μ m / I_z` and `μ` over the accelerations (with the friction
    /// ellipse concave in a, its top at a = 0).
    mu_m_iz: Iv,
    mu: Iv,
    c1: Iv,
    c12: Iv,
    c3: Iv,
    c2: Iv,
    b1: Iv,
    b2: Iv,
}

/// The speed, m/s, from which every sub-step of at most `max_h` s is one unsplit step of
/// `CommonRoad` ST for every acceleration of the coefficients: the fast speed of the largest
/// coefficients (the largest friction, the ellipse's top, with the load terms that give the
/// largest products), at least [`DYNAMIC_SPEED`].
fn regime_speed(c: &Coefficients, max_h: f64) -> f64 {
    let (mu_m_iz, mu) = (
        c.mu_m_iz.1.max(f64::MIN_POSITIVE),
        c.mu.1.max(f64::MIN_POSITIVE),
    );
    let worst = DynamicInput {
        st: StCoefficients {
            mu_m_iz: c.mu_m_iz.1,
            mu: c.mu.1,
            cross: c.c12.abs_max() / mu_m_iz,
            yaw_damping: c.c1.abs_max() / mu_m_iz,
            slip_damping: c.c2.abs_max() / mu,
            front_steer: 0.0,
            front_force: 0.0,
        },
        ..c.lo
    };
    worst.fast_speed(max_h).max(DYNAMIC_SPEED)
}

/// What [`Verifier::bounds`] found, for the search.
pub struct Geometry {
    speed: SpeedEnvelope,
    /// The position slack of a reproduction, m: the noise of both ends and the floor.
    position_slack: f64,
}

impl SingleTrackDynamics {
    fn euler(&self) -> bool {
        self.params().backend == SingleTrackBackend::Euler
    }

    /// The coefficients of the `(φ̇, β)` system over the acceleration range, or `None`
    /// without one.
    fn coefficients(&self) -> Option<Coefficients> {
        let tol = self.tolerance();
        let accel = self.limits().accel?;
        let p = self.params();
        // The hold semantics: any acceleration of the range, and 0 once the speed is held.
        let (a_lo, a_hi) = (
            (accel.min() - tol.accel).min(0.0),
            (accel.max() + tol.accel).max(0.0),
        );
        // Built at δ = 1 rad: the steering terms are then the coefficients per unit steer
        // (the others do not depend on δ). The load terms are linear in a (extremes at the
        // ends); the friction coefficient is constant, or with the friction ellipse concave in
        // a with its top at a = 0 (the hold semantics put 0 inside [a_lo, a_hi]).
        let (lo, hi) = (
            DynamicInput::new(p, a_lo, 1.0),
            DynamicInput::new(p, a_hi, 1.0),
        );
        let zero = DynamicInput::new(p, 0.0, 1.0);
        let linear = |f: fn(&StCoefficients) -> f64| Iv::of(f(&lo.st), f(&hi.st));
        let grip = |f: fn(&StCoefficients) -> f64| {
            let ends = Iv::of(f(&lo.st), f(&hi.st));
            Iv(ends.0, ends.1.max(f(&zero.st)))
        };
        let (mu_m_iz, mu) = (grip(|c| c.mu_m_iz), grip(|c| c.mu));
        Some(Coefficients {
            c1: mu_m_iz.mul(linear(|c| c.yaw_damping)),
            c12: mu_m_iz.mul(linear(|c| c.cross)),
            c3: mu.mul(linear(|c| c.cross)),
            c2: mu.mul(linear(|c| c.slip_damping)),
            b1: mu_m_iz.mul(linear(|c| c.front_steer)),
            b2: mu.mul(linear(|c| c.front_force)),
            mu_m_iz,
            mu,
            lo,
        })
    }

    /// The speed, m/s, above which (at every speed of a transition) headings and the direction
    /// of travel are bounded, for transitions of the model's default interval: `CommonRoad`
    /// ST's unsplit regime at the model's sub-step. `None` without a steering and an
    /// acceleration range (no heading bound at all).
    #[must_use]
    pub fn heading_regime_speed(&self) -> Option<f64> {
        self.limits().steer?;
        let c = self.coefficients()?;
        let h = f64::from(self.delta_t().min(self.interval())) / 1000.0;
        Some(regime_speed(&c, h))
    }

    /// The componentwise majorant of the `(φ̇, β)` dynamics over the interval (module
    /// documentation), or `None` where it does not apply: no steering or acceleration range,
    /// a speed of the interval outside ST's unsplit regime, a recorded start yaw rate or slip angle of
    /// infinite noise (a missing one is the model's kinematic start).
    #[allow(clippy::too_many_lines)]
    fn yaw_bound(
        &self,
        speed: &SpeedEnvelope,
        last: &State,
        interval: u32,
        noise: &Noise,
    ) -> Option<YawBound> {
        let tol = self.tolerance();
        let steer = self.limits().steer?;
        let p = self.params();
        let coefficients = self.coefficients()?;
        let schedule = Schedule::with_delta_t(interval, self.delta_t().min(interval)).ok()?;
        let v_fast = regime_speed(&coefficients, schedule.max_h());
        let Coefficients {
            c1,
            c12,
            c3,
            c2,
            b1,
            b2,
            ..
        } = coefficients;
        let dt = speed.dt;
        let v_min = speed.lowest(0.0).min(speed.lowest(dt));
        if v_min.is_nan() || v_min < v_fast || !v_fast.is_finite() {
            return None;
        }
        let d_max = steer.min().abs().max(steer.max().abs());
        // The start: recorded (within its noise), or the model's kinematic start over the
        // steering range (|g| < 1/lr always; β_k = asin(lr g)).
        let v0_max = speed.v0_lo.abs().max(speed.v0_hi.abs());
        let g_kin = if d_max < FRAC_PI_2 {
            let i = DynamicInput::new(p, 0.0, d_max);
            i.yaw_per_speed_k.abs()
        } else {
            1.0 / p.lr
        };
        let r0 = match last.yaw_rate {
            Some(r) => r.abs() + noise.yaw_rate + tol.yaw_rate,
            None => v0_max * g_kin,
        };
        let beta0 = match last.slip_angle {
            Some(b) => b.abs() + noise.slip_angle + tol.yaw_rate,
            None => (p.lr * g_kin).min(1.0).asin(),
        };
        if !(r0.is_finite() && beta0.is_finite()) {
            return None;
        }
        let euler = self.euler();
        let mut u = [r0, beta0];
        let (mut heading, mut direction) = (0.0f64, beta0);
        let mut t = 0.0;
        for h in schedule {
            let (va, vb) = (
                speed.lowest(t).min(speed.lowest(t + h)),
                speed.highest(t).max(speed.highest(t + h)),
            );
            t += h;
            let inv = Iv::of(1.0 / va, 1.0 / vb);
            let inv2 = inv.mul(inv);
            let a11 = Iv(-c1.1, -c1.0).mul(inv);
            let a12 = c12;
            let a21 = {
                let q = c3.mul(inv2);
                Iv(q.0 - 1.0, q.1 - 1.0)
            };
            let a22 = Iv(-c2.1, -c2.0).mul(inv);
            let big: M2 = [
                [a11.abs_max(), a12.abs_max()],
                [a21.abs_max(), a22.abs_max()],
            ];
            let bhat = [b1.abs_max() * d_max, b2.mul(inv).abs_max() * d_max];
            // |I + c h [A]|: the diagonal keeps its contraction.
            let first = |c: f64| -> M2 {
                let d = |a: Iv| (1.0 + c * h * a.0).abs().max((1.0 + c * h * a.1).abs());
                [[d(a11), c * h * big[0][1]], [c * h * big[1][0], d(a22)]]
            };
            let a2 = mat_mul(&big, &big);
            let a3 = mat_mul(&a2, &big);
            let a4 = mat_mul(&a3, &big);
            let plus = |m: M2, k: &M2, c: f64| -> M2 {
                [
                    [m[0][0] + c * k[0][0], m[0][1] + c * k[0][1]],
                    [m[1][0] + c * k[1][0], m[1][1] + c * k[1][1]],
                ]
            };
            let ab = mat_vec(&big, bhat);
            let a2b = mat_vec(&a2, bhat);
            let a3b = mat_vec(&a3, bhat);
            // The stage states y₁ = z, y₂ = z + h/2 k₁, y₃ = z + h/2 k₂, y₄ = z + h k₃ (RK4) and
            // the new state, each as (matrix) z + (vector) δ with the matrices' terms beyond the
            // first bounded entrywise by powers of Â.
            let (y2, y3, y4, m, n_vec);
            if euler {
                y2 = u;
                y3 = u;
                y4 = u;
                m = first(1.0);
                n_vec = scale(bhat, h);
                heading += h * u[0];
            } else {
                let h2 = h * h;
                y2 = add(mat_vec(&first(0.5), u), scale(bhat, h / 2.0));
                y3 = add(
                    mat_vec(&plus(first(0.5), &a2, h2 / 4.0), u),
                    add(scale(bhat, h / 2.0), scale(ab, h2 / 4.0)),
                );
                y4 = add(
                    mat_vec(&plus(plus(first(1.0), &a2, h2 / 2.0), &a3, h2 * h / 4.0), u),
                    add(
                        scale(bhat, h),
                        add(scale(ab, h2 / 2.0), scale(a2b, h2 * h / 4.0)),
                    ),
                );
                m = plus(
                    plus(plus(first(1.0), &a2, h2 / 2.0), &a3, h2 * h / 6.0),
                    &a4,
                    h2 * h2 / 24.0,
                );
                n_vec = add(
                    scale(bhat, h),
                    add(
                        scale(ab, h2 / 2.0),
                        add(scale(a2b, h2 * h / 6.0), scale(a3b, h2 * h2 / 24.0)),
                    ),
                );
                // Δφ = h/6 (φ̇₁ + 2φ̇₂ + 2φ̇₃ + φ̇₄) over the stage states.
                heading += h / 6.0 * (u[0] + 2.0 * y2[0] + 2.0 * y3[0] + y4[0]);
            }
            // Any stage's φ − φ₀ (at most the heading so far plus h times the stage yaw rates)
            // and β within this sub-step.
            let stage_r = u[0].max(y2[0]).max(y3[0]).max(y4[0]);
            let stage_b = u[1].max(y2[1]).max(y3[1]).max(y4[1]);
            direction = direction.max(heading + h * stage_r + stage_b);
            u = add(mat_vec(&m, u), n_vec);
            if !(u[0].is_finite() && u[1].is_finite()) {
                return None;
            }
        }
        let widen = |x: f64| x * (1.0 + RELATIVE_SLACK) + 1e-12;
        Some(YawBound {
            heading: widen(heading),
            direction: widen(direction).min(PI),
        })
    }
}

impl Verifier for SingleTrackDynamics {
    type Action = VehicleAction;
    type Found = Geometry;

    /// Without `speed_range` no speed is checked. Headings and the direction of travel (and
    /// through them the steering) are bounded only with a steering and an acceleration range,
    /// and only where every speed of a transition is in `CommonRoad` ST's unsplit regime
    /// ([`SingleTrackDynamics::heading_regime_speed`]).
    fn unchecked_notes(&self) -> Vec<String> {
        let mut notes = kinetics2d_verify::coverage::RangeNotes {
            no_accel: "no accel_range: accelerations, steering angles and headings are not \
                       checked (the heading bound needs the acceleration range)",
            no_steer: Some("no steer_range: steering angles and headings are not checked"),
            wide_steer: None,
        }
        .notes(self.limits());
        if let Some(v) = self.heading_regime_speed() {
            let ms = self.delta_t().min(self.interval());
            notes.push(format!(
                "single_track_dynamics: steering angles and headings are checked only where a \
                 transition's speeds stay above {v:.1} m/s (CommonRoad ST's unsplit regime at \
                 {ms} ms sub-steps) and the start's yaw rate and slip angle are bounded \
                 (missing: the model's kinematic start; recorded: within their noise, none \
                 where it is infinite); elsewhere, only speeds, accelerations and travel"
            ));
        }
        notes
    }

    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<Geometry> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let tol = self.tolerance();
        let speed = held_accel_of(t, self.limits(), &tol, out)?;
        let delta_t = self.delta_t().min(interval);
        let h = f64::from(delta_t) / 1000.0;
        // Sub-steps, each split into at most MAX_PIECES pieces (rounding only).
        let n = (interval / delta_t + 1).saturating_mul(crate::MAX_PIECES);
        let travel = speed.abs_speed_sum_bound(h, self.euler());
        let position_slack = tol.position + 2.0 * noise.position;
        out.extend(displacement_violation(
            last.position,
            state.position,
            travel,
            n,
            position_slack,
        ));
        if !out.is_empty() {
            return None;
        }
        if let Some(yaw) = self.yaw_bound(&speed, last, interval, noise) {
            let heading_slack = tol.heading + 2.0 * noise.heading;
            out.extend(heading_violation(
                last.heading,
                state.heading,
                yaw.heading,
                interval.div_ceil(delta_t),
                heading_slack,
            ));
            let dp = state.position - last.position;
            let chord = dp.length();
            let slack = position_slack + position_rounding(travel, n);
            if chord > slack {
                let spread = (slack / chord).asin();
                let allowed = yaw.direction + noise.heading + tol.heading + spread;
                if allowed < FRAC_PI_2 {
                    let off = heading_change(last.heading, dp.y.atan2(dp.x)).abs();
                    out.extend(bound_violation(
                        Check::Direction,
                        off,
                        f64::NEG_INFINITY,
                        allowed,
                        0.0,
                    ));
                }
            }
        }
        out.is_empty().then_some(Geometry {
            speed,
            position_slack,
        })
    }

    /// The admissible action that best reproduces `last → state` from a true start within the
    /// noise, searched over `[accel, steer, start speed offset, start heading offset]` from the
    /// kinematic closed form (a from the speed change, δ from the heading change over the
    /// travel).
    #[allow(clippy::too_many_lines)]
    fn reproduce(&self, t: Recorded<'_>, g: &Geometry) -> Option<Inferred<VehicleAction>> {
        let (state, last, interval) = (t.state, t.last, t.interval);
        let tol = self.tolerance();
        let dt = g.speed.dt;
        let steer = kinetics2d_verify::steer_box(self.limits().steer);
        let SearchBox { v0, accel, lo, hi } =
            SearchBox::new(t, &g.speed, self.limits().accel, steer);
        let ([a_min, d_min, ..], [a_max, d_max, ..]) = (lo, hi);
        let p = self.params();
        let turn = heading_change(last.heading, state.heading);
        let s = 0.5 * (v0 + state.speed) * dt;
        let l = p.wheel_base();
        let steer0 = if s.abs() > 1e-9 {
            let c = turn * l / s;
            let k = p.lr / l;
            let q = 1.0 - k * k * c * c;
            if q > 0.0 {
                (c / q.sqrt()).atan()
            } else {
                (FRAC_PI_2 - 1e-9).copysign(c)
            }
        } else {
            0.0
        };
        let allow = replay_allowances(t, g.position_slack, interval.saturating_mul(64), &tol);
        let run = |x: [f64; 4]| replay_rates(self, t, x, allow, &tol).map(|(_, r)| r);
        let x0 = [
            accel.clamp(a_min, a_max),
            steer0.clamp(d_min, d_max),
            v0 - last.speed,
            0.0,
        ];
        let mut best = (x0, f64::INFINITY);
        // In ST's regime the heading is affine in δ (for a given a): a secant through two
        // steering angles lands on the heading change.
        if let Some(r1) = consider(run, x0, &mut best) {
            if best.1 > 1.0 {
                let d2 = if x0[1] + 0.05 <= d_max {
                    x0[1] + 0.05
                } else {
                    x0[1] - 0.05
                };
                let x1 = [x0[0], d2, x0[2], x0[3]];
                if let Some(r2) = consider(run, x1, &mut best) {
                    let slope = (r2[2] - r1[2]) / (d2 - x0[1]);
                    if best.1 > 1.0 && slope.is_finite() && slope != 0.0 {
                        let d = (x0[1] - r1[2] / slope).clamp(d_min, d_max);
                        consider(run, [x0[0], d, x0[2], x0[3]], &mut best);
                    }
                }
            }
        }
        if best.1 > 1.0 {
            refine(run, &mut best, [lo, hi], 8);
        }
        Some(Inferred {
            action: self.limits().clip(VehicleAction::new(best.0[0], best.0[1])),
            residual: best.1,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetics2d_verify::Decision;

    #[test]
    fn own_output_is_reproduced() {
        let m = SingleTrackDynamics::new(crate::SingleTrackDynamicsParams::default()).unwrap();
        let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
        let next = m
            .step(&last, VehicleAction::new(0.0, 0.1), None)
            .unwrap()
            .state;
        let t = m.check_transition(&next, &last, None).unwrap();
        assert!(t.valid, "{t:?}");
        assert_eq!(t.decided_by, Decision::Reproduced, "{t:?}");
    }
}
