//! Verification from Python: the `noise` argument, `verify_batch` over numpy columns sorted by
//! track (the GIL released, tracks in parallel over rayon's threads with the `parallel`
//! feature), and the models' pickling (for multiprocessing, Ray, Dask and Spark workers).
//!
//! `verify_batch` returns one entry per input row, aligned with the input: the verdict of the
//! transition from the previous row of the same track into this row (a track's first row has
//! no transition: valid, `decided_by` and `check` -1, the numbers NaN). The codes are
//! `kinetics2d.DECISIONS` (0 reproduced, 1 outer bounds, 2 rejected) and `kinetics2d.CHECKS`
//! (`Check::ALL` order: 0 frame, 1 speed, 2 accel, ...).

use kinetics2d_state::{DVec2, State, Trajectory, VehicleAction};
use kinetics2d_verify::{Check, Decision, Noise, Track, Verifier, report_track_with};
use numpy::{PyArray1, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PySet, PyTuple};

use crate::args::{self, type_name};
use crate::batch::column;
use crate::params;

/// The `noise` argument: None (no noise), a dict with any of `position`, `heading`, `speed`,
/// `yaw_rate`, `slip_angle`, `wheel_speed`, or a sequence `(position, heading, speed)`.
pub fn noise_arg(obj: Option<&Bound<'_, PyAny>>) -> PyResult<Noise> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else {
        return Ok(Noise::NONE);
    };
    let noise = if obj.is_instance_of::<PyDict>() {
        let arg = params::Arg::from_py(obj, "noise")?;
        let params::Arg::Map(entries) = arg else {
            return Err(PyTypeError::new_err("noise must be a dict"));
        };
        params::build::<Noise>(
            entries
                .iter()
                .map(|(k, v)| (k.as_str(), Some(v.clone())))
                .collect(),
        )?
    } else if obj.is_instance_of::<PyTuple>() || obj.is_instance_of::<PyList>() {
        let items: Vec<Bound<'_, PyAny>> = obj.try_iter()?.collect::<PyResult<_>>()?;
        if items.len() != 3 {
            return Err(PyTypeError::new_err(format!(
                "noise must be (position, heading, speed) or a dict, got {} numbers",
                items.len()
            )));
        }
        Noise::new(
            args::number(&items[0], "noise.position")?,
            args::number(&items[1], "noise.heading")?,
            args::number(&items[2], "noise.speed")?,
        )
    } else {
        return Err(PyTypeError::new_err(format!(
            "noise must be None, a dict or (position, heading, speed), got {}",
            type_name(obj)
        )));
    };
    noise.validate().map_err(|e| args::value_error(&e))?;
    Ok(noise)
}

/// An action as the two numbers of `verify_batch`'s inferred columns.
pub trait InferredColumns: Copy {
    /// The columns' names.
    const NAMES: [&'static str; 2];
    /// The two numbers.
    fn pair(self) -> [f64; 2];
}

impl InferredColumns for DVec2 {
    const NAMES: [&'static str; 2] = ["inferred_ax", "inferred_ay"];
    fn pair(self) -> [f64; 2] {
        [self.x, self.y]
    }
}

impl InferredColumns for VehicleAction {
    const NAMES: [&'static str; 2] = ["inferred_accel", "inferred_steer"];
    fn pair(self) -> [f64; 2] {
        [self.accel, self.steer]
    }
}

/// The required columns of `verify_batch`.
#[derive(Clone, Copy)]
pub struct Required<'a, 'py> {
    /// The track of each row (any dtype).
    pub track_id: &'a Bound<'py, PyAny>,
    /// The frame of each row, ms (integers or whole floats).
    pub frame: &'a Bound<'py, PyAny>,
    /// Position x, m.
    pub x: &'a Bound<'py, PyAny>,
    /// Position y, m.
    pub y: &'a Bound<'py, PyAny>,
    /// Heading, rad.
    pub heading: &'a Bound<'py, PyAny>,
    /// Speed, m/s.
    pub speed: &'a Bound<'py, PyAny>,
}

/// The optional columns of `verify_batch`.
pub struct Optional<'a, 'py> {
    /// `(name, column)` of `vx, vy, accel, yaw_rate, slip_angle, omega_front, omega_rear`.
    pub columns: [(&'static str, Option<&'a Bound<'py, PyAny>>); 7],
}

/// One output row.
#[derive(Clone, Copy)]
struct Row {
    valid: bool,
    decided_by: i8,
    check: i8,
    value: f64,
    limit: f64,
    action: [f64; 2],
    residual: f64,
}

const FIRST: Row = Row {
    valid: true,
    decided_by: -1,
    check: -1,
    value: f64::NAN,
    limit: f64::NAN,
    action: [f64::NAN; 2],
    residual: f64::NAN,
};

/// The frames as whole milliseconds: an integer array, or a float array of whole numbers.
fn frames(py: Python<'_>, obj: &Bound<'_, PyAny>) -> PyResult<Vec<i64>> {
    let np = py.import("numpy")?;
    let a = np.call_method1("asarray", (obj,))?;
    let kind: String = a.getattr("dtype")?.getattr("kind")?.extract()?;
    match kind.as_str() {
        "i" | "u" => {
            let a = a.call_method1("astype", ("int64",))?;
            let a = a.cast::<PyArray1<i64>>().map_err(|_| {
                PyTypeError::new_err("frame must be a one-dimensional array of integers (ms)")
            })?;
            Ok(a.readonly().as_array().to_vec())
        }
        "f" => {
            let a = a.call_method1("astype", ("float64",))?;
            let a = a.cast::<PyArray1<f64>>().map_err(|_| {
                PyTypeError::new_err("frame must be a one-dimensional array of whole ms")
            })?;
            let values = a.readonly().as_array().to_vec();
            values
                .iter()
                .enumerate()
                .map(|(row, &v)| {
                    #[allow(clippy::cast_possible_truncation)]
                    if v.fract() == 0.0 && v.abs() < 9.0e18 {
                        Ok(v as i64)
                    } else {
                        Err(PyValueError::new_err(format!(
                            "frame: row {row}: {v} is not a whole number of milliseconds"
                        )))
                    }
                })
                .collect()
        }
        _ => Err(PyTypeError::new_err(format!(
            "frame must be an array of integer milliseconds, got dtype {}",
            a.getattr("dtype")?
        ))),
    }
}

/// The first row of each track: rows where `track_id` differs from the previous row's. Each
/// track must be one run of rows (sorted by track): a track that comes back is an error naming
/// the row where it does. Float ids must be finite.
fn track_starts(py: Python<'_>, track_id: &Bound<'_, PyAny>, n: usize) -> PyResult<Vec<usize>> {
    let np = py.import("numpy")?;
    let ids = np.call_method1("asarray", (track_id,))?;
    if ids.getattr("ndim")?.extract::<usize>()? != 1 || ids.len()? != n {
        return Err(PyValueError::new_err(format!(
            "track_id must be a one-dimensional array of length {n} (the length of x)"
        )));
    }
    if n == 0 {
        return Ok(Vec::new());
    }
    let kind: String = ids.getattr("dtype")?.getattr("kind")?.extract()?;
    if kind == "f" || kind == "c" {
        let finite = np.call_method1("isfinite", (&ids,))?;
        if !finite.call_method0("all")?.extract::<bool>()? {
            let row: usize = np
                .call_method1("argmin", (finite,))?
                .extract()
                .unwrap_or_default();
            return Err(PyValueError::new_err(format!(
                "track_id: row {row}: {} is not a finite id",
                ids.get_item(row)?.str()?
            )));
        }
    }
    let head = ids.get_item(pyo3::types::PySlice::new(py, 1, isize::MAX, 1))?;
    let tail = ids.get_item(pyo3::types::PySlice::new(py, 0, -1, 1))?;
    let changed = np
        .call_method1("not_equal", (head, tail))?
        .call_method1("astype", ("bool",))?;
    let changed = changed
        .cast::<PyArray1<bool>>()
        .map_err(|_| PyTypeError::new_err("track_id: cannot compare the ids"))?;
    let mut starts = vec![0];
    starts.extend(
        changed
            .readonly()
            .as_array()
            .iter()
            .enumerate()
            .filter(|(_, c)| **c)
            .map(|(i, _)| i + 1),
    );
    let first = ids.get_item(np.call_method1("asarray", (starts.clone(),))?)?;
    let distinct = np.call_method1("unique", (&first,))?.len()?;
    if distinct != starts.len() {
        // The first track that comes back, and the row where it does.
        let seen = PySet::empty(py)?;
        for (k, id) in first.call_method0("tolist")?.try_iter()?.enumerate() {
            let id = id?;
            if seen.contains(&id)? {
                return Err(PyValueError::new_err(format!(
                    "track_id: row {}: track {} comes back after other tracks (a track's rows \
                     must be consecutive: sort the rows by track, then frame)",
                    starts[k],
                    id.str()?
                )));
            }
            seen.add(id)?;
        }
    }
    Ok(starts)
}

/// `verify_batch` of a model: the verdict of every row's transition, as numpy arrays.
#[allow(clippy::too_many_lines)]
pub fn verify_batch<'py, M>(
    py: Python<'py>,
    model: &M,
    required: Required<'_, 'py>,
    optional: &Optional<'_, 'py>,
    noise: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>>
where
    M: Verifier + Sync,
    M::Action: InferredColumns + Send,
{
    let Required {
        track_id,
        frame,
        x,
        y,
        heading,
        speed,
    } = required;
    let noise = noise_arg(noise)?;
    let (x, y) = (column(x, "x")?, column(y, "y")?);
    let (h, v) = (column(heading, "heading")?, column(speed, "speed")?);
    let (xs, ys, hs, vs) = (x.as_slice()?, y.as_slice()?, h.as_slice()?, v.as_slice()?);
    let n = xs.len();
    let frames = frames(py, frame)?;
    let mut lengths = vec![
        ("x", n),
        ("y", ys.len()),
        ("heading", hs.len()),
        ("speed", vs.len()),
        ("frame", frames.len()),
    ];
    let mut extra = Vec::new();
    for (name, obj) in optional.columns {
        if let Some(obj) = obj.filter(|o| !o.is_none()) {
            let c = column(obj, name)?;
            lengths.push((name, c.len()));
            extra.push((name, c));
        }
    }
    crate::batch::check_lengths(&lengths)?;
    let get = |name: &str| {
        extra
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, c)| c.as_slice())
            .transpose()
    };
    let (vx, vy) = (get("vx")?, get("vy")?);
    if vx.is_some() != vy.is_some() {
        return Err(PyTypeError::new_err("vx and vy go together"));
    }
    let accel = get("accel")?;
    let yaw = get("yaw_rate")?;
    let slip = get("slip_angle")?;
    let front = get("omega_front")?;
    let rear = get("omega_rear")?;
    let starts = track_starts(py, track_id, n)?;
    let groups: Vec<(usize, usize)> = starts
        .iter()
        .enumerate()
        .map(|(k, &s)| (s, starts.get(k + 1).copied().unwrap_or(n)))
        .collect();
    let opt = |c: Option<&[f64]>, r: usize| c.map(|c| c[r]).filter(|v| !v.is_nan());
    let one = |&(start, end): &(usize, usize)| -> Result<Vec<Row>, (usize, String)> {
        let mut states: Vec<State> = Vec::with_capacity(end - start);
        for r in start..end {
            for (field, v) in [
                ("x", xs[r]),
                ("y", ys[r]),
                ("heading", hs[r]),
                ("speed", vs[r]),
            ] {
                kinetics2d_state::check_finite(field, v).map_err(|e| (r, e.to_string()))?;
            }
            let mut s = State::new(frames[r], xs[r], ys[r], hs[r], vs[r]);
            if let (Some(a), Some(b)) = (opt(vx, r), opt(vy, r)) {
                s.velocity = DVec2::new(a, b);
            }
            if let Some(a) = opt(accel, r) {
                s.accel = a;
                s.acceleration = DVec2::new(a * s.heading.cos(), a * s.heading.sin());
            }
            s.yaw_rate = opt(yaw, r);
            s.slip_angle = opt(slip, r);
            s.omega_front = opt(front, r);
            s.omega_rear = opt(rear, r);
            s.validate().map_err(|e| (r, e.to_string()))?;
            if let Some(last) = states.last() {
                if s.frame <= last.frame {
                    return Err((
                        r,
                        format!(
                            "frame {} does not increase over the previous row's frame {} (the \
                             rows of a track must be sorted by frame)",
                            s.frame, last.frame
                        ),
                    ));
                }
                if s.frame - last.frame > i64::from(u32::MAX) {
                    return Err((
                        r,
                        format!("frame {} is too far after the previous", s.frame),
                    ));
                }
            }
            states.push(s);
        }
        let trajectory = Trajectory::from_states(states).map_err(|e| (start, e.to_string()))?;
        let report = report_track_with(model, &Track::new((), trajectory), &noise)
            .map_err(|e| (start, e.to_string()))?;
        let mut rows = Vec::with_capacity(end - start);
        rows.push(FIRST);
        for t in &report.transitions {
            let violation = t.rejected_by();
            #[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
            rows.push(Row {
                valid: t.valid,
                decided_by: t.decided_by.code() as i8,
                check: violation.map_or(-1, |v| v.check.index() as i8),
                value: violation.map_or(f64::NAN, |v| v.value),
                limit: violation.map_or(f64::NAN, |v| v.limit),
                action: t.inferred.map_or([f64::NAN; 2], |i| i.action.pair()),
                residual: t.inferred.map_or(f64::NAN, |i| i.residual),
            });
        }
        Ok(rows)
    };
    let results: Vec<Result<Vec<Row>, (usize, String)>> = py.detach(|| {
        #[cfg(feature = "parallel")]
        {
            use rayon::prelude::*;
            groups.par_iter().map(one).collect()
        }
        #[cfg(not(feature = "parallel"))]
        {
            groups.iter().map(one).collect()
        }
    });
    let mut rows = Vec::with_capacity(n);
    for result in results {
        match result {
            Ok(r) => rows.extend(r),
            Err((row, message)) => {
                let id = track_id
                    .get_item(row)
                    .and_then(|i| i.str().map(|s| s.to_string()))
                    .unwrap_or_default();
                return Err(PyValueError::new_err(format!(
                    "row {row} (track {id}): {message}"
                )));
            }
        }
    }
    let out = PyDict::new(py);
    let col = |f: &dyn Fn(&Row) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
    out.set_item(
        "valid",
        PyArray1::from_vec(py, rows.iter().map(|r| r.valid).collect()),
    )?;
    out.set_item(
        "decided_by",
        PyArray1::from_vec(py, rows.iter().map(|r| r.decided_by).collect()),
    )?;
    out.set_item(
        "check",
        PyArray1::from_vec(py, rows.iter().map(|r| r.check).collect()),
    )?;
    out.set_item("value", PyArray1::from_vec(py, col(&|r| r.value)))?;
    out.set_item("limit", PyArray1::from_vec(py, col(&|r| r.limit)))?;
    let [a, b] = M::Action::NAMES;
    out.set_item(a, PyArray1::from_vec(py, col(&|r| r.action[0])))?;
    out.set_item(b, PyArray1::from_vec(py, col(&|r| r.action[1])))?;
    out.set_item("residual", PyArray1::from_vec(py, col(&|r| r.residual)))?;
    Ok(out)
}

/// The names of the decision codes, in code order.
pub fn decisions() -> Vec<&'static str> {
    [
        Decision::Reproduced,
        Decision::OuterBounds,
        Decision::Rejected,
    ]
    .iter()
    .map(|d| d.name())
    .collect()
}

/// The names of the check codes, in code order.
pub fn checks() -> Vec<&'static str> {
    Check::ALL.iter().map(|c| c.name()).collect()
}
