//! The integrator: an additive (IMEX) Runge–Kutta pair, explicit in the six body states and
//! implicit in the two wheel speeds, where the stiffness lives (`docs/models.md`, "How the stiff
//! wheel mode is integrated").
//!
//! - `rk4` (default): `ARK4(3)6L[2]SA` (Kennedy & Carpenter 2003, the coefficients SUNDIALS
//!   ships): six stages, order 4, the implicit part L-stable and stiffly accurate with a
//!   stability function positive on the whole negative axis, so a wheel approaches its
//!   quasi-static slip without ringing at any step (`tests/no_oscillation.rs`).
//! - `euler`: IMEX Euler, one stage (backward-Euler wheels at the sub-step's start, then a
//!   forward-Euler body with their forces), order 1.
//!
//! A stage forms the body state `b_i = b_n + h Σ_{j<i} a^E_ij f_b(Y_j)` and, where it is implicit,
//! solves each wheel's equation `ω = c_i + h a^I_ii ω̇(b_i, ω)`, `c_i = ω_n + h Σ_{j<i} a^I_ij ω̇_j`,
//! by Newton steps from a predictor that holds the previous stage's slip, with the tire's
//! [`SlipResponse`] (forces and `∂F/∂s` in one evaluation) at the iterate (in a stage after the
//! first implicit one, the first [`FROZEN_STEPS`] evaluate the forces alone and take the slopes
//! of the previous stage's last step: steps of the simplified Newton method, without the
//! dual-number pass) and the forces at the new wheel speed continued to first order in the
//! slip, until the step is below the pair's [`Tableau::newton_tol`] of the wheel-speed scale
//! (one step in steady driving). Where a step is not safe (the tire past its peak, a wheel that
//! would stop, a step that changes the slip by more than [`SAFE_SLIP`]) or the iteration does
//! not settle in [`NEWTON_STEPS`], the stage falls back to the
//! bracketed Newton solve of [`solve_wheels`] and fresh forces. The body and the rotor of
//! `φ + β` advance with the explicit weights; the wheels end at the last stage (stiffly
//! accurate).
//!
//! [`ark_step`] is written once, generic over the lane type: the scalar step runs it on `f64`
//! and the batch (`fast/lanes.rs`) on lanes of vehicles; a lane that needs what the lanes do not
//! do (the fallback, a split sub-step, a speed-range crossing) is stepped again by the scalar
//! [`Scalar::substep`].

use kinetics2d_integrate::{Schedule, crossing_time};
use kinetics2d_math::{Lanes, Mask as _, Real, Rotor};
use kinetics2d_state::Bounds;
use kinetics2d_tire::{SlipResponse, TireForces, TireModel};

use crate::lane::Lane;
use crate::rhs::{
    BodyRates, Consts, Held, Kinematics, V_MIN, blend_weight, body_rates, kinematics, slip,
    wheel_rates,
};

/// A Newton step that changes the slip by more than this (or one from a tire past its peak, or
/// one to a negative wheel speed) is not taken: the stage falls back to [`solve_wheels`]. The
/// tire's peak is at a slip of about 0.1: a step of at most half that cannot jump over it.
pub(crate) const SAFE_SLIP: f64 = 0.05;
/// Newton steps per stage before the stage falls back to [`solve_wheels`].
pub(crate) const NEWTON_STEPS: usize = 4;
/// Newton steps of a stage (after the sub-step's first implicit one) that evaluate the forces
/// alone and take the slip slopes of the previous stage's last step (simplified Newton); the
/// later ones take the slopes at the iterate. Measured (callgrind, instructions per 100 ms
/// step): none 261,751 at 12 m/s, 552,767 from rest, 363,000 per agent in the batch
/// benchmark's traffic mix; one 232,540, 534,086, 336,000; two 229,760, 502,976 (513,860 while the
/// stage after a bracketed solve kept its unsafe slopes), 325,000; all four (the first
/// implicit stage's later steps frozen too) more than two.
const FROZEN_STEPS: usize = 2;

/// Largest number of pieces a sub-step is cut into where the body states are stiff.
const MAX_SPLIT: u32 = 64;

/// An additive Runge–Kutta pair: explicit `ae` for the body, diagonally implicit `ai` for the
/// wheels (a zero diagonal entry makes that stage explicit: only the first may have one), the
/// body's weights `be`, and stiffly accurate wheels (the last stage's wheel speeds are the
/// result).
pub(crate) struct Tableau<const S: usize> {
    pub ae: [[f64; S]; S],
    pub ai: [[f64; S]; S],
    pub be: [f64; S],
    /// `ρ h` up to which the explicit part is monotone for the body's stiff mode: the sub-step
    /// is cut into `ceil(ρ h / split)` pieces beyond.
    pub split: f64,
    /// A stage's Newton iteration is done when its step is at most this times the wheel-speed
    /// scale `max(|c_i|, u/R, 1)` (the forces are then continued to first order from the last
    /// iterate: the error is second order in the step).
    pub newton_tol: f64,
}

/// `ARK4(3)6L[2]SA` (Kennedy & Carpenter 2003, Appl. Numer. Math. 44; the rational
/// coefficients as SUNDIALS ships them). Its explicit part is stable and monotone on the
/// negative real axis up to `hλ ≈ −4.2`: the body is split beyond `ρ h = 3`.
#[allow(clippy::unreadable_literal)]
pub(crate) const ARK4: Tableau<6> = {
    let b = [
        82889.0 / 524892.0,
        0.0,
        15625.0 / 83664.0,
        69875.0 / 102672.0,
        -2260.0 / 8211.0,
        0.25,
    ];
    Tableau {
        ae: [
            [0.0; 6],
            [0.5, 0.0, 0.0, 0.0, 0.0, 0.0],
            [13861.0 / 62500.0, 6889.0 / 62500.0, 0.0, 0.0, 0.0, 0.0],
            [
                -116923316275.0 / 2393684061468.0,
                -2731218467317.0 / 15368042101831.0,
                9408046702089.0 / 11113171139209.0,
                0.0,
                0.0,
                0.0,
            ],
            [
                -451086348788.0 / 2902428689909.0,
                -2682348792572.0 / 7519795681897.0,
                12662868775082.0 / 11960479115383.0,
                3355817975965.0 / 11060851509271.0,
                0.0,
                0.0,
            ],
            [
                647845179188.0 / 3216320057751.0,
                73281519250.0 / 8382639484533.0,
                552539513391.0 / 3454668386233.0,
                3354512671639.0 / 8306763924573.0,
                4040.0 / 17871.0,
                0.0,
            ],
        ],
        ai: [
            [0.0; 6],
            [0.25, 0.25, 0.0, 0.0, 0.0, 0.0],
            [8611.0 / 62500.0, -1743.0 / 31250.0, 0.25, 0.0, 0.0, 0.0],
            [
                5012029.0 / 34652500.0,
                -654441.0 / 2922500.0,
                174375.0 / 388108.0,
                0.25,
                0.0,
                0.0,
            ],
            [
                15267082809.0 / 155376265600.0,
                -71443401.0 / 120774400.0,
                730878875.0 / 902184768.0,
                2285395.0 / 8070912.0,
                0.25,
                0.0,
            ],
            b,
        ],
        be: b,
        split: 3.0,
        // 1e-3 would meet the accuracy targets, but leaves an error floor of about 2e-8 m over
        // 6 s that the order test at 2 ms sees (tests/dop853_reference.rs).
        newton_tol: 1e-5,
    }
};

/// IMEX Euler, one stage: the wheels by backward Euler with the body at the sub-step's start,
/// then the body by forward Euler with the forces of those wheel speeds (the wheels settle on
/// their slip much faster than the body moves). Explicit Euler is monotone up to `ρ h = 1`.
pub(crate) const IMEX_EULER: Tableau<1> = Tableau {
    ae: [[0.0]],
    ai: [[1.0]],
    be: [1.0],
    split: 1.0,
    // First order: a step's error of order h² is far above that of an accepted Newton step.
    newton_tol: 1e-3,
};

/// What the body does in a stage evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Mode {
    /// The right-hand side.
    Free,
    /// The speed held at an end of its range (`v̇ = 0`), under the held action without
    /// acceleration.
    Ride,
    /// Held at 0 m/s by the bottom of the speed range: the car is at rest, its body does not
    /// move (the wheels still relax).
    Rest,
}

/// The state through a sub-step: the six body states, the wheel speeds and the rotor of
/// `θ = φ + β` (of one vehicle, or lanes of vehicles).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Motion<R: Lane> {
    pub x: R,
    pub y: R,
    pub heading: R,
    pub speed: R,
    pub yaw_rate: R,
    pub slip: R,
    pub omega: R::Axles,
    /// `(sin θ, cos θ)`.
    pub rotor: (R, R),
}

impl Motion<f64> {
    /// The motion from `[x, y, φ, v, φ̇, β, ω_f, ω_r]`, its rotor evaluated.
    pub(crate) fn new(s: [f64; 8]) -> Self {
        let r = Rotor::new(s[2] + s[5]);
        Self {
            x: s[0],
            y: s[1],
            heading: s[2],
            speed: s[3],
            yaw_rate: s[4],
            slip: s[5],
            omega: f64::axles(s[6], s[7]),
            rotor: (r.sin, r.cos),
        }
    }

    /// `[x, y, φ, v, φ̇, β, ω_f, ω_r]`.
    pub(crate) fn to_array(self) -> [f64; 8] {
        [
            self.x,
            self.y,
            self.heading,
            self.speed,
            self.yaw_rate,
            self.slip,
            f64::front(self.omega),
            f64::rear(self.omega),
        ]
    }

    /// Re-evaluates the rotor from the angle.
    pub(crate) fn resync(&mut self) {
        let r = Rotor::new(self.heading + self.slip);
        self.rotor = (r.sin, r.cos);
    }
}

/// A stage's wheel-speed equations `ω = c + h a_ii ω̇(b_i, ω)` of both axles whose Newton
/// iteration did not settle safely, for [`solve_wheels`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct StageSolve<R: Lane> {
    /// `c_i`, rad/s.
    pub c: R::Axles,
    /// The last Newton iterate (the bracketed solve starts there), rad/s.
    pub start: R::Axles,
    /// `h a_ii`, s.
    pub hg: f64,
    /// Blend weight at the stage speed.
    pub w: R,
    /// Slip angles, rad.
    pub alpha: R::Axles,
    /// Wheel-centre speeds, m/s.
    pub u: R::Axles,
}

/// The vehicle-side inputs of the kernel: constants, tire, the held action.
pub(crate) struct Inputs<'a, R: Lane, T> {
    pub c: &'a Consts,
    pub tire: &'a T,
    pub held: &'a Held<R>,
}

/// One step of the pair `t` over `dt` seconds from `m`, and whether every stage's Newton
/// iteration settled safely (per lane). Where one did not, `fallback` may solve the stage (the
/// scalar step: [`solve_wheels`]) or return `None` (the lanes: the lane is stepped again by the
/// scalar [`Scalar::substep`], whatever this step gives it).
#[inline(always)]
#[allow(clippy::too_many_lines, clippy::needless_range_loop)]
pub(crate) fn ark_step<R: Lane, T: TireModel, const S: usize>(
    inputs: &Inputs<'_, R, T>,
    t: &Tableau<S>,
    mode: Mode,
    m: &Motion<R>,
    dt: f64,
    fallback: &mut impl FnMut(&StageSolve<R>) -> Option<(R::Axles, TireForces<R::Axles>)>,
) -> (Motion<R>, R::Mask) {
    let Inputs { c, tire, held } = *inputs;
    let zero = R::splat(0.0);
    let camber = R::Axles::splat(0.0);
    let rates_of = |v: R, psi_dot: R, k: &Kinematics<R>, f: &TireForces<R::Axles>| match mode {
        Mode::Free => body_rates(c, held, v, psi_dot, k, f),
        Mode::Ride => BodyRates {
            speed: zero,
            ..body_rates(c, held, v, psi_dot, k, f)
        },
        Mode::Rest => BodyRates {
            heading: zero,
            speed: zero,
            yaw_rate: zero,
            slip: zero,
        },
    };
    let mut fe = [BodyRates {
        heading: zero,
        speed: zero,
        yaw_rate: zero,
        slip: zero,
    }; S];
    let mut fi = [R::Axles::splat(0.0); S];
    // Stage speeds and θ increments (for the positions).
    let mut v_stage = [zero; S];
    let mut rot = [(zero, R::splat(1.0)); S];
    let mut accepted = R::ge(zero, zero);
    let mut s_prev = R::Axles::splat(0.0);
    let mut omega = m.omega;
    // The tire's slip slopes of the last Newton iteration each lane took in this sub-step (none
    // before the first implicit stage).
    let mut slopes: Option<TireForces<R::Axles>> = None;
    for i in 0..S {
        // The explicit body stage.
        let (mut dv, mut dr, mut db, mut dth) = (zero, zero, zero, zero);
        for j in 0..i {
            let a = t.ae[i][j];
            dv = dv + fe[j].speed * a;
            dr = dr + fe[j].yaw_rate * a;
            db = db + fe[j].slip * a;
            dth = dth + (fe[j].heading + fe[j].slip) * a;
        }
        let (v, psi_dot, beta) = if i == 0 {
            (m.speed, m.yaw_rate, m.slip)
        } else {
            rot[i] = (dth * dt).sin_cos();
            (m.speed + dv * dt, m.yaw_rate + dr * dt, m.slip + db * dt)
        };
        v_stage[i] = v;
        let k = kinematics(c, held, v, psi_dot, beta);
        let w = blend_weight(v);
        if i == 0 {
            s_prev = slip(c, m.omega, k.u);
        }
        let f = if t.ai[i][i] == 0.0 {
            // An explicit stage (the first, at the sub-step's start).
            let f = tire.forces_lanes(s_prev, k.alpha, camber, held.load);
            fi[i] = wheel_rates(c, w, m.omega, k.u, held.torque, f.fx, R::Axles::splat(0.0)).0;
            f
        } else {
            // The implicit wheel stage: ω = c_i + h a_ii ω̇(b_i, ω).
            let mut ci = R::Axles::splat(0.0);
            for j in 0..i {
                ci = ci + fi[j] * t.ai[i][j];
            }
            let ci = m.omega + ci * dt;
            let hg = dt * t.ai[i][i];
            let floor = k.u.max(R::Axles::splat(V_MIN));
            let scale = ci.abs().max(k.u / c.r).max(R::Axles::splat(1.0));
            let one = R::Axles::splat(1.0);
            let mut pred = ((one - s_prev) * floor / c.r).max(R::Axles::splat(0.0));
            // Newton steps with the forces continued to first order in the slip, each lane
            // until its step is below the pair's tolerance of its scale (the lanes that are done
            // keep their result: each gets the bits of iterating alone).
            let mut next = pred;
            let mut f = TireForces {
                fx: R::Axles::splat(0.0),
                fy: R::Axles::splat(0.0),
            };
            let mut done = R::lt(zero, zero);
            let mut safe = R::ge(zero, zero);
            // The slopes of the previous implicit stage, if any.
            let frozen = slopes;
            for it in 0..NEWTON_STEPS {
                let s_pred = slip(c, pred, k.u);
                // A later stage's first iterations evaluate the forces alone and take the
                // slopes of the previous stage's last iteration (steps of the simplified Newton
                // method: the slopes change little between stages, and the forces are what the
                // residual needs); the later iterations take the slopes at the iterate.
                let SlipResponse {
                    forces,
                    slip_slopes,
                } = match frozen {
                    Some(frozen) if it < FROZEN_STEPS => SlipResponse {
                        forces: tire.forces_lanes(s_pred, k.alpha, camber, held.load),
                        slip_slopes: frozen,
                    },
                    _ => tire.slip_response_lanes(s_pred, k.alpha, camber, held.load),
                };
                let (rate, jac) =
                    wheel_rates(c, w, pred, k.u, held.torque, forces.fx, slip_slopes.fx);
                let gp = one - jac * hg;
                let step = (pred - ci - rate * hg) / gp;
                let new = pred - step;
                let ds = -(new - pred) * c.r / floor;
                let lane_safe = gp
                    .ge(one)
                    .and(new.ge(R::Axles::splat(0.0)))
                    .and(ds.abs().le(R::Axles::splat(SAFE_SLIP)));
                let lane_done = step.abs().le(scale * t.newton_tol);
                let (lane_safe, lane_done) = (R::both(lane_safe), R::both(lane_done));
                // Lanes still iterating take this step's results.
                let take = R::on_axles(done.not());
                let pick = |a: R::Axles, b: R::Axles| R::Axles::select(take, a, b);
                next = pick(new, next);
                slopes = Some(match slopes {
                    Some(old) => TireForces {
                        fx: pick(slip_slopes.fx, old.fx),
                        fy: pick(slip_slopes.fy, old.fy),
                    },
                    None => slip_slopes,
                });
                f = TireForces {
                    fx: pick(forces.fx + slip_slopes.fx * ds, f.fx),
                    fy: pick(forces.fy + slip_slopes.fy * ds, f.fy),
                };
                safe = safe.and(lane_safe.or(done));
                done = done.or(lane_done.and(lane_safe));
                if done.or(safe.not()).all() {
                    break;
                }
                pred = pick(new, pred);
            }
            let ok = done.and(safe);
            if !ok.all() {
                let solve = StageSolve {
                    c: ci,
                    start: pred,
                    hg,
                    w,
                    alpha: k.alpha,
                    u: k.u,
                };
                match fallback(&solve) {
                    Some((wheels, forces)) => {
                        (next, f) = (wheels, forces);
                        // The last iteration's slopes were not safe (past the tire's peak, say):
                        // the next stage starts from the slopes at its own iterate.
                        slopes = None;
                    }
                    // (The lane is stepped again by the scalar sub-step, which resets them
                    // there: the other lanes keep theirs, as each would alone.)
                    None => accepted = accepted.and(ok),
                }
            }
            fi[i] = (next - ci) / hg;
            omega = next;
            s_prev = slip(c, next, k.u);
            f
        };
        if i + 1 < S || t.be[i] != 0.0 {
            fe[i] = rates_of(v, psi_dot, &k, &f);
        }
    }
    // The body with the explicit weights; positions along the rotor.
    let (mut dh, mut dv, mut dr, mut db, mut dth) = (zero, zero, zero, zero, zero);
    let (mut along, mut across) = (zero, zero);
    for j in 0..S {
        let b = t.be[j];
        if b == 0.0 {
            continue;
        }
        dh = dh + fe[j].heading * b;
        dv = dv + fe[j].speed * b;
        dr = dr + fe[j].yaw_rate * b;
        db = db + fe[j].slip * b;
        dth = dth + (fe[j].heading + fe[j].slip) * b;
        let (sd, cd) = rot[j];
        along = along + v_stage[j] * cd * b;
        across = across + v_stage[j] * sd * b;
    }
    let (sin0, cos0) = m.rotor;
    let (sd, cd) = (dth * dt).sin_cos();
    let out = Motion {
        x: m.x + (along * cos0 - across * sin0) * dt,
        y: m.y + (along * sin0 + across * cos0) * dt,
        heading: m.heading + dh * dt,
        speed: m.speed + dv * dt,
        yaw_rate: m.yaw_rate + dr * dt,
        slip: m.slip + db * dt,
        omega,
        rotor: (sin0 * cd + cos0 * sd, cos0 * cd - sin0 * sd),
    };
    (out, accepted)
}

/// Largest number of iterations of the bracketed wheel solve.
const SOLVE_ITERATIONS: u32 = 60;
/// A Newton step of the bracketed solve below this times the wheel-speed scale is accepted.
const SOLVE_ACCEPT: f64 = 1e-6;

/// Solves `ω_i = c_i + hγ ω̇_i(ω_i)` for both wheels on `ω ≥ 0` from `start`, with the body
/// stage held, and returns the wheel speeds and the forces there.
///
/// Each wheel runs its own Newton iteration with the tire's `∂F_x/∂s`, kept inside a bracket of
/// the root and falling back to bisection (or doubling, while no upper end is known) where a
/// Newton step would leave it: the tire curve is not monotone beyond its peak, so a plain (or
/// one-step, linearly implicit) Newton update can jump past the peak and lock the wheel. When
/// the residual is already positive at `ω = 0` (a brake torque stronger than the road can turn
/// back), the wheel is held at 0: wheel speeds never go negative. The two wheels run in
/// lockstep only so that their tire evaluations are made side by side; each result is that of
/// solving the wheel alone.
#[allow(clippy::needless_range_loop)]
pub(crate) fn solve_wheels<T: TireModel>(
    c: &Consts,
    tire: &T,
    held: &Held,
    st: &StageSolve<f64>,
) -> (Lanes<2>, TireForces<Lanes<2>>) {
    let camber = Lanes::splat(0.0);
    let rates = |om: Lanes<2>| {
        let r = tire.slip_response_lanes(slip(c, om, st.u), st.alpha, camber, held.load);
        wheel_rates(
            c,
            st.w,
            om,
            st.u,
            held.torque,
            r.forces.fx,
            r.slip_slopes.fx,
        )
    };
    let lanes = |t: Lanes<2>| t.0;
    let (c_w, hg) = (lanes(st.c), st.hg);
    let rolling = lanes(st.u / c.r);
    let mut w = lanes(st.start.max(Lanes::splat(0.0)));
    let mut lo = [0.0f64; 2];
    let mut lo_checked = [false; 2];
    let mut hi = [f64::INFINITY; 2];
    let mut done: [Option<f64>; 2] = [None, None];
    let mut at_zero = None;
    let scale = [0, 1].map(|i| c_w[i].abs().max(rolling[i]).max(1.0));
    for _ in 0..SOLVE_ITERATIONS {
        if done[0].is_some() && done[1].is_some() {
            break;
        }
        let (f, j) = rates(Lanes(w));
        let (f, j) = (lanes(f), lanes(j));
        for i in 0..2 {
            if done[i].is_some() {
                continue;
            }
            let g = w[i] - c_w[i] - hg * f[i];
            if g > 0.0 {
                hi[i] = hi[i].min(w[i]);
            } else {
                lo[i] = lo[i].max(w[i]);
                lo_checked[i] = true;
            }
            let gp = 1.0 - hg * j[i];
            let newton = w[i] - g / gp;
            // Converged (checked before the bracket logic, which would reject a Newton step
            // that lands on the end of the bracket, as it does at an exact root).
            if gp > 0.0 && newton >= 0.0 && (newton - w[i]).abs() <= SOLVE_ACCEPT * scale[i] {
                done[i] = Some(newton);
                continue;
            }
            let mut next = if gp > 0.0 && newton > lo[i] && newton < hi[i] {
                newton
            } else if hi[i].is_finite() {
                0.5 * (lo[i] + hi[i])
            } else {
                2.0 * w[i].max(rolling[i]).max(1.0)
            };
            if next <= 0.0 || (g > 0.0 && !lo_checked[i] && newton <= 0.0) {
                // The root may be at ω = 0: hold the wheel there if the residual is not
                // negative.
                let f0 = lanes(*at_zero.get_or_insert_with(|| rates(Lanes::splat(0.0)).0));
                if -c_w[i] - hg * f0[i] >= 0.0 {
                    done[i] = Some(0.0);
                    continue;
                }
                lo[i] = 0.0;
                lo_checked[i] = true;
                if next <= 0.0 {
                    next = 0.5 * hi[i].min(2.0 * w[i].max(rolling[i]).max(1.0));
                }
            }
            if (next - w[i]).abs() <= 1e-13 * scale[i] {
                done[i] = Some(next.max(0.0));
                continue;
            }
            w[i] = next;
        }
    }
    let out = [0, 1].map(|i| done[i].unwrap_or(w[i].max(0.0)));
    let wheels = Lanes(out);
    let forces = tire.forces_lanes(slip(c, wheels, st.u), st.alpha, camber, held.load);
    (wheels, forces)
}

/// `ceil(x)` pieces, at least 1 and at most [`MAX_SPLIT`].
#[inline]
pub(crate) fn split_count(x: f64) -> u32 {
    if x <= 1.0 {
        1
    } else if x >= f64::from(MAX_SPLIT) || x.is_nan() {
        MAX_SPLIT
    } else {
        // 1 < x < MAX_SPLIT: the cast is exact.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = x.ceil() as u32;
        n
    }
}

/// The number of pieces of a sub-step of `h` seconds from speed `v`: `ceil(ρ h / split)` with
/// `ρ = w(v) body_stiffness / max(|v|, v_min)` the body's stiffness estimate (large only in the
/// blend zone, about 0.15 to 0.6 m/s).
#[inline]
pub(crate) fn pieces<const S: usize>(t: &Tableau<S>, body_stiffness: f64, v: f64, h: f64) -> u32 {
    let rho = blend_weight(v) * body_stiffness / v.abs().max(V_MIN);
    split_count(rho * h / t.split)
}

/// What the scalar sub-step needs of the model.
pub(crate) struct Scalar<'a, T> {
    pub c: &'a Consts,
    pub tire: &'a T,
    pub held: &'a Held,
    /// The held action without acceleration (what a speed limit is ridden with), built on first
    /// use.
    pub ride: &'a mut Option<Held>,
    pub range: Option<Bounds>,
    /// `g · c_y · max(1, m lf lr / I_z)`, m/s²: the body's lateral stiffness times the speed.
    pub body_stiffness: f64,
}

impl<T: TireModel> Scalar<'_, T> {
    /// One step of the pair in `mode` under `held`, stages solved by [`solve_wheels`] where the
    /// one-Newton step is not accepted.
    #[inline]
    fn ark<const S: usize>(
        &self,
        t: &Tableau<S>,
        held: &Held,
        mode: Mode,
        m: &Motion<f64>,
        dt: f64,
    ) -> Motion<f64> {
        let (c, tire) = (self.c, self.tire);
        let inputs = Inputs { c, tire, held };
        ark_step(&inputs, t, mode, m, dt, &mut |st| {
            Some(solve_wheels(c, tire, held, st))
        })
        .0
    }

    /// One sub-step of `h` seconds: split where the body is stiff; the speed range applied
    /// inside it (see [`Scalar::piece`]). The function the scalar step calls for every
    /// sub-step and the batch for its lanes that its lane kernel does not cover.
    #[inline]
    pub(crate) fn substep<const S: usize>(&mut self, t: &Tableau<S>, m: &mut Motion<f64>, h: f64) {
        let pieces = pieces(t, self.body_stiffness, m.speed, h);
        if pieces == 1 {
            self.piece(t, m, h);
            return;
        }
        let hh = h / f64::from(pieces);
        for _ in 0..pieces {
            self.piece(t, m, hh);
        }
    }

    /// One step of the pair over `h` with the speed range applied: where the speed leaves the
    /// range within it, the step is redone up to the crossing (the speed taken as linear over
    /// the step), the speed set to the limit, and the rest of the step rides the limit with
    /// the held action without acceleration ([`Mode::Ride`]; at 0 m/s the car is at rest,
    /// [`Mode::Rest`]); the rotor is then evaluated afresh.
    #[inline]
    fn piece<const S: usize>(&mut self, t: &Tableau<S>, m: &mut Motion<f64>, h: f64) {
        let next = self.ark(t, self.held, Mode::Free, m, h);
        let Some(range) = self.range else {
            *m = next;
            return;
        };
        if range.contains(next.speed) {
            *m = next;
            return;
        }
        let v0 = range.clamp(m.speed);
        let rate = (next.speed - v0) / h;
        let Some((t_cross, limit)) = crossing_time(v0, rate, h, range) else {
            *m = next;
            m.speed = range.clamp(m.speed);
            return;
        };
        let mut s = *m;
        s.speed = v0;
        if t_cross > 0.0 {
            s = self.ark(t, self.held, Mode::Free, &s, t_cross);
        }
        s.speed = limit;
        let rest = h - t_cross;
        if rest > 0.0 {
            let held = *self.ride.get_or_insert_with(|| {
                Held::new(self.c, self.held.delta, 0.0, self.held.steer_rate)
            });
            let mode = if limit == 0.0 { Mode::Rest } else { Mode::Ride };
            s = self.ark(t, &held, mode, &s, rest);
        }
        s.speed = limit;
        s.resync();
        *m = s;
    }

    /// The motion of one step over `schedule` from `x` (speed already clamped, wheel speeds
    /// not negative): the rotor re-evaluated at the start and before sub-steps 16, 32, ...
    pub(crate) fn motion<const S: usize>(
        &mut self,
        t: &Tableau<S>,
        x: [f64; 8],
        schedule: Schedule,
    ) -> [f64; 8] {
        let mut m = Motion::new(x);
        for (i, h) in schedule.into_iter().enumerate() {
            if i > 0 && Rotor::resyncs(i) {
                m.resync();
            }
            self.substep(t, &mut m, h);
        }
        m.to_array()
    }
}
