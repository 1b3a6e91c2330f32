//! Window checks of the point mass (is there one admissible motion that stays within the noise
//! of every state of a window?), sound in both directions:
//! - no false rejection: 10 000 windows of the model's own trajectories (3–30 states, actions
//!   changing every step, 20–200 ms) with noise inside the bounds added to every state;
//! - teleports, speed jumps beyond the window's reach plus twice the noise are rejected;
//! - sharp where transitions are not: at 50 Hz with 10 cm of position noise a path wobbling at
//!   60 m/s² (each state within 30 cm of a straight walk) passes every transition but not the
//!   windows of half a second.

use core::f64::consts::PI;

use kinetics2d_point_mass::{Noise, PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, PhysicsModel, RangeSpec, State, Trajectory};
use kinetics2d_testkit::Rng;
use kinetics2d_testkit::noise::{Spoiled, beyond, perturb_velocity};
use kinetics2d_testkit::window::{
    assert_noisy_own_windows_accepted, for_each_window, rejected_windows,
};
use kinetics2d_verify::Verifier;

fn model(rng: &mut Rng) -> PointMass {
    PointMass::new(PointMassParams {
        speed_range: rng.pick(&[RangeSpec::Pair(0.0, 3.0), RangeSpec::Pair(0.0, 7.0)]),
        accel_range: rng.pick(&[RangeSpec::Pair(0.0, 3.0), RangeSpec::Pair(0.0, 6.0)]),
        delta_t: rng.pick(&[None, Some(10)]),
        backend: rng.pick(&[PointMassBackend::Newton, PointMassBackend::Euler]),
        ..PointMassParams::default()
    })
    .unwrap()
}

/// A trajectory of `m` of `n` states, every `interval` ms, with a new random action each step.
fn own(rng: &mut Rng, m: &PointMass, n: usize, interval: u32) -> Vec<State> {
    let v_hi = m.limits().speed.map_or(5.0, kinetics2d_state::Bounds::max);
    let a_hi = m.limits().accel.map_or(5.0, kinetics2d_state::Bounds::max);
    let speed = rng.uniform(0.0, v_hi);
    let dir = rng.uniform(-PI, PI);
    let mut s = State::new(
        0,
        rng.uniform(-100.0, 100.0),
        rng.uniform(-100.0, 100.0),
        dir,
        0.0,
    )
    .with_velocity(DVec2::new(speed * dir.cos(), speed * dir.sin()));
    let mut out = vec![s];
    for _ in 1..n {
        let (a, ad) = (rng.uniform(0.0, 1.3 * a_hi), rng.uniform(-PI, PI));
        s = m
            .step(&s, DVec2::new(a * ad.cos(), a * ad.sin()), Some(interval))
            .unwrap()
            .state;
        out.push(s);
    }
    out
}

#[test]
fn ten_thousand_noisy_own_windows_are_accepted() {
    assert_noisy_own_windows_accepted((0x5EED_1341, 10_000), model, own, perturb_velocity);
}

#[test]
fn impossible_windows_are_rejected() {
    for_each_window(
        (0x5EED_1342, 2_000),
        model,
        own,
        perturb_velocity,
        |case, rng, w| {
            let (m, noise, n) = (&w.model, &w.noise, w.states.len());
            let a_max = m.limits().accel.unwrap().max();
            let v_max = m.limits().speed.unwrap().max();
            let span = w.span();
            let first = w.states[0];
            // The last state beyond the window's reach plus twice the noise.
            let reach = ((first.velocity.length() + noise.speed) * span
                + 0.5 * a_max * span * span)
                .min(v_max * span);
            let mut teleport = w.states.clone();
            let spoiled = Spoiled::teleport(rng, &first, &teleport[n - 1], reach, noise);
            teleport[n - 1] = spoiled.state;
            assert!(w.rejects(&teleport), "case {case}: teleport {}", spoiled.by);
            // The last velocity beyond a_max W plus twice the speed noise from the first.
            let jump = beyond(a_max * span, noise.speed);
            let v = first.velocity.length() + jump;
            if v <= v_max {
                let mut jumped = w.states.clone();
                let u = first.velocity.normalize_or(DVec2::X);
                jumped[n - 1] = jumped[n - 1].with_velocity(u * v);
                assert!(w.rejects(&jumped), "case {case}: jump {jump}");
            }
        },
    );
}

#[test]
fn a_wobble_passes_every_transition_at_50_hz_but_not_the_window() {
    let m = PointMass::new(PointMassParams {
        speed_range: RangeSpec::Pair(0.0, 3.0),
        accel_range: RangeSpec::Pair(0.0, 3.0),
        ..PointMassParams::default()
    })
    .unwrap();
    let noise = Noise::new(0.1, 0.05, 0.5);
    // Walking at 1.4 m/s along x, 50 Hz, with a sideways wobble 0.3 sin(5πt) (60 m/s² peak):
    // the recorded velocity is the walk's (a tracker's smoothed one).
    let states: Vec<State> = (0..101_i32)
        .map(|k| {
            let t = f64::from(k) * 0.02;
            State::new(
                i64::from(k) * 20,
                1.4 * t,
                0.3 * (5.0 * PI * t).sin(),
                0.0,
                1.4,
            )
        })
        .collect();
    let trajectory = Trajectory::from_states(states).unwrap();
    for (last, state) in trajectory.pairs() {
        let t = m.check_transition_with(state, last, None, &noise).unwrap();
        assert!(t.valid, "{t:?}");
    }
    let (rejected, windows) = rejected_windows(&m, &trajectory, 26, &noise);
    assert!(rejected * 2 > windows, "{rejected} of {windows}");
    // The straight walk itself passes every window.
    let straight: Vec<State> = (0..101_i32)
        .map(|k| State::new(i64::from(k) * 20, 1.4 * f64::from(k) * 0.02, 0.0, 0.0, 1.4))
        .collect();
    let straight = Trajectory::from_states(straight).unwrap();
    assert_eq!(rejected_windows(&m, &straight, 26, &noise).0, 0);
    // The window check contains the transitions' conditions.
    let mut out = Vec::new();
    let s = trajectory.states();
    m.check_bounds_with(&s[1], &s[0], 20, &noise, &mut out)
        .unwrap();
    assert!(out.is_empty());
}
