//! The models' parameters built from Python arguments through the parameter structs' own serde
//! schema (the one the command line reads): field names, required fields, defaults, the
//! millisecond and range forms and their errors are written once, in the model crates.
//!
//! A Python argument becomes an [`Arg`] (a small self-describing value that keeps every `f64`,
//! NaN and infinities included, for the models to refuse by name), and the parameters are
//! deserialized from the map of the arguments given. A type problem (`invalid type`, `invalid
//! length`) is a `TypeError`, anything else the schema or the model refuses a `ValueError`;
//! both name the field (`steer_range`, `tire.p_cx1`).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyBytes, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::value::{Error as DeError, MapDeserializer, SeqDeserializer};
use serde::de::{DeserializeOwned, Deserializer, IntoDeserializer, Visitor};
use serde::forward_to_deserialize_any;

use crate::args::type_name;

/// A Python value as the parameters' deserializer sees it.
#[derive(Debug, Clone, PartialEq)]
pub enum Arg {
    /// `None`.
    Null,
    /// `True` / `False` (refused wherever a number is expected).
    Bool(bool),
    /// A Python or numpy integer.
    Int(i64),
    /// A Python or numpy float, or an integer too large for `i64`.
    Float(f64),
    /// A string.
    Str(String),
    /// A list, tuple or other sequence (a numpy array).
    Seq(Vec<Arg>),
    /// A dict with string keys.
    Map(Vec<(String, Arg)>),
}

impl Arg {
    /// The value of a Python object; an object of another kind is a `TypeError` naming `name`.
    pub fn from_py(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Self> {
        if obj.is_none() {
            return Ok(Self::Null);
        }
        if let Ok(b) = obj.cast::<PyBool>() {
            return Ok(Self::Bool(b.is_true()));
        }
        if let Ok(f) = obj.cast::<PyFloat>() {
            return Ok(Self::Float(f.value()));
        }
        if obj.is_instance_of::<PyInt>() {
            return Ok(obj.extract::<i64>().map_or_else(
                |_| Self::Float(obj.extract::<f64>().unwrap_or(f64::NAN)),
                Self::Int,
            ));
        }
        if let Ok(s) = obj.cast::<PyString>() {
            return Ok(Self::Str(s.to_cow()?.into_owned()));
        }
        if obj.is_instance_of::<PyBytes>() {
            return Err(type_error(name, obj));
        }
        if let Ok(d) = obj.cast::<PyDict>() {
            let mut entries = Vec::with_capacity(d.len());
            for (k, v) in d.iter() {
                let key: String = k
                    .extract()
                    .map_err(|_| PyTypeError::new_err(format!("{name}: keys must be strings")))?;
                let value = Self::from_py(&v, &format!("{name}.{key}"))?;
                entries.push((key, value));
            }
            return Ok(Self::Map(entries));
        }
        if obj.is_instance_of::<PyList>()
            || obj.is_instance_of::<PyTuple>()
            || obj.hasattr("__len__")? && obj.hasattr("__getitem__")?
        {
            let items = obj
                .try_iter()
                .map_err(|_| type_error(name, obj))?
                .map(|item| Self::from_py(&item?, name))
                .collect::<PyResult<Vec<_>>>()?;
            return Ok(Self::Seq(items));
        }
        // numpy scalars and other numbers.
        if let Ok(i) = obj.extract::<i64>() {
            return Ok(Self::Int(i));
        }
        if let Ok(f) = obj.extract::<f64>() {
            return Ok(Self::Float(f));
        }
        Err(type_error(name, obj))
    }

    /// An object's attributes `names` that it has, as a map (tactics2d's `Tire` carries the
    /// Magic Formula coefficients as attributes).
    pub fn from_attributes(obj: &Bound<'_, PyAny>, names: &[String], name: &str) -> PyResult<Self> {
        let mut entries = Vec::new();
        for key in names {
            if let Ok(value) = obj.getattr(key.as_str()) {
                entries.push((
                    key.clone(),
                    Self::from_py(&value, &format!("{name}.{key}"))?,
                ));
            }
        }
        Ok(Self::Map(entries))
    }
}

fn type_error(name: &str, obj: &Bound<'_, PyAny>) -> PyErr {
    PyTypeError::new_err(format!("{name}: unsupported type {}", type_name(obj)))
}

impl<'de> Deserializer<'de> for Arg {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self {
            Self::Null => visitor.visit_unit(),
            Self::Bool(b) => visitor.visit_bool(b),
            Self::Int(i) => visitor.visit_i64(i),
            Self::Float(f) => visitor.visit_f64(f),
            Self::Str(s) => visitor.visit_string(s),
            Self::Seq(items) => visitor.visit_seq(SeqDeserializer::new(items.into_iter())),
            Self::Map(entries) => visitor.visit_map(MapDeserializer::new(entries.into_iter())),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self {
            Self::Null => visitor.visit_none(),
            other => visitor.visit_some(other),
        }
    }

    forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf
        unit unit_struct newtype_struct seq tuple tuple_struct map struct enum identifier
        ignored_any
    }
}

impl IntoDeserializer<'_, DeError> for Arg {
    type Deserializer = Self;
    fn into_deserializer(self) -> Self {
        self
    }
}

/// The parameters `P` from the arguments given (`None`, or a Python `None` where `None` means
/// "the default", are left out, so the schema's defaults apply).
pub fn build<P: DeserializeOwned>(args: Vec<(&str, Option<Arg>)>) -> PyResult<P> {
    let entries = args
        .into_iter()
        .filter_map(|(k, v)| v.filter(|v| *v != Arg::Null).map(|v| (k.to_owned(), v)));
    serde_path_to_error::deserialize(MapDeserializer::<_, DeError>::new(entries)).map_err(|e| {
        let message = format!("{}: {}", e.path(), e.inner());
        let inner = e.inner().to_string();
        if inner.starts_with("invalid type") || inner.starts_with("invalid length") {
            PyTypeError::new_err(message)
        } else {
            PyValueError::new_err(message)
        }
    })
}

/// An optional argument as an [`Arg`] (`None` when omitted).
pub fn arg(obj: Option<&Bound<'_, PyAny>>, name: &str) -> PyResult<Option<Arg>> {
    obj.map(|o| Arg::from_py(o, name)).transpose()
}

/// `Name(field=value, ...)` of serializable parameters, in their serde field order.
pub fn repr<P: serde::Serialize>(class: &str, params: &P) -> String {
    let fields = match serde_json::to_value(params) {
        Ok(serde_json::Value::Object(map)) => map
            .iter()
            .map(|(k, v)| format!("{k}={}", py_literal(v)))
            .collect::<Vec<_>>()
            .join(", "),
        _ => String::new(),
    };
    format!("{class}({fields})")
}

/// A JSON value written as Python would write it (`None`, `(0.0, 30.0)`, `'rk4'`).
fn py_literal(value: &serde_json::Value) -> String {
    match value {
        serde_json::Value::Null => "None".to_owned(),
        serde_json::Value::Bool(b) => if *b { "True" } else { "False" }.to_owned(),
        serde_json::Value::Number(n) => n.to_string(),
        serde_json::Value::String(s) => format!("'{s}'"),
        serde_json::Value::Array(items) => format!(
            "({})",
            items.iter().map(py_literal).collect::<Vec<_>>().join(", ")
        ),
        // The tire's 32 coefficients would drown the rest.
        serde_json::Value::Object(map) => format!("{{...{} coefficients}}", map.len()),
    }
}
