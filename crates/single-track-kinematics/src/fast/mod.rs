//! The kinematic step optimized: what [`crate::reference`] computes, to rounding, in about a
//! third of the time, and vectorized across a batch's agents:
//! - **rotor sub-steps** ([`Kernel`], `rotor.rs`): `sin_cos(φ + β)` carried as a [`Rotor`]
//!   across the stages and advanced by angle addition;
//! - **plain steps** ([`plain_input`]): proven once per step to reach no speed limit (or to ride
//!   one) and to fit the rotor, the sub-steps run without checks, in chunks whose trigonometry
//!   vectorizes ([`plain_chunk`]);
//! - **lane kernels** (`lanes.rs`): a batch's blocks of agents, lane by lane.
//!
//! A sub-step where none applies is [`reference::substep`]. Proven equal by `tests/fast_path.rs`
//! (the step against `step_reference`: speed and heading bit for bit, positions within 2⁻⁴⁰
//! relative) and `tests/batch.rs` (every agent of a batch bit for bit its scalar step).

mod lanes;
mod rotor;

use kinetics2d_integrate::{Schedule, crossing_time, linear_hull, never_crosses, rides_limit};
use kinetics2d_math::Rotor;
use kinetics2d_state::{Bounds, clamp_opt};

use crate::reference;
use crate::rhs::{HEADING, KinematicInput, SPEED};
pub(crate) use rotor::{Increments, Kernel};

/// One step of `[x, y, φ, v]` (the fast form of the reference's): a speed outside the range
/// clamped onto it, then the plain sub-steps where [`plain_input`] proves them, else
/// [`substep`]s with the rotor re-evaluated as [`Rotor::resyncs`] says.
#[inline]
pub(crate) fn integrate<I: Kernel>(
    x: &mut [f64; 4],
    input: &KinematicInput,
    schedule: Schedule,
    range: Option<Bounds>,
) {
    x[SPEED] = clamp_opt(range, x[SPEED]);
    let mut rotor = Rotor::new(x[HEADING] + input.beta);
    if let Some(plain) = plain_input::<I>(x[SPEED], input, schedule, range) {
        for (first, h, m) in schedule.chunks(Rotor::RESYNC) {
            if first > 0 && Rotor::resyncs(first) {
                rotor = Rotor::new(x[HEADING] + input.beta);
            }
            plain_chunk::<I>(x, &mut rotor, &plain, h, m);
        }
    } else {
        let hold = input.with_accel(0.0);
        for (i, h) in schedule.into_iter().enumerate() {
            if Rotor::resyncs(i) && i > 0 {
                rotor = Rotor::new(x[HEADING] + input.beta);
            }
            substep::<I>(x, &mut rotor, input, &hold, h, range);
        }
    }
}

/// `m ≤ Rotor::RESYNC` sub-steps of `h` seconds of a plain step: first the speeds at the
/// sub-steps' starts, then all the stage increments' sines and cosines (independent of each
/// other, so that loop vectorizes and they leave the rotor's dependency chain), then the rotor
/// and the positions. The same operations as [`Kernel::rotor_substep`] per sub-step, so the
/// same bits.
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
    range: Option<Bounds>,
) -> Option<KinematicInput> {
    let (lo, hi) = linear_hull(v, input.accel, schedule);
    if never_crosses(lo, hi, range) && I::rotor_fits_all(lo.abs().max(hi.abs()), input, schedule) {
        return Some(*input);
    }
    let hold = input.with_accel(0.0);
    (rides_limit(v, input.accel, schedule, range) && I::rotor_fits_all(v.abs(), &hold, schedule))
        .then_some(hold)
}

/// One sub-step of `h` seconds: the rotor sub-step where it applies (also when the speed rides
/// a limit for the whole sub-step, with `hold`, the input with `a = 0`), otherwise
/// [`reference::substep`], after which the rotor is re-evaluated. The function the scalar step
/// calls for every sub-step of a step that is not plain, and the batch for its lanes that are
/// not on the rotor path.
#[inline]
pub(crate) fn substep<I: Kernel>(
    x: &mut [f64; 4],
    rotor: &mut Rotor,
    input: &KinematicInput,
    hold: &KinematicInput,
    h: f64,
    range: Option<Bounds>,
) {
    let crossing = range.and_then(|b| crossing_time(x[SPEED], input.accel, h, b));
    match crossing {
        None if I::rotor_fits(x[SPEED], input, h) => I::rotor_substep(x, rotor, input, h),
        // Riding the limit for the whole sub-step.
        Some((t, limit)) if t == 0.0 && I::rotor_fits(limit, hold, h) => {
            x[SPEED] = limit;
            I::rotor_substep(x, rotor, hold, h);
        }
        _ => {
            reference::substep::<I>(x, input, h, crossing);
            *rotor = Rotor::new(x[HEADING] + input.beta);
        }
    }
    x[SPEED] = clamp_opt(range, x[SPEED]);
}
