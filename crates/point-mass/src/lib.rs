//! Point-mass model of a pedestrian (tactics2d's `PointMass`, fixed).
//!
//! State: position, velocity vector and heading. Action: an acceleration vector `(ax, ay)` in
//! m/s², held for the interval. Two backends:
//! - [`PointMassBackend::Newton`] (default): the closed-form constant-acceleration solution over the whole
//!   interval. When the speed would leave `speed_range` during the interval, the time at which
//!   it reaches the limit is solved for, and from there the velocity is frozen at that limit.
//! - [`PointMassBackend::Euler`]: forward Euler on the velocity per `delta_t` sub-step, position by the
//!   trapezoid rule (exact for a constant acceleration); a clipped speed takes the limit speed
//!   along the previous heading.
//!
//! Differences from tactics2d (each tested, listed in `docs/deviations.md`): the acceleration
//! is clipped to `accel_range` by its norm keeping its direction; the speed limit is checked
//! during the interval, not only at its end; an initial speed outside the range is first
//! clamped onto it; a stopped point mass keeps its heading; heading is in `[0, 2π)`.
//!
//! The motion is `motion.rs`; `reference.rs` is the textbook step (`tests/fast_path.rs` holds
//! the model's step to it).
//!
//! [`BatchStep::step_batch`] steps many agents held in a structure-of-arrays [`PointMassBatch`],
//! bit for bit as the scalar step (`step_batch_par` with the `parallel` feature splits the batch
//! across rayon's threads). Everything a user of this crate alone needs is re-exported here.
//!
//! ```
//! use kinetics2d_point_mass::{DVec2, PhysicsModel, PointMass, PointMassParams, State};
//!
//! let model = PointMass::new(PointMassParams {
//!     speed_range: 5.0.into(),  // [0, 5] m/s
//!     accel_range: 2.0.into(),  // [0, 2] m/s²
//!     ..PointMassParams::default()
//! })
//! .unwrap();
//! let start = State::new(0, 0.0, 0.0, 0.0, 1.0);
//! let step = model.step(&start, DVec2::new(3.0, 0.0), None).unwrap();
//! assert_eq!(step.action, DVec2::new(2.0, 0.0)); // clipped by norm
//! assert_eq!(step.state.frame, 100);
//! assert!((step.state.speed - 1.2).abs() < 1e-12);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod batch;
mod model;
mod motion;
mod params;
mod reference;
mod verify;

pub use batch::PointMassBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, PointMassBackend};
pub use kinetics2d_verify::model_api::*;
pub use model::PointMass;
#[doc(hidden)]
pub use motion::norm;
pub use params::PointMassParams;
