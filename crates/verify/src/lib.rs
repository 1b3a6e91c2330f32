//! Feasibility checks, action search and reports for recorded or simulated trajectories.
//!
//! This crate knows no model. It holds what every model's verification shares:
//! - [`Noise`]: the measurement noise of the recorded states, one bound per quantity in physical
//!   units, passed to every check (default: none);
//! - [`Check`] and [`Violation`]: which necessary condition failed, by how much;
//! - [`Tolerance`]: the numerical floor of every comparison, with documented defaults;
//! - [`Verifier`]: the trait a model implements — sound necessary conditions under the noise
//!   and a full verdict that may search for a reproducing action;
//! - [`Transition`] and [`Decision`]: per transition the verdict and how it was reached
//!   (reproduced by an admissible action, accepted by the outer bounds only, or rejected by a
//!   named check with its value and limit);
//! - [`infer`]: a small box-constrained Levenberg–Marquardt solver over a few unknowns;
//! - [`Report`], [`report_with`] and [`Summary`]: verdicts over a trajectory, counts over many;
//!   [`Verifier::verify_states`], [`verify_all_with`] and [`bounds_only_with`] for a plain
//!   yes or no;
//! - [`held_accel`] and [`SpeedEnvelope`]: the longitudinal bounds shared by the models whose
//!   speed follows a held acceleration; [`Sector`]: velocity noise as an annular sector;
//! - [`window`]: checks over a window of states, where the noise enters once instead of per
//!   transition (sharp at high frame rates);
//! - [`Verifier::unchecked_notes`] (each model's, in its own `verify.rs`; shared sentences in
//!   [`coverage`]): the words that say which checks cannot fire because a range is missing, for
//!   the command line and Python alike;
//! - [`Track`], [`report_tracks_with`]: many tracks in one run, in parallel with the
//!   `parallel` feature, with a [`Summary`] and the [`WorstTracks`];
//! - [`replay()`] with [`residual_score`] and [`consider`]: a transition replayed with the model's
//!   own step, the residuals the single-track action searches minimise;
//! - [`derive`](mod@derive): speeds and headings derived from positions, with the noise they carry.
//!
//! Each model crate implements [`Verifier`] with its own physics; the seed's `verify_state`
//! and `verify_states` are provided by the trait, written once, so the layering stays
//! `state → verify → models`. The semantics of a verdict are in docs/verification.md.

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

mod check;
pub mod coverage;
pub mod derive;
mod envelope;
pub mod infer;
pub mod model_api;
mod noise;
mod replay;
mod report;
mod sector;
mod tracks;
pub mod window;

pub use check::{Check, Tolerance, Violation, bound_violation};
pub use envelope::{
    ROUND_PER_SUBSTEP, ROUNDING, SpeedEnvelope, displacement_violation, heading_change,
    heading_violation, held_accel, held_accel_of, position_rounding,
};
pub use noise::Noise;
pub use replay::{
    SearchBox, consider, optional_residual, refine, replay, replay_allowances, replay_rates,
    residual_score, steer_box,
};
pub use report::{
    Decision, Inferred, Recorded, Report, Summary, Transition, Verifier, bounds_only,
    bounds_only_with, report, report_with, transition_interval, verify_all_with,
};
pub use sector::{Sector, fold_angle};
pub use tracks::{
    Track, TracksReport, WORST_TRACKS, WorstTracks, report_track_with, report_tracks_with,
};
pub use window::{Window, WindowSpan, WindowVerifier, report_windows_with};
