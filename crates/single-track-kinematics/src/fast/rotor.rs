//! The rotor sub-step of the kinematic model, per integrator ([`Kernel`] for [`Rk4`] and
//! [`Euler`]).

use kinetics2d_integrate::{Euler, Integrator, Rk4, Schedule};
use kinetics2d_math::{Rotor, sin_cos_small};

use crate::rhs::{HEADING, KinematicInput, SPEED, X, Y};

/// The largest stage increment of `φ + β` (rad) the RK4 rotor sub-step takes: below it the
/// double-angle formula of its last stage is accurate to about an ulp.
const ROTOR_MAX: f64 = 0.1;

/// The integrators with a rotor sub-step: the positions move along `(cos(φ+β), sin(φ+β))`, and
/// the stages of a sub-step differ from its start by `φ` increments of `v · (cos β tan δ / L) · c h`
/// (so the grip cap must be idle: [`KinematicInput::grip_idle`]; a capped sub-step takes the
/// reference sub-step).
/// Instead of a full `sin_cos` per stage, the sub-step carries the sine and cosine of `φ + β` as a
/// [`Rotor`] and advances it by angle addition with `sin_cos_small` of the increments (no
/// argument reduction), which is a third of the work and vectorizes. The results differ from
/// `sin_cos` of the rounded stage angle by about an ulp.
pub(crate) trait Kernel: Integrator {
    /// Whether [`Kernel::rotor_substep`] applies to a sub-step of `h` seconds from speed `v`
    /// (the increments are small; the caller also checks that no speed limit is reached).
    fn rotor_fits(v: f64, input: &KinematicInput, h: f64) -> bool;

    /// Whether [`Kernel::rotor_fits`] holds at every sub-step of `schedule` for speeds of at
    /// most `v_max` in magnitude (a bound with room for the rounding of the increments).
    fn rotor_fits_all(v_max: f64, input: &KinematicInput, schedule: Schedule) -> bool;

    /// One sub-step of `h` seconds without a speed limit inside it, advancing `rotor` from
    /// `φ + β` at the start to its value at the end (no clamp of the speed: [`super::substep`] clamps).
    /// The kernel both the scalar step and the batch lanes run.
    #[inline(always)]
    fn rotor_substep(x: &mut [f64; 4], rotor: &mut Rotor, input: &KinematicInput, h: f64) {
        let increments = Self::increments(x[SPEED], input, h);
        Self::apply(x, rotor, input, h, &increments);
    }

    /// The first half of [`Kernel::rotor_substep`]: the sines and cosines of the stage
    /// increments, which depend on the speed at the start of the sub-step only.
    fn increments(v: f64, input: &KinematicInput, h: f64) -> Increments;

    /// The second half of [`Kernel::rotor_substep`], given [`Kernel::increments`] of `x`'s
    /// speed: the position advance in the start's rotor frame, the heading advance, the speed
    /// ([`Kernel::next_speed`]) and the rotor's advance.
    #[inline(always)]
    fn apply(
        x: &mut [f64; 4],
        rotor: &mut Rotor,
        input: &KinematicInput,
        h: f64,
        inc: &Increments,
    ) {
        let r = *rotor;
        x[X] += r.cos * inc.along - r.sin * inc.across;
        x[Y] += r.sin * inc.along + r.cos * inc.across;
        x[HEADING] += inc.heading;
        x[SPEED] = Self::next_speed(x[SPEED], input, h);
        *rotor = r.rotated(inc.sin, inc.cos);
    }

    /// The speed after a sub-step of `h` from `v`: bit for bit the speed
    /// [`Kernel::rotor_substep`] leaves (the same operations).
    fn next_speed(v: f64, input: &KinematicInput, h: f64) -> f64;
}

/// What a rotor sub-step needs besides the rotor, all functions of the speed at its start:
/// the rotor's advance over the sub-step `(sin, cos)`, the heading advance, and the position
/// advance in the frame of the rotor at the start, `Δx = c·along − s·across`,
/// `Δy = s·along + c·across` for the rotor `(s, c)`.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Increments {
    pub(super) sin: f64,
    pub(super) cos: f64,
    pub(super) heading: f64,
    pub(super) along: f64,
    pub(super) across: f64,
}

impl Kernel for Rk4 {
    #[inline(always)]
    fn rotor_fits(v: f64, input: &KinematicInput, h: f64) -> bool {
        let half = 0.5 * h;
        let d2 = half * (v * input.yaw_per_speed);
        let d3 = half * ((v + half * input.accel) * input.yaw_per_speed);
        // The stage speeds lie between v and v + h a (linear): the grip cap idle at both.
        let stage_max = v.abs().max((v + h * input.accel).abs());
        (d2.abs() <= ROTOR_MAX) & (d3.abs() <= ROTOR_MAX) & input.grip_idle(stage_max)
    }

    #[inline]
    fn rotor_fits_all(v_max: f64, input: &KinematicInput, schedule: Schedule) -> bool {
        0.5 * schedule.max_h() * v_max * input.yaw_per_speed.abs() * (1.0 + 1e-12) <= ROTOR_MAX
            && input.grip_idle(v_max)
    }

    /// RK4 of `[x, y, φ, v]`. The speed is linear (`v̇ = a`), so the second and third stage
    /// share the speed `v₂ = v + a h/2` and the yaw rate `w₂ = v₂ κ` (κ the yaw rate per unit
    /// speed); their angle increments are `(h/2) w₁` and `(h/2) w₂`, and the fourth stage's,
    /// `h w₂`, is exactly twice the third's, so its sine and cosine are the double angle
    /// (`2 s c`, `1 − 2 s²`). In exact arithmetic `h w₂` is also the sub-step's heading advance,
    /// so the fourth stage's rotor is the next sub-step's. With stage `i`'s rotor the start's
    /// turned by `(sᵢ, cᵢ)`, RK4's position advance `h/6 Σ bᵢ vᵢ (cos, sin)ᵢ` is the start's
    /// rotor applied to `h/6 (Σ bᵢ vᵢ cᵢ, Σ bᵢ vᵢ sᵢ)` (weights 1, 2, 2, 1). The heading and the
    /// speed are updated in the order of operations of [`Rk4::step`].
    #[inline(always)]
    fn increments(v: f64, input: &KinematicInput, h: f64) -> Increments {
        let (a, yps) = (input.accel, input.yaw_per_speed);
        let half = 0.5 * h;
        let sixth = h / 6.0;
        let w1 = v * yps;
        let v2 = v + half * a;
        let w2 = v2 * yps;
        let v4 = v + h * a;
        let (s2, c2) = sin_cos_small(half * w1);
        let (s3, c3) = sin_cos_small(half * w2);
        let (s4, c4) = (2.0 * s3 * c3, 1.0 - 2.0 * s3 * s3);
        Increments {
            sin: s4,
            cos: c4,
            heading: sixth * (w1 + 2.0 * w2 + 2.0 * w2 + v4 * yps),
            along: sixth * (v + 2.0 * (v2 * c2) + 2.0 * (v2 * c3) + v4 * c4),
            across: sixth * (2.0 * (v2 * s2) + 2.0 * (v2 * s3) + v4 * s4),
        }
    }

    #[inline(always)]
    fn next_speed(v: f64, input: &KinematicInput, h: f64) -> f64 {
        let a = input.accel;
        v + h / 6.0 * (a + 2.0 * a + 2.0 * a + a)
    }
}

impl Kernel for Euler {
    #[inline(always)]
    fn rotor_fits(v: f64, input: &KinematicInput, h: f64) -> bool {
        Rotor::fits(h * (v * input.yaw_per_speed)) & input.grip_idle(v.abs())
    }

    #[inline]
    fn rotor_fits_all(v_max: f64, input: &KinematicInput, schedule: Schedule) -> bool {
        Rotor::fits(schedule.max_h() * v_max * input.yaw_per_speed.abs() * (1.0 + 1e-12))
            && input.grip_idle(v_max)
    }

    /// Forward Euler: the heading advance `h w` is the rotor's increment, the position advance
    /// `h v` along the start's rotor.
    #[inline(always)]
    fn increments(v: f64, input: &KinematicInput, h: f64) -> Increments {
        let heading = h * (v * input.yaw_per_speed);
        let (sin, cos) = sin_cos_small(heading);
        Increments {
            sin,
            cos,
            heading,
            along: h * v,
            across: 0.0,
        }
    }

    #[inline(always)]
    fn next_speed(v: f64, input: &KinematicInput, h: f64) -> f64 {
        v + h * input.accel
    }
}
