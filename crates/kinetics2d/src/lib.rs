//! kinetics2d: physics models for traffic participants in a 2D plane — a point mass for
//! pedestrians ([`point_mass`]), a kinematic single-track bicycle ([`single_track_kinematics`]),
//! a dynamic single-track (`CommonRoad` ST, [`single_track_dynamics`]) and a single-track
//! drift model with Pacejka tires (`CommonRoad` STD, [`single_track_drift`]), with
//! verification of recorded trajectories ([`verify`]).
//!
//! This crate is the facade: one module alias per kinetics2d crate, a [`prelude`], and glam
//! re-exported. Depend on a single model crate instead when that is all you need (each
//! re-exports what its users need).
//!
//! ```
//! use kinetics2d::prelude::*;
//!
//! let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i())?;
//! let step = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(1.0, 0.1), None)?;
//! assert_eq!(step.state.frame, 100);
//! # Ok::<(), Error>(())
//! ```
//!
//! ## Guides
//!
//! The repository's `docs/` folder, rendered here: [`guide::architecture`] (the crates and
//! their invariants, adding a model), [`guide::semantics`] (the behavioural contract),
//! [`guide::models`] (every model's equations and integration), [`guide::verification`]
//! (feasibility checks, noise, recorded datasets), [`guide::deviations`] (every difference
//! from tactics2d, why, and the test), [`guide::performance`] and [`guide::math`].
//!
//! ## Many agents at once
//!
//! Every model has a structure-of-arrays batch step: the states are columns of `f64` (your own
//! buffers, e.g. numpy arrays, handed over without copying), updated in place, bit for bit as
//! stepping each agent alone. With the `parallel` feature, `step_batch_par` splits the batch
//! across rayon's threads with the same results on any number of threads:
//!
//! ```
//! use kinetics2d::prelude::*;
//!
//! let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i()).unwrap();
//! let n = 4096;
//! let (mut x, mut y, mut heading) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
//! let mut speed: Vec<f64> = (0..n).map(|i| (i % 30) as f64).collect();
//! let (accel, steer) = (vec![0.5; n], vec![0.05; n]);
//! let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
//! # #[cfg(feature = "parallel")]
//! model.step_batch_par(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
//! # #[cfg(not(feature = "parallel"))]
//! # model.step_batch(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
//! assert!(x[29] > 2.8 && speed[29] > 29.0);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

/// The README's Rust examples, run as doctests (the README is the repository's front page;
/// its links point into `docs/`, which [`guide`] renders here).
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;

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
    pub use kinetics2d_integrate::{
        ActionColumns, Backend, BatchStep, PointMassBackend, SingleTrackBackend,
    };
    pub use kinetics2d_point_mass::{PointMass, PointMassBatch, PointMassParams};
    pub use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
    pub use kinetics2d_single_track_dynamics::{
        DynamicBatch, SingleTrackDynamics, SingleTrackDynamicsParams,
    };
    pub use kinetics2d_single_track_kinematics::{
        KinematicBatch, SingleTrackKinematics, SingleTrackKinematicsParams,
    };
    pub use kinetics2d_state::{
        Bounds, DVec2, Error, PhysicsModel, RangeRule, RangeSpec, State, Step, Trajectory,
        VehicleAction, VehicleLimits,
    };
    pub use kinetics2d_tire::{LinearTire, MagicFormula, SlipResponse, TireForces, TireModel};
    pub use kinetics2d_verify::{Check, Decision, Noise, Report, Tolerance, Verifier, Violation};
}

/// The guides of the repository's `docs/` folder, rendered with the API (documentation builds
/// only).
#[cfg(doc)]
pub mod guide {
    //! One module per guide of the repository's `docs/` folder (their links to each other
    //! name the files).
    #[doc = include_str!("../../../docs/ARCHITECTURE.md")]
    pub mod architecture {}
    #[doc = include_str!("../../../docs/semantics.md")]
    pub mod semantics {}
    #[doc = include_str!("../../../docs/models.md")]
    pub mod models {}
    #[doc = include_str!("../../../docs/verification.md")]
    pub mod verification {}
    #[doc = include_str!("../../../docs/deviations.md")]
    pub mod deviations {}
    #[doc = include_str!("../../../docs/performance.md")]
    pub mod performance {}
    #[doc = include_str!("../../../docs/math.md")]
    pub mod math {}
}
