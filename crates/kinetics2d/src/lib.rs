#![doc = include_str!("../../../README.md")]
//!
//! ## This crate
//!
//! The facade: one module alias per kinetics2d crate, a [`prelude`], and glam re-exported.
//! Depend on a single model crate instead when that is all you need.
//!
//! ## Many agents at once
//!
//! Every model has a structure-of-arrays batch step: the states are columns of `f64` (your own
//! buffers, e.g. numpy arrays, handed over without copying), updated in place, bit for bit as
//! stepping each agent alone. With the `parallel` feature, `step_batch_par` splits the batch
//! across rayon's threads with the same results on any number of threads:
//!
//! ```
//! use kinetics2d::prelude::*;
//!
//! let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i()).unwrap();
//! let n = 4096;
//! let (mut x, mut y, mut heading) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
//! let mut speed: Vec<f64> = (0..n).map(|i| (i % 30) as f64).collect();
//! let (accel, steer) = (vec![0.5; n], vec![0.05; n]);
//! let mut batch = KinematicBatch::new(&mut x, &mut y, &mut heading, &mut speed);
//! # #[cfg(feature = "parallel")]
//! model.step_batch_par(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
//! # #[cfg(not(feature = "parallel"))]
//! # model.step_batch(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
//! assert!(x[29] > 2.8 && speed[29] > 29.0);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

pub use glam;
pub use kinetics2d_integrate as integrate;
pub use kinetics2d_point_mass as point_mass;
pub use kinetics2d_single_track_drift as single_track_drift;
pub use kinetics2d_single_track_dynamics as single_track_dynamics;
pub use kinetics2d_single_track_kinematics as single_track_kinematics;
pub use kinetics2d_state as state;
pub use kinetics2d_tire as tire;
pub use kinetics2d_verify as verify;

/// The types most programs need: states, trajectories, ranges, the model trait, the backends
/// and the models, and verification.
pub mod prelude {
    pub use kinetics2d_integrate::Backend;
    pub use kinetics2d_point_mass::{PointMass, PointMassBatch, PointMassParams};
    pub use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
    pub use kinetics2d_single_track_dynamics::{
        DynamicBatch, SingleTrackDynamics, SingleTrackDynamicsParams,
    };
    pub use kinetics2d_single_track_kinematics::{
        KinematicBatch, SingleTrackKinematics, SingleTrackKinematicsParams,
    };
    pub use kinetics2d_state::{
        ActionColumns, Bounds, DVec2, Error, PhysicsModel, RangeSpec, State, Step, Trajectory,
        VehicleAction,
    };
    pub use kinetics2d_tire::{LinearTire, MagicFormula, TireModel};
    pub use kinetics2d_verify::{Check, Decision, Noise, Report, Tolerance, Verifier, Violation};
}
