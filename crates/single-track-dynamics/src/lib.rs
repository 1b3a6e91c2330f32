//! The dynamic single-track model for kinetics2d (docs/semantics.md §4): `CommonRoad` ST (vehicle
//! models 2020a, chapter 7) with load transfer, a fixed and stable rebuild of tactics2d's
//! `SingleTrackDynamics`.
//!
//! State `(x, y, φ, v, φ̇, β)` of the centre of gravity; action `(a, δ)` held for the step.
//! - Above [`DYNAMIC_SPEED`] (1.2 m/s) the right-hand side is `CommonRoad` ST exactly
//!   ([`dynamic_rhs`]); below, it blends continuously into the kinematic model with
//!   `CommonRoad` STD's tanh weight ([`blend_weight`], [`rhs()`]); at standstill and when
//!   reversing it is the kinematic model.
//! - RK4 per `delta_t` sub-step (Euler selectable), as tactics2d 0.1.9; a sub-step is split
//!   into equal pieces only where the system is stiff (spectral radius × step above
//!   [`MAX_RHO_H`]), which is what makes the default 5 ms stable at every speed.
//! - Yaw rate and slip angle are carried in the [`kinetics2d_state::State`]; missing ones start
//!   from the kinematic values `β = atan(lr/L · tan δ)`, `φ̇ = v cos β tan δ / L`.
//! - The model reads in two files: `rhs.rs`, the equations (ST's rates written once, in the
//!   form the fast kernel and the stiffness estimate share), and `reference.rs`, the textbook
//!   step; `fast/` is that step optimized (the fast regime's kernel, plain steps, the batch's
//!   lane kernels), held to it by `tests/fast_path.rs`.
//! - [`BatchStep::step_batch`] steps many agents in a structure-of-arrays [`DynamicBatch`],
//!   bit for bit as the scalar step, vectorized where the sub-step is provably neither
//!   blended nor stiff ([`DynamicInput::fast_speed`]); `step_batch_par` (feature `parallel`)
//!   splits the batch across rayon's threads.
//! - Verification ([`Verifier`]): sound outer bounds on speed, acceleration and displacement
//!   ([`SingleTrackDynamics::check_transition`]); `verify_state` and `verify_states` use it.
//! - Everything a user of this crate alone needs is re-exported here: [`State`],
//!   [`PhysicsModel`], [`VehicleAction`], [`SingleTrackBackend`], [`RangeSpec`], [`Error`], the
//!   batch types and the verification types.
//!
//! ```
//! use kinetics2d_single_track_dynamics::{
//!     PhysicsModel, RangeSpec, SingleTrackDynamics, SingleTrackDynamicsParams, State,
//!     VehicleAction,
//! };
//!
//! let model = SingleTrackDynamics::new(SingleTrackDynamicsParams {
//!     speed_range: RangeSpec::Pair(0.0, 30.0),
//!     ..SingleTrackDynamicsParams::default()
//! })
//! .unwrap();
//! // Brake to a stop while steering: no heading jump, and the car stays put.
//! let mut state = State::new(0, 0.0, 0.0, 0.0, 3.0);
//! for _ in 0..10 {
//!     state = model.step(&state, VehicleAction::new(-6.0, 0.3), None).unwrap().state;
//! }
//! assert_eq!(state.speed, 0.0);
//! let stopped = model.step(&state, VehicleAction::new(-6.0, 0.3), None).unwrap().state;
//! assert_eq!((stopped.position, stopped.heading), (state.position, state.heading));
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

pub use batch::DynamicBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, SingleTrackBackend, SingleTrackParams};
pub use kinetics2d_state::VehicleAction;
pub use kinetics2d_verify::model_api::*;
pub use model::SingleTrackDynamics;
pub use params::{COMMONROAD_CORNERING_STIFFNESS, COMMONROAD_MU, SingleTrackDynamicsParams};
pub use reference::{MAX_PIECES, MAX_RHO_H};
pub use rhs::{
    BLEND_SPEED, BLEND_WIDTH, DYNAMIC_SPEED, DYNAMIC_SPEED_FLOOR, DynamicInput, FAST_RHO_H,
    HEADING, RELAXATION_TIME, SLIP, SPEED, X, Y, YAW_RATE, blend_weight, dynamic_rhs,
    kinematic_rhs, rhs,
};
