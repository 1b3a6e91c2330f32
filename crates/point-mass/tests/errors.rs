//! Bad input gives a typed error naming the field; nothing panics, nothing yields NaN.

use kinetics2d_point_mass::Verifier as _;
use kinetics2d_point_mass::{PointMass, PointMassBackend, PointMassParams};
use kinetics2d_state::{DVec2, Error, PhysicsModel, RangeSpec, State};
use proptest::prelude::*;

fn field(err: &Error) -> &'static str {
    match err {
        Error::NonFinite { field, .. }
        | Error::InvalidRange { field, .. }
        | Error::InvalidMilliseconds { field, .. }
        | Error::Overflow { field } => field,
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn invalid_parameters_name_the_field() {
    let p = PointMassParams {
        speed_range: RangeSpec::Pair(0.0, f64::NAN),
        ..PointMassParams::default()
    };
    assert_eq!(field(&PointMass::new(p).unwrap_err()), "speed_range");
    let p = PointMassParams {
        accel_range: RangeSpec::Scalar(f64::INFINITY),
        ..PointMassParams::default()
    };
    assert_eq!(field(&PointMass::new(p).unwrap_err()), "accel_range");
    let p = PointMassParams {
        interval: 0,
        ..PointMassParams::default()
    };
    assert_eq!(field(&PointMass::new(p).unwrap_err()), "interval");
}

#[test]
fn strict_constructor_refuses_what_lenient_drops() {
    for spec in [
        RangeSpec::Scalar(-1.0),
        RangeSpec::Pair(5.0, 2.0),
        RangeSpec::Pair(-5.0, 5.0),
    ] {
        let p = PointMassParams {
            speed_range: spec,
            ..PointMassParams::default()
        };
        assert!(PointMass::new(p).is_ok());
        let err = PointMass::new_strict(p).unwrap_err();
        assert_eq!(field(&err), "speed_range", "{spec:?}");
    }
    let p = PointMassParams {
        speed_range: RangeSpec::Pair(0.0, 5.0),
        ..PointMassParams::default()
    };
    assert!(PointMass::new_strict(p).is_ok());
}

#[test]
fn non_finite_state_and_action_name_the_field() {
    let m = PointMass::new(PointMassParams::default()).unwrap();
    let good = State::new(0, 0.0, 0.0, 0.0, 1.0);
    let err = m.step(&good, DVec2::new(f64::NAN, 0.0), None).unwrap_err();
    assert_eq!(field(&err), "ax");
    let err = m
        .step(&good, DVec2::new(0.0, f64::NEG_INFINITY), None)
        .unwrap_err();
    assert_eq!(field(&err), "ay");
    let mut bad = good;
    bad.position.x = f64::NAN;
    assert_eq!(field(&m.step(&bad, DVec2::ZERO, None).unwrap_err()), "x");
    let mut bad = good;
    bad.heading = f64::INFINITY;
    assert_eq!(
        field(&m.step(&bad, DVec2::ZERO, None).unwrap_err()),
        "heading"
    );
    assert_eq!(
        field(&m.step(&good, DVec2::ZERO, Some(0)).unwrap_err()),
        "interval"
    );
    assert_eq!(
        field(&m.verify_state(&good, &bad, Some(100)).unwrap_err()),
        "heading"
    );
    // A frame that would overflow is an error, not a wrap-around.
    let late = State {
        frame: i64::MAX,
        ..good
    };
    assert!(matches!(
        m.step(&late, DVec2::ZERO, None),
        Err(Error::FrameOverflow { .. })
    ));
}

/// Speeds whose squares overflow f64: the newton backend's crossing times are taken on scaled
/// speeds, so the speed stays inside its range (a start on the range's minimum accelerated
/// against its motion stays there; before the fix, 0 and 9.99e299 below a minimum of 1e300).
#[test]
fn huge_speeds_stay_inside_the_range() {
    for backend in [PointMassBackend::Newton, PointMassBackend::Euler] {
        let params = PointMassParams {
            speed_range: RangeSpec::Pair(1e300, f64::MAX),
            delta_t: Some(0),
            backend,
            ..PointMassParams::default()
        };
        let m = PointMass::new(params).unwrap();
        let s = State::new(0, 0.0, 0.0, 0.0, 0.0).with_velocity(DVec2::new(-797_135.15, 0.0));
        for ax in [1e303, 1.999e303, 5e303, 1e305, f64::MAX] {
            let o = m.step(&s, DVec2::new(ax, 0.0), Some(1)).unwrap().state;
            assert!(o.validate().is_ok(), "{backend:?} {ax}: {o:?}");
            assert!(
                (1e300..=f64::MAX).contains(&o.speed),
                "{backend:?} {ax}: speed {}",
                o.speed
            );
        }
    }
}

fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        -1e6f64..1e6,
        Just(0.0),
        Just(-0.0),
        Just(f64::MAX),
        Just(f64::MIN),
        Just(f64::MIN_POSITIVE),
        Just(1e300),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// No input, however wild, panics; every Ok output is finite with heading in [0, 2π).
    #[test]
    fn never_panics_never_nan(
        x in wild(), y in wild(), heading in wild(), vx in wild(), vy in wild(),
        ax in wild(), ay in wild(),
        lo in wild(), hi in wild(), alo in wild(), ahi in wild(),
        interval in 0u32..500, delta_t in -5i64..200, euler in any::<bool>(),
    ) {
        let params = PointMassParams {
            speed_range: RangeSpec::Pair(lo, hi),
            accel_range: RangeSpec::Pair(alo, ahi),
            interval: interval.max(1),
            delta_t: Some(delta_t),
            backend: if euler { PointMassBackend::Euler } else { PointMassBackend::Newton },
        };
        let Ok(m) = PointMass::new(params) else { return Ok(()) };
        let s = State::new(0, x, y, heading, 0.0).with_velocity(DVec2::new(vx, vy));
        let result = m.step(&s, DVec2::new(ax, ay), Some(interval));
        if s.validate().is_ok() && [x, y, vx, vy, ax, ay].iter().all(|v| v.abs() < 1e6) {
            prop_assert!(result.is_ok(), "{result:?}");
        }
        if let Ok(step) = result {
            let o = step.state;
            // Every Ok output is finite; a finite input too large for the arithmetic is an
            // Overflow error, never NaN or infinity.
            prop_assert!(o.validate().is_ok(), "{o:?}");
            prop_assert!((0.0..std::f64::consts::TAU).contains(&o.heading));
            if let Some(r) = m.limits().speed {
                prop_assert!(o.speed <= r.max() * (1.0 + 1e-12) + 1e-12, "speed {} > {}", o.speed, r.max());
                prop_assert!(o.speed >= r.min() * (1.0 - 1e-12) - 1e-12, "speed {} < {}", o.speed, r.min());
            }
        }
        let _ = m.verify_state(&s, &s, Some(interval));
    }
}
