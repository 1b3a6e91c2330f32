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

use core::f64::consts::{PI, TAU};

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::{
    Check, Decision, Noise, SingleTrackDynamics, SingleTrackDynamicsParams,
};
use kinetics2d_state::{DVec2, PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_verify::{Verifier, heading_change};

/// `SplitMix64`: a tiny seeded generator, so that the cases are the same on every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        #[allow(clippy::cast_precision_loss)]
        let u = (self.next() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        #[allow(clippy::cast_possible_truncation)]
        let i = (self.next() % items.len() as u64) as usize;
        items[i]
    }
    fn below(&mut self, n: u32) -> u32 {
        #[allow(clippy::cast_possible_truncation)]
        let v = (self.next() % u64::from(n)) as u32;
        v
    }
}

/// Noise levels: none, and position / heading / speed (yaw rate, slip) of 1 cm to 50 cm.
const LEVELS: [Noise; 5] = [
    Noise::NONE,
    Noise {
        yaw_rate: 0.02,
        slip_angle: 0.005,
        ..Noise::new(0.01, 0.01, 0.05)
    },
    Noise {
        yaw_rate: 0.05,
        slip_angle: 0.01,
        ..Noise::new(0.05, 0.02, 0.2)
    },
    Noise {
        yaw_rate: 0.1,
        slip_angle: 0.02,
        ..Noise::new(0.1, 0.05, 0.5)
    },
    Noise {
        yaw_rate: 0.3,
        slip_angle: 0.05,
        ..Noise::new(0.5, 0.1, 1.0)
    },
];

fn perturb(rng: &mut Rng, state: &State, noise: &Noise) -> State {
    let r = noise.position * rng.uniform(0.0, 1.0).sqrt();
    let a = rng.uniform(0.0, TAU);
    let mut s = State::new(
        state.frame,
        state.position.x + r * a.cos(),
        state.position.y + r * a.sin(),
        state.heading + rng.uniform(-noise.heading, noise.heading),
        state.speed + rng.uniform(-noise.speed, noise.speed),
    );
    s.yaw_rate = state
        .yaw_rate
        .map(|v| v + rng.uniform(-noise.yaw_rate, noise.yaw_rate));
    s.slip_angle = state
        .slip_angle
        .map(|v| v + rng.uniform(-noise.slip_angle, noise.slip_angle));
    s
}

fn model(rng: &mut Rng) -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: rng.pick(&[RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(-0.9, 0.9)]),
        speed_range: rng.pick(&[RangeSpec::Pair(0.0, 50.0), RangeSpec::Pair(-5.0, 30.0)]),
        accel_range: rng.pick(&[RangeSpec::Pair(-8.0, 3.0), RangeSpec::Pair(-11.5, 11.5)]),
        delta_t: rng.pick(&[None, Some(2), Some(10)]),
        backend: rng.pick(&[
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Euler,
        ]),
        ..rng.pick(&[
            SingleTrackDynamicsParams::default(),
            SingleTrackDynamicsParams::bmw_320i(),
            SingleTrackDynamicsParams::vw_vanagon(),
        ])
    })
    .unwrap()
}

fn start_and_action(
    rng: &mut Rng,
    m: &SingleTrackDynamics,
    carried: bool,
) -> (State, VehicleAction) {
    let (v_lo, v_hi) = m
        .limits()
        .speed
        .map_or((-5.0, 40.0), |r| (r.min(), r.max()));
    let speed = match rng.below(8) {
        0 => v_lo,
        1 => v_hi,
        2 => rng.uniform(0.0, 2.0).clamp(v_lo, v_hi),
        _ => rng.uniform(v_lo, v_hi),
    };
    let mut start = State::new(
        0,
        rng.uniform(-1e3, 1e3),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-7.0, 7.0),
        speed,
    );
    if carried {
        start = start
            .with_yaw_rate(rng.uniform(-0.5, 0.5))
            .with_slip_angle(rng.uniform(-0.05, 0.05));
    }
    let (a_lo, a_hi) = m
        .limits()
        .accel
        .map_or((-10.0, 10.0), |r| (r.min(), r.max()));
    let accel = rng.uniform(a_lo * 1.2, a_hi * 1.2);
    let steer = rng.uniform(-1.0, 1.0);
    (start, VehicleAction::new(accel, steer))
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    let mut rng = Rng(0x5EED_1321);
    let mut reproduced = 0;
    for case in 0..10_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, &m, carried);
        let any = 1 + rng.below(400);
        let interval = rng.pick(&[20, 40, 100, 200, 400, any]);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, mut b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        if !carried {
            // Data without yaw rate and slip angle: the end state's are not recorded either.
            b.yaw_rate = None;
            b.slip_angle = None;
        }
        let t = m
            .check_transition_with(&b, &a, Some(interval), &noise)
            .unwrap();
        assert!(
            t.valid,
            "case {case}: {:?} noise {noise:?}\naction {action:?} over {interval} ms\ntrue \
             {start:?} -> {next:?}\nrecorded {a:?} -> {b:?}\n{t:?}",
            m.params()
        );
        if t.decided_by == Decision::Reproduced {
            reproduced += 1;
        }
    }
    eprintln!("reproduced {reproduced}");
    assert!(reproduced > 8_500, "{reproduced}");
}

/// The model's own largest turn from `a` over `interval`: full steering either way at a grid of
/// accelerations, from the recorded start and its yaw rate and slip angle at the ends of their
/// noise.
fn own_turn(m: &SingleTrackDynamics, a: &State, interval: u32, noise: &Noise) -> f64 {
    let (lo, hi) = m
        .limits()
        .accel
        .map_or((-10.0, 10.0), |r| (r.min(), r.max()));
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

#[test]
fn impossible_transitions_are_rejected() {
    let mut rng = Rng(0x5EED_1322);
    let (mut teleports, mut jumps, mut turns) = (0, 0, 0);
    for case in 0..2_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let interval = rng.pick(&[20, 40, 100, 200, 400]);
        let t = f64::from(interval) / 1000.0;
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, &m, carried);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        let a_max = m
            .limits()
            .accel
            .map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()));
        let v_max = m
            .limits()
            .speed
            .map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()));
        let h = f64::from(m.delta_t()) / 1000.0;
        let mut travel = ((a.speed.abs() + noise.speed) * t + 0.5 * a_max * t * t).min(v_max * t);
        if m.params().backend == SingleTrackBackend::Euler {
            travel += h * (a.speed.abs() + noise.speed);
        }
        let dir = rng.uniform(-PI, PI);
        let far = (travel + 2.0 * noise.position) * 1.001 + 1e-6;
        let teleport = State {
            position: a.position + DVec2::new(far * dir.cos(), far * dir.sin()),
            ..b
        };
        let v = m
            .check_transition_with(&teleport, &a, Some(interval), &noise)
            .unwrap();
        assert!(
            !v.valid,
            "case {case}: teleport {far} m over {interval} ms: {v:?}"
        );
        teleports += 1;
        let jump = (a_max * t + 2.0 * noise.speed) * 1.001 + 1e-6;
        let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
        let jumped = State {
            speed: a.speed + sign * jump,
            ..b
        };
        let v = m
            .check_transition_with(&jumped, &a, Some(interval), &noise)
            .unwrap();
        assert!(
            !v.valid,
            "case {case}: speed jump {jump} m/s over {interval} ms: {v:?}"
        );
        jumps += 1;
        // Heading jumps where the bound is stated: 20 m/s and more over at most 100 ms in
        // sub-steps of 5 ms.
        if a.speed - noise.speed >= 20.0 && interval <= 100 && m.delta_t() <= 5 {
            let turn = 2.0 * own_turn(&m, &a, interval, &noise) + 2.0 * noise.heading;
            if turn < PI {
                let turned = State {
                    heading: a.heading + sign * turn,
                    ..b
                };
                let v = m
                    .check_transition_with(&turned, &a, Some(interval), &noise)
                    .unwrap();
                assert!(
                    !v.valid,
                    "case {case}: turn {turn} rad over {interval} ms: {v:?}\n{:?} {noise:?}\n{a:?}",
                    m.params()
                );
                turns += 1;
            }
        }
    }
    eprintln!("{teleports} {jumps} {turns}");
    assert!(turns > 100, "{teleports} {jumps} {turns}");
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
    let mut rng = Rng(0x5EED_1323);
    let build = |steer: f64, speed: f64, accel: (f64, f64)| {
        SingleTrackDynamics::new(SingleTrackDynamicsParams {
            steer_range: RangeSpec::Pair(-steer, steer),
            speed_range: RangeSpec::Pair(0.0, speed),
            accel_range: RangeSpec::Pair(accel.0, accel.1),
            ..SingleTrackDynamicsParams::bmw_320i()
        })
        .unwrap()
    };
    let loose = build(0.6, 40.0, (-9.0, 4.0));
    let tight = build(0.3, 20.0, (-5.0, 2.0));
    let (mut only_loose, mut both) = (0, 0);
    for case in 0..3_000 {
        let noise = rng.pick(&LEVELS);
        let producer = if rng.below(2) == 0 { &loose } else { &tight };
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, producer, carried);
        let interval = rng.pick(&[20, 40, 100, 200, 400]);
        let next = producer.step(&start, action, Some(interval)).unwrap().state;
        let (a, mut b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        match rng.below(4) {
            0 => b.position += DVec2::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)),
            1 => b.heading += rng.uniform(-0.2, 0.2),
            2 => b.speed += rng.uniform(-1.0, 1.0),
            _ => {}
        }
        // The verdict is the necessary conditions' (the search only labels an acceptance):
        // checked on every tenth case, the bounds decide the rest.
        let valid = |m: &_| {
            let mut out = Vec::new();
            Verifier::check_bounds_with(m, &b, &a, interval, &noise, &mut out).unwrap();
            if case % 10 == 0 {
                let full = Verifier::check_transition_with(m, &b, &a, interval, &noise).unwrap();
                assert_eq!(full.valid, out.is_empty(), "case {case}: {full:?} {out:?}");
            }
            out.is_empty()
        };
        let (t, l) = (valid(&tight), valid(&loose));
        assert!(
            !t || l,
            "case {case}: tight rejects, loose accepts\n{a:?} -> {b:?}"
        );
        match (t, l) {
            (true, true) => both += 1,
            (false, true) => only_loose += 1,
            _ => {}
        }
    }
    eprintln!("{only_loose} {both}");
    assert!(only_loose > 300 && both > 300, "{only_loose} {both}");
}
