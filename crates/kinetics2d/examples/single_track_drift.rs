//! The drift model (`CommonRoad` STD, BMW 320i): launch from rest, then a power-on turn, printed
//! as a table with the wheel speeds.
//!
//! Run with `cargo run -p kinetics2d --example single_track_drift`.

use kinetics2d::prelude::*;

fn main() -> Result<(), Error> {
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i())?;
    let radius = model.params().radius;
    let mut state = State::new(0, 0.0, 0.0, 0.0, 0.0);
    println!(
        "{:>5} {:>8} {:>8} {:>7} {:>7} {:>7} {:>7} {:>8} {:>8}",
        "t [s]", "x [m]", "y [m]", "v", "h", "yaw", "beta", "R wf", "R wr"
    );
    for k in 0..60 {
        // 3 s straight launch at 2.5 m/s², then full throttle with 0.15 rad of steering.
        let action = if k < 30 {
            VehicleAction::new(2.5, 0.0)
        } else {
            VehicleAction::new(6.0, 0.15)
        };
        state = model.step(&state, action, None)?.state;
        if k % 5 == 4 {
            println!(
                "{:>5.1} {:>8.2} {:>8.2} {:>7.3} {:>7.3} {:>7.3} {:>7.3} {:>8.3} {:>8.3}",
                state.frame as f64 / 1000.0,
                state.x(),
                state.y(),
                state.speed,
                state.heading,
                state.yaw_rate.unwrap_or_default(),
                state.slip_angle.unwrap_or_default(),
                radius * state.omega_front.unwrap_or_default(),
                radius * state.omega_rear.unwrap_or_default(),
            );
        }
    }
    Ok(())
}
