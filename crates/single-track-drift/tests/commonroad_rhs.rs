//! The right-hand side against `CommonRoad` 3.0.2 `vehicle_dynamics_std` (`rhs_checks.json`
//! `models.std`, extracted to `tests/data/std_rhs_checks.json`): every component that exists in
//! the drift model's state, to 1e-10 relative.
//!
//! `CommonRoad` applies its steering-rate and acceleration constraints inside the RHS; the model
//! applies its own ranges before. `inactive_constraints` checks every case whose inputs pass
//! `CommonRoad`'s constraints unchanged, with the raw inputs; `all_cases_with_commonroad_constraints`
//! checks all cases with the inputs put through a copy of `CommonRoad`'s constraint functions
//! (itself checked against the file's `constraints[]` evaluations).

use kinetics2d_single_track_drift::{SingleTrackDriftParams, derivatives};
use kinetics2d_tire::{MagicFormula, PacejkaParams};
use serde_json::Value;

const DATA: &str = include_str!("data/std_rhs_checks.json");
const REL: f64 = 1e-10;

fn f(v: &Value, key: &str) -> f64 {
    v[key].as_f64().unwrap_or_else(|| panic!("missing {key}"))
}

fn vec_of(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

struct Vehicle {
    params: SingleTrackDriftParams,
    steering: [f64; 4],     // min, max, v_min, v_max
    longitudinal: [f64; 4], // v_min, v_max, v_switch, a_max
}

fn vehicle(v: &Value) -> Vehicle {
    let p = &v["params"];
    let tire = &p["tire"];
    let d = PacejkaParams::default();
    assert_eq!(f(tire, "r_cx1"), d.r_cx1);
    assert_eq!(f(tire, "r_ex1"), d.r_ex1);
    assert_eq!(f(tire, "p_ky1"), d.p_ky1);
    assert_eq!(f(tire, "r_vy6"), d.r_vy6);
    let params = SingleTrackDriftParams {
        lf: f(p, "a"),
        lr: f(p, "b"),
        mass: f(p, "m"),
        mass_height: f(p, "h_s"),
        radius: f(p, "R_w"),
        t_sb: f(p, "T_sb"),
        t_se: f(p, "T_se"),
        i_z: f(p, "I_z"),
        i_yw: f(p, "I_y_w"),
        tire: MagicFormula::new(d).expect("tire"),
        ..SingleTrackDriftParams::default()
    };
    let s = &p["steering"];
    let l = &p["longitudinal"];
    Vehicle {
        params,
        steering: [f(s, "min"), f(s, "max"), f(s, "v_min"), f(s, "v_max")],
        longitudinal: [
            f(l, "v_min"),
            f(l, "v_max"),
            f(l, "v_switch"),
            f(l, "a_max"),
        ],
    }
}

/// `CommonRoad`'s `steering_constraints`.
fn steering_constraints(delta: f64, vd: f64, s: [f64; 4]) -> f64 {
    let [min, max, v_min, v_max] = s;
    if (delta <= min && vd <= 0.0) || (delta >= max && vd >= 0.0) {
        0.0
    } else if vd <= v_min {
        v_min
    } else if vd >= v_max {
        v_max
    } else {
        vd
    }
}

/// `CommonRoad`'s `acceleration_constraints`.
fn acceleration_constraints(v: f64, a: f64, q: [f64; 4]) -> f64 {
    let [v_min, v_max, v_switch, a_max] = q;
    let pos_limit = if v > v_switch {
        a_max * v_switch / v
    } else {
        a_max
    };
    if (v <= v_min && a <= 0.0) || (v >= v_max && a >= 0.0) {
        0.0
    } else if a <= -a_max {
        -a_max
    } else if a >= pos_limit {
        pos_limit
    } else {
        a
    }
}

fn close(got: f64, want: f64) -> bool {
    got == want || (got - want).abs() <= REL * want.abs()
}

/// Compares one case; returns the largest relative error.
fn check_case(
    p: &SingleTrackDriftParams,
    x: &[f64],
    u0: f64,
    u1: f64,
    want: &[f64],
    tag: &str,
) -> f64 {
    assert_eq!((x.len(), want.len()), (9, 9));
    // CommonRoad [sx, sy, δ, v, ψ, ψ̇, β, ω_f, ω_r] -> kinetics2d [x, y, φ, v, φ̇, β, ω_f, ω_r].
    let state = [x[0], x[1], x[4], x[3], x[5], x[6], x[7], x[8]];
    let got = derivatives(p, &state, x[2], u1, u0);
    let want = [
        want[0], want[1], want[4], want[3], want[5], want[6], want[7], want[8],
    ];
    let mut worst = 0.0f64;
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            close(*g, w),
            "{tag} component {i}: got {g}, want {w} (x = {x:?}, u = {u0}, {u1})"
        );
        if w != 0.0 {
            worst = worst.max((g - w).abs() / w.abs());
        }
    }
    worst
}

#[test]
fn constraint_copies_match_commonroad() {
    let data: Value = serde_json::from_str(DATA).expect("JSON");
    let vehicles: Vec<Vehicle> = ["1", "2", "3"]
        .iter()
        .map(|k| vehicle(&data["vehicles"][k]))
        .collect();
    let mut n = 0;
    for c in data["constraints"].as_array().expect("constraints") {
        let id = usize::try_from(c["vehicle"].as_u64().expect("id")).expect("id") - 1;
        if id >= vehicles.len() {
            continue;
        }
        let a = &c["args"];
        let want = c["result"].as_f64().expect("result");
        let got = match c["fn"].as_str().expect("fn") {
            "steering_constraints" => steering_constraints(
                f(a, "steering_angle"),
                f(a, "steering_velocity"),
                vehicles[id].steering,
            ),
            "acceleration_constraints" => acceleration_constraints(
                f(a, "velocity"),
                f(a, "acceleration"),
                vehicles[id].longitudinal,
            ),
            other => panic!("unknown {other}"),
        };
        assert_eq!(got, want, "{c}");
        n += 1;
    }
    assert!(n > 300, "only {n} constraint evaluations checked");
}

/// One of the data's right-hand-side cases: `CommonRoad`'s state `x`, input `u` and derivative
/// `want`, and the input after `CommonRoad`'s constraints (`u0`: steering rate, `u1`:
/// acceleration).
struct Case {
    x: Vec<f64>,
    u: Vec<f64>,
    want: Vec<f64>,
    u0: f64,
    u1: f64,
}

/// Calls `each` with every case of vehicles 1, 2 and 3, in order: the vehicle's index (0 to 2),
/// the vehicle, the case and its tag (`veh {id} case {i}`).
fn for_each_case(mut each: impl FnMut(usize, &Vehicle, &Case, &str)) {
    let data: Value = serde_json::from_str(DATA).expect("JSON");
    for (k, id) in ["1", "2", "3"].into_iter().enumerate() {
        let v = &data["vehicles"][id];
        let veh = vehicle(v);
        for (i, case) in v["cases"].as_array().expect("cases").iter().enumerate() {
            let (x, u, want) = (vec_of(&case["x"]), vec_of(&case["u"]), vec_of(&case["f"]));
            let u0 = steering_constraints(x[2], u[0], veh.steering);
            let u1 = acceleration_constraints(x[3], u[1], veh.longitudinal);
            let case = Case { x, u, want, u0, u1 };
            each(k, &veh, &case, &format!("veh {id} case {i}"));
        }
    }
}

#[test]
fn inactive_constraints() {
    let mut checked = [0usize; 3];
    let mut skipped = [0usize; 3];
    let mut worst = 0.0f64;
    for_each_case(|k, veh, c, tag| {
        if c.u0 != c.u[0] || c.u1 != c.u[1] {
            skipped[k] += 1;
            return;
        }
        worst = worst.max(check_case(&veh.params, &c.x, c.u[0], c.u[1], &c.want, tag));
        checked[k] += 1;
    });
    println!(
        "checked {checked:?}, skipped (active constraint) {skipped:?}, worst relative {worst:e}"
    );
    // 335 cases per vehicle; these many have inactive constraints.
    assert_eq!(checked, [159, 168, 152]);
    assert_eq!(skipped, [176, 167, 183]);
}

#[test]
fn all_cases_with_commonroad_constraints() {
    let mut checked = 0;
    let mut negative_omega = 0;
    let mut low_speed = 0;
    for_each_case(|_, veh, c, tag| {
        // CommonRoad's f[2] and f[3] (kinematic part) are the constrained inputs.
        assert_eq!(c.want[2], c.u0);
        check_case(&veh.params, &c.x, c.u0, c.u1, &c.want, tag);
        checked += 1;
        negative_omega += usize::from(c.x[7] < 0.0 || c.x[8] < 0.0);
        low_speed += usize::from(c.x[3] < 0.3);
    });
    assert_eq!(checked, 3 * 335);
    // The edge cases are in the set: negative wheel speeds and the blend zone.
    assert!(
        negative_omega > 200 && low_speed > 100,
        "{negative_omega} {low_speed}"
    );
}
