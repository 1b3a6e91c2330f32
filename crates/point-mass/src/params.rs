//! The parameters of the point mass.

use kinetics2d_integrate::{DEFAULT_INTERVAL_MS, PointMassBackend};
use kinetics2d_state::RangeSpec;

/// Parameters of a [`PointMass`](crate::PointMass), by the seed's names.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
#[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
pub struct PointMassParams {
    /// Speed range, m/s: a number `f` means `[0, f]`; a pair is raised to 0 at each end; a
    /// negative number or an empty pair means no constraint. Default: no constraint.
    pub speed_range: RangeSpec,
    /// Range of the acceleration's norm, m/s², read like `speed_range`. Default: no constraint.
    pub accel_range: RangeSpec,
    /// Default step interval, ms (whole number ≥ 1). Default: 100.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "kinetics2d_state::serde_fields::interval")
    )]
    pub interval: u32,
    /// Requested sub-step of the euler backend, ms: `max(delta_t, 1)` then `min(·, interval)`;
    /// `None` means 5 ms. The newton backend does not sub-step. Default: `None`.
    #[cfg_attr(
        feature = "serde",
        serde(deserialize_with = "kinetics2d_state::serde_fields::delta_t")
    )]
    pub delta_t: Option<i64>,
    /// [`PointMassBackend::Newton`] (default) or [`PointMassBackend::Euler`].
    pub backend: PointMassBackend,
}

impl Default for PointMassParams {
    fn default() -> Self {
        Self {
            speed_range: RangeSpec::Unbounded,
            accel_range: RangeSpec::Unbounded,
            interval: DEFAULT_INTERVAL_MS,
            delta_t: None,
            backend: PointMassBackend::Newton,
        }
    }
}
