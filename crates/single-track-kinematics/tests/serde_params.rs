//! The serde feature: the parameters round-trip through JSON and read the seed's names, with
//! omitted fields taking the defaults and unknown fields refused.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_kinematics::SingleTrackKinematicsParams;
use kinetics2d_state::RangeSpec;

#[test]
fn params_round_trip_exactly() {
    for p in [
        SingleTrackKinematicsParams::default(),
        SingleTrackKinematicsParams::bmw_320i(),
        SingleTrackKinematicsParams::vw_vanagon(),
    ] {
        let json = serde_json::to_string(&p).unwrap();
        let back: SingleTrackKinematicsParams = serde_json::from_str(&json).unwrap();
        assert_eq!(back, p);
    }
}

#[test]
fn seed_names_and_defaults() {
    let p: SingleTrackKinematicsParams = serde_json::from_str(r#"{"lf": 1.2, "lr": 1.6, "steer_range": 0.5, "speed_range": [0.0, 30.0], "backend": "euler"}"#).unwrap();
    assert_eq!(
        (p.lf, p.lr, p.backend),
        (1.2, 1.6, SingleTrackBackend::Euler)
    );
    assert_eq!(p.steer_range, RangeSpec::Scalar(0.5));
    assert_eq!(p.speed_range, RangeSpec::Pair(0.0, 30.0));
    assert_eq!(
        (p.accel_range, p.interval, p.delta_t),
        (RangeSpec::Unbounded, 100, None)
    );
    assert!(
        serde_json::from_str::<SingleTrackKinematicsParams>(r#"{"lf": 1.0, "wheelbase": 2.0}"#)
            .is_err()
    );
}
