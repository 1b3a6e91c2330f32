//! State, trajectory, range and model-trait types shared by every kinetics2d model.
//!
//! This crate is the bottom of the kinetics2d stack: it knows no model, no integrator and no
//! tire. It holds
//! - [`State`]: one sample of a traffic participant (frame in ms, position, velocity, heading,
//!   speed, acceleration, and the optional yaw rate, slip angle and wheel speeds that the
//!   single-track models carry);
//! - [`Trajectory`]: states ordered by strictly increasing frame;
//! - [`Bounds`] and [`RangeSpec`]: the speed, acceleration and steering ranges with the
//!   documented lenient rule and a strict alternative;
//! - [`PhysicsModel`]: the trait every model implements (`build`, `step`, and the provided
//!   constructors and accessors), and [`ModelCore`], [`VehicleLimits`] and [`RangeRule`], the
//!   parts every model is built from (the interval, sub-step and range rules written once);
//! - [`Error`]: the typed error every crate of the workspace returns for bad input;
//! - with the feature `schemars`, `schema`: the JSON schemas of [`RangeSpec`] and of nested
//!   coefficient objects, so that every params struct derives `schemars::JsonSchema`.
//!
//! ```
//! use kinetics2d_state::{State, Trajectory};
//!
//! let mut trajectory = Trajectory::new();
//! trajectory.push(State::new(0, 0.0, 0.0, 0.0, 1.0)).unwrap();
//! trajectory.push(State::new(100, 0.1, 0.0, 0.0, 1.0)).unwrap();
//! assert!(trajectory.push(State::new(100, 0.2, 0.0, 0.0, 1.0)).is_err());
//! assert_eq!(trajectory.frame_step(), Some(100));
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod angle;
mod error;
mod model;
mod range;
#[cfg(feature = "schemars")]
pub mod schema;
#[cfg(feature = "serde")]
pub mod serde_fields;
mod state;
mod trajectory;
mod vehicle;

pub use angle::wrap_to_two_pi;
pub use error::{
    Compact, Error, Result, check_finite, check_milliseconds, check_non_negative, check_positive,
};
pub use glam::DVec2;
pub use model::{
    Action, PhysicsModel, Step, VehicleAction, advance_frame, frame_interval, resolve_interval,
};
pub use range::{Bounds, RangeKind, RangeSpec, clamp_opt};
pub use state::State;
pub use trajectory::{Pairs, Trajectory};
pub use vehicle::{
    DEFAULT_DELTA_T_MS, DEFAULT_INTERVAL_MS, MIN_DELTA_T_MS, ModelCore, RangeRule, VehicleLimits,
    normalize_delta_t,
};

/// Standard gravity used by every model, in m/s² (9.81, as in tactics2d and `CommonRoad`).
pub const G: f64 = 9.81;
