//! The kinematic car of the noisy-track benchmarks, written once: `benches/main.rs`
//! (`verify_noisy`) and `crates/cli/benches/cli.rs` (`cli_verify`, via `#[path]`) both step it.

use kinetics2d::prelude::*;

/// The BMW-sized kinematic car the noisy tracks come from: tactics2d's defaults for 1.3 m / 1.5 m
/// axle distances, steering ±0.6 rad, speeds 0 to 50 m/s, accelerations -9 to 4 m/s².
pub fn noisy_track_car() -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: (-0.6, 0.6).into(),
        speed_range: (0.0, 50.0).into(),
        accel_range: (-9.0, 4.0).into(),
        ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
    .expect("valid parameters")
}
