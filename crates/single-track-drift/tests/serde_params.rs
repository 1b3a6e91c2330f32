//! With the `serde` feature, the parameters read and write the seed's names, require what the
//! seed requires (`lf`, `lr`, `mass`, `mass_height`) and default what is optional.
#![cfg(feature = "serde")]

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::SingleTrackDriftParams;
use kinetics2d_state::RangeSpec;

#[test]
fn seed_names_round_trip_and_defaults() {
    let p: SingleTrackDriftParams = serde_json::from_str(
        r#"{"lf": 1.2, "lr": 1.5, "mass": 1200, "mass_height": 0.5,
            "I_z": 1600, "T_sb": 0.6, "T_se": 0, "I_yw": 1.5,
            "steer_range": 0.5, "speed_range": [0, 30], "backend": "euler",
            "tire": {"r_cx1": 1.3}}"#,
    )
    .expect("parse");
    assert_eq!(
        (p.lf, p.i_z, p.t_sb, p.t_se, p.i_yw),
        (1.2, 1600.0, 0.6, 0.0, 1.5)
    );
    assert_eq!(p.steer_range, RangeSpec::Scalar(0.5));
    assert_eq!(p.speed_range, RangeSpec::Pair(0.0, 30.0));
    assert_eq!(p.backend, SingleTrackBackend::Euler);
    assert_eq!(p.tire.params.r_cx1, 1.3);
    assert_eq!(p.tire.params.r_ex1, 0.65225);
    let d = SingleTrackDriftParams::default();
    assert_eq!((p.lr, p.mass, p.mass_height), (1.5, 1200.0, 0.5));
    assert_eq!(
        (p.radius, p.interval, p.delta_t),
        (d.radius, d.interval, d.delta_t)
    );
    let json = serde_json::to_string(&p).expect("write");
    assert!(json.contains("\"I_z\"") && json.contains("\"T_sb\""));
    let back: SingleTrackDriftParams = serde_json::from_str(&json).expect("read back");
    assert_eq!(back, p);
    assert!(serde_json::from_str::<SingleTrackDriftParams>(r#"{"i_z": 1}"#).is_err());
    let missing = serde_json::from_str::<SingleTrackDriftParams>(
        r#"{"lf": 1.2, "lr": 1.5, "mass_height": 0.5}"#,
    )
    .unwrap_err();
    assert!(
        missing.to_string().contains("missing field `mass`"),
        "{missing}"
    );
}
