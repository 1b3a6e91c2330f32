//! Window checks: is there one admissible motion that stays within the noise of every state of
//! a window?
//!
//! A per-transition check with position noise `δ` grows vacuous at high frame rates (`4δ/T²` of
//! acceleration slack is 1 000 m/s² at 20 ms for `δ = 10 cm`), because each transition may place
//! the shared true state differently. Over a window the noise enters once: the necessary
//! conditions here compare the first and the last state (and, for a path that is once
//! continuously differentiable, a middle one) with the sum of what the intervals between them
//! allow. They are sound under the same semantics as the transitions (docs/verification.md):
//! one true state per recorded state, the motion admissible on every interval.

use kinetics2d_state::{Result, State, Trajectory, frame_interval};

use crate::check::{Check, Violation};
use crate::noise::Noise;
use crate::report::Verifier;

/// The verdict on one window of states.
#[derive(Debug, Clone, PartialEq)]
pub struct Window {
    /// The frame of the window's first state, ms.
    pub first_frame: i64,
    /// The frame of its last state, ms.
    pub last_frame: i64,
    /// Whether no window condition fails.
    pub valid: bool,
    /// The window conditions it breaks.
    pub violations: Vec<Violation>,
}

/// A window of at least three consecutive recorded states after its transitions' conditions:
/// what a [`WindowVerifier`]'s own window conditions read.
#[derive(Debug, Clone, Copy)]
pub struct WindowSpan<'s> {
    /// The states, frames increasing (at least three).
    pub states: &'s [State],
    /// The measurement noise of every state.
    pub noise: &'s Noise,
    /// The interval of every consecutive pair of `states`, s ([`window_intervals`]).
    pub intervals: &'s [f64],
    /// The first state.
    pub first: &'s State,
    /// The last state.
    pub last: &'s State,
    /// Whether the transitions' conditions ([`Verifier::bounds`]) appended no violation.
    pub transitions_hold: bool,
}

/// A model's window checks: the model writes its window conditions
/// ([`WindowVerifier::check_span`]); the transitions' conditions before them
/// ([`window_transitions`]) are written once, in [`WindowVerifier::check_window_with`].
pub trait WindowVerifier: Verifier {
    /// Appends to `out` every condition over the whole of `window` that it breaks (beyond its
    /// transitions', which are in `out` already). Sound: never appends for states some
    /// admissible motion stays within the noise of.
    ///
    /// # Errors
    /// As [`WindowVerifier::check_window_with`].
    fn check_span(&self, window: WindowSpan<'_>, out: &mut Vec<Violation>) -> Result<()>;

    /// Appends to `out` every window condition that `states` (consecutive recorded states, frames
    /// increasing, at least two) breaks under `noise`: every transition's
    /// ([`window_transitions`]), then, for three states or more, the model's
    /// [`WindowVerifier::check_span`]. Sound: never appends for states some admissible motion
    /// stays within the noise of.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] for frames that do not increase, an
    /// error naming the field for an invalid noise.
    fn check_window_with(
        &self,
        states: &[State],
        noise: &Noise,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        let before = out.len();
        let Some((intervals, first, last)) = window_transitions(self, states, noise, out)? else {
            return Ok(());
        };
        let window = WindowSpan {
            states,
            noise,
            intervals: &intervals,
            first,
            last,
            transitions_hold: out.len() == before,
        };
        self.check_span(window, out)
    }
}

/// The verdicts of the windows of `window` consecutive states (at least 2) of `trajectory`,
/// sliding by one state: `len − window + 1` windows (one for a shorter trajectory).
///
/// # Errors
/// As [`WindowVerifier::check_window_with`].
pub fn report_windows_with<V: WindowVerifier>(
    verifier: &V,
    trajectory: &Trajectory,
    window: usize,
    noise: &Noise,
) -> Result<Vec<Window>> {
    noise.validate()?;
    let states = trajectory.states();
    let window = window.max(2).min(states.len());
    if states.len() < 2 {
        return Ok(Vec::new());
    }
    let mut out = Vec::with_capacity(states.len() + 1 - window);
    for w in states.windows(window) {
        let mut violations = Vec::new();
        verifier.check_window_with(w, noise, &mut violations)?;
        out.push(Window {
            first_frame: w[0].frame,
            last_frame: w[window - 1].frame,
            valid: violations.is_empty(),
            violations,
        });
    }
    Ok(out)
}

/// The interval of every consecutive pair of `states`, s, after validating them.
///
/// # Errors
/// As [`WindowVerifier::check_window_with`].
pub fn window_intervals(states: &[State]) -> Result<Vec<f64>> {
    states.iter().try_for_each(State::validate)?;
    states
        .windows(2)
        .map(|p| frame_interval(&p[0], &p[1]).map(|ms| f64::from(ms) / 1000.0))
        .collect()
}

/// The start of [`WindowVerifier::check_window_with`]: `noise` validated, the
/// interval of every consecutive pair of `states` ([`window_intervals`]), and every
/// transition's [`Verifier::bounds`] into `out`. Then the intervals with the first and the last
/// state where there are at least three states (where a window condition can add to the
/// transitions'), `None` otherwise.
///
/// # Errors
/// As [`WindowVerifier::check_window_with`].
pub fn window_transitions<'s, V: Verifier + ?Sized>(
    verifier: &V,
    states: &'s [State],
    noise: &Noise,
    out: &mut Vec<Violation>,
) -> Result<Option<(Vec<f64>, &'s State, &'s State)>> {
    noise.validate()?;
    let intervals = window_intervals(states)?;
    for pair in states.windows(2) {
        let interval = frame_interval(&pair[0], &pair[1])?;
        let _ = verifier.bounds(
            crate::Recorded::new(&pair[1], &pair[0], interval, noise),
            out,
        );
    }
    Ok(match (states.first(), states.last()) {
        (Some(first), Some(last)) if states.len() >= 3 => Some((intervals, first, last)),
        _ => None,
    })
}

/// [`Check::Accel`] from the second divided difference of the positions of `states` at the first,
/// a middle and the last state: for a path with `|p''| ≤ a_max` almost everywhere (once
/// continuously differentiable: the point mass), `|p[t_a, t_b, t_c]| ≤ a_max/2` (the divided
/// difference is a B-spline average of `p''/2`), and position errors of at most `δ` move it by at
/// most `2δ / ((t_b − t_a)(t_c − t_b))`. Value: `2 |p[t_a, t_b, t_c]|` (the implied acceleration),
/// limit `a_max + 4δ / ((t_b − t_a)(t_c − t_b))`; the worst middle state is reported.
#[must_use]
pub fn curvature_violation(states: &[State], a_max: f64, position_slack: f64) -> Option<Violation> {
    let n = states.len();
    if n < 3 || !a_max.is_finite() {
        return None;
    }
    let (first, last) = (&states[0], &states[n - 1]);
    let ta = 0.0;
    #[allow(clippy::cast_precision_loss)]
    let sec = |s: &State| (s.frame - first.frame) as f64 / 1000.0;
    let tc = sec(last);
    let mut worst: Option<Violation> = None;
    for b in &states[1..n - 1] {
        let tb = sec(b);
        let d = ((last.position - b.position) / (tc - tb)
            - (b.position - first.position) / (tb - ta))
            / (tc - ta);
        let value = 2.0 * d.length();
        let limit = a_max + 4.0 * position_slack / ((tb - ta) * (tc - tb));
        if value > limit && worst.is_none_or(|w| value / limit > w.value / w.limit) {
            worst = Some(Violation {
                check: Check::Accel,
                value,
                limit,
            });
        }
    }
    worst
}
