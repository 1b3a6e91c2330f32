//! A crate that depends on `kinetics2d-single-track-drift` alone and builds, steps, swaps the
//! backend of, verifies and batches its model (`../alone.rs`).

#[cfg(test)]
#[macro_use]
#[path = "../../alone.rs"]
mod alone;

#[cfg(test)]
mod tests {
    // Rolling without slip at 5 m/s on the default 0.344 m wheels, as the scalar step starts.
    depend_on_one_crate!(
        kinetics2d_single_track_drift,
        SingleTrackDrift,
        SingleTrackDriftParams,
        SingleTrackBackend { Rk4, Euler },
        DriftBatch,
        kinetics2d_single_track_drift::VehicleAction::new(0.5, 0.0),
        [
            vec![0.0],
            vec![0.0],
            vec![0.0],
            vec![5.0],
            vec![0.0],
            vec![0.0],
            vec![5.0 / 0.344],
            vec![5.0 / 0.344]
        ],
        [vec![0.5], vec![0.0]]
    );
}
