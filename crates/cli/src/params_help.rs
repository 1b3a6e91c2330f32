//! The model parameters `simulate --help` and `verify --help` list, generated from the params
//! structs themselves: their JSON schemas (the model crates' feature `schemars`) give each
//! field's serde name, its doc comment (meaning, units), whether it is required and its
//! default; the order is the struct's, as serde writes a default value. Nothing here restates
//! a parameter: a new field, a renamed one or a changed default shows up in the help by
//! itself.
//!
//! Each field is listed as `name  kind, required` or `name  kind, default V`, then the doc
//! comment's first sentence (for an optional field without a schema default, the whole doc
//! comment, which says the default in words), with rustdoc's link brackets removed.

use std::fmt::Write as _;

use kinetics2d::point_mass::PointMassParams;
use kinetics2d::single_track_drift::SingleTrackDriftParams;
use kinetics2d::single_track_dynamics::SingleTrackDynamicsParams;
use kinetics2d::single_track_kinematics::SingleTrackKinematicsParams;
use schemars::JsonSchema;
use serde::Serialize;
use serde::de::{Deserializer, IgnoredAny, MapAccess, Visitor};
use serde_json::Value;

use crate::scenario::MODEL_TYPES;

/// Text width of the help.
const WIDTH: usize = 94;

/// One parameter of a model, as its schema describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct Parameter {
    /// The name in the `model` object (serde's).
    pub name: String,
    /// What value it takes (`number`, `whole number`, `range`, `"rk4" or "euler"`, ...).
    pub kind: String,
    /// Whether a `model` object must give it.
    pub required: bool,
    /// The default, as JSON (`None` for a required field, or when the schema has none).
    pub default: Option<Value>,
    /// The doc comment, on one line.
    pub description: String,
}

/// The parameters of every model, by `type`, in the params structs' field order.
#[must_use]
pub fn models() -> Vec<(&'static str, Vec<Parameter>)> {
    let lists = [
        parameters::<PointMassParams>(),
        parameters::<SingleTrackKinematicsParams>(),
        parameters::<SingleTrackDynamicsParams>(),
        parameters::<SingleTrackDriftParams>(),
    ];
    MODEL_TYPES.into_iter().zip(lists).collect()
}

/// The parameters of `T` from its schema, ordered as serde writes its default.
fn parameters<T: JsonSchema + Serialize + Default>() -> Vec<Parameter> {
    let schema = schemars::schema_for!(T).to_value();
    let required: Vec<&str> = schema["required"]
        .as_array()
        .map(|r| r.iter().filter_map(Value::as_str).collect())
        .unwrap_or_default();
    let empty = serde_json::Map::new();
    let properties = schema["properties"].as_object().unwrap_or(&empty);
    field_order(&T::default())
        .into_iter()
        .filter_map(|name| {
            let property = properties.get(&name)?;
            Some(Parameter {
                required: required.contains(&name.as_str()),
                kind: kind(property),
                default: property.get("default").cloned(),
                description: one_line(property["description"].as_str().unwrap_or("")),
                name,
            })
        })
        .collect()
}

/// The keys of `value` serialized as a JSON object, in serde's (the struct's) order.
fn field_order<T: Serialize>(value: &T) -> Vec<String> {
    struct Keys(Vec<String>);
    struct KeysVisitor;
    impl<'de> Visitor<'de> for KeysVisitor {
        type Value = Keys;
        fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
            f.write_str("an object")
        }
        fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Keys, A::Error> {
            let mut keys = Vec::new();
            while let Some(key) = map.next_key::<String>()? {
                map.next_value::<IgnoredAny>()?;
                keys.push(key);
            }
            Ok(Keys(keys))
        }
    }
    impl<'de> serde::Deserialize<'de> for Keys {
        fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
            deserializer.deserialize_map(KeysVisitor)
        }
    }
    serde_json::to_string(value)
        .ok()
        .and_then(|text| serde_json::from_str::<Keys>(&text).ok())
        .map(|k| k.0)
        .unwrap_or_default()
}

/// What a property's schema takes, in words.
fn kind(property: &Value) -> String {
    if let Some(names) = property["enum"].as_array() {
        let names: Vec<String> = names.iter().map(Value::to_string).collect();
        return format!("one of {}", names.join(", "));
    }
    if property.get("anyOf").is_some() {
        return "range".to_owned();
    }
    let types: Vec<&str> = match &property["type"] {
        Value::String(t) => vec![t.as_str()],
        Value::Array(ts) => ts.iter().filter_map(Value::as_str).collect(),
        _ => Vec::new(),
    };
    let words: Vec<&str> = types
        .iter()
        .map(|t| match *t {
            "integer" => "whole number",
            "object" => "object of numbers",
            other => other,
        })
        .collect();
    if words.is_empty() {
        "value".to_owned()
    } else {
        words.join(" or ")
    }
}

/// A doc comment on one line, rustdoc's link brackets (`` [`X`] ``) removed.
fn one_line(doc: &str) -> String {
    let text = doc.split_whitespace().collect::<Vec<_>>().join(" ");
    text.replace("[`", "`").replace("`]", "`")
}

/// The first sentence of `text` (up to a full stop followed by a space and a capital letter,
/// possibly after a backtick, or the end).
fn first_sentence(text: &str) -> &str {
    for (i, _) in text.match_indices(". ") {
        let next = text[i + 2..].trim_start_matches('`');
        if next.starts_with(|c: char| c.is_ascii_uppercase()) {
            return &text[..=i];
        }
    }
    text
}

/// `text` wrapped at [`WIDTH`] with every line indented by `indent` spaces.
fn wrap(out: &mut String, text: &str, indent: usize) {
    let mut line = String::new();
    for word in text.split(' ') {
        if !line.is_empty() && indent + line.chars().count() + 1 + word.chars().count() > WIDTH {
            let _ = writeln!(out, "{:indent$}{line}", "");
            line.clear();
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        let _ = writeln!(out, "{:indent$}{line}", "");
    }
}

/// The help section listing every model's parameters.
#[must_use]
pub fn text() -> String {
    let mut out = String::from(
        "Model parameters (the \"model\" object: \"type\" and these; generated from the \
         parameter types):\n",
    );
    wrap(
        &mut out,
        "A range is null (no constraint), a number or a pair [min, max] (docs/semantics.md §1); \
         millisecond fields are whole numbers; an unknown parameter is an error.",
        2,
    );
    for (name, parameters) in models() {
        let _ = writeln!(out, "\n  {name}");
        for p in &parameters {
            let status = if p.required {
                "required".to_owned()
            } else {
                match &p.default {
                    Some(value) => format!("default {value}"),
                    None => "optional".to_owned(),
                }
            };
            let _ = writeln!(out, "    {}  ({}, {status})", p.name, p.kind);
            let description = if p.required || p.default.is_some() {
                first_sentence(&p.description)
            } else {
                &p.description
            };
            wrap(&mut out, description, 8);
        }
    }
    out.trim_end().to_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_field_of_every_model_is_listed_in_struct_order() {
        let models = models();
        let names: Vec<&str> = models.iter().map(|m| m.0).collect();
        assert_eq!(names, MODEL_TYPES);
        for (model, parameters) in &models {
            // Every key serde writes is listed, none twice.
            let mut listed: Vec<&str> = parameters.iter().map(|p| p.name.as_str()).collect();
            assert!(!listed.is_empty(), "{model}");
            assert!(
                parameters.iter().all(|p| !p.description.is_empty()),
                "{model}"
            );
            listed.sort_unstable();
            listed.dedup();
            assert_eq!(listed.len(), parameters.len(), "{model}");
        }
        let kinematics = &models[1].1;
        let lf = &kinematics[0];
        assert_eq!((lf.name.as_str(), lf.required), ("lf", true));
        assert!(lf.description.contains(", m,"), "{}", lf.description);
        let interval = kinematics.iter().find(|p| p.name == "interval").unwrap();
        assert_eq!(interval.default, Some(Value::from(100)));
        assert_eq!(interval.kind, "whole number");
        let backend = kinematics.iter().find(|p| p.name == "backend").unwrap();
        assert_eq!(backend.kind, r#"one of "rk4", "euler""#);
        let dynamics = &models[2].1;
        let i_z = dynamics.iter().find(|p| p.name == "I_z").unwrap();
        assert_eq!(i_z.default, Some(Value::from(1500.0)));
        assert!(i_z.description.contains("kg·m²"));
        let mass = dynamics.iter().find(|p| p.name == "mass").unwrap();
        assert!(mass.required);
        let drift = &models[3].1;
        let tire = drift.iter().find(|p| p.name == "tire").unwrap();
        assert_eq!(tire.kind, "object of numbers");
    }

    #[test]
    fn sentences_and_links() {
        assert_eq!(
            first_sentence("Wheel radius, m. Seed `radius`; default 0.344."),
            "Wheel radius, m."
        );
        assert_eq!(first_sentence("μ, ≥ 0 (e.g. 0.7)."), "μ, ≥ 0 (e.g. 0.7).");
        assert_eq!(
            first_sentence("Axle, m, > 0. `Default`: 1.4 m."),
            "Axle, m, > 0."
        );
        assert_eq!(one_line("[`A::B`] or\n[`C`]."), "`A::B` or `C`.");
    }

    #[test]
    fn the_text_wraps_and_names_units_and_defaults() {
        let text = text();
        assert!(text.lines().all(|l| l.chars().count() <= WIDTH), "{text}");
        for needle in [
            "  point_mass",
            "    lf  (number, required)",
            "    I_z  (number, default 1500.0)",
            "    interval  (whole number, default 100)",
            "    speed_range  (range, default null)",
            "m/s",
            "kg·m²",
        ] {
            assert!(text.contains(needle), "no `{needle}` in\n{text}");
        }
    }
}
