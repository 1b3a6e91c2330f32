//! The serde feature: the parameters round-trip through JSON and read the seed's names, with
//! omitted fields taking the defaults and unknown fields refused.

use kinetics2d_single_track_kinematics::SingleTrackKinematicsParams;
use kinetics2d_testkit::serde::{assert_reads_single_track_seed, assert_round_trip};

/// Each preset survives the round trip through JSON exactly
/// ([`kinetics2d_testkit::serde::assert_round_trip`]).
#[test]
fn params_round_trip_exactly() {
    for p in [
        SingleTrackKinematicsParams::default(),
        SingleTrackKinematicsParams::bmw_320i(),
        SingleTrackKinematicsParams::vw_vanagon(),
    ] {
        assert_round_trip(&p);
    }
}

/// The seed's names, the shared fields' defaults and the refusal of an unknown field
/// ([`kinetics2d_testkit::serde::assert_reads_single_track_seed`]), then the model's own.
#[test]
fn seed_names_and_defaults() {
    let own = r#""lf": 1.2, "lr": 1.6"#;
    let p: SingleTrackKinematicsParams =
        assert_reads_single_track_seed(own, |p: &SingleTrackKinematicsParams| {
            let ranges = [p.steer_range, p.speed_range, p.accel_range];
            (ranges, p.interval, p.delta_t, p.backend)
        });
    assert_eq!((p.lf, p.lr), (1.2, 1.6));
}
