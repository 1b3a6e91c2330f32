//! The drift model (`CommonRoad` STD, BMW 320i): launch from rest, then a power-on turn, printed
//! as a table with the wheel speeds.
//!
//! Run with `cargo run -p kinetics2d --example single_track_drift`.

use kinetics2d::prelude::*;

mod table;

fn main() -> Result<(), Error> {
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i())?;
    let radius = model.params().radius;
    let start = State::new(0, 0.0, 0.0, 0.0, 0.0);
    // 3 s straight launch at 2.5 m/s², then full throttle with 0.15 rad of steering.
    let action = |k, _: &State| {
        if k < 30 {
            VehicleAction::new(2.5, 0.0)
        } else {
            VehicleAction::new(6.0, 0.15)
        }
    };
    let wheels = |s: &State| {
        vec![
            s.yaw_rate.unwrap_or_default(),
            s.slip_angle.unwrap_or_default(),
            radius * s.omega_front.unwrap_or_default(),
            radius * s.omega_rear.unwrap_or_default(),
        ]
    };
    let columns = ["φ̇ [rad/s]", "β [rad]", "R ω_f [m/s]", "R ω_r [m/s]"];
    table::drive(&model, start, (60, 5), &columns, action, wheels)?;
    Ok(())
}
