//! The drift model against tight-tolerance solutions of `CommonRoad` 3.0.2 STD's own equations
//! (issue 15, item 1): `tests/data/std_dop853_reference.json` (DOP853 at rtol = atol = 1e-12, the
//! action held per 100 ms interval; made by `tests/data/generate_dop853.py`), two vehicles
//! (`CommonRoad` 1 and 2, the presets `ford_escort` and `bmw_320i`), cruise at 8, 15 and 25 m/s
//! with a smooth steer, a launch from rest, braking from 20 m/s to about 0.6 m/s, 6 s each, at
//! `delta_t` 2, 4 and 5 ms.
//!
//! The model steps through the `PhysicsModel::step` State form, carrying the yaw rate, slip
//! angle and wheel speeds. The default backend (`rk4`: `ARK4(3)6L[2]SA`) is held to the issue's
//! targets (`dop853::TARGET_CRUISE`, `dop853::TARGET_LAUNCH_BRAKING`: over 6 s, cruise positions
//! ≤ 2e-5 m, speed ≤ 1e-5 m/s, wheel speeds ≤ 1e-3 rad/s; launch and braking positions ≤ 1e-4 m
//! and wheel speeds ≤ 1e-2 rad/s) at every `delta_t`, and halving `delta_t` must shrink every
//! cruise error that is above the reference's own accuracy by at least 4x. The `euler` backend
//! (IMEX Euler, first order) is held to bounds of about 1.5x what it measures, and to its order.
//! The tests print every run's errors (`-- --nocapture`).

mod dop853;

use dop853::{Errors, Scenario, TARGET_CRUISE, TARGET_LAUNCH_BRAKING, preset, run, scenarios};
use kinetics2d_integrate::SingleTrackBackend as Backend;
use kinetics2d_single_track_drift::{BatchStep as _, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{DVec2, PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::columns::row;

fn model(vehicle: u64, delta_t: i64, backend: Backend) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        delta_t: Some(delta_t),
        backend,
        ..preset(vehicle)
    })
    .expect("valid preset")
}

/// One 100 ms step of the model's State form from the full state `x`.
fn step(m: &SingleTrackDrift, x: &[f64; 8], accel: f64, steer: f64) -> [f64; 8] {
    let mut s = State::new(0, x[0], x[1], x[2], x[3]);
    s.velocity = DVec2::new(x[3] * (x[2] + x[5]).cos(), x[3] * (x[2] + x[5]).sin());
    s.yaw_rate = Some(x[4]);
    s.slip_angle = Some(x[5]);
    s.omega_front = Some(x[6]);
    s.omega_rear = Some(x[7]);
    let out = m
        .step(&s, VehicleAction::new(accel, steer), None)
        .expect("step")
        .state;
    assert_eq!(out.frame, 100);
    // The drift batch's columns, in its order (each optional field must be set).
    row(<SingleTrackDrift>::STATE_COLUMNS, &out)
}

fn errors(s: &Scenario, delta_t: i64, backend: Backend) -> Errors {
    let m = model(s.vehicle, delta_t, backend);
    let got = run(s, |x, a, d| step(&m, x, a, d));
    Errors::of(&got, &s.states)
}

fn print_row(s: &Scenario, delta_t: i64, backend: Backend, e: &Errors) {
    println!(
        "{backend:5} {:16} {delta_t} ms | pos {:9.2e} m | v {:9.2e} m/s | omega {:9.2e} rad/s | \
         heading {:9.2e} | yaw rate {:9.2e} | beta {:9.2e}",
        s.tag(),
        e.position,
        e.speed,
        e.wheels,
        e.heading,
        e.yaw_rate,
        e.slip_angle
    );
}

/// Every run at 2, 4 and 5 ms within `bound(cruise, delta_t)`; returns the worst errors at 5 ms
/// of the cruise runs and of the launch and braking runs.
fn check(backend: Backend, bound: impl Fn(bool, i64) -> (f64, f64, f64)) -> [Errors; 2] {
    let mut worst = [Errors::default(); 2];
    for s in &scenarios() {
        for delta_t in [2, 4, 5] {
            let e = errors(s, delta_t, backend);
            print_row(s, delta_t, backend, &e);
            let (p, v, w) = bound(s.is_cruise(), delta_t);
            let tag = format!("{backend} {} at {delta_t} ms", s.tag());
            assert!(e.position <= p, "{tag}: position {:e} > {p:e}", e.position);
            assert!(e.speed <= v, "{tag}: speed {:e} > {v:e}", e.speed);
            assert!(e.wheels <= w, "{tag}: wheels {:e} > {w:e}", e.wheels);
            if delta_t == 5 {
                let k = usize::from(!s.is_cruise());
                worst[k] = worst[k].max(e);
            }
        }
    }
    println!("{backend} worst at 5 ms: cruise {:?}", worst[0]);
    println!("{backend} worst at 5 ms: launch/braking {:?}", worst[1]);
    worst
}

/// The accuracy targets, for every run and every `delta_t` (measured 2026-12-17, worst
/// of both vehicles at 5 ms: cruise 1.6e-6 m, 1.8e-8 m/s, 1.6e-7 rad/s; launch and braking
/// 8.3e-6 m, 4.1e-6 rad/s: 13x to 6000x inside the targets).
#[test]
fn rk4_meets_the_accuracy_targets() {
    check(Backend::Rk4, |cruise, _| {
        if cruise {
            TARGET_CRUISE
        } else {
            TARGET_LAUNCH_BRAKING
        }
    });
}

/// The `euler` backend (IMEX Euler) is first order: bounds about 1.5x the measured errors,
/// scaling with `delta_t` in the cruise (2026-12-17, worst of both vehicles at 5 ms: cruise
/// 1.1e-2 m, 2.6e-4 m/s, 4.6e-3 rad/s; launch and braking 4.5e-2 m, 4.3e-4 m/s, 4.5e-2 rad/s).
#[test]
fn euler_errors_per_scenario() {
    check(Backend::Euler, |cruise, delta_t| {
        let h = delta_t as f64 / 5.0;
        if cruise {
            (1.6e-2 * h, 4e-4 * h, 7e-3 * h)
        } else {
            (0.075 * h, 7e-4 * h, 0.075 * h)
        }
    });
}

/// The ratios of the errors at 4 ms and 2 ms of one run, `(position, speed, wheels)`, `None`
/// where the 2 ms error is below the reference's own accuracy ([`Scenario::floor`]).
fn ratios(s: &Scenario, backend: Backend) -> [Option<f64>; 3] {
    let (e4, e2) = (errors(s, 4, backend), errors(s, 2, backend));
    let (fp, fv, fw) = s.floor();
    let ratio = |a: f64, b: f64, floor: f64| (b > floor).then_some(a / b);
    let r = [
        ratio(e4.position, e2.position, fp),
        ratio(e4.speed, e2.speed, fv),
        ratio(e4.wheels, e2.wheels, fw),
    ];
    println!(
        "{backend} {}: 4 ms / 2 ms: position {:?} ({:.1e} / {:.1e}), speed {:?} ({:.1e} / \
         {:.1e}), wheels {:?} ({:.1e} / {:.1e})",
        s.tag(),
        r[0],
        e4.position,
        e2.position,
        r[1],
        e4.speed,
        e2.speed,
        r[2],
        e4.wheels,
        e2.wheels
    );
    r
}

/// Halving `delta_t` (4 → 2 ms) shrinks every cruise error by at least 4x (order ≥ 2) where the
/// 2 ms error is above ten times the reference's own error estimate. Measured: positions 10.7x
/// to 14.9x in all six runs; speeds and wheel speeds at 2 ms are below that floor in most runs.
#[test]
fn rk4_halving_delta_t_shrinks_the_cruise_error_at_least_4x() {
    let mut compared = 0;
    for s in scenarios().iter().filter(|s| s.is_cruise()) {
        for (r, what) in ratios(s, Backend::Rk4)
            .iter()
            .zip(["position", "speed", "wheels"])
        {
            if let Some(r) = *r {
                compared += 1;
                assert!(r >= 4.0, "{} {what}: ratio {r}", s.tag());
            }
        }
    }
    // Every cruise position error is above the floor: the test compares at least those.
    assert!(compared >= 6, "{compared} comparisons");
}

/// The `euler` backend is first order: halving `delta_t` halves its errors, roughly (ratio
/// between 1.6 and 2.6, every run).
#[test]
fn euler_is_first_order() {
    for s in &scenarios() {
        for r in ratios(s, Backend::Euler).into_iter().flatten() {
            assert!((1.6..=2.6).contains(&r), "{}: ratio {r}", s.tag());
        }
    }
}
