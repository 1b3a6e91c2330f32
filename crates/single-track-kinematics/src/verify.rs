//! Sound feasibility checks of one kinematic single-track transition under measurement noise,
//! and the search for a reproducing action.
//!
//! Necessary conditions ([`Verifier::check_bounds_with`]; derivations in docs/verification.md):
//! - speed and acceleration: [`kinetics2d_verify::held_accel`] on the speed bands;
//! - displacement: `|Δp| ≤ ∫|v| dt + 2 δp` over the consistent speed profiles, and
//!   `|Δp| ≥ |s|_min sinc(θ_max/2) − 2 δp` (the chord of the shortest arc);
//! - heading: `|Δφ| ≤ g_max ∫|v| dt + 2 δφ` with `g = cos β tan δ / L`, largest at the largest
//!   `|δ|`, `1/lr` without a range or beyond ±π/2;
//! - direction: the continuous model moves along a circular arc of signed length `s` and turn
//!   `θ = g s`, so the chord points along `φ₀ + β + θ/2` with `sin β = lr g`; within the noise,
//!   `angle(Δp) − φ₀ − Δφ/2` lies within `δφ + asin(2 δp / |Δp|)` of `[β(g_lo), β(g_hi)]`, `g`
//!   restricted to the curvatures `θ/s` the heading change and the travel allow.
//!
//! Both geometric conditions hold for the continuous model; the backends' positions are within
//! an explicit bound of it (RK4: Simpson's error on the arc integrand plus the midpoint stages'
//! angle offsets; Euler: the left sums of the arc), added to the position slack.
//!
//! The search: a closed-form start from the arc geometry (the travel from the chord and the
//! speeds, the turn and the start's heading offset from the heading change and the chord's
//! direction), then Levenberg–Marquardt over the action `(a, δ)` and the start's speed and
//! heading offsets within the noise, with the model's own step.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_state::{Bounds, PhysicsModel, Result, State, VehicleAction};
use kinetics2d_verify::derive::MotionBounds;
use kinetics2d_verify::infer::{Options, SolutionN, solve_n};
use kinetics2d_verify::{
    Check, Inferred, Noise, Recorded, SearchBox, SpeedEnvelope, Verifier, Violation, WindowSpan,
    WindowVerifier, bound_violation, displacement_violation, heading_change, heading_violation,
    held_accel, held_accel_of, position_rounding, replay, replay_allowances, residual_score,
};

use crate::SingleTrackKinematics;
use crate::rhs::KinematicInput;

/// The largest `|δ|` (rad) the search uses: just inside ±π/2, where `tan δ` is finite.
const STEER_LIMIT: f64 = FRAC_PI_2 - 1e-9;

/// The largest `|cos β tan δ| / L` over `steer_range` for axle distances `lf`, `lr`, 1/m.
pub(crate) fn max_yaw_per_speed(lf: f64, lr: f64, steer_range: Option<Bounds>) -> f64 {
    let (lo, hi) = yaw_per_speed_range(lf, lr, steer_range);
    lo.abs().max(hi.abs())
}

/// The range of the yaw rate per unit speed `g(δ) = cos β tan δ / L` over `steer_range`, 1/m.
/// `g` increases with `tan δ` (its derivative in `tan δ` is `1/(L (1 + k² tan² δ)^{3/2})`), so a
/// range inside one branch of `tan` gives `[g(lo), g(hi)]`; one that holds an odd multiple of
/// π/2 (or none) gives every `g` in `(−1/lr, 1/lr)`.
pub(crate) fn yaw_per_speed_range(lf: f64, lr: f64, steer_range: Option<Bounds>) -> (f64, f64) {
    let full = (-1.0 / lr, 1.0 / lr);
    let Some(r) = steer_range else {
        return full;
    };
    // The branch of tan holding each end: k with δ ∈ (kπ − π/2, kπ + π/2).
    let branch = |d: f64| ((d + FRAC_PI_2) / PI).floor();
    if branch(r.min()) != branch(r.max()) || (r.max() - r.min()) >= PI {
        return full;
    }
    let g = |d: f64| KinematicInput::new(lf, lr, 0.0, d).yaw_per_speed;
    let (a, b) = (g(r.min()), g(r.max()));
    (a.min(b), a.max(b))
}

/// `sin x / x`, 1 at 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-8 { 1.0 } else { x.sin() / x }
}

/// A bound, m, of the distance between RK4's positions and the exact arc over an interval of
/// `t` s in sub-steps of at most `h`, for speeds up to `v`, speed changes within a sub-step up
/// to `q` and `|g| ≤ g`. Per sub-step RK4 is Simpson's rule on `v u(ψ)` (`ψ` quadratic in time,
/// integrated exactly) except that the two midpoint stages use angles `∓ g a h²/8` off the
/// exact one: Simpson's error `h⁵/2880 · max|f⁗|` with
/// `|f⁗| ≤ v (x⁴ + 6x²y + 3y²) + 4|a| (x³ + 3xy)` (`x = g v`, `y = g |a|`: the majorant series of
/// `e^{iψ}`), plus `(h/3) v ε²` for the midpoint offsets `ε`.
fn rk4_arc_error(t: f64, h: f64, v: f64, q: f64, g: f64) -> f64 {
    let x = g * v * h;
    let y = g * q * h;
    t * ((v * (x.powi(4) + 6.0 * x * x * y + 3.0 * y * y) + 4.0 * q * (x.powi(3) + 3.0 * x * y))
        / 2880.0
        + v * y * y / 192.0)
}

/// What [`Verifier::bounds`] found, for the search.
pub struct Geometry {
    speed: SpeedEnvelope,
    /// The range of the yaw rate per unit speed over the steering range, 1/m.
    yaw_per_speed: (f64, f64),
    /// The largest heading change the bounds allow, rad (before the noise).
    heading_limit: f64,
    /// The position slack of a reproduction, m: the noise of both ends and the floor.
    position_slack: f64,
}

impl SingleTrackKinematics {
    /// The sub-step `h` (s) and the number of sub-steps of an interval.
    fn substeps(&self, interval: u32) -> (f64, u32) {
        let dt = self.delta_t().min(interval);
        (
            f64::from(dt) / 1000.0,
            interval / dt + u32::from(interval % dt > 0),
        )
    }

    fn euler(&self) -> bool {
        self.params().backend == SingleTrackBackend::Euler
    }

    /// [`yaw_per_speed_range`] of the model: from the cached largest magnitude for a symmetric
    /// range inside ±π/2 (the common case), computed otherwise.
    fn yaw_per_speed_bounds(&self) -> (f64, f64) {
        match self.limits().steer {
            Some(r) if r.min() == -r.max() && r.max() < FRAC_PI_2 => {
                let g = self.max_yaw_per_speed();
                (-g, g)
            }
            range => yaw_per_speed_range(self.params().lf, self.params().lr, range),
        }
    }

    /// The backend's own `∫ v dt` over the interval under acceleration `a` from `v0` (inside
    /// the speed range), m: RK4 integrates the linear speed exactly; Euler takes left sums.
    /// With a speed limit reached, the continuous integral (a start value only).
    fn travel(&self, v0: f64, a: f64, interval: u32) -> f64 {
        let dt = f64::from(interval) / 1000.0;
        let free = v0 + a * dt;
        let v1 = self.limits().speed.map_or(free, |r| r.clamp(free));
        if v1 != free {
            let tc = if a == 0.0 {
                dt
            } else {
                ((v1 - v0) / a).clamp(0.0, dt)
            };
            return v0 * tc + 0.5 * a * tc * tc + v1 * (dt - tc);
        }
        if self.euler() {
            // Σ h_k t_k over the schedule: n sub-steps of h, then the remainder r.
            let (h, _) = self.substeps(interval);
            let delta_t = self.delta_t().min(interval);
            let full = f64::from(interval / delta_t);
            let r = f64::from(interval % delta_t) / 1000.0;
            let sum_ht = h * h * full * (full - 1.0) * 0.5 + r * full * h;
            v0 * dt + a * sum_ht
        } else {
            v0 * dt + 0.5 * a * dt * dt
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

    /// The steering box of the search: the range within ±π/2 (a range wholly beyond is searched
    /// as given).
    fn steer_box(&self) -> (f64, f64) {
        match self.limits().steer {
            Some(r) if r.min() > STEER_LIMIT || r.max() < -STEER_LIMIT => (r.min(), r.max()),
            Some(r) => (r.min().max(-STEER_LIMIT), r.max().min(STEER_LIMIT)),
            None => (-STEER_LIMIT, STEER_LIMIT),
        }
    }

    fn inferred(&self, x: [f64; 4], residual: f64) -> Inferred<VehicleAction> {
        Inferred {
            action: self.limits().clip(VehicleAction::new(x[0], x[1])),
            residual,
        }
    }

    /// The closed-form start of the search, `[a, δ, ν₀, η₀]`: with no noise, `a` from the speed
    /// change and `δ` from the heading change over the backend's own travel; with noise, the
    /// travel is moved (through a common speed offset of both ends) towards the chord's arc
    /// length `|Δp| / sinc(θ/2)`, and the turn `θ` and the start's heading offset `η₀` are fitted
    /// to the heading change and to the chord's direction `φ₀ + η₀ + β + θ/2`.
    #[allow(clippy::too_many_arguments)]
    fn closed_form(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        noise: &Noise,
        g: &Geometry,
        v0: f64,
        a: f64,
        target: f64,
        (lo, hi): ([f64; 4], [f64; 4]),
    ) -> [f64; 4] {
        let tol = self.tolerance();
        let dt = g.speed.dt;
        let base = self.travel(v0, a, interval);
        let mut nu = v0 - last.speed;
        let mut s = base;
        let mut theta = target;
        let mut eta = 0.0;
        let dp = state.position - last.position;
        let chord = dp.length();
        let noisy = !noise.is_none();
        if noisy && chord > 0.0 {
            let lr = self.params().lr;
            let (g_lo, g_hi) = g.yaw_per_speed;
            let toward = heading_change(last.heading, dp.y.atan2(dp.x));
            let sd = noise.heading + tol.heading;
            let spread = (g.position_slack / chord).min(1.0).asin().max(1e-9);
            // The start speed offset may not take the end speed beyond its noise either.
            let end = v0 + a * dt - state.speed;
            let (nu_lo, nu_hi) = (
                lo[2].max(-noise.speed - tol.speed - end + (v0 - last.speed)),
                hi[2].min(noise.speed + tol.speed - end + (v0 - last.speed)),
            );
            for _ in 0..2 {
                let back = s < 0.0 || (s == 0.0 && toward.abs() > FRAC_PI_2);
                let sign = if back { -1.0 } else { 1.0 };
                let curv = if s.abs() > 1e-9 {
                    (theta / s).clamp(g_lo, g_hi)
                } else {
                    0.0
                };
                let sin_b = (lr * curv).clamp(-0.999_999, 0.999_999);
                let beta = sin_b.asin();
                let dbeta = if s.abs() > 1e-9 {
                    lr / (s * (1.0 - sin_b * sin_b).sqrt())
                } else {
                    0.0
                };
                // Linearised in (η, θ): heading η + θ = target, direction
                // η + β + β'(θ − θc) + θ/2 = toward (reversing: + π), prior η = 0.
                // Beyond a full turn the chord points back (sinc(θ/2) < 0).
                let flip = (theta.abs() / TAU).floor() % 2.0 == 1.0;
                let dir_target = heading_change(0.0, toward - if back == flip { 0.0 } else { PI });
                if sd > 0.0 {
                    let rows = [
                        ([1.0 / sd, 1.0 / sd], target / sd),
                        (
                            [1.0 / spread, (0.5 + dbeta) / spread],
                            (dir_target - beta + dbeta * theta) / spread,
                        ),
                        ([1.0 / sd, 0.0], 0.0),
                    ];
                    let (mut a00, mut a01, mut a11, mut b0, mut b1) = (0.0, 0.0, 0.0, 0.0, 0.0);
                    for ([c0, c1], rhs) in rows {
                        a00 += c0 * c0;
                        a01 += c0 * c1;
                        a11 += c1 * c1;
                        b0 += c0 * rhs;
                        b1 += c1 * rhs;
                    }
                    let det = a00 * a11 - a01 * a01;
                    if det.abs() > 1e-300 {
                        eta = ((b0 * a11 - b1 * a01) / det).clamp(lo[3], hi[3]);
                        // θ given the clamped η (one-dimensional least squares of rows 0, 1).
                        let (c_h, c_d) = (1.0 / sd, (0.5 + dbeta) / spread);
                        let r_h = (target - eta) / sd;
                        let r_d = (dir_target - beta + dbeta * theta - eta) / spread;
                        theta = (c_h * r_h + c_d * r_d) / (c_h * c_h + c_d * c_d);
                    }
                }
                // The travel from the chord of the arc with this turn.
                let shrink = sinc(0.5 * theta).abs();
                let arc = sign * chord / shrink;
                let want = ((arc - base) / dt + (v0 - last.speed))
                    .max(nu_lo)
                    .min(nu_hi);
                if want.is_finite() && nu_lo <= nu_hi && shrink > 1e-3 {
                    nu = want;
                    s = base + (nu - (v0 - last.speed)) * dt;
                }
            }
        }
        let steer = self.steer_for(theta, s).clamp(lo[1], hi[1]);
        [a, steer, nu.clamp(lo[2], hi[2]), eta]
    }
}

/// The range of `θ/s` over `θ ∈ [t_lo, t_hi]`, `s ∈ [s_lo, s_hi]` with `s` of one sign (an end
/// may be 0: the ratio is then unbounded on that side).
fn ratio_range(t_lo: f64, t_hi: f64, s_lo: f64, s_hi: f64) -> (f64, f64) {
    let zero_end = s_lo == 0.0 || s_hi == 0.0;
    if zero_end {
        let other = if s_lo == 0.0 { s_hi } else { s_lo };
        if t_lo <= 0.0 && t_hi >= 0.0 {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        // θ of one sign over s from 0 to `other`: from θ/other (smallest |θ|, farthest s) out to
        // ±∞.
        let near = if t_lo > 0.0 { t_lo } else { t_hi };
        let r = near / other;
        return if (near > 0.0) == (other > 0.0) {
            (r, f64::INFINITY)
        } else {
            (f64::NEG_INFINITY, r)
        };
    }
    let c = [t_lo / s_lo, t_lo / s_hi, t_hi / s_lo, t_hi / s_hi];
    (
        c.iter().copied().fold(f64::INFINITY, f64::min),
        c.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    )
}

/// The angular distance from `a` to the arc `[lo, hi]` (`lo ≤ hi`, within `(−π/2, π/2)`), rad.
fn angle_outside(a: f64, lo: f64, hi: f64) -> f64 {
    let rel = heading_change(lo, a);
    if rel >= 0.0 && rel <= hi - lo {
        0.0
    } else {
        kinetics2d_verify::fold_angle(a - lo).min(kinetics2d_verify::fold_angle(a - hi))
    }
}

impl Verifier for SingleTrackKinematics {
    type Action = VehicleAction;
    type Found = Geometry;

    /// Without `speed_range` no speed is checked, without `accel_range` no acceleration;
    /// without `steer_range` (or with one reaching ±π/2) headings are bounded only by the
    /// geometric limit `1/lr` of a ±90° steer.
    fn unchecked_notes(&self) -> Vec<String> {
        kinetics2d_verify::coverage::RangeNotes {
            no_accel: "no accel_range: accelerations are not checked",
            no_steer: Some(
                "no steer_range: steering angles are not checked (headings only against the \
                 kinematic limit of a ±90° steer)",
            ),
            wide_steer: Some(
                "steer_range reaches ±π/2: headings are checked only against the kinematic \
                 limit of a ±90° steer",
            ),
        }
        .notes(self.limits())
    }

    /// The reference point moves along `φ + β` with `sin β = lr g`, so the direction of travel
    /// is within the largest slip angle `asin(lr g_max)` of the heading; `|p''|² = a² + (v² g)²`
    /// is bounded over the ranges (loose at high speeds: a participant's own bound, stated by
    /// the caller, is sharper).
    fn motion_bounds(&self) -> MotionBounds {
        let g = self.max_yaw_per_speed();
        let direction_offset = Some((self.params().lr * g).min(1.0).asin());
        let accel = match (self.limits().accel, self.limits().speed) {
            (Some(a), Some(v)) => {
                let a = a.min().abs().max(a.max().abs());
                let v = v.min().abs().max(v.max().abs());
                Some(a.hypot(v * v * g))
            }
            _ => None,
        };
        MotionBounds {
            accel,
            direction_offset,
        }
    }

    #[allow(clippy::too_many_lines)]
    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<Geometry> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let tol = self.tolerance();
        let dt = f64::from(interval) / 1000.0;
        let speed = held_accel_of(t, self.limits(), &tol, out)?;
        let (h, n) = self.substeps(interval);
        let euler = self.euler();
        let abs_travel = speed.abs_speed_sum_bound(h, euler);
        let g_max = self.max_yaw_per_speed();
        let v_max = speed.max_abs_speed();
        let a_abs = (-speed.a_down).max(speed.a_up);
        let q = (a_abs * h).min(speed.max_speed_change());
        let arc_error = if euler {
            0.5 * g_max * v_max * h * abs_travel
        } else {
            rk4_arc_error(dt, h, v_max, q, g_max)
        };
        let position_slack = tol.position + 2.0 * noise.position;
        out.extend(displacement_violation(
            last.position,
            state.position,
            abs_travel,
            n,
            position_slack,
        ));
        // Δφ = g ∫v dt; RK4 integrates the signed ∫v exactly (Simpson on linear v), so only
        // Euler's left sums need the slack.
        let heading_limit = g_max
            * if euler {
                abs_travel
            } else {
                speed.abs_speed_integral()
            };
        let heading_slack = tol.heading + 2.0 * noise.heading;
        out.extend(heading_violation(
            last.heading,
            state.heading,
            heading_limit,
            n,
            heading_slack,
        ));
        if !out.is_empty() {
            return None;
        }
        let yaw_per_speed = self.yaw_per_speed_bounds();
        let geometry = Geometry {
            speed,
            yaw_per_speed,
            heading_limit,
            position_slack,
        };
        // The arc geometry: skipped where the heading bound allows three turns or more (every
        // direction is then reachable in some winding).
        let heading_room = heading_limit + heading_slack + 1e-9;
        if heading_room >= 3.0 * TAU || !arc_error.is_finite() {
            return Some(geometry);
        }
        let dp = state.position - last.position;
        let chord = dp.length();
        let scale =
            last.position.abs().max_element() + state.position.abs().max_element() + abs_travel;
        let slack = position_slack + arc_error + position_rounding(scale, n);
        let turn = heading_change(last.heading, state.heading);
        let mut windings = [0.0f64; 7];
        let mut count = 0;
        for k in -3..=3 {
            let t = turn + f64::from(k) * TAU;
            if t.abs() <= heading_room {
                windings[count] = t;
                count += 1;
            }
        }
        let windings = &windings[..count];
        let (s_lo, s_hi) = speed.travel_sum_range(h, euler);
        // The shortest chord: the shortest |s| on the tightest arc the turn allows.
        let s_min = if s_lo > 0.0 {
            s_lo
        } else if s_hi < 0.0 {
            -s_hi
        } else {
            0.0
        };
        let turn_max = windings
            .iter()
            .map(|t| t.abs() + heading_slack)
            .fold(0.0, f64::max)
            .min(heading_limit);
        if turn_max < TAU {
            let shortest = s_min * sinc(0.5 * turn_max);
            out.extend(bound_violation(
                Check::Displacement,
                chord,
                shortest - slack,
                f64::INFINITY,
                0.0,
            ));
        }
        // The chord's direction against the heading turned by the slip angle.
        if chord > slack {
            let spread = (slack / chord).asin();
            let (g_lo, g_hi) = yaw_per_speed;
            let lr = self.params().lr;
            let toward = dp.y.atan2(dp.x) - last.heading;
            let mut misfit = f64::INFINITY;
            for &mid in windings {
                let (t_lo, t_hi) = (mid - heading_slack, mid + heading_slack);
                // The chord is s sinc(θ/2) along ψ₀ + θ/2: beyond a full turn sinc changes sign
                // (the chord points back); a turn that may be a whole number of turns leaves the
                // direction open.
                let turns = |t: f64| (t.abs() / TAU).floor();
                if turns(t_lo) != turns(t_hi)
                    || (t_lo < 0.0 && t_hi > 0.0 && t_lo.abs().max(t_hi) >= TAU)
                {
                    misfit = 0.0;
                    continue;
                }
                let flip = turns(mid) % 2.0 == 1.0;
                for (lo, hi, back) in [(s_lo.max(0.0), s_hi, false), (s_lo, s_hi.min(0.0), true)] {
                    if lo > hi || (lo == hi && lo == 0.0) {
                        continue;
                    }
                    let (r_lo, r_hi) = ratio_range(t_lo, t_hi, lo, hi);
                    let (gl, gh) = (r_lo.max(g_lo), r_hi.min(g_hi));
                    if gl > gh {
                        continue;
                    }
                    let beta = |g: f64| (lr * g).clamp(-1.0, 1.0).asin();
                    let target = toward - 0.5 * mid + if back == flip { 0.0 } else { PI };
                    misfit = misfit.min(angle_outside(target, beta(gl), beta(gh)));
                }
            }
            let allowed = noise.heading + tol.heading + spread;
            if misfit.is_finite() {
                out.extend(bound_violation(
                    Check::Direction,
                    misfit,
                    f64::NEG_INFINITY,
                    allowed,
                    0.0,
                ));
            }
        }
        out.is_empty().then_some(geometry)
    }

    /// The admissible action that best reproduces `last → state` from a true start within the
    /// noise, searched over `[accel, steer, start speed offset, start heading offset]`.
    #[allow(clippy::too_many_lines)]
    fn reproduce(&self, t: Recorded<'_>, g: &Geometry) -> Option<Inferred<VehicleAction>> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let tol = self.tolerance();
        let speed = &g.speed;
        let dt = speed.dt;
        let SearchBox {
            v0,
            accel: a_rec,
            lo,
            hi,
        } = SearchBox::new(t, speed, self.limits().accel, self.steer_box());
        let ([a_min, ..], [a_max, ..]) = (lo, hi);
        let allow = replay_allowances(t, g.position_slack, self.substeps(interval).1, &tol);
        let [p_allow, h_allow, v_allow] = allow;
        let run = |x: [f64; 4]| replay(self, t, x, allow).map(|(_, r)| r);
        let score = |r: &[f64; 4]| residual_score(r);
        let options = Options {
            max_iterations: 12,
            target: 0.5,
            ..Options::default()
        };
        // Starts: a from the speed change (and, with the end speed on a limit, the edge of the
        // range); the turn from each heading change Δφ + 2πk the bounds allow, the closest first.
        let turn = heading_change(last.heading, state.heading);
        let windings = (g.heading_limit / TAU).ceil().min(3.0);
        let mut targets = [0.0f64; 7];
        let mut count = 0;
        for k in -3..=3 {
            let t = turn + f64::from(k) * TAU;
            if t.abs() <= windings * TAU + PI
                && t.abs() <= g.heading_limit + 2.0 * noise.heading + 2.0 * tol.heading
            {
                targets[count] = t;
                count += 1;
            }
        }
        if count == 0 {
            targets[0] = turn;
            count = 1;
        }
        let targets = &mut targets[..count];
        targets.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
        let limit_touched = self
            .limits()
            .speed
            .is_some_and(|r| speed.v1_hi >= r.max() || speed.v1_lo <= r.min());
        let mut accels = [a_rec.clamp(a_min, a_max), f64::NAN];
        if limit_touched {
            accels[1] = if state.speed >= v0 { a_max } else { a_min };
        }
        // The continuous model of the step (the arc geometry, exact for RK4 up to the arc error
        // bound of the module documentation): the same residuals without a model step.
        let (lf, lr) = (self.params().lf, self.params().lr);
        let arc = |x: [f64; 4]| -> Option<[f64; 4]> {
            let v0 = last.speed + x[2];
            let free = v0 + x[0] * dt;
            let v1 = self.limits().speed.map_or(free, |r| r.clamp(free));
            let s = self.travel(v0, x[0], interval);
            let input = KinematicInput::new(lf, lr, x[0], x[1]);
            let theta = input.yaw_per_speed * s;
            let chord = s * sinc(0.5 * theta);
            let (sin, cos) = (last.heading + x[3] + input.beta + 0.5 * theta).sin_cos();
            Some([
                (last.position.x + chord * cos - state.position.x) / p_allow,
                (last.position.y + chord * sin - state.position.y) / p_allow,
                heading_change(state.heading, last.heading + x[3] + theta) / h_allow,
                (v1 - state.speed) / v_allow,
            ])
        };
        let arc_options = Options {
            max_iterations: 10,
            target: 0.5,
            ..Options::default()
        };
        let mut best: Option<([f64; 4], f64)> = None;
        // The score of the model's step at `x`, kept in `best` where it is the lowest yet.
        let mut step_score = |x: [f64; 4]| {
            let s = score(&run(x)?);
            if best.is_none_or(|b| s < b.1) {
                best = Some((x, s));
            }
            Some(s)
        };
        for a in accels.into_iter().filter(|a| a.is_finite()) {
            for &target in targets.iter() {
                let mut x0 =
                    self.closed_form(state, last, interval, noise, g, v0, a, target, (lo, hi));
                let Some(s0) = step_score(x0) else { continue };
                if s0 <= 1.0 {
                    return Some(self.inferred(x0, s0));
                }
                // Refine on the arc model, verify with one step. Where the arc model cannot
                // reproduce either, no held action does (the arc is the model up to its error
                // bound): leave it to the bounds. Where it can but the step is off, the
                // discretisation is: refine with the model's own step.
                let refined: SolutionN<4> = solve_n(arc, x0, lo, hi, arc_options);
                let arc_score = arc(refined.x).map_or(f64::INFINITY, |r| score(&r));
                if let Some(s) = step_score(refined.x) {
                    if s <= 1.0 {
                        return Some(self.inferred(refined.x, s));
                    }
                    if s < s0 {
                        x0 = refined.x;
                    }
                }
                if arc_score > 1.0 {
                    continue;
                }
                let sol: SolutionN<4> = solve_n(run, x0, lo, hi, options);
                if let Some(s) = step_score(sol.x) {
                    if s <= 1.0 {
                        return Some(self.inferred(sol.x, s));
                    }
                }
            }
        }
        let (x, s) = best.unwrap_or(([a_rec.clamp(a_min, a_max), 0.0, 0.0, 0.0], f64::INFINITY));
        Some(self.inferred(x, s))
    }
}

impl WindowVerifier for SingleTrackKinematics {
    /// The transitions' conditions, and over the window (the noise of the first and the last
    /// state entering once): the speed change (`v_last' − v_first' ∈ [a↓ W, a↑ W]`), the travel
    /// (`|Δp| ≤` the sum of the intervals' `∫|v|` bounds `+ 2δp`) and the heading change (the
    /// sum of the folded changes at most the sum of the intervals' heading bounds `+ 2δφ`, where
    /// every interval's bound plus the noise stays below π, so that each folded change is the
    /// true one within the noise). The path's direction jumps with the steering (β), so there is
    /// no curvature condition on the positions.
    fn check_span(&self, window: WindowSpan<'_>, out: &mut Vec<Violation>) -> Result<()> {
        if !window.transitions_hold {
            return Ok(());
        }
        let (first, last, noise) = (window.first, window.last, window.noise);
        let tol = self.tolerance();
        let span: f64 = window.intervals.iter().sum();
        // The speed under the held acceleration from `v0` to `v1` over `dt` s, within the
        // model's ranges and the speed noise.
        let held = |v0: f64, v1: f64, dt: f64, scratch: &mut Vec<Violation>| {
            let (range, accel) = (self.limits().speed, self.limits().accel);
            held_accel(v0, v1, dt, range, accel, noise.speed, &tol, scratch)
        };
        // The speed change over the window, as held_accel over one interval of the span.
        let mut scratch = Vec::new();
        if held(first.speed, last.speed, span, &mut scratch).is_none() {
            out.append(&mut scratch);
        }
        let euler = self.euler();
        let g_max = self.max_yaw_per_speed();
        let (mut travel, mut heading, mut turn, mut folded_ok) = (0.0, 0.0, 0.0, true);
        let mut substeps = 0u32;
        for pair in window.states.windows(2) {
            let interval = kinetics2d_state::frame_interval(&pair[0], &pair[1])?;
            let dt = f64::from(interval) / 1000.0;
            let Some(env) = held(pair[0].speed, pair[1].speed, dt, &mut scratch) else {
                return Ok(());
            };
            let (h, n) = self.substeps(interval);
            substeps = substeps.saturating_add(n);
            let abs = env.abs_speed_sum_bound(h, euler);
            travel += abs;
            let limit = g_max * if euler { abs } else { env.abs_speed_integral() };
            heading += limit;
            folded_ok &= limit + 2.0 * noise.heading + 2.0 * tol.heading < PI;
            turn += heading_change(pair[0].heading, pair[1].heading);
        }
        // RK4: the whole window's ramp from the first (or, backwards, the last) speed bounds
        // ∫|v| too, |v(t)| ≤ |v₀'| + a t and ≤ the range's largest |v|.
        if !euler {
            let a = self.limits().accel.map_or(f64::INFINITY, |r| {
                r.min().abs().max(r.max().abs()) + tol.accel
            });
            let v_top = self
                .limits()
                .speed
                .map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()));
            let ramp = |v: f64| {
                let r = (v.abs() + noise.speed + tol.speed).min(v_top);
                if a.is_infinite() {
                    return v_top * span;
                }
                let t_top = ((v_top - r) / a).clamp(0.0, span);
                r * t_top + 0.5 * a * t_top * t_top + (r + a * t_top).min(v_top) * (span - t_top)
            };
            let whole = ramp(first.speed).min(ramp(last.speed));
            if whole < travel {
                travel = whole;
                heading = heading.min(g_max * whole);
            }
        }
        out.extend(displacement_violation(
            first.position,
            last.position,
            travel,
            substeps,
            tol.position + 2.0 * noise.position,
        ));
        if folded_ok {
            let scale = first.heading.abs() + last.heading.abs() + TAU + heading;
            out.extend(bound_violation(
                Check::Heading,
                turn.abs(),
                f64::NEG_INFINITY,
                heading,
                tol.heading + 2.0 * noise.heading + position_rounding(scale, substeps),
            ));
        }
        Ok(())
    }
}
