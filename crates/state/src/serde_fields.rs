//! How the parameter structs read their fields with serde (feature `serde`): the one schema
//! the command line deserializes and Python builds its models from.
//!
//! - [`Millis`] and the `deserialize_with` functions [`interval`] and [`delta_t`]: millisecond
//!   fields are whole numbers, `33` and `33.0` both 33 ms, `33.5` a type error; an interval is
//!   at least 1 ms; `delta_t` may be `null` (the default 5 ms) or any whole number (the models
//!   apply `max(delta_t, 1)` then `min(·, interval)`).
//! - [`default_interval`]: the default interval for `#[serde(default = ...)]`.
//! - [`RangeSpec`] reads `null`, a number or a pair `[min, max]`.
//!
//! Type problems are serde's `invalid type` / `invalid length` errors, value problems (an
//! interval of 0) custom ones, so front ends can tell a `TypeError` from a `ValueError`.

use core::fmt;

use serde::de::{self, Deserializer, IgnoredAny, SeqAccess, Unexpected, Visitor};
use serde::{Deserialize, Serialize, Serializer};

use crate::range::RangeSpec;
use crate::vehicle::DEFAULT_INTERVAL_MS;

/// A whole number of milliseconds (`33` or `33.0`; not `33.5`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Millis(pub i64);

struct MillisVisitor;

impl Visitor<'_> for MillisVisitor {
    type Value = Millis;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a whole number of milliseconds")
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Millis, E> {
        Ok(Millis(v))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Millis, E> {
        i64::try_from(v)
            .map(Millis)
            .map_err(|_| E::custom(format!("{v} ms is out of range")))
    }

    #[allow(clippy::cast_possible_truncation)]
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Millis, E> {
        // 2^63 as f64; every whole f64 below it in magnitude converts exactly.
        const LIMIT: f64 = 9_223_372_036_854_775_808.0;
        if v.fract() != 0.0 {
            return Err(E::invalid_type(Unexpected::Float(v), &self));
        }
        if !(-LIMIT..LIMIT).contains(&v) {
            return Err(E::custom(format!("{v} ms is out of range")));
        }
        Ok(Millis(v as i64))
    }
}

impl<'de> Deserialize<'de> for Millis {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(MillisVisitor)
    }
}

/// Reads a step interval: a whole number of milliseconds ≥ 1 that fits in `u32`.
///
/// # Errors
/// A type error for anything but a whole number; a custom error below 1 ms or beyond `u32`.
pub fn interval<'de, D: Deserializer<'de>>(deserializer: D) -> Result<u32, D::Error> {
    let Millis(ms) = Millis::deserialize(deserializer)?;
    u32::try_from(ms).ok().filter(|&ms| ms >= 1).ok_or_else(|| {
        de::Error::custom(format!(
            "must be a whole number of milliseconds >= 1, got {ms}"
        ))
    })
}

/// Reads a requested sub-step: `null` or a whole number of milliseconds.
///
/// # Errors
/// A type error for anything else.
pub fn delta_t<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Option<i64>, D::Error> {
    Ok(Option::<Millis>::deserialize(deserializer)?.map(|m| m.0))
}

/// The default step interval, ms (for `#[serde(default = ...)]`).
#[must_use]
pub const fn default_interval() -> u32 {
    DEFAULT_INTERVAL_MS
}

struct RangeVisitor;

impl<'de> Visitor<'de> for RangeVisitor {
    type Value = RangeSpec;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number, a pair [min, max] or null")
    }

    fn visit_unit<E: de::Error>(self) -> Result<RangeSpec, E> {
        Ok(RangeSpec::Unbounded)
    }

    fn visit_none<E: de::Error>(self) -> Result<RangeSpec, E> {
        Ok(RangeSpec::Unbounded)
    }

    fn visit_some<D: Deserializer<'de>>(self, deserializer: D) -> Result<RangeSpec, D::Error> {
        deserializer.deserialize_any(self)
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<RangeSpec, E> {
        Ok(RangeSpec::Scalar(v))
    }

    #[allow(clippy::cast_precision_loss)]
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<RangeSpec, E> {
        Ok(RangeSpec::Scalar(v as f64))
    }

    #[allow(clippy::cast_precision_loss)]
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<RangeSpec, E> {
        Ok(RangeSpec::Scalar(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<RangeSpec, A::Error> {
        let [min, max] = read_pair(seq, "a range pair [min, max]")?;
        Ok(RangeSpec::Pair(min, max))
    }
}

/// Reads exactly two numbers from a sequence (`what` names the expected shape in errors).
///
/// # Errors
/// An `invalid length` error for fewer or more than two elements, a type error for a
/// non-number.
pub fn read_pair<'de, A: SeqAccess<'de>>(
    mut seq: A,
    what: &'static str,
) -> Result<[f64; 2], A::Error> {
    let first = seq
        .next_element::<f64>()?
        .ok_or_else(|| de::Error::invalid_length(0, &what))?;
    let second = seq
        .next_element::<f64>()?
        .ok_or_else(|| de::Error::invalid_length(1, &what))?;
    let mut extra = 0usize;
    while seq.next_element::<IgnoredAny>()?.is_some() {
        extra += 1;
    }
    if extra > 0 {
        return Err(de::Error::invalid_length(2 + extra, &what));
    }
    Ok([first, second])
}

impl<'de> Deserialize<'de> for RangeSpec {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_option(RangeVisitor)
    }
}

impl Serialize for RangeSpec {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            RangeSpec::Unbounded => serializer.serialize_none(),
            RangeSpec::Scalar(f) => serializer.serialize_f64(f),
            RangeSpec::Pair(min, max) => [min, max].serialize(serializer),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    struct Fields {
        #[serde(default = "default_interval", deserialize_with = "interval")]
        interval: u32,
        #[serde(default, deserialize_with = "delta_t")]
        delta_t: Option<i64>,
        #[serde(default)]
        range: RangeSpec,
    }

    fn parse(json: &str) -> Result<Fields, String> {
        serde_json::from_str(json).map_err(|e| e.to_string())
    }

    #[test]
    fn millisecond_fields() {
        let f = parse(r#"{"interval": 33.0, "delta_t": -4}"#).unwrap();
        assert_eq!((f.interval, f.delta_t), (33, Some(-4)));
        let f = parse("{}").unwrap();
        assert_eq!(
            (f.interval, f.delta_t, f.range),
            (100, None, RangeSpec::Unbounded)
        );
        assert!(
            parse(r#"{"interval": 33.5}"#)
                .unwrap_err()
                .starts_with("invalid type")
        );
        assert!(parse(r#"{"interval": 0}"#).unwrap_err().contains(">= 1"));
        assert!(
            parse(r#"{"interval": 1e30}"#)
                .unwrap_err()
                .contains("out of range")
        );
        assert_eq!(parse(r#"{"delta_t": null}"#).unwrap().delta_t, None);
    }

    #[test]
    fn ranges_round_trip() {
        for (json, spec) in [
            ("null", RangeSpec::Unbounded),
            ("3.0", RangeSpec::Scalar(3.0)),
            ("[1.0,2.5]", RangeSpec::Pair(1.0, 2.5)),
        ] {
            assert_eq!(serde_json::from_str::<RangeSpec>(json).unwrap(), spec);
            assert_eq!(serde_json::to_string(&spec).unwrap(), json);
        }
        assert_eq!(
            serde_json::from_str::<RangeSpec>("3").unwrap(),
            RangeSpec::Scalar(3.0)
        );
        for bad in ["[1, 2, 3]", "[1]", "\"wide\"", "[1, \"x\"]"] {
            let err = serde_json::from_str::<RangeSpec>(bad)
                .unwrap_err()
                .to_string();
            assert!(err.starts_with("invalid"), "{bad}: {err}");
        }
    }
}
