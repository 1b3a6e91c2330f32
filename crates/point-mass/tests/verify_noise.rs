//! Verification under measurement noise, sound in both directions:
//! - no false rejection: 10 000 of the model's own transitions with random noise inside the
//!   bounds added to both states are all accepted;
//! - no false acceptance of the plainly impossible: teleports, speed jumps and direction jumps
//!   beyond the reach plus twice the noise are rejected, at several noise levels and intervals
//!   of 20–400 ms;
//! - tighter limits never accept more.

use core::f64::consts::PI;

use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{Bounds, DVec2, PhysicsModel, RangeSpec, State};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::noise::{
    Cases, Draw, LEVELS, RecordedTransition, Spoiled, assert_noisy_own_transitions_accepted,
    assert_three_kinds_rejected, assert_tighter_never_accepts_more, beyond, interval,
    perturb_velocity,
};

fn model(rng: &mut Rng) -> PointMass {
    PointMass::new(PointMassParams {
        speed_range: rng.pick(&[
            RangeSpec::Pair(0.0, 3.0),
            RangeSpec::Pair(0.0, 7.0),
            RangeSpec::Pair(0.5, 3.0),
            RangeSpec::Unbounded,
        ]),
        accel_range: rng.pick(&[
            RangeSpec::Pair(0.0, 3.0),
            RangeSpec::Pair(0.0, 6.0),
            RangeSpec::Pair(1.0, 9.0),
            RangeSpec::Unbounded,
        ]),
        delta_t: rng.pick(&[None, Some(1), Some(10), Some(40)]),
        backend: rng.pick(&[PointMassBackend::Newton, PointMassBackend::Euler]),
        ..PointMassParams::default()
    })
    .unwrap()
}

/// A random state of `m` (speed inside the range, limits included) and an action that often
/// goes beyond the range, over a random interval.
fn draw(rng: &mut Rng, m: &PointMass) -> Draw<DVec2> {
    let (v_lo, v_hi) = m.limits().speed.map_or((0.0, 8.0), |r| (r.min(), r.max()));
    let speed = match rng.below(6) {
        0 => v_lo,
        1 => v_hi,
        _ => rng.uniform(v_lo, v_hi),
    };
    let dir = rng.uniform(-PI, PI);
    let start = State::new(
        rng.pick(&[0, 40_000, -1_000]),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-1e3, 1e3),
        dir,
        0.0,
    )
    .with_velocity(DVec2::new(speed * dir.cos(), speed * dir.sin()));
    let a_hi = m.limits().accel.map_or(8.0, Bounds::max) * 1.5;
    let a = rng.uniform(0.0, a_hi);
    let ad = rng.uniform(-PI, PI);
    Draw::new(start, DVec2::new(a * ad.cos(), a * ad.sin()), interval(rng))
}

/// `count` cases seeded by `seed` at the noise levels of this file.
fn cases(seed: u64, count: usize) -> Cases<'static> {
    Cases::new(seed, count, &LEVELS, perturb_velocity)
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    // Most are reproduced by an action from a start inside the noise; the rest passed every
    // necessary condition (a limit reached inside the interval, or noise the closed-form start
    // does not absorb).
    assert_noisy_own_transitions_accepted(cases(0x5EED_1301, 10_000), model, draw, 1, 9_000);
}

/// The largest distance the point mass can cover from a recorded speed `speed` with speed
/// noise `dv`: at most the speed limit, and at most `(speed + dv) T + a_max T²/2`.
fn reach(m: &PointMass, speed: f64, dv: f64, t: f64) -> f64 {
    let a = m.limits().accel.map_or(f64::INFINITY, Bounds::max);
    let v_max = m.limits().speed.map_or(f64::INFINITY, Bounds::max);
    ((speed + dv) * t + 0.5 * a * t * t).min(v_max * t)
}

/// A model with an acceleration range (the jumps are measured against it).
fn bounded_model(rng: &mut Rng) -> PointMass {
    let m = model(rng);
    if m.limits().accel.is_some() {
        return m;
    }
    PointMass::new(PointMassParams {
        accel_range: RangeSpec::Pair(0.0, 3.0),
        ..PointMassParams::default()
    })
    .unwrap()
}

/// The end state `b` of the recorded `a → b` moved beyond the reach plus twice the noise: a
/// teleport, a speed jump along the velocity (inside the speed range, so that it is the
/// acceleration that rejects it), and a turn of the velocity beyond its largest turn
/// (`asin(a_max T / v)` at the lowest speed within the noise).
fn spoil(m: &PointMass, r: &RecordedTransition, rng: &mut Rng) -> Vec<Spoiled> {
    let (a, b, noise, interval) = (&r.start, &r.end, &r.noise, r.interval);
    let a_max = m.limits().accel.map_or(f64::INFINITY, Bounds::max);
    let t = f64::from(interval) / 1000.0;
    let speed = a.velocity.length();
    let travel = reach(m, speed, noise.speed, t);
    let mut out = vec![Spoiled::teleport(rng, a, b, travel, noise)];
    let jump = beyond(a_max * t, noise.speed);
    let target = speed + jump;
    if target <= m.limits().speed.map_or(f64::INFINITY, Bounds::max) {
        let dir = a
            .velocity
            .normalize_or(DVec2::new(a.heading.cos(), a.heading.sin()));
        let state = State {
            position: a.position + (a.velocity + dir * target) * (0.5 * t),
            ..*b
        }
        .with_velocity(dir * target);
        out.push(Spoiled::new("speed jump", jump, state));
    }
    let low = speed - noise.speed;
    if low > 2.0 * a_max * t {
        let turn = beyond((a_max * t / low).asin(), noise.heading);
        if turn < PI {
            let v1 = a.velocity.rotate(DVec2::from_angle(rng.sign() * turn));
            let state = State {
                position: a.position + (a.velocity + v1) * (0.5 * t),
                ..*b
            }
            .with_velocity(v1);
            out.push(Spoiled::new("turn", turn, state));
        }
    }
    out
}

#[test]
fn impossible_transitions_beyond_reach_plus_twice_the_noise_are_rejected() {
    let cases = cases(0x5EED_1302, 3_000);
    assert_three_kinds_rejected(cases, bounded_model, draw, &mut spoil, 300);
}

#[test]
fn tighter_limits_never_accept_more() {
    let build = |speed: f64, accel: f64| {
        PointMass::new(PointMassParams {
            speed_range: RangeSpec::Pair(0.0, speed),
            accel_range: RangeSpec::Pair(0.0, accel),
            ..PointMassParams::default()
        })
        .unwrap()
    };
    let (loose, tight) = (build(7.0, 6.0), build(3.0, 3.0));
    // Nudged now and then beyond the noise.
    let nudge = |rng: &mut Rng, b: &mut State| {
        if rng.below(3) == 0 {
            b.position += DVec2::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
        }
    };
    assert_tighter_never_accepts_more(
        cases(0x5EED_1303, 20_000),
        [&tight, &loose],
        draw,
        nudge,
        1_000,
    );
}
