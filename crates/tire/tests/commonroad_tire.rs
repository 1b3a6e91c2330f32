//! All 1800 tire-function evaluations of `CommonRoad` 3.0.2 (`rhs_checks.json` `tire[]`,
//! extracted to `tests/data/tire_checks.json`) reproduced to 1e-12 relative.

use kinetics2d_tire::{MagicFormula, PacejkaParams};
use serde_json::Value;

const DATA: &str = include_str!("data/tire_checks.json");
const REL: f64 = 1e-12;

fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("missing number {key}"))
}

/// The arguments `names` of a case's `args`, in that order.
fn args<const N: usize>(a: &Value, names: [&str; N]) -> [f64; N] {
    names.map(|name| num(a, name))
}

/// Relative agreement; an exact zero must be reproduced exactly.
fn close(got: f64, want: f64) -> bool {
    got == want || (got - want).abs() <= REL * want.abs()
}

fn params_from(v: &Value) -> PacejkaParams {
    let p = PacejkaParams::default();
    // Every coefficient of the data's parameter set must be the crate's default.
    let pairs = [
        ("p_cx1", p.p_cx1),
        ("p_dx1", p.p_dx1),
        ("p_dx3", p.p_dx3),
        ("p_ex1", p.p_ex1),
        ("p_kx1", p.p_kx1),
        ("p_hx1", p.p_hx1),
        ("p_vx1", p.p_vx1),
        ("r_bx1", p.r_bx1),
        ("r_bx2", p.r_bx2),
        ("r_cx1", p.r_cx1),
        ("r_ex1", p.r_ex1),
        ("r_hx1", p.r_hx1),
        ("p_cy1", p.p_cy1),
        ("p_dy1", p.p_dy1),
        ("p_dy3", p.p_dy3),
        ("p_ey1", p.p_ey1),
        ("p_ky1", p.p_ky1),
        ("p_hy1", p.p_hy1),
        ("p_hy3", p.p_hy3),
        ("p_vy1", p.p_vy1),
        ("p_vy3", p.p_vy3),
        ("r_by1", p.r_by1),
        ("r_by2", p.r_by2),
        ("r_by3", p.r_by3),
        ("r_cy1", p.r_cy1),
        ("r_ey1", p.r_ey1),
        ("r_hy1", p.r_hy1),
        ("r_vy1", p.r_vy1),
        ("r_vy3", p.r_vy3),
        ("r_vy4", p.r_vy4),
        ("r_vy5", p.r_vy5),
        ("r_vy6", p.r_vy6),
    ];
    let obj = v.as_object().expect("params object");
    assert_eq!(obj.len(), pairs.len(), "parameter count");
    for (name, value) in pairs {
        assert_eq!(num(v, name), value, "default of {name}");
    }
    p
}

#[test]
fn all_tire_evaluations_match_commonroad() {
    let data: Value = serde_json::from_str(DATA).expect("valid JSON");
    let tire = MagicFormula::new(params_from(&data["params"])).expect("valid parameters");
    let cases = data["cases"].as_array().expect("cases");
    let mut counts = [0usize; 4];
    let mut worst = 0.0f64;
    for (i, case) in cases.iter().enumerate() {
        let a = &case["args"];
        let scalar = || vec![case["result"].as_f64().expect("result")];
        let (got, want): (Vec<f64>, Vec<f64>) = match case["fn"].as_str().expect("fn") {
            "formula_longitudinal" => {
                counts[0] += 1;
                let [kappa, gamma, f_z] = args(a, ["kappa", "gamma", "F_z"]);
                (vec![tire.formula_longitudinal(kappa, gamma, f_z)], scalar())
            }
            "formula_lateral" => {
                counts[1] += 1;
                let [alpha, gamma, f_z] = args(a, ["alpha", "gamma", "F_z"]);
                let (fy, mu) = tire.formula_lateral(alpha, gamma, f_z);
                let r = case["result"].as_array().expect("pair");
                (
                    vec![fy, mu],
                    r.iter().map(|x| x.as_f64().expect("f64")).collect(),
                )
            }
            "formula_longitudinal_comb" => {
                counts[2] += 1;
                let [kappa, alpha, f0_x] = args(a, ["kappa", "alpha", "F0_x"]);
                let got = tire.formula_longitudinal_comb(kappa, alpha, f0_x);
                (vec![got], scalar())
            }
            "formula_lateral_comb" => {
                counts[3] += 1;
                let names = ["kappa", "alpha", "gamma", "mu_y", "F_z", "F0_y"];
                let [kappa, alpha, gamma, mu_y, f_z, f0_y] = args(a, names);
                let got = tire.formula_lateral_comb(kappa, alpha, gamma, mu_y, f_z, f0_y);
                (vec![got], scalar())
            }
            other => panic!("unknown function {other}"),
        };
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            assert!(close(*g, *w), "case {i} {}: got {g}, want {w}", case["fn"]);
            if *w != 0.0 {
                worst = worst.max((g - w).abs() / w.abs());
            }
        }
    }
    assert_eq!(counts, [164, 492, 572, 572]);
    assert_eq!(counts.iter().sum::<usize>(), 1800);
    println!("worst relative error {worst:e}");
}
