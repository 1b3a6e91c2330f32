//! Verification of the dynamic model under measurement noise:
//! - no false rejection: 10 000 of the model's own transitions (carried yaw rate and slip or
//!   none) with random noise inside the bounds added to both states are all accepted;
//! - teleports and speed jumps beyond the reach plus twice the noise are rejected at every
//!   noise level and interval of 20–400 ms; heading jumps beyond the model's own largest turn
//!   (full steering at every acceleration of a grid) are rejected where its heading bound holds
//!   and is within the stated factor of that turn (docs/verification.md): twice that turn at
//!   20 m/s and more over up to 100 ms in the default 5 ms sub-steps; the 1.2 rad in 100 ms at 10 m/s (a passenger
//!   car's limits), and steering twice the range at 20 m/s and more, are rejected;
//! - tighter limits never accept more.

use core::f64::consts::PI;
use kinetics2d_single_track_dynamics::Verifier as _;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::{
    Check, Noise, SingleTrackDynamics, SingleTrackDynamicsParams,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::{ends, magnitude};
use kinetics2d_testkit::models::{MOSTLY_RK4, bounded, random_single_track};
use kinetics2d_testkit::noise::{
    Cases, Draw, INTERVALS, RecordedTransition, Spoiled, assert_impossible_rejected,
    assert_noisy_own_transitions_accepted, assert_tighter_never_accepts_more, beyond, count_of,
    level, nudge_pose, perturb, start,
};
use kinetics2d_testkit::verify::random_speed;
use kinetics2d_verify::heading_change;

/// Noise levels: none, and position / heading / speed (yaw rate, slip) of 1 cm to 50 cm.
const LEVELS: [Noise; 5] = [
    Noise::NONE,
    level([0.01, 0.01, 0.05], [0.02, 0.005], 0.0),
    level([0.05, 0.02, 0.2], [0.05, 0.01], 0.0),
    level([0.1, 0.05, 0.5], [0.1, 0.02], 0.0),
    level([0.5, 0.1, 1.0], [0.3, 0.05], 0.0),
];

/// The steer, speed and accel ranges the random models draw from.
const RANGES: [&[RangeSpec]; 3] = [
    &[RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(-0.9, 0.9)],
    &[RangeSpec::Pair(0.0, 50.0), RangeSpec::Pair(-5.0, 30.0)],
    &[RangeSpec::Pair(-8.0, 3.0), RangeSpec::Pair(-11.5, 11.5)],
];

/// The default parameters, the BMW 320i or the VW Vanagon with ranges of [`RANGES`], the
/// default sub-step, 2 or 10 ms, RK4 or (one time in three) Euler.
fn model(rng: &mut Rng) -> SingleTrackDynamics {
    random_single_track(
        rng,
        RANGES,
        &[None, Some(2), Some(10)],
        &MOSTLY_RK4,
        |rng| {
            rng.pick(&[
                SingleTrackDynamicsParams::default(),
                SingleTrackDynamicsParams::bmw_320i(),
                SingleTrackDynamicsParams::vw_vanagon(),
            ])
        },
    )
}

/// A random state of `m` (speed inside the range, its limits included; yaw rate and slip angle
/// carried one time in two) and an action often beyond the ranges, over one of 20, 40, 100, 200
/// and 400 ms or 1 to 400 ms.
fn draw(rng: &mut Rng, m: &SingleTrackDynamics) -> Draw<VehicleAction> {
    let carried = rng.chance(0.5);
    // On either end or below 2 m/s (three times in eight), or any.
    let speed = random_speed(
        rng,
        ends(m.limits().speed, (-5.0, 40.0)),
        [
            |_, lo, _| lo,
            |_, _, hi| hi,
            |rng, lo, hi| rng.uniform(0.0, 2.0).clamp(lo, hi),
        ],
    );
    let mut start = start(rng, 0, speed);
    if carried {
        start = start
            .with_yaw_rate(rng.uniform(-0.5, 0.5))
            .with_slip_angle(rng.uniform(-0.05, 0.05));
    }
    let (a_lo, a_hi) = ends(m.limits().accel, (-10.0, 10.0));
    let accel = rng.uniform(a_lo * 1.2, a_hi * 1.2);
    let steer = rng.uniform(-1.0, 1.0);
    let any = 1 + rng.below(400);
    Draw::new(
        start,
        VehicleAction::new(accel, steer),
        rng.pick(&[20, 40, 100, 200, 400, any]),
    )
    .with_rates_recorded(carried)
}

/// `count` cases seeded by `seed` at the noise levels of this file.
fn cases(seed: u64, count: usize) -> Cases<'static> {
    Cases::new(seed, count, &LEVELS, perturb)
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    assert_noisy_own_transitions_accepted(cases(0x5EED_1321, 10_000), model, draw, 1, 8_500);
}

/// The model's own largest turn from `a` over `interval`: full steering either way at a grid of
/// accelerations, from the recorded start and its yaw rate and slip angle at the ends of their
/// noise.
fn own_turn(m: &SingleTrackDynamics, a: &State, interval: u32, noise: &Noise) -> f64 {
    let (lo, hi) = ends(m.limits().accel, (-10.0, 10.0));
    let d = m.limits().steer.map_or(1.0, kinetics2d_state::Bounds::max);
    let mut starts = vec![*a];
    if let (Some(r), Some(b)) = (a.yaw_rate, a.slip_angle) {
        for (dr, db) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
            starts.push(
                a.with_yaw_rate(r + dr * noise.yaw_rate)
                    .with_slip_angle(b + db * noise.slip_angle),
            );
        }
    }
    let mut most = 0.0f64;
    for s in &starts {
        for k in 0..=4 {
            let accel = lo + (hi - lo) * f64::from(k) / 4.0;
            for steer in [-d, d] {
                let n = m
                    .step(s, VehicleAction::new(accel, steer), Some(interval))
                    .unwrap()
                    .state;
                most = most.max(heading_change(a.heading, n.heading).abs());
            }
        }
    }
    most
}

/// The end state `b` of the recorded `a → b` moved beyond the reach plus twice the noise: a
/// teleport and a speed jump either way, at every noise level and interval; a turn of twice
/// the model's own largest turn plus twice the noise where the heading bound is stated (20 m/s
/// and more over at most 100 ms in sub-steps of 5 ms).
fn spoil(m: &SingleTrackDynamics, r: &RecordedTransition, rng: &mut Rng) -> Vec<Spoiled> {
    let (a, b, noise, interval) = (&r.start, &r.end, &r.noise, r.interval);
    let t = f64::from(interval) / 1000.0;
    let (a_max, v_max) = (magnitude(m.limits().accel), magnitude(m.limits().speed));
    let h = f64::from(m.delta_t()) / 1000.0;
    let mut travel = ((a.speed.abs() + noise.speed) * t + 0.5 * a_max * t * t).min(v_max * t);
    if m.params().backend == SingleTrackBackend::Euler {
        travel += h * (a.speed.abs() + noise.speed);
    }
    let teleport = Spoiled::teleport(rng, a, b, travel, noise);
    let jump = beyond(a_max * t, noise.speed);
    let sign = rng.sign();
    let mut out = vec![
        teleport,
        Spoiled::speed_jump(b, a.speed + sign * jump, jump),
    ];
    if a.speed - noise.speed >= 20.0 && interval <= 100 && m.delta_t() <= 5 {
        let turn = 2.0 * own_turn(m, a, interval, noise) + 2.0 * noise.heading;
        if turn < PI {
            out.push(Spoiled::turn(b, a.heading + sign * turn, turn));
        }
    }
    out
}

#[test]
fn impossible_transitions_are_rejected() {
    let cases = cases(0x5EED_1322, 2_000);
    let counts = assert_impossible_rejected(cases, &INTERVALS, model, draw, &mut spoil);
    assert!(count_of(&counts, "turn") > 100, "{counts:?}");
}

#[test]
fn a_heading_jump_of_1_2_rad_in_100_ms_at_10_m_s_is_rejected() {
    // The passenger car of ../shared/research/real-data.md.
    let m = SingleTrackDynamics::new(SingleTrackDynamicsParams {
        lf: 1.3,
        lr: 1.5,
        steer_range: RangeSpec::Pair(-0.6, 0.6),
        speed_range: RangeSpec::Pair(0.0, 50.0),
        accel_range: RangeSpec::Pair(-9.0, 4.0),
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap();
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let next = m
        .step(&last, VehicleAction::new(0.0, 0.0), None)
        .unwrap()
        .state;
    for carried in [false, true] {
        let mut jumped = next;
        jumped.heading += 1.2;
        if !carried {
            jumped.yaw_rate = None;
            jumped.slip_angle = None;
        }
        for noise in [Noise::NONE, Noise::new(0.1, 0.05, 0.5)] {
            let t = m
                .check_transition_with(&jumped, &last, None, &noise)
                .unwrap();
            assert_eq!(
                t.rejected_by().map(|v| v.check),
                Some(Check::Heading),
                "{t:?}"
            );
        }
    }
}

#[test]
fn out_of_range_steering_at_speed_is_rejected() {
    // tactics2d's test steps with steering beyond the range unclipped: a model with twice the
    // range produces the transitions, the model with the range must reject them.
    for params in [
        SingleTrackDynamicsParams::default(),
        SingleTrackDynamicsParams::bmw_320i(),
    ] {
        let m = SingleTrackDynamics::new(SingleTrackDynamicsParams {
            steer_range: RangeSpec::Pair(-0.3, 0.3),
            accel_range: RangeSpec::Pair(-8.0, 3.0),
            ..params
        })
        .unwrap();
        let wide = SingleTrackDynamics::new(SingleTrackDynamicsParams {
            steer_range: RangeSpec::Pair(-0.6, 0.6),
            accel_range: RangeSpec::Pair(-8.0, 3.0),
            ..params
        })
        .unwrap();
        for v in [20.0, 30.0, 40.0] {
            for interval in [20, 50, 100] {
                let last = State::new(0, 0.0, 0.0, 0.0, v)
                    .with_yaw_rate(0.0)
                    .with_slip_angle(0.0);
                let inside = m
                    .step(&last, VehicleAction::new(0.0, 0.3), Some(interval))
                    .unwrap()
                    .state;
                assert!(m.check_transition(&inside, &last, None).unwrap().valid);
                let beyond = wide
                    .step(&last, VehicleAction::new(0.0, 0.6), Some(interval))
                    .unwrap()
                    .state;
                let t = m.check_transition(&beyond, &last, None).unwrap();
                assert!(!t.valid, "{v} m/s over {interval} ms: {t:?}");
            }
        }
    }
}

#[test]
fn tighter_limits_never_accept_more() {
    let p = SingleTrackDynamicsParams::bmw_320i();
    let loose: SingleTrackDynamics = bounded(p, 0.6, 40.0, (-9.0, 4.0));
    let tight: SingleTrackDynamics = bounded(p, 0.3, 20.0, (-5.0, 2.0));
    assert_tighter_never_accepts_more(
        cases(0x5EED_1323, 3_000),
        [&tight, &loose],
        draw,
        nudge_pose,
        300,
    );
}
