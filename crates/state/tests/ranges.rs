//! The range rule of docs/semantics.md §1 against every applicable row of tactics2d 0.1.9's
//! `constructor_normalization.json` (copied into `tests/data`).
//!
//! Rows that Rust cannot express are mapped as docs/deviations.md says: the Python `int` row
//! (`5`) is the number 5 (A2: kinetics2d reads it as a number, tactics2d drops it), and the
//! three-element row has no `RangeSpec` (A3: the command line refuses it).

use kinetics2d_state::{Bounds, RangeKind, RangeSpec};
use rstest::rstest;
use serde_json::Value;

fn table() -> Vec<Value> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/constructor_normalization.json"
    ))
    .unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    data["range_normalization"].as_array().unwrap().clone()
}

/// Parses a row's `input` (Python repr) into a `RangeSpec`; `None` for rows Rust cannot
/// express.
fn spec(input: &str) -> Option<RangeSpec> {
    let input = input.trim();
    if input == "None" {
        return Some(RangeSpec::Unbounded);
    }
    let inner = input
        .strip_prefix("np.float64(")
        .and_then(|s| s.strip_suffix(')'))
        .unwrap_or(input);
    let trimmed = inner.trim_matches(|c| c == '(' || c == ')' || c == '[' || c == ']');
    let parts: Vec<f64> = trimmed
        .split(',')
        .map(|p| p.trim().parse().unwrap())
        .collect();
    match parts.as_slice() {
        [f] => Some(RangeSpec::Scalar(*f)),
        [a, b] => Some(RangeSpec::Pair(*a, *b)),
        _ => None,
    }
}

fn expected(v: &Value) -> Option<(f64, f64)> {
    v.as_array()
        .map(|a| (a[0].as_f64().unwrap(), a[1].as_f64().unwrap()))
}

fn as_pair(b: Option<Bounds>) -> Option<(f64, f64)> {
    b.map(|b| (b.min(), b.max()))
}

#[rstest]
#[case::point_mass_speed("PointMass", "speed_range", RangeKind::Magnitude)]
#[case::point_mass_accel("PointMass", "accel_range", RangeKind::Magnitude)]
#[case::kinematics_steer("SingleTrackKinematics", "steer_range", RangeKind::Symmetric)]
#[case::kinematics_speed("SingleTrackKinematics", "speed_range", RangeKind::Symmetric)]
#[case::kinematics_accel("SingleTrackKinematics", "accel_range", RangeKind::Symmetric)]
#[case::dynamics_steer("SingleTrackDynamics", "steer_range", RangeKind::Symmetric)]
#[case::dynamics_speed("SingleTrackDynamics", "speed_range", RangeKind::Symmetric)]
#[case::drift_accel("SingleTrackDrift", "accel_range", RangeKind::Symmetric)]
fn lenient_rule_matches_tactics2d(
    #[case] model: &str,
    #[case] field: &str,
    #[case] kind: RangeKind,
) {
    let mut checked = 0;
    for row in table() {
        let input = row["input"].as_str().unwrap();
        let Some(spec) = spec(input) else {
            // A3: a three-element sequence is not a RangeSpec.
            assert_eq!(input, "(1.0, 2.0, 3.0)");
            continue;
        };
        let ours = as_pair(spec.lenient("range", kind).unwrap());
        if input == "5" {
            // A2: a Python int is dropped by tactics2d; kinetics2d reads the number 5.
            assert!(row[model][field].is_null());
            let five = match kind {
                RangeKind::Magnitude => (0.0, 5.0),
                RangeKind::Symmetric => (-5.0, 5.0),
            };
            assert_eq!(ours, Some(five));
            continue;
        }
        assert_eq!(
            ours,
            expected(&row[model][field]),
            "{model}.{field} for input {input}"
        );
        checked += 1;
    }
    assert_eq!(checked, table().len() - 2);
}

#[rstest]
#[case::negative_scalar(RangeSpec::Scalar(-5.0), RangeKind::Symmetric)]
#[case::empty_pair(RangeSpec::Pair(5.0, 5.0), RangeKind::Symmetric)]
#[case::reversed_pair(RangeSpec::Pair(3.0, 1.0), RangeKind::Magnitude)]
#[case::negative_magnitude_end(RangeSpec::Pair(-5.0, 5.0), RangeKind::Magnitude)]
#[case::negative_magnitude_pair(RangeSpec::Pair(-5.0, -1.0), RangeKind::Magnitude)]
fn strict_rule_refuses_what_lenient_changes(#[case] spec: RangeSpec, #[case] kind: RangeKind) {
    let err = spec.strict("speed_range", kind).unwrap_err();
    assert!(err.to_string().contains("speed_range"), "{err}");
}

#[rstest]
#[case::none(RangeSpec::Unbounded, RangeKind::Symmetric, None)]
#[case::scalar(RangeSpec::Scalar(5.0), RangeKind::Symmetric, Some((-5.0, 5.0)))]
#[case::zero(RangeSpec::Scalar(0.0), RangeKind::Magnitude, Some((0.0, 0.0)))]
#[case::pair(RangeSpec::Pair(-5.0, -1.0), RangeKind::Symmetric, Some((-5.0, -1.0)))]
#[case::magnitude_pair(RangeSpec::Pair(0.0, 2.0), RangeKind::Magnitude, Some((0.0, 2.0)))]
fn strict_rule_keeps_what_is_well_formed(
    #[case] spec: RangeSpec,
    #[case] kind: RangeKind,
    #[case] want: Option<(f64, f64)>,
) {
    assert_eq!(as_pair(spec.strict("steer_range", kind).unwrap()), want);
}

#[test]
fn non_finite_is_an_error_in_both_rules() {
    for spec in [
        RangeSpec::Scalar(f64::NAN),
        RangeSpec::Pair(0.0, f64::INFINITY),
    ] {
        for kind in [RangeKind::Magnitude, RangeKind::Symmetric] {
            assert!(
                spec.lenient("accel_range", kind)
                    .unwrap_err()
                    .to_string()
                    .contains("accel_range")
            );
            assert!(spec.strict("accel_range", kind).is_err());
        }
    }
}
