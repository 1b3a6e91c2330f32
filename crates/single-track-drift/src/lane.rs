//! The lane types the equations and the integrator are written for: one vehicle (`f64`) or a
//! block of vehicles side by side (`Lanes<N>`), each with its two axles as one value
//! ([`Lane::Axles`]), so that the front and rear tire are evaluated together: as the two lanes of
//! a `Lanes<2>` for one vehicle (a vector instruction each on x86-64), as two blocks side by
//! side for many. Every lane of every form gives the bits of the `f64` evaluation of that
//! vehicle and axle.

use kinetics2d_math::{LaneAccess, LaneMask, Lanes, Mask, Real, Two};

/// A vehicle or a block of vehicles: the lanes of one quantity, and the pair type of a
/// quantity per axle.
pub(crate) trait Lane: LaneAccess {
    /// A quantity of both axles, front and rear.
    type Axles: LaneAccess;
    /// The per-axle quantity from its front and rear values.
    fn axles(front: Self, rear: Self) -> Self::Axles;
    /// The front axle's value.
    fn front(a: Self::Axles) -> Self;
    /// The rear axle's value.
    fn rear(a: Self::Axles) -> Self;
    /// A condition of the vehicle, for both axles.
    fn on_axles(m: Self::Mask) -> <Self::Axles as Real>::Mask;
    /// Whether a per-axle condition holds for both axles.
    fn both(m: <Self::Axles as Real>::Mask) -> Self::Mask;
}

impl Lane for f64 {
    type Axles = Lanes<2>;
    #[inline(always)]
    fn axles(front: f64, rear: f64) -> Lanes<2> {
        Lanes([front, rear])
    }
    #[inline(always)]
    fn front(a: Lanes<2>) -> f64 {
        a.0[0]
    }
    #[inline(always)]
    fn rear(a: Lanes<2>) -> f64 {
        a.0[1]
    }
    #[inline(always)]
    fn on_axles(m: bool) -> LaneMask<2> {
        LaneMask([m, m])
    }
    #[inline(always)]
    fn both(m: LaneMask<2>) -> bool {
        m.0[0] & m.0[1]
    }
}

impl<const N: usize> Lane for Lanes<N> {
    type Axles = Two<Lanes<N>>;
    #[inline(always)]
    fn axles(front: Self, rear: Self) -> Two<Self> {
        Two(front, rear)
    }
    #[inline(always)]
    fn front(a: Two<Self>) -> Self {
        a.0
    }
    #[inline(always)]
    fn rear(a: Two<Self>) -> Self {
        a.1
    }
    #[inline(always)]
    fn on_axles(m: LaneMask<N>) -> Two<LaneMask<N>> {
        Two(m, m)
    }
    #[inline(always)]
    fn both(m: Two<LaneMask<N>>) -> LaneMask<N> {
        m.0.and(m.1)
    }
}
