//! Where the drift model deliberately differs from tactics2d's `SingleTrackDrift` (listed in
//! `docs/deviations.md`, section `SingleTrackDrift`, rows R1–R4 and R6):
//! - R1: load transfer from the commanded acceleration with `mass_height` (tactics2d ignores it);
//! - R2: `CommonRoad`'s tire values (`r_cx1` 1.2568, `r_ex1` 0.65225; tactics2d master swaps
//!   them) — `crates/tire/src/pacejka.rs` checks the values, this file their effect;
//! - R3: a tanh blend into the kinematic model around 0.2 m/s instead of a hard switch at
//!   0.1 m/s: the right-hand side is nearly continuous and the heading has no jump;
//! - R4: wheel speeds never negative (tactics2d: braking at standstill drives them to
//!   −583 rad/s, 0.1.9: −2282 rad/s);
//! - R6: yaw rate, slip angle and wheel speeds carried in the State, and the kinematic start
//!   uses lr/L (tactics2d master re-initialises every step, with lr/lf).

use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams, V_MIN, derivatives};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_tire::{MagicFormula, PacejkaParams, TireModel};

mod common;

#[test]
fn r1_load_transfer_uses_mass_height() {
    let p = SingleTrackDriftParams::bmw_320i();
    let flat = SingleTrackDriftParams {
        mass_height: 0.0,
        ..p
    };
    // Braking hard in a turn: the front gains load, so it generates more cornering force.
    let roll = 15.0 / p.radius;
    let x = [0.0, 0.0, 0.0, 15.0, 0.2, -0.01, roll * 0.98, roll * 0.98];
    let with = derivatives(&p, &x, 0.05, -6.0, 0.0);
    let without = derivatives(&flat, &x, 0.05, -6.0, 0.0);
    assert!(
        (with[4] - without[4]).abs() > 0.05,
        "yaw acceleration {} vs {}",
        with[4],
        without[4]
    );
    // The loads are CommonRoad's: F_zf = m (-a h + g lr) / l, and they sum to m g.
    let l = p.lf + p.lr;
    let f_zf = p.mass * (6.0 * p.mass_height + 9.81 * p.lr) / l;
    let f_zr = p.mass * (-6.0 * p.mass_height + 9.81 * p.lf) / l;
    assert!((f_zf + f_zr - p.mass * 9.81).abs() < 1e-9);
    assert!(f_zf > p.mass * 9.81 * p.lr / l * 1.1);
    // And the model's step differs accordingly.
    let m = SingleTrackDrift::new(p).expect("model");
    let mflat = SingleTrackDrift::new(flat).expect("model");
    let s = State::new(0, 0.0, 0.0, 0.0, 15.0);
    let a = m
        .step(&s, VehicleAction::new(-6.0, 0.05), None)
        .expect("step")
        .state;
    let b = mflat
        .step(&s, VehicleAction::new(-6.0, 0.05), None)
        .expect("step")
        .state;
    assert!((a.yaw_rate.expect("yaw") - b.yaw_rate.expect("yaw")).abs() > 1e-3);
}

#[test]
fn r2_commonroad_tire_values_matter() {
    let cr = MagicFormula::default();
    let swapped = MagicFormula::new(PacejkaParams {
        r_cx1: 0.6522,
        r_ex1: 1.2568,
        ..PacejkaParams::default()
    })
    .expect("tactics2d master's values");
    // Combined slip (braking while cornering): the two sets give clearly different forces.
    let a = cr.forces(0.1, 0.1, 0.0, 5000.0);
    let b = swapped.forces(0.1, 0.1, 0.0, 5000.0);
    assert!(
        (a.fx - b.fx).abs() > 0.02 * a.fx.abs(),
        "{} vs {}",
        a.fx,
        b.fx
    );
    assert_eq!((cr.params.r_cx1, cr.params.r_ex1), (1.2568, 0.65225));
}

#[test]
fn r3_blend_instead_of_hard_switch() {
    let p = SingleTrackDriftParams::bmw_320i();
    // Across tactics2d's switch speed 0.1 m/s, the RHS changes only by the blend weight's
    // share of the dynamic part (blend_weight(0.1) = 0.018), not from one model to the other.
    let eps = 1e-9;
    let state = |v: f64| {
        let roll = v / p.radius;
        [0.0, 0.0, 0.0, v, 0.02, 0.05, roll, roll]
    };
    let below = derivatives(&p, &state(V_MIN - eps), 0.3, 1.0, 0.0);
    let above = derivatives(&p, &state(V_MIN + eps), 0.3, 1.0, 0.0);
    let jump_yaw = (below[2] - above[2]).abs();
    assert!(jump_yaw < 1e-3, "heading-rate jump {jump_yaw}");
    // Through the whole low-speed range, the heading of a slowly accelerating car in a
    // turn is smooth: no jump between consecutive 10 ms steps beyond what the speed explains.
    let m = SingleTrackDrift::new(p).expect("model");
    let mut s = State::new(0, 0.0, 0.0, 0.0, 0.0);
    let mut max_rate = 0.0f64;
    for _ in 0..100 {
        let next = m
            .step(&s, VehicleAction::new(0.5, 0.3), Some(10))
            .expect("step")
            .state;
        let mut dh = next.heading - s.heading;
        if dh < -1.0 {
            dh += core::f64::consts::TAU;
        }
        max_rate = max_rate.max(dh.abs() / 0.01);
        s = next;
    }
    // Kinematic yaw rate at the final speed is the largest the heading should turn at.
    let l = p.lf + p.lr;
    let kin = s.speed * 0.3f64.tan() / l;
    assert!(max_rate < 1.2 * kin + 1e-3, "{max_rate} vs {kin}");
}

#[test]
fn r4_no_negative_wheel_spin_when_braking_at_standstill() {
    let m = common::bmw_320i_up_to(50.0);
    let mut s = State::new(0, 0.0, 0.0, 0.0, 0.0).with_wheel_speeds(0.0, 0.0);
    for _ in 0..30 {
        s = m
            .step(&s, VehicleAction::new(-5.0, 0.2), None)
            .expect("step")
            .state;
        assert!(s.omega_front.expect("wf") >= 0.0 && s.omega_rear.expect("wr") >= 0.0);
        assert_eq!(s.speed, 0.0);
        assert!(s.position.length() < 1e-9);
    }
    // A negative wheel speed given by the user (e.g. replayed from tactics2d) is read as 0.
    let out = m
        .step_with_wheels(
            &State::new(0, 0.0, 0.0, 0.0, 3.0),
            -583.0,
            -10.0,
            0.0,
            0.0,
            None,
        )
        .expect("step");
    assert!(out.omega_front >= 0.0 && out.omega_rear >= 0.0);
}

#[test]
fn r6_dynamic_states_carried_and_kinematic_start_uses_l() {
    let p = SingleTrackDriftParams::bmw_320i();
    let m = SingleTrackDrift::new(p).expect("model");
    let delta = 0.2f64;
    let l = p.lf + p.lr;
    // Two steps of 100 ms equal one call chain where the state carries yaw rate and slip:
    // re-initialising them (as tactics2d master does) gives a different answer.
    let s0 = State::new(0, 0.0, 0.0, 0.0, 12.0);
    let s1 = m
        .step(&s0, VehicleAction::new(0.0, delta), None)
        .expect("1")
        .state;
    let s2 = m
        .step(&s1, VehicleAction::new(0.0, delta), None)
        .expect("2")
        .state;
    let mut reset = s1;
    reset.yaw_rate = None;
    reset.slip_angle = None;
    let r2 = m
        .step(&reset, VehicleAction::new(0.0, delta), None)
        .expect("reset")
        .state;
    assert!((s2.yaw_rate.expect("yaw") - r2.yaw_rate.expect("yaw")).abs() > 1e-4);
    // The kinematic start: β = atan(lr/L tan δ), not atan(lr/lf tan δ).
    let beta_l = (p.lr / l * delta.tan()).atan();
    let beta_lf = (p.lr / p.lf * delta.tan()).atan();
    let bare = m
        .step(&s0, VehicleAction::new(0.0, delta), Some(1))
        .expect("1 ms")
        .state;
    let beta = bare.slip_angle.expect("beta");
    assert!((beta - beta_l).abs() < (beta - beta_lf).abs());
    assert!((beta - beta_l).abs() < 0.01, "{beta} vs {beta_l}");
}
