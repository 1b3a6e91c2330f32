//! Verification under measurement noise, sound in both directions:
//! - no false rejection: 10 000 of the model's own transitions with random noise inside the
//!   bounds added to both states are all accepted, most of them reproduced;
//! - no false acceptance of the plainly impossible: teleports, speed jumps and heading jumps
//!   beyond the reach plus twice the noise are rejected, at several noise levels and intervals
//!   of 20–400 ms;
//! - tighter limits never accept more.

use core::f64::consts::{PI, TAU};

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{
    Decision, Noise, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{DVec2, PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_verify::Verifier;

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

/// Noise levels: none, and position / heading / speed of 1 cm to 50 cm.
const LEVELS: [Noise; 6] = [
    Noise::NONE,
    Noise::new(0.01, 0.01, 0.05),
    Noise::new(0.05, 0.02, 0.2),
    Noise::new(0.1, 0.05, 0.5),
    Noise::new(0.2, 0.1, 1.0),
    Noise::new(0.5, 0.3, 0.3),
];

/// `state` moved by a random error inside `noise`: the position within the disc, the heading
/// and the speed within theirs.
fn perturb(rng: &mut Rng, state: &State, noise: &Noise) -> State {
    let r = noise.position * rng.uniform(0.0, 1.0).sqrt();
    let a = rng.uniform(0.0, TAU);
    State::new(
        state.frame,
        state.position.x + r * a.cos(),
        state.position.y + r * a.sin(),
        state.heading + rng.uniform(-noise.heading, noise.heading),
        state.speed + rng.uniform(-noise.speed, noise.speed),
    )
}

fn model(rng: &mut Rng) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: rng.pick(&[
            RangeSpec::Pair(-0.6, 0.6),
            RangeSpec::Pair(-1.066, 1.066),
            RangeSpec::Pair(-0.2, 0.5),
            RangeSpec::Unbounded,
        ]),
        speed_range: rng.pick(&[
            RangeSpec::Pair(0.0, 50.0),
            RangeSpec::Pair(-5.0, 30.0),
            RangeSpec::Pair(0.0, 15.0),
            RangeSpec::Unbounded,
        ]),
        accel_range: rng.pick(&[
            RangeSpec::Pair(-9.0, 4.0),
            RangeSpec::Pair(-5.0, 3.0),
            RangeSpec::Pair(1.0, 3.0),
            RangeSpec::Unbounded,
        ]),
        delta_t: rng.pick(&[None, Some(1), Some(10), Some(33)]),
        backend: rng.pick(&[
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Euler,
        ]),
        ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
    .unwrap()
}

/// A random state of `m` (speed inside the range, its limits included) and an action that often
/// goes beyond the ranges.
fn start_and_action(rng: &mut Rng, m: &SingleTrackKinematics) -> (State, VehicleAction) {
    let (v_lo, v_hi) = m
        .limits()
        .speed
        .map_or((-10.0, 40.0), |r| (r.min(), r.max()));
    let speed = match rng.below(8) {
        0 => v_lo,
        1 => v_hi,
        2 => 0.0_f64.clamp(v_lo, v_hi),
        _ => rng.uniform(v_lo, v_hi),
    };
    let start = State::new(
        rng.pick(&[0, 40_000, -1_000]),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-7.0, 7.0),
        speed,
    );
    let (a_lo, a_hi) = m
        .limits()
        .accel
        .map_or((-12.0, 12.0), |r| (r.min(), r.max()));
    let accel = rng.uniform(a_lo * 1.3 - 0.5, a_hi * 1.3 + 0.5);
    let steer = match rng.below(6) {
        0 => 0.0,
        _ => rng.uniform(-1.2, 1.2),
    };
    (start, VehicleAction::new(accel, steer))
}

fn interval(rng: &mut Rng) -> u32 {
    match rng.below(5) {
        0 => rng.pick(&[20, 40, 100, 200, 400]),
        1 => 1 + rng.below(20),
        _ => 20 + rng.below(381),
    }
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    let mut rng = Rng(0x5EED_1311);
    let mut reproduced = 0;
    for case in 0..10_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let (start, action) = start_and_action(&mut rng, &m);
        let interval = interval(&mut rng);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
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
    assert!(reproduced > 9_000, "{reproduced}");
}

/// The reach from a recorded speed `v` with speed noise `dv` over `t` s: the largest travel
/// `∫ min(v_max, |v| + dv + a t)` and the largest speed change `a t`, `a` the largest
/// acceleration magnitude. Euler's left sums go up to `h` times the fall of `|v|` (at most
/// `|v| + dv`) further than the integral.
fn reach(m: &SingleTrackKinematics, v: f64, dv: f64, t: f64) -> (f64, f64) {
    let a = m
        .limits()
        .accel
        .map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()));
    let v_max = m
        .limits()
        .speed
        .map_or(f64::INFINITY, |r| r.min().abs().max(r.max().abs()));
    let mut travel = ((v.abs() + dv) * t + 0.5 * a * t * t).min(v_max * t);
    if m.params().backend == SingleTrackBackend::Euler {
        travel += f64::from(m.delta_t()) / 1000.0 * (v.abs() + dv).min(v_max);
    }
    (travel, a * t)
}

#[test]
fn impossible_transitions_beyond_reach_plus_twice_the_noise_are_rejected() {
    let mut rng = Rng(0x5EED_1312);
    let (mut teleports, mut jumps, mut turns) = (0, 0, 0);
    for case in 0..3_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let interval = rng.pick(&[20, 40, 100, 200, 400]);
        let t = f64::from(interval) / 1000.0;
        let (start, action) = start_and_action(&mut rng, &m);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        let (travel, dv_max) = reach(&m, a.speed, noise.speed, t);
        let margin = 1.001;
        if travel.is_finite() {
            let dir = rng.uniform(-PI, PI);
            let far = (travel + 2.0 * noise.position) * margin + 1e-6;
            let teleport = State {
                position: a.position + DVec2::new(far * dir.cos(), far * dir.sin()),
                ..b
            };
            let v = m
                .check_transition_with(&teleport, &a, Some(interval), &noise)
                .unwrap();
            assert!(
                !v.valid,
                "case {case}: teleport {far} m over {interval} ms: {v:?}\n{:?} {noise:?}\n{a:?}\n{teleport:?}",
                m.params()
            );
            teleports += 1;
        }
        if dv_max.is_finite() {
            let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
            let jump = (dv_max + 2.0 * noise.speed) * margin + 1e-6;
            let jumped = State::new(b.frame, b.x(), b.y(), b.heading, a.speed + sign * jump);
            let v = m
                .check_transition_with(&jumped, &a, Some(interval), &noise)
                .unwrap();
            assert!(
                !v.valid,
                "case {case}: speed jump {jump} m/s over {interval} ms: {v:?}"
            );
            jumps += 1;
        }
        // The largest turn: the largest yaw rate per unit speed times the largest travel.
        let turn = (m.max_yaw_per_speed() * travel + 2.0 * noise.heading) * margin + 1e-6;
        if turn < PI {
            let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
            let turned = State::new(b.frame, b.x(), b.y(), a.heading + sign * turn, b.speed);
            let v = m
                .check_transition_with(&turned, &a, Some(interval), &noise)
                .unwrap();
            assert!(
                !v.valid,
                "case {case}: turn {turn} rad over {interval} ms: {v:?}\n{:?}\n{a:?}\n{turned:?}",
                m.params()
            );
            turns += 1;
        }
    }
    eprintln!("{teleports} {jumps} {turns}");
    assert!(
        teleports > 1_000 && jumps > 1_000 && turns > 1_000,
        "{teleports} {jumps} {turns}"
    );
}

#[test]
fn tighter_limits_never_accept_more() {
    let mut rng = Rng(0x5EED_1313);
    let build = |steer: f64, speed: f64, accel: (f64, f64)| {
        SingleTrackKinematics::new(SingleTrackKinematicsParams {
            steer_range: RangeSpec::Pair(-steer, steer),
            speed_range: RangeSpec::Pair(0.0, speed),
            accel_range: RangeSpec::Pair(accel.0, accel.1),
            ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
        })
        .unwrap()
    };
    let loose = build(0.6, 40.0, (-9.0, 4.0));
    let tight = build(0.3, 15.0, (-5.0, 2.0));
    let (mut only_loose, mut both) = (0, 0);
    for case in 0..10_000 {
        let noise = rng.pick(&LEVELS);
        let producer = if rng.below(2) == 0 { &loose } else { &tight };
        let (start, action) = start_and_action(&mut rng, producer);
        let interval = interval(&mut rng);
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
    assert!(only_loose > 1_000 && both > 1_000, "{only_loose} {both}");
}
