//! The kinematic single-track (bicycle) model of Kong et al. 2015 for kinetics2d
//! (docs/semantics.md §3), a fixed rebuild of tactics2d's `SingleTrackKinematics`.
//!
//! State `(x, y, φ, v)` of the geometry centre, action `(a, δ)` held for the step,
//! `β = atan(lr/(lf+lr) · tan δ)` and
//! `ẋ = v cos(φ+β)`, `ẏ = v sin(φ+β)`, `φ̇ = v cos β tan δ / (lf+lr)`, `v̇ = a`.
//!
//! - [`SingleTrackKinematics`] implements [`kinetics2d_state::PhysicsModel`]; RK4 per sub-step
//!   by default (tactics2d 0.1.9), forward Euler selectable (tactics2d master).
//! - The action is clipped once per step (acceleration, then steering); the speed is clipped
//!   after every sub-step, and a speed limit reached inside a sub-step is reached exactly there
//!   ([`kinetics2d_integrate::crossing_time`]): no backward creep when braking to a stop.
//! - The output velocity points along `φ + β`, `slip_angle = β` and `yaw_rate` is the
//!   kinematic yaw rate.
//! - [`rhs()`] is the pure right-hand side over `[f64; 4]`, reusable by batch and verify code.
//!   The model reads in two files: `rhs.rs`, the equations, and `reference.rs`, the textbook
//!   step; `fast/` is that step optimized (the rotor, plain steps, the batch's lane kernels),
//!   held to it by `tests/fast_path.rs`.
//! - [`BatchStep::step_batch`] steps many agents in a structure-of-arrays [`KinematicBatch`],
//!   bit for bit as the scalar step, vectorized; `step_batch_par` (feature `parallel`) splits
//!   the batch across rayon's threads.
//! - Verification ([`Verifier`]): sound bounds on speed, acceleration, displacement and
//!   heading, then the action `(a, δ)` inferred by a closed-form start and a least-squares
//!   refinement over the model's own step ([`SingleTrackKinematics::check_transition`]);
//!   `verify_state` and `verify_states` use it.
//! - Everything a user of this crate alone needs is re-exported here: [`State`],
//!   [`PhysicsModel`], [`VehicleAction`], [`SingleTrackBackend`], [`RangeSpec`], [`Error`], the
//!   batch types and the verification types.
//!
//! ```
//! use kinetics2d_single_track_kinematics::{
//!     PhysicsModel, SingleTrackKinematics, SingleTrackKinematicsParams, State, VehicleAction,
//! };
//!
//! let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i()).unwrap();
//! let mut state = State::new(0, 0.0, 0.0, 0.0, 5.0);
//! for _ in 0..10 {
//!     state = model.step(&state, VehicleAction::new(0.5, 0.1), None).unwrap().state;
//! }
//! assert_eq!(state.frame, 1000);
//! assert!(state.heading > 0.0 && state.position.y > 0.0);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The per-sub-step kernels are `#[inline(always)]` on purpose: the batch's lane loop vectorizes
// only if the whole sub-step is inlined into it.
#![allow(clippy::inline_always)]

mod batch;
mod fast;
mod model;
mod params;
mod reference;
mod rhs;
mod verify;

pub use batch::KinematicBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, SingleTrackBackend, SingleTrackParams};
pub use kinetics2d_state::VehicleAction;
pub use kinetics2d_verify::model_api::*;
pub use model::SingleTrackKinematics;
pub use params::SingleTrackKinematicsParams;
pub use rhs::{HEADING, KinematicInput, SPEED, X, Y, rhs, slip_angle};
