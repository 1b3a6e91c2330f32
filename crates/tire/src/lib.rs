//! Tire-force models for kinetics2d. The crate knows nothing about vehicles.
//!
//! - [`TireModel`]: the trait a vehicle model calls: longitudinal and lateral force from the
//!   longitudinal slip, the slip angle, the camber and the vertical load, and how they change
//!   with the slip (for an implicit wheel-speed update). Implement [`TireModel::forces`] to plug
//!   in another tire; everything else has a default built on it.
//! - [`MagicFormula`] with [`PacejkaParams`]: the Pacejka Magic Formula exactly as
//!   `CommonRoad`'s `vehiclemodels/utils/tire_model.py` (version 3.0.2): pure and combined slip,
//!   longitudinal and lateral; the default parameters are `CommonRoad`'s `parameters_tire.yaml`.
//! - [`LinearTire`]: forces proportional to slip and load, the simple alternative.
//!
//! Sign conventions (`CommonRoad`'s):
//! - the longitudinal slip is `s = 1 − R ω / u` (positive when braking, the wheel slower than
//!   the road; negative when driving); a negative slip gives a positive (traction) force;
//! - the slip angle α is the direction of the wheel-centre velocity minus the wheel heading, rad;
//!   a positive α gives a negative (rightward) lateral force;
//! - loads and forces are in N, camber in rad.
//!
//! ```
//! use kinetics2d_tire::{MagicFormula, TireModel};
//!
//! let tire = MagicFormula::default();
//! // Driving slip of -5 % under 4000 N: a traction force of a few thousand newtons.
//! let f = tire.forces(-0.05, 0.0, 0.0, 4000.0);
//! assert!(f.fx > 2000.0 && f.fx < 5000.0);
//! // A positive slip angle pushes the tire to the right.
//! assert!(tire.forces(0.0, 0.05, 0.0, 4000.0).fy < 0.0);
//! ```

#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The private formula helpers are `#[inline(always)]` on purpose: a lane loop vectorizes only
// if every call in its body is inlined.
#![allow(clippy::inline_always)]

mod dual;
mod linear;
mod pacejka;

pub use kinetics2d_math::{LaneAccess, Real};
pub use linear::LinearTire;
pub use pacejka::{MagicFormula, PacejkaParams};

/// The forces a tire transmits in its own frame, N (of one tire, or lanes of several).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TireForces<R = f64> {
    /// Longitudinal force along the wheel heading, N (positive: traction).
    pub fx: R,
    /// Lateral force, N (positive: to the left of the wheel heading).
    pub fy: R,
}

/// The forces at a slip and their derivatives with respect to the longitudinal slip
/// ([`TireModel::slip_response`]): what an implicit wheel-speed update needs.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SlipResponse<R = f64> {
    /// The forces, N.
    pub forces: TireForces<R>,
    /// `∂F_x/∂s` and `∂F_y/∂s`, N per unit slip.
    pub slip_slopes: TireForces<R>,
}

/// A tire: forces from slip, slip angle, camber and vertical load.
///
/// `slip` is the longitudinal slip `s = 1 − R ω / u` (dimensionless, positive when braking),
/// `slip_angle` α in rad, `camber` γ in rad, `load` the vertical force `F_z` in N. A model
/// should return zero forces for a load that is not positive (a wheel off the ground).
///
/// Only [`TireModel::forces`] is required. The provided methods serve integrators:
/// [`TireModel::slip_response`] adds `∂F/∂s` (by default a forward difference of step 1e-7,
/// one more call), and the `_lanes` forms evaluate several tires at once (a vehicle's axles, a
/// batch of vehicles) on any [`LaneAccess`] type (`f64`, [`kinetics2d_math::Lanes`],
/// [`kinetics2d_math::Two`]); their defaults call the single forms lane by lane, and a tire
/// written against [`Real`] may override them with its own text on lanes (as
/// [`MagicFormula`] does). A lane form must give every lane the bits of the single form: the
/// drift model's batch relies on it to equal its scalar step bit for bit.
///
/// ```
/// use kinetics2d_tire::{TireForces, TireModel};
///
/// /// A tire with a friction circle: linear up to μ F_z, then saturated.
/// #[derive(Clone, Copy)]
/// struct Brush {
///     stiffness: f64,
///     mu: f64,
/// }
///
/// impl TireModel for Brush {
///     fn forces(&self, slip: f64, slip_angle: f64, _camber: f64, load: f64) -> TireForces {
///         if load <= 0.0 {
///             return TireForces::default();
///         }
///         let (fx, fy) = (-self.stiffness * load * slip, -self.stiffness * load * slip_angle);
///         let scale = (self.mu * load / fx.hypot(fy)).min(1.0);
///         TireForces { fx: fx * scale, fy: fy * scale }
///     }
/// }
///
/// let tire = Brush { stiffness: 20.0, mu: 1.0 };
/// let r = tire.slip_response(-0.01, 0.0, 0.0, 1000.0);
/// assert!((r.forces.fx - 200.0).abs() < 1e-9);
/// assert!((r.slip_slopes.fx + 20_000.0).abs() < 1e-3);
/// ```
pub trait TireModel {
    /// Checks the tire's parameters (a vehicle model calls this at construction).
    ///
    /// # Errors
    /// [`kinetics2d_state::Error`] naming the offending field. The default accepts everything.
    fn validate(&self) -> kinetics2d_state::Result<()> {
        Ok(())
    }

    /// Longitudinal and lateral forces under combined slip, N.
    fn forces(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> TireForces;

    /// The forces and their derivatives with respect to the slip. The default takes a forward
    /// difference of [`TireModel::forces`] with step `1e-7` (one extra call).
    #[inline]
    fn slip_response(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> SlipResponse {
        const EPS: f64 = 1e-7;
        let f0 = self.forces(slip, slip_angle, camber, load);
        let f1 = self.forces(slip + EPS, slip_angle, camber, load);
        SlipResponse {
            forces: f0,
            slip_slopes: TireForces {
                fx: (f1.fx - f0.fx) / EPS,
                fy: (f1.fy - f0.fy) / EPS,
            },
        }
    }

    /// [`TireModel::forces`] of every lane. The default calls it lane by lane.
    #[inline]
    fn forces_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> TireForces<L> {
        let [fx, fy] = L::gather(|i| {
            let f = self.forces(
                slip.lane(i),
                slip_angle.lane(i),
                camber.lane(i),
                load.lane(i),
            );
            [f.fx, f.fy]
        });
        TireForces { fx, fy }
    }

    /// [`TireModel::slip_response`] of every lane. The default calls it lane by lane.
    #[inline]
    fn slip_response_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> SlipResponse<L> {
        let [fx, fy, dfx, dfy] = L::gather(|i| {
            let r = self.slip_response(
                slip.lane(i),
                slip_angle.lane(i),
                camber.lane(i),
                load.lane(i),
            );
            [r.forces.fx, r.forces.fy, r.slip_slopes.fx, r.slip_slopes.fy]
        });
        SlipResponse {
            forces: TireForces { fx, fy },
            slip_slopes: TireForces { fx: dfx, fy: dfy },
        }
    }
}

impl<T: TireModel + ?Sized> TireModel for &T {
    fn validate(&self) -> kinetics2d_state::Result<()> {
        (**self).validate()
    }

    #[inline]
    fn forces(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> TireForces {
        (**self).forces(slip, slip_angle, camber, load)
    }

    #[inline]
    fn slip_response(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> SlipResponse {
        (**self).slip_response(slip, slip_angle, camber, load)
    }

    #[inline]
    fn forces_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> TireForces<L> {
        (**self).forces_lanes(slip, slip_angle, camber, load)
    }

    #[inline]
    fn slip_response_lanes<L: LaneAccess>(
        &self,
        slip: L,
        slip_angle: L,
        camber: L,
        load: L,
    ) -> SlipResponse<L> {
        (**self).slip_response_lanes(slip, slip_angle, camber, load)
    }
}
