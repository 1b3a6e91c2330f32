//! Where a linearly changing quantity reaches a bound inside a sub-step.

use kinetics2d_state::{Bounds, clamp_opt};

use crate::{Euler, Integrator, Rk4, Schedule, SingleTrackBackend};

/// The textbook ride of a schedule for a state whose speed `x[speed]` follows the held
/// acceleration `accel` inside `range`: the speed clamped onto the range, then for every
/// sub-step `h` the model's `substep(x, h, crossing)`, with `crossing` where the speed reaches
/// a limit inside it ([`crossing_time`]; `None` without a range), and the speed clamped onto the
/// range after it. The single-track models' reference steps ride their schedules with it.
#[inline]
pub fn ride_schedule<const N: usize>(
    x: &mut [f64; N],
    speed: usize,
    accel: f64,
    range: Option<Bounds>,
    schedule: Schedule,
    mut substep: impl FnMut(&mut [f64; N], f64, Option<(f64, f64)>),
) {
    x[speed] = clamp_opt(range, x[speed]);
    for h in schedule {
        let crossing = range.and_then(|b| crossing_time(x[speed], accel, h, b));
        substep(x, h, crossing);
        x[speed] = clamp_opt(range, x[speed]);
    }
}

/// A single-track model's textbook sub-step, generic over the integrator: what
/// [`ride_backend`] runs once per sub-step.
pub trait ReferenceSubstep<const N: usize> {
    /// One sub-step of `h` seconds of the integrator `I` from `x`, whose speed reaches a limit
    /// after `t` seconds (`crossing` `Some((t, limit))`, [`crossing_time`]) or never (`None`).
    fn substep<I: Integrator>(&self, x: &mut [f64; N], h: f64, crossing: Option<(f64, f64)>);
}

/// [`ride_schedule`] (`x[speed]` under `accel` inside `range`) with the sub-steps of the
/// integrator `backend` names, the backend matched once per step: the reference step of the
/// single-track models.
#[inline]
pub fn ride_backend<const N: usize>(
    backend: SingleTrackBackend,
    x: &mut [f64; N],
    speed: usize,
    accel: f64,
    range: Option<Bounds>,
    schedule: Schedule,
    substep: &impl ReferenceSubstep<N>,
) {
    match backend {
        SingleTrackBackend::Euler => ride_schedule(x, speed, accel, range, schedule, |x, h, c| {
            substep.substep::<Euler>(x, h, c);
        }),
        SingleTrackBackend::Rk4 => ride_schedule(x, speed, accel, range, schedule, |x, h, c| {
            substep.substep::<Rk4>(x, h, c);
        }),
    }
}

/// For `value + rate·s` over `s ∈ [0, h]`, the first `s` at which it reaches an end of
/// `bounds` on its way out, with that end; `None` if it stays inside for the whole sub-step.
///
/// A value that starts outside the bounds returns `(0, clamped value)`. This lets a model with
/// `v' = a` stop exactly at the bottom of its speed range (or ride its top) within a sub-step,
/// instead of letting the intermediate RK4 stages go past it and clipping afterwards.
///
/// ```
/// use kinetics2d_integrate::crossing_time;
/// use kinetics2d_state::Bounds;
/// let speed = Bounds::new("speed_range", 0.0, 30.0).unwrap();
/// assert_eq!(crossing_time(0.02, -8.0, 0.005, speed), Some((0.0025, 0.0)));
/// assert_eq!(crossing_time(10.0, 1.0, 0.005, speed), None);
/// ```
#[must_use]
#[inline]
pub fn crossing_time(value: f64, rate: f64, h: f64, bounds: Bounds) -> Option<(f64, f64)> {
    let (lo, hi) = (bounds.min(), bounds.max());
    if value < lo {
        return Some((0.0, lo));
    }
    if value > hi {
        return Some((0.0, hi));
    }
    let end = value + rate * h;
    if rate < 0.0 && end < lo {
        Some((((lo - value) / rate).clamp(0.0, h), lo))
    } else if rate > 0.0 && end > hi {
        Some((((hi - value) / rate).clamp(0.0, h), hi))
    } else {
        None
    }
}

/// Whether [`crossing_time`] returns `Some` for these arguments, as straight-line comparisons
/// (no early return) so that a loop over agents asking it vectorizes.
///
/// ```
/// use kinetics2d_integrate::{crossing_time, crosses};
/// use kinetics2d_state::Bounds;
/// let speed = Bounds::new("speed_range", 0.0, 30.0).unwrap();
/// for (v, a) in [(0.02, -8.0), (10.0, 1.0), (29.99, 3.0), (-1.0, 0.0), (0.0, 0.0)] {
///     assert_eq!(crosses(v, a, 0.005, speed), crossing_time(v, a, 0.005, speed).is_some());
/// }
/// ```
#[must_use]
#[inline]
// Bitwise on purpose: no short-circuit branch, so a loop over agents asking it vectorizes.
#[allow(clippy::needless_bitwise_bool)]
pub fn crosses(value: f64, rate: f64, h: f64, bounds: Bounds) -> bool {
    let (lo, hi) = (bounds.min(), bounds.max());
    let end = value + rate * h;
    (value < lo) | (value > hi) | ((rate < 0.0) & (end < lo)) | ((rate > 0.0) & (end > hi))
}

/// An interval holding every value a quantity with a constant rate takes over the sub-steps of
/// `schedule` when it starts at `value` and no bound stops it: the start, the end
/// `value + rate·T`, every stage and sub-step end in between (`v + rate·h/2`, `v + rate·h`), with a
/// margin for the rounding of the sub-step updates (an Euler or RK4 update of `v̇ = rate` is off
/// the exact line by at most about `4 ε |rate h| + ε |v|` per sub-step; the margin is twice that
/// times the number of sub-steps plus one, and 0 for a zero rate, which adds exactly 0). NaN in,
/// NaN out.
///
/// It lets a model decide once per step that no sub-step reaches a speed limit (see
/// [`never_crosses`]) and run its sub-steps without a check.
///
/// ```
/// use kinetics2d_integrate::{Schedule, linear_hull};
/// let (lo, hi) = linear_hull(10.0, -2.0, Schedule::new(100, None).unwrap());
/// assert!(lo < 9.8 && lo > 9.8 - 1e-12 && hi > 10.0 && hi < 10.0 + 1e-12);
/// ```
#[must_use]
#[inline]
pub fn linear_hull(value: f64, rate: f64, schedule: Schedule) -> (f64, f64) {
    let end = value + rate * schedule.seconds();
    let reach = value.abs().max(end.abs()) + (rate * schedule.max_h()).abs();
    // A zero rate adds exactly zero at every update: the value is exact, no margin.
    let margin = if rate == 0.0 {
        0.0
    } else {
        8.0 * f64::EPSILON * (f64::from(schedule.len()) + 1.0) * reach
    };
    (value.min(end) - margin, value.max(end) + margin)
}

/// Whether a value that stays within `[lo, hi]` (from [`linear_hull`]) never makes
/// [`crossing_time`] return `Some` and is never moved by clamping to `bounds`: `[lo, hi]` lies
/// within the bounds (always for `None`). False for NaN.
///
/// ```
/// use kinetics2d_integrate::{Schedule, linear_hull, never_crosses};
/// use kinetics2d_state::Bounds;
/// let speed = Some(Bounds::new("speed_range", 0.0, 30.0).unwrap());
/// let schedule = Schedule::new(100, None).unwrap();
/// let (lo, hi) = linear_hull(10.0, 1.0, schedule);
/// assert!(never_crosses(lo, hi, speed));
/// let (lo, hi) = linear_hull(0.05, -1.0, schedule); // stops inside the step
/// assert!(!never_crosses(lo, hi, speed));
/// ```
#[must_use]
#[inline]
pub fn never_crosses(lo: f64, hi: f64, bounds: Option<Bounds>) -> bool {
    match bounds {
        None => lo <= hi,
        Some(b) => lo >= b.min() && hi <= b.max(),
    }
}

/// Whether a value at `value`, changing at `rate`, rides an end of `bounds` for every sub-step of
/// `schedule`: it sits exactly at that end and the rate pushes it out already within the shortest
/// sub-step, so [`crossing_time`] returns `(0, value)` at every sub-step (a longer sub-step only
/// pushes further out) and a model holds the value at the limit throughout. False for `None`
/// bounds.
///
/// ```
/// use kinetics2d_integrate::{Schedule, rides_limit};
/// use kinetics2d_state::Bounds;
/// let speed = Some(Bounds::new("speed_range", 0.0, 30.0).unwrap());
/// let schedule = Schedule::new(100, None).unwrap();
/// assert!(rides_limit(0.0, -3.0, schedule, speed)); // stopped and braking
/// assert!(rides_limit(30.0, 1.0, schedule, speed)); // at top speed, accelerating
/// assert!(!rides_limit(30.0, -1.0, schedule, speed));
/// assert!(!rides_limit(29.0, 1.0, schedule, speed));
/// ```
#[must_use]
#[inline]
pub fn rides_limit(value: f64, rate: f64, schedule: Schedule, bounds: Option<Bounds>) -> bool {
    bounds.is_some_and(|b| {
        crossing_time(value, rate, schedule.min_h(), b)
            .is_some_and(|(t, limit)| t == 0.0 && limit == value)
    })
}
