//! The integrator backends each model offers, one enum per family of models, so that a
//! backend a model does not have cannot be written.

use core::fmt;
use core::str::FromStr;

/// The error of parsing a backend name a model does not offer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownBackend {
    /// The name given.
    pub name: String,
    /// The names the model offers, comma separated.
    pub expected: &'static str,
}

impl fmt::Display for UnknownBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown backend `{}`; expected {}",
            self.name, self.expected
        )
    }
}

impl std::error::Error for UnknownBackend {}

/// What every backend enum answers: its names, for the command line, Python and messages.
pub trait Backend: Copy + Eq + Default + fmt::Debug + fmt::Display + FromStr + 'static {
    /// Every backend of the enum, the default first.
    const ALL: &'static [Self];

    /// The backend's name as the command line spells it.
    fn name(self) -> &'static str;
}

/// Names, parsing, `Display`, serde and (feature `schemars`) the JSON schema, all by the
/// lowercase name, of a backend enum.
macro_rules! backend_names {
    ($backend:ident, $expected:literal, $($variant:ident => $name:literal),+) => {
        impl Backend for $backend {
            const ALL: &'static [Self] = &[$(Self::$variant),+];

            fn name(self) -> &'static str {
                match self {
                    $(Self::$variant => $name),+
                }
            }
        }

        impl fmt::Display for $backend {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.name())
            }
        }

        impl FromStr for $backend {
            type Err = UnknownBackend;
            fn from_str(s: &str) -> Result<Self, UnknownBackend> {
                Self::ALL
                    .iter()
                    .copied()
                    .find(|b| b.name() == s)
                    .ok_or_else(|| UnknownBackend {
                        name: s.to_owned(),
                        expected: $expected,
                    })
            }
        }

        #[cfg(feature = "serde")]
        impl serde::Serialize for $backend {
            fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
                serializer.serialize_str(self.name())
            }
        }

        #[cfg(feature = "serde")]
        impl<'de> serde::Deserialize<'de> for $backend {
            fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                let name = <std::borrow::Cow<'de, str>>::deserialize(deserializer)?;
                name.parse().map_err(serde::de::Error::custom)
            }
        }

        /// The schema serde reads: one of the lowercase names.
        #[cfg(feature = "schemars")]
        impl schemars::JsonSchema for $backend {
            fn inline_schema() -> bool {
                true
            }

            fn schema_name() -> std::borrow::Cow<'static, str> {
                std::borrow::Cow::Borrowed(stringify!($backend))
            }

            fn json_schema(_generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
                schemars::json_schema!({"type": "string", "enum": [$($name),+]})
            }
        }
    };
}

/// The point mass's backends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PointMassBackend {
    /// Closed-form solution of constant-acceleration motion over the whole interval (default).
    #[default]
    Newton,
    /// Forward Euler on the velocity per sub-step, the position by the trapezoid rule.
    Euler,
}

backend_names!(PointMassBackend, "newton or euler", Newton => "newton", Euler => "euler");

/// The single-track models' backends: one explicit step per sub-step of their right-hand side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum SingleTrackBackend {
    /// Classic fourth-order Runge–Kutta per sub-step (default, as tactics2d 0.1.9).
    #[default]
    Rk4,
    /// Forward Euler per sub-step (first order, as tactics2d master).
    Euler,
}

backend_names!(SingleTrackBackend, "rk4 or euler", Rk4 => "rk4", Euler => "euler");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for &b in PointMassBackend::ALL {
            assert_eq!(b.name().parse::<PointMassBackend>(), Ok(b));
            assert_eq!(b.to_string(), b.name());
        }
        for &b in SingleTrackBackend::ALL {
            assert_eq!(b.name().parse::<SingleTrackBackend>(), Ok(b));
        }
        let err = "rk4".parse::<PointMassBackend>().unwrap_err();
        assert_eq!(
            err.to_string(),
            "unknown backend `rk4`; expected newton or euler"
        );
        assert!("newton".parse::<SingleTrackBackend>().is_err());
        assert_eq!(PointMassBackend::default(), PointMassBackend::Newton);
        assert_eq!(SingleTrackBackend::default(), SingleTrackBackend::Rk4);
    }
}
