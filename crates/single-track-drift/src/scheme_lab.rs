//! Prototype integrators for the drift model (issue 15, research only; not used by the model
//! and not part of the supported API): each advances the full state `[x, y, φ, v, φ̇, β, ω_f,
//! ω_r]` over one step of `interval` ms in sub-steps of `delta_t` ms with the action held, on
//! the model's own right-hand-side pieces (`rhs.rs`), so that accuracy (against the DOP853
//! references, `tests/scheme_lab.rs`) and cost (`examples/scheme_lab.rs`) can be compared with
//! the current scheme in the same run.
//!
//! - [`Scheme::Current`]: the model's own motion (backward-Euler wheels, body RK4 with the
//!   slips held), for reference;
//! - [`Scheme::Ros2`]: the two-stage Rosenbrock-W method ROS2 (Verwer et al. 1999, order 2 for
//!   any matrix, L-stable, γ = 1 + 1/√2) with the matrix `I − γ h J̃`, `J̃` the wheel block's own
//!   diagonal `∂ω̇_i/∂ω_i` (the body rows explicit: Heun);
//! - [`Scheme::Ros34pw2`]: ROS34PW2 (Rang & Angermann 2005: four stages, order 3 as a W-method,
//!   L-stable, stiffly accurate) with the same matrix;
//! - [`Scheme::Ark324`]: the additive pair `ARK3(2)4L[2]SA` (Kennedy & Carpenter 2003: ERK +
//!   ESDIRK, order 3, L-stable, stiffly accurate), the wheel equations implicit (each stage a
//!   scalar backward-Euler-type solve per wheel, the bracketed Newton of the model), the body
//!   explicit;
//! - [`Scheme::Rk4Split`]: classical RK4 on all eight states, the sub-step cut into
//!   `ceil(ρ h / 2)` pieces with `ρ` the larger of the wheel block's `|∂ω̇/∂ω|` and the body's
//!   stiffness estimate, and the current scheme's sub-step where that would take more than
//!   `max_pieces` pieces (a wheel near zero speed).
//!
//! The Rosenbrock and ARK schemes cut a sub-step in the body-stiff blend zone exactly as the
//! model does (`ceil(ρ_body h / 2)`). None of the prototypes applies a speed range (the
//! references never reach one); all keep the wheel speeds non-negative by clamping.
//! `J̃` is `min(∂ω̇/∂ω, 0)`: a W-method keeps its order for any matrix, and past the tire's peak
//! (a positive slope) the clamp keeps `I − γ h J̃` away from singular.

// Research code written after the papers' tableaus and index notation.
#![allow(
    clippy::needless_range_loop,
    clippy::excessive_precision,
    clippy::type_complexity,
    clippy::single_match_else,
    clippy::comparison_chain
)]

use core::cell::Cell;

use kinetics2d_integrate::Schedule;
use kinetics2d_math::scalar;
use kinetics2d_state::{G, PhysicsModel, Result};
use kinetics2d_tire::{PreparedSlip, TireForces, TireModel};

use crate::SingleTrackDrift;
use crate::rhs::{Consts, Held, Kinematics, V_MIN, kinematics, slip, blend_weight, wheel_rate};

/// A prototype integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scheme {
    /// The model's own motion (backward-Euler wheels, explicit RK4 body, slips held).
    Current,
    /// Two-stage Rosenbrock-W, order 2, L-stable, wheel-diagonal matrix.
    Ros2,
    /// ROS34PW2: four-stage Rosenbrock-W, order 3, L-stable, wheel-diagonal matrix.
    Ros34pw2,
    /// ROS2 with the wheel rows of the Jacobian (diagonal and the coupling to the body through
    /// the wheel-centre speeds): the matrix is block triangular, still no solve.
    Ros2Coupled,
    /// ROS34PW2 with the wheel rows of the Jacobian (see [`Scheme::Ros2Coupled`]).
    Ros34pw2Coupled,
    /// ROS34PW2 with the full 8×8 Jacobian by central differences and a dense solve (a probe
    /// of what the structured matrices leave out; far too costly for the model).
    Ros34pw2Full,
    /// `ARK3(2)4L[2]SA`: implicit wheels (bracketed Newton per stage, a Newton step accepted
    /// below `10^accept_log10` of the wheel-speed scale), explicit body.
    Ark324 {
        /// log10 of the Newton acceptance threshold.
        accept_log10: i8,
    },
    /// `ARK4(3)6L[2]SA` (Kennedy & Carpenter 2003): as [`Scheme::Ark324`] with six stages, order
    /// 4, and an implicit stability function positive on the whole negative axis (no
    /// overshoot of the wheel transient); Newton steps accepted below 1e-6 of the scale.
    Ark436,
    /// [`Scheme::Ark324`] with one tire evaluation per stage: forces and `∂F/∂s` at a
    /// predictor of the stage's wheel speeds (the previous stage's wheel rate held), one Newton
    /// step of the stage equation from there, and the forces at the result by a first-order
    /// Taylor step in the slip. Falls back to the bracketed solve and a fresh evaluation where
    /// the Newton step is not safe (a positive slope, a negative result, a step above
    /// `10^fallback_log10` of the wheel-speed scale).
    Ark324OneNewton {
        /// log10 of the largest Newton step taken without the fallback.
        fallback_log10: i8,
    },
    /// ARS(2,2,2) (Ascher, Ruuth & Spiteri 1997): implicit wheels (L-stable SDIRK2,
    /// γ = 1 − 1/√2), explicit body, order 2; both parts stiffly accurate, so the last stage is
    /// the new state and its evaluation is the next sub-step's first (two force evaluations and
    /// two wheel solves per sub-step).
    Ars222,
    /// RK4 on all eight states, split where `ρ h > 2`, the current sub-step beyond
    /// `max_pieces` pieces.
    Rk4Split {
        /// Most pieces per sub-step before falling back to the current scheme's sub-step.
        max_pieces: u32,
    },
}

impl Scheme {
    /// A short name for tables.
    #[must_use]
    pub fn name(self) -> String {
        match self {
            Self::Current => "current (BE wheels + RK4 body)".into(),
            Self::Ros2 => "ROS2 (W, order 2)".into(),
            Self::Ros34pw2 => "ROS34PW2 (W, order 3)".into(),
            Self::Ros2Coupled => "ROS2, wheel rows".into(),
            Self::Ros34pw2Coupled => "ROS34PW2, wheel rows".into(),
            Self::Ros34pw2Full => "ROS34PW2, full Jacobian (probe)".into(),
            Self::Ark324 { accept_log10 } => {
                format!("ARK3(2)4L[2]SA (IMEX, accept 1e{accept_log10})")
            }
            Self::Ars222 => "ARS(2,2,2) (IMEX, FSAL)".into(),
            Self::Ark436 => "ARK4(3)6L[2]SA (IMEX)".into(),
            Self::Ark324OneNewton { fallback_log10 } => {
                format!("ARK3(2)4L[2]SA, one Newton step + Taylor (fallback 1e{fallback_log10})")
            }
            Self::Rk4Split { max_pieces } => format!("RK4 split (<= {max_pieces} pieces)"),
        }
    }
}

thread_local! {
    static COUNTS: Cell<[u64; 4]> = const { Cell::new([0; 4]) };
}

/// How many tire evaluations of each kind the thread has made through [`Counting`] tires:
/// `[forces (both axles, one call), longitudinal force and slope (both axles), prepare,
/// fallbacks of Scheme::Ark324OneNewton stages]`.
#[must_use]
pub fn counts() -> [u64; 4] {
    COUNTS.with(Cell::get)
}

/// Resets [`counts`].
pub fn reset_counts() {
    COUNTS.with(|c| c.set([0; 4]));
}

fn bump(i: usize) {
    COUNTS.with(|c| {
        let mut v = c.get();
        v[i] += 1;
        c.set(v);
    });
}

/// A tire that counts its pair evaluations (thread-local, see [`counts`]) and delegates
/// everything to the tire inside.
#[derive(Debug, Clone, Copy)]
pub struct Counting<T>(pub T);

impl<T: TireModel> TireModel for Counting<T> {
    fn validate(&self) -> Result<()> {
        self.0.validate()
    }
    fn forces(&self, s: f64, a: f64, g: f64, f_z: f64) -> TireForces {
        self.0.forces(s, a, g, f_z)
    }
    fn prepare(&self, s: f64, g: f64, f_z: f64) -> PreparedSlip {
        self.0.prepare(s, g, f_z)
    }
    fn prepare_pair(&self, s: [f64; 2], g: [f64; 2], f_z: [f64; 2]) -> [PreparedSlip; 2] {
        bump(2);
        self.0.prepare_pair(s, g, f_z)
    }
    fn forces_prepared(&self, p: &PreparedSlip, a: f64) -> TireForces {
        self.0.forces_prepared(p, a)
    }
    fn forces_prepared_pair(&self, p: &[PreparedSlip; 2], a: [f64; 2]) -> [TireForces; 2] {
        bump(0);
        self.0.forces_prepared_pair(p, a)
    }
    fn longitudinal_force(&self, s: f64, a: f64, g: f64, f_z: f64) -> f64 {
        self.0.longitudinal_force(s, a, g, f_z)
    }
    fn longitudinal_force_and_slope(&self, s: f64, a: f64, g: f64, f_z: f64) -> (f64, f64) {
        self.0.longitudinal_force_and_slope(s, a, g, f_z)
    }
    fn longitudinal_force_and_slope_pair(
        &self,
        s: [f64; 2],
        a: [f64; 2],
        g: [f64; 2],
        f_z: [f64; 2],
    ) -> [(f64, f64); 2] {
        bump(1);
        self.0.longitudinal_force_and_slope_pair(s, a, g, f_z)
    }
}

/// The lab: a model and what the prototypes need of it.
#[derive(Debug, Clone, Copy)]
pub struct Lab<T> {
    model: SingleTrackDrift<T>,
    /// The body's stiffness estimate times the speed (the model's `body_stiffness`), m/s².
    body_stiffness: f64,
    /// Largest acceptable Newton step of the ARK stage solves, relative to the wheel-speed
    /// scale.
    pub ark_accept: f64,
    /// `Scheme::Ark324OneNewton` takes `∂F_y/∂s` by a central difference (true) or leaves the
    /// lateral force's slip derivative out (false: for timing a stand-in of a fused kernel).
    pub fy_slope: bool,
}

/// One full evaluation: body rates, wheel rates.
type Rates = ([f64; 6], [f64; 2]);

impl<T: TireModel + Copy> Lab<T> {
    /// The lab of a model.
    #[must_use]
    pub fn new(model: SingleTrackDrift<T>) -> Self {
        let c = &model.consts;
        let tire = &model.params().tire;
        let loads = [c.m * G * c.lr / c.l, c.m * G * c.lf / c.l];
        let eps = 1e-4;
        let mut c_y = 0.0f64;
        for f_z in loads {
            let dy = tire.forces(0.0, eps, 0.0, f_z).fy - tire.forces(0.0, -eps, 0.0, f_z).fy;
            c_y = c_y.max((dy / (2.0 * eps * f_z)).abs());
        }
        let k_yaw = (c.m * c.lf * c.lr / c.i_z).max(1.0);
        Self {
            model,
            body_stiffness: G * c_y * k_yaw,
            ark_accept: 1e-9,
            fy_slope: true,
        }
    }

    /// The model.
    #[must_use]
    pub fn model(&self) -> &SingleTrackDrift<T> {
        &self.model
    }

    /// One step of `interval` ms in sub-steps of `delta_t` ms from `x` under the action
    /// `(accel, steer)` (used as given: no clipping, no speed range).
    ///
    /// # Errors
    /// A zero interval.
    pub fn step(
        &self,
        scheme: Scheme,
        x: [f64; 8],
        accel: f64,
        steer: f64,
        interval: u32,
        delta_t: u32,
    ) -> Result<[f64; 8]> {
        let held = self.model.held(accel, steer);
        let schedule = Schedule::with_delta_t(interval, delta_t)?;
        let mut x = x;
        x[6] = x[6].max(0.0);
        x[7] = x[7].max(0.0);
        if scheme == Scheme::Current {
            return Ok(self.model.motion(x, &held, schedule));
        }
        if scheme == Scheme::Ars222 {
            let mut first = None;
            for h in schedule {
                let rho = blend_weight(x[3]) * self.body_stiffness / x[3].abs().max(V_MIN);
                let pieces = pieces(rho * h / 2.0, 64);
                let hh = h / f64::from(pieces);
                for _ in 0..pieces {
                    let f1 =
                        first.unwrap_or_else(|| self.eval(&held, &body_of(&x), [x[6], x[7]]).0);
                    let (next, f_last) = self.ars222(&held, x, f1, hh);
                    x = next;
                    first = Some(f_last);
                }
            }
            return Ok(x);
        }
        for h in schedule {
            x = match scheme {
                Scheme::Rk4Split { max_pieces } => self.rk4_split(&held, x, h, max_pieces, delta_t),
                _ => {
                    let rho = blend_weight(x[3]) * self.body_stiffness / x[3].abs().max(V_MIN);
                    let pieces = pieces(rho * h / 2.0, 64);
                    let hh = h / f64::from(pieces);
                    for _ in 0..pieces {
                        x = match scheme {
                            Scheme::Ros2 => self.ros2(&held, x, hh, false),
                            Scheme::Ros34pw2 => self.ros34pw2(&held, x, hh, false),
                            Scheme::Ros2Coupled => self.ros2(&held, x, hh, true),
                            Scheme::Ros34pw2Coupled => self.ros34pw2(&held, x, hh, true),
                            Scheme::Ros34pw2Full => self.ros34pw2_full(&held, x, hh),
                            Scheme::Ark324OneNewton { fallback_log10 } => self.ark324_one_newton(
                                &held,
                                x,
                                hh,
                                10f64.powi(i32::from(fallback_log10)),
                            ),
                            Scheme::Ark324 { accept_log10 } => {
                                self.ark(&ARK324, &held, x, hh, 10f64.powi(i32::from(accept_log10)))
                            }
                            Scheme::Ark436 => self.ark(&ARK436, &held, x, hh, 1e-6),
                            _ => x,
                        };
                    }
                    x
                }
            };
        }
        Ok(x)
    }

    /// The right-hand side at `(b, ω)` from one pair of tire evaluations.
    #[inline]
    fn eval(&self, held: &Held, b: &[f64; 6], w: [f64; 2]) -> Rates {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let s = [slip(c, w[0], k.u_wf), slip(c, w[1], k.u_wr)];
        let prepared = tire.prepare_pair(s, [0.0, 0.0], [held.f_zf, held.f_zr]);
        let [ff, fr] = tire.forces_prepared_pair(&prepared, [k.alpha_f, k.alpha_r]);
        let fb = body_rates(c, held, b, &k, &ff, &fr);
        let ws = blend_weight(b[3]);
        let fw = [
            wheel_rate(c, ws, w[0], k.u_wf, held.torque_f, ff.fx, 0.0).0,
            wheel_rate(c, ws, w[1], k.u_wr, held.torque_r, fr.fx, 0.0).0,
        ];
        (fb, fw)
    }

    /// The wheel block's diagonal `∂ω̇_i/∂ω_i` at `(b, ω)`, 1/s.
    #[inline]
    fn wheel_jacobian(&self, held: &Held, b: &[f64; 6], w: [f64; 2]) -> [f64; 2] {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let u = [k.u_wf, k.u_wr];
        let s = [slip(c, w[0], u[0]), slip(c, w[1], u[1])];
        let fs = tire.longitudinal_force_and_slope_pair(
            s,
            [k.alpha_f, k.alpha_r],
            [0.0, 0.0],
            [held.f_zf, held.f_zr],
        );
        let ws = blend_weight(b[3]);
        let torque = [held.torque_f, held.torque_r];
        [0, 1].map(|i| wheel_rate(c, ws, w[i], u[i], torque[i], fs[i].0, fs[i].1).1)
    }

    /// The wheel rows of `J̃`: the diagonal `∂ω̇_i/∂ω_i` (clamped to ≤ 0) and, when `coupled`,
    /// `∂ω̇_i/∂(x, y, φ, v, φ̇, β)` through the wheel-centre speed `u_i` (the slip angle's
    /// share and the blend weight's are left out).
    fn wheel_rows(&self, held: &Held, y: &[f64; 8], coupled: bool) -> ([f64; 2], [[f64; 6]; 2]) {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let b = body_of(y);
        let w = [y[6], y[7]];
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let u = [k.u_wf, k.u_wr];
        let s = [slip(c, w[0], u[0]), slip(c, w[1], u[1])];
        let fs = tire.longitudinal_force_and_slope_pair(
            s,
            [k.alpha_f, k.alpha_r],
            [0.0, 0.0],
            [held.f_zf, held.f_zr],
        );
        let ws = blend_weight(b[3]);
        let torque = [held.torque_f, held.torque_r];
        let diag = [0, 1].map(|i| {
            wheel_rate(c, ws, w[i], u[i], torque[i], fs[i].0, fs[i].1)
                .1
                .min(0.0)
        });
        let mut rows = [[0.0; 6]; 2];
        if coupled {
            let v = b[3];
            // ∂u/∂(v, φ̇, β) of each axle (0 where u is floored at 0).
            let du = [
                if u[0] > 0.0 {
                    [
                        k.cos_b * held.cos_d + k.sin_b * held.sin_d,
                        c.lf * held.sin_d,
                        -v * k.sin_b * held.cos_d + v * k.cos_b * held.sin_d,
                    ]
                } else {
                    [0.0; 3]
                },
                if u[1] > 0.0 {
                    [k.cos_b, 0.0, -v * k.sin_b]
                } else {
                    [0.0; 3]
                },
            ];
            for i in 0..2 {
                let denom = u[i].max(V_MIN);
                let ds_du = if u[i] > V_MIN {
                    c.r * w[i] / (denom * denom)
                } else {
                    0.0
                };
                let dyn_du = if w[i] >= 0.0 {
                    -c.r * c.inv_i_yw * fs[i].1 * ds_du
                } else {
                    0.0
                };
                let a = ws * dyn_du + (1.0 - ws) / (crate::WHEEL_RELAXATION * c.r);
                rows[i][3] = a * du[i][0];
                rows[i][4] = a * du[i][1];
                rows[i][5] = a * du[i][2];
            }
            if v > V_MIN {
                // Through the slip angles: ∂F_x/∂α by a forward difference (one more pair of
                // evaluations), ∂α/∂(v, φ̇, β) analytic.
                let eps = 1e-7;
                let fa = tire.longitudinal_force_and_slope_pair(
                    s,
                    [k.alpha_f + eps, k.alpha_r + eps],
                    [0.0, 0.0],
                    [held.f_zf, held.f_zr],
                );
                let (sb, cb) = (k.sin_b, k.cos_b);
                let d = v * cb;
                for (i, arm) in [(0, c.lf), (1, -c.lr)] {
                    if w[i] < 0.0 {
                        continue;
                    }
                    let n = v * sb + b[4] * arm;
                    let q = 1.0 / (n * n + d * d);
                    let da = [
                        (d * sb - n * cb) * q,
                        d * arm * q,
                        (d * v * cb + n * v * sb) * q,
                    ];
                    let dfx = (fa[i].0 - fs[i].0) / eps;
                    let a = -ws * c.r * c.inv_i_yw * dfx;
                    for (r, dai) in rows[i][3..].iter_mut().zip(da) {
                        *r += a * dai;
                    }
                }
            }
        }
        (diag, rows)
    }

    fn ros2(&self, held: &Held, y: [f64; 8], h: f64, coupled: bool) -> [f64; 8] {
        const GAMMA: f64 = 1.0 + core::f64::consts::FRAC_1_SQRT_2;
        let (j, rows) = self.wheel_rows(held, &y, coupled);
        let hg = GAMMA * h;
        let inv = j.map(|j| 1.0 / (1.0 - hg * j));
        let dot = |r: &[f64; 6], k: &[f64; 6]| r.iter().zip(k).map(|(a, b)| a * b).sum::<f64>();
        let b0 = body_of(&y);
        let w0 = [y[6], y[7]];
        let (f1b, f1w) = self.eval(held, &b0, w0);
        let k1w = [0, 1].map(|m| (f1w[m] + hg * dot(&rows[m], &f1b)) * inv[m]);
        let mut b2 = b0;
        for i in 0..6 {
            b2[i] += h * f1b[i];
        }
        let w2 = [w0[0] + h * k1w[0], w0[1] + h * k1w[1]];
        let (f2b, f2w) = self.eval(held, &b2, w2);
        let mut k2b = [0.0; 6];
        for i in 0..6 {
            k2b[i] = f2b[i] - 2.0 * f1b[i];
        }
        let mut out = y;
        for i in 0..6 {
            out[i] += 0.5 * h * (f1b[i] + f2b[i]);
        }
        for m in 0..2 {
            let k2 = (f2w[m] - 2.0 * k1w[m] + hg * dot(&rows[m], &k2b)) * inv[m];
            out[6 + m] = (w0[m] + h * (1.5 * k1w[m] + 0.5 * k2)).max(0.0);
        }
        out
    }

    fn ros34pw2(&self, held: &Held, y: [f64; 8], h: f64, coupled: bool) -> [f64; 8] {
        let t = &ROS34PW2;
        let (j, rows) = self.wheel_rows(held, &y, coupled);
        let hg = t.gamma * h;
        let inv = j.map(|j| 1.0 / (1.0 - hg * j));
        let mut k = [[0.0f64; 8]; 4];
        for i in 0..4 {
            let mut yi = y;
            for (jx, kj) in k.iter().enumerate().take(i) {
                let a = t.alpha[i][jx];
                if a != 0.0 {
                    for (v, d) in yi.iter_mut().zip(kj) {
                        *v += h * a * d;
                    }
                }
            }
            let (fb, fw) = self.eval(held, &body_of(&yi), [yi[6], yi[7]]);
            k[i][..6].copy_from_slice(&fb);
            // Σ γ_ij k_j (all eight components).
            let mut g = [0.0f64; 8];
            for (jx, kj) in k.iter().enumerate().take(i) {
                for (gv, d) in g.iter_mut().zip(kj) {
                    *gv += t.gamma_ij[i][jx] * d;
                }
            }
            for m in 0..2 {
                let mut r = fw[m] + h * j[m] * g[6 + m];
                for q in 0..6 {
                    r += h * rows[m][q] * g[q] + hg * rows[m][q] * fb[q];
                }
                k[i][6 + m] = r * inv[m];
            }
        }
        let mut out = y;
        for (bi, ki) in t.b.iter().zip(&k) {
            for (v, d) in out.iter_mut().zip(ki) {
                *v += h * bi * d;
            }
        }
        out[6] = out[6].max(0.0);
        out[7] = out[7].max(0.0);
        out
    }

    fn ros34pw2_full(&self, held: &Held, y: [f64; 8], h: f64) -> [f64; 8] {
        let t = &ROS34PW2;
        let f = |s: &[f64; 8]| {
            let (fb, fw) = self.eval(held, &body_of(s), [s[6], s[7]]);
            [fb[0], fb[1], fb[2], fb[3], fb[4], fb[5], fw[0], fw[1]]
        };
        let mut jac = [[0.0f64; 8]; 8];
        for q in 0..8 {
            let e = 1e-6 * y[q].abs().max(1.0);
            let (mut a, mut b) = (y, y);
            a[q] += e;
            b[q] -= e;
            let (fa, fb) = (f(&a), f(&b));
            for r in 0..8 {
                jac[r][q] = (fa[r] - fb[r]) / (2.0 * e);
            }
        }
        let mut w = [[0.0f64; 8]; 8];
        for r in 0..8 {
            for q in 0..8 {
                w[r][q] = f64::from(u8::from(r == q)) - t.gamma * h * jac[r][q];
            }
        }
        let solve = |rhs: [f64; 8]| gauss(w, rhs);
        let mut k = [[0.0f64; 8]; 4];
        for i in 0..4 {
            let mut yi = y;
            let mut g = [0.0f64; 8];
            for (jx, kj) in k.iter().enumerate().take(i) {
                for q in 0..8 {
                    yi[q] += h * t.alpha[i][jx] * kj[q];
                    g[q] += t.gamma_ij[i][jx] * kj[q];
                }
            }
            let mut r = f(&yi);
            for (row, rv) in jac.iter().zip(r.iter_mut()) {
                *rv += h * row.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>();
            }
            k[i] = solve(r);
        }
        let mut out = y;
        for (bi, ki) in t.b.iter().zip(&k) {
            for (v, d) in out.iter_mut().zip(ki) {
                *v += h * bi * d;
            }
        }
        out[6] = out[6].max(0.0);
        out[7] = out[7].max(0.0);
        out
    }

    /// Forces at `(b, ω)` (prepared at the slips), their slip derivatives (`∂F_x/∂s` exact,
    /// `∂F_y/∂s` by a central difference: a lab stand-in for a fused tire kernel) and the
    /// kinematics.
    fn eval_with_slopes(
        &self,
        held: &Held,
        b: &[f64; 6],
        w: [f64; 2],
    ) -> (Kinematics, [f64; 2], [TireForces; 2], [(f64, f64); 2]) {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let s = [slip(c, w[0], k.u_wf), slip(c, w[1], k.u_wr)];
        let load = [held.f_zf, held.f_zr];
        let alpha = [k.alpha_f, k.alpha_r];
        let prepared = tire.prepare_pair(s, [0.0, 0.0], load);
        let f = tire.forces_prepared_pair(&prepared, alpha);
        let fs = tire.longitudinal_force_and_slope_pair(s, alpha, [0.0, 0.0], load);
        if !self.fy_slope {
            return (k, s, f, [(fs[0].1, 0.0), (fs[1].1, 0.0)]);
        }
        let e = 1e-6;
        let fy = [0, 1].map(|i| {
            let a = tire.forces(s[i] + e, alpha[i], 0.0, load[i]).fy;
            let b = tire.forces(s[i] - e, alpha[i], 0.0, load[i]).fy;
            (a - b) / (2.0 * e)
        });
        (k, s, f, [(fs[0].1, fy[0]), (fs[1].1, fy[1])])
    }

    fn ark324_one_newton(&self, held: &Held, y: [f64; 8], h: f64, fallback: f64) -> [f64; 8] {
        let t = &ARK324;
        let c = &self.model.consts;
        let b0 = body_of(&y);
        let w0 = [y[6], y[7]];
        let mut fe = [[0.0f64; 6]; 4];
        let mut fi = [[0.0f64; 2]; 4];
        (fe[0], fi[0]) = self.eval(held, &b0, w0);
        let mut w_stage = w0;
        let hg = h * t.gamma;
        let k0 = kinematics(c, held, b0[3], b0[4], b0[5]);
        // The previous stage's slips (the predictor holds them).
        let mut s_prev = [slip(c, w0[0], k0.u_wf), slip(c, w0[1], k0.u_wr)];
        for i in 1..4 {
            let mut bi = b0;
            for (jx, fj) in fe.iter().enumerate().take(i) {
                for (v, d) in bi.iter_mut().zip(fj) {
                    *v += h * t.ae[i][jx] * d;
                }
            }
            let mut rhs = w0;
            for (jx, fj) in fi.iter().enumerate().take(i) {
                for m in 0..2 {
                    rhs[m] += h * t.ai[i][jx] * fj[m];
                }
            }
            let ki = kinematics(c, held, bi[3], bi[4], bi[5]);
            let pred = [
                ((1.0 - s_prev[0]) * ki.u_wf.max(V_MIN) / c.r).max(0.0),
                ((1.0 - s_prev[1]) * ki.u_wr.max(V_MIN) / c.r).max(0.0),
            ];
            let (k, _s, mut f, slopes) = self.eval_with_slopes(held, &bi, pred);
            let ws = blend_weight(bi[3]);
            let u = [k.u_wf, k.u_wr];
            let torque = [held.torque_f, held.torque_r];
            let mut ok = true;
            let mut next = pred;
            for m in 0..2 {
                let (rate, jac) = wheel_rate(c, ws, pred[m], u[m], torque[m], f[m].fx, slopes[m].0);
                let g = pred[m] - rhs[m] - hg * rate;
                let gp = 1.0 - hg * jac;
                let step = g / gp;
                next[m] = pred[m] - step;
                let scale = rhs[m].abs().max(u[m] / c.r).max(1.0);
                if gp < 1.0 || next[m] < 0.0 || step.abs() > fallback * scale {
                    ok = false;
                }
                // The forces at the new slip, to first order.
                let ds = -c.r * (next[m] - pred[m]) / u[m].max(V_MIN);
                f[m].fx += slopes[m].0 * ds;
                f[m].fy += slopes[m].1 * ds;
            }
            if ok {
                w_stage = next;
                fe[i] = body_rates(c, held, &bi, &k, &f[0], &f[1]);
            } else {
                bump(3);
                w_stage = self.implicit_wheels(held, &bi, rhs, pred, hg);
                fe[i] = self.eval(held, &bi, w_stage).0;
            }
            fi[i] = [(w_stage[0] - rhs[0]) / hg, (w_stage[1] - rhs[1]) / hg];
            s_prev = [slip(c, w_stage[0], k.u_wf), slip(c, w_stage[1], k.u_wr)];
        }
        let mut out = y;
        for (bi, fj) in t.b.iter().zip(&fe) {
            for (v, d) in out.iter_mut().zip(fj) {
                *v += h * bi * d;
            }
        }
        out[6] = w_stage[0];
        out[7] = w_stage[1];
        out
    }

    fn ark<const S: usize>(
        &self,
        t: &ArkTableau<S>,
        held: &Held,
        y: [f64; 8],
        h: f64,
        accept: f64,
    ) -> [f64; 8] {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let b0 = body_of(&y);
        let w0 = [y[6], y[7]];
        let mut fe = [[0.0f64; 6]; S];
        let mut fi = [[0.0f64; 2]; S];
        (fe[0], fi[0]) = self.eval(held, &b0, w0);
        let mut w_stage = w0;
        for i in 1..S {
            let mut bi = b0;
            for (jx, fj) in fe.iter().enumerate().take(i) {
                for (v, d) in bi.iter_mut().zip(fj) {
                    *v += h * t.ae[i][jx] * d;
                }
            }
            let mut rhs = w0;
            for (jx, fj) in fi.iter().enumerate().take(i) {
                for m in 0..2 {
                    rhs[m] += h * t.ai[i][jx] * fj[m];
                }
            }
            // ω = rhs + h γ ω̇(b_i, ω) for each wheel, with the body stage b_i held.
            let hg = h * t.gamma;
            let k = kinematics(c, held, bi[3], bi[4], bi[5]);
            let ws = blend_weight(bi[3]);
            let u = [k.u_wf, k.u_wr];
            let alpha = [k.alpha_f, k.alpha_r];
            let load = [held.f_zf, held.f_zr];
            let torque = [held.torque_f, held.torque_r];
            let rates = |om: [f64; 2]| {
                let s = [slip(c, om[0], u[0]), slip(c, om[1], u[1])];
                let fs = tire.longitudinal_force_and_slope_pair(s, alpha, [0.0, 0.0], load);
                [0, 1].map(|m| wheel_rate(c, ws, om[m], u[m], torque[m], fs[m].0, fs[m].1))
            };
            let at_zero = |m: usize| {
                let s = slip(c, 0.0, u[m]);
                let (f_x, slope) = tire.longitudinal_force_and_slope(s, alpha[m], 0.0, load[m]);
                wheel_rate(c, ws, 0.0, u[m], torque[m], f_x, slope).0
            };
            // Predictor: the previous stage's wheel rate held.
            let start = [
                (rhs[0] + hg * fi[i - 1][0]).max(0.0),
                (rhs[1] + hg * fi[i - 1][1]).max(0.0),
            ];
            w_stage = solve_wheels(
                rhs,
                start,
                hg,
                [u[0] / c.r, u[1] / c.r],
                accept,
                rates,
                at_zero,
            );
            fi[i] = [(w_stage[0] - rhs[0]) / hg, (w_stage[1] - rhs[1]) / hg];
            fe[i] = self.eval(held, &bi, w_stage).0;
        }
        let mut out = y;
        for (bi, fj) in t.b.iter().zip(&fe) {
            for (v, d) in out.iter_mut().zip(fj) {
                *v += h * bi * d;
            }
        }
        out[6] = w_stage[0];
        out[7] = w_stage[1];
        out
    }

    /// Solves `ω = c + hg ω̇(b, ω)` for both wheels with the body state `b` held.
    fn implicit_wheels(
        &self,
        held: &Held,
        b: &[f64; 6],
        c_w: [f64; 2],
        start: [f64; 2],
        hg: f64,
    ) -> [f64; 2] {
        let c = &self.model.consts;
        let tire = &self.model.params().tire;
        let k = kinematics(c, held, b[3], b[4], b[5]);
        let ws = blend_weight(b[3]);
        let u = [k.u_wf, k.u_wr];
        let alpha = [k.alpha_f, k.alpha_r];
        let load = [held.f_zf, held.f_zr];
        let torque = [held.torque_f, held.torque_r];
        let rates = |om: [f64; 2]| {
            let s = [slip(c, om[0], u[0]), slip(c, om[1], u[1])];
            let fs = tire.longitudinal_force_and_slope_pair(s, alpha, [0.0, 0.0], load);
            [0, 1].map(|m| wheel_rate(c, ws, om[m], u[m], torque[m], fs[m].0, fs[m].1))
        };
        let at_zero = |m: usize| {
            let s = slip(c, 0.0, u[m]);
            let (f_x, slope) = tire.longitudinal_force_and_slope(s, alpha[m], 0.0, load[m]);
            wheel_rate(c, ws, 0.0, u[m], torque[m], f_x, slope).0
        };
        solve_wheels(
            c_w,
            [start[0].max(0.0), start[1].max(0.0)],
            hg,
            [u[0] / c.r, u[1] / c.r],
            1e-6,
            rates,
            at_zero,
        )
    }

    /// One ARS(2,2,2) sub-step from `y` whose body rates are `f1`; the new state and its body
    /// rates.
    fn ars222(&self, held: &Held, y: [f64; 8], f1: [f64; 6], h: f64) -> ([f64; 8], [f64; 6]) {
        const GAMMA: f64 = 1.0 - core::f64::consts::FRAC_1_SQRT_2;
        const DELTA: f64 = 1.0 - 1.0 / (2.0 * GAMMA);
        let b0 = body_of(&y);
        let w0 = [y[6], y[7]];
        let hg = h * GAMMA;
        let mut b2 = b0;
        for i in 0..6 {
            b2[i] += hg * f1[i];
        }
        let w2 = self.implicit_wheels(held, &b2, w0, w0, hg);
        let fi2 = [(w2[0] - w0[0]) / hg, (w2[1] - w0[1]) / hg];
        let f2 = self.eval(held, &b2, w2).0;
        let mut b3 = b0;
        for i in 0..6 {
            b3[i] += h * (DELTA * f1[i] + (1.0 - DELTA) * f2[i]);
        }
        let c3 = [
            w0[0] + h * (1.0 - GAMMA) * fi2[0],
            w0[1] + h * (1.0 - GAMMA) * fi2[1],
        ];
        // Predictor: the stage-2 rate held.
        let start = [c3[0] + hg * fi2[0], c3[1] + hg * fi2[1]];
        let w3 = self.implicit_wheels(held, &b3, c3, start, hg);
        let f3 = self.eval(held, &b3, w3).0;
        ([b3[0], b3[1], b3[2], b3[3], b3[4], b3[5], w3[0], w3[1]], f3)
    }

    fn rk4_split(
        &self,
        held: &Held,
        y: [f64; 8],
        h: f64,
        max_pieces: u32,
        delta_t_ms: u32,
    ) -> [f64; 8] {
        let j = self.wheel_jacobian(held, &body_of(&y), [y[6], y[7]]);
        let rho_body = blend_weight(y[3]) * self.body_stiffness / y[3].abs().max(V_MIN);
        let rho = j[0].abs().max(j[1].abs()).max(rho_body);
        let n = pieces(rho * h / 2.0, max_pieces + 1);
        if n > max_pieces {
            // One sub-step of the current scheme (h is delta_t or the remainder).
            let ms = (h * 1000.0).round();
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let ms = (ms as u32).clamp(1, delta_t_ms);
            let Ok(schedule) = Schedule::with_delta_t(ms, ms) else {
                return y;
            };
            return self.model.motion(y, held, schedule);
        }
        let hh = h / f64::from(n);
        let f = |s: &[f64; 8]| {
            let (fb, fw) = self.eval(held, &body_of(s), [s[6], s[7]]);
            [fb[0], fb[1], fb[2], fb[3], fb[4], fb[5], fw[0], fw[1]]
        };
        let mut x = y;
        for _ in 0..n {
            let k1 = f(&x);
            let k2 = f(&axpy(&x, 0.5 * hh, &k1));
            let k3 = f(&axpy(&x, 0.5 * hh, &k2));
            let k4 = f(&axpy(&x, hh, &k3));
            for i in 0..8 {
                x[i] += hh / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
            x[6] = x[6].max(0.0);
            x[7] = x[7].max(0.0);
        }
        x
    }
}

/// Gaussian elimination with partial pivoting.
fn gauss(mut a: [[f64; 8]; 8], mut b: [f64; 8]) -> [f64; 8] {
    for col in 0..8 {
        let mut p = col;
        for r in col + 1..8 {
            if a[r][col].abs() > a[p][col].abs() {
                p = r;
            }
        }
        a.swap(col, p);
        b.swap(col, p);
        for r in col + 1..8 {
            let m = a[r][col] / a[col][col];
            for q in col..8 {
                a[r][q] -= m * a[col][q];
            }
            b[r] -= m * b[col];
        }
    }
    let mut x = [0.0f64; 8];
    for r in (0..8).rev() {
        let mut acc = b[r];
        for q in r + 1..8 {
            acc -= a[r][q] * x[q];
        }
        x[r] = acc / a[r][r];
    }
    x
}

fn axpy(x: &[f64; 8], a: f64, d: &[f64; 8]) -> [f64; 8] {
    let mut o = *x;
    for (v, di) in o.iter_mut().zip(d) {
        *v += a * di;
    }
    o
}

fn body_of(y: &[f64; 8]) -> [f64; 6] {
    [y[0], y[1], y[2], y[3], y[4], y[5]]
}

/// `ceil(x)`, at least 1 and at most `max`.
fn pieces(x: f64, max: u32) -> u32 {
    if x <= 1.0 {
        1
    } else if x >= f64::from(max) || x.is_nan() {
        max
    } else {
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        let n = x.ceil() as u32;
        n
    }
}

/// The body rates from the tire forces (the model's `body_with`, the same formulas).
fn body_rates(
    c: &Consts,
    h: &Held,
    b: &[f64; 6],
    k: &Kinematics,
    ff: &TireForces,
    fr: &TireForces,
) -> [f64; 6] {
    let [_, _, psi, v, psi_dot, _] = *b;
    let beta = b[5];
    let (sin_m, cos_m) = scalar::sin_cos(beta + psi);
    let (f_xf, f_yf, f_xr, f_yr) = (ff.fx, ff.fy, fr.fx, fr.fy);
    let sin_db = h.sin_d * k.cos_b - h.cos_d * k.sin_b;
    let cos_db = h.cos_d * k.cos_b + h.sin_d * k.sin_b;
    let d_v = c.inv_m * (-f_yf * sin_db + f_yr * k.sin_b + f_xr * k.cos_b + f_xf * cos_db);
    let dd_psi = c.inv_i_z * (f_yf * h.cos_d * c.lf - f_yr * c.lr + f_xf * h.sin_d * c.lf);
    let d_beta = if v > V_MIN {
        -psi_dot
            + 1.0 / (c.m * v) * (f_yf * cos_db + f_yr * k.cos_b - f_xr * k.sin_b + f_xf * sin_db)
    } else {
        0.0
    };
    let yaw_ks = v * h.cos_bk * h.tan_d / c.l;
    let dd_psi_ks = c.inv_l
        * (h.accel * k.cos_b * h.tan_d - v * k.sin_b * h.d_beta_ks * h.tan_d
            + v * k.cos_b * h.steer_rate / h.cos2_d);
    let w = blend_weight(v);
    let w_ks = 1.0 - w;
    [
        v * cos_m,
        v * sin_m,
        w * psi_dot + w_ks * yaw_ks,
        w * d_v + w_ks * h.accel,
        w * dd_psi + w_ks * dd_psi_ks,
        w * d_beta + w_ks * h.d_beta_ks,
    ]
}

/// Solves `ω_i = c_i + hγ ω̇_i(ω_i)` for both wheels on `ω ≥ 0` from `start`: the model's
/// bracketed Newton iteration (bisection where Newton would leave the bracket, the wheel held
/// at 0 where the residual there is not negative), with a Newton step accepted below `accept`
/// times the wheel-speed scale.
fn solve_wheels(
    c: [f64; 2],
    start: [f64; 2],
    hg: f64,
    rolling: [f64; 2],
    accept: f64,
    rates: impl Fn([f64; 2]) -> [(f64, f64); 2],
    rate_at_zero: impl Fn(usize) -> f64,
) -> [f64; 2] {
    let mut w = start;
    let mut lo = [0.0f64; 2];
    let mut lo_checked = [false; 2];
    let mut hi = [f64::INFINITY; 2];
    let mut done: [Option<f64>; 2] = [None, None];
    let scale = [0, 1].map(|i| c[i].abs().max(rolling[i]).max(1.0));
    for _ in 0..60 {
        if done[0].is_some() && done[1].is_some() {
            break;
        }
        let r = rates(w);
        for i in 0..2 {
            if done[i].is_some() {
                continue;
            }
            let (f, j) = r[i];
            let g = w[i] - c[i] - hg * f;
            if g > 0.0 {
                hi[i] = hi[i].min(w[i]);
            } else {
                lo[i] = lo[i].max(w[i]);
                lo_checked[i] = true;
            }
            let gp = 1.0 - hg * j;
            let newton = w[i] - g / gp;
            // Converged (checked before the bracket logic, which would reject a Newton step
            // that lands on the end of the bracket, as it does at an exact root).
            if gp > 0.0 && newton > 0.0 && (newton - w[i]).abs() <= accept * scale[i] {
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
                if -c[i] - hg * rate_at_zero(i) >= 0.0 {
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
    [0, 1].map(|i| done[i].unwrap_or(w[i].max(0.0)))
}

/// A Rosenbrock(-W) tableau in the Hairer–Wanner form: `(I − hγJ̃) k_i = f(y + h Σ α_ij k_j) +
/// h J̃ Σ γ_ij k_j`, `y₁ = y + h Σ b_i k_i`.
struct RosTableau {
    gamma: f64,
    alpha: [[f64; 4]; 4],
    gamma_ij: [[f64; 4]; 4],
    b: [f64; 4],
}

/// ROS34PW2 (Rang & Angermann 2005).
#[allow(clippy::unreadable_literal)]
const ROS34PW2: RosTableau = RosTableau {
    gamma: 4.3586652150845900e-01,
    alpha: [
        [0.0; 4],
        [8.7173304301691801e-01, 0.0, 0.0, 0.0],
        [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ],
    gamma_ij: [
        [0.0; 4],
        [-8.7173304301691801e-01, 0.0, 0.0, 0.0],
        [-9.0338057013044082e-01, 5.4180672388095326e-02, 0.0, 0.0],
        [
            2.4212380706095346e-01,
            -1.2232505839045147e+00,
            5.4526025533510214e-01,
            0.0,
        ],
    ],
    b: [
        2.4212380706095346e-01,
        -1.2232505839045147e+00,
        1.5452602553351020e+00,
        4.3586652150845900e-01,
    ],
};

/// An additive Runge–Kutta pair: explicit `ae`, implicit (ESDIRK) `ai` with diagonal `gamma`,
/// common weights `b`.
struct ArkTableau<const S: usize> {
    gamma: f64,
    ae: [[f64; S]; S],
    ai: [[f64; S]; S],
    b: [f64; S],
}

/// `ARK3(2)4L[2]SA` (Kennedy & Carpenter 2003).
#[allow(clippy::unreadable_literal)]
const ARK324: ArkTableau<4> = {
    let g = 1767732205903.0 / 4055673282236.0;
    let b = [
        1471266399579.0 / 7840856788654.0,
        -4482444167858.0 / 7529755066697.0,
        11266239266428.0 / 11593286722821.0,
        g,
    ];
    ArkTableau {
        gamma: g,
        ae: [
            [0.0; 4],
            [1767732205903.0 / 2027836641118.0, 0.0, 0.0, 0.0],
            [
                5535828885825.0 / 10492691773637.0,
                788022342437.0 / 10882634858940.0,
                0.0,
                0.0,
            ],
            [
                6485989280629.0 / 16251701735622.0,
                -4246266847089.0 / 9704473918619.0,
                10755448449292.0 / 10357097424841.0,
                0.0,
            ],
        ],
        ai: [
            [0.0; 4],
            [g, g, 0.0, 0.0],
            [
                2746238789719.0 / 10658868560708.0,
                -640167445237.0 / 6845629431997.0,
                g,
                0.0,
            ],
            b,
        ],
        b,
    }
};

/// `ARK4(3)6L[2]SA` (Kennedy & Carpenter 2003), as SUNDIALS ships it: order 4, the implicit part
/// L-stable with a stability function that stays positive on the whole negative axis.
#[allow(clippy::unreadable_literal)]
const ARK436: ArkTableau<6> = {
    let b = [
        82889.0 / 524892.0,
        0.0,
        15625.0 / 83664.0,
        69875.0 / 102672.0,
        -2260.0 / 8211.0,
        0.25,
    ];
    ArkTableau {
        gamma: 0.25,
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
        b,
    }
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{SingleTrackDriftParams, derivatives};

    /// The lab's evaluation is the model's right-hand side (to rounding: the prepared tire).
    #[test]
    fn eval_is_the_right_hand_side() {
        let p = SingleTrackDriftParams::bmw_320i();
        let lab = Lab::new(SingleTrackDrift::new(p).expect("model"));
        for (x, a, d) in [
            ([1.0, 2.0, 0.3, 12.0, 0.1, 0.02, 35.0, 35.5], 1.5, 0.08),
            ([0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.5, 1.2], 2.5, 0.0),
            ([0.0, 0.0, 5.0, 20.0, -0.2, -0.05, 50.0, 58.0], -4.0, -0.1),
        ] {
            let held = lab.model.held(a, d);
            let (fb, fw) = lab.eval(&held, &body_of(&x), [x[6], x[7]]);
            let want = derivatives(&p, &x, d, a, 0.0);
            for (i, got) in fb.iter().chain(&fw).enumerate() {
                assert!(
                    (got - want[i]).abs() <= 1e-10 * want[i].abs().max(1.0),
                    "{i}: {got} vs {}",
                    want[i]
                );
            }
        }
    }

    /// The tableaus' order conditions as W-methods / additive pairs, numerically: on a
    /// non-stiff nonlinear test problem with an arbitrary (wrong) matrix in place of the
    /// Jacobian, halving the step divides the error by 2^order.
    #[test]
    #[allow(clippy::items_after_statements)]
    fn tableaus_have_their_orders() {
        // y' = f(y), y = (u, v): u' = -v + 0.3 u v, v' = u - 0.2 v².
        let f = |y: [f64; 2]| [-y[1] + 0.3 * y[0] * y[1], y[0] - 0.2 * y[1] * y[1]];
        let j_tilde = [-3.0, -0.7]; // diagonal, unrelated to the true Jacobian
        let ros = |t: &RosTableau, y0: [f64; 2], h: f64, n: usize| {
            let mut y = y0;
            for _ in 0..n {
                let mut k = [[0.0f64; 2]; 4];
                for i in 0..4 {
                    let mut yi = y;
                    for jx in 0..i {
                        for m in 0..2 {
                            yi[m] += h * t.alpha[i][jx] * k[jx][m];
                        }
                    }
                    let fi = f(yi);
                    for m in 0..2 {
                        let mut g = 0.0;
                        for jx in 0..i {
                            g += t.gamma_ij[i][jx] * k[jx][m];
                        }
                        k[i][m] = (fi[m] + j_tilde[m] * h * g) / (1.0 - t.gamma * h * j_tilde[m]);
                    }
                }
                for i in 0..4 {
                    for m in 0..2 {
                        y[m] += h * t.b[i] * k[i][m];
                    }
                }
            }
            y
        };
        // ARK with u explicit and v implicit (solved by fixed-point iteration, tight).
        fn ark<const S: usize>(
            t: &ArkTableau<S>,
            f: impl Fn([f64; 2]) -> [f64; 2],
            y0: [f64; 2],
            h: f64,
            n: usize,
        ) -> [f64; 2] {
            let mut y = y0;
            for _ in 0..n {
                let mut fe = [0.0f64; S];
                let mut fi = [0.0f64; S];
                let f0 = f(y);
                (fe[0], fi[0]) = (f0[0], f0[1]);
                let mut st = y;
                for i in 1..S {
                    let mut u = y[0];
                    let mut r = y[1];
                    for jx in 0..i {
                        u += h * t.ae[i][jx] * fe[jx];
                        r += h * t.ai[i][jx] * fi[jx];
                    }
                    let mut v = st[1];
                    for _ in 0..200 {
                        v = r + h * t.gamma * f([u, v])[1];
                    }
                    st = [u, v];
                    let fs = f(st);
                    (fe[i], fi[i]) = (fs[0], fs[1]);
                }
                for i in 0..S {
                    y[0] += h * t.b[i] * fe[i];
                    y[1] += h * t.b[i] * fi[i];
                }
            }
            y
        }
        let exact = {
            // RK4 with a tiny step.
            let mut y = [1.0, 0.5];
            let hh = 1e-5;
            for _ in 0..100_000 {
                let k1 = f(y);
                let k2 = f([y[0] + 0.5 * hh * k1[0], y[1] + 0.5 * hh * k1[1]]);
                let k3 = f([y[0] + 0.5 * hh * k2[0], y[1] + 0.5 * hh * k2[1]]);
                let k4 = f([y[0] + hh * k3[0], y[1] + hh * k3[1]]);
                for m in 0..2 {
                    y[m] += hh / 6.0 * (k1[m] + 2.0 * k2[m] + 2.0 * k3[m] + k4[m]);
                }
            }
            y
        };
        let err = |y: [f64; 2]| (y[0] - exact[0]).hypot(y[1] - exact[1]);
        let r_ros =
            err(ros(&ROS34PW2, [1.0, 0.5], 0.02, 50)) / err(ros(&ROS34PW2, [1.0, 0.5], 0.01, 100));
        let r_ark = err(ark(&ARK324, f, [1.0, 0.5], 0.02, 50))
            / err(ark(&ARK324, f, [1.0, 0.5], 0.01, 100));
        let r_ark4 =
            err(ark(&ARK436, f, [1.0, 0.5], 0.04, 25)) / err(ark(&ARK436, f, [1.0, 0.5], 0.02, 50));
        assert!((6.5..10.0).contains(&r_ros), "ROS34PW2 ratio {r_ros}");
        assert!((6.5..10.0).contains(&r_ark), "ARK324 ratio {r_ark}");
        assert!((13.0..20.0).contains(&r_ark4), "ARK436 ratio {r_ark4}");
    }
}

#[cfg(test)]
mod jac_probe {
    use super::*;
    use crate::SingleTrackDriftParams;

    /// The wheel rows of `J̃` (coupled) are the right-hand side's derivatives (central
    /// differences), at a state with the diagonal below zero (no clamp).
    #[test]
    fn wheel_rows_are_the_jacobian() {
        let p = SingleTrackDriftParams::bmw_320i();
        let lab = Lab::new(SingleTrackDrift::new(p).expect("model"));
        let x = [
            1.0,
            2.0,
            0.3,
            12.0,
            0.1,
            0.02,
            12.0 / 0.344 * 1.002,
            12.0 / 0.344 * 0.999,
        ];
        let held = lab.model.held(1.5, 0.08);
        let (diag, rows) = lab.wheel_rows(&held, &x, true);
        let f = |y: [f64; 8]| lab.eval(&held, &body_of(&y), [y[6], y[7]]).1;
        for q in 0..8 {
            let e = 1e-6 * x[q].abs().max(1.0);
            let mut a = x;
            a[q] += e;
            let mut b = x;
            b[q] -= e;
            let (fa, fb) = (f(a), f(b));
            for m in 0..2 {
                let fd = (fa[m] - fb[m]) / (2.0 * e);
                let analytic = match q {
                    0..=5 => rows[m][q],
                    _ if q == 6 + m => diag[m],
                    _ => 0.0,
                };
                assert!(
                    (fd - analytic).abs() <= 1e-4 * fd.abs().max(1.0),
                    "wheel {m}, d/dx{q}: {fd} vs {analytic}"
                );
            }
        }
    }
}
