//! Argument binding for the per-call fast path of the `step` methods.
//!
//! Built for abi3-py39, PyO3 cannot use `CPython`'s vectorcall ("fastcall") convention (the
//! limited API has it from 3.10 on): a method receives its positional arguments as a tuple and
//! its keyword arguments as a dict. With named parameters PyO3 then walks that dict and, on the
//! 3.9 limited API, copies each keyword's name into a new `bytes` object to compare it, which
//! made `step(state, action, interval=100)` cost about twice `step(state, action)`. A method
//! declared `(*args, **kwargs)` instead receives the tuple and the dict as `CPython` built them,
//! and [`Signature::bind`] matches them to the parameters as `CPython` would: positionals first,
//! then keywords by name (a dict lookup of each remaining parameter's interned name), with
//! PyO3's error messages.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyString, PyTuple};

/// The parameters of a method: `R` required ones, then `O` optional ones (default `None`),
/// all positional-or-keyword.
pub struct Signature<const R: usize, const O: usize> {
    /// `Class.method()`, for messages.
    name: &'static str,
    required: [&'static str; R],
    optional: [&'static str; O],
    /// The parameter names as interned Python strings (required, then optional).
    interned: PyOnceLock<Vec<Py<PyString>>>,
}

/// The bound arguments: every required one, and the optional ones given (omitted: `None`).
pub type Args<'py, const R: usize, const O: usize> =
    ([Bound<'py, PyAny>; R], [Option<Bound<'py, PyAny>>; O]);

impl<const R: usize, const O: usize> Signature<R, O> {
    /// The signature of `name` (`"Class.method()"`) with these parameters.
    pub const fn new(
        name: &'static str,
        required: [&'static str; R],
        optional: [&'static str; O],
    ) -> Self {
        Self {
            name,
            required,
            optional,
            interned: PyOnceLock::new(),
        }
    }

    /// The `i`-th parameter's name.
    fn param(&self, i: usize) -> &'static str {
        if i < R {
            self.required[i]
        } else {
            self.optional[i - R]
        }
    }

    /// Matches `args` and `kwargs` to the parameters, or a `TypeError` as `CPython`'s (too many
    /// positional arguments, an unexpected or repeated keyword, a missing required argument).
    #[inline]
    pub fn bind<'py>(
        &self,
        args: &Bound<'py, PyTuple>,
        kwargs: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Args<'py, R, O>> {
        let mut required: [Option<Bound<'py, PyAny>>; R] = [const { None }; R];
        let mut optional: [Option<Bound<'py, PyAny>>; O] = [const { None }; O];
        let given = args.len();
        if given > R + O {
            return Err(self.too_many(given));
        }
        for i in 0..given {
            let arg = args.get_item(i)?;
            if i < R {
                required[i] = Some(arg);
            } else {
                optional[i - R] = Some(arg);
            }
        }
        if let Some(kwargs) = kwargs.filter(|k| !k.is_empty()) {
            if !self.lookup(kwargs, given, &mut required, &mut optional)? {
                self.keywords(kwargs, &mut required, &mut optional)?;
            }
        }
        if required.iter().any(Option::is_none) {
            return Err(self.missing(&required));
        }
        let py = args.py();
        // Every required slot is filled (checked above): the fallback is never taken.
        let required = required.map(|a| a.unwrap_or_else(|| py.None().into_bound(py)));
        Ok((required, optional))
    }

    /// The parameter names as interned strings.
    fn interned(&self, py: Python<'_>) -> &[Py<PyString>] {
        self.interned.get_or_init(py, || {
            (0..R + O)
                .map(|i| PyString::intern(py, self.param(i)).unbind())
                .collect()
        })
    }

    /// The common case of keywords: looks up each parameter after the `given` positional ones
    /// by its interned name (a hash lookup, no iteration of the dict). Returns false, with the
    /// slots it filled cleared again, when the dict holds other keys (unknown names, or names
    /// of parameters already given by position): [`Self::keywords`] then reports them.
    #[inline]
    fn lookup<'py>(
        &self,
        kwargs: &Bound<'py, PyDict>,
        given: usize,
        required: &mut [Option<Bound<'py, PyAny>>; R],
        optional: &mut [Option<Bound<'py, PyAny>>; O],
    ) -> PyResult<bool> {
        let interned = self.interned(kwargs.py());
        let mut found = 0;
        for (i, name) in interned.iter().enumerate().skip(given) {
            if let Some(value) = kwargs.get_item(name.bind(kwargs.py()))? {
                found += 1;
                if i < R {
                    required[i] = Some(value);
                } else {
                    optional[i - R] = Some(value);
                }
            }
        }
        if found == kwargs.len() {
            return Ok(true);
        }
        for i in given..R + O {
            if i < R {
                required[i] = None;
            } else {
                optional[i - R] = None;
            }
        }
        Ok(false)
    }

    /// Places the keyword arguments one by one, with `CPython`'s errors (out of line: the rare
    /// case).
    #[inline(never)]
    fn keywords<'py>(
        &self,
        kwargs: &Bound<'py, PyDict>,
        required: &mut [Option<Bound<'py, PyAny>>; R],
        optional: &mut [Option<Bound<'py, PyAny>>; O],
    ) -> PyResult<()> {
        let interned = self.interned(kwargs.py());
        for (key, value) in kwargs.iter() {
            let position = match interned.iter().position(|name| key.is(name)) {
                Some(i) => Some(i),
                None => self.position_by_value(&key)?,
            };
            let Some(i) = position else {
                return Err(PyTypeError::new_err(format!(
                    "{} got an unexpected keyword argument '{key}'",
                    self.name
                )));
            };
            let slot = if i < R {
                &mut required[i]
            } else {
                &mut optional[i - R]
            };
            if slot.replace(value).is_some() {
                return Err(PyTypeError::new_err(format!(
                    "{} got multiple values for argument '{}'",
                    self.name,
                    self.param(i)
                )));
            }
        }
        Ok(())
    }

    /// The parameter a keyword that is not an interned string names, if any.
    #[cold]
    fn position_by_value(&self, key: &Bound<'_, PyAny>) -> PyResult<Option<usize>> {
        for i in 0..R + O {
            if key.eq(self.param(i))? {
                return Ok(Some(i));
            }
        }
        Ok(None)
    }

    #[cold]
    fn too_many(&self, given: usize) -> PyErr {
        let was = if given == 1 { "was" } else { "were" };
        let takes = if O == 0 {
            format!("{R}")
        } else {
            format!("from {R} to {}", R + O)
        };
        PyTypeError::new_err(format!(
            "{} takes {takes} positional arguments but {given} {was} given",
            self.name
        ))
    }

    #[cold]
    fn missing(&self, required: &[Option<Bound<'_, PyAny>>; R]) -> PyErr {
        let names: Vec<String> = required
            .iter()
            .zip(self.required)
            .filter(|(a, _)| a.is_none())
            .map(|(_, n)| format!("'{n}'"))
            .collect();
        let list = match names.as_slice() {
            [one] => one.clone(),
            [a, b] => format!("{a} and {b}"),
            [init @ .., last] => format!("{}, and {last}", init.join(", ")),
            [] => String::new(),
        };
        let arguments = if names.len() == 1 {
            "argument"
        } else {
            "arguments"
        };
        PyTypeError::new_err(format!(
            "{} missing {} required positional {arguments}: {list}",
            self.name,
            names.len()
        ))
    }
}
