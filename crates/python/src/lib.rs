//! The `kinetics2d._kinetics2d` extension module: kinetics2d's models behind the API of
//! tactics2d 0.1.9's `tactics2d.physics`, plus numpy batch steps.
//!
//! - [`state`]: `State`, with the fields tactics2d users read, and the conversions of the
//!   states a caller passes and gets back: a step given a tactics2d `State` returns one
//!   (tactics2d is imported only by `State.to_tactics2d`).
//! - [`models`]: `PointMass`, `SingleTrackKinematics`, `SingleTrackDynamics`,
//!   `SingleTrackDrift` with the seed's constructor keywords, `step`, `verify_state`,
//!   `verify_states`, and `step_batch` over float64 numpy arrays (GIL released).
//! - [`args`]: the argument conversions; a bad argument is a `TypeError` or a `ValueError`
//!   naming the parameter, never a crash.
//! - [`params`]: the constructors' arguments read through the parameter structs' serde schema,
//!   the one the command line reads (names, defaults and errors written once).
//! - [`batch`]: the in-place column steps.
//! - [`call`]: argument binding for the per-call fast path of `step`.
//! - [`verify`]: the `noise` argument, `verify_batch` over numpy columns sorted by track, and
//!   the models' pickling.

mod args;
mod batch;
mod call;
mod models;
mod params;
mod state;
mod verify;

use pyo3::prelude::*;

/// The extension module.
#[pymodule]
fn _kinetics2d(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<state::StateClass>()?;
    m.add_class::<models::PyPointMass>()?;
    m.add_class::<models::PySingleTrackKinematics>()?;
    m.add_class::<models::PySingleTrackDynamics>()?;
    m.add_class::<models::PySingleTrackDrift>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("PARALLEL", cfg!(feature = "parallel"))?;
    m.add("DECISIONS", verify::decisions())?;
    m.add("CHECKS", verify::checks())?;
    m.add_function(wrap_pyfunction!(models::_model_from_params, m)?)?;
    Ok(())
}
