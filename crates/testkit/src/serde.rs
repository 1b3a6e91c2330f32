//! Serde round trips through JSON, for any serializable value (parameters, states, ranges),
//! and the seed's names of the fields every single-track model's params share.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_state::RangeSpec;
use serde::Serialize;
use serde::de::DeserializeOwned;

/// `value` written to JSON reads back equal, through the text and through
/// `serde_json::Value`, and writes the same text again (so every number, the sign of a zero
/// included, survives). Returns the text for further checks.
pub fn assert_round_trip<T>(value: &T) -> String
where
    T: Serialize + DeserializeOwned + PartialEq + core::fmt::Debug,
{
    let json = serde_json::to_string(value).unwrap_or_else(|e| panic!("{value:?}: {e}"));
    let back: T = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{json}: {e}"));
    assert_eq!(&back, value, "{json}");
    assert_eq!(
        serde_json::to_string(&back).unwrap_or_else(|e| panic!("{e}")),
        json
    );
    let tree = serde_json::to_value(value).unwrap_or_else(|e| panic!("{e}"));
    let back: T = serde_json::from_value(tree).unwrap_or_else(|e| panic!("{json}: {e}"));
    assert_eq!(&back, value, "{json} (through serde_json::Value)");
    json
}

/// `value`, written as a JSON object with the extra key `field`, is refused with an error that
/// names the key (`deny_unknown_fields`).
pub fn assert_unknown_field_refused<T>(value: &T, field: &str)
where
    T: Serialize + DeserializeOwned + core::fmt::Debug,
{
    let mut tree = serde_json::to_value(value).unwrap_or_else(|e| panic!("{e}"));
    tree.as_object_mut()
        .unwrap_or_else(|| panic!("{value:?} is not written as an object"))
        .insert(field.to_owned(), serde_json::Value::from(1));
    let text = tree.to_string();
    match serde_json::from_str::<T>(&text) {
        Ok(back) => panic!("{text}: read as {back:?}"),
        Err(e) => assert!(e.to_string().contains(field), "{text}: {e}"),
    }
}

/// The fields every single-track model's params share, as [`assert_reads_single_track_seed`]
/// reads them: `[steer_range, speed_range, accel_range]`, `interval`, `delta_t`, `backend`.
pub type SingleTrackFields = ([RangeSpec; 3], u32, Option<i64>, SingleTrackBackend);

/// Single-track params `T` read from the JSON object of the model's own fields `own` (its
/// members, without braces) followed by `"steer_range": 0.5, "speed_range": [0.0, 30.0],
/// "backend": "euler"`: the shared fields (as `shared` returns them) are those given, and the
/// omitted ones their defaults (no accel range, 100 ms, no sub-step); an unknown field
/// (`{"lf": 1.0, "wheelbase": 2.0}`) is refused. Returns the params for the model's own checks.
pub fn assert_reads_single_track_seed<T>(own: &str, shared: impl Fn(&T) -> SingleTrackFields) -> T
where
    T: DeserializeOwned,
{
    let json =
        format!(r#"{{{own}, "steer_range": 0.5, "speed_range": [0.0, 30.0], "backend": "euler"}}"#);
    let p: T = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{json}: {e}"));
    let ([steer, speed, accel], interval, delta_t, backend) = shared(&p);
    assert_eq!(backend, SingleTrackBackend::Euler);
    assert_eq!(steer, RangeSpec::Scalar(0.5));
    assert_eq!(speed, RangeSpec::Pair(0.0, 30.0));
    assert_eq!(
        (accel, interval, delta_t),
        (RangeSpec::Unbounded, 100, None)
    );
    assert!(serde_json::from_str::<T>(r#"{"lf": 1.0, "wheelbase": 2.0}"#).is_err());
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Probe {
        a: f64,
        b: Option<i64>,
    }

    #[test]
    fn round_trips_and_refusals() {
        let json = assert_round_trip(&Probe {
            a: -0.0,
            b: Some(3),
        });
        assert_eq!(json, r#"{"a":-0.0,"b":3}"#);
        assert_unknown_field_refused(&Probe { a: 1.0, b: None }, "wheelbase");
        // A type that accepts unknown keys fails the check.
        let loose = std::panic::catch_unwind(|| {
            assert_unknown_field_refused(
                &std::collections::HashMap::from([("a".to_owned(), 1.0)]),
                "b",
            );
        });
        assert!(loose.is_err());
    }
}
