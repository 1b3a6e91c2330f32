//! The sub-step schedule and the integrator backends of kinetics2d, written once for every
//! model.
//!
//! - [`Schedule`]: how a step of `interval` ms is cut into sub-steps of `delta_t` ms plus the
//!   remainder (docs/semantics.md §1), with the `delta_t` normalisation of the seed API;
//!   [`begin_step`], the checks and the schedule every model's step starts with.
//! - [`Integrator`] with [`Euler`] and [`Rk4`]: one explicit step of an autonomous ODE over a
//!   fixed-size state array. Models write their right-hand side once and are generic over the
//!   integrator; [`SingleTrackBackend`] and [`PointMassBackend`] select one at run time
//!   (`"rk4"`, `"euler"`; `"newton"`, `"euler"`), so a model cannot be given one it lacks.
//! - [`single_track_params!`]: the fields every single-track model's parameters share, with
//!   their docs, defaults and serde attributes; [`check_axles`] and [`check_mass`], the
//!   parameter checks the models' `build` shares.
//! - [`newton`]: the closed-form solution of constant-acceleration motion.
//! - [`crossing_time`]: when a linearly changing quantity (a speed under a held acceleration)
//!   reaches a bound inside a sub-step, so models can stop exactly at a speed limit.
//! - [`Columns`] and (feature `parallel`) `par_for_each_chunk`: how the models' batch steps cut
//!   a structure-of-arrays batch into chunks of agents and share them across rayon's threads.
//!
//! ```
//! use kinetics2d_integrate::{Integrator, Rk4, Schedule};
//!
//! // 33 ms with delta_t 5: six sub-steps of 5 ms and one of 3 ms.
//! let schedule = Schedule::new(33, Some(5)).unwrap();
//! let steps: Vec<f64> = schedule.iter().collect();
//! assert_eq!(steps, vec![0.005, 0.005, 0.005, 0.005, 0.005, 0.005, 0.003]);
//!
//! // Integrate x' = -x over the schedule with RK4.
//! let mut x = [1.0];
//! for h in schedule.iter() {
//!     x = Rk4::step(|s: &[f64; 1]| [-s[0]], &x, h);
//! }
//! assert!((x[0] - (-0.033f64).exp()).abs() < 1e-12);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The integrators' `step` is `#[inline(always)]` on purpose: the models' batch lane loops
// vectorize only if the whole sub-step is inlined into them, and LLVM kept it as a call.
#![allow(clippy::inline_always)]

mod backend;
mod batch;
mod chunks;
mod limit;
pub mod newton;
mod ode;
mod params;
mod schedule;

pub use backend::{Backend, PointMassBackend, SingleTrackBackend, UnknownBackend};
pub use batch::{
    ActionColumns, Batch, BatchStep, LANES, check_finite_columns, check_output_columns,
};
#[cfg(feature = "parallel")]
pub use chunks::par_for_each_chunk;
pub use chunks::{Columns, PARALLEL_CHUNK};
pub use kinetics2d_state::{
    DEFAULT_DELTA_T_MS, DEFAULT_INTERVAL_MS, MIN_DELTA_T_MS, normalize_delta_t,
};
pub use limit::{
    ReferenceSubstep, crosses, crossing_time, linear_hull, never_crosses, ride_backend,
    ride_schedule, rides_limit,
};
pub use ode::{Euler, Integrator, Rk4};
pub use params::{SingleTrackParams, check_axles, check_mass};
pub use schedule::{Chunks, Schedule, SubSteps, begin_step};
