//! What every model crate re-exports for its users besides its own model, params, batch and
//! backend (`pub use kinetics2d_verify::model_api::*;`), listed once: the state, model and error
//! types of `kinetics2d-state` and the verification types, so that a crate depending on one
//! model crate alone can step, check and report.

pub use kinetics2d_state::{
    Bounds, DVec2, Error, PhysicsModel, RangeRule, RangeSpec, Result, State, Step, Trajectory,
    VehicleLimits,
};

pub use crate::{
    Check, Decision, Inferred, Noise, Report, Summary, Tolerance, Transition, Verifier, Violation,
    report_with,
};
