//! The dynamic step optimized: what [`crate::reference`] computes, to rounding, several times
//! faster, and vectorized across a batch's agents:
//! - **the fast regime** ([`is_fast`]): where every stage speed of a sub-step is at or above
//!   [`DynamicInput::fast_speed`] the blend weight is 1 and the sub-step one piece, so the
//!   spectral radius is skipped and the sub-step runs the fast kernel ([`Kernel`], `kernel.rs`);
//! - **plain steps** ([`plain_input`]): proven once per step to be fast throughout and to reach
//!   no speed limit (or to ride one), the sub-steps run without checks, in chunks whose
//!   trigonometry vectorizes ([`plain_chunk`]);
//! - **lane kernels** (`lanes.rs`): a batch's blocks of agents, RK4 stage by stage.
//!
//! A sub-step where none applies is [`reference::substep`]. Proven equal by `tests/fast_path.rs`
//! (`fast_speed` sound; the step against `step_reference`: the speed bit for bit, the rest within
//! 2⁻⁴⁰ relative) and `tests/batch.rs` (every agent of a batch bit for bit its scalar step).

mod kernel;
mod lanes;

use kinetics2d_integrate::{Schedule, crossing_time, linear_hull, never_crosses, rides_limit};
use kinetics2d_math::Rotor;
use kinetics2d_state::{Bounds, PhysicsModel, clamp_opt};

use crate::reference;
use crate::rhs::{DynamicInput, HEADING, SLIP, SPEED, X, Y, YAW_RATE};
use crate::{SingleTrackDynamics, SingleTrackDynamicsParams};
pub(crate) use kernel::{FAST_FIELDS, FastInput, Kernel};
use kernel::{Increments, Path, advance_positions};

/// One step of `[x, y, φ, v, φ̇, β]` (the fast form of the reference's): a speed outside the
/// range clamped onto it, then the plain sub-steps where [`plain_input`] proves them, else
/// [`substep`]s with the rotor re-evaluated as [`Rotor::resyncs`] says.
#[inline]
pub(crate) fn integrate<I: Kernel>(
    model: &SingleTrackDynamics,
    x: &mut [f64; 6],
    input: &DynamicInput,
    schedule: Schedule,
) {
    let (params, range) = (model.params(), model.limits().speed);
    let mut hold: Option<Held> = None;
    let h_max = schedule.max_h();
    let v_fast = input.fast_speed(h_max);
    x[SPEED] = clamp_opt(range, x[SPEED]);
    let mut rotor = Rotor::new(x[HEADING] + x[SLIP]);
    if let Some(plain) = plain_input(params, x[SPEED], input, schedule, v_fast, range, &mut hold) {
        let plain = FastInput::new(&plain);
        for (first, h, m) in schedule.chunks(Rotor::RESYNC) {
            if first > 0 && Rotor::resyncs(first) {
                rotor = Rotor::new(x[HEADING] + x[SLIP]);
            }
            plain_chunk::<I>(x, &mut rotor, &plain, h, m);
        }
        return;
    }
    for (i, h) in schedule.into_iter().enumerate() {
        if Rotor::resyncs(i) && i > 0 {
            rotor = Rotor::new(x[HEADING] + x[SLIP]);
        }
        substep::<I>(
            params, range, x, &mut rotor, input, &mut hold, v_fast, h_max, h,
        );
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
fn held(params: &SingleTrackDynamicsParams, input: &DynamicInput, h_max: f64) -> Held {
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
    range: Option<Bounds>,
    hold: &mut Option<Held>,
) -> Option<DynamicInput> {
    let (lo, hi) = linear_hull(v, input.accel, schedule);
    if lo >= v_fast && never_crosses(lo, hi, range) {
        return Some(*input);
    }
    if !rides_limit(v, input.accel, schedule, range) {
        return None;
    }
    let (held_input, held_fast) =
        *hold.get_or_insert_with(|| held(params, input, schedule.max_h()));
    (v >= held_fast).then_some(held_input)
}

/// Whether a sub-step of `h` from speed `v` under acceleration `accel` stays at or above
/// `v_fast` ([`DynamicInput::fast_speed`]) at every stage: then it is one plain step of
/// `CommonRoad` ST ([`dynamic_rhs`](crate::dynamic_rhs), computed by [`fast_substep`]). Every RK4 stage speed (`v`,
/// `v + a h/2`, `v + a h`) and every speed `pieces` looks at lies between `v` and `v + a h`
/// (rounding is monotone).
#[inline]
pub(crate) fn is_fast(v: f64, accel: f64, h: f64, v_fast: f64) -> bool {
    v.min(v + accel * h) >= v_fast
}

/// One sub-step in the fast regime (`Kernel::substep` on the state array): the kernel the
/// batch lanes run; bit for bit what [`substep`] does there before its clamp.
#[inline(always)]
fn fast_substep<I: Kernel>(x: &mut [f64; 6], rotor: &mut Rotor, input: &FastInput, h: f64) {
    let mut core = [x[HEADING], x[SPEED], x[YAW_RATE], x[SLIP]];
    let mut xy = [x[X], x[Y]];
    I::substep(&mut core, &mut xy, rotor, input, h);
    *x = [xy[0], xy[1], core[0], core[1], core[2], core[3]];
}

/// One sub-step of `h` seconds: [`fast_substep`] where it is fast and reaches no speed limit,
/// or where it rides a limit for the whole sub-step and the held input (`a = 0`, the [`Held`]
/// input of sub-steps of at most `h_max`, built on first use) is fast there; otherwise
/// [`reference::substep`], after which the rotor is re-evaluated. The function the scalar step
/// calls for every sub-step of a step that is not plain, and the batch for its lanes that are
/// not fast.
#[inline]
#[allow(clippy::too_many_arguments)]
pub(crate) fn substep<I: Kernel>(
    params: &SingleTrackDynamicsParams,
    range: Option<Bounds>,
    x: &mut [f64; 6],
    rotor: &mut Rotor,
    input: &DynamicInput,
    hold: &mut Option<Held>,
    v_fast: f64,
    h_max: f64,
    h: f64,
) {
    let crossing = range.and_then(|b| crossing_time(x[SPEED], input.accel, h, b));
    let mut held_input = || *hold.get_or_insert_with(|| held(params, input, h_max));
    match crossing {
        None if is_fast(x[SPEED], input.accel, h, v_fast) => {
            fast_substep::<I>(x, rotor, &FastInput::new(input), h);
        }
        // Riding the limit for the whole sub-step, in the fast regime.
        Some((t, limit)) if t == 0.0 && limit >= held_input().1 => {
            x[SPEED] = limit;
            fast_substep::<I>(x, rotor, &FastInput::new(&held_input().0), h);
        }
        _ => {
            reference::substep::<I>(x, input, || held_input().0, h, crossing);
            *rotor = Rotor::new(x[HEADING] + x[SLIP]);
        }
    }
    x[SPEED] = clamp_opt(range, x[SPEED]);
}
