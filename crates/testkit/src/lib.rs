//! The test kit of the kinetics2d workspace: what the models' tests share, written once.
//!
//! - [`Rng`]: one seeded generator (`SplitMix64`) with the helpers the tests draw with;
//! - [`reference`](mod@crate::reference): the tactics2d and `CommonRoad` reference files copied into each crate's
//!   `tests/data` (scenarios, manifests, one-sub-step grids, vehicle parameters) and the
//!   [`data!`] path of a crate's own test data;
//! - [`measure`]: the error measures of the replays ([`measure::rel_err`],
//!   [`measure::heading_err`]) and the FNV-1a hash of bit patterns;
//! - [`accuracy`]: the accuracy tests' manoeuvre and their fine RK4 reference;
//! - [`models`]: any single-track model built with given or randomly drawn ranges, backend and
//!   sub-step;
//! - [`columns`]: a [`kinetics2d_state::State`] as the row of a batch, by the model's column
//!   names, and an action as its two action columns;
//! - generic harnesses, each taking any model: [`batch`] (the batch step equals the scalar step
//!   bit for bit, bad columns are refused), [`parallel`] (the parallel batch equals the serial
//!   one on 1 to 4 threads), [`snapshot`] (pinned results as printed numbers and the hash of
//!   all of them), [`verify`] (no false rejection: the model's own trajectories are accepted)
//!   [`noise`] (verification under measurement noise, sound both ways), [`window`] (the window
//!   checks under noise) and
//!   [`serde`](mod@crate::serde) (round trips); [`false_rejections`]: the transitions
//!   tactics2d master wrongly rejects, for any single-track model; [`properties`]: finite
//!   output or a typed error from any finite input; [`limits`]: the ends of a model's ranges
//!   as the numbers its tests draw with.
//!
//! A model's test files call these with its cases; a new model needs one call per harness and,
//! for a state column none of the models has yet, one line in [`columns`].
//!
//! The kit is a dev-dependency of the workspace's tests only (`publish = false`). It enables no
//! feature of the crates it depends on, so a crate's tests build that crate as its users do.
//! Its functions fail by panicking, as test assertions do.

#![allow(
    clippy::missing_panics_doc,
    reason = "a test kit reports a failed check by panicking, like assert!"
)]

pub mod accuracy;
pub mod batch;
pub mod columns;
pub mod false_rejections;
pub mod limits;
pub mod measure;
pub mod models;
pub mod noise;
pub mod parallel;
pub mod properties;
pub mod reference;
mod rng;
pub mod serde;
pub mod snapshot;
pub mod verify;
pub mod window;

pub use rng::Rng;
