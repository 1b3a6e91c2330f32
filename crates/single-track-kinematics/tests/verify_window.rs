//! Window checks of the kinematic model, sound in both directions:
//! - no false rejection: 3 000 windows (about 50 000 transitions) of the model's own trajectories
//!   (3–30 states, actions changing every step, 20–200 ms) with noise inside the bounds added to
//!   every state;
//! - teleports, speed jumps and heading jumps beyond the window's reach plus twice the noise are
//!   rejected;
//! - sharp where transitions are not: at 50 Hz with 10 cm / 0.05 rad / 0.5 m/s of noise, speeds
//!   recorded 30 % low, or a heading drifting at four times the largest yaw rate, pass every
//!   transition but not the windows of half a second.

use core::f64::consts::PI;
use kinetics2d_single_track_kinematics::Verifier as _;

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{
    Noise, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{DVec2, PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::noise::perturb;
use kinetics2d_verify::{WindowVerifier, report_windows_with};

const LEVELS: [Noise; 4] = [
    Noise::NONE,
    Noise::new(0.01, 0.01, 0.05),
    Noise::new(0.1, 0.05, 0.5),
    Noise::new(0.3, 0.2, 0.3),
];

fn model(rng: &mut Rng) -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: rng.pick(&[RangeSpec::Pair(-0.6, 0.6), RangeSpec::Pair(-0.2, 0.5)]),
        speed_range: rng.pick(&[RangeSpec::Pair(0.0, 50.0), RangeSpec::Pair(-5.0, 30.0)]),
        accel_range: rng.pick(&[RangeSpec::Pair(-9.0, 4.0), RangeSpec::Pair(-5.0, 3.0)]),
        delta_t: rng.pick(&[None, Some(10)]),
        backend: rng.pick(&[
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Rk4,
            SingleTrackBackend::Euler,
        ]),
        ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
    .unwrap()
}

/// A trajectory of `m` of `n` states, every `interval` ms, with a new random action each step.
fn own(rng: &mut Rng, m: &SingleTrackKinematics, n: usize, interval: u32) -> Vec<State> {
    let (v_lo, v_hi) = m.limits().speed.map(|r| (r.min(), r.max())).unwrap();
    let (a_lo, a_hi) = m.limits().accel.map(|r| (r.min(), r.max())).unwrap();
    let mut s = State::new(
        0,
        rng.uniform(-100.0, 100.0),
        rng.uniform(-100.0, 100.0),
        rng.uniform(-PI, PI),
        rng.uniform(v_lo, v_hi),
    );
    let mut out = vec![s];
    for _ in 1..n {
        let action =
            VehicleAction::new(rng.uniform(1.2 * a_lo, 1.2 * a_hi), rng.uniform(-0.8, 0.8));
        s = m.step(&s, action, Some(interval)).unwrap().state;
        out.push(s);
    }
    out
}

fn window_valid(m: &SingleTrackKinematics, states: &[State], noise: &Noise) -> bool {
    let mut out = Vec::new();
    m.check_window_with(states, noise, &mut out).unwrap();
    out.is_empty()
}

#[test]
fn noisy_own_windows_are_accepted() {
    let mut rng = Rng(0x5EED_1351);
    let mut transitions = 0;
    for case in 0..3_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let n = 3 + rng.below(28) as usize;
        let interval = rng.pick(&[20, 40, 100, 200]);
        let truth = own(&mut rng, &m, n, interval);
        let recorded: Vec<State> = truth.iter().map(|s| perturb(&mut rng, s, &noise)).collect();
        let mut out = Vec::new();
        m.check_window_with(&recorded, &noise, &mut out).unwrap();
        assert!(
            out.is_empty(),
            "case {case}: {:?} {noise:?} {interval} ms\n{out:?}\n{recorded:?}",
            m.params()
        );
        transitions += n - 1;
    }
    assert!(transitions > 40_000, "{transitions}");
}

#[test]
fn impossible_windows_are_rejected() {
    let mut rng = Rng(0x5EED_1352);
    let mut turns = 0;
    for case in 0..1_000 {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let n = 3 + rng.below(28) as usize;
        let interval = rng.pick(&[20, 40, 100, 200]);
        let truth = own(&mut rng, &m, n, interval);
        let recorded: Vec<State> = truth.iter().map(|s| perturb(&mut rng, s, &noise)).collect();
        let a = m
            .limits()
            .accel
            .map(|r| r.min().abs().max(r.max().abs()))
            .unwrap();
        let v_max = m
            .limits()
            .speed
            .map(|r| r.min().abs().max(r.max().abs()))
            .unwrap();
        #[allow(clippy::cast_precision_loss)]
        let span = (n - 1) as f64 * f64::from(interval) / 1000.0;
        let first = recorded[0];
        let mut reach =
            ((first.speed.abs() + noise.speed) * span + 0.5 * a * span * span).min(v_max * span);
        if m.params().backend == SingleTrackBackend::Euler {
            // Euler's left sums run up to h times the fall of |v| beyond the integral, per
            // interval at most its speed plus the noise.
            #[allow(clippy::cast_precision_loss)]
            let k = (n - 1) as f64;
            reach += k * f64::from(m.delta_t().min(interval)) / 1000.0 * (v_max + noise.speed);
        }
        let dir = rng.uniform(-PI, PI);
        let far = (reach + 2.0 * noise.position) * 1.001 + 1e-6;
        let mut teleport = recorded.clone();
        teleport[n - 1].position = first.position + DVec2::new(far * dir.cos(), far * dir.sin());
        assert!(
            !window_valid(&m, &teleport, &noise),
            "case {case}: teleport {far}"
        );
        let jump = (a * span + 2.0 * noise.speed) * 1.001 + 1e-6;
        let mut jumped = recorded.clone();
        jumped[n - 1].speed = first.speed + if rng.below(2) == 0 { jump } else { -jump };
        assert!(
            !window_valid(&m, &jumped, &noise),
            "case {case}: speed jump {jump}"
        );
        // The heading: beyond the largest yaw per unit speed times the reach, recorded as a
        // steady drift over the window (each step within π).
        let turn = (m.max_yaw_per_speed() * reach + 2.0 * noise.heading) * 1.001 + 1e-6;
        #[allow(clippy::cast_precision_loss)]
        let per_step = turn / (n - 1) as f64;
        if per_step + 2.0 * noise.heading < 1.0 {
            let mut turned = recorded.clone();
            for (k, s) in turned.iter_mut().enumerate() {
                #[allow(clippy::cast_precision_loss)]
                let drift = per_step * k as f64;
                s.heading = first.heading + drift;
            }
            assert!(
                !window_valid(&m, &turned, &noise),
                "case {case}: turn {turn}"
            );
            turns += 1;
        }
    }
    assert!(turns > 300, "{turns}");
}

/// A straight drive at `speed` along x at 50 Hz, 2 s.
fn straight(speed: f64) -> Vec<State> {
    (0..101_i32)
        .map(|k| {
            State::new(
                i64::from(k) * 20,
                speed * f64::from(k) * 0.02,
                0.0,
                0.0,
                speed,
            )
        })
        .collect()
}

fn every_transition_passes(m: &SingleTrackKinematics, t: &Trajectory, noise: &Noise) -> bool {
    t.pairs().all(|(last, state)| {
        m.check_transition_with(state, last, None, noise)
            .unwrap()
            .valid
    })
}

#[test]
fn windows_are_sharp_where_transitions_are_not_at_50_hz() {
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.6, 0.6),
        speed_range: RangeSpec::Pair(0.0, 50.0),
        accel_range: RangeSpec::Pair(-9.0, 4.0),
        ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
    .unwrap();
    let noise = Noise::new(0.1, 0.05, 0.5);
    let honest = Trajectory::from_states(straight(10.0)).unwrap();
    assert!(every_transition_passes(&m, &honest, &noise));
    assert!(
        report_windows_with(&m, &honest, 26, &noise)
            .unwrap()
            .iter()
            .all(|w| w.valid)
    );
    // Speeds recorded 30 % low: 7 m/s while the positions move at 10.
    let mut slow = straight(10.0);
    for s in &mut slow {
        s.speed = 7.0;
    }
    let slow = Trajectory::from_states(slow).unwrap();
    assert!(every_transition_passes(&m, &slow, &noise));
    assert!(
        report_windows_with(&m, &slow, 26, &noise)
            .unwrap()
            .iter()
            .all(|w| !w.valid)
    );
    // A heading drifting at 2 rad/s at 2 m/s (at most 2 · 0.24 = 0.48 rad/s can steer).
    let mut drift = straight(2.0);
    for (k, s) in drift.iter_mut().enumerate() {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * 0.02;
        s.heading = 2.0 * t;
    }
    let drift = Trajectory::from_states(drift).unwrap();
    assert!(every_transition_passes(&m, &drift, &noise));
    assert!(
        report_windows_with(&m, &drift, 26, &noise)
            .unwrap()
            .iter()
            .all(|w| !w.valid)
    );
}
