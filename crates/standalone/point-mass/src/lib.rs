//! A crate that depends on `kinetics2d-point-mass` alone and builds, steps, swaps the backend
//! of, verifies and batches its model (`../alone.rs`).

#[cfg(test)]
#[macro_use]
#[path = "../../alone.rs"]
mod alone;

#[cfg(test)]
mod tests {
    depend_on_one_crate!(
        kinetics2d_point_mass,
        PointMass,
        PointMassParams,
        PointMassBackend { Newton, Euler },
        PointMassBatch,
        kinetics2d_point_mass::DVec2::new(0.5, 0.0),
        [vec![0.0], vec![0.0], vec![5.0], vec![0.0], vec![0.0]],
        [vec![0.5], vec![0.0]]
    );
}
