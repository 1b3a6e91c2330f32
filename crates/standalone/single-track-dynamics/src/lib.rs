//! A crate that depends on `kinetics2d-single-track-dynamics` alone and builds, steps, swaps
//! the backend of, verifies and batches its model (`../alone.rs`).

#[cfg(test)]
#[macro_use]
#[path = "../../alone.rs"]
mod alone;

#[cfg(test)]
mod tests {
    depend_on_one_crate!(
        kinetics2d_single_track_dynamics,
        SingleTrackDynamics,
        SingleTrackDynamicsParams,
        SingleTrackBackend { Rk4, Euler },
        DynamicBatch,
        kinetics2d_single_track_dynamics::VehicleAction::new(0.5, 0.0),
        [
            vec![0.0],
            vec![0.0],
            vec![0.0],
            vec![5.0],
            vec![0.0],
            vec![0.0]
        ],
        [vec![0.5], vec![0.0]]
    );
}
