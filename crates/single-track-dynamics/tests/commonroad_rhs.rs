//! The right-hand side against `CommonRoad` vehiclemodels 3.0.2 (`rhs_checks.json`, ST cases).
//!
//! `CommonRoad`'s state is `[sx, sy, δ, v, ψ, ψ̇, β]` with input `[v_δ, a]`; kinetics2d's is
//! `[x, y, φ, v, φ̇, β]` with δ held. Used: every case with `|v| ≥ 0.1` (the dynamic branch) in
//! which neither of `CommonRoad`'s input constraints is active (`f[2] == v_δ`, `f[3] == a`), with
//! each vehicle's preset (μ = 1.0489, `cf = cr = 20.898083706740398`, `mass_height = h_s`).
//! Tolerance: `1e-12` relative per component, relative to `max(|f|, 1)`.

use kinetics2d_single_track_dynamics::{
    DYNAMIC_SPEED, DynamicInput, SingleTrackDynamicsParams, dynamic_rhs, rhs,
};
use kinetics2d_testkit::{data, reference};
use rstest::rstest;
use serde::Deserialize;

#[derive(Deserialize)]
struct Case {
    x: [f64; 7],
    u: [f64; 2],
    f: [f64; 7],
}

#[derive(Deserialize)]
struct Checks {
    cases: std::collections::HashMap<String, Vec<Case>>,
}

fn to_ours(x: &[f64; 7]) -> [f64; 6] {
    [x[0], x[1], x[4], x[3], x[5], x[6]]
}

fn expected(f: &[f64; 7]) -> [f64; 6] {
    [f[0], f[1], f[4], f[3], f[5], f[6]]
}

#[rstest]
#[case::ford_escort(1)]
#[case::bmw_320i(2)]
#[case::vw_vanagon(3)]
fn dynamic_branch_matches_commonroad(#[case] vehicle: u8) {
    let checks: Checks = reference::read_json(data!("commonroad_st_rhs.json"));
    let params = SingleTrackDynamicsParams::commonroad_vehicle(vehicle).unwrap();
    let mut used = 0;
    let mut worst: f64 = 0.0;
    for case in &checks.cases[&vehicle.to_string()] {
        let inactive = case.f[2] == case.u[0] && case.f[3] == case.u[1];
        if case.x[3].abs() < 0.1 || !inactive {
            continue;
        }
        let input = DynamicInput::new(&params, case.u[1], case.x[2]);
        let ours = dynamic_rhs(&to_ours(&case.x), &input);
        let want = expected(&case.f);
        for i in 0..6 {
            let e = (ours[i] - want[i]).abs() / want[i].abs().max(1.0);
            assert!(
                e <= 1e-12,
                "vehicle {vehicle}, x {:?}: component {i}: {} vs {} ({e:e})",
                case.x,
                ours[i],
                want[i]
            );
            worst = worst.max(e);
        }
        // The blended model is the dynamic one, bit for bit, above DYNAMIC_SPEED.
        if case.x[3] >= DYNAMIC_SPEED {
            assert_eq!(rhs(&to_ours(&case.x), &input), ours);
        }
        used += 1;
    }
    eprintln!("vehicle {vehicle}: {used} cases, max relative error {worst:e}");
    assert!(used >= 100, "only {used} cases used");
}
