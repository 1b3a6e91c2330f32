//! Explicit one-step integrators of an autonomous ODE `x' = f(x)` over a fixed-size array.

/// One explicit step of length `h` of `x' = f(x)`.
///
/// Models write their right-hand side once as a closure over `[f64; N]` and are generic over
/// the integrator, so swapping the backend is a type parameter (or a backend enum such as
/// [`crate::SingleTrackBackend`], matched once per step, at run time).
pub trait Integrator: Copy + Default + core::fmt::Debug + Send + Sync + 'static {
    /// The integrator's name, as the backend enums spell it (`"euler"`, `"rk4"`).
    const NAME: &'static str;
    /// The order of accuracy: the global error falls as `h^ORDER`.
    const ORDER: u32;

    /// Advances `x` by `h` (any unit of time, as `f` is written) under `x' = f(x)`.
    fn step<const N: usize, F>(f: F, x: &[f64; N], h: f64) -> [f64; N]
    where
        F: FnMut(&[f64; N]) -> [f64; N];
}

/// Forward Euler: `x + h f(x)`. First order.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Euler;

impl Integrator for Euler {
    const NAME: &'static str = "euler";
    const ORDER: u32 = 1;

    #[inline(always)]
    fn step<const N: usize, F>(mut f: F, x: &[f64; N], h: f64) -> [f64; N]
    where
        F: FnMut(&[f64; N]) -> [f64; N],
    {
        let k = f(x);
        core::array::from_fn(|i| x[i] + h * k[i])
    }
}

/// Classic fourth-order Runge–Kutta. Fourth order.
///
/// Stages `k1 = f(x)`, `k2 = f(x + h/2 k1)`, `k3 = f(x + h/2 k2)`, `k4 = f(x + h k3)`, and
/// `x + h/6 (k1 + 2 k2 + 2 k3 + k4)`, evaluated in that order of operations (the order
/// tactics2d 0.1.9 uses, so results agree to rounding).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Rk4;

impl Integrator for Rk4 {
    const NAME: &'static str = "rk4";
    const ORDER: u32 = 4;

    #[inline(always)]
    fn step<const N: usize, F>(mut f: F, x: &[f64; N], h: f64) -> [f64; N]
    where
        F: FnMut(&[f64; N]) -> [f64; N],
    {
        let half = 0.5 * h;
        let k1 = f(x);
        let x2 = core::array::from_fn(|i| x[i] + half * k1[i]);
        let k2 = f(&x2);
        let x3 = core::array::from_fn(|i| x[i] + half * k2[i]);
        let k3 = f(&x3);
        let x4 = core::array::from_fn(|i| x[i] + h * k3[i]);
        let k4 = f(&x4);
        let sixth = h / 6.0;
        core::array::from_fn(|i| x[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }
}
