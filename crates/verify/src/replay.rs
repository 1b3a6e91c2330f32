//! Replaying a recorded transition with a model's own step: the residuals that the single-track
//! verifiers' action searches minimise, and how a search keeps its best candidate, written once.

use core::f64::consts::FRAC_PI_2;

use kinetics2d_state::{Bounds, PhysicsModel, State, VehicleAction};

use crate::check::Tolerance;
use crate::envelope::{SpeedEnvelope, heading_change, position_rounding};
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

/// The box a single-track verifier searches for the action that reproduces the transition `t`,
/// over `[accel, steer, start speed offset, start heading offset]`: the acceleration bounds of
/// [`SpeedEnvelope::accel_start`] (the range `accel`, or a wide box around the recorded
/// acceleration), the steering box `steer`, the start speed within `speed`'s band and the start
/// heading within the heading noise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchBox {
    /// The recorded start speed clamped onto the speed band, m/s.
    pub v0: f64,
    /// The acceleration from `v0` to the recorded end speed over the interval, m/s².
    pub accel: f64,
    /// The lower corner `[a_min, δ_min, ν_min, −η]` (m/s², rad, m/s, rad).
    pub lo: [f64; 4],
    /// The upper corner `[a_max, δ_max, ν_max, η]`.
    pub hi: [f64; 4],
}

impl SearchBox {
    /// The search box of `t` with the speed band `speed`, the acceleration range `accel` and
    /// the steering box `steer` (`(min, max)`, rad).
    #[must_use]
    pub fn new(
        t: Recorded<'_>,
        speed: &SpeedEnvelope,
        accel: Option<Bounds>,
        steer: (f64, f64),
    ) -> Self {
        let (last, eta) = (t.last, t.noise.heading);
        let (v0, a, (a_min, a_max)) = speed.accel_start(last.speed, t.state.speed, accel);
        let (d_min, d_max) = steer;
        let (nu_lo, nu_hi) = (speed.v0_lo - last.speed, speed.v0_hi - last.speed);
        Self {
            v0,
            accel: a,
            lo: [a_min, d_min, nu_lo, -eta],
            hi: [a_max, d_max, nu_hi, eta],
        }
    }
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

/// The allowances `[position, heading, speed]` of [`replay`]'s residuals for the transition
/// `t`: `position_slack` (the caller's: the floor, the position noise, any discretisation
/// bound) plus the rounding of `substeps` position updates at the transition's positions
/// ([`position_rounding`]); for the heading and the speed the noise plus the tolerance.
#[must_use]
pub fn replay_allowances(
    t: Recorded<'_>,
    position_slack: f64,
    substeps: u32,
    tol: &Tolerance,
) -> [f64; 3] {
    let (state, last, noise) = (t.state, t.last, t.noise);
    let scale = last.position.abs().max_element() + state.position.abs().max_element();
    [
        position_slack + position_rounding(scale, substeps),
        noise.heading + tol.heading,
        noise.speed + tol.speed,
    ]
}

/// [`replay`] with the residuals of the yaw rate and the slip angle after its four,
/// `[Δx, Δy, Δφ, Δv, Δφ̇, Δβ]`: each [`optional_residual`] over its noise plus
/// `tol.yaw_rate`, counted where `t.state` records it and its noise is finite.
pub fn replay_rates<M: PhysicsModel<Action = VehicleAction>>(
    model: &M,
    t: Recorded<'_>,
    x: [f64; 4],
    allow: [f64; 3],
    tol: &Tolerance,
) -> Option<(State, [f64; 6])> {
    let (state, noise) = (t.state, t.noise);
    let (next, [px, py, h, v]) = replay(model, t, x, allow)?;
    let yaw = state.yaw_rate.filter(|_| noise.yaw_rate.is_finite());
    let slip = state.slip_angle.filter(|_| noise.slip_angle.is_finite());
    let rates = [
        optional_residual(yaw, next.yaw_rate, noise.yaw_rate + tol.yaw_rate),
        optional_residual(slip, next.slip_angle, noise.slip_angle + tol.yaw_rate),
    ];
    Some((next, [px, py, h, v, rates[0], rates[1]]))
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
