//! Construction: typed errors for bad parameters and inputs, the strict constructor, the
//! `delta_t` normalisation, and the `CommonRoad` presets against `params_vehicles.json`.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::{Error, PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::properties::assert_strict_refuses_what_lenient_drops;
use rstest::rstest;

#[rstest]
#[case::zero_lf(SingleTrackKinematicsParams { lf: 0.0, ..Default::default() }, "lf")]
#[case::negative_lr(SingleTrackKinematicsParams { lr: -1.0, ..Default::default() }, "lr")]
#[case::nan_lf(SingleTrackKinematicsParams { lf: f64::NAN, ..Default::default() }, "lf")]
#[case::nan_range(SingleTrackKinematicsParams { speed_range: RangeSpec::Pair(0.0, f64::INFINITY), ..Default::default() }, "speed_range")]
#[case::zero_interval(SingleTrackKinematicsParams { interval: 0, ..Default::default() }, "interval")]
// tactics2d 0.1.9 takes a negative grip and flips the yaw rate (docs/deviations.md K8).
#[case::negative_mu(SingleTrackKinematicsParams { mu: Some(-0.5), ..Default::default() }, "mu")]
#[case::nan_mu(SingleTrackKinematicsParams { mu: Some(f64::NAN), ..Default::default() }, "mu")]
fn bad_parameters_are_typed_errors(
    #[case] params: SingleTrackKinematicsParams,
    #[case] names: &str,
) {
    let err = SingleTrackKinematics::new(params).unwrap_err();
    assert!(err.to_string().contains(names), "{err}");
}

#[test]
fn strict_constructor_refuses_what_lenient_drops() {
    let params = SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(0.5, -0.5),
        ..Default::default()
    };
    assert_strict_refuses_what_lenient_drops::<SingleTrackKinematics>(params, "steer_range");
    let scalar = SingleTrackKinematicsParams {
        accel_range: RangeSpec::Scalar(3.0),
        ..Default::default()
    };
    let m = SingleTrackKinematics::new_strict(scalar).unwrap();
    assert_eq!(
        m.limits().accel.map(|b| (b.min(), b.max())),
        Some((-3.0, 3.0))
    );
}

#[test]
fn bad_inputs_are_typed_errors() {
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams::default()).unwrap();
    let ok = State::new(0, 0.0, 0.0, 0.0, 1.0);
    let mut nan = ok;
    nan.speed = f64::NAN;
    assert!(matches!(
        m.step(&nan, VehicleAction::default(), None),
        Err(Error::NonFinite { field: "speed", .. })
    ));
    assert!(matches!(
        m.step(&ok, VehicleAction::new(f64::INFINITY, 0.0), None),
        Err(Error::NonFinite { field: "accel", .. })
    ));
    assert!(matches!(
        m.step(&ok, VehicleAction::default(), Some(0)),
        Err(Error::InvalidMilliseconds { .. })
    ));
    let late = State::new(i64::MAX, 0.0, 0.0, 0.0, 1.0);
    assert!(matches!(
        m.step(&late, VehicleAction::default(), None),
        Err(Error::FrameOverflow { .. })
    ));
}

#[rstest]
#[case::default_is_5(None, 100, 5)]
#[case::clipped_to_interval(Some(200), 100, 100)]
#[case::at_least_1(Some(0), 100, 1)]
#[case::none_not_clipped(None, 4, 5)]
fn delta_t_is_normalised(
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
    #[case] expected: u32,
) {
    let m = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        delta_t,
        interval,
        ..Default::default()
    })
    .unwrap();
    assert_eq!(m.delta_t(), expected);
    assert_eq!(m.interval(), interval);
}

#[test]
fn tactics2d_defaults() {
    let p = SingleTrackKinematicsParams::tactics2d_defaults(1.2, 1.6);
    assert_eq!(
        (p.lf, p.lr, p.interval, p.delta_t, p.backend),
        (1.2, 1.6, 100, None, SingleTrackBackend::Rk4)
    );
    assert_eq!(
        (p.steer_range, p.speed_range, p.accel_range),
        (
            RangeSpec::Unbounded,
            RangeSpec::Unbounded,
            RangeSpec::Unbounded
        )
    );
    assert!((p.wheel_base() - 2.8).abs() < 1e-15);
}

// The ranges, the strict constructor and no preset 0 or 4 in the kit's check; the axle
// distances here.
kinetics2d_testkit::commonroad_presets_test!(
    SingleTrackKinematics,
    SingleTrackKinematicsParams,
    |v, p| {
        assert_eq!((p.lf, p.lr), (v.params.a, v.params.b));
    }
);

/// Any finite input gives a finite output or a typed error (`Error::Overflow` when the
/// magnitudes are too large for f64), never NaN and never a panic.
#[test]
fn never_panics_never_nan() {
    kinetics2d_testkit::properties::assert_default_finite_or_overflow::<SingleTrackKinematics>(64);
}
