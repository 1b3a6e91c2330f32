//! Verification under measurement noise, sound in both directions:
//! - no false rejection: 10 000 of the model's own transitions with random noise inside the
//!   bounds added to both states are all accepted, most of them reproduced;
//! - no false acceptance of the plainly impossible: teleports, speed jumps and heading jumps
//!   beyond the reach plus twice the noise are rejected, at several noise levels and intervals
//!   of 20–400 ms;
//! - tighter limits never accept more.

use core::f64::consts::PI;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::RangeSpec::{self, Pair, Unbounded};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::{ends, magnitude};
use kinetics2d_testkit::models::{MOSTLY_RK4, bounded, random_single_track};
use kinetics2d_testkit::noise::{
    Cases, Draw, LEVELS, RecordedTransition, Spoiled, assert_noisy_own_transitions_accepted,
    assert_three_kinds_rejected, assert_tighter_never_accepts_more, beyond, interval, nudge_pose,
    perturb, start,
};
use kinetics2d_testkit::verify::random_speed;

/// The steer, speed and accel ranges the random models draw from.
const RANGES: [&[RangeSpec]; 3] = [
    &[
        Pair(-0.6, 0.6),
        Pair(-1.066, 1.066),
        Pair(-0.2, 0.5),
        Unbounded,
    ],
    &[
        Pair(0.0, 50.0),
        Pair(-5.0, 30.0),
        Pair(0.0, 15.0),
        Unbounded,
    ],
    &[Pair(-9.0, 4.0), Pair(-5.0, 3.0), Pair(1.0, 3.0), Unbounded],
];

/// tactics2d's defaults (lf 1.3 m, lr 1.5 m) with ranges of [`RANGES`], a sub-step of none, 1,
/// 10 or 33 ms, RK4 or (one time in three) Euler.
fn model(rng: &mut Rng) -> SingleTrackKinematics {
    let delta_t = [None, Some(1), Some(10), Some(33)];
    random_single_track(rng, RANGES, &delta_t, &MOSTLY_RK4, |_| {
        SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
}

/// A random state of `m` (speed inside the range, its limits included) and an action that often
/// goes beyond the ranges, over a random interval.
fn draw(rng: &mut Rng, m: &SingleTrackKinematics) -> Draw<VehicleAction> {
    // On either end or at rest where the range allows (three times in eight), or any.
    let speed = random_speed(
        rng,
        ends(m.limits().speed, (-10.0, 40.0)),
        [
            |_, lo, _| lo,
            |_, _, hi| hi,
            |_, lo, hi| 0.0_f64.clamp(lo, hi),
        ],
    );
    let frame = rng.pick(&[0, 40_000, -1_000]);
    let start = start(rng, frame, speed);
    let (a_lo, a_hi) = ends(m.limits().accel, (-12.0, 12.0));
    let accel = rng.uniform(a_lo * 1.3 - 0.5, a_hi * 1.3 + 0.5);
    let steer = match rng.below(6) {
        0 => 0.0,
        _ => rng.uniform(-1.2, 1.2),
    };
    Draw::new(start, VehicleAction::new(accel, steer), interval(rng))
}

/// `count` cases seeded by `seed` at the noise levels of this file.
fn cases(seed: u64, count: usize) -> Cases<'static> {
    Cases::new(seed, count, &LEVELS, perturb)
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    assert_noisy_own_transitions_accepted(cases(0x5EED_1311, 10_000), model, draw, 1, 9_000);
}

/// The reach from a recorded speed `v` with speed noise `dv` over `t` s: the largest travel
/// `∫ min(v_max, |v| + dv + a t)` and the largest speed change `a t`, `a` the largest
/// acceleration magnitude. Euler's left sums go up to `h` times the fall of `|v|` (at most
/// `|v| + dv`) further than the integral.
fn reach(m: &SingleTrackKinematics, v: f64, dv: f64, t: f64) -> (f64, f64) {
    let (a, v_max) = (magnitude(m.limits().accel), magnitude(m.limits().speed));
    let mut travel = ((v.abs() + dv) * t + 0.5 * a * t * t).min(v_max * t);
    if m.params().backend == SingleTrackBackend::Euler {
        travel += f64::from(m.delta_t()) / 1000.0 * (v.abs() + dv).min(v_max);
    }
    (travel, a * t)
}

/// The end state `b` of the recorded `a → b` moved beyond the reach plus twice the noise: a
/// teleport, a speed jump either way, a turn beyond the largest yaw rate per unit speed times
/// the largest travel.
fn spoil(m: &SingleTrackKinematics, r: &RecordedTransition, rng: &mut Rng) -> Vec<Spoiled> {
    let (a, b, noise, interval) = (&r.start, &r.end, &r.noise, r.interval);
    let t = f64::from(interval) / 1000.0;
    let (travel, dv_max) = reach(m, a.speed, noise.speed, t);
    let mut out = Vec::new();
    if travel.is_finite() {
        out.push(Spoiled::teleport(rng, a, b, travel, noise));
    }
    if dv_max.is_finite() {
        let sign = rng.sign();
        let jump = beyond(dv_max, noise.speed);
        let state = State::new(b.frame, b.x(), b.y(), b.heading, a.speed + sign * jump);
        out.push(Spoiled::new("speed jump", jump, state));
    }
    let turn = beyond(m.max_yaw_per_speed() * travel, noise.heading);
    if turn < PI {
        let sign = rng.sign();
        let state = State::new(b.frame, b.x(), b.y(), a.heading + sign * turn, b.speed);
        out.push(Spoiled::new("turn", turn, state));
    }
    out
}

#[test]
fn impossible_transitions_beyond_reach_plus_twice_the_noise_are_rejected() {
    let cases = cases(0x5EED_1312, 3_000);
    assert_three_kinds_rejected(cases, model, draw, &mut spoil, 1_000);
}

#[test]
fn tighter_limits_never_accept_more() {
    let p = SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5);
    let loose: SingleTrackKinematics = bounded(p, 0.6, 40.0, (-9.0, 4.0));
    let tight: SingleTrackKinematics = bounded(p, 0.3, 15.0, (-5.0, 2.0));
    assert_tighter_never_accepts_more(
        cases(0x5EED_1313, 10_000),
        [&tight, &loose],
        draw,
        nudge_pose,
        1_000,
    );
}
