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
//! 5 ms step can take. Each sub-step therefore
//! 1. solves each wheel's backward-Euler equation `ω = ω_n + h ω̇(ω)` with the body state held
//!    (Newton's method with the tire's `∂F_x/∂s`, kept inside a bracket of the root, with a
//!    bisection fallback: the tire curve is not monotone past its peak). Backward Euler is
//!    stable and free of oscillation for any `h`, and it settles the wheel on its quasi-static
//!    slip as the true solution does;
//! 2. advances the six body states `(x, y, φ, v, φ̇, β)` with the selected explicit backend
//!    (RK4 by default, Euler) with the longitudinal slips of step 1 held (the wheels keep their
//!    slip, not their speed, while the body moves). Where the body itself is stiff (only
//!    between about 0.15 and 0.6 m/s, where the tanh blend has switched the tire forces on and
//!    `1/v` is large) the sub-step is cut into `ceil(ρ h / 2)` equal pieces (`ρ h` for Euler),
//!    `ρ` being an estimate of the body's spectral radius from the tire's cornering stiffness.
//!
//! The speed is stopped at the end of its range inside a sub-step, and the wheel speeds never
//! go negative.
//!
//! # Verification
//!
//! [`SingleTrackDrift::check_transition`] (and `verify_state` / `verify_states`): sound outer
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

mod batch;
mod model;
mod params;
mod rhs;
mod verify;

pub use batch::DriftBatch;
pub use kinetics2d_integrate::{ActionColumns, BatchStep, SingleTrackBackend};
pub use kinetics2d_state::{
    Bounds, DVec2, Error, PhysicsModel, RangeRule, RangeSpec, Result, State, Step, Trajectory,
    VehicleAction, VehicleLimits,
};
pub use kinetics2d_tire::{MagicFormula, PacejkaParams, TireModel};
pub use kinetics2d_verify::{
    Check, Decision, Inferred, Noise, Report, Summary, Tolerance, Transition, Verifier, Violation,
    report_with,
};
pub use model::{DriftStep, SingleTrackDrift};
pub use params::SingleTrackDriftParams;
pub use rhs::{V_B, V_MIN, V_S, WHEEL_RELAXATION, derivatives, rolling_wheel_speeds};
