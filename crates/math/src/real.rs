//! Lane-generic arithmetic: one formula text that runs on a single `f64`, on `N` independent
//! lanes ([`Lanes`]) or on two independent evaluations written side by side ([`Two`]).
//!
//! A formula written against [`Real`] is the same sequence of IEEE operations for every
//! implementation, lane by lane: `f64` calls the branching [`scalar`] kernels,
//! [`Lanes`] the branch-free kernels of the crate root in loops over its lanes (which LLVM
//! vectorizes), and [`Two`] applies every operation to both halves, so that two independent
//! chains of transcendental calls interleave in the instruction stream. The kernels are
//! bit-identical to each other, so every lane of a [`Lanes`] or [`Two`] evaluation gives exactly
//! the bits of the `f64` evaluation of that lane (`tests/real.rs` checks each operation).
//!
//! Branches of a formula are written as masks: [`Real::select`] takes both values,
//! [`Real::choose`] evaluates only the side a lane needs (a branch for `f64`; for lanes, one
//! side when every lane agrees, else both and a select).
//!
//! ```
//! use kinetics2d_math::{Lanes, Real};
//!
//! // One text: the Magic Formula's shape `C atan(B x − E (B x − atan(B x)))`.
//! fn shape<R: Real>(b: R, c: f64, e: f64, x: R) -> R {
//!     let bx = b * x;
//!     (bx - (bx - bx.atan()) * e).atan() * c
//! }
//! let x = Lanes([0.01, -0.2, 0.5, 3.0]);
//! let lanes = shape(Lanes::splat(10.0), 1.6, 0.4, x);
//! for i in 0..4 {
//!     assert_eq!(lanes.0[i].to_bits(), shape(10.0, 1.6, 0.4, x.0[i]).to_bits());
//! }
//! ```

use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::{SMALL_ANGLE_MAX, scalar};

/// A per-lane condition of a [`Real`] value (`bool` for `f64`).
pub trait Mask: Copy {
    /// Whether every lane is true.
    fn all(self) -> bool;
    /// Whether any lane is true.
    fn any(self) -> bool;
    /// Lane-wise and.
    #[must_use]
    fn and(self, other: Self) -> Self;
    /// Lane-wise or.
    #[must_use]
    fn or(self, other: Self) -> Self;
    /// Lane-wise not.
    #[must_use]
    fn not(self) -> Self;
}

/// A number or a set of independent lanes of numbers, with the arithmetic and the functions a
/// vehicle or tire formula needs. See the [module documentation](self).
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// The type of a per-lane condition.
    type Mask: Mask;

    /// Every lane `x`.
    fn splat(x: f64) -> Self;
    /// Arctangent (see [`crate::atan`](fn@crate::atan)).
    #[must_use]
    fn atan(self) -> Self;
    /// Sine (see [`crate::sin`]).
    #[must_use]
    fn sin(self) -> Self;
    /// Cosine (see [`crate::cos`]).
    #[must_use]
    fn cos(self) -> Self;
    /// Sine and cosine (see [`crate::sin_cos`]).
    fn sin_cos(self) -> (Self, Self);
    /// Hyperbolic tangent (see [`crate::tanh`]).
    #[must_use]
    fn tanh(self) -> Self;
    /// Square root (`f64::sqrt`, correctly rounded).
    #[must_use]
    fn sqrt(self) -> Self;
    /// Absolute value.
    #[must_use]
    fn abs(self) -> Self;
    /// `f64::max` per lane.
    #[must_use]
    fn max(self, other: Self) -> Self;
    /// `f64::min` per lane.
    #[must_use]
    fn min(self, other: Self) -> Self;
    /// `self < other` per lane.
    fn lt(self, other: Self) -> Self::Mask;
    /// `self <= other` per lane.
    fn le(self, other: Self) -> Self::Mask;
    /// `self > other` per lane.
    fn gt(self, other: Self) -> Self::Mask;
    /// `self >= other` per lane.
    fn ge(self, other: Self) -> Self::Mask;
    /// `a` where `mask` is true, `b` elsewhere.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;

    /// `a()` where `mask` is true, `b()` elsewhere, evaluating only what is needed: `f64`
    /// branches; lanes evaluate one side when every lane agrees, else both.
    #[inline(always)]
    fn choose(mask: Self::Mask, a: impl FnOnce() -> Self, b: impl FnOnce() -> Self) -> Self {
        if mask.all() {
            a()
        } else if !mask.any() {
            b()
        } else {
            Self::select(mask, a(), b())
        }
    }
}

/// A [`Real`] whose lanes are plain `f64` values that can be read and built one by one (to
/// call code that knows only `f64`, lane by lane).
pub trait LaneAccess: Real {
    /// The number of lanes.
    const LANES: usize;
    /// The value built lane by lane from `f(0), f(1), ...`.
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self;
    /// Lane `i` (`i < LANES`).
    fn lane(self, i: usize) -> f64;
    /// `K` values built lane by lane: `f(i)[k]` is lane `i` of value `k` (`f` is called once
    /// per lane, in order).
    fn gather<const K: usize>(f: impl FnMut(usize) -> [f64; K]) -> [Self; K];
}

/// The element-wise methods of a [`Real`] implementation, each `#[inline(always)]`:
/// `unary(x) { name => body }` writes `fn name(self) -> Self` with `x` the value,
/// `binary(a, b)` `fn name(self, other: Self) -> Self` and `compare(a, b)`
/// `fn name(self, other: Self) -> Self::Mask` with `a` and `b` the operands.
macro_rules! lanewise {
    (
        unary($x:ident) { $($unary:ident => $unary_body:expr),* $(,)? }
        binary($a:ident, $b:ident) { $($binary:ident => $binary_body:expr),* $(,)? }
        compare($ca:ident, $cb:ident) { $($compare:ident => $compare_body:expr),* $(,)? }
    ) => {
        $(
            #[inline(always)]
            fn $unary(self) -> Self {
                let $x = self;
                $unary_body
            }
        )*
        $(
            #[inline(always)]
            fn $binary(self, other: Self) -> Self {
                let ($a, $b) = (self, other);
                $binary_body
            }
        )*
        $(
            #[inline(always)]
            fn $compare(self, other: Self) -> Self::Mask {
                let ($ca, $cb) = (self, other);
                $compare_body
            }
        )*
    };
}

impl Mask for bool {
    #[inline(always)]
    fn all(self) -> bool {
        self
    }
    #[inline(always)]
    fn any(self) -> bool {
        self
    }
    #[inline(always)]
    fn and(self, other: Self) -> Self {
        self & other
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        self | other
    }
    #[inline(always)]
    fn not(self) -> Self {
        !self
    }
}

impl Real for f64 {
    type Mask = bool;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    lanewise! {
        unary(x) {
            atan => scalar::atan(x), sin => scalar::sin(x), cos => scalar::cos(x),
            tanh => crate::tanh(x), sqrt => f64::sqrt(x), abs => f64::abs(x)
        }
        binary(a, b) { max => f64::max(a, b), min => f64::min(a, b) }
        compare(a, b) { lt => a < b, le => a <= b, gt => a > b, ge => a >= b }
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        scalar::sin_cos(self)
    }
    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask { a } else { b }
    }
    #[inline(always)]
    fn choose(mask: bool, a: impl FnOnce() -> Self, b: impl FnOnce() -> Self) -> Self {
        if mask { a() } else { b() }
    }
}

impl LaneAccess for f64 {
    const LANES: usize = 1;
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        f(0)
    }
    #[inline(always)]
    fn lane(self, _i: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn gather<const K: usize>(mut f: impl FnMut(usize) -> [f64; K]) -> [Self; K] {
        f(0)
    }
}

/// `N` independent lanes, every operation applied lane by lane with the branch-free kernels
/// (loops that LLVM vectorizes). Where every lane of an `atan` or a `sin`/`cos` lies on the
/// kernel's short path (|x| < 7/16, |x| ≤ [`SMALL_ANGLE_MAX`]), only that path is evaluated:
/// the same bits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lanes<const N: usize>(pub [f64; N]);

/// The condition of [`Lanes`]: one `bool` per lane.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LaneMask<const N: usize>(pub [bool; N]);

impl<const N: usize> Default for Lanes<N> {
    fn default() -> Self {
        Self([0.0; N])
    }
}

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Self(core::array::from_fn(|i| f(self.0[i])))
    }
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Self(core::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f64, f64) -> bool) -> LaneMask<N> {
        LaneMask(core::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
    /// `small` on every lane where every lane is a small angle ([`small_angles`]), else
    /// `general` on every lane.
    #[inline(always)]
    fn trig(self, small: impl Fn(f64) -> f64, general: impl Fn(f64) -> f64) -> Self {
        if small_angles(&self.0) {
            self.map(small)
        } else {
            self.map(general)
        }
    }
}

impl<const N: usize> Mask for LaneMask<N> {
    #[inline(always)]
    fn all(self) -> bool {
        self.0.iter().fold(true, |a, &b| a & b)
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.0.iter().fold(false, |a, &b| a | b)
    }
    #[inline(always)]
    fn and(self, other: Self) -> Self {
        Self(core::array::from_fn(|i| self.0[i] & other.0[i]))
    }
    #[inline(always)]
    fn or(self, other: Self) -> Self {
        Self(core::array::from_fn(|i| self.0[i] | other.0[i]))
    }
    #[inline(always)]
    fn not(self) -> Self {
        Self(self.0.map(|b| !b))
    }
}

macro_rules! lane_ops {
    ($ty:ident, $($trait:ident $method:ident $op:tt),*) => {$(
        impl<const N: usize> $trait for $ty<N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
        impl<const N: usize> $trait<f64> for $ty<N> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: f64) -> Self {
                self.map(|a| a $op o)
            }
        }
    )*};
}
lane_ops!(Lanes, Add add +, Sub sub -, Mul mul *, Div div /);

impl<const N: usize> Neg for Lanes<N> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<const N: usize> Real for Lanes<N> {
    type Mask = LaneMask<N>;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        Self([x; N])
    }
    #[inline(always)]
    fn atan(self) -> Self {
        if self
            .0
            .iter()
            .fold(true, |ok, x| ok & (x.abs() < crate::atan::ATAN_SMALL))
        {
            self.map(crate::atan::atan_small)
        } else {
            self.map(crate::atan)
        }
    }
    #[inline(always)]
    fn sin(self) -> Self {
        self.trig(|x| crate::sin_cos_small(x).0, crate::sin)
    }
    #[inline(always)]
    fn cos(self) -> Self {
        self.trig(|x| crate::sin_cos_small(x).1, crate::cos)
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (mut s, mut c) = ([0.0; N], [0.0; N]);
        if small_angles(&self.0) {
            for i in 0..N {
                (s[i], c[i]) = crate::sin_cos_small(self.0[i]);
            }
        } else {
            for i in 0..N {
                (s[i], c[i]) = crate::sin_cos(self.0[i]);
            }
        }
        (Self(s), Self(c))
    }
    lanewise! {
        unary(x) { tanh => x.map(crate::tanh), sqrt => x.map(f64::sqrt), abs => x.map(f64::abs) }
        binary(a, b) { max => a.zip(b, f64::max), min => a.zip(b, f64::min) }
        compare(a, b) {
            lt => a.test(b, |a, b| a < b), le => a.test(b, |a, b| a <= b),
            gt => a.test(b, |a, b| a > b), ge => a.test(b, |a, b| a >= b)
        }
    }
    #[inline(always)]
    fn select(mask: LaneMask<N>, a: Self, b: Self) -> Self {
        Self(core::array::from_fn(|i| {
            if mask.0[i] { a.0[i] } else { b.0[i] }
        }))
    }
}

impl<const N: usize> LaneAccess for Lanes<N> {
    const LANES: usize = N;
    #[inline(always)]
    fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        Self(core::array::from_fn(f))
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn gather<const K: usize>(mut f: impl FnMut(usize) -> [f64; K]) -> [Self; K] {
        let mut out = [[0.0; N]; K];
        for i in 0..N {
            let r = f(i);
            for (o, v) in out.iter_mut().zip(r) {
                o[i] = v;
            }
        }
        out.map(Self)
    }
}

/// Whether every value is within [`SMALL_ANGLE_MAX`] (false if any is NaN).
#[inline(always)]
fn small_angles<const N: usize>(x: &[f64; N]) -> bool {
    x.iter()
        .fold(true, |ok, v| ok & (v.abs() <= SMALL_ANGLE_MAX))
}

/// Two independent evaluations side by side (a vehicle's front and rear axle): every operation
/// is applied to the first half, then to the second, so that the two chains interleave. Lanes
/// `0..R::LANES` are the first half's.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Two<T>(pub T, pub T);

impl<M: Mask> Mask for Two<M> {
    #[inline(always)]
    fn all(self) -> bool {
        self.0.all() & self.1.all()
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.0.any() | self.1.any()
    }
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        Two(self.0.and(o.0), self.1.and(o.1))
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        Two(self.0.or(o.0), self.1.or(o.1))
    }
    #[inline(always)]
    fn not(self) -> Self {
        Two(self.0.not(), self.1.not())
    }
}

macro_rules! two_ops {
    ($($trait:ident $method:ident),*) => {$(
        impl<R: Real> $trait for Two<R> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: Self) -> Self {
                Two(self.0.$method(o.0), self.1.$method(o.1))
            }
        }
        impl<R: Real> $trait<f64> for Two<R> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, o: f64) -> Self {
                Two(self.0.$method(o), self.1.$method(o))
            }
        }
    )*};
}
two_ops!(Add add, Sub sub, Mul mul, Div div);

impl<R: Real> Neg for Two<R> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        Two(-self.0, -self.1)
    }
}

impl<R: Real> Real for Two<R> {
    type Mask = Two<R::Mask>;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        Two(R::splat(x), R::splat(x))
    }
    lanewise! {
        unary(x) {
            atan => Two(x.0.atan(), x.1.atan()), sin => Two(x.0.sin(), x.1.sin()),
            cos => Two(x.0.cos(), x.1.cos()), tanh => Two(x.0.tanh(), x.1.tanh()),
            sqrt => Two(x.0.sqrt(), x.1.sqrt()), abs => Two(x.0.abs(), x.1.abs())
        }
        binary(a, b) { max => Two(a.0.max(b.0), a.1.max(b.1)), min => Two(a.0.min(b.0), a.1.min(b.1)) }
        compare(a, b) {
            lt => Two(a.0.lt(b.0), a.1.lt(b.1)), le => Two(a.0.le(b.0), a.1.le(b.1)),
            gt => Two(a.0.gt(b.0), a.1.gt(b.1)), ge => Two(a.0.ge(b.0), a.1.ge(b.1))
        }
    }
    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s0, c0) = self.0.sin_cos();
        let (s1, c1) = self.1.sin_cos();
        (Two(s0, s1), Two(c0, c1))
    }
    #[inline(always)]
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self {
        Two(R::select(mask.0, a.0, b.0), R::select(mask.1, a.1, b.1))
    }
    // `choose` is the provided one: both halves share the closures, which are evaluated once
    // for the pair (each side where any lane of either half needs it).
}

impl<R: LaneAccess> LaneAccess for Two<R> {
    const LANES: usize = 2 * R::LANES;
    #[inline(always)]
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        let a = R::from_fn(&mut f);
        let b = R::from_fn(|i| f(i + R::LANES));
        Two(a, b)
    }
    #[inline(always)]
    fn lane(self, i: usize) -> f64 {
        if i < R::LANES {
            self.0.lane(i)
        } else {
            self.1.lane(i - R::LANES)
        }
    }
    #[inline(always)]
    fn gather<const K: usize>(mut f: impl FnMut(usize) -> [f64; K]) -> [Self; K] {
        let a = R::gather(&mut f);
        let b = R::gather(|i| f(i + R::LANES));
        core::array::from_fn(|k| Two(a[k], b[k]))
    }
}
