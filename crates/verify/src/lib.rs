//! Feasibility checks, action inference and reports for recorded or simulated trajectories.
//!
//! This crate knows no model. It holds what every model's verification shares:
//! - [`Check`] and [`Violation`]: which necessary condition failed, by how much;
//! - [`Tolerance`]: the explicit numerical slack, with documented defaults;
//! - [`Verifier`]: the trait a model implements — cheap bound checks (necessary conditions
//!   that no admissible action can break) and a full check that may infer the action;
//! - [`infer`]: a small box-constrained Gauss–Newton / Levenberg–Marquardt solver over two
//!   unknowns, to recover the action that takes one state to the next;
//! - [`Report`] and [`report`]: per transition the frame, the verdict, the violated checks and
//!   the inferred action; [`Verifier::verify_states`] and [`bounds_only`] for a plain yes or no;
//! - [`held_accel`] and [`SpeedEnvelope`]: the longitudinal bounds (speed, acceleration, travel)
//!   shared by the models whose speed follows a held acceleration clipped to a range;
//! - [`unchecked_notes`] ([`Verifier::unchecked_notes`]): the words that say which checks
//!   cannot fire because a range is missing, for the command line and Python alike.
//!
//! Each model crate implements [`Verifier`] with its own physics; the seed's `verify_state`
//! and `verify_states` are provided by the trait, written once, so the layering stays
//! `state → verify → models`.

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod check;
mod coverage;
mod envelope;
pub mod infer;

mod report;

pub use check::{Check, Tolerance, Violation, bound_violation};
pub use coverage::unchecked_notes;
pub use envelope::{
    ROUND_PER_SUBSTEP, ROUNDING, SpeedEnvelope, displacement_violation, heading_change,
    heading_violation, held_accel,
};
pub use report::{
    Decision, Inferred, Report, Transition, Verifier, bounds_only, report, transition_interval,
};
