//! The drift model against tight-tolerance solutions of `CommonRoad` 3.0.2 STD's own equations
//! (issue 15, item 1): `tests/data/std_dop853_reference.json` (DOP853 at rtol = atol = 1e-12, the
//! action held per 100 ms interval; made by `tests/data/generate_dop853.py`), two vehicles
//! (`CommonRoad` 1 and 2, the presets `ford_escort` and `bmw_320i`), cruise at 8, 15 and 25 m/s
//! with a smooth steer, a launch from rest, braking from 20 m/s to about 0.6 m/s, 6 s each, at
//! `delta_t` 2, 4 and 5 ms, both backends.
//!
//! The model steps through the `PhysicsModel::step` State form, carrying the yaw rate, slip
//! angle and wheel speeds. The bounds asserted here are what the current scheme (backward-Euler
//! wheels, explicit body with the slips held: first order in the wheels) meets, with a margin
//! of about 1.5–2x over the measured errors; `rk4_errors_per_scenario` prints the table. The
//! issue's targets (`dop853::TARGET_CRUISE`, `dop853::TARGET_LAUNCH_BRAKING`: cruise positions
//! ≤ 2e-5 m, speed ≤ 1e-5 m/s, wheels ≤ 1e-3 rad/s; launch and braking positions ≤ 1e-4 m,
//! wheels ≤ 1e-2 rad/s; halving `delta_t` shrinks the cruise error ≥ 4x) are not met by this
//! scheme and become the assertions when the higher-order integrator lands.

mod dop853;

use dop853::{Errors, Scenario, preset, run, scenarios};
use kinetics2d_integrate::SingleTrackBackend as Backend;
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{DVec2, PhysicsModel, State, VehicleAction};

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
    [
        out.position.x,
        out.position.y,
        out.heading,
        out.speed,
        out.yaw_rate.expect("yaw rate"),
        out.slip_angle.expect("slip angle"),
        out.omega_front.expect("omega_f"),
        out.omega_rear.expect("omega_r"),
    ]
}

fn errors(s: &Scenario, delta_t: i64, backend: Backend) -> Errors {
    let m = model(s.vehicle, delta_t, backend);
    let got = run(s, |x, a, d| step(&m, x, a, d));
    Errors::of(&got, &s.states)
}

/// Bounds `(position m, speed m/s, wheels rad/s)` the current scheme meets at each `delta_t`
/// (ms), per scenario class: the measured errors ×1.5 or so. Cruise errors are first order in
/// `delta_t`; in the launch and braking the position and speed errors are not monotone in it
/// (the low-speed phase dominates), so only their wheel bound scales.
///
/// Measured (2026-12-17), worst of both vehicles:
///
/// | backend | class | 2 ms: pos, v, ω | 5 ms: pos, v, ω |
/// |---|---|---|---|
/// | rk4 | cruise | 3.9e-4, 1.2e-4, 1.9e-3 | 1.0e-3, 3.1e-4, 4.9e-3 |
/// | rk4 | launch, braking | 5.6e-3, 1.5e-3, 2.2e-2 | 7.3e-3, 1.8e-3, 4.8e-2 |
/// | euler | cruise | 4.3e-3, 9.8e-5, 1.8e-3 | 1.1e-2, 2.8e-4, 4.6e-3 |
/// | euler | launch, braking | 2.2e-2, 1.1e-3, 2.2e-2 | 5.0e-2, 7.8e-4, 4.8e-2 |
fn current_bounds(backend: Backend, cruise: bool, delta_t: i64) -> (f64, f64, f64) {
    let h = delta_t as f64 / 5.0;
    let euler = matches!(backend, Backend::Euler);
    match (euler, cruise) {
        (false, true) => (1.6e-3 * h, 5e-4 * h, 7.5e-3 * h),
        (false, false) => (1.2e-2, 3e-3, 0.075 * h),
        (true, true) => (1.6e-2 * h, 4.5e-4 * h, 7e-3 * h),
        (true, false) => (0.075 * h, 2e-3, 0.075 * h),
    }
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

#[test]
fn rk4_errors_per_scenario() {
    check_backend(Backend::Rk4);
}

#[test]
fn euler_errors_per_scenario() {
    check_backend(Backend::Euler);
}

fn check_backend(backend: Backend) {
    let all = scenarios();
    let mut worst = [Errors::default(); 2];
    for s in &all {
        for delta_t in [2, 4, 5] {
            let e = errors(s, delta_t, backend);
            print_row(s, delta_t, backend, &e);
            let (p, v, w) = current_bounds(backend, s.is_cruise(), delta_t);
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
}

/// The current scheme is first order: halving `delta_t` (4 → 2 ms) halves the wheel-speed error
/// of every scenario, roughly (ratio between 1.6 and 2.6). The target for the new
/// integrator is a ratio of at least 4 in the cruise cases.
#[test]
fn current_scheme_is_first_order_in_the_wheels() {
    for s in &scenarios() {
        let e4 = errors(s, 4, Backend::Rk4);
        let e2 = errors(s, 2, Backend::Rk4);
        let ratio = e4.wheels / e2.wheels;
        println!(
            "{}: wheel error 4 ms {:.2e}, 2 ms {:.2e}, ratio {ratio:.2}; position ratio {:.2}",
            s.tag(),
            e4.wheels,
            e2.wheels,
            e4.position / e2.position
        );
        assert!((1.6..=2.6).contains(&ratio), "{}: ratio {ratio}", s.tag());
    }
}
