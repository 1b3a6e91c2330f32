//! A pedestrian walking a quarter circle with the point-mass model, printed as a table.
//!
//! Run with `cargo run -p kinetics2d --example point_mass`.

use kinetics2d::prelude::*;

mod table;

fn main() -> Result<(), Error> {
    let model = PointMass::new(PointMassParams {
        speed_range: (0.0, 2.5).into(),
        accel_range: (0.0, 1.5).into(),
        ..PointMassParams::default()
    })?;
    let start = State::new(0, 0.0, 0.0, 0.0, 1.2);
    // Centripetal acceleration of 1 m/s², left of the velocity.
    let left = |_, s: &State| DVec2::new(-s.velocity.y, s.velocity.x) / s.speed.max(1e-9);
    table::drive(&model, start, (30, 1), &[], left, |_| vec![])?;
    Ok(())
}
