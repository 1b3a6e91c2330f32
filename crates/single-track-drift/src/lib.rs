//! `CommonRoad`'s single-track drift model (STD, vehiclemodels 3.0.2) for kinetics2d, with
//! Pacejka tires, wheel dynamics, and the steering angle held per interval.
//!
//! State `(x, y, φ, v, φ̇, β, ω_f, ω_r)`, action `(accel, steer)`. The equations are those of
//! `CommonRoad`'s `vehicle_dynamics_std`: load transfer from the commanded acceleration with
//! `mass_height`, slip angles and longitudinal slips, tire forces from any
//! [`kinetics2d_tire::TireModel`] (the Magic Formula by default), brake and engine torque split
//! by `T_sb`/`T_se`, wheel dynamics, and the tanh blend into the kinematic model around
//! 0.2 m/s. See `docs/models.md` for every equation.
//!
//! # Integration of the stiff wheel mode
//!
//! The wheel-spin mode has `|λ| ≈ R² K_x / (I_yw u) ≈ 9000/u` 1/s, far beyond what an explicit
//! 5 ms step can take. Each sub-step is one step of an additive (IMEX) Runge–Kutta pair,
//! explicit in the six body states `(x, y, φ, v, φ̇, β)` and implicit in the two wheel speeds
//! (`scheme.rs`): `ARK4(3)6L[2]SA` for the `rk4` backend (order 4; its implicit part is
//! L-stable with a stability function positive on the whole negative axis, so the wheels settle
//! on their quasi-static slip without ringing at any step), IMEX Euler for `euler` (order 1).
//! Each implicit stage solves the wheel equations at that stage's body state by Newton steps
//! with the tire's slip response (forces and slip slopes in one evaluation), from a predictor
//! that holds the previous stage's slip (one step in steady driving), or, where a step is not
//! safe, by a bracketed Newton iteration. Where the body itself is stiff (only between about
//! 0.15 and 0.6 m/s, where the tanh blend has switched the tire forces on and `1/v` is large)
//! the sub-step is cut into equal pieces. Against DOP853 solutions of `CommonRoad`'s equations
//! `rk4` is within 2e-5 m, 1e-5 m/s and 1e-3 rad/s over 6 s of cruise at the default 5 ms
//! (`tests/dop853_reference.rs`).
//!
//! The crate's layout: `rhs.rs` the equations, `model.rs` construction and the step,
//! `scheme.rs` the integrator, `fast/` the batch's lane kernel (bit for bit the scalar step).
//!
//! The speed is stopped at the end of its range inside a sub-step and rides it with the held
//! steering and no acceleration; a car held at 0 m/s by its range is at rest. The wheel speeds
//! never go negative.
//!
//! # Verification
//!
//! [`Verifier::check_transition`] (and `verify_state` / `verify_states`): outer
//! bounds on speed, acceleration, displacement and heading from the tire's friction limit
//! (`docs/verification.md`).
//!
//! ```
//! use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
//! use kinetics2d_state::{PhysicsModel, State, VehicleAction};
//!
//! let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).unwrap();
//! let mut state = State::new(0, 0.0, 0.0, 0.0, 0.0);
//! for _ in 0..30 {
//!     state = model.step(&state, VehicleAction::new(2.5, 0.0), None).unwrap().state;
//! }
//! assert_eq!(state.frame, 3000);
//! assert!(state.speed > 7.0 && state.speed < 7.6);
//! assert!(state.omega_rear.unwrap() * 0.344 > state.speed); // driven wheels slip a little
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The equations and the integrator's stage are `#[inline(always)]` on purpose: the lane loops
// of the batch vectorize only if every call in their body is inlined, and the scalar step's
// stages overlap only when inlined.
#![allow(clippy::inline_always)]

mod batch;
mod fast;
mod lane;
mod model;
mod params;
mod rhs;
mod scheme;
mod verify;

pub use batch::DriftBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, SingleTrackBackend, SingleTrackParams};
pub use kinetics2d_state::VehicleAction;
pub use kinetics2d_tire::{
    LinearTire, MagicFormula, PacejkaParams, SlipResponse, TireForces, TireModel,
};
pub use kinetics2d_verify::model_api::*;
pub use model::{DriftStep, SingleTrackDrift};
pub use params::SingleTrackDriftParams;
pub use rhs::{V_B, V_MIN, V_S, WHEEL_RELAXATION, derivatives, rolling_wheel_speeds};
