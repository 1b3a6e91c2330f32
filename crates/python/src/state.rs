//! `kinetics2d.State`, and the conversions between a model's state and the Python objects a
//! caller passes and gets back ("type in, type out").
//!
//! - [`StateClass`] is the Python class `kinetics2d.State`: the fields tactics2d users read are
//!   properties (`frame, x, y, heading, vx, vy, speed, ax, ay, accel, yaw_rate, slip_angle`,
//!   plus `omega_front`, `omega_rear` of the drift model and the read-only `location`,
//!   `velocity`, `acceleration`).
//! - [`extract`] reads the state a caller passes: our `State` (one pointer comparison), a
//!   tactics2d `State` (its instance dictionary, read directly), or any object with tactics2d's
//!   attributes (duck-typed, `getattr`).
//! - [`PyState`] is the state a model's `step` returns. It converts to the kind of state the
//!   step was given: a `kinetics2d.State` for ours or a look-alike, a
//!   `tactics2d.participant.trajectory.State` for a tactics2d `State` (or a subclass), with every
//!   field tactics2d reads (`frame, x, y, heading, vx, vy, speed, ax, ay, accel, yaw_rate,
//!   slip_angle`; the drift model's wheel speeds as the extra attributes `omega_front`,
//!   `omega_rear`). [`extract`] notes the kind of its argument in a per-thread cell and
//!   [`PyState::new`] takes that note, so the model code needs no change: every `step` reads
//!   its input with [`extract`] before it builds its output with [`PyState::new`] (an output
//!   built without an input before it is ours).
//!
//! tactics2d is never imported by these conversions: its `State` class is looked up once in
//! `sys.modules` (a tactics2d `State` cannot exist before its module is imported) and cached;
//! `State.to_tactics2d()` imports tactics2d because the caller asks for it.

use std::cell::Cell;

use kinetics2d_state::{DVec2, State};
use pyo3::exceptions::{PyImportError, PyTypeError};
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyFloat, PyString, PyType};

use crate::args::{self, type_name};

/// The module that defines tactics2d's `State`.
const TACTICS2D_STATE_MODULE: &str = "tactics2d.participant.trajectory.state";

/// The kind of Python state a step returns.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Kind {
    /// A `kinetics2d.State`.
    Ours,
    /// A tactics2d `State`.
    Tactics2d,
}

thread_local! {
    /// The kind of the state [`extract`] read last on this thread.
    static LAST_INPUT: Cell<Kind> = const { Cell::new(Kind::Ours) };
}

/// Notes the kind of the state just read.
#[inline]
fn note(kind: Kind) {
    LAST_INPUT.with(|k| k.set(kind));
}

/// Takes the note of [`note`], leaving [`Kind::Ours`].
#[inline]
fn take_note() -> Kind {
    LAST_INPUT.with(|k| k.replace(Kind::Ours))
}

/// A state: frame (ms), position (m), heading (rad), velocity (m/s), speed (m/s, signed for the
/// single-track models), acceleration (m/s²), and the optional yaw rate (rad/s), slip angle
/// (rad) and wheel speeds (rad/s) of the dynamic models.
#[pyclass(name = "State", module = "kinetics2d", eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub struct StateClass {
    /// The Rust state.
    pub inner: State,
}

impl StateClass {
    /// Wraps a Rust state.
    pub fn new(inner: State) -> Self {
        Self { inner }
    }
}

/// The state a model's `step` returns: a `kinetics2d.State`, or a tactics2d `State` when the
/// step was given one (see the module documentation).
pub struct PyState {
    inner: State,
    kind: Kind,
}

impl PyState {
    /// The output state `inner`, of the kind of the input [`extract`] read last on this thread.
    #[inline]
    pub fn new(inner: State) -> Self {
        Self {
            inner,
            kind: take_note(),
        }
    }
}

impl<'py> IntoPyObject<'py> for PyState {
    type Target = PyAny;
    type Output = Bound<'py, PyAny>;
    type Error = PyErr;

    #[inline]
    fn into_pyobject(self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        match self.kind {
            Kind::Ours => Ok(Bound::new(py, StateClass::new(self.inner))?.into_any()),
            Kind::Tactics2d => to_tactics2d_state(py, &self.inner),
        }
    }
}

/// tactics2d's `State` class and what building and reading its instances needs, cached.
struct Tactics2d {
    /// `tactics2d.participant.trajectory.state.State`.
    class: Py<PyType>,
    /// `object.__new__`: an instance without running `State.__init__`.
    object_new: Py<PyAny>,
    /// The instance dictionary's keys, interned, in tactics2d's order.
    keys: Keys,
    /// A dictionary of those keys (the wheel speeds excluded) with the value `None`: a new
    /// instance's dictionary is updated from it in one call, then its values are replaced
    /// (no dictionary resize per key).
    template: Py<PyDict>,
}

/// The keys of a tactics2d `State`'s instance dictionary.
struct Keys {
    frame: Py<PyString>,
    x: Py<PyString>,
    y: Py<PyString>,
    heading: Py<PyString>,
    vx: Py<PyString>,
    vy: Py<PyString>,
    speed: Py<PyString>,
    ax: Py<PyString>,
    ay: Py<PyString>,
    accel: Py<PyString>,
    yaw_rate: Py<PyString>,
    slip_angle: Py<PyString>,
    cached: [Py<PyString>; 4],
    omega_front: Py<PyString>,
    omega_rear: Py<PyString>,
}

impl Keys {
    /// The keys tactics2d's `__init__` sets, in its order.
    fn fields(&self) -> [&Py<PyString>; 16] {
        let [c0, c1, c2, c3] = &self.cached;
        [
            &self.frame,
            &self.x,
            &self.y,
            &self.heading,
            &self.vx,
            &self.vy,
            &self.speed,
            &self.ax,
            &self.ay,
            &self.accel,
            &self.yaw_rate,
            &self.slip_angle,
            c0,
            c1,
            c2,
            c3,
        ]
    }

    fn new(py: Python<'_>) -> Self {
        let k = |name: &str| PyString::intern(py, name).unbind();
        Self {
            frame: k("frame"),
            x: k("x"),
            y: k("y"),
            heading: k("heading"),
            vx: k("vx"),
            vy: k("vy"),
            speed: k("_speed"),
            ax: k("ax"),
            ay: k("ay"),
            accel: k("_accel"),
            yaw_rate: k("yaw_rate"),
            slip_angle: k("slip_angle"),
            cached: [
                k("_cached_speed"),
                k("_cached_velocity"),
                k("_cached_accel"),
                k("_cached_acceleration"),
            ],
            omega_front: k("omega_front"),
            omega_rear: k("omega_rear"),
        }
    }
}

static TACTICS2D: PyOnceLock<Tactics2d> = PyOnceLock::new();

/// tactics2d's `State` class, if its module is imported (looked up in `sys.modules` until it
/// is found, then cached).
#[inline]
fn tactics2d(py: Python<'_>) -> Option<&'static Tactics2d> {
    if let Some(t) = TACTICS2D.get(py) {
        return Some(t);
    }
    lookup_tactics2d(py)
}

/// The `sys` module, for `sys.modules`.
static SYS: PyOnceLock<Py<PyModule>> = PyOnceLock::new();

/// Looks tactics2d's `State` up in `sys.modules` (a dictionary lookup: no import, and no
/// exception while tactics2d is not imported), caching it once found.
#[cold]
fn lookup_tactics2d(py: Python<'_>) -> Option<&'static Tactics2d> {
    let sys = SYS
        .get_or_try_init(py, || py.import("sys").map(Bound::unbind))
        .ok()?;
    let modules = sys.bind(py).getattr(intern!(py, "modules")).ok()?;
    let module = modules
        .cast::<PyDict>()
        .ok()?
        .get_item(TACTICS2D_STATE_MODULE)
        .ok()??;
    TACTICS2D
        .get_or_try_init(py, || -> PyResult<Tactics2d> {
            // A module still being imported may not define `State` yet: not cached then.
            let class = module
                .getattr(intern!(py, "State"))?
                .cast_into::<PyType>()?;
            let object_new = py
                .import(intern!(py, "builtins"))?
                .getattr(intern!(py, "object"))?
                .getattr(intern!(py, "__new__"))?;
            let keys = Keys::new(py);
            let template = PyDict::new(py);
            for key in keys.fields() {
                template.set_item(key.bind(py), py.None())?;
            }
            Ok(Tactics2d {
                class: class.unbind(),
                object_new: object_new.unbind(),
                keys,
                template: template.unbind(),
            })
        })
        .ok()
}

/// A float attribute value (`None` for a missing or `None` one).
#[inline]
fn opt_value(value: Option<Bound<'_, PyAny>>, what: &str, name: &str) -> PyResult<Option<f64>> {
    match value {
        None => Ok(None),
        Some(v) if v.is_none() => Ok(None),
        Some(v) => {
            if let Ok(f) = v.cast_exact::<PyFloat>() {
                return Ok(Some(f.value()));
            }
            number_value(&v, what, name).map(Some)
        }
    }
}

/// [`opt_value`] for anything but an exact float.
#[inline(never)]
fn number_value(v: &Bound<'_, PyAny>, what: &str, name: &str) -> PyResult<f64> {
    v.extract::<f64>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what}.{name} must be a number or None, got {}",
            type_name(v)
        ))
    })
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
    opt_value(obj.getattr(name).ok(), what, name)
}

/// The frame of a state, an integer (ms).
fn frame_value(frame: &Bound<'_, PyAny>, what: &str) -> PyResult<i64> {
    frame.extract::<i64>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{what}.frame must be an integer (ms), got {}",
            type_name(frame)
        ))
    })
}

/// The error for an object that is not a state.
fn not_a_state(obj: &Bound<'_, PyAny>, what: &str) -> PyErr {
    PyTypeError::new_err(format!(
        "{what} must be a kinetics2d.State or have a tactics2d State's attributes \
         (frame, x, y, heading, speed), got {}",
        type_name(obj)
    ))
}

/// The state passed as argument `what`: a `kinetics2d.State`, a tactics2d `State`, or any
/// object with tactics2d's `State` attributes (`frame`, `x`, `y`, `heading` and `speed` or
/// `vx`/`vy`; optionally `ax`, `ay`, `accel`, `yaw_rate`, `slip_angle`, `omega_front`,
/// `omega_rear`). Notes its kind for the [`PyState`] a step returns.
#[inline]
pub fn extract(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    // The common case first: our own `State` (one pointer comparison, a shared borrow).
    if let Ok(s) = obj.cast_exact::<StateClass>() {
        note(Kind::Ours);
        return Ok(s.borrow().inner);
    }
    extract_foreign(obj, what)
}

/// [`extract`] for anything but a `kinetics2d.State`: a tactics2d `State` or a look-alike.
#[inline(never)]
fn extract_foreign(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    if let Ok(s) = obj.cast::<StateClass>() {
        note(Kind::Ours);
        return Ok(s.borrow().inner);
    }
    let py = obj.py();
    if let Some(t) = tactics2d(py) {
        let class = t.class.bind(py);
        if obj.get_type().is(class) {
            let state = from_tactics2d_dict(t, obj, what)?;
            note(Kind::Tactics2d);
            return Ok(state);
        }
        if obj.is_instance(class)? {
            // A subclass may override the properties: read it attribute by attribute.
            let state = from_attributes(obj, what)?;
            note(Kind::Tactics2d);
            return Ok(state);
        }
    }
    let state = from_attributes(obj, what)?;
    note(Kind::Ours);
    Ok(state)
}

/// A tactics2d `State` read from its instance dictionary (no property is run: tactics2d keeps
/// the raw speed and acceleration in `_speed` and `_accel`; its `accel` property is a norm and
/// loses the sign).
fn from_tactics2d_dict(t: &Tactics2d, obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    let py = obj.py();
    let dict = obj.getattr(intern!(py, "__dict__"))?;
    let dict = dict.cast::<PyDict>().map_err(|_| not_a_state(obj, what))?;
    let k = &t.keys;
    let get = |key: &Py<PyString>| dict.get_item(key.bind(py));
    let frame = match get(&k.frame)? {
        Some(f) if !f.is_none() => frame_value(&f, what)?,
        _ => return Err(not_a_state(obj, what)),
    };
    let num = |key: &Py<PyString>, name: &str| opt_value(get(key)?, what, name);
    let mut s = build(
        frame,
        num(&k.x, "x")?.unwrap_or(0.0),
        num(&k.y, "y")?.unwrap_or(0.0),
        num(&k.heading, "heading")?.unwrap_or(0.0),
        num(&k.vx, "vx")?,
        num(&k.vy, "vy")?,
        num(&k.speed, "speed")?,
        num(&k.ax, "ax")?,
        num(&k.ay, "ay")?,
        num(&k.accel, "accel")?,
    );
    s.yaw_rate = num(&k.yaw_rate, "yaw_rate")?;
    s.slip_angle = num(&k.slip_angle, "slip_angle")?;
    s.omega_front = num(&k.omega_front, "omega_front")?;
    s.omega_rear = num(&k.omega_rear, "omega_rear")?;
    Ok(s)
}

/// A state read attribute by attribute (`getattr`): a look-alike or a subclass of tactics2d's.
fn from_attributes(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<State> {
    let frame = obj.getattr("frame").map_err(|_| not_a_state(obj, what))?;
    let frame = frame_value(&frame, what)?;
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

/// `state` as a tactics2d `State` (tactics2d must be imported): an instance made by
/// `object.__new__` whose dictionary is filled as tactics2d's `__init__` fills it (the same
/// keys in the same order, the caches empty), so that nothing of tactics2d's runs. The drift
/// model's wheel speeds, when set, are the extra attributes `omega_front` and `omega_rear`.
fn to_tactics2d_state<'py>(py: Python<'py>, state: &State) -> PyResult<Bound<'py, PyAny>> {
    let t = tactics2d(py).ok_or_else(|| {
        PyImportError::new_err("a tactics2d State was read, but tactics2d is no longer imported")
    })?;
    build_tactics2d(py, t, state)
}

fn build_tactics2d<'py>(py: Python<'py>, t: &Tactics2d, s: &State) -> PyResult<Bound<'py, PyAny>> {
    let obj = t.object_new.bind(py).call1((t.class.bind(py),))?;
    let dict = obj.getattr(intern!(py, "__dict__"))?;
    let dict = dict.cast::<PyDict>()?;
    // Every key in tactics2d's order with None (the caches stay None), then the values.
    dict.update(t.template.bind(py).as_mapping())?;
    let k = &t.keys;
    let set = |key: &Py<PyString>, value: f64| dict.set_item(key.bind(py), PyFloat::new(py, value));
    dict.set_item(k.frame.bind(py), s.frame)?;
    set(&k.x, s.position.x)?;
    set(&k.y, s.position.y)?;
    set(&k.heading, s.heading)?;
    set(&k.vx, s.velocity.x)?;
    set(&k.vy, s.velocity.y)?;
    set(&k.speed, s.speed)?;
    set(&k.ax, s.acceleration.x)?;
    set(&k.ay, s.acceleration.y)?;
    set(&k.accel, s.accel)?;
    if let Some(r) = s.yaw_rate {
        set(&k.yaw_rate, r)?;
    }
    if let Some(b) = s.slip_angle {
        set(&k.slip_angle, b)?;
    }
    if let Some(w) = s.omega_front {
        set(&k.omega_front, w)?;
    }
    if let Some(w) = s.omega_rear {
        set(&k.omega_rear, w)?;
    }
    Ok(obj)
}

/// `#[pymethods] impl StateClass`: the methods given, and per field `name / set_name: type =
/// path` of `fields` a getter (with the docs given) and a setter of `self.inner.path`.
macro_rules! state_methods {
    (
        fields { $($(#[$doc:meta])* $name:ident / $setter:ident: $ty:ty = $($path:ident).+,)* }
        $($methods:tt)*
    ) => {
        #[pymethods]
        impl StateClass {
            $($methods)*

            $(
                $(#[$doc])*
                #[getter]
                fn $name(&self) -> $ty {
                    self.inner.$($path).+
                }
                #[setter]
                fn $setter(&mut self, value: $ty) {
                    self.inner.$($path).+ = value;
                }
            )*
        }
    };
}

state_methods! {
    fields {
        /// Time stamp, ms.
        frame / set_frame: i64 = frame,
        /// x, m.
        x / set_x: f64 = position.x,
        /// y, m.
        y / set_y: f64 = position.y,
        /// Heading, rad (models report `[0, 2π)`).
        heading / set_heading: f64 = heading,
        /// Velocity x component, m/s.
        vx / set_vx: f64 = velocity.x,
        /// Velocity y component, m/s.
        vy / set_vy: f64 = velocity.y,
        /// Speed, m/s (signed for the single-track models).
        speed / set_speed: f64 = speed,
        /// Acceleration x component, m/s².
        ax / set_ax: f64 = acceleration.x,
        /// Acceleration y component, m/s².
        ay / set_ay: f64 = acceleration.y,
        /// Longitudinal acceleration of the last step, m/s² (signed; tactics2d reports its norm).
        accel / set_accel: f64 = accel,
        /// Yaw rate, rad/s, or None.
        yaw_rate / set_yaw_rate: Option<f64> = yaw_rate,
        /// Slip angle, rad, or None.
        slip_angle / set_slip_angle: Option<f64> = slip_angle,
        /// Front wheel speed, rad/s, or None (drift model).
        omega_front / set_omega_front: Option<f64> = omega_front,
        /// Rear wheel speed, rad/s, or None (drift model).
        omega_rear / set_omega_rear: Option<f64> = omega_rear,
    }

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

    /// This state as a `tactics2d.participant.trajectory.State` (imports tactics2d), with
    /// every field tactics2d reads (`vx`, `vy`, `speed`, `ax`, `ay`, the signed `accel` in
    /// `_accel`, `yaw_rate`, `slip_angle`; the drift model's wheel speeds as the extra
    /// attributes `omega_front`, `omega_rear` when set).
    fn to_tactics2d<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        if tactics2d(py).is_none() {
            py.import("tactics2d.participant.trajectory").map_err(|e| {
                PyImportError::new_err(format!("State.to_tactics2d needs tactics2d installed: {e}"))
            })?;
        }
        to_tactics2d_state(py, &self.inner)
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
