//! The four models as Python classes with tactics2d 0.1.9's constructor keywords, `step`
//! return shapes and `verify_state` / `verify_states`, plus `step_batch` over numpy columns.
//!
//! `step` is the per-call fast path: it takes `(*args, **kwargs)` and binds them itself
//! ([`crate::call`]), reads our own `State` and a tuple of floats without generic conversions,
//! and returns a `State` object from a free list. The methods every model shares are written
//! once, by [`model_class!`].

use kinetics2d_integrate::{ActionColumns, Backend, BatchStep};
use kinetics2d_point_mass::{PointMass, PointMassBatch, PointMassParams};
use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_single_track_dynamics::DynamicBatch;
use kinetics2d_single_track_dynamics::{SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_single_track_kinematics::KinematicBatch;
use kinetics2d_single_track_kinematics::{SingleTrackKinematics, SingleTrackKinematicsParams};
use kinetics2d_state::Error;
use kinetics2d_state::{DVec2, PhysicsModel, Trajectory, VehicleAction};
use kinetics2d_tire::PacejkaParams;
use kinetics2d_verify::Verifier;
use pyo3::exceptions::PyTypeError;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};

use crate::args::{self, value_error};
use crate::batch::in_place;
use crate::call::Signature;
use crate::params;
use crate::state::{self, PyState};

/// Steps a Rust batch (`$model.step_batch(args...)`): in parallel over rayon's threads with the
/// `parallel` feature.
macro_rules! batch_step {
    ($model:expr, $($arg:expr),* $(,)?) => {{
        #[cfg(feature = "parallel")]
        let result = $model.step_batch_par($($arg),*);
        #[cfg(not(feature = "parallel"))]
        let result = $model.step_batch($($arg),*);
        result
    }};
}

/// The `#[pymethods]` of a model class, written as
///
/// ```text
/// model_class!(MODIFIERS... Class {
///     new(required...; optional...; backend = "default") -> Params, text_signature = "...";
///     /// docs
///     step_batch(state columns...; action columns) -> batch constructor, error mapping;
///     get { /// docs
///           name: type = field, ... }
///     other methods...
/// });
/// ```
///
/// The constructor reads each keyword with [`params::arg`] (or with the function written after
/// it, `tire: tire_arg`) into the parameter struct by [`params::build`], in the order written;
/// `step_batch` borrows the float64 columns ([`in_place`]) and steps the Rust batch in place with
/// the GIL released; a getter is `self.model.params().field`. Every class also gets what every
/// model has (`verify_state`, `verify_states`, `verify_batch`, pickling, `repr`, and the
/// `speed_range`, `accel_range`, `interval`, `delta_t` and `backend` getters), each a call into
/// the Rust model `self.model`. The modifiers add: `vehicle`, the `steer_range` getter;
/// `chassis` (a vehicle with a mass), the `lf`, `lr`, `mass`, `mass_height` and `I_z` getters;
/// `/// docs step = "Class.step()",`, the vehicle action's `step(state, accel, delta,
/// interval=None)` ([`vehicle_step`], its errors naming `Class.step()`). One macro writes the whole `#[pymethods]` block: PyO3
/// reads the block before any macro inside it expands.
macro_rules! model_class {
    (@mods [$($extra:tt)*] [$($getters:tt)*] vehicle $($rest:tt)*) => {
        model_class!(@mods [
            $($extra)*
            /// The steering range `(min, max)`, rad, or None.
            #[getter]
            fn steer_range(&self) -> Option<(f64, f64)> {
                args::bounds_tuple(self.model.limits().steer)
            }
        ] [$($getters)*] $($rest)*);
    };
    (@mods [$($extra:tt)*] [$($getters:tt)*] chassis $($rest:tt)*) => {
        model_class!(@mods [$($extra)*] [
            $($getters)*
            /// Distance from the centre of gravity to the front axle, m.
            lf: f64 = lf,
            /// Distance from the centre of gravity to the rear axle, m.
            lr: f64 = lr,
            /// Mass, kg.
            mass: f64 = mass,
            /// Height of the centre of gravity, m.
            mass_height: f64 = mass_height,
            /// Yaw moment of inertia, kg·m².
            I_z: f64 = i_z,
        ] vehicle $($rest)*);
    };
    (@mods [$($extra:tt)*] [$($getters:tt)*] $(#[$step_attr:meta])* step = $name:literal, $($rest:tt)*) => {
        model_class!(@mods [
            $($extra)*
            $(#[$step_attr])*
            #[pyo3(signature = (*args, **kwargs), text_signature = "($self, state, accel, delta, interval=None)")]
            fn step(
                &self,
                args: &Bound<'_, PyTuple>,
                kwargs: Option<&Bound<'_, PyDict>>,
            ) -> PyResult<(PyState, f64, f64)> {
                static SIGNATURE: Signature<3, 1> =
                    Signature::new($name, VEHICLE_STEP, ["interval"]);
                vehicle_step(&self.model, &SIGNATURE, args, kwargs)
            }
        ] [$($getters)*] $($rest)*);
    };
    (@mods [$($extra:tt)*] [$($getters:tt)*] $class:ident { $($body:tt)* }) => {
        model_class!(@class $class [$($extra)*] [$($getters)*] $($body)*);
    };
    (@class $class:ident [$($extra:tt)*] [$($getters:tt)*]
        new $new:tt -> $params:ty, text_signature = $text:tt;
        $(#[$batch_attr:meta])*
        step_batch $columns:tt -> $batch:expr, $batch_error:expr;
        get { $($get:tt)* }
        $($methods:tt)*
    ) => {
        model_class!(@build $class [$($extra)*]
            get { $($getters)* $($get)* }
            new $new -> $params, text_signature = $text;
            $(#[$batch_attr])*
            step_batch $columns -> $batch, $batch_error;
            $($methods)*
        );
    };
    (@build $class:ident [$($extra:tt)*]
        get { $($(#[$attr:meta])* $name:ident: $ty:ty = $field:ident),* $(,)? }
        new($($req:ident),* ; $($opt:ident $(: $conv:path)?),* ; backend = $backend:tt)
            -> $params:ty, text_signature = $text:tt;
        $(#[$batch_attr:meta])*
        step_batch($($column:ident),* ; $first:ident, $second:ident)
            -> $batch:expr, $batch_error:expr;
        $($methods:tt)*
    ) => {
        #[pymethods]
        impl $class {
            #[new]
            #[pyo3(signature = ($($req,)* $($opt=None,)* backend=$backend), text_signature = $text)]
            #[allow(non_snake_case, clippy::too_many_arguments)]
            fn py_new(
                $($req: &Bound<'_, PyAny>,)*
                $($opt: Option<&Bound<'_, PyAny>>,)*
                backend: &str,
            ) -> PyResult<Self> {
                let params: $params = params::build(vec![
                    $((stringify!($req), params::arg(Some($req), stringify!($req))?),)*
                    $((stringify!($opt), constructor_arg!($opt $(, $conv)?)?),)*
                    ("backend", Some(params::Arg::Str(backend.to_owned()))),
                ])?;
                new_model(params).map(|model| Self { model })
            }

            $(#[$batch_attr])*
            #[pyo3(signature = ($($column,)* $first, $second, interval=None))]
            #[allow(clippy::too_many_arguments)]
            fn step_batch(
                &self,
                py: Python<'_>,
                $($column: &Bound<'_, PyAny>,)*
                $first: &Bound<'_, PyAny>,
                $second: &Bound<'_, PyAny>,
                interval: Option<&Bound<'_, PyAny>>,
            ) -> PyResult<()> {
                let interval = args::interval(interval)?;
                let states = [$(($column, stringify!($column))),*];
                let actions = [($first, stringify!($first)), ($second, stringify!($second))];
                in_place(states, actions, |states, [first, second]| {
                    // The Rust structure-of-arrays batch (bit-identical to `step`), in place.
                    let mut batch = ($batch)(states);
                    let actions = ActionColumns::new(first, second);
                    py.detach(|| batch_step!(self.model, &mut batch, actions, interval))
                })?
                .map_err($batch_error)
            }

            $(
                $(#[$attr])*
                #[getter]
                #[allow(non_snake_case)]
                fn $name(&self) -> $ty {
                    self.model.params().$field
                }
            )*

            $($extra)*

            $($methods)*

            /// `verify_state(state, last_state, interval=None, noise=None) -> bool`: `noise` is
            /// the measurement noise (a dict with `position` m, `heading` rad, `speed` m/s,
            /// `yaw_rate`, `slip_angle`, `wheel_speed`, or `(position, heading, speed)`).
            #[pyo3(signature = (state, last_state, interval=None, noise=None))]
            fn verify_state(
                &self,
                state: &Bound<'_, PyAny>,
                last_state: &Bound<'_, PyAny>,
                interval: Option<&Bound<'_, PyAny>>,
                noise: Option<&Bound<'_, PyAny>>,
            ) -> PyResult<bool> {
                verify_state(&self.model, state, last_state, interval, noise)
            }

            /// `verify_states(trajectory, noise=None) -> bool`: each state against its
            /// predecessor, under the measurement noise `noise` (as `verify_state`'s).
            #[pyo3(signature = (trajectory, noise=None))]
            fn verify_states(
                &self,
                trajectory: &Bound<'_, PyAny>,
                noise: Option<&Bound<'_, PyAny>>,
            ) -> PyResult<bool> {
                verify_states(&self.model, trajectory, noise)
            }

            /// `verify_batch(track_id, frame, x, y, heading, speed, *, vx=None, vy=None,
            /// accel=None, yaw_rate=None, slip_angle=None, omega_front=None, omega_rear=None,
            /// noise=None) -> dict`: every row's transition from the previous row of its track
            /// (rows sorted by track, then frame; float64 columns, NaN in an optional column
            /// meaning "not recorded"), verified with the GIL released, tracks in parallel.
            /// Returns numpy arrays aligned with the rows: `valid`, `decided_by` (int8:
            /// `DECISIONS` codes, -1 for a track's first row), `check` (int8: `CHECKS` code of
            /// the deciding check, -1 for none), `value`, `limit`, the inferred action's two
            /// numbers and `residual` (NaN where there is none).
            #[pyo3(signature = (track_id, frame, x, y, heading, speed, *, vx=None, vy=None,
                                accel=None, yaw_rate=None, slip_angle=None, omega_front=None,
                                omega_rear=None, noise=None))]
            fn verify_batch<'py>(
                &self,
                py: Python<'py>,
                track_id: &Bound<'py, PyAny>,
                frame: &Bound<'py, PyAny>,
                x: &Bound<'py, PyAny>,
                y: &Bound<'py, PyAny>,
                heading: &Bound<'py, PyAny>,
                speed: &Bound<'py, PyAny>,
                vx: Option<&Bound<'py, PyAny>>,
                vy: Option<&Bound<'py, PyAny>>,
                accel: Option<&Bound<'py, PyAny>>,
                yaw_rate: Option<&Bound<'py, PyAny>>,
                slip_angle: Option<&Bound<'py, PyAny>>,
                omega_front: Option<&Bound<'py, PyAny>>,
                omega_rear: Option<&Bound<'py, PyAny>>,
                noise: Option<&Bound<'py, PyAny>>,
            ) -> PyResult<Bound<'py, PyDict>> {
                let optional = crate::verify::Optional {
                    columns: [
                        ("vx", vx),
                        ("vy", vy),
                        ("accel", accel),
                        ("yaw_rate", yaw_rate),
                        ("slip_angle", slip_angle),
                        ("omega_front", omega_front),
                        ("omega_rear", omega_rear),
                    ],
                };
                let required = crate::verify::Required { track_id, frame, x, y, heading, speed };
                crate::verify::verify_batch(py, &self.model, required, &optional, noise)
            }

            /// Pickling: the class and its parameters (as JSON), for worker processes.
            fn __reduce__<'py>(
                slf: &Bound<'py, Self>,
            ) -> PyResult<(Bound<'py, PyAny>, (String, String))> {
                let py = slf.py();
                let rebuild = py.import("kinetics2d._kinetics2d")?.getattr("_model_from_params")?;
                let class = slf.get_type().name()?.to_string();
                let json = serde_json::to_string(slf.get().model.params())
                    .map_err(|e| PyValueError::new_err(format!("cannot pickle the model: {e}")))?;
                Ok((rebuild, (class, json)))
            }

            /// The speed range `(min, max)`, m/s, or None.
            #[getter]
            fn speed_range(&self) -> Option<(f64, f64)> {
                args::bounds_tuple(self.model.limits().speed)
            }
            /// The acceleration range `(min, max)`, m/s² (the norm's for the point mass), or
            /// None.
            #[getter]
            fn accel_range(&self) -> Option<(f64, f64)> {
                args::bounds_tuple(self.model.limits().accel)
            }
            /// The default step interval, ms.
            #[getter]
            fn interval(&self) -> u32 {
                self.model.interval()
            }
            /// The integration sub-step, ms.
            #[getter]
            fn delta_t(&self) -> u32 {
                self.model.delta_t()
            }
            /// The backend's name.
            #[getter]
            fn backend(&self) -> &'static str {
                self.model.params().backend.name()
            }

            /// The class with every parameter, defaults included (the parameter struct's own
            /// field names and values).
            fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
                let class = slf.get_type().name()?.to_string();
                Ok(params::repr(&class, slf.get().model.params()))
            }
        }
    };
    ($($input:tt)*) => {
        model_class!(@mods [] [] $($input)*);
    };
}

/// A constructor keyword as a parameter (`params::arg`, or the conversion given).
macro_rules! constructor_arg {
    ($name:ident) => {
        params::arg($name, stringify!($name))
    };
    ($name:ident, $conv:path) => {
        $conv($name)
    };
}

/// The states of `trajectory`: a list (or any iterable) of states, or a tactics2d
/// `Trajectory` (its `frames` and `history_states`).
fn states_of(trajectory: &Bound<'_, PyAny>) -> PyResult<Trajectory> {
    let mut states = Vec::new();
    if trajectory.hasattr("history_states")? && trajectory.hasattr("frames")? {
        let history = trajectory.getattr("history_states")?;
        for frame in trajectory.getattr("frames")?.try_iter()? {
            states.push(state::extract(
                &history.get_item(frame?)?,
                "trajectory state",
            )?);
        }
    } else {
        let iter = trajectory.try_iter().map_err(|_| {
            PyTypeError::new_err(format!(
                "trajectory must be a list of states or a tactics2d Trajectory, got {}",
                args::type_name(trajectory)
            ))
        })?;
        for item in iter {
            states.push(state::extract(&item?, "trajectory state")?);
        }
    }
    Trajectory::from_states(states).map_err(|e| value_error(&e))
}

fn verify_state<M: Verifier + PhysicsModel>(
    model: &M,
    state: &Bound<'_, PyAny>,
    last_state: &Bound<'_, PyAny>,
    interval: Option<&Bound<'_, PyAny>>,
    noise: Option<&Bound<'_, PyAny>>,
) -> PyResult<bool> {
    let noise = crate::verify::noise_arg(noise)?;
    let s = state::extract(state, "state")?;
    let last = state::extract(last_state, "last_state")?;
    let interval = kinetics2d_verify::transition_interval(&s, &last, args::interval(interval)?)
        .map_err(|e| value_error(&e))?;
    let valid = model
        .check_transition_with(&s, &last, interval, &noise)
        .map_err(|e| value_error(&e))?
        .valid;
    warn_range_notes(state.py(), model.unchecked_notes())?;
    Ok(valid)
}

fn verify_states<M: Verifier + PhysicsModel>(
    model: &M,
    trajectory: &Bound<'_, PyAny>,
    noise: Option<&Bound<'_, PyAny>>,
) -> PyResult<bool> {
    let noise = crate::verify::noise_arg(noise)?;
    let t = states_of(trajectory)?;
    let valid =
        kinetics2d_verify::verify_all_with(model, &t, &noise).map_err(|e| value_error(&e))?;
    warn_range_notes(trajectory.py(), model.unchecked_notes())?;
    Ok(valid)
}

/// `_model_from_params(class, json)`: the model of a pickle ([`__reduce__`] of every model
/// class), built from its parameters with the lenient rule (no warnings: the original warned).
#[pyfunction]
pub fn _model_from_params(py: Python<'_>, class_name: &str, json: &str) -> PyResult<Py<PyAny>> {
    /// The class object around the model built from `json`.
    fn unpickle<M, C>(py: Python<'_>, json: &str, class: fn(M) -> C) -> PyResult<Py<PyAny>>
    where
        M: PhysicsModel,
        M::Params: serde::de::DeserializeOwned,
        C: pyo3::PyClass + Into<pyo3::PyClassInitializer<C>>,
    {
        let params: M::Params = serde_json::from_str(json)
            .map_err(|e| PyValueError::new_err(format!("cannot unpickle the model: {e}")))?;
        let model = M::new(params).map_err(|e| value_error(&e))?;
        Ok(Py::new(py, class(model))?.into_any())
    }
    Ok(match class_name {
        "PointMass" => unpickle(py, json, |model| PyPointMass { model })?,
        "SingleTrackKinematics" => unpickle(py, json, |model| PySingleTrackKinematics { model })?,
        "SingleTrackDynamics" => unpickle(py, json, |model| PySingleTrackDynamics { model })?,
        "SingleTrackDrift" => unpickle(py, json, |model| PySingleTrackDrift { model })?,
        other => {
            return Err(PyValueError::new_err(format!(
                "cannot unpickle a model of class {other}"
            )));
        }
    })
}

/// Each note as a `kinetics2d.RangeWarning`, with the words the command line prints (the
/// default warnings filter shows each once per calling line).
fn warn_range_notes(py: Python<'_>, notes: Vec<String>) -> PyResult<()> {
    if notes.is_empty() {
        return Ok(());
    }
    let category = py.import("kinetics2d")?.getattr("RangeWarning")?;
    for note in notes {
        PyErr::warn(
            py,
            &category,
            &std::ffi::CString::new(note).unwrap_or_default(),
            1,
        )?;
    }
    Ok(())
}

/// The parameters of the kinematic and dynamic models' `step`.
const VEHICLE_STEP: [&str; 3] = ["state", "accel", "delta"];

/// `step(state, accel, delta, interval=None)` of a single-track model with a vehicle action.
#[inline]
fn vehicle_step<M: PhysicsModel<Action = VehicleAction>>(
    model: &M,
    signature: &Signature<3, 1>,
    args: &Bound<'_, PyTuple>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<(PyState, f64, f64)> {
    let ([state, accel, delta], [interval]) = signature.bind(args, kwargs)?;
    let s = state::extract(&state, "state")?;
    let action = VehicleAction::new(
        args::number(&accel, "accel")?,
        args::number(&delta, "delta")?,
    );
    let step = model
        .step(&s, action, args::interval(interval.as_ref())?)
        .map_err(|e| value_error(&e))?;
    Ok((
        PyState::new(step.state),
        step.action.accel,
        step.action.steer,
    ))
}

/// A point mass (pedestrians): `PointMass(speed_range=None, accel_range=None, interval=None,
/// delta_t=None, backend="newton")`; backends `"newton"` (closed form) and `"euler"`.
/// Ranges are a number `f` (`[0, f]`), a pair `(min, max)` or None.
#[pyclass(name = "PointMass", module = "kinetics2d", frozen)]
pub struct PyPointMass {
    model: PointMass,
}

static POINT_MASS_STEP: Signature<2, 1> =
    Signature::new("PointMass.step()", ["state", "accel"], ["interval"]);

/// The point mass's batch over the Python columns (its own column order: velocity before
/// heading).
fn point_mass_batch([x, y, heading, vx, vy]: [&mut [f64]; 5]) -> PointMassBatch<'_> {
    PointMassBatch::new([x, y, vx, vy, heading])
}

model_class!(PyPointMass {
    new(; speed_range, accel_range, interval, delta_t; backend = "newton")
        -> PointMassParams,
        text_signature = "(speed_range=None, accel_range=None, interval=100, delta_t=None, backend=\"newton\")";
    /// `step_batch(x, y, heading, vx, vy, ax, ay, interval=None)`: steps every agent in place
    /// (float64 numpy arrays of one length; `ax`, `ay` are read, the others updated). Each
    /// agent's result is the one `step` gives it.
    step_batch(x, y, heading, vx, vy; ax, ay)
        -> point_mass_batch,
        |e| PyValueError::new_err(e.to_string());
    get {}

    /// `step(state, accel, interval=None) -> State`: `accel` is the pair `(ax, ay)`, m/s²,
    /// clipped by its norm to `accel_range`.
    #[pyo3(signature = (*args, **kwargs), text_signature = "($self, state, accel, interval=None)")]
    fn step(
        &self,
        args: &Bound<'_, PyTuple>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyState> {
        let ([state, accel], [interval]) = POINT_MASS_STEP.bind(args, kwargs)?;
        let s = state::extract(&state, "state")?;
        let (ax, ay) = args::pair(&accel, "accel")?;
        self.model
            .step(&s, DVec2::new(ax, ay), args::interval(interval.as_ref())?)
            .map(|step| PyState::new(step.state))
            .map_err(|e| value_error(&e))
    }
});

/// The kinematic single-track bicycle (Kong et al.): `SingleTrackKinematics(lf, lr, mu=None,
/// steer_range=None, speed_range=None, accel_range=None, interval=None, delta_t=None,
/// backend="rk4")`, tactics2d 0.1.9's positional order. `mu` caps the yaw rate at `μ g / v`
/// (0.1.9's grip limit). Ranges are a number `f` (`[-f, f]`), a pair `(min, max)` or None.
#[pyclass(name = "SingleTrackKinematics", module = "kinetics2d", frozen)]
pub struct PySingleTrackKinematics {
    model: SingleTrackKinematics,
}

model_class!(vehicle
    /// `step(state, accel, delta, interval=None) -> (State, accel, delta)`: the new state and
    /// the action applied after clipping.
    step = "SingleTrackKinematics.step()", PySingleTrackKinematics {
    new(lf, lr; mu, steer_range, speed_range, accel_range, interval, delta_t; backend = "rk4")
        -> SingleTrackKinematicsParams,
        text_signature = "(lf, lr, mu=None, steer_range=None, speed_range=None, accel_range=None, interval=100, delta_t=None, backend=\"rk4\")";
    /// `step_batch(x, y, heading, speed, accel, steer, interval=None)`: steps every agent in
    /// place (float64 numpy arrays of one length; `accel`, `steer` are read). Each agent's
    /// result is the one `step` gives it.
    step_batch(x, y, heading, speed; accel, steer) -> KinematicBatch::new,
        |e| PyValueError::new_err(e.to_string());
    get {
        /// Distance from the reference point to the front axle, m.
        lf: f64 = lf,
        /// Distance from the reference point to the rear axle, m.
        lr: f64 = lr,
        /// The grip limit's friction coefficient (the yaw rate capped at `mu g / v`), or None.
        mu: Option<f64> = mu,
    }

    /// `lf + lr`, m.
    #[getter]
    fn wheel_base(&self) -> f64 {
        self.model.params().wheel_base()
    }
});

/// The dynamic single-track model (CommonRoad ST with load transfer, blended into the
/// kinematic model at low speed): `SingleTrackDynamics(lf, lr, mass, mass_height, mu=None,
/// friction_ellipse=False, I_z=1500, cf=None, cr=None, steer_range=None, speed_range=None,
/// accel_range=None, interval=None, delta_t=None, backend="rk4")`, tactics2d 0.1.9's positional
/// order. Yaw rate and slip angle are carried in the
/// states.
#[pyclass(name = "SingleTrackDynamics", module = "kinetics2d", frozen)]
pub struct PySingleTrackDynamics {
    model: SingleTrackDynamics,
}

model_class!(chassis
    /// `step(state, accel, delta, interval=None) -> (State, accel, delta)`.
    step = "SingleTrackDynamics.step()", PySingleTrackDynamics {
    new(lf, lr, mass, mass_height; mu, friction_ellipse, I_z, cf, cr, steer_range, speed_range,
        accel_range, interval, delta_t; backend = "rk4")
        -> SingleTrackDynamicsParams,
        text_signature = "(lf, lr, mass, mass_height, mu=0.7, friction_ellipse=False, I_z=1500, cf=20.89, cr=20.89, steer_range=None, speed_range=None, accel_range=None, interval=100, delta_t=None, backend=\"rk4\")";
    /// `step_batch(x, y, heading, speed, yaw_rate, slip_angle, accel, steer, interval=None)`:
    /// steps every agent in place (float64 numpy arrays; `accel`, `steer` are read). The yaw
    /// rate and slip angle are always carried (a scalar `State` may leave them None).
    step_batch(x, y, heading, speed, yaw_rate, slip_angle; accel, steer) -> DynamicBatch::new,
        |e| PyValueError::new_err(e.to_string());
    get {
        /// Friction coefficient.
        mu: f64 = mu,
        /// Whether the lateral grip follows the friction ellipse (0.1.9's `friction_ellipse`).
        friction_ellipse: bool = friction_ellipse,
        /// Front cornering stiffness per unit load, 1/rad.
        cf: f64 = cf,
        /// Rear cornering stiffness per unit load, 1/rad.
        cr: f64 = cr,
    }
});

/// The `tire` argument: None (`CommonRoad`'s coefficients), a dict, or an object with the
/// coefficients as attributes (such as tactics2d's `Tire`); missing ones default.
fn tire_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<params::Arg>> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(None);
    };
    if obj.is_instance_of::<PyDict>() || obj.is_instance_of::<PyString>() {
        return params::arg(Some(obj), "tire");
    }
    // The coefficients' names, from the schema itself.
    let names: Vec<String> = match serde_json::to_value(PacejkaParams::default()) {
        Ok(serde_json::Value::Object(map)) => map.keys().cloned().collect(),
        _ => Vec::new(),
    };
    params::Arg::from_attributes(obj, &names, "tire").map(Some)
}

/// A model built from its parameters with the lenient range rule, a model error as
/// `ValueError`; each range the rule drops is a `kinetics2d.RangeWarning` with the command
/// line's words.
fn new_model<M: PhysicsModel>(params: M::Params) -> PyResult<M> {
    let model = M::new(params).map_err(|e| value_error(&e))?;
    Python::attach(|py| warn_range_notes(py, model.range_notes()))?;
    Ok(model)
}

/// The single-track drift model (CommonRoad STD, Pacejka tires, wheel dynamics):
/// `SingleTrackDrift(lf, lr, mass, mass_height, radius=None, T_sb=None, T_se=1, tire=None,
/// I_z=1500, I_yw=None, steer_range=None, speed_range=None, accel_range=None, interval=None,
/// delta_t=None, backend="rk4")`.
#[pyclass(name = "SingleTrackDrift", module = "kinetics2d", frozen)]
pub struct PySingleTrackDrift {
    model: SingleTrackDrift,
}

static DRIFT_STEP: Signature<5, 1> = Signature::new(
    "SingleTrackDrift.step()",
    ["state", "omega_wf", "omega_wr", "accel", "delta"],
    ["interval"],
);

/// A drift batch's error as `ValueError`, a non-finite wheel speed named as the `step_batch`
/// argument (`omega_wf`, `omega_wr`), as the scalar `step` names it.
fn drift_batch_error(error: Error) -> PyErr {
    let error = match error {
        Error::Agent { index, source } => {
            let source = match *source {
                Error::NonFinite { field, value } => Error::NonFinite {
                    field: match field {
                        "omega_front" => "omega_wf",
                        "omega_rear" => "omega_wr",
                        other => other,
                    },
                    value,
                },
                other => other,
            };
            Error::Agent {
                index,
                source: Box::new(source),
            }
        }
        other => other,
    };
    value_error(&error)
}

model_class!(chassis PySingleTrackDrift {
    new(lf, lr, mass, mass_height; radius, T_sb, T_se, tire: tire_arg, I_z, I_yw, steer_range,
        speed_range, accel_range, interval, delta_t; backend = "rk4")
        -> SingleTrackDriftParams,
        text_signature = "(lf, lr, mass, mass_height, radius=0.344, T_sb=0.76, T_se=1, tire=None, I_z=1500, I_yw=1.7, steer_range=None, speed_range=None, accel_range=None, interval=100, delta_t=None, backend=\"rk4\")";
    /// `step_batch(x, y, heading, speed, yaw_rate, slip_angle, omega_wf, omega_wr, accel,
    /// steer, interval=None)`: steps every agent in place (float64 numpy arrays; `accel`,
    /// `steer` are read). Each agent's result is the one `step` gives it with these wheel
    /// speeds.
    step_batch(x, y, heading, speed, yaw_rate, slip_angle, omega_wf, omega_wr; accel, steer)
        -> DriftBatch::new, drift_batch_error;
    get {
        /// Wheel radius, m.
        radius: f64 = radius,
        /// Front share of the brake torque.
        T_sb: f64 = t_sb,
        /// Front share of the engine torque.
        T_se: f64 = t_se,
        /// Wheel moment of inertia, kg·m².
        I_yw: f64 = i_yw,
    }

    /// `step(state, omega_wf, omega_wr, accel, delta, interval=None) -> (State, omega_wf,
    /// omega_wr, accel, delta)`: the wheel speeds (rad/s) are given and returned as in the
    /// seed; pass None for both to use the state's (or rolling without slip).
    #[pyo3(signature = (*args, **kwargs), text_signature = "($self, state, omega_wf, omega_wr, accel, delta, interval=None)")]
    fn step(
        &self,
        args: &Bound<'_, PyTuple>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<(PyState, f64, f64, f64, f64)> {
        let ([state, omega_wf, omega_wr, accel, delta], [interval]) =
            DRIFT_STEP.bind(args, kwargs)?;
        let s = state::extract(&state, "state")?;
        let interval = args::interval(interval.as_ref())?;
        let (accel, delta) = (
            args::number(&accel, "accel")?,
            args::number(&delta, "delta")?,
        );
        let wheels = (
            args::opt_number(Some(&omega_wf), "omega_wf")?,
            args::opt_number(Some(&omega_wr), "omega_wr")?,
        );
        let step = match wheels {
            (Some(f), Some(r)) => self
                .model
                .step_with_wheels(&s, f, r, accel, delta, interval),
            (None, None) => self
                .model
                .step(&s, VehicleAction::new(accel, delta), interval)
                .map(|st| kinetics2d_single_track_drift::DriftStep {
                    state: st.state,
                    omega_front: st.state.omega_front.unwrap_or(0.0),
                    omega_rear: st.state.omega_rear.unwrap_or(0.0),
                    action: st.action,
                }),
            _ => {
                return Err(PyTypeError::new_err(
                    "omega_wf and omega_wr must both be numbers or both be None",
                ));
            }
        }
        .map_err(|e| value_error(&e))?;
        let (state, wf, wr, a, d) = step.into_tuple();
        Ok((PyState::new(state), wf, wr, a, d))
    }
});
