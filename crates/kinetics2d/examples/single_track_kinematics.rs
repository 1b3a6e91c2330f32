//! A car on the kinematic single-track model (BMW 320i preset): accelerate into a left turn,
//! then brake to a stop, printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example single_track_kinematics`.

use kinetics2d::prelude::*;

fn main() -> Result<(), Error> {
    // The preset allows reversing down to -13.9 m/s; stop at 0 instead.
    let model = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        speed_range: (0.0, 50.8).into(),
        ..SingleTrackKinematicsParams::bmw_320i()
    })?;
    let mut state = State::new(0, 0.0, 0.0, 0.0, 5.0);
    println!(
        "{:>6} {:>8} {:>8} {:>8} {:>8} {:>8}",
        "t [s]", "x [m]", "y [m]", "v [m/s]", "h [rad]", "β [rad]"
    );
    for k in 0..40 {
        let action = if k < 25 {
            VehicleAction::new(1.0, 0.15)
        } else {
            VehicleAction::new(-6.0, 0.15)
        };
        state = model.step(&state, action, None)?.state;
        if k % 4 == 3 {
            println!(
                "{:>6.1} {:>8.3} {:>8.3} {:>8.3} {:>8.4} {:>8.4}",
                state.frame as f64 / 1000.0,
                state.x(),
                state.y(),
                state.speed,
                state.heading,
                state.slip_angle.unwrap_or(0.0)
            );
        }
    }
    Ok(())
}
