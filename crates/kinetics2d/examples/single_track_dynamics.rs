//! A car on the dynamic single-track model (CommonRoad ST, BMW 320i preset): a lane change at
//! 20 m/s, then braking to a stop while steering (the model blends into the kinematic one at
//! walking pace, without a heading jump), printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example single_track_dynamics`.

use kinetics2d::prelude::*;

fn main() -> Result<(), Error> {
    let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
        speed_range: (0.0, 50.8).into(),
        ..SingleTrackDynamicsParams::bmw_320i()
    })?;
    let mut state = State::new(0, 0.0, 0.0, 0.0, 20.0);
    println!(
        "{:>6} {:>8} {:>8} {:>8} {:>8} {:>9} {:>8}",
        "t [s]", "x [m]", "y [m]", "v [m/s]", "h [rad]", "φ̇ [rad/s]", "β [rad]"
    );
    for k in 0..90 {
        let t = 0.1 * f64::from(k);
        let action = if t < 3.0 {
            VehicleAction::new(0.0, 0.03 * (std::f64::consts::TAU * t / 3.0).sin())
        } else {
            VehicleAction::new(-4.0, 0.05)
        };
        state = model.step(&state, action, None)?.state;
        if k % 5 == 4 {
            println!(
                "{:>6.1} {:>8.3} {:>8.3} {:>8.3} {:>8.4} {:>9.4} {:>8.4}",
                state.frame as f64 / 1000.0,
                state.x(),
                state.y(),
                state.speed,
                state.heading,
                state.yaw_rate.unwrap_or(0.0),
                state.slip_angle.unwrap_or(0.0)
            );
        }
    }
    Ok(())
}
