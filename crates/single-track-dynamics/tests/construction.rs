//! Construction: typed errors, the strict constructor, seed defaults, and the `CommonRoad`
//! presets against `params_vehicles.json`.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{Error, PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::properties::assert_strict_refuses_what_lenient_drops;
use rstest::rstest;

#[rstest]
#[case::zero_mass(SingleTrackDynamicsParams { mass: 0.0, ..Default::default() }, "mass")]
#[case::negative_lf(SingleTrackDynamicsParams { lf: -1.0, ..Default::default() }, "lf")]
#[case::nan_lr(SingleTrackDynamicsParams { lr: f64::NAN, ..Default::default() }, "lr")]
#[case::zero_inertia(SingleTrackDynamicsParams { i_z: 0.0, ..Default::default() }, "I_z")]
#[case::negative_height(SingleTrackDynamicsParams { mass_height: -0.1, ..Default::default() }, "mass_height")]
#[case::negative_mu(SingleTrackDynamicsParams { mu: -0.1, ..Default::default() }, "mu")]
#[case::nan_cf(SingleTrackDynamicsParams { cf: f64::NAN, ..Default::default() }, "cf")]
#[case::negative_cr(SingleTrackDynamicsParams { cr: -1.0, ..Default::default() }, "cr")]
#[case::zero_interval(SingleTrackDynamicsParams { interval: 0, ..Default::default() }, "interval")]
fn bad_parameters_are_typed_errors(#[case] params: SingleTrackDynamicsParams, #[case] names: &str) {
    let err = SingleTrackDynamics::new(params).unwrap_err();
    assert!(err.to_string().contains(names), "{err}");
}

#[test]
fn strict_constructor_and_inputs() {
    let params = SingleTrackDynamicsParams {
        speed_range: RangeSpec::Scalar(-1.0),
        ..Default::default()
    };
    assert_strict_refuses_what_lenient_drops::<SingleTrackDynamics>(params, "speed_range");
    let m = SingleTrackDynamics::new(SingleTrackDynamicsParams::default()).unwrap();
    let bad = State::new(0, 0.0, 0.0, 0.0, 1.0).with_slip_angle(f64::NAN);
    assert!(matches!(
        m.step(&bad, VehicleAction::default(), None),
        Err(Error::NonFinite {
            field: "slip_angle",
            ..
        })
    ));
    assert!(matches!(
        m.step(
            &State::new(0, 0.0, 0.0, 0.0, 1.0),
            VehicleAction::new(0.0, f64::NAN),
            None
        ),
        Err(Error::NonFinite { field: "steer", .. })
    ));
    assert_eq!(m.delta_t(), 5);
    assert_eq!(m.interval(), 100);
}

#[test]
fn tactics2d_defaults() {
    let p = SingleTrackDynamicsParams::tactics2d_defaults(1.2, 1.5, 1200.0, 0.5);
    assert_eq!((p.lf, p.lr, p.mass, p.mass_height), (1.2, 1.5, 1200.0, 0.5));
    assert_eq!((p.mu, p.i_z, p.cf, p.cr), (0.7, 1500.0, 20.89, 20.89));
    assert_eq!(
        (p.interval, p.delta_t, p.backend),
        (100, None, SingleTrackBackend::Rk4)
    );
    assert_eq!(p.steer_range, RangeSpec::Unbounded);
}

// The ranges, the strict constructor and no preset 0 or 4 in the kit's check; the masses,
// inertia and tire values here.
kinetics2d_testkit::commonroad_presets_test!(
    SingleTrackDynamics,
    SingleTrackDynamicsParams,
    |v, p| {
        let cr = v.params;
        assert_eq!((p.lf, p.lr, p.mass, p.i_z), (cr.a, cr.b, cr.m, cr.i_z));
        assert_eq!(p.mass_height, cr.h_s);
        assert_eq!(p.mu, v.derived.mu);
        assert_eq!((p.cf, p.cr), (v.derived.c_s, v.derived.c_s));
    }
);

/// Any finite input gives a finite output or a typed error (`Error::Overflow` when the
/// magnitudes are too large for f64), never NaN and never a panic.
#[test]
fn never_panics_never_nan() {
    kinetics2d_testkit::properties::assert_default_finite_or_overflow::<SingleTrackDynamics>(64);
}
