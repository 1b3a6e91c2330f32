//! The drift model's parameters, by the seed's names, with `CommonRoad`'s vehicles as presets.

use kinetics2d_state::RangeSpec;
use kinetics2d_tire::MagicFormula;

kinetics2d_integrate::single_track_params! {
    backend_doc: [
        " Integrator per sub-step, explicit in the body states and implicit in the wheel speeds:",
        " [`Rk4`](kinetics2d_integrate::SingleTrackBackend::Rk4) (default: the `ARK4(3)6L[2]SA`",
        " pair, order 4) or [`Euler`](kinetics2d_integrate::SingleTrackBackend::Euler) (IMEX Euler,",
        " order 1; see the crate docs).",
    ];
    /// Parameters of [`crate::SingleTrackDrift`], named after the seed constructor
    /// `SingleTrackDrift(lf, lr, mass, mass_height, radius=0.344, T_sb=0.76, T_se=1, tire=Tire(),
    /// I_z=1500, I_yw=1.7, steer_range=None, speed_range=None, accel_range=None, interval=100,
    /// delta_t=None)`.
    ///
    /// The seed has no default for `lf`, `lr`, `mass` and `mass_height`; `Default` takes them from
    /// `CommonRoad`'s vehicle 2 (BMW 320i: `a`, `b`, `m`, `h_s`) and everything else from the seed.
    /// [`SingleTrackDriftParams::bmw_320i`] and its siblings are `CommonRoad`'s full vehicles.
    ///
    /// With the `serde` feature, fields are (de)serialized by the seed's names (`I_z`, `I_yw`,
    /// `T_sb`, `T_se`, the others as spelled here); `lf`, `lr`, `mass` and `mass_height` are
    /// required (as in the seed) and omitted optional ones take the seed's defaults.
    ///
    /// The tire is a type parameter (any [`kinetics2d_tire::TireModel`]), `MagicFormula` with
    /// `CommonRoad`'s coefficients by default.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    #[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
    #[cfg_attr(feature = "schemars", schemars(bound = "T: Default"))]
    pub struct SingleTrackDriftParams<T = MagicFormula> {
        /// Distance from the centre of gravity to the front axle, m. Seed `lf` (required);
        /// default 1.1561957064 (`CommonRoad` vehicle 2).
        pub lf: f64,
        /// Distance from the centre of gravity to the rear axle, m. Seed `lr` (required);
        /// default 1.4227170936 (`CommonRoad` vehicle 2).
        pub lr: f64,
        /// Vehicle mass, kg. Seed `mass` (required); default 1093.2952334674046 (`CommonRoad`
        /// vehicle 2).
        pub mass: f64,
        /// Height of the centre of gravity used for the load transfer, m (`CommonRoad`'s `h_s`).
        /// Seed `mass_height` (required, and unused by tactics2d); default 0.61373004
        /// (`CommonRoad` vehicle 2).
        pub mass_height: f64,
        /// Wheel radius, m. Seed `radius`; default 0.344.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::radius"))]
        pub radius: f64,
        /// Front share of the brake torque, 0 to 1. Seed `T_sb`; default 0.76.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::t_sb"))]
        #[cfg_attr(feature = "serde", serde(rename = "T_sb"))]
        pub t_sb: f64,
        /// Front share of the engine torque, 0 to 1 (1 front-wheel drive, 0 rear-wheel drive).
        /// Seed `T_se`; default 1.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::t_se"))]
        #[cfg_attr(feature = "serde", serde(rename = "T_se"))]
        pub t_se: f64,
        /// Tire model of both axles. Seed `tire`; default `MagicFormula::default()`
        /// (`CommonRoad`'s `parameters_tire.yaml`).
        #[cfg_attr(feature = "serde", serde(default))]
        #[cfg_attr(
            feature = "schemars",
            schemars(with = "kinetics2d_state::schema::ParameterObject")
        )]
        pub tire: T,
        /// Yaw moment of inertia, kg·m². Seed `I_z`; default 1500.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::i_z"))]
        #[cfg_attr(feature = "serde", serde(rename = "I_z"))]
        pub i_z: f64,
        /// Moment of inertia of one axle's wheels about their axis, kg·m². Seed `I_yw`;
        /// default 1.7.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::i_yw"))]
        #[cfg_attr(feature = "serde", serde(rename = "I_yw"))]
        pub i_yw: f64,
    }
    /// The default parameters with another tire.
    #[allow(clippy::unreadable_literal)]
    pub const fn with_tire(tire: T) -> Self {
        lf: 1.1561957064,
        lr: 1.4227170936,
        mass: 1093.2952334674046,
        mass_height: 0.61373004,
        radius: 0.344,
        t_sb: 0.76,
        t_se: 1.0,
        tire,
        i_z: 1500.0,
        i_yw: 1.7,
    }
}

impl Default for SingleTrackDriftParams<MagicFormula> {
    fn default() -> Self {
        Self::with_tire(MagicFormula::default())
    }
}

impl<T> SingleTrackDriftParams<T> {
    /// The same parameters with the tire replaced.
    pub fn map_tire<U>(self, tire: U) -> SingleTrackDriftParams<U> {
        SingleTrackDriftParams {
            lf: self.lf,
            lr: self.lr,
            mass: self.mass,
            mass_height: self.mass_height,
            radius: self.radius,
            t_sb: self.t_sb,
            t_se: self.t_se,
            tire,
            i_z: self.i_z,
            i_yw: self.i_yw,
            steer_range: self.steer_range,
            speed_range: self.speed_range,
            accel_range: self.accel_range,
            interval: self.interval,
            delta_t: self.delta_t,
            backend: self.backend,
        }
    }
}

impl SingleTrackDriftParams<MagicFormula> {
    /// A `CommonRoad` vehicle: geometry, mass, `h_s`, `I_z`, `R_w`, `I_y_w`, `T_sb`, `T_se`,
    /// steering limits, speed limits `[v_min, v_max]` and `±a_max` (`CommonRoad`'s power limit
    /// above `v_switch` has no counterpart in a range).
    #[allow(clippy::too_many_arguments)]
    fn commonroad(
        lf: f64,
        lr: f64,
        mass: f64,
        h_s: f64,
        i_z: f64,
        t_sb: f64,
        t_se: f64,
        steer_max: f64,
        speed: (f64, f64),
    ) -> Self {
        Self {
            lf,
            lr,
            mass,
            mass_height: h_s,
            i_z,
            t_sb,
            t_se,
            radius: 0.344,
            i_yw: 1.7,
            steer_range: RangeSpec::Scalar(steer_max),
            speed_range: RangeSpec::Pair(speed.0, speed.1),
            accel_range: RangeSpec::Scalar(11.5),
            ..Self::default()
        }
    }

    /// `CommonRoad` vehicle 1, Ford Escort (front-wheel drive).
    #[must_use]
    #[allow(clippy::unreadable_literal)]
    pub fn ford_escort() -> Self {
        Self::commonroad(
            0.88392,
            1.50876,
            1225.8878467253344,
            0.59436,
            1538.8533713561394,
            0.76,
            1.0,
            0.91,
            (-13.9, 45.8),
        )
    }

    /// `CommonRoad` vehicle 2, BMW 320i (rear-wheel drive).
    #[must_use]
    #[allow(clippy::unreadable_literal)]
    pub fn bmw_320i() -> Self {
        Self::commonroad(
            1.1561957064,
            1.4227170936,
            1093.2952334674046,
            0.61373004,
            1791.5995300122856,
            0.66,
            0.0,
            1.066,
            (-13.9, 50.8),
        )
    }

    /// `CommonRoad` vehicle 3, VW Vanagon (rear-wheel drive).
    #[must_use]
    #[allow(clippy::unreadable_literal)]
    pub fn vw_vanagon() -> Self {
        Self::commonroad(
            1.1507916024,
            1.3211363976000001,
            1478.8979637767998,
            0.804490644,
            2473.1176915564442,
            0.64,
            0.0,
            1.023,
            (-11.2, 41.7),
        )
    }
}

/// The defaults of the optional fields when deserializing, read from
/// [`SingleTrackDriftParams::with_tire`] (where they are written).
#[cfg(feature = "serde")]
mod serde_defaults {
    use super::SingleTrackDriftParams as P;

    fn d() -> P<()> {
        P::with_tire(())
    }
    pub(super) fn radius() -> f64 {
        d().radius
    }
    pub(super) fn t_sb() -> f64 {
        d().t_sb
    }
    pub(super) fn t_se() -> f64 {
        d().t_se
    }
    pub(super) fn i_z() -> f64 {
        d().i_z
    }
    pub(super) fn i_yw() -> f64 {
        d().i_yw
    }
}
