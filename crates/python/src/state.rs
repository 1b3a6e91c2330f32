//! `kinetics2d.State`: one sample of a traffic participant, shaped like tactics2d's `State`.
//!
//! The fields tactics2d users read are properties (`frame, x, y, heading, vx, vy, speed, ax,
//! ay, accel, yaw_rate, slip_angle`, plus `omega_front`, `omega_rear` of the drift model and
//! the read-only `location`, `velocity`, `acceleration`). Any object with tactics2d's
//! attributes is accepted where a state is expected ([`extract`]), so a tactics2d `State` can
//! be passed to a kinetics2d model as is; `State.to_tactics2d()` imports tactics2d only when
//! called.

use kinetics2d_state::{DVec2, State};
use pyo3::exceptions::{PyImportError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::args::{self, type_name};

/// A state: frame (ms), position (m), heading (rad), velocity (m/s), speed (m/s, signed for the
/// single-track models), acceleration (m/s²), and the optional yaw rate (rad/s), slip angle
/// (rad) and wheel speeds (rad/s) of the dynamic models.
#[pyclass(name = "State", module = "kinetics2d", eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub struct PyState {
    /// The Rust state.
    pub inner: State,
}

impl PyState {
    /// Wraps a Rust state.
    pub fn new(inner: State) -> Self {
        Self { inner }
    }
}

/// Builds a state from tactics2d's constructor arguments.
#[allow(clippy::too_many_arguments)]
fn build(
    frame: i64,
    x: f64,
    y: f64,
    heading: f64,
    vx: Option<f64>,
    vy: Option<f64>,
    speed: Option<f64>,
    ax: Option<f64>,
    ay: Option<f64>,
    accel: Option<f64>,
) -> State {
    let mut s = State::new(frame, x, y, heading, speed.unwrap_or(0.0));
    if let (Some(vx), Some(vy)) = (vx, vy) {
        s.velocity = DVec2::new(vx, vy);
        s.speed = speed.unwrap_or_else(|| s.velocity.length());
    }
    match (ax, ay, accel) {
        (Some(ax), Some(ay), accel) => {
            s.acceleration = DVec2::new(ax, ay);
            s.accel = accel.unwrap_or_else(|| s.acceleration.length());
        }
        (_, _, Some(accel)) => {
            s.accel = accel;
            s.acceleration = DVec2::new(accel * heading.cos(), accel * heading.sin());
        }
        _ => {}
    }
    s
}

/// An optional float attribute of a duck-typed state (`None` when missing or `None`).
fn opt_attr(obj: &Bound<'_, PyAny>, name: &str, what: &str) -> PyResult<Option<f64>> {
    match obj.getattr(name) {
        Ok(v) if v.is_none() => Ok(None),
        Ok(v) => v.extract::<f64>().map(Some).map_err(|_| {
            PyTypeError::new_err(format!(
                "{what}.{name} must be a number or None, got {}",
                type_name(&v)
            ))
        }),
        Err(_) => Ok(None),
    }
}

/// The state passed as argument `what`: a `kinetics2d.State`, or any object with tactics2d's
/// `State` attributes (`frame`, `x`, `y`, `heading` and `speed` or `vx`/`vy`; optionally
/// `ax`, `ay`, `accel`, `yaw_rate`, `slip_angle`, `omega_front`, `omega_rear`).
#[inline]
pub fn extract(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    // The common case first: our own `State` (one pointer comparison, a shared borrow).
    if let Ok(s) = obj.cast_exact::<PyState>() {
        return Ok(s.borrow().inner);
    }
    extract_foreign(obj, what)
}

/// [`extract`] for anything but a `kinetics2d.State`: a tactics2d `State` or a look-alike.
#[inline(never)]
fn extract_foreign(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    if let Ok(s) = obj.cast::<PyState>() {
        return Ok(s.borrow().inner);
    }
    let frame = obj.getattr("frame").map_err(|_| {
        PyTypeError::new_err(format!(
            "{what} must be a kinetics2d.State or have a tactics2d State's attributes \
             (frame, x, y, heading, speed), got {}",
            type_name(obj)
        ))
    })?;
    let frame = frame.extract::<i64>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what}.frame must be an integer (ms), got {}",
            type_name(&frame)
        ))
    })?;
    let num = |name: &str| opt_attr(obj, name, what);
    // tactics2d keeps the raw speed and acceleration in `_speed` and `_accel`; its `accel`
    // property is a norm and loses the sign.
    let speed = match num("_speed")? {
        Some(v) => Some(v),
        None if obj.hasattr("_speed")? => None,
        None => num("speed")?,
    };
    let accel = match num("_accel")? {
        Some(v) => Some(v),
        None if obj.hasattr("_accel")? => None,
        None => num("accel")?,
    };
    let mut s = build(
        frame,
        num("x")?.unwrap_or(0.0),
        num("y")?.unwrap_or(0.0),
        num("heading")?.unwrap_or(0.0),
        num("vx")?,
        num("vy")?,
        speed,
        num("ax")?,
        num("ay")?,
        accel,
    );
    s.yaw_rate = num("yaw_rate")?;
    s.slip_angle = num("slip_angle")?;
    s.omega_front = num("omega_front")?;
    s.omega_rear = num("omega_rear")?;
    Ok(s)
}

#[pymethods]
impl PyState {
    /// `State(frame=0, x=0, y=0, heading=0, vx=None, vy=None, speed=None, ax=None, ay=None,
    /// accel=None, yaw_rate=None, slip_angle=None, omega_front=None, omega_rear=None)`, as
    /// tactics2d's `State` (plus the drift model's wheel speeds). Without `vx`/`vy` the velocity
    /// is `speed` along the heading; without `speed` it is the norm of `(vx, vy)`.
    #[new]
    #[pyo3(signature = (frame=None, x=None, y=None, heading=None, vx=None, vy=None, speed=None,
                        ax=None, ay=None, accel=None, yaw_rate=None, slip_angle=None,
                        omega_front=None, omega_rear=None),
           text_signature = "(frame=0, x=0, y=0, heading=0, vx=None, vy=None, speed=None, ax=None, ay=None, accel=None, yaw_rate=None, slip_angle=None, omega_front=None, omega_rear=None)")]
    fn py_new(
        frame: Option<&Bound<'_, PyAny>>,
        x: Option<&Bound<'_, PyAny>>,
        y: Option<&Bound<'_, PyAny>>,
        heading: Option<&Bound<'_, PyAny>>,
        vx: Option<&Bound<'_, PyAny>>,
        vy: Option<&Bound<'_, PyAny>>,
        speed: Option<&Bound<'_, PyAny>>,
        ax: Option<&Bound<'_, PyAny>>,
        ay: Option<&Bound<'_, PyAny>>,
        accel: Option<&Bound<'_, PyAny>>,
        yaw_rate: Option<&Bound<'_, PyAny>>,
        slip_angle: Option<&Bound<'_, PyAny>>,
        omega_front: Option<&Bound<'_, PyAny>>,
        omega_rear: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let frame = match frame.filter(|f| !f.is_none()) {
            Some(f) => args::integer(f, "frame")?,
            None => 0,
        };
        let mut s = build(
            frame,
            args::number_or(x, "x", 0.0)?,
            args::number_or(y, "y", 0.0)?,
            args::number_or(heading, "heading", 0.0)?,
            args::opt_number(vx, "vx")?,
            args::opt_number(vy, "vy")?,
            args::opt_number(speed, "speed")?,
            args::opt_number(ax, "ax")?,
            args::opt_number(ay, "ay")?,
            args::opt_number(accel, "accel")?,
        );
        s.yaw_rate = args::opt_number(yaw_rate, "yaw_rate")?;
        s.slip_angle = args::opt_number(slip_angle, "slip_angle")?;
        s.omega_front = args::opt_number(omega_front, "omega_front")?;
        s.omega_rear = args::opt_number(omega_rear, "omega_rear")?;
        Ok(Self::new(s))
    }

    /// A kinetics2d `State` from a tactics2d `State` (or any object with its attributes).
    #[staticmethod]
    fn from_tactics2d(state: &Bound<'_, PyAny>) -> PyResult<Self> {
        extract(state, "state").map(Self::new)
    }

    /// This state as a `tactics2d.participant.trajectory.State` (requires tactics2d).
    fn to_tactics2d<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let module = py.import("tactics2d.participant.trajectory").map_err(|e| {
            PyImportError::new_err(format!("State.to_tactics2d needs tactics2d installed: {e}"))
        })?;
        let s = &self.inner;
        let kwargs = PyDict::new(py);
        kwargs.set_item("frame", s.frame)?;
        kwargs.set_item("x", s.position.x)?;
        kwargs.set_item("y", s.position.y)?;
        kwargs.set_item("heading", s.heading)?;
        kwargs.set_item("vx", s.velocity.x)?;
        kwargs.set_item("vy", s.velocity.y)?;
        kwargs.set_item("speed", s.speed)?;
        kwargs.set_item("ax", s.acceleration.x)?;
        kwargs.set_item("ay", s.acceleration.y)?;
        kwargs.set_item("accel", s.accel)?;
        let out = module.getattr("State")?.call((), Some(&kwargs))?;
        // tactics2d 0.1.9 has yaw_rate and slip_angle; older versions lack them.
        for (name, value) in [("yaw_rate", s.yaw_rate), ("slip_angle", s.slip_angle)] {
            if let Some(v) = value {
                out.setattr(name, v)?;
            }
        }
        Ok(out)
    }

    /// Time stamp, ms.
    #[getter]
    fn frame(&self) -> i64 {
        self.inner.frame
    }
    #[setter]
    fn set_frame(&mut self, value: i64) {
        self.inner.frame = value;
    }
    /// x, m.
    #[getter]
    fn x(&self) -> f64 {
        self.inner.position.x
    }
    #[setter]
    fn set_x(&mut self, value: f64) {
        self.inner.position.x = value;
    }
    /// y, m.
    #[getter]
    fn y(&self) -> f64 {
        self.inner.position.y
    }
    #[setter]
    fn set_y(&mut self, value: f64) {
        self.inner.position.y = value;
    }
    /// Heading, rad (models report `[0, 2π)`).
    #[getter]
    fn heading(&self) -> f64 {
        self.inner.heading
    }
    #[setter]
    fn set_heading(&mut self, value: f64) {
        self.inner.heading = value;
    }
    /// Velocity x component, m/s.
    #[getter]
    fn vx(&self) -> f64 {
        self.inner.velocity.x
    }
    #[setter]
    fn set_vx(&mut self, value: f64) {
        self.inner.velocity.x = value;
    }
    /// Velocity y component, m/s.
    #[getter]
    fn vy(&self) -> f64 {
        self.inner.velocity.y
    }
    #[setter]
    fn set_vy(&mut self, value: f64) {
        self.inner.velocity.y = value;
    }
    /// Speed, m/s (signed for the single-track models).
    #[getter]
    fn speed(&self) -> f64 {
        self.inner.speed
    }
    #[setter]
    fn set_speed(&mut self, value: f64) {
        self.inner.speed = value;
    }
    /// Acceleration x component, m/s².
    #[getter]
    fn ax(&self) -> f64 {
        self.inner.acceleration.x
    }
    #[setter]
    fn set_ax(&mut self, value: f64) {
        self.inner.acceleration.x = value;
    }
    /// Acceleration y component, m/s².
    #[getter]
    fn ay(&self) -> f64 {
        self.inner.acceleration.y
    }
    #[setter]
    fn set_ay(&mut self, value: f64) {
        self.inner.acceleration.y = value;
    }
    /// Longitudinal acceleration of the last step, m/s² (signed; tactics2d reports its norm).
    #[getter]
    fn accel(&self) -> f64 {
        self.inner.accel
    }
    #[setter]
    fn set_accel(&mut self, value: f64) {
        self.inner.accel = value;
    }
    /// Yaw rate, rad/s, or None.
    #[getter]
    fn yaw_rate(&self) -> Option<f64> {
        self.inner.yaw_rate
    }
    #[setter]
    fn set_yaw_rate(&mut self, value: Option<f64>) {
        self.inner.yaw_rate = value;
    }
    /// Slip angle, rad, or None.
    #[getter]
    fn slip_angle(&self) -> Option<f64> {
        self.inner.slip_angle
    }
    #[setter]
    fn set_slip_angle(&mut self, value: Option<f64>) {
        self.inner.slip_angle = value;
    }
    /// Front wheel speed, rad/s, or None (drift model).
    #[getter]
    fn omega_front(&self) -> Option<f64> {
        self.inner.omega_front
    }
    #[setter]
    fn set_omega_front(&mut self, value: Option<f64>) {
        self.inner.omega_front = value;
    }
    /// Rear wheel speed, rad/s, or None (drift model).
    #[getter]
    fn omega_rear(&self) -> Option<f64> {
        self.inner.omega_rear
    }
    #[setter]
    fn set_omega_rear(&mut self, value: Option<f64>) {
        self.inner.omega_rear = value;
    }
    /// `(x, y)`, m.
    #[getter]
    fn location(&self) -> (f64, f64) {
        (self.inner.position.x, self.inner.position.y)
    }
    /// `(vx, vy)`, m/s.
    #[getter]
    fn velocity(&self) -> (f64, f64) {
        (self.inner.velocity.x, self.inner.velocity.y)
    }
    /// `(ax, ay)`, m/s².
    #[getter]
    fn acceleration(&self) -> (f64, f64) {
        (self.inner.acceleration.x, self.inner.acceleration.y)
    }

    fn __repr__(&self) -> String {
        let s = &self.inner;
        let opt = |v: Option<f64>| v.map_or_else(|| "None".to_owned(), |v| format!("{v:?}"));
        format!(
            "State(frame={}, x={:?}, y={:?}, heading={:?}, vx={:?}, vy={:?}, speed={:?}, \
             accel={:?}, yaw_rate={}, slip_angle={}, omega_front={}, omega_rear={})",
            s.frame,
            s.position.x,
            s.position.y,
            s.heading,
            s.velocity.x,
            s.velocity.y,
            s.speed,
            s.accel,
            opt(s.yaw_rate),
            opt(s.slip_angle),
            opt(s.omega_front),
            opt(s.omega_rear)
        )
    }

    fn __copy__(&self) -> Self {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Self {
        self.clone()
    }
}
