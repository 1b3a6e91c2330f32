//! [`Rotor`]: the sine and cosine of an angle carried through an integration step and advanced
//! by angle addition, so that the stages of a step need no argument reduction.

use crate::{SMALL_ANGLE_MAX, sin_cos, sin_cos_small};

/// `(sin θ, cos θ)` of an angle θ, advanced by small increments with the angle-addition
/// formulas instead of evaluating [`sin_cos`] of the new angle.
///
/// A model whose positions move along `(cos θ, sin θ)` evaluates them at every stage of every
/// sub-step; the stage angles differ from the sub-step's start by small increments `d` (a rate
/// times a fraction of the sub-step). [`Rotor::advanced_small`] turns `sin_cos(θ + d)` into
/// [`sin_cos_small`]`(d)` (no reduction) plus four products, which is about a third of the
/// work and vectorizes like the rest.
///
/// Accuracy: each advance is within about 2 ulp of the sine and cosine of the exact sum
/// `θ + d` (the rounding of the four products and two sums, and the ≤ 1 ulp of `sin_cos_small`).
/// An advance is not the sine of the rounded sum `fl(θ + d)` a stored angle would hold, so a
/// rotor carried over many sub-steps drifts from the stored angle by about an ulp per advance;
/// callers re-evaluate it with [`Rotor::new`] at fixed intervals.
///
/// ```
/// use kinetics2d_math::Rotor;
/// let r = Rotor::new(1.0).advanced_small(0.004);
/// assert!((r.sin - 1.004_f64.sin()).abs() < 4.0 * f64::EPSILON);
/// assert!((r.cos - 1.004_f64.cos()).abs() < 4.0 * f64::EPSILON);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotor {
    /// sin θ.
    pub sin: f64,
    /// cos θ.
    pub cos: f64,
}

impl Rotor {
    /// Advances between two exact evaluations ([`Rotor::new`]) of a carried rotor, as the
    /// single-track models use it: they re-evaluate it before sub-steps 16, 32, ... of every step
    /// ([`Rotor::resyncs`]), which bounds its drift from the stored angle to a few ulp.
    pub const RESYNC: usize = 16;

    /// Whether a rotor carried through the sub-steps of a step is re-evaluated before sub-step
    /// `i` (a multiple of [`Rotor::RESYNC`]; before sub-step 0 it is evaluated anyway).
    ///
    /// ```
    /// use kinetics2d_math::Rotor;
    /// assert!(Rotor::resyncs(16) && Rotor::resyncs(0) && !Rotor::resyncs(15));
    /// ```
    #[inline(always)]
    #[must_use]
    pub fn resyncs(i: usize) -> bool {
        i % Self::RESYNC == 0
    }

    /// The rotor of `angle` (rad): [`sin_cos`], with its full argument reduction.
    #[inline(always)]
    #[must_use]
    pub fn new(angle: f64) -> Self {
        let (sin, cos) = sin_cos(angle);
        Self { sin, cos }
    }

    /// Whether [`Rotor::advanced_small`] is valid for the increment `d`:
    /// |d| ≤ [`SMALL_ANGLE_MAX`] (false for NaN).
    #[inline(always)]
    #[must_use]
    pub fn fits(d: f64) -> bool {
        d.abs() <= SMALL_ANGLE_MAX
    }

    /// The rotor of θ + `d` for an increment |d| ≤ [`SMALL_ANGLE_MAX`] (check with
    /// [`Rotor::fits`]; beyond it the result is meaningless). Branch-free.
    #[inline(always)]
    #[must_use]
    pub fn advanced_small(self, d: f64) -> Self {
        let (sd, cd) = sin_cos_small(d);
        self.rotated(sd, cd)
    }

    /// The rotor of θ + α for `(sin α, cos α) = (sin_a, cos_a)`:
    /// `(sin θ cos α + cos θ sin α, cos θ cos α − sin θ sin α)`.
    #[inline(always)]
    #[must_use]
    pub fn rotated(self, sin_a: f64, cos_a: f64) -> Self {
        Self {
            sin: self.sin * cos_a + self.cos * sin_a,
            cos: self.cos * cos_a - self.sin * sin_a,
        }
    }
}
