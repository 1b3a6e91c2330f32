//! Verification of the drift model under measurement noise:
//! - no false rejection: 10 000 of the model's own transitions (carried yaw rate, slip and wheel
//!   speeds, or none) with random noise inside the bounds added to both states all pass the
//!   necessary conditions (the verdict) over 20–40 ms; the full verdict with the search runs
//!   on every 50th;
//! - teleports, speed jumps and heading jumps beyond the friction bound's reach plus twice the
//!   noise are rejected at every noise level and interval of 20–200 ms (the friction bound is
//!   itself a factor of a few above what the tire gives: docs/verification.md);
//! - tighter limits never accept more.

use core::f64::consts::{FRAC_PI_2, PI};

use kinetics2d_single_track_drift::{Noise, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{DVec2, G, PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::ends;
use kinetics2d_testkit::models::{BACKENDS, bounded, random_single_track};
use kinetics2d_testkit::noise::{
    Cases, Draw, INTERVALS, RecordedTransition, Spoiled, assert_impossible_rejected,
    assert_noisy_own_transitions_accepted, assert_tighter_never_accepts_more, beyond, count_of,
    level, perturb, start,
};

/// Noise levels: none, and position / heading / speed (yaw rate, slip, wheel speeds) of 1 cm
/// to 50 cm.
const LEVELS: [Noise; 4] = [
    Noise::NONE,
    level([0.01, 0.01, 0.05], [0.02, 0.005], 0.5),
    level([0.1, 0.05, 0.5], [0.1, 0.02], 2.0),
    level([0.5, 0.1, 1.0], [0.3, 0.05], 5.0),
];

fn model(rng: &mut Rng) -> SingleTrackDrift {
    model_with(rng, &[None, Some(10), Some(20)])
}

/// The steer, speed and accel ranges the random models draw from.
const RANGES: [&[RangeSpec]; 3] = [
    &[RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(-1.066, 1.066)],
    &[RangeSpec::Pair(0.0, 45.0), RangeSpec::Pair(0.0, 20.0)],
    &[RangeSpec::Pair(-11.5, 11.5), RangeSpec::Pair(-8.0, 3.0)],
];

/// The BMW 320i with ranges of [`RANGES`], a sub-step of `delta_t`, RK4 or Euler.
fn model_with(rng: &mut Rng, delta_t: &[Option<i64>]) -> SingleTrackDrift {
    random_single_track(rng, RANGES, delta_t, &BACKENDS, |_| {
        SingleTrackDriftParams::bmw_320i()
    })
}

/// A random state of `m` (yaw rate, slip angle and wheel speeds near rolling carried one time in
/// two) and an action often beyond the ranges, over one of `intervals`.
fn draw_over(rng: &mut Rng, m: &SingleTrackDrift, intervals: &[u32]) -> Draw<VehicleAction> {
    let carried = rng.chance(0.5);
    let v_hi = m.limits().speed.map_or(45.0, kinetics2d_state::Bounds::max);
    let speed = match rng.below(6) {
        0 => 0.0,
        1 => v_hi,
        _ => rng.uniform(2.0, v_hi),
    };
    let mut start = start(rng, 0, speed);
    if carried {
        let roll = speed / m.params().radius;
        start = start
            .with_yaw_rate(rng.uniform(-0.5, 0.5))
            .with_slip_angle(rng.uniform(-0.05, 0.05))
            .with_wheel_speeds(
                roll * rng.uniform(0.95, 1.05),
                roll * rng.uniform(0.95, 1.05),
            );
    }
    let (a_lo, a_hi) = ends(m.limits().accel, (-11.5, 11.5));
    Draw::new(
        start,
        VehicleAction::new(rng.uniform(a_lo * 1.2, a_hi * 1.2), rng.uniform(-1.2, 1.2)),
        rng.pick(intervals),
    )
    .with_rates_recorded(carried)
}

/// [`draw_over`] 20, 40, 100 and 200 ms.
fn draw(rng: &mut Rng, m: &SingleTrackDrift) -> Draw<VehicleAction> {
    draw_over(rng, m, &[20, 40, 100, 200])
}

/// `count` cases seeded by `seed` at the noise levels of this file.
fn cases(seed: u64, count: usize) -> Cases<'static> {
    Cases::new(seed, count, &LEVELS, perturb)
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    // Sub-steps of 10–20 ms over 20–40 ms, the search on every 50th: the drift step is costly
    // in debug builds.
    assert_noisy_own_transitions_accepted(
        cases(0x5EED_1331, 10_000),
        |rng| model_with(rng, &[Some(10), Some(20)]),
        |rng, m| draw_over(rng, m, &[20, 30, 40]),
        50,
        150,
    );
}

/// The end state `b` of the recorded `a → b` moved beyond the friction bound's reach
/// (`|v̇| ≤ a_max + μ̂ g`) plus twice the noise: a teleport, a speed jump either way (inside the
/// speed range), and a turn beyond the friction bound on the heading (docs/verification.md,
/// drift model).
fn spoil(m: &SingleTrackDrift, r: &RecordedTransition, rng: &mut Rng) -> Vec<Spoiled> {
    let (a, b, noise, interval) = (&r.start, &r.end, &r.noise, r.interval);
    let t = f64::from(interval) / 1000.0;
    let a_cmd = m
        .limits()
        .accel
        .map_or(0.0, |r| r.min().abs().max(r.max().abs()));
    let reach_a = a_cmd + m.friction_bound() * G;
    let v_top = m
        .limits()
        .speed
        .map_or(f64::INFINITY, kinetics2d_state::Bounds::max);
    #[allow(clippy::cast_precision_loss)]
    let h = m.params().delta_t.unwrap_or(5) as f64 / 1000.0;
    let fastest = (a.speed.abs() + noise.speed).max(b.speed.abs() + noise.speed) + reach_a * t;
    let travel = fastest.min(v_top + reach_a * h) * t;
    let mut out = vec![Spoiled::teleport(rng, a, b, travel, noise)];
    let sign = rng.sign();
    let target = a.speed + sign * beyond(reach_a * t, noise.speed);
    if (0.0..=v_top).contains(&target) {
        out.push(Spoiled::speed_jump(b, target, target - a.speed));
    }
    let d_max = m.limits().steer.map_or(1.0, kinetics2d_state::Bounds::max);
    if d_max < FRAC_PI_2 {
        let c_l = m.params().lf + m.params().lr;
        let tan = d_max.tan();
        let yaw_kin = travel / t * tan / c_l;
        let yaw0 = a.yaw_rate.map_or(yaw_kin, |r| r.abs() + noise.yaw_rate);
        let p = m.params();
        let yaw_acc =
            m.friction_bound() * p.mass * G * (2.0 * p.lf + p.lr) / p.i_z + a_cmd * tan / c_l;
        let turn = beyond((yaw0 + yaw_acc * t).max(yaw_kin) * t, noise.heading);
        if turn < PI {
            out.push(Spoiled::turn(b, a.heading + sign * turn, turn));
        }
    }
    out
}

#[test]
fn impossible_transitions_beyond_the_friction_reach_are_rejected() {
    let cases = cases(0x5EED_1332, 600);
    let counts = assert_impossible_rejected(cases, &INTERVALS[..4], model, draw, &mut spoil);
    assert!(count_of(&counts, "turn") > 100, "{counts:?}");
}

#[test]
fn tighter_limits_never_accept_more() {
    let p = SingleTrackDriftParams::bmw_320i();
    let loose: SingleTrackDrift = bounded(p, 0.6, 40.0, (-9.0, 4.0));
    let tight: SingleTrackDrift = bounded(p, 0.3, 20.0, (-5.0, 2.0));
    // Nudged far: the drift model's bounds are loose (docs/verification.md).
    let nudge = |rng: &mut Rng, b: &mut State| match rng.below(4) {
        0 => b.position += DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)),
        1 => b.heading += rng.uniform(-1.0, 1.0),
        2 => b.speed += rng.uniform(-3.0, 3.0),
        _ => {}
    };
    assert_tighter_never_accepts_more(cases(0x5EED_1333, 600), [&tight, &loose], draw, nudge, 30);
}
