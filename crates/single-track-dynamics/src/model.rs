//! The dynamic single-track model: construction and `step` with stiffness-aware sub-stepping
//! (verification: `verify.rs`).

use kinetics2d_integrate::{
    Euler, Integrator, Rk4, Schedule, SingleTrackBackend, crossing_time, linear_hull,
    never_crosses, rides_limit,
};
use kinetics2d_state::{
    Bounds, DVec2, ModelCore, PhysicsModel, RangeKind, RangeRule, Result, State, Step,
    VehicleAction, advance_frame, check_non_negative, check_positive, clamp_opt, resolve_interval,
    wrap_to_two_pi,
};

use kinetics2d_verify::Tolerance;

use crate::SingleTrackDynamicsParams;
use kinetics2d_math::{Rotor, sin_cos};

use crate::fast::{FastInput, Increments, Kernel, Path, advance_positions};

use crate::rhs::{DynamicInput, HEADING, SLIP, SPEED, X, Y, YAW_RATE, dynamic_rhs, rhs};

/// A sub-step is split into `k` equal pieces when the spectral radius ρ of the Jacobian times
/// the sub-step exceeds this (`k = ⌈ρ h / MAX_RHO_H⌉`). RK4 is stable up to ρ h ≈ 2.8 on the
/// negative real axis; 1 keeps the low-speed transient accurate as well.
pub const MAX_RHO_H: f64 = 1.0;

/// The most pieces a sub-step is split into (reached only by unphysical parameters, e.g. a
/// yaw inertia of a few kg·m²).
pub const MAX_PIECES: u32 = 1024;

/// The dynamic single-track model (`CommonRoad` ST, chapter 7) with load transfer, blended
/// continuously into the kinematic model at low speed and when reversing (docs/semantics.md §4).
///
/// The state carries the yaw rate and the slip angle from step to step; a state without them
/// starts from the kinematic values `β = atan(lr/L · tan δ)`, `φ̇ = v cos β tan δ / L`.
///
/// ```
/// use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
/// use kinetics2d_state::{PhysicsModel, State, VehicleAction};
///
/// let model = SingleTrackDynamics::new(SingleTrackDynamicsParams::bmw_320i()).unwrap();
/// let mut state = State::new(0, 0.0, 0.0, 0.0, 15.0);
/// for _ in 0..20 {
///     state = model.step(&state, VehicleAction::new(0.0, 0.05), None).unwrap().state;
/// }
/// assert!(state.yaw_rate.unwrap() > 0.0 && state.slip_angle.is_some());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingleTrackDynamics {
    core: ModelCore<SingleTrackDynamicsParams>,
    tolerance: Tolerance,
}

impl SingleTrackDynamics {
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

    /// The step constants of `action` (already clipped).
    #[must_use]
    pub fn input(&self, action: VehicleAction) -> DynamicInput {
        DynamicInput::new(self.params(), action.accel, action.steer)
    }

    /// Into how many equal pieces a sub-step of `h` seconds from speed `v` is split
    /// (1 wherever the system is not stiff, so that the model is plain RK4 per sub-step there).
    #[must_use]
    pub fn pieces(input: &DynamicInput, v: f64, h: f64) -> u32 {
        let v_end = v + input.accel * h;
        let rho = input
            .spectral_radius(v)
            .max(input.spectral_radius(v_end))
            .max(input.spectral_radius(0.5 * (v + v_end)));
        let ratio = rho * h / MAX_RHO_H;
        // A non-finite estimate comes from input magnitudes that overflow anyway (the step then
        // returns `Error::Overflow`): do not spend MAX_PIECES on it.
        if ratio <= 1.0 || !ratio.is_finite() {
            1
        } else if ratio >= f64::from(MAX_PIECES) {
            MAX_PIECES
        } else {
            // 1 < ratio < MAX_PIECES, so the ceiling fits in u32.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = ratio.ceil() as u32;
            k
        }
    }

    fn integrate<I: Kernel>(&self, x: &mut [f64; 6], schedule: Schedule, input: &DynamicInput) {
        let mut hold: Option<Held> = None;
        let v_fast = input.fast_speed(schedule.max_h());
        // An initial speed outside the range is clamped onto it first (not held there for the
        // first sub-step, as a crossing at t = 0 would).
        let speed_range = self.limits().speed;
        x[SPEED] = clamp_opt(speed_range, x[SPEED]);
        let mut rotor = Rotor::new(x[HEADING] + x[SLIP]);
        if let Some(plain) = plain_input(
            self.params(),
            x[SPEED],
            input,
            schedule,
            v_fast,
            speed_range,
            &mut hold,
        ) {
            plain_substeps::<I>(x, &mut rotor, &FastInput::new(&plain), schedule);
            return;
        }
        for (i, h) in schedule.into_iter().enumerate() {
            if Rotor::resyncs(i) && i > 0 {
                rotor = Rotor::new(x[HEADING] + x[SLIP]);
            }
            substep::<I>(
                self.params(),
                speed_range,
                x,
                &mut rotor,
                input,
                &mut hold,
                v_fast,
                schedule.max_h(),
                h,
            );
        }
    }
}

/// The sub-steps of a plain step ([`plain_input`]) for one agent, in runs of at most
/// [`Rotor::RESYNC`] sub-steps of one length ([`Schedule::chunks`]; the rotor re-evaluated
/// before sub-steps 16, 32, ... as [`Rotor::resyncs`] says): see [`plain_chunk`].
#[inline]
fn plain_substeps<I: Kernel>(
    x: &mut [f64; 6],
    rotor: &mut Rotor,
    input: &FastInput,
    schedule: Schedule,
) {
    for (first, h, m) in schedule.chunks(Rotor::RESYNC) {
        if first > 0 && Rotor::resyncs(first) {
            *rotor = Rotor::new(x[HEADING] + x[SLIP]);
        }
        plain_chunk::<I>(x, rotor, input, h, m);
    }
}

/// `m ≤ Rotor::RESYNC` fast sub-steps of `h` seconds: first the cores one after the other (the
/// dynamics, no trigonometry), then the increments' sines and cosines of every sub-step
/// (independent of each other, so that loop vectorizes and leaves the dependency chains), then
/// the rotor and the positions. The same operations as [`fast_substep`] per sub-step, so the same bits.
// The chunk loops index several chunk arrays by the sub-step on purpose (one array per field,
// so that the increments loop vectorizes).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn plain_chunk<I: Kernel>(
    x: &mut [f64; 6],
    rotor: &mut Rotor,
    input: &FastInput,
    h: f64,
    m: usize,
) {
    const M: usize = Rotor::RESYNC;
    let m = m.min(M);
    let mut core = [x[HEADING], x[SPEED], x[YAW_RATE], x[SLIP]];
    // The paths, one array per field.
    let mut theta = [0.0; M];
    let mut speeds = [[0.0; M]; 3];
    let mut d = [[0.0; M]; 4];
    let mut theta_end = [0.0; M];
    for j in 0..m {
        let path = I::core(&mut core, input, h);
        theta[j] = path.theta;
        for k in 0..3 {
            speeds[k][j] = path.speeds[k];
        }
        for k in 0..4 {
            d[k][j] = path.d[k];
        }
        theta_end[j] = core[0] + core[3];
    }
    let path = |j: usize| Path {
        theta: theta[j],
        speeds: [speeds[0][j], speeds[1][j], speeds[2][j]],
        d: [d[0][j], d[1][j], d[2][j], d[3][j]],
        h,
    };
    let (mut along, mut across, mut sin, mut cos) = ([0.0; M], [0.0; M], [0.0; M], [0.0; M]);
    let mut all_fit = true;
    for j in 0..m {
        let p = path(j);
        let inc = I::increments(&p);
        (along[j], across[j], sin[j], cos[j]) = (inc.along, inc.across, inc.sin, inc.cos);
        all_fit &= I::fits(&p);
    }
    let mut xy = [x[X], x[Y]];
    for j in 0..m {
        if all_fit || I::fits(&path(j)) {
            let inc = Increments {
                along: along[j],
                across: across[j],
                sin: sin[j],
                cos: cos[j],
            };
            advance_positions(&mut xy, rotor, &inc);
        } else {
            I::positions_full(&mut xy, rotor, &path(j), theta_end[j]);
        }
    }
    *x = [xy[0], xy[1], core[0], core[1], core[2], core[3]];
}

/// The held input of a step (`a = 0`, hence no load transfer: what the step rides a speed limit
/// with) and the speed from which its sub-steps of at most `h_max` are fast
/// ([`DynamicInput::fast_speed`]).
pub(crate) type Held = (DynamicInput, f64);

/// The [`Held`] input of `input`'s step with sub-steps of at most `h_max` seconds.
#[inline]
pub(crate) fn held(params: &SingleTrackDynamicsParams, input: &DynamicInput, h_max: f64) -> Held {
    let hold = DynamicInput::new(params, 0.0, input.steer);
    let v_fast = hold.fast_speed(h_max);
    (hold, v_fast)
}

/// Whether every sub-step of a step from speed `v` (already clamped onto the range) is a fast
/// sub-step of [`substep`] with one input, proven once for the step, and that input:
/// - `input` itself when the hull of the linear speed ([`linear_hull`]) stays at or above
///   `v_fast` and inside the range: every sub-step is fast, reaches no limit, and the clamp
///   changes nothing;
/// - the held input when the speed sits exactly at an end of the range, the acceleration pushes
///   it out already within the shortest sub-step, and the held input is fast at that speed (a
///   vehicle riding its top speed): every sub-step is then `substep`'s fast ride of the limit,
///   and the speed stays exactly at the limit.
///
/// Then the step runs [`fast_substep`] without the per-sub-step checks and gets the same bits.
/// `hold` caches the [`Held`] input for the step.
#[inline]
pub(crate) fn plain_input(
    params: &SingleTrackDynamicsParams,
    v: f64,
    input: &DynamicInput,
    schedule: Schedule,
    v_fast: f64,
    speed_range: Option<Bounds>,
    hold: &mut Option<Held>,
) -> Option<DynamicInput> {
    let (lo, hi) = linear_hull(v, input.accel, schedule);
    if lo >= v_fast && never_crosses(lo, hi, speed_range) {
        return Some(*input);
    }
    if !rides_limit(v, input.accel, schedule, speed_range) {
        return None;
    }
    let (held_input, held_fast) =
        *hold.get_or_insert_with(|| held(params, input, schedule.max_h()));
    (v >= held_fast).then_some(held_input)
}

/// Whether a sub-step of `h` from speed `v` under acceleration `accel` stays at or above
/// `v_fast` ([`DynamicInput::fast_speed`]) at every stage: then it is one plain step of
/// `CommonRoad` ST ([`dynamic_rhs`], computed by [`fast_substep`]). Every RK4 stage speed (`v`,
/// `v + a h/2`, `v + a h`) and every speed `pieces` looks at lies between `v` and `v + a h`
/// (rounding is monotone).
#[inline]
pub(crate) fn is_fast(v: f64, accel: f64, h: f64, v_fast: f64) -> bool {
    v.min(v + accel * h) >= v_fast
}

/// One sub-step in the fast regime (`Kernel::substep` on the state array): the kernel the
/// batch lanes run; bit for bit what [`substep`] does there before its clamp.
#[inline(always)]
pub(crate) fn fast_substep<I: Kernel>(
    x: &mut [f64; 6],
    rotor: &mut Rotor,
    input: &FastInput,
    h: f64,
) {
    let mut core = [x[HEADING], x[SPEED], x[YAW_RATE], x[SLIP]];
    let mut xy = [x[X], x[Y]];
    I::substep(&mut core, &mut xy, rotor, input, h);
    *x = [xy[0], xy[1], core[0], core[1], core[2], core[3]];
}

/// Advances `x` by `h` seconds under `input`, split where the system is stiff (the spectral
/// radius is skipped where `is_fast` proves it would give one piece).
#[inline]
fn advance<I: Integrator>(x: &mut [f64; 6], input: &DynamicInput, h: f64, v_fast: f64) {
    if is_fast(x[SPEED], input.accel, h, v_fast) {
        *x = I::step(|s: &[f64; 6]| dynamic_rhs(s, input), x, h);
        return;
    }
    let k = SingleTrackDynamics::pieces(input, x[SPEED], h);
    if k == 1 {
        *x = I::step(|s: &[f64; 6]| rhs(s, input), x, h);
    } else {
        let piece = h / f64::from(k);
        for _ in 0..k {
            *x = I::step(|s: &[f64; 6]| rhs(s, input), x, piece);
        }
    }
}

/// One sub-step of `h` seconds: [`fast_substep`] where it is fast and reaches no speed limit, or
/// where it rides a limit for the whole sub-step and the held input is fast there; otherwise the
/// blended right-hand side split where stiff, a speed limit reached inside the sub-step included
/// (integrate to the crossing, then ride the limit with no acceleration, and so no load
/// transfer, under the [`Held`] input of sub-steps of at most `h_max`, built on first use), after
/// which the rotor is re-evaluated. The function the scalar step calls for every sub-step and the
/// batch for its lanes that are not fast.
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn substep<I: Kernel>(
    params: &SingleTrackDynamicsParams,
    speed_range: Option<Bounds>,
    x: &mut [f64; 6],
    rotor: &mut Rotor,
    input: &DynamicInput,
    hold: &mut Option<Held>,
    v_fast: f64,
    h_max: f64,
    h: f64,
) {
    match speed_range.and_then(|b| crossing_time(x[SPEED], input.accel, h, b)) {
        None if is_fast(x[SPEED], input.accel, h, v_fast) => {
            fast_substep::<I>(x, rotor, &FastInput::new(input), h);
            x[SPEED] = clamp_opt(speed_range, x[SPEED]);
            return;
        }
        None => advance::<I>(x, input, h, v_fast),
        Some((t, limit)) => {
            if t > 0.0 {
                advance::<I>(x, input, t, v_fast);
            }
            x[SPEED] = limit;
            let rest = h - t;
            if rest > 0.0 {
                let (held_input, held_fast) =
                    *hold.get_or_insert_with(|| held(params, input, h_max));
                if t == 0.0 && limit >= held_fast {
                    // Riding the limit for the whole sub-step, in the fast regime.
                    fast_substep::<I>(x, rotor, &FastInput::new(&held_input), h);
                    x[SPEED] = clamp_opt(speed_range, x[SPEED]);
                    return;
                }
                advance::<I>(x, &held_input, rest, f64::INFINITY);
            }
        }
    }
    x[SPEED] = clamp_opt(speed_range, x[SPEED]);
    *rotor = Rotor::new(x[HEADING] + x[SLIP]);
}

impl PhysicsModel for SingleTrackDynamics {
    type Action = VehicleAction;
    type Params = SingleTrackDynamicsParams;

    const NAME: &'static str = "single_track_dynamics";

    /// # Errors
    /// [`Error::NotPositive`] / [`Error::NonFinite`] for `lf`, `lr`, `mass`, `I_z`;
    /// [`Error::Negative`] for `mass_height`, `mu`, `cf`, `cr`; [`Error::NonFinite`] for a
    /// range end; [`Error::InvalidMilliseconds`] for an interval of 0; with
    /// [`RangeRule::Strict`] [`Error::InvalidRange`].
    ///
    /// [`Error::NotPositive`]: kinetics2d_state::Error::NotPositive
    /// [`Error::NonFinite`]: kinetics2d_state::Error::NonFinite
    /// [`Error::Negative`]: kinetics2d_state::Error::Negative
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::InvalidRange`]: kinetics2d_state::Error::InvalidRange
    fn build(params: SingleTrackDynamicsParams, rule: RangeRule) -> Result<Self> {
        check_positive("lf", params.lf)?;
        check_positive("lr", params.lr)?;
        check_positive("mass", params.mass)?;
        check_non_negative("mass_height", params.mass_height)?;
        check_non_negative("mu", params.mu)?;
        check_positive("I_z", params.i_z)?;
        check_non_negative("cf", params.cf)?;
        check_non_negative("cr", params.cr)?;
        let ranges = [params.steer_range, params.speed_range, params.accel_range];
        Ok(Self {
            core: ModelCore::new(
                params,
                (RangeKind::Symmetric, rule),
                ranges,
                params.interval,
                params.delta_t,
            )?,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<SingleTrackDynamicsParams> {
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

        let v = state.speed;
        let beta = state.slip_angle.unwrap_or(input.beta_k);
        let yaw_rate = state
            .yaw_rate
            .unwrap_or_else(|| input.kinematic_yaw_rate(v));
        let mut x = [state.x(), state.y(), state.heading, v, yaw_rate, beta];
        match self.params().backend {
            SingleTrackBackend::Euler => self.integrate::<Euler>(&mut x, schedule, &input),
            SingleTrackBackend::Rk4 => self.integrate::<Rk4>(&mut x, schedule, &input),
        }

        let v = x[SPEED];
        let (sin_m, cos_m) = sin_cos(x[HEADING] + x[SLIP]);
        let (sin_h, cos_h) = sin_cos(x[HEADING]);
        let out = State {
            frame,
            position: DVec2::new(x[X], x[Y]),
            heading: wrap_to_two_pi(x[HEADING]),
            velocity: DVec2::new(v * cos_m, v * sin_m),
            speed: v,
            accel: action.accel,
            acceleration: DVec2::new(action.accel * cos_h, action.accel * sin_h),
            yaw_rate: Some(x[YAW_RATE]),
            slip_angle: Some(x[SLIP]),
            omega_front: None,
            omega_rear: None,
        };
        Ok(Step {
            state: out.validate_output()?,
            action,
        })
    }
}
