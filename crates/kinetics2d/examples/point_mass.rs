//! A pedestrian walking a quarter circle with the point-mass model, printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example point_mass`.

use kinetics2d::prelude::*;

fn main() -> Result<(), Error> {
    let model = PointMass::new(PointMassParams {
        speed_range: (0.0, 2.5).into(),
        accel_range: (0.0, 1.5).into(),
        ..PointMassParams::default()
    })?;
    let mut state = State::new(0, 0.0, 0.0, 0.0, 1.2);
    println!(
        "{:>6} {:>8} {:>8} {:>8} {:>8}",
        "t [s]", "x [m]", "y [m]", "v [m/s]", "h [rad]"
    );
    for _ in 0..30 {
        // Centripetal acceleration of 1 m/s², left of the velocity.
        let left = DVec2::new(-state.velocity.y, state.velocity.x) / state.speed.max(1e-9);
        state = model.step(&state, left, None)?.state;
        println!(
            "{:>6.1} {:>8.3} {:>8.3} {:>8.3} {:>8.3}",
            state.frame as f64 / 1000.0,
            state.x(),
            state.y(),
            state.speed,
            state.heading
        );
    }
    Ok(())
}
