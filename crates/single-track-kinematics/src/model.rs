//! The kinematic single-track model: construction and `step` (verification: `verify.rs`).

use kinetics2d_integrate::{
    Euler, Integrator, Rk4, Schedule, SingleTrackBackend, crossing_time, linear_hull,
    never_crosses, rides_limit,
};
use kinetics2d_state::{
    Bounds, DVec2, ModelCore, PhysicsModel, RangeKind, RangeRule, Result, State, Step,
    VehicleAction, advance_frame, check_positive, clamp_opt, resolve_interval, wrap_to_two_pi,
};
use kinetics2d_verify::Tolerance;

use kinetics2d_math::{Rotor, sin_cos, sin_cos_small};

use crate::SingleTrackKinematicsParams;
use crate::rhs::{HEADING, KinematicInput, SPEED, X, Y, rhs};

/// The kinematic single-track (bicycle) model of Kong et al. 2015, reference point at the
/// geometry centre (docs/semantics.md §3).
///
/// ```
/// use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
/// use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
///
/// let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
///     steer_range: RangeSpec::Scalar(0.5),
///     speed_range: RangeSpec::Pair(0.0, 30.0),
///     ..SingleTrackKinematicsParams::tactics2d_defaults(1.4, 1.4)
/// })
/// .unwrap();
/// let step = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(1.0, 0.8), None).unwrap();
/// assert_eq!(step.action.steer, 0.5); // clipped
/// assert_eq!(step.state.frame, 100);
/// assert!((step.state.speed - 10.1).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrackKinematics {
    core: ModelCore<SingleTrackKinematicsParams>,
    tolerance: Tolerance,
    /// The largest `|cos β tan δ| / L` over the steering range, 1/m (for the heading bound).
    max_yaw_per_speed: f64,
}

impl SingleTrackKinematics {
    /// The same model with other verification tolerances (default: [`Tolerance::default`]).
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: Tolerance) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// The verification tolerances.
    #[must_use]
    pub fn tolerance(&self) -> Tolerance {
        self.tolerance
    }

    /// The largest yaw rate per unit speed `|cos β tan δ| / L` over the steering range, 1/m:
    /// at the largest `|δ|` (it increases with `|tan δ|`), `1/lr` without a range or with one
    /// reaching ±π/2.
    #[must_use]
    pub fn max_yaw_per_speed(&self) -> f64 {
        self.max_yaw_per_speed
    }

    /// The step's constants of an (already clipped) action.
    #[must_use]
    #[inline]
    pub fn input(&self, action: VehicleAction) -> KinematicInput {
        KinematicInput::new(
            self.params().lf,
            self.params().lr,
            action.accel,
            action.steer,
        )
    }

    fn integrate<I: Kernel>(&self, x: &mut [f64; 4], schedule: Schedule, input: KinematicInput) {
        let hold = input.with_accel(0.0);
        // An initial speed outside the range is clamped onto it first (not held there for the
        // first sub-step, as a crossing at t = 0 would).
        let speed_range = self.limits().speed;
        x[SPEED] = clamp_opt(speed_range, x[SPEED]);
        let mut rotor = Rotor::new(x[HEADING] + input.beta);
        if let Some(plain) = plain_input::<I>(x[SPEED], &input, schedule, speed_range) {
            plain_substeps::<I>(x, &mut rotor, &plain, schedule);
        } else {
            for (i, h) in schedule.into_iter().enumerate() {
                if Rotor::resyncs(i) && i > 0 {
                    rotor = Rotor::new(x[HEADING] + input.beta);
                }
                substep::<I>(x, &mut rotor, &input, &hold, h, speed_range);
            }
        }
    }
}

/// The sub-steps of a plain step ([`plain_input`]) for one agent, in runs of at most
/// [`Rotor::RESYNC`] sub-steps of one length ([`Schedule::chunks`]; the rotor re-evaluated
/// before sub-steps 16, 32, ... as [`Rotor::resyncs`] says): see [`plain_chunk`].
#[inline]
fn plain_substeps<I: Kernel>(
    x: &mut [f64; 4],
    rotor: &mut Rotor,
    input: &KinematicInput,
    schedule: Schedule,
) {
    for (first, h, m) in schedule.chunks(Rotor::RESYNC) {
        if first > 0 && Rotor::resyncs(first) {
            *rotor = Rotor::new(x[HEADING] + input.beta);
        }
        plain_chunk::<I>(x, rotor, input, h, m);
    }
}

/// `m ≤ Rotor::RESYNC` sub-steps of `h` seconds of a plain step: first the speeds at the
/// sub-steps' starts, then all the stage increments' sines and cosines (independent of each
/// other, so that loop vectorizes and they leave the rotor's dependency chain), then the rotor
/// and the positions. The same operations as [`Kernel::rotor_substep`] per sub-step, so the same bits.
// The chunk loops index several chunk arrays by the sub-step on purpose (one array per field,
// so that the increments loop vectorizes).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn plain_chunk<I: Kernel>(
    x: &mut [f64; 4],
    rotor: &mut Rotor,
    input: &KinematicInput,
    h: f64,
    m: usize,
) {
    let m = m.min(Rotor::RESYNC);
    let mut vs = [0.0; Rotor::RESYNC];
    let mut v = x[SPEED];
    for slot in &mut vs[..m] {
        *slot = v;
        v = I::next_speed(v, input, h);
    }
    // The increments, one array per field.
    let mut f = [[0.0; Rotor::RESYNC]; 5];
    for j in 0..m {
        let inc = I::increments(vs[j], input, h);
        [f[0][j], f[1][j], f[2][j], f[3][j], f[4][j]] =
            [inc.sin, inc.cos, inc.heading, inc.along, inc.across];
    }
    for j in 0..m {
        let inc = Increments {
            sin: f[0][j],
            cos: f[1][j],
            heading: f[2][j],
            along: f[3][j],
            across: f[4][j],
        };
        I::apply(x, rotor, input, h, &inc);
    }
}

/// Whether every sub-step of a step from speed `v` (already clamped onto the range) takes the
/// rotor path of [`substep`] with one input, proven once for the step, and that input:
/// - `input` itself when the hull of the linear speed ([`linear_hull`]) stays inside the range:
///   no sub-step reaches a limit and the clamp changes nothing;
/// - the held input (`a = 0`) when the speed sits exactly at an end of the range and the
///   acceleration pushes it out already within the shortest sub-step (a stopped vehicle that
///   brakes, one riding its top speed): every sub-step is then `substep`'s ride of the limit,
///   and the speed stays exactly at the limit.
///
/// The rotor must fit at every sub-step ([`Kernel::rotor_fits_all`]). Then the step runs the
/// kernel without the per-sub-step checks and gets the same bits.
#[inline]
pub(crate) fn plain_input<I: Kernel>(
    v: f64,
    input: &KinematicInput,
    schedule: Schedule,
    speed_range: Option<Bounds>,
) -> Option<KinematicInput> {
    let (lo, hi) = linear_hull(v, input.accel, schedule);
    if never_crosses(lo, hi, speed_range)
        && I::rotor_fits_all(lo.abs().max(hi.abs()), input, schedule)
    {
        return Some(*input);
    }
    let hold = input.with_accel(0.0);
    (rides_limit(v, input.accel, schedule, speed_range)
        && I::rotor_fits_all(v.abs(), &hold, schedule))
    .then_some(hold)
}

/// The largest stage increment of `φ + β` (rad) the RK4 rotor sub-step takes: below it the
/// double-angle formula of its last stage is accurate to about an ulp.
pub(crate) const ROTOR_MAX: f64 = 0.1;

/// The integrators with a rotor sub-step: the positions move along `(cos(φ+β), sin(φ+β))`, and
/// the stages of a sub-step differ from its start by `φ` increments of `v · (cos β tan δ / L) · c h`.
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
    /// `φ + β` at the start to its value at the end (no clamp of the speed: [`substep`] clamps).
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
    sin: f64,
    cos: f64,
    heading: f64,
    along: f64,
    across: f64,
}

impl Kernel for Rk4 {
    #[inline(always)]
    fn rotor_fits(v: f64, input: &KinematicInput, h: f64) -> bool {
        let half = 0.5 * h;
        let d2 = half * (v * input.yaw_per_speed);
        let d3 = half * ((v + half * input.accel) * input.yaw_per_speed);
        (d2.abs() <= ROTOR_MAX) & (d3.abs() <= ROTOR_MAX)
    }

    #[inline]
    fn rotor_fits_all(v_max: f64, input: &KinematicInput, schedule: Schedule) -> bool {
        0.5 * schedule.max_h() * v_max * input.yaw_per_speed.abs() * (1.0 + 1e-12) <= ROTOR_MAX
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
        Rotor::fits(h * (v * input.yaw_per_speed))
    }

    #[inline]
    fn rotor_fits_all(v_max: f64, input: &KinematicInput, schedule: Schedule) -> bool {
        Rotor::fits(schedule.max_h() * v_max * input.yaw_per_speed.abs() * (1.0 + 1e-12))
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

/// One sub-step of `h` seconds: the rotor sub-step where it applies (also when the speed rides a
/// limit for the whole sub-step, with `hold`), otherwise the integrator's step with a full
/// `sin_cos` per stage, a speed limit reached inside the sub-step included
/// (integrate to the crossing, set the speed to the limit and ride it with `hold`, the input
/// with `a = 0`), after which the rotor is re-evaluated. The function the scalar step calls for
/// every sub-step and the batch for its lanes that are not on the rotor path.
#[inline]
pub(crate) fn substep<I: Kernel>(
    x: &mut [f64; 4],
    rotor: &mut Rotor,
    input: &KinematicInput,
    hold: &KinematicInput,
    h: f64,
    speed_range: Option<Bounds>,
) {
    let crossing = speed_range.and_then(|b| crossing_time(x[SPEED], input.accel, h, b));
    match crossing {
        None if I::rotor_fits(x[SPEED], input, h) => {
            I::rotor_substep(x, rotor, input, h);
            x[SPEED] = clamp_opt(speed_range, x[SPEED]);
            return;
        }
        // Riding the limit for the whole sub-step.
        Some((t, limit)) if t == 0.0 && I::rotor_fits(limit, hold, h) => {
            x[SPEED] = limit;
            I::rotor_substep(x, rotor, hold, h);
            x[SPEED] = clamp_opt(speed_range, x[SPEED]);
            return;
        }
        None => *x = I::step(|s: &[f64; 4]| rhs(s, input), x, h),
        Some((t, limit)) => {
            // The speed reaches a limit after `t`: integrate to there, then ride it.
            if t > 0.0 {
                *x = I::step(|s: &[f64; 4]| rhs(s, input), x, t);
            }
            x[SPEED] = limit;
            let rest = h - t;
            if rest > 0.0 {
                *x = I::step(|s: &[f64; 4]| rhs(s, hold), x, rest);
            }
        }
    }
    x[SPEED] = clamp_opt(speed_range, x[SPEED]);
    *rotor = Rotor::new(x[HEADING] + input.beta);
}

impl PhysicsModel for SingleTrackKinematics {
    type Action = VehicleAction;
    type Params = SingleTrackKinematicsParams;

    const NAME: &'static str = "single_track_kinematics";

    /// # Errors
    /// [`Error::NotPositive`] / [`Error::NonFinite`] for `lf`, `lr`; [`Error::NonFinite`] for a
    /// range end; [`Error::InvalidMilliseconds`] for an interval of 0; with
    /// [`RangeRule::Strict`] [`Error::InvalidRange`].
    ///
    /// [`Error::NotPositive`]: kinetics2d_state::Error::NotPositive
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::InvalidRange`]: kinetics2d_state::Error::InvalidRange
    fn build(params: SingleTrackKinematicsParams, rule: RangeRule) -> Result<Self> {
        check_positive("lf", params.lf)?;
        check_positive("lr", params.lr)?;
        let ranges = [params.steer_range, params.speed_range, params.accel_range];
        let core = ModelCore::new(
            params,
            (RangeKind::Symmetric, rule),
            ranges,
            params.interval,
            params.delta_t,
        )?;
        Ok(Self {
            max_yaw_per_speed: crate::verify::max_yaw_per_speed(
                params.lf,
                params.lr,
                core.limits().steer,
            ),
            core,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<SingleTrackKinematicsParams> {
        &self.core
    }

    fn step(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        use kinetics2d_state::Action as _;
        state.validate()?;
        action.validate()?;
        let interval = resolve_interval(interval, self.interval())?;
        let frame = advance_frame(state.frame, interval)?;
        let schedule = Schedule::with_delta_t(interval, self.delta_t())?;
        let action = self.limits().clip(action);
        let input = self.input(action);

        let mut x = [state.x(), state.y(), state.heading, state.speed];
        match self.params().backend {
            SingleTrackBackend::Euler => self.integrate::<Euler>(&mut x, schedule, input),
            SingleTrackBackend::Rk4 => self.integrate::<Rk4>(&mut x, schedule, input),
        }

        let v = x[SPEED];
        let (sin_m, cos_m) = sin_cos(x[HEADING] + input.beta);
        let (sin_h, cos_h) = sin_cos(x[HEADING]);
        let out = State {
            frame,
            position: DVec2::new(x[X], x[Y]),
            heading: wrap_to_two_pi(x[HEADING]),
            velocity: DVec2::new(v * cos_m, v * sin_m),
            speed: v,
            accel: action.accel,
            acceleration: DVec2::new(action.accel * cos_h, action.accel * sin_h),
            yaw_rate: Some(v * input.yaw_per_speed),
            slip_angle: Some(input.beta),
            omega_front: None,
            omega_rear: None,
        };
        Ok(Step {
            state: out.validate_output()?,
            action,
        })
    }
}
