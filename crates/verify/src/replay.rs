//! Replaying a recorded transition with a model's own step: the residuals that the single-track
//! verifiers' action searches minimise, and how a search keeps its best candidate, written once.

use core::f64::consts::FRAC_PI_2;

use kinetics2d_state::{Bounds, PhysicsModel, State, VehicleAction};

use crate::envelope::heading_change;
use crate::infer::{Options, solve_n};
use crate::report::Recorded;

/// The steering search box of a model with the steering range `steer`: the range, or
/// `±(π/2 − 1e-9)` without one.
#[must_use]
pub fn steer_box(steer: Option<Bounds>) -> (f64, f64) {
    steer.map_or((-FRAC_PI_2 + 1e-9, FRAC_PI_2 - 1e-9), |r| {
        (r.min(), r.max())
    })
}

/// The model's own step over `t.interval` from `t.last` with its speed and heading offset by
/// `x[2]` and `x[3]` (a true start within the noise), under the held action `(x[0], x[1])`:
/// the end state and its residuals against `t.state`, `[Δx, Δy, Δφ (folded), Δv]`, each
/// divided by its allowance in `[position, heading, speed]`. `None` where the step fails.
pub fn replay<M: PhysicsModel<Action = VehicleAction>>(
    model: &M,
    t: Recorded<'_>,
    x: [f64; 4],
    [p_allow, h_allow, v_allow]: [f64; 3],
) -> Option<(State, [f64; 4])> {
    let (state, last) = (t.state, t.last);
    let start = State {
        speed: last.speed + x[2],
        heading: last.heading + x[3],
        ..*last
    };
    let next = model
        .step(&start, VehicleAction::new(x[0], x[1]), Some(t.interval))
        .ok()?
        .state;
    let residuals = [
        (next.position.x - state.position.x) / p_allow,
        (next.position.y - state.position.y) / p_allow,
        heading_change(state.heading, next.heading) / h_allow,
        (next.speed - state.speed) / v_allow,
    ];
    Some((next, residuals))
}

/// The residual of a quantity a state may lack: `(got − recorded) / allow` where both are
/// present, 0 otherwise.
#[must_use]
pub fn optional_residual(recorded: Option<f64>, got: Option<f64>, allow: f64) -> f64 {
    match (recorded, got) {
        (Some(r), Some(g)) => (g - r) / allow,
        _ => 0.0,
    }
}

/// The score of a residual vector whose first two entries are the position's: the larger of
/// the position error's norm `hypot(r[0], r[1])` and every other `|r[i]|` (≤ 1: reproduced).
#[must_use]
pub fn residual_score(r: &[f64]) -> f64 {
    r[2..].iter().fold(r[0].hypot(r[1]), |m, v| m.max(v.abs()))
}

/// The residuals of `run` at `x`, keeping `x` and its score in `best` where it scores lower
/// ([`residual_score`]); `None` where the step fails.
pub fn consider<const K: usize>(
    run: impl Fn([f64; 4]) -> Option<[f64; K]>,
    x: [f64; 4],
    best: &mut ([f64; 4], f64),
) -> Option<[f64; K]> {
    let r = run(x)?;
    let s = residual_score(&r);
    if s < best.1 {
        *best = (x, s);
    }
    Some(r)
}

/// A Levenberg–Marquardt refinement ([`solve_n`], at most `max_iterations`, aiming at a score
/// of 0.5) of `best`'s candidate by `run` within `[lo, hi]`, kept in `best` where it scores
/// lower ([`consider`]).
pub fn refine<const K: usize>(
    run: impl Fn([f64; 4]) -> Option<[f64; K]> + Copy,
    best: &mut ([f64; 4], f64),
    [lo, hi]: [[f64; 4]; 2],
    max_iterations: u32,
) {
    let options = Options {
        max_iterations,
        target: 0.5,
        ..Options::default()
    };
    let sol = solve_n(run, best.0, lo, hi, options);
    consider(run, sol.x, best);
}
