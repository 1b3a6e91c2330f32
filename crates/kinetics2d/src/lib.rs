#![doc = include_str!("../../../README.md")]
//!
//! ## This crate
//!
//! The facade: one module alias per kinetics2d crate, a [`prelude`], and glam re-exported.
//! Depend on a single model crate instead when that is all you need.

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
    pub use kinetics2d_point_mass::{PointMass, PointMassParams};
    pub use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
    pub use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
    pub use kinetics2d_single_track_kinematics::{
        SingleTrackKinematics, SingleTrackKinematicsParams,
    };
    pub use kinetics2d_state::{
        Bounds, DVec2, Error, PhysicsModel, RangeSpec, State, Step, Trajectory, VehicleAction,
    };
    pub use kinetics2d_tire::{LinearTire, MagicFormula, TireModel};
    pub use kinetics2d_verify::{Check, Decision, Report, Tolerance, Verifier, Violation};
}
