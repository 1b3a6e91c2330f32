//! Run-time choice of integrator backend.

use core::fmt;
use core::str::FromStr;

/// An integrator backend, chosen at model construction.
///
/// Not every model offers every backend: the point mass takes `Newton` (default) and `Euler`,
/// the single-track models `Rk4` (default) and `Euler`; a model refuses the others with
/// [`kinetics2d_state::Error::UnsupportedBackend`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Backend {
    /// Closed-form solution of constant-acceleration motion over the whole interval.
    Newton,
    /// Forward Euler per sub-step (first order).
    Euler,
    /// Classic fourth-order Runge–Kutta per sub-step.
    Rk4,
}

impl Backend {
    /// The backend's name as the command line spells it.
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            Self::Newton => "newton",
            Self::Euler => "euler",
            Self::Rk4 => "rk4",
        }
    }

    /// Every backend.
    pub const ALL: [Self; 3] = [Self::Newton, Self::Euler, Self::Rk4];
}

impl fmt::Display for Backend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The error of parsing an unknown backend name.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownBackend(pub String);

impl fmt::Display for UnknownBackend {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "unknown backend `{}`; expected newton, euler or rk4",
            self.0
        )
    }
}

impl std::error::Error for UnknownBackend {}

impl FromStr for Backend {
    type Err = UnknownBackend;
    fn from_str(s: &str) -> Result<Self, UnknownBackend> {
        Self::ALL
            .into_iter()
            .find(|b| b.name() == s)
            .ok_or_else(|| UnknownBackend(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for b in Backend::ALL {
            assert_eq!(b.name().parse::<Backend>(), Ok(b));
            assert_eq!(b.to_string(), b.name());
        }
        let err = "RK4".parse::<Backend>().unwrap_err();
        assert!(err.to_string().contains("RK4"));
    }
}
