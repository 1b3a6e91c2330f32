//! A car on the kinematic single-track model (BMW 320i preset): accelerate into a left turn,
//! then brake to a stop, printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example single_track_kinematics`.

use kinetics2d::prelude::*;

mod table;

fn main() -> Result<(), Error> {
    // The preset allows reversing down to -13.9 m/s; stop at 0 instead.
    let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        speed_range: (0.0, 50.8).into(),
        ..SingleTrackKinematicsParams::bmw_320i()
    })?;
    let start = State::new(0, 0.0, 0.0, 0.0, 5.0);
    let action = |k, _: &State| VehicleAction::new(if k < 25 { 1.0 } else { -6.0 }, 0.15);
    let slip = |s: &State| vec![s.slip_angle.unwrap_or(0.0)];
    table::drive(&model, start, (40, 4), &["β [rad]"], action, slip)?;
    Ok(())
}
