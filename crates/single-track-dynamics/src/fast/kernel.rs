//! The kernel of the fast regime (every stage speed at or above
//! [`DynamicInput::fast_speed`], so the right-hand side is `CommonRoad` ST and one piece per
//! sub-step): the sub-step split into its core `(φ, v, φ̇, β)`, which does not depend on the
//! position, and the position advance along `φ + β`, which uses a [`Rotor`] instead of a full
//! `sin_cos` per stage.
//!
//! - **Core**: [`st_rates`], the function [`dynamic_rhs`](crate::dynamic_rhs) calls, with the
//!   reciprocal speeds of the stages (`1/v`, `1/(v + a h/2)`, `1/(v + a h)`: three divisions
//!   per RK4 sub-step instead of twelve). It also returns the stage increments of the angle
//!   `θ = φ + β` and its advance over the sub-step ([`Path`]).
//! - **Positions**: stage `i` moves along the rotor of the start turned by the increment
//!   `dᵢ`, so RK4's position advance `h/6 Σ bᵢ vᵢ (cos, sin)(θ + dᵢ)` is the start's rotor
//!   applied to `h/6 (Σ bᵢ vᵢ cos dᵢ, Σ bᵢ vᵢ sin dᵢ)`; the increments' sines and cosines are
//!   [`sin_cos_small`] (no reduction) where every |dᵢ| ≤ [`SMALL_ANGLE_MAX`]
//!   ([`Kernel::fits`]), and a full `sin_cos` of each stage angle otherwise
//!   ([`Kernel::positions_full`], which also re-evaluates the rotor).
//!
//! The scalar step and the batch lanes call these same functions, so both give the same bits.

use kinetics2d_integrate::{Euler, Integrator, Rk4};
use kinetics2d_math::{Rotor, SMALL_ANGLE_MAX, sin_cos, sin_cos_small};

use crate::rhs::{DynamicInput, StCoefficients, st_rates};

/// The core of the state in the fast kernel: `[φ, v, φ̇, β]` (heading, speed, yaw rate, slip
/// angle).
pub(crate) type Core = [f64; 4];

/// What the position advance of a sub-step needs from its core: the angle `θ = φ + β` at the
/// start, the stage speeds, the stage increments of `θ` and its advance over the sub-step.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Path {
    /// `φ + β` at the start of the sub-step, rad.
    pub theta: f64,
    /// The stage speeds `v`, `v + a h/2`, `v + a h` (Euler: `v` only), m/s.
    pub speeds: [f64; 3],
    /// The increments of `θ` at the second, third and fourth stage, and its advance over the
    /// sub-step (Euler: the advance only, in the last slot), rad.
    pub d: [f64; 4],
    /// The sub-step, s.
    pub h: f64,
}

/// A sub-step's position advance in the frame of the rotor `(s, c)` at its start,
/// `Δx = c·along − s·across`, `Δy = s·along + c·across`, and the rotor's advance `(sin, cos)`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct Increments {
    /// Position advance along the start's rotor, m.
    pub along: f64,
    /// Position advance across the start's rotor (to its left), m.
    pub across: f64,
    /// sin of the rotor's advance.
    pub sin: f64,
    /// cos of the rotor's advance.
    pub cos: f64,
}

/// The second half of [`Kernel::positions_small`]: the position and rotor advance.
#[inline(always)]
pub(crate) fn advance_positions(xy: &mut [f64; 2], rotor: &mut Rotor, inc: &Increments) {
    let r = *rotor;
    xy[0] += r.cos * inc.along - r.sin * inc.across;
    xy[1] += r.sin * inc.along + r.cos * inc.across;
    *rotor = r.rotated(inc.sin, inc.cos);
}

/// What the fast kernel needs of a step's [`DynamicInput`]: the acceleration and ST's
/// coefficients (the batch keeps one column per field, [`FastInput::to_array`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct FastInput {
    /// Longitudinal acceleration, m/s².
    pub accel: f64,
    /// ST's coefficients.
    pub st: StCoefficients,
}

/// The number of fields of [`FastInput`].
pub(crate) const FAST_FIELDS: usize = 8;

impl FastInput {
    /// The fast kernel's part of `input`.
    #[inline(always)]
    pub(crate) fn new(input: &DynamicInput) -> Self {
        Self {
            accel: input.accel,
            st: input.st,
        }
    }

    /// The fields as an array (the batch keeps one column per field).
    #[inline(always)]
    pub(crate) fn to_array(self) -> [f64; FAST_FIELDS] {
        let c = self.st;
        [
            self.accel,
            c.mu_m_iz,
            c.front_steer,
            c.cross,
            c.yaw_damping,
            c.mu,
            c.front_force,
            c.slip_damping,
        ]
    }

    /// The inverse of `to_array`.
    #[inline(always)]
    pub(crate) fn from_array(a: [f64; FAST_FIELDS]) -> Self {
        let st = StCoefficients {
            mu_m_iz: a[1],
            front_steer: a[2],
            cross: a[3],
            yaw_damping: a[4],
            mu: a[5],
            front_force: a[6],
            slip_damping: a[7],
        };
        Self { accel: a[0], st }
    }
}

/// ST's yaw acceleration and slip-angle rate at the reciprocal speed `inv = 1/v`: [`st_rates`]
/// with `x / v` computed as `x · inv`.
#[inline(always)]
pub(crate) fn rates(input: &FastInput, inv: f64, yaw_rate: f64, beta: f64) -> (f64, f64) {
    st_rates(&input.st, |x| x * inv, yaw_rate, beta)
}

/// The stage speeds of an RK4 sub-step of `h` from `v` under `accel` and their reciprocals:
/// `(v + a h/2, v + a h, 1/v, 1/(v + a h/2), 1/(v + a h))`.
#[inline(always)]
pub(crate) fn rk4_speeds(v: f64, accel: f64, h: f64) -> (f64, f64, f64, f64, f64) {
    let v2 = v + 0.5 * h * accel;
    let v4 = v + h * accel;
    (v2, v4, 1.0 / v, 1.0 / v2, 1.0 / v4)
}

/// An RK4 stage point of the yaw rate and slip angle: `(r + c ṙ, β + c β̇)`.
#[inline(always)]
pub(crate) fn stage_point(r: f64, b: f64, c: f64, yaw_acc: f64, slip_rate: f64) -> (f64, f64) {
    (r + c * yaw_acc, b + c * slip_rate)
}

/// The end of an RK4 sub-step of the core: the weighted sum of the stages (yaw rates `rs`, yaw
/// accelerations `ra`, slip rates `sr`; speeds `v, v + a h/2, v + a h`) in the order of
/// operations of [`Rk4::step`], and the sub-step's [`Path`].
#[inline(always)]
pub(crate) fn rk4_finish(
    c: &mut Core,
    accel: f64,
    h: f64,
    speeds: [f64; 3],
    rs: [f64; 4],
    ra: [f64; 4],
    sr: [f64; 4],
) -> Path {
    let (half, sixth) = (0.5 * h, h / 6.0);
    let a = accel;
    let [phi, v, r, b] = *c;
    let [_, r2, r3, r4] = rs;
    *c = [
        phi + sixth * (r + 2.0 * r2 + 2.0 * r3 + r4),
        v + sixth * (a + 2.0 * a + 2.0 * a + a),
        r + sixth * (ra[0] + 2.0 * ra[1] + 2.0 * ra[2] + ra[3]),
        b + sixth * (sr[0] + 2.0 * sr[1] + 2.0 * sr[2] + sr[3]),
    ];
    let (w1, w2, w3, w4) = (r + sr[0], r2 + sr[1], r3 + sr[2], r4 + sr[3]);
    Path {
        theta: phi + b,
        speeds,
        d: [
            half * w1,
            half * w2,
            h * w3,
            sixth * (w1 + 2.0 * w2 + 2.0 * w3 + w4),
        ],
        h,
    }
}

/// The integrators' fast-regime kernels.
pub(crate) trait Kernel: Integrator {
    /// Whether the batch runs this integrator's fast sub-step stage by stage across the lanes
    /// (RK4) rather than one lane after the other.
    const STAGE_LANES: bool;

    /// Advances the core by one sub-step of `h` seconds and returns its [`Path`].
    fn core(c: &mut Core, input: &FastInput, h: f64) -> Path;

    /// Whether every increment of `path` is small enough for [`Kernel::positions_small`].
    fn fits(path: &Path) -> bool;

    /// The position advance and the rotor's with [`sin_cos_small`] of the increments (valid
    /// where [`Kernel::fits`]; branch-free): [`advance_positions`] of [`Kernel::increments`].
    #[inline(always)]
    fn positions_small(xy: &mut [f64; 2], rotor: &mut Rotor, path: &Path) {
        advance_positions(xy, rotor, &Self::increments(path));
    }

    /// The first half of [`Kernel::positions_small`]: the increments' sines and cosines
    /// combined into the position advance in the start's rotor frame and the rotor's advance,
    /// which depend on the path only.
    fn increments(path: &Path) -> Increments;

    /// The position advance with a full `sin_cos` of every stage angle, for any increments;
    /// the rotor is then re-evaluated at the advanced core's `φ + β` (`theta_end`).
    fn positions_full(xy: &mut [f64; 2], rotor: &mut Rotor, path: &Path, theta_end: f64);

    /// One fast sub-step: the core, then the positions ([`Kernel::positions_small`] where the
    /// increments fit, else [`Kernel::positions_full`]).
    #[inline(always)]
    fn substep(c: &mut Core, xy: &mut [f64; 2], rotor: &mut Rotor, input: &FastInput, h: f64) {
        let path = Self::core(c, input, h);
        if Self::fits(&path) {
            Self::positions_small(xy, rotor, &path);
        } else {
            Self::positions_full(xy, rotor, &path, c[0] + c[3]);
        }
    }
}

impl Kernel for Rk4 {
    const STAGE_LANES: bool = true;

    /// RK4 of the core in the order of operations of [`Rk4::step`]; the speed is linear, so the
    /// second and third stage share `v + a h/2`. Written with [`rk4_speeds`], [`rates`],
    /// [`stage_point`] and [`rk4_finish`], which the batch calls stage by stage across its lanes.
    #[inline(always)]
    fn core(c: &mut Core, input: &FastInput, h: f64) -> Path {
        let half = 0.5 * h;
        let [_, v, r, b] = *c;
        let (v2, v4, i1, i2, i4) = rk4_speeds(v, input.accel, h);
        let (ra1, sr1) = rates(input, i1, r, b);
        let (r2, b2) = stage_point(r, b, half, ra1, sr1);
        let (ra2, sr2) = rates(input, i2, r2, b2);
        let (r3, b3) = stage_point(r, b, half, ra2, sr2);
        let (ra3, sr3) = rates(input, i2, r3, b3);
        let (r4, b4) = stage_point(r, b, h, ra3, sr3);
        let (ra4, sr4) = rates(input, i4, r4, b4);
        rk4_finish(
            c,
            input.accel,
            h,
            [v, v2, v4],
            [r, r2, r3, r4],
            [ra1, ra2, ra3, ra4],
            [sr1, sr2, sr3, sr4],
        )
    }

    #[inline(always)]
    fn fits(path: &Path) -> bool {
        let [d2, d3, d4, dt] = path.d;
        (d2.abs() <= SMALL_ANGLE_MAX)
            & (d3.abs() <= SMALL_ANGLE_MAX)
            & (d4.abs() <= SMALL_ANGLE_MAX)
            & (dt.abs() <= SMALL_ANGLE_MAX)
    }

    #[inline(always)]
    fn increments(path: &Path) -> Increments {
        let [v, v2, v4] = path.speeds;
        let (s2, c2) = sin_cos_small(path.d[0]);
        let (s3, c3) = sin_cos_small(path.d[1]);
        let (s4, c4) = sin_cos_small(path.d[2]);
        let (sin, cos) = sin_cos_small(path.d[3]);
        let sixth = path.h / 6.0;
        Increments {
            along: sixth * (v + 2.0 * (v2 * c2) + 2.0 * (v2 * c3) + v4 * c4),
            across: sixth * (2.0 * (v2 * s2) + 2.0 * (v2 * s3) + v4 * s4),
            sin,
            cos,
        }
    }

    #[inline]
    fn positions_full(xy: &mut [f64; 2], rotor: &mut Rotor, path: &Path, theta_end: f64) {
        let [v, v2, v4] = path.speeds;
        let (s1, c1) = sin_cos(path.theta);
        let (s2, c2) = sin_cos(path.theta + path.d[0]);
        let (s3, c3) = sin_cos(path.theta + path.d[1]);
        let (s4, c4) = sin_cos(path.theta + path.d[2]);
        let sixth = path.h / 6.0;
        xy[0] += sixth * (v * c1 + 2.0 * (v2 * c2) + 2.0 * (v2 * c3) + v4 * c4);
        xy[1] += sixth * (v * s1 + 2.0 * (v2 * s2) + 2.0 * (v2 * s3) + v4 * s4);
        *rotor = Rotor::new(theta_end);
    }
}

impl Kernel for Euler {
    const STAGE_LANES: bool = false;

    /// Forward Euler of the core.
    #[inline(always)]
    fn core(c: &mut Core, input: &FastInput, h: f64) -> Path {
        let [phi, v, r, b] = *c;
        let (ra, sr) = rates(input, 1.0 / v, r, b);
        *c = [phi + h * r, v + h * input.accel, r + h * ra, b + h * sr];
        Path {
            theta: phi + b,
            speeds: [v, v, v],
            d: [0.0, 0.0, 0.0, h * (r + sr)],
            h,
        }
    }

    #[inline(always)]
    fn fits(path: &Path) -> bool {
        path.d[3].abs() <= SMALL_ANGLE_MAX
    }

    /// The position advance `h v` along the start's rotor.
    #[inline(always)]
    fn increments(path: &Path) -> Increments {
        let (sin, cos) = sin_cos_small(path.d[3]);
        Increments {
            along: path.h * path.speeds[0],
            across: 0.0,
            sin,
            cos,
        }
    }

    #[inline]
    fn positions_full(xy: &mut [f64; 2], rotor: &mut Rotor, path: &Path, theta_end: f64) {
        let (v, h) = (path.speeds[0], path.h);
        let (s, c) = sin_cos(path.theta);
        xy[0] += h * (v * c);
        xy[1] += h * (v * s);
        *rotor = Rotor::new(theta_end);
    }
}
