//! A crate that depends on `kinetics2d-point-mass` alone and builds, steps, swaps the backend
//! of, verifies and batches its model (`../alone.rs`).

#[macro_use]
#[path = "../../alone.rs"]
mod alone;

depend_on_one_crate!(kinetics2d_point_mass);
