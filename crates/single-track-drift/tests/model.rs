//! The drift model's API: construction and typed errors, the State form against the seed form,
//! defaults when the State has no yaw rate, slip angle or wheel speeds, clipping and the
//! returned action, the sub-step remainder, output conventions, a plugged-in tire, and
//! `verify_state` (never rejects the model's own output, rejects clearly infeasible states).

use kinetics2d_single_track_drift::Verifier as _;
use kinetics2d_single_track_drift::{
    SingleTrackDrift, SingleTrackDriftParams, rolling_wheel_speeds,
};
use kinetics2d_state::{Error, PhysicsModel, RangeSpec, State, Trajectory, VehicleAction};
use kinetics2d_tire::LinearTire;

mod common;

fn bmw() -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).expect("valid")
}

#[test]
fn construction_errors_name_the_field() {
    let base = SingleTrackDriftParams::default();
    let cases: Vec<(SingleTrackDriftParams, &str)> = vec![
        (SingleTrackDriftParams { lf: 0.0, ..base }, "lf"),
        (
            SingleTrackDriftParams {
                lr: f64::NAN,
                ..base
            },
            "lr",
        ),
        (SingleTrackDriftParams { mass: -1.0, ..base }, "mass"),
        (
            SingleTrackDriftParams {
                mass_height: -0.1,
                ..base
            },
            "mass_height",
        ),
        (
            SingleTrackDriftParams {
                radius: 0.0,
                ..base
            },
            "radius",
        ),
        (SingleTrackDriftParams { t_sb: -0.5, ..base }, "T_sb"),
        (
            SingleTrackDriftParams {
                t_se: f64::INFINITY,
                ..base
            },
            "T_se",
        ),
        (SingleTrackDriftParams { i_z: 0.0, ..base }, "I_z"),
        (SingleTrackDriftParams { i_yw: -1.7, ..base }, "I_yw"),
        (
            SingleTrackDriftParams {
                interval: 0,
                ..base
            },
            "interval",
        ),
        (
            SingleTrackDriftParams {
                speed_range: RangeSpec::Pair(f64::NAN, 1.0),
                ..base
            },
            "speed_range",
        ),
    ];
    for (params, field) in cases {
        let err = SingleTrackDrift::new(params).expect_err(field);
        assert!(err.to_string().contains(field), "{err} should name {field}");
    }
    let mut tire = base.tire;
    tire.params.p_ky1 = f64::NAN;
    let err = SingleTrackDrift::new(SingleTrackDriftParams { tire, ..base }).expect_err("tire");
    assert!(err.to_string().contains("tire.p_ky1"));
}

#[test]
fn lenient_and_strict_ranges() {
    let p = SingleTrackDriftParams {
        speed_range: RangeSpec::Pair(5.0, 1.0),
        steer_range: RangeSpec::Scalar(-1.0),
        accel_range: RangeSpec::Scalar(3.0),
        ..SingleTrackDriftParams::default()
    };
    let m = SingleTrackDrift::new(p).expect("lenient");
    assert_eq!(m.limits().speed, None);
    assert_eq!(m.limits().steer, None);
    assert_eq!(
        m.limits().accel.map(|b| (b.min(), b.max())),
        Some((-3.0, 3.0))
    );
    assert!(matches!(
        SingleTrackDrift::new_strict(p),
        Err(Error::InvalidRange { .. })
    ));
}

#[test]
fn step_errors() {
    let m = bmw();
    let s = State::new(0, 0.0, 0.0, 0.0, 5.0);
    assert!(matches!(
        m.step(&s, VehicleAction::new(f64::NAN, 0.0), None),
        Err(Error::NonFinite { field: "accel", .. })
    ));
    assert!(matches!(
        m.step(&s, VehicleAction::new(0.0, 0.0), Some(0)),
        Err(Error::InvalidMilliseconds { .. })
    ));
    let bad = s.with_wheel_speeds(f64::NAN, 1.0);
    assert!(matches!(
        m.step(&bad, VehicleAction::new(0.0, 0.0), None),
        Err(Error::NonFinite {
            field: "omega_front",
            ..
        })
    ));
    assert!(matches!(
        m.step_with_wheels(&s, 1.0, f64::INFINITY, 0.0, 0.0, None),
        Err(Error::NonFinite {
            field: "omega_wr",
            ..
        })
    ));
    let late = State::new(i64::MAX - 10, 0.0, 0.0, 0.0, 5.0);
    assert!(matches!(
        m.step(&late, VehicleAction::new(0.0, 0.0), None),
        Err(Error::FrameOverflow { .. })
    ));
}

#[test]
fn state_form_equals_seed_form() {
    let m = bmw();
    let s = State::new(100, 1.0, 2.0, 0.4, 12.0)
        .with_yaw_rate(0.1)
        .with_slip_angle(-0.02);
    let seed = m
        .step_with_wheels(&s, 35.0, 35.5, 1.5, 0.05, Some(40))
        .expect("seed form");
    let state_form = m
        .step(
            &s.with_wheel_speeds(35.0, 35.5),
            VehicleAction::new(1.5, 0.05),
            Some(40),
        )
        .expect("state form");
    assert_eq!(seed.state, state_form.state);
    assert_eq!(
        (seed.action.accel, seed.action.steer),
        (state_form.action.accel, state_form.action.steer)
    );
    assert_eq!(Some(seed.omega_front), seed.state.omega_front);
    assert_eq!(Some(seed.omega_rear), seed.state.omega_rear);
    let (st, wf, wr, a, d) = seed.into_tuple();
    assert_eq!(
        (st.frame, wf, wr, a, d),
        (140, seed.omega_front, seed.omega_rear, 1.5, 0.05)
    );
}

#[test]
fn missing_state_entries_start_kinematic_and_rolling() {
    let m = bmw();
    let p = m.params();
    let (v, delta) = (8.0f64, 0.1f64);
    let l = p.lf + p.lr;
    let beta = (p.lr / l * delta.tan()).atan();
    let yaw = v * beta.cos() * delta.tan() / l;
    let (wf, wr) = rolling_wheel_speeds(v, beta, delta, p.radius);
    assert_eq!(wf, v * beta.cos() * delta.cos() / p.radius);
    assert_eq!(wr, v * beta.cos() / p.radius);
    let bare = State::new(0, 0.0, 0.0, 0.0, v);
    let full = bare
        .with_yaw_rate(yaw)
        .with_slip_angle(beta)
        .with_wheel_speeds(wf, wr);
    let a = m
        .step(&bare, VehicleAction::new(0.5, delta), None)
        .expect("bare");
    let b = m
        .step(&full, VehicleAction::new(0.5, delta), None)
        .expect("full");
    assert_eq!(a.state, b.state);
}

#[test]
fn clipping_remainder_and_output_conventions() {
    let m = SingleTrackDrift::new(SingleTrackDriftParams {
        accel_range: RangeSpec::Pair(-6.0, 2.0),
        steer_range: RangeSpec::Scalar(0.3),
        speed_range: RangeSpec::Pair(0.0, 30.0),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .expect("model");
    let s = State::new(0, 0.0, 0.0, 6.2, 10.0);
    let out = m
        .step(&s, VehicleAction::new(5.0, -0.9), Some(33))
        .expect("step");
    assert_eq!(out.action, VehicleAction::new(2.0, -0.3));
    assert_eq!(out.state.frame, 33);
    assert_eq!(out.state.accel, 2.0);
    let st = out.state;
    assert!((0.0..core::f64::consts::TAU).contains(&st.heading));
    // Velocity along heading + slip angle, with the speed as its norm.
    let dir = st.heading + st.slip_angle.expect("beta");
    assert!((st.velocity.x - st.speed * dir.cos()).abs() < 1e-12);
    assert!((st.velocity.y - st.speed * dir.sin()).abs() < 1e-12);
    assert!(st.yaw_rate.is_some() && st.omega_front.is_some() && st.omega_rear.is_some());
    // The 33 ms step (6 x 5 ms + 3 ms) equals 33 one-ms steps? No: but it equals the same
    // schedule driven explicitly (5 ms steps, then one of 3 ms).
    let mut manual = s;
    for _ in 0..6 {
        manual = m
            .step(&manual, VehicleAction::new(5.0, -0.9), Some(5))
            .expect("5 ms")
            .state;
    }
    manual = m
        .step(&manual, VehicleAction::new(5.0, -0.9), Some(3))
        .expect("3 ms")
        .state;
    assert!((manual.position - st.position).length() < 1e-12);
    assert!((manual.speed - st.speed).abs() < 1e-12);
}

#[test]
fn reverse_is_kinematic_and_wheels_stay_at_rest() {
    let m = bmw(); // CommonRoad's speed range [-13.9, 50.8]
    let mut s = State::new(0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..20 {
        s = m
            .step(&s, VehicleAction::new(-1.0, 0.2), None)
            .expect("step")
            .state;
    }
    assert!((s.speed + 2.0).abs() < 0.01, "{}", s.speed);
    assert!(s.x() < -1.5);
    assert!(s.omega_front.expect("wf") < 1e-12 && s.omega_rear.expect("wr") < 1e-12);
}

#[test]
fn another_tire_plugs_in() {
    let params = SingleTrackDriftParams::bmw_320i().map_tire(LinearTire::default());
    let m = SingleTrackDrift::new(params).expect("linear tire");
    let mut s = State::new(0, 0.0, 0.0, 0.0, 10.0);
    for _ in 0..20 {
        s = m
            .step(&s, VehicleAction::new(1.0, 0.02), None)
            .expect("step")
            .state;
    }
    // Small slips: close to the Magic Formula model.
    let mut r = State::new(0, 0.0, 0.0, 0.0, 10.0);
    for _ in 0..20 {
        r = bmw()
            .step(&r, VehicleAction::new(1.0, 0.02), None)
            .expect("step")
            .state;
    }
    assert!((s.speed - r.speed).abs() < 0.05, "{} {}", s.speed, r.speed);
    assert!((s.position - r.position).length() < 0.2);
    assert!(
        SingleTrackDrift::new(params.map_tire(LinearTire {
            c_x: -1.0,
            c_y: 1.0
        }))
        .is_err()
    );
}

#[test]
fn verify_accepts_own_output_and_rejects_the_infeasible() {
    let m = common::bmw_320i_up_to(40.0);
    let actions = [
        (0.0, 0.0),
        (2.5, 0.1),
        (-8.0, -0.3),
        (11.5, 0.5),
        (-11.5, 1.066),
        (1.0, -1.066),
    ];
    let mut checked = 0;
    for v0 in [0.0, 0.2, 1.0, 5.0, 15.0, 30.0, 40.0] {
        for heading in [0.0, 3.1, 6.2] {
            let mut traj = Trajectory::new();
            let mut s = State::new(0, 0.0, 0.0, heading, v0);
            traj.push(s).expect("first");
            for (k, &(a, d)) in actions.iter().cycle().take(24).enumerate() {
                let next = m
                    .step(
                        &s,
                        VehicleAction::new(a, d),
                        Some(if k % 3 == 0 { 33 } else { 100 }),
                    )
                    .expect("step")
                    .state;
                assert!(
                    m.verify_state(&next, &s, None).expect("verify"),
                    "v0 {v0} step {k}: {next:?}"
                );
                traj.push(next).expect("push");
                s = next;
                checked += 1;
            }
            assert!(m.verify_states(&traj).expect("verify_states"));
        }
    }
    assert_eq!(checked, 7 * 3 * 24);
    let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let ok = m
        .step(&last, VehicleAction::new(0.0, 0.0), None)
        .expect("step")
        .state;
    // A teleport, an over-speed and a spin that no yaw rate can reach are rejected.
    let mut teleport = ok;
    teleport.position.x += 50.0;
    assert!(!m.verify_state(&teleport, &last, None).expect("teleport"));
    let mut fast = ok;
    fast.speed = 45.0;
    assert!(!m.verify_state(&fast, &last, None).expect("fast"));
    let mut spun = ok;
    spun.heading = 3.0;
    assert!(!m.verify_state(&spun, &last, None).expect("spun"));
    assert!(m.verify_state(&ok, &ok, Some(0)).is_err());
}
