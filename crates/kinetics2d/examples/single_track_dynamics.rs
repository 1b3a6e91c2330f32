//! A car on the dynamic single-track model (CommonRoad ST, BMW 320i preset): a lane change at
//! 20 m/s, then braking to a stop while steering (the model blends into the kinematic one at
//! walking pace, without a heading jump), printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example single_track_dynamics`.

use kinetics2d::prelude::*;

mod table;

fn main() -> Result<(), Error> {
    let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
        speed_range: (0.0, 50.8).into(),
        ..SingleTrackDynamicsParams::bmw_320i()
    })?;
    let start = State::new(0, 0.0, 0.0, 0.0, 20.0);
    let action = |k, _: &State| {
        let t = 0.1 * f64::from(k);
        if t < 3.0 {
            VehicleAction::new(0.0, 0.03 * (std::f64::consts::TAU * t / 3.0).sin())
        } else {
            VehicleAction::new(-4.0, 0.05)
        }
    };
    let rates = |s: &State| vec![s.yaw_rate.unwrap_or(0.0), s.slip_angle.unwrap_or(0.0)];
    table::drive(
        &model,
        start,
        (90, 5),
        &["φ̇ [rad/s]", "β [rad]"],
        action,
        rates,
    )?;
    Ok(())
}
