//! Verification of the drift model under measurement noise:
//! - no false rejection: 10 000 of the model's own transitions (carried yaw rate, slip and wheel
//!   speeds, or none) with random noise inside the bounds added to both states all pass the
//!   necessary conditions (the verdict) over 20–40 ms; the full verdict with the search runs
//!   on every 50th;
//! - teleports, speed jumps and heading jumps beyond the friction bound's reach plus twice the
//!   noise are rejected at every noise level and interval of 20–200 ms (the friction bound is
//!   itself a factor of a few above what the tire gives: docs/verification.md);
//! - tighter limits never accept more.

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::{Noise, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{DVec2, G, PhysicsModel, RangeSpec, State, VehicleAction};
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

const LEVELS: [Noise; 4] = [
    Noise::NONE,
    Noise {
        yaw_rate: 0.02,
        slip_angle: 0.005,
        wheel_speed: 0.5,
        ..Noise::new(0.01, 0.01, 0.05)
    },
    Noise {
        yaw_rate: 0.1,
        slip_angle: 0.02,
        wheel_speed: 2.0,
        ..Noise::new(0.1, 0.05, 0.5)
    },
    Noise {
        yaw_rate: 0.3,
        slip_angle: 0.05,
        wheel_speed: 5.0,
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
    let mut jitter = |v: Option<f64>, n: f64| v.map(|v| v + rng.uniform(-n, n));
    s.yaw_rate = jitter(state.yaw_rate, noise.yaw_rate);
    s.slip_angle = jitter(state.slip_angle, noise.slip_angle);
    s.omega_front = jitter(state.omega_front, noise.wheel_speed);
    s.omega_rear = jitter(state.omega_rear, noise.wheel_speed);
    s
}

fn model(rng: &mut Rng) -> SingleTrackDrift {
    model_with(rng, &[None, Some(10), Some(20)])
}

fn model_with(rng: &mut Rng, delta_t: &[Option<i64>]) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        steer_range: rng.pick(&[RangeSpec::Pair(-0.5, 0.5), RangeSpec::Pair(-1.066, 1.066)]),
        speed_range: rng.pick(&[RangeSpec::Pair(0.0, 45.0), RangeSpec::Pair(0.0, 20.0)]),
        accel_range: rng.pick(&[RangeSpec::Pair(-11.5, 11.5), RangeSpec::Pair(-8.0, 3.0)]),
        delta_t: rng.pick(delta_t),
        backend: rng.pick(&[SingleTrackBackend::Rk4, SingleTrackBackend::Euler]),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap()
}

fn start_and_action(rng: &mut Rng, m: &SingleTrackDrift, carried: bool) -> (State, VehicleAction) {
    let v_hi = m.limits().speed.map_or(45.0, kinetics2d_state::Bounds::max);
    let speed = match rng.below(6) {
        0 => 0.0,
        1 => v_hi,
        _ => rng.uniform(2.0, v_hi),
    };
    let mut start = State::new(
        0,
        rng.uniform(-1e3, 1e3),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-7.0, 7.0),
        speed,
    );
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
    let (a_lo, a_hi) = m
        .limits()
        .accel
        .map_or((-11.5, 11.5), |r| (r.min(), r.max()));
    (
        start,
        VehicleAction::new(rng.uniform(a_lo * 1.2, a_hi * 1.2), rng.uniform(-1.2, 1.2)),
    )
}

fn valid(m: &SingleTrackDrift, b: &State, a: &State, interval: u32, noise: &Noise) -> bool {
    let mut out = Vec::new();
    m.check_bounds_with(b, a, interval, noise, &mut out)
        .unwrap();
    out.is_empty()
}

#[test]
fn ten_thousand_noisy_own_transitions_are_accepted() {
    let mut rng = Rng(0x5EED_1331);
    let mut searched = 0;
    for case in 0..10_000 {
        // Sub-steps of 10–20 ms over 20–40 ms: the drift step is costly in debug builds.
        let m = model_with(&mut rng, &[Some(10), Some(20)]);
        let noise = rng.pick(&LEVELS);
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, &m, carried);
        let interval = rng.pick(&[20, 30, 40]);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, mut b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        if !carried {
            (b.yaw_rate, b.slip_angle, b.omega_front, b.omega_rear) = (None, None, None, None);
        }
        assert!(
            valid(&m, &b, &a, interval, &noise),
            "case {case}: {:?} noise {noise:?}\naction {action:?} over {interval} ms\ntrue \
             {start:?} -> {next:?}\nrecorded {a:?} -> {b:?}",
            m.params()
        );
        if case % 50 == 0 {
            let t = m
                .check_transition_with(&b, &a, Some(interval), &noise)
                .unwrap();
            assert!(t.valid, "case {case}: {t:?}");
            searched += 1;
        }
    }
    assert_eq!(searched, 200);
}

#[test]
fn impossible_transitions_beyond_the_friction_reach_are_rejected() {
    let mut rng = Rng(0x5EED_1332);
    let mut turns = 0;
    for case in 0..600 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let interval = rng.pick(&[20, 40, 100, 200]);
        let t = f64::from(interval) / 1000.0;
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, &m, carried);
        let next = m.step(&start, action, Some(interval)).unwrap().state;
        let (a, b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        // The friction bound's reach: |v̇| ≤ a_max + μ̂ g.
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
        let margin = 1.001;
        let dir = rng.uniform(-PI, PI);
        let far = (travel + 2.0 * noise.position) * margin + 1e-6;
        let teleport = State {
            position: a.position + DVec2::new(far * dir.cos(), far * dir.sin()),
            ..b
        };
        assert!(
            !valid(&m, &teleport, &a, interval, &noise),
            "case {case}: teleport {far}"
        );
        let sign = if rng.below(2) == 0 { 1.0 } else { -1.0 };
        let target = a.speed + sign * ((reach_a * t + 2.0 * noise.speed) * margin + 1e-6);
        if (0.0..=v_top).contains(&target) {
            let jumped = State { speed: target, ..b };
            assert!(
                !valid(&m, &jumped, &a, interval, &noise),
                "case {case}: jump to {target}"
            );
        }
        // The friction bound on the heading (docs/verification.md, drift model).
        let d_max = m.limits().steer.map_or(1.0, kinetics2d_state::Bounds::max);
        if d_max < FRAC_PI_2 {
            let c_l = m.params().lf + m.params().lr;
            let tan = d_max.tan();
            let yaw_kin = travel / t * tan / c_l;
            let yaw0 = a.yaw_rate.map_or(yaw_kin, |r| r.abs() + noise.yaw_rate);
            let p = m.params();
            let yaw_acc =
                m.friction_bound() * p.mass * G * (2.0 * p.lf + p.lr) / p.i_z + a_cmd * tan / c_l;
            let turn =
                ((yaw0 + yaw_acc * t).max(yaw_kin) * t + 2.0 * noise.heading) * margin + 1e-6;
            if turn < PI {
                let turned = State {
                    heading: a.heading + sign * turn,
                    ..b
                };
                assert!(
                    !valid(&m, &turned, &a, interval, &noise),
                    "case {case}: turn {turn}"
                );
                turns += 1;
            }
        }
    }
    assert!(turns > 100, "{turns}");
}

#[test]
fn tighter_limits_never_accept_more() {
    let mut rng = Rng(0x5EED_1333);
    let build = |steer: f64, speed: f64, accel: (f64, f64)| {
        SingleTrackDrift::new(SingleTrackDriftParams {
            steer_range: RangeSpec::Pair(-steer, steer),
            speed_range: RangeSpec::Pair(0.0, speed),
            accel_range: RangeSpec::Pair(accel.0, accel.1),
            ..SingleTrackDriftParams::bmw_320i()
        })
        .unwrap()
    };
    let loose = build(0.6, 40.0, (-9.0, 4.0));
    let tight = build(0.3, 20.0, (-5.0, 2.0));
    let (mut only_loose, mut both) = (0, 0);
    for case in 0..600 {
        let noise = rng.pick(&LEVELS);
        let producer = if rng.below(2) == 0 { &loose } else { &tight };
        let carried = rng.below(2) == 0;
        let (start, action) = start_and_action(&mut rng, producer, carried);
        let interval = rng.pick(&[20, 40, 100, 200]);
        let next = producer.step(&start, action, Some(interval)).unwrap().state;
        let (a, mut b) = (
            perturb(&mut rng, &start, &noise),
            perturb(&mut rng, &next, &noise),
        );
        match rng.below(4) {
            0 => b.position += DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)),
            1 => b.heading += rng.uniform(-1.0, 1.0),
            2 => b.speed += rng.uniform(-3.0, 3.0),
            _ => {}
        }
        let (t, l) = (
            valid(&tight, &b, &a, interval, &noise),
            valid(&loose, &b, &a, interval, &noise),
        );
        assert!(
            !t || l,
            "case {case}: tight accepts, loose rejects\n{a:?} -> {b:?}"
        );
        match (t, l) {
            (true, true) => both += 1,
            (false, true) => only_loose += 1,
            _ => {}
        }
    }
    assert!(only_loose > 30 && both > 30, "{only_loose} {both}");
}
