//! The stiff wheel-spin mode at the default 5 ms sub-step (issue 4, item 3):
//! - launch from rest (`CommonRoad` vehicle 2, accel 2.5 m/s² for 6 s) against a tight-tolerance
//!   `CommonRoad` reference (`tests/data/launch_reference.json`, DOP853 rtol 1e-10, made by
//!   `tests/data/make_launch_reference.py`): within 1 % of the speed all along, and of the
//!   final speed;
//! - steady cruising at 5, 10 and 20 m/s: wheel speeds within 1 % of the rolling speed, with no
//!   oscillation: the deviation from rolling changes direction at most once (`rk4`: one
//!   overshoot of 3e-5 of the transient) or never (`euler`); the same right-hand side under
//!   plain explicit Euler at 5 ms does oscillate, so the treatment is what makes the difference
//!   (issue 15's measurable criterion is `tests/no_oscillation.rs`);
//! - braking from 20 m/s to a stop: no wheel speed ever negative, the car stops and stays;
//! - a sweep over 0 to 45 m/s: 5 ms agrees with 1 ms sub-steps.

use kinetics2d_integrate::{Euler, Integrator, SingleTrackBackend};
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams, derivatives};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use serde_json::Value;

const LAUNCH: &str = include_str!("data/launch_reference.json");

fn model(backend: SingleTrackBackend) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        backend,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .expect("valid parameters")
}

fn run(m: &SingleTrackDrift, mut s: State, action: VehicleAction, steps: usize) -> Vec<State> {
    let mut out = vec![s];
    for _ in 0..steps {
        s = m.step(&s, action, None).expect("step").state;
        out.push(s);
    }
    out
}

#[test]
fn launch_from_rest_matches_the_tight_reference() {
    let data: Value = serde_json::from_str(LAUNCH).expect("JSON");
    assert_eq!(data["vehicle_id"].as_u64(), Some(2));
    let accel = data["accel"].as_f64().expect("accel");
    let t: Vec<f64> = data["t"]
        .as_array()
        .expect("t")
        .iter()
        .map(|x| x.as_f64().expect("t"))
        .collect();
    let reference: Vec<Vec<f64>> = data["states"]
        .as_array()
        .expect("states")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_f64().expect("x"))
                .collect()
        })
        .collect();
    assert_eq!(t.len(), 61);
    let v_end = reference[60][3];
    assert!(
        v_end > 14.0 && v_end < 15.0,
        "reference final speed {v_end}"
    );
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let states = run(
            &model(backend),
            State::new(0, 0.0, 0.0, 0.0, 0.0),
            VehicleAction::new(accel, 0.0),
            60,
        );
        for (k, (s, r)) in states.iter().zip(&reference).enumerate() {
            assert!((s.frame as f64 / 1000.0 - t[k]).abs() < 1e-12);
            // Speed within 1 % of the final speed all along; positions within 1 % of the distance.
            assert!(
                (s.speed - r[3]).abs() <= 0.01 * v_end,
                "{backend} t = {}: v {} vs {}",
                t[k],
                s.speed,
                r[3]
            );
            assert!(
                (s.x() - r[0]).abs() <= 0.01 * r[0].max(0.1),
                "{backend} t = {}: x {} vs {}",
                t[k],
                s.x(),
                r[0]
            );
            if k == 0 {
                continue; // the initial state carries no wheel speeds (rolling is implied)
            }
            // Wheel speeds within 1 % of the reference's (plus 0.05 rad/s near rest).
            let (wf, wr) = (s.omega_front.expect("wf"), s.omega_rear.expect("wr"));
            assert!(
                (wf - r[7]).abs() <= 0.01 * r[7] + 0.05,
                "{backend} t = {}: wf {wf} vs {}",
                t[k],
                r[7]
            );
            assert!(
                (wr - r[8]).abs() <= 0.01 * r[8] + 0.05,
                "{backend} t = {}: wr {wr} vs {}",
                t[k],
                r[8]
            );
        }
        let v = states[60].speed;
        let rel = (v - v_end).abs() / v_end;
        println!(
            "{backend}: launch speed after 6 s {v} vs reference {v_end} (relative error {rel:e})"
        );
        assert!(rel < 0.01, "{backend}: {v} vs {v_end}");
    }
}

/// Relative deviation of each wheel from rolling, `R ω / u_w − 1`, straight driving (δ = 0,
/// β small): `u_w ≈ v cos β`.
fn wheel_deviation(s: &State, radius: f64) -> (f64, f64) {
    let u = s.speed * s.slip_angle.expect("beta").cos();
    (
        radius * s.omega_front.expect("wf") / u - 1.0,
        radius * s.omega_rear.expect("wr") / u - 1.0,
    )
}

#[test]
fn cruising_keeps_wheels_rolling_without_oscillation() {
    let radius = SingleTrackDriftParams::bmw_320i().radius;
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let m = model(backend);
        for v0 in [5.0, 10.0, 20.0] {
            // One-step intervals of 5 ms, so every sub-step is seen.
            let mut s = State::new(0, 0.0, 0.0, 0.0, v0);
            let mut devs = Vec::new();
            for _ in 0..400 {
                s = m
                    .step(&s, VehicleAction::new(0.0, 0.0), Some(5))
                    .expect("step")
                    .state;
                devs.push(wheel_deviation(&s, radius));
            }
            let mut worst = 0.0f64;
            for (f, r) in &devs {
                worst = worst.max(f.abs()).max(r.abs());
            }
            assert!(worst < 0.01, "{backend} {v0} m/s: wheel deviation {worst}");
            // No oscillation: the deviation changes direction (by more than rounding) at most
            // once for `rk4`, never for `euler`. Until issue 15 both backends were held to "never":
            // the `rk4` backend's ARK4(3)6L[2]SA wheels now overshoot their settled slip once
            // from rolling, by 2.3e-9 at 5 m/s after a first step of 7.1e-5 (3e-5 of it), then
            // settle monotonically: one overshoot, no ringing (issue 15's criterion,
            // `tests/no_oscillation.rs`). `euler`'s backward-Euler wheels cannot overshoot.
            let allowed = usize::from(backend == SingleTrackBackend::Rk4);
            for wheel in 0..2 {
                let series: Vec<f64> = devs
                    .iter()
                    .map(|d| if wheel == 0 { d.0 } else { d.1 })
                    .collect();
                let mut reversals = 0;
                for w in series.windows(3) {
                    let (d1, d2) = (w[1] - w[0], w[2] - w[1]);
                    if d1 * d2 < 0.0 && d1.abs().min(d2.abs()) > 1e-9 {
                        reversals += 1;
                    }
                }
                assert!(
                    reversals <= allowed,
                    "{backend} {v0} m/s wheel {wheel}: {reversals} reversals"
                );
            }
            println!("{backend} cruise {v0} m/s: worst wheel deviation from rolling {worst:e}");
            assert!((s.speed - v0).abs() < 0.01 * v0);
        }
    }
}

#[test]
fn plain_explicit_euler_at_5_ms_oscillates() {
    // The same right-hand side, integrated as tactics2d does (explicit, 5 ms): the wheel speeds
    // ring around rolling instead of settling, which is what the implicit wheel update avoids.
    let p = SingleTrackDriftParams::bmw_320i();
    let v0 = 10.0;
    let roll = v0 / p.radius;
    let mut x = [0.0, 0.0, 0.0, v0, 0.0, 0.0, roll, roll];
    let mut reversals = 0;
    let mut last = 0.0;
    let mut worst = 0.0f64;
    for _ in 0..400 {
        x = Euler::step(|s: &[f64; 8]| derivatives(&p, s, 0.0, 0.0, 0.0), &x, 0.005);
        let d = p.radius * x[6] / x[3] - 1.0;
        if d * last < 0.0 {
            reversals += 1;
        }
        last = d;
        worst = worst.max(d.abs());
    }
    assert!(reversals > 100, "{reversals} sign changes");
    assert!(worst > 0.01, "{worst}");
}

#[test]
fn braking_to_a_stop_never_spins_a_wheel_backwards() {
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let m = SingleTrackDrift::new(SingleTrackDriftParams {
            backend,
            speed_range: (0.0, 50.8).into(),
            ..SingleTrackDriftParams::bmw_320i()
        })
        .expect("model");
        // -11.5 m/s² (a_max) locks the rear wheels of this rear-biased-brake car (T_sb = 0.66)
        // and it spins; the wheel speeds must stay non-negative there too, but it need not stop
        // straight.
        for accel in [-3.0, -6.0, -8.0, -11.5] {
            let mut s = State::new(0, 0.0, 0.0, 0.0, 20.0);
            let mut stopped_at = None;
            for k in 0..2000 {
                s = m
                    .step(&s, VehicleAction::new(accel, 0.0), Some(5))
                    .expect("step")
                    .state;
                let (wf, wr) = (s.omega_front.expect("wf"), s.omega_rear.expect("wr"));
                assert!(
                    wf >= 0.0 && wr >= 0.0,
                    "{backend} a = {accel}, step {k}: {wf} {wr}"
                );
                assert!(s.speed >= 0.0);
                if s.speed == 0.0 && stopped_at.is_none() {
                    stopped_at = Some(s);
                }
            }
            s.validate().expect("finite");
            if accel < -11.0 {
                continue;
            }
            let stop = stopped_at.unwrap_or_else(|| panic!("{backend} a = {accel}: never stopped"));
            // Stays stopped: no creep of position or heading afterwards, wheels at rest.
            assert_eq!(s.speed, 0.0);
            assert!((s.position - stop.position).length() < 1e-9);
            assert!(s.omega_front.expect("wf") < 0.01 && s.omega_rear.expect("wr") < 0.01);
            // Stopping distance close to v²/(2|a|) (load transfer and the blend change it a little).
            let ideal = 20.0 * 20.0 / (2.0 * -accel);
            assert!(
                (stop.x() / ideal - 1.0).abs() < 0.1,
                "{backend} a = {accel}: {} vs {ideal}",
                stop.x()
            );
        }
    }
}

#[test]
fn five_ms_agrees_with_one_ms_from_0_to_45_m_s() {
    let fine = SingleTrackDrift::new(SingleTrackDriftParams {
        delta_t: Some(1),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .expect("model");
    let coarse = model(SingleTrackBackend::Rk4);
    let radius = SingleTrackDriftParams::bmw_320i().radius;
    for v0 in [
        0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0,
    ] {
        for (accel, steer) in [
            (0.0, 0.0),
            (2.5, 0.0),
            (-4.0, 0.0),
            (0.0, 0.05),
            (1.0, -0.1),
            (-2.0, 0.3),
        ] {
            let a = VehicleAction::new(accel, steer);
            let start = State::new(0, 0.0, 0.0, 0.0, v0);
            let c = run(&coarse, start, a, 10).pop().expect("state");
            let f = run(&fine, start, a, 10).pop().expect("state");
            let tag = format!("v0 {v0} a {accel} d {steer}");
            for s in [&c, &f] {
                s.validate().expect("finite");
            }
            assert!(
                (c.speed - f.speed).abs() <= 0.005 * f.speed.abs() + 0.01,
                "{tag}: v {} vs {}",
                c.speed,
                f.speed
            );
            assert!(
                (c.position - f.position).length() <= 0.005 * f.x().abs() + 0.01,
                "{tag}"
            );
            let dyaw = (c.yaw_rate.expect("yaw") - f.yaw_rate.expect("yaw")).abs();
            assert!(
                dyaw <= 0.02 * f.yaw_rate.expect("yaw").abs() + 0.005,
                "{tag}: yaw {dyaw}"
            );
            let dw = radius * (c.omega_rear.expect("wr") - f.omega_rear.expect("wr")).abs();
            assert!(dw <= 0.01 * f.speed.abs() + 0.02, "{tag}: rear wheel {dw}");
        }
    }
}
