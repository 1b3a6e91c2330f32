//! The sub-step schedule of docs/semantics.md §1, as tables.

use kinetics2d_integrate::{Schedule, normalize_delta_t};
use rstest::rstest;

#[rstest]
#[case::interval33_dt5(33, Some(5), 5, 6, 3, 7)]
#[case::interval4_default(4, None, 5, 0, 4, 1)]
#[case::default(100, None, 5, 20, 0, 20)]
#[case::dt_zero_becomes_one(100, Some(0), 1, 100, 0, 100)]
#[case::dt_negative_becomes_one(100, Some(-3), 1, 100, 0, 100)]
#[case::dt_above_interval_becomes_interval(100, Some(200), 100, 1, 0, 1)]
#[case::dt_equal_interval(3, Some(5), 3, 1, 0, 1)]
#[case::interval9_dt5(9, Some(5), 5, 1, 4, 2)]
#[case::interval50_dt3(50, Some(3), 3, 16, 2, 17)]
#[case::one_ms(1, Some(1), 1, 1, 0, 1)]
fn schedule_table(
    #[case] interval: u32,
    #[case] delta_t: Option<i64>,
    #[case] dt: u32,
    #[case] full: u32,
    #[case] remainder: u32,
    #[case] count: u32,
) {
    let s = Schedule::new(interval, delta_t).unwrap();
    assert_eq!(s.delta_t_ms(), dt);
    assert_eq!(s.full_steps(), full);
    assert_eq!(s.remainder_ms(), remainder);
    assert_eq!(s.len(), count);
    let steps: Vec<f64> = s.iter().collect();
    assert_eq!(steps.len(), count as usize);
    assert_eq!(s.iter().len(), count as usize);
    // The sub-steps add up to the interval, in ms, exactly.
    let total_ms: f64 = steps.iter().map(|h| (h * 1000.0).round()).sum();
    assert_eq!(total_ms, f64::from(interval));
    // Full sub-steps first, the remainder last.
    for h in &steps[..full as usize] {
        assert_eq!(*h, f64::from(dt) / 1000.0);
    }
    if remainder > 0 {
        assert_eq!(*steps.last().unwrap(), f64::from(remainder) / 1000.0);
    }
}

#[test]
fn thirty_three_with_five_is_six_fives_and_a_three() {
    let steps: Vec<f64> = Schedule::new(33, Some(5)).unwrap().into_iter().collect();
    assert_eq!(steps, [0.005, 0.005, 0.005, 0.005, 0.005, 0.005, 0.003]);
}

#[test]
fn zero_interval_is_an_error() {
    let err = Schedule::new(0, Some(5)).unwrap_err();
    assert!(err.to_string().contains("interval"), "{err}");
    assert!(
        Schedule::with_delta_t(10, 0)
            .unwrap_err()
            .to_string()
            .contains("delta_t")
    );
}

/// The `delta_t_normalization` rows of tactics2d 0.1.9's `constructor_normalization.json`
/// (a `None` interval there means the default 100 ms).
#[rstest]
#[case(None, 100, 5)]
#[case(None, 3, 5)]
#[case(Some(0), 100, 1)]
#[case(Some(-3), 100, 1)]
#[case(Some(5), 3, 3)]
#[case(Some(7), 33, 7)]
#[case(Some(10), 100, 10)]
#[case(Some(200), 100, 100)]
fn delta_t_normalisation_matches_tactics2d(
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
    #[case] expected: u32,
) {
    assert_eq!(normalize_delta_t(delta_t, interval), expected);
}
