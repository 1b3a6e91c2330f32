//! Slice versions of every function: plain loops that LLVM vectorizes, element-wise
//! bit-identical to the scalar calls.

use crate::{atan, atan2, cos, expm1, sin, sin_cos, tan, tanh};

// The scalar functions are `#[inline]`; the loops below rely on LLVM inlining them, which the
// assembly check in docs/math.md confirms.

/// Applies `f` to every element of `x`, writing `out`; the loop the `*_slice` functions share.
#[inline(always)]
fn map(x: &[f64], out: &mut [f64], f: impl Fn(f64) -> f64) {
    assert_eq!(
        x.len(),
        out.len(),
        "input and output slices differ in length"
    );
    for (o, &v) in out.iter_mut().zip(x) {
        *o = f(v);
    }
}

/// `s[i] = sin(x[i])` and `c[i] = cos(x[i])`, vectorized; the same bits as [`sin_cos`].
///
/// # Panics
///
/// If the three slices do not have the same length.
///
/// ```
/// let x = [0.1, 0.2, 0.3];
/// let (mut s, mut c) = ([0.0; 3], [0.0; 3]);
/// kinetics2d_math::sin_cos_slice(&x, &mut s, &mut c);
/// assert_eq!((s[2], c[2]), kinetics2d_math::sin_cos(0.3));
/// ```
pub fn sin_cos_slice(x: &[f64], s: &mut [f64], c: &mut [f64]) {
    assert!(
        x.len() == s.len() && x.len() == c.len(),
        "input and output slices differ in length"
    );
    for ((si, ci), &v) in s.iter_mut().zip(c.iter_mut()).zip(x) {
        (*si, *ci) = sin_cos(v);
    }
}

/// `out[i] = sin(x[i])`, vectorized; the same bits as [`sin`].
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn sin_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, sin);
}

/// `out[i] = cos(x[i])`, vectorized; the same bits as [`cos`].
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn cos_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, cos);
}

/// `out[i] = tan(x[i])`, vectorized; the same bits as [`tan`].
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn tan_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, tan);
}

/// `out[i] = atan(x[i])`, vectorized; the same bits as [`atan`](fn@atan).
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn atan_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, atan);
}

/// `out[i] = atan2(y[i], x[i])`, vectorized; the same bits as [`atan2`].
///
/// # Panics
///
/// If the three slices do not have the same length.
pub fn atan2_slice(y: &[f64], x: &[f64], out: &mut [f64]) {
    assert!(
        y.len() == x.len() && y.len() == out.len(),
        "input and output slices differ in length"
    );
    for ((o, &yv), &xv) in out.iter_mut().zip(y).zip(x) {
        *o = atan2(yv, xv);
    }
}

/// `out[i] = tanh(x[i])`, vectorized; the same bits as [`tanh`].
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn tanh_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, tanh);
}

/// `out[i] = expm1(x[i])`, vectorized; the same bits as [`expm1`].
///
/// # Panics
///
/// If `x` and `out` differ in length.
pub fn expm1_slice(x: &[f64], out: &mut [f64]) {
    map(x, out, expm1);
}
