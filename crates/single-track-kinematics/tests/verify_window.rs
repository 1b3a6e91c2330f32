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
use kinetics2d_state::{PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::limits::magnitude;
use kinetics2d_testkit::models::{MOSTLY_RK4, random_single_track};
use kinetics2d_testkit::noise::{Spoiled, beyond, perturb};
use kinetics2d_testkit::window::{
    assert_noisy_own_windows_accepted, for_each_window, rejected_windows,
};

/// The steer, speed and accel ranges the random models draw from.
const RANGES: [&[RangeSpec]; 3] = [
    &[RangeSpec::Pair(-0.6, 0.6), RangeSpec::Pair(-0.2, 0.5)],
    &[RangeSpec::Pair(0.0, 50.0), RangeSpec::Pair(-5.0, 30.0)],
    &[RangeSpec::Pair(-9.0, 4.0), RangeSpec::Pair(-5.0, 3.0)],
];

/// tactics2d's defaults (lf 1.3 m, lr 1.5 m) with ranges of [`RANGES`], the default sub-step or
/// 10 ms, RK4 or (one time in three) Euler.
fn model(rng: &mut Rng) -> SingleTrackKinematics {
    random_single_track(rng, RANGES, &[None, Some(10)], &MOSTLY_RK4, |_| {
        SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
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

#[test]
fn noisy_own_windows_are_accepted() {
    let transitions = assert_noisy_own_windows_accepted((0x5EED_1351, 3_000), model, own, perturb);
    assert!(transitions > 40_000, "{transitions}");
}

#[test]
fn impossible_windows_are_rejected() {
    let mut turns = 0;
    for_each_window((0x5EED_1352, 1_000), model, own, perturb, |case, rng, w| {
        let (m, noise, n) = (&w.model, &w.noise, w.states.len());
        let a = magnitude(m.limits().accel);
        let v_max = magnitude(m.limits().speed);
        let span = w.span();
        let first = w.states[0];
        let mut reach =
            ((first.speed.abs() + noise.speed) * span + 0.5 * a * span * span).min(v_max * span);
        if m.params().backend == SingleTrackBackend::Euler {
            // Euler's left sums run up to h times the fall of |v| beyond the integral, per
            // interval at most its speed plus the noise.
            #[allow(clippy::cast_precision_loss)]
            let k = (n - 1) as f64;
            reach += k * f64::from(m.delta_t().min(w.interval)) / 1000.0 * (v_max + noise.speed);
        }
        let mut teleport = w.states.clone();
        let spoiled = Spoiled::teleport(rng, &first, &teleport[n - 1], reach, noise);
        teleport[n - 1] = spoiled.state;
        assert!(w.rejects(&teleport), "case {case}: teleport {}", spoiled.by);
        let jump = beyond(a * span, noise.speed);
        let mut jumped = w.states.clone();
        jumped[n - 1].speed = first.speed + if rng.below(2) == 0 { jump } else { -jump };
        assert!(w.rejects(&jumped), "case {case}: speed jump {jump}");
        // The heading: beyond the largest yaw per unit speed times the reach, recorded as a
        // steady drift over the window (each step within π).
        let turn = beyond(m.max_yaw_per_speed() * reach, noise.heading);
        #[allow(clippy::cast_precision_loss)]
        let per_step = turn / (n - 1) as f64;
        if per_step + 2.0 * noise.heading < 1.0 {
            let mut turned = w.states.clone();
            for (k, s) in turned.iter_mut().enumerate() {
                #[allow(clippy::cast_precision_loss)]
                let drift = per_step * k as f64;
                s.heading = first.heading + drift;
            }
            assert!(w.rejects(&turned), "case {case}: turn {turn}");
            turns += 1;
        }
    });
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
    assert_eq!(rejected_windows(&m, &honest, 26, &noise).0, 0);
    // Speeds recorded 30 % low: 7 m/s while the positions move at 10.
    let mut slow = straight(10.0);
    for s in &mut slow {
        s.speed = 7.0;
    }
    let slow = Trajectory::from_states(slow).unwrap();
    assert!(every_transition_passes(&m, &slow, &noise));
    let (rejected, windows) = rejected_windows(&m, &slow, 26, &noise);
    assert_eq!(rejected, windows);
    // A heading drifting at 2 rad/s at 2 m/s (at most 2 · 0.24 = 0.48 rad/s can steer).
    let mut drift = straight(2.0);
    for (k, s) in drift.iter_mut().enumerate() {
        #[allow(clippy::cast_precision_loss)]
        let t = k as f64 * 0.02;
        s.heading = 2.0 * t;
    }
    let drift = Trajectory::from_states(drift).unwrap();
    assert!(every_transition_passes(&m, &drift, &noise));
    let (rejected, windows) = rejected_windows(&m, &drift, 26, &noise);
    assert_eq!(rejected, windows);
}
