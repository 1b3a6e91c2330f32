//! Tire-force models for kinetics2d. The crate knows nothing about vehicles.
//!
//! - [`TireModel`]: the trait a vehicle model calls: longitudinal and lateral force from the
//!   longitudinal slip, the slip angle, the camber and the vertical load. Implement it to plug
//!   in another tire.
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

mod linear;
mod pacejka;

pub use linear::LinearTire;
pub use pacejka::{MagicFormula, PacejkaParams};

/// A longitudinal slip, camber and load prepared for several force evaluations at different
/// slip angles ([`TireModel::prepare`], [`TireModel::forces_prepared`]).
///
/// Integrators that hold the slip over a step (the drift model holds it over one body
/// sub-step) let a tire compute what depends only on these once. `cache` is the tire's own
/// scratch space: a tire that does not override `prepare` leaves it zero.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PreparedSlip {
    /// Longitudinal slip `s = 1 − R ω / u`.
    pub slip: f64,
    /// Camber γ, rad.
    pub camber: f64,
    /// Vertical load `F_z`, N.
    pub load: f64,
    /// Values the tire precomputed (meaning private to the tire model).
    pub cache: [f64; 8],
}

/// The forces a tire transmits in its own frame, N.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct TireForces {
    /// Longitudinal force along the wheel heading, N (positive: traction).
    pub fx: f64,
    /// Lateral force, N (positive: to the left of the wheel heading).
    pub fy: f64,
}

/// A tire: forces from slip, slip angle, camber and vertical load.
///
/// `slip` is the longitudinal slip `s = 1 − R ω / u` (dimensionless, positive when braking),
/// `slip_angle` α in rad, `camber` γ in rad, `load` the vertical force `F_z` in N. A model
/// should return zero forces for a load that is not positive (a wheel off the ground).
///
/// The two provided methods serve integrators: [`TireModel::longitudinal_force`] skips the
/// lateral force, and [`TireModel::longitudinal_force_and_slope`] gives `∂F_x/∂s` for a
/// (semi-)implicit wheel-speed update. Their defaults are built on [`TireModel::forces`]
/// (the slope by a forward difference); override them when something cheaper or exact exists.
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

    /// Prepares `slip`, `camber` and `load` for [`TireModel::forces_prepared`]. The default
    /// stores them and precomputes nothing.
    #[inline]
    fn prepare(&self, slip: f64, camber: f64, load: f64) -> PreparedSlip {
        PreparedSlip {
            slip,
            camber,
            load,
            cache: [0.0; 8],
        }
    }

    /// [`TireModel::prepare`] of two slips at once (a vehicle's front and rear axle), bit for
    /// bit the two calls (the default makes them; a tire may interleave them for speed).
    #[inline]
    fn prepare_pair(&self, slip: [f64; 2], camber: [f64; 2], load: [f64; 2]) -> [PreparedSlip; 2] {
        [
            self.prepare(slip[0], camber[0], load[0]),
            self.prepare(slip[1], camber[1], load[1]),
        ]
    }

    /// The forces at a prepared slip, camber and load and the slip angle `slip_angle` (rad);
    /// equal to [`TireModel::forces`] with the prepared values (to rounding: an implementation
    /// may evaluate the same formulas differently). The default calls `forces`.
    #[inline]
    fn forces_prepared(&self, prepared: &PreparedSlip, slip_angle: f64) -> TireForces {
        self.forces(prepared.slip, slip_angle, prepared.camber, prepared.load)
    }

    /// [`TireModel::forces_prepared`] of two tires at once (a vehicle's front and rear axle):
    /// `[forces_prepared(&prepared[0], slip_angles[0]), forces_prepared(&prepared[1],
    /// slip_angles[1])]`, bit for bit. The default makes the two calls; a tire may interleave
    /// the two evaluations (independent chains of transcendental functions) for speed.
    #[inline]
    fn forces_prepared_pair(
        &self,
        prepared: &[PreparedSlip; 2],
        slip_angles: [f64; 2],
    ) -> [TireForces; 2] {
        [
            self.forces_prepared(&prepared[0], slip_angles[0]),
            self.forces_prepared(&prepared[1], slip_angles[1]),
        ]
    }

    /// The longitudinal force alone, N.
    #[inline]
    fn longitudinal_force(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> f64 {
        self.forces(slip, slip_angle, camber, load).fx
    }

    /// [`TireModel::longitudinal_force_and_slope`] of two tires at once, bit for bit the two
    /// calls (the default makes them; a tire may interleave them for speed).
    #[inline]
    fn longitudinal_force_and_slope_pair(
        &self,
        slip: [f64; 2],
        slip_angle: [f64; 2],
        camber: [f64; 2],
        load: [f64; 2],
    ) -> [(f64, f64); 2] {
        [
            self.longitudinal_force_and_slope(slip[0], slip_angle[0], camber[0], load[0]),
            self.longitudinal_force_and_slope(slip[1], slip_angle[1], camber[1], load[1]),
        ]
    }

    /// The longitudinal force, N, and its derivative with respect to the slip, N per unit slip.
    ///
    /// The default takes a forward difference with step `1e-7` (one extra evaluation).
    #[inline]
    fn longitudinal_force_and_slope(
        &self,
        slip: f64,
        slip_angle: f64,
        camber: f64,
        load: f64,
    ) -> (f64, f64) {
        const EPS: f64 = 1e-7;
        let f0 = self.longitudinal_force(slip, slip_angle, camber, load);
        let f1 = self.longitudinal_force(slip + EPS, slip_angle, camber, load);
        (f0, (f1 - f0) / EPS)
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
    fn prepare(&self, slip: f64, camber: f64, load: f64) -> PreparedSlip {
        (**self).prepare(slip, camber, load)
    }

    #[inline]
    fn prepare_pair(&self, slip: [f64; 2], camber: [f64; 2], load: [f64; 2]) -> [PreparedSlip; 2] {
        (**self).prepare_pair(slip, camber, load)
    }

    #[inline]
    fn forces_prepared(&self, prepared: &PreparedSlip, slip_angle: f64) -> TireForces {
        (**self).forces_prepared(prepared, slip_angle)
    }

    #[inline]
    fn forces_prepared_pair(
        &self,
        prepared: &[PreparedSlip; 2],
        slip_angles: [f64; 2],
    ) -> [TireForces; 2] {
        (**self).forces_prepared_pair(prepared, slip_angles)
    }

    #[inline]
    fn longitudinal_force(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> f64 {
        (**self).longitudinal_force(slip, slip_angle, camber, load)
    }

    #[inline]
    fn longitudinal_force_and_slope(
        &self,
        slip: f64,
        slip_angle: f64,
        camber: f64,
        load: f64,
    ) -> (f64, f64) {
        (**self).longitudinal_force_and_slope(slip, slip_angle, camber, load)
    }

    #[inline]
    fn longitudinal_force_and_slope_pair(
        &self,
        slip: [f64; 2],
        slip_angle: [f64; 2],
        camber: [f64; 2],
        load: [f64; 2],
    ) -> [(f64, f64); 2] {
        (**self).longitudinal_force_and_slope_pair(slip, slip_angle, camber, load)
    }
}
