//! Forward-mode dual numbers: a value and its derivative with respect to one input, carried
//! through every operation of a formula written against [`Real`]. The Magic Formula's slip
//! slopes (`∂F/∂s`) are its own text evaluated on [`Dual`] numbers, in the same pass as the
//! forces.

use core::ops::{Add, Div, Mul, Neg, Sub};

use kinetics2d_math::Real;

/// `v + d ε` with `ε² = 0`: a value `v` and its derivative `d` (lanes of any [`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Dual<R> {
    /// The value.
    pub v: R,
    /// The derivative.
    pub d: R,
}

impl<R: Real> Dual<R> {
    /// A quantity that does not depend on the input (derivative 0).
    #[inline(always)]
    pub fn constant(v: R) -> Self {
        Self {
            v,
            d: R::splat(0.0),
        }
    }

    /// The input itself (derivative 1).
    #[inline(always)]
    pub fn variable(v: R) -> Self {
        Self {
            v,
            d: R::splat(1.0),
        }
    }
}

/// The operators whose value and derivative are one operation each, given as
/// `|x, o| (value, derivative)` of the left operand `x` and the right one `o`.
macro_rules! linear_op {
    ($Op:ident<$Rhs:ty>, $op:ident, |$x:ident, $o:ident| ($v:expr, $d:expr)) => {
        impl<R: Real> $Op<$Rhs> for Dual<R> {
            type Output = Self;
            #[inline(always)]
            fn $op(self, $o: $Rhs) -> Self {
                let $x = self;
                Self { v: $v, d: $d }
            }
        }
    };
}

linear_op!(Add<Dual<R>>, add, |x, o| (x.v + o.v, x.d + o.d));
linear_op!(Sub<Dual<R>>, sub, |x, o| (x.v - o.v, x.d - o.d));
// A constant shifts the value alone and scales both.
linear_op!(Add<f64>, add, |x, o| (x.v + o, x.d));
linear_op!(Sub<f64>, sub, |x, o| (x.v - o, x.d));
linear_op!(Mul<f64>, mul, |x, o| (x.v * o, x.d * o));
linear_op!(Div<f64>, div, |x, o| (x.v / o, x.d / o));

impl<R: Real> Mul for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Self {
            v: self.v * o.v,
            d: self.d * o.v + self.v * o.d,
        }
    }
}

impl<R: Real> Div for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn div(self, o: Self) -> Self {
        let q = self.v / o.v;
        Self {
            v: q,
            d: (self.d - q * o.d) / o.v,
        }
    }
}

impl<R: Real> Neg for Dual<R> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Self {
            v: -self.v,
            d: -self.d,
        }
    }
}

/// The comparisons of [`Real`], by value (the derivatives do not take part).
macro_rules! by_value {
    ($($cmp:ident),+) => {
        $(
            #[inline(always)]
            fn $cmp(self, o: Self) -> R::Mask {
                self.v.$cmp(o.v)
            }
        )+
    };
}

impl<R: Real> Real for Dual<R> {
    type Mask = R::Mask;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self::constant(R::splat(x))
    }
    #[inline(always)]
    fn atan(self) -> Self {
        Self {
            v: self.v.atan(),
            d: self.d / (self.v * self.v + 1.0),
        }
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.sin_cos().0
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.sin_cos().1
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.v.sin_cos();
        (
            Self {
                v: s,
                d: c * self.d,
            },
            Self {
                v: c,
                d: -(s * self.d),
            },
        )
    }
    #[inline(always)]
    fn tanh(self) -> Self {
        let t = self.v.tanh();
        Self {
            v: t,
            d: self.d * (R::splat(1.0) - t * t),
        }
    }
    /// The derivative is infinite or NaN at 0.
    #[inline(always)]
    fn sqrt(self) -> Self {
        let r = self.v.sqrt();
        Self {
            v: r,
            d: self.d / (r * 2.0),
        }
    }
    #[inline(always)]
    fn abs(self) -> Self {
        Self::select(self.v.lt(R::splat(0.0)), -self, self)
    }
    /// The larger by value (the first for NaN or equal values).
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Self::select(o.v.gt(self.v), o, self)
    }
    /// The smaller by value (the first for NaN or equal values).
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Self::select(o.v.lt(self.v), o, self)
    }
    by_value!(lt, le, gt, ge);
    #[inline(always)]
    fn select(mask: R::Mask, a: Self, b: Self) -> Self {
        Self {
            v: R::select(mask, a.v, b.v),
            d: R::select(mask, a.d, b.d),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_of_the_functions() {
        let f = |x: Dual<f64>| (x * x * 3.0 + x.atan() * x.sin() + x.cos() / (x + 2.0)).sqrt();
        let g = |x: f64| (3.0 * x * x + x.atan() * x.sin() + x.cos() / (x + 2.0)).sqrt();
        for x in [0.3, 1.1, -0.7, 4.0] {
            let d = f(Dual::variable(x));
            let h = 1e-6;
            let fd = (g(x + h) - g(x - h)) / (2.0 * h);
            assert!((d.v - g(x)).abs() < 1e-14, "{x}");
            assert!(
                (d.d - fd).abs() < 1e-8 * fd.abs().max(1.0),
                "{x}: {} {fd}",
                d.d
            );
        }
        let t = Dual::variable(0.4).tanh();
        assert!((t.d - (1.0 - 0.4f64.tanh().powi(2))).abs() < 1e-15);
        assert_eq!(Dual::constant(2.0).atan().d, 0.0);
    }
}
