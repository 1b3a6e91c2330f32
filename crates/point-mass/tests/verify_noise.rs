//! Verification under measurement noise, sound in both directions:
//! - no false rejection: 10 000 of the model's own transitions with random noise inside the
//!   bounds added to both states are all accepted;
//! - no false acceptance of the plainly impossible: teleports, speed jumps and direction jumps
//!   beyond the reach plus twice the noise are rejected, at several noise levels and intervals
//!   of 20–400 ms;
//! - tighter limits never accept more.

use core::f64::consts::{PI, TAU};

use kinetics2d_point_mass::{Decision, Noise, PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, PhysicsModel, RangeSpec, State};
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

/// `state` moved by a random error inside `noise`: the position within the disc, the speed and
/// the direction of the velocity within theirs.
fn perturb(rng: &mut Rng, state: &State, noise: &Noise) -> State {
    let r = noise.position * rng.uniform(0.0, 1.0).sqrt();
    let a = rng.uniform(0.0, TAU);
    let speed = (state.velocity.length() + rng.uniform(-noise.speed, noise.speed)).max(0.0);
    let dir = if state.velocity == DVec2::ZERO {
        state.heading
    } else {
        state.velocity.y.atan2(state.velocity.x)
    } + rng.uniform(-noise.heading, noise.heading);
    State {
        position: state.position + DVec2::new(r * a.cos(), r * a.sin()),
        heading: dir,
        ..*state
    }
    .with_velocity(DVec2::new(speed * dir.cos(), speed * dir.sin()))
}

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
/// goes beyond the range.
fn start_and_action(rng: &mut Rng, m: &PointMass) -> (State, DVec2) {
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
    let a_hi = m.limits().accel.map_or(8.0, kinetics2d_state::Bounds::max) * 1.5;
    let a = rng.uniform(0.0, a_hi);
    let ad = rng.uniform(-PI, PI);
    (start, DVec2::new(a * ad.cos(), a * ad.sin()))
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
    let mut rng = Rng(0x5EED_1301);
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
            "case {case}: {m:?} noise {noise:?}\ntrue {start:?} -> {next:?}\nrecorded {a:?} -> \
             {b:?}\n{t:?}"
        );
        if t.decided_by == Decision::Reproduced {
            reproduced += 1;
        }
    }
    // Most are reproduced by an action from a start inside the noise; the rest passed every
    // necessary condition (a limit reached inside the interval, or noise the closed-form start
    // does not absorb).
    eprintln!("reproduced {reproduced}");
    assert!(reproduced > 9_000, "{reproduced}");
}

/// The largest distance the point mass can cover from a recorded speed `speed` with speed
/// noise `dv`: at most the speed limit, and at most `(speed + dv) T + a_max T²/2`.
fn reach(m: &PointMass, speed: f64, dv: f64, t: f64) -> f64 {
    let a = m
        .limits()
        .accel
        .map_or(f64::INFINITY, kinetics2d_state::Bounds::max);
    let v_max = m
        .limits()
        .speed
        .map_or(f64::INFINITY, kinetics2d_state::Bounds::max);
    ((speed + dv) * t + 0.5 * a * t * t).min(v_max * t)
}

#[test]
fn impossible_transitions_beyond_reach_plus_twice_the_noise_are_rejected() {
    let mut rng = Rng(0x5EED_1302);
    let (mut teleports, mut jumps, mut turns) = (0, 0, 0);
    for case in 0..3_000 {
        let mut m = model(&mut rng);
        if m.limits().accel.is_none() {
            m = PointMass::new(PointMassParams {
                accel_range: RangeSpec::Pair(0.0, 3.0),
                ..PointMassParams::default()
            })
            .unwrap();
        }
        let a_max = m.limits().accel.unwrap().max();
        let noise = rng.pick(&LEVELS);
        let interval = rng.pick(&[20, 40, 100, 200, 400]);
        let t = f64::from(interval) / 1000.0;
        let (start, action) = start_and_action(&mut rng, &m);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        let margin = 1.001;
        let speed = a.velocity.length();
        // A teleport: the end position beyond the reach plus twice the position noise.
        let dir = rng.uniform(-PI, PI);
        let far = (reach(&m, speed, noise.speed, t) + 2.0 * noise.position) * margin + 1e-6;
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
        // A speed jump along the same direction, beyond a_max T plus twice the speed noise
        // (inside the speed range, so that it is the acceleration that rejects it).
        let jump = (a_max * t + 2.0 * noise.speed) * margin + 1e-6;
        let v_max = m
            .limits()
            .speed
            .map_or(f64::INFINITY, kinetics2d_state::Bounds::max);
        let target = speed + jump;
        if target <= v_max {
            let dir = a
                .velocity
                .normalize_or(DVec2::new(a.heading.cos(), a.heading.sin()));
            let jumped = State {
                position: a.position + (a.velocity + dir * target) * (0.5 * t),
                ..b
            }
            .with_velocity(dir * target);
            let v = m
                .check_transition_with(&jumped, &a, Some(interval), &noise)
                .unwrap();
            assert!(
                !v.valid,
                "case {case}: speed jump {jump} m/s over {interval} ms: {v:?}"
            );
            jumps += 1;
        }
        // A direction jump beyond the largest turn of the velocity (asin(a_max T / v) at the
        // lowest speed within the noise) plus twice the direction noise.
        let low = speed - noise.speed;
        if low > 2.0 * a_max * t {
            let turn = ((a_max * t / low).asin() + 2.0 * noise.heading) * margin + 1e-6;
            if turn < PI {
                let side = if rng.below(2) == 0 { 1.0 } else { -1.0 };
                let v1 = a.velocity.rotate(DVec2::from_angle(side * turn));
                let turned = State {
                    position: a.position + (a.velocity + v1) * (0.5 * t),
                    ..b
                }
                .with_velocity(v1);
                let v = m
                    .check_transition_with(&turned, &a, Some(interval), &noise)
                    .unwrap();
                assert!(
                    !v.valid,
                    "case {case}: turn {turn} rad over {interval} ms: {v:?}"
                );
                turns += 1;
            }
        }
    }
    eprintln!("{teleports} {jumps} {turns}");
    assert!(jumps > 300 && turns > 300, "{teleports} {jumps} {turns}");
}

#[test]
fn tighter_limits_never_accept_more() {
    let mut rng = Rng(0x5EED_1303);
    let loose = PointMass::new(PointMassParams {
        speed_range: RangeSpec::Pair(0.0, 7.0),
        accel_range: RangeSpec::Pair(0.0, 6.0),
        ..PointMassParams::default()
    })
    .unwrap();
    let tight = PointMass::new(PointMassParams {
        speed_range: RangeSpec::Pair(0.0, 3.0),
        accel_range: RangeSpec::Pair(0.0, 3.0),
        ..PointMassParams::default()
    })
    .unwrap();
    let (mut only_loose, mut both) = (0, 0);
    for case in 0..20_000 {
        let noise = rng.pick(&LEVELS);
        let producer = if rng.below(2) == 0 { &loose } else { &tight };
        let (start, action) = start_and_action(&mut rng, producer);
        let interval = interval(&mut rng);
        let next = producer.step(&start, action, Some(interval)).unwrap().state;
        let (a, mut b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        // Nudged now and then beyond the noise.
        if rng.below(3) == 0 {
            b.position += DVec2::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3));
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
