//! What several of the drift model's test files build: the BMW 320i with a speed range from
//! rest.

use kinetics2d_single_track_drift::{PhysicsModel as _, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::RangeSpec;

/// The BMW 320i preset with the speed range [0, `v_max`] m/s (its own steering and accel
/// ranges otherwise).
pub fn bmw_320i_up_to(v_max: f64) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        speed_range: RangeSpec::Pair(0.0, v_max),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap_or_else(|e| panic!("{e}"))
}
