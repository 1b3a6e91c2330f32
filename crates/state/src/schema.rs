//! JSON schemas (feature `schemars`) of the types the params structs hold that serde reads in
//! a form of their own: [`RangeSpec`] (`null`, a number or `[min, max]`) and
//! [`ParameterObject`], the schema of a nested object of named coefficients (the drift
//! model's `tire`). With them, every params struct derives `schemars::JsonSchema`, and the
//! schema carries each field's serde name, doc comment (units, meaning) and default: what the
//! command line's `--help` lists the parameters from.

use std::borrow::Cow;

use schemars::{JsonSchema, Schema, SchemaGenerator, json_schema};

use crate::range::RangeSpec;

/// `impl JsonSchema for $ty`: an inline schema named after the type, `$schema` its JSON.
macro_rules! inline_schema {
    ($ty:ident, $schema:tt) => {
        impl JsonSchema for $ty {
            fn inline_schema() -> bool {
                true
            }

            fn schema_name() -> Cow<'static, str> {
                Cow::Borrowed(stringify!($ty))
            }

            fn json_schema(_generator: &mut SchemaGenerator) -> Schema {
                json_schema!($schema)
            }
        }
    };
}

inline_schema!(RangeSpec, {
    "description": "A range: null (no constraint), a number f, or a pair [min, max].",
    "anyOf": [
        {"type": "null"},
        {"type": "number"},
        {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}
    ]
});

/// The schema of an object of named numbers (coefficients) whose fields the field's own
/// documentation describes: for `#[schemars(with = "ParameterObject")]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParameterObject;

inline_schema!(ParameterObject, {
    "type": "object",
    "additionalProperties": {"type": "number"}
});
