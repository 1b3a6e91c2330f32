//! The parameters of the dynamic single-track model, with the seed's names and defaults and the
//! `CommonRoad` vehicles as presets.

use kinetics2d_state::RangeSpec;

/// `CommonRoad`'s friction coefficient in ST: `p_dy1` of its tire set, 1.0489.
pub const COMMONROAD_MU: f64 = 1.0489;
/// `CommonRoad`'s cornering stiffness per unit load in ST: `−p_ky1 / p_dy1`, 1/rad.
pub const COMMONROAD_CORNERING_STIFFNESS: f64 = 20.898_083_706_740_398;

kinetics2d_integrate::single_track_params! {
    backend_doc: [
        " Integrator per sub-step: [`Rk4`](kinetics2d_integrate::SingleTrackBackend::Rk4)",
        " (default, as tactics2d 0.1.9) or",
        " [`Euler`](kinetics2d_integrate::SingleTrackBackend::Euler).",
    ];
    /// Parameters of [`crate::SingleTrackDynamics`], named as the seed's constructor
    /// `SingleTrackDynamics(lf, lr, mass, mass_height, mu=0.7, friction_ellipse=False, I_z=1500,
    /// cf=20.89, cr=20.89,
    /// steer_range=None, speed_range=None, accel_range=None, interval=100, delta_t=None)`.
    ///
    /// Ranges follow the single-track rule of docs/semantics.md §1 ([`kinetics2d_state::RangeKind::Symmetric`]).
    /// `cf` and `cr` are `CommonRoad`'s `C_Sf`, `C_Sr`: cornering stiffness per unit vertical load
    /// and per unit friction coefficient, so that an axle's cornering stiffness is
    /// `mu · c · F_z` (N/rad) with the axle load `F_z` including the load transfer by `mass_height`.
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    #[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
    pub struct SingleTrackDynamicsParams {
        /// Distance from the centre of gravity to the front axle, m, > 0. The seed has no default;
        /// [`Default`] uses 1.4 m (the tactics2d reference scenarios).
        pub lf: f64,
        /// Distance from the centre of gravity to the rear axle, m, > 0. [`Default`]: 1.4 m.
        pub lr: f64,
        /// Vehicle mass, kg, > 0. The seed has no default; [`Default`] uses 1500 kg.
        pub mass: f64,
        /// Height of the centre of gravity (`CommonRoad`'s `h_s`), m, ≥ 0: the longitudinal load
        /// transfer `m a h / L`. The seed has no default; [`Default`] uses 0.6 m.
        pub mass_height: f64,
        /// Friction coefficient μ, ≥ 0 (it scales the cornering stiffness; the linear tire does not
        /// saturate). Default: 0.7 (`CommonRoad` uses 1.0489).
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::mu"))]
        pub mu: f64,
        /// tactics2d 0.1.9's friction ellipse: the lateral grip shrinks with the longitudinal
        /// acceleration, `μ_lat = μ √max(0, 1 − (a / (μ g))²)` replacing μ in the tire forces (with
        /// μ > 0; `|a| ≥ μ g` leaves no lateral grip). Default: `false` (μ throughout).
        #[cfg_attr(feature = "serde", serde(default))]
        pub friction_ellipse: bool,
        /// Yaw moment of inertia, kg·m², > 0. The seed calls it `I_z` (and so does serde).
        /// Default: 1500.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::i_z"))]
        #[cfg_attr(feature = "serde", serde(rename = "I_z"))]
        pub i_z: f64,
        /// Front cornering stiffness per unit load, 1/rad, ≥ 0. Default: 20.89.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::cf"))]
        pub cf: f64,
        /// Rear cornering stiffness per unit load, 1/rad, ≥ 0. Default: 20.89.
        #[cfg_attr(feature = "serde", serde(default = "serde_defaults::cr"))]
        pub cr: f64,
    }
    /// The seed's defaults for the required `lf`, `lr` (m), `mass` (kg) and `mass_height` (m):
    /// μ 0.7, `I_z` 1500 kg·m², `cf = cr = 20.89` 1/rad, no ranges, interval 100 ms, `delta_t`
    /// 5 ms, RK4.
    #[must_use]
    pub const fn tactics2d_defaults(lf: f64, lr: f64, mass: f64, mass_height: f64) -> Self {
        lf,
        lr,
        mass,
        mass_height,
        mu: 0.7,
        friction_ellipse: false,
        i_z: 1500.0,
        cf: 20.89,
        cr: 20.89,
    }
}

impl Default for SingleTrackDynamicsParams {
    fn default() -> Self {
        Self::tactics2d_defaults(1.4, 1.4, 1500.0, 0.6)
    }
}

impl SingleTrackDynamicsParams {
    /// `CommonRoad` vehicle 1 (Ford Escort, `commonroad-vehicle-models` 3.0.2) with the values
    /// `CommonRoad`'s ST uses: `lf = a`, `lr = b`, `m`, `I_z`, `mass_height = h_s`,
    /// μ = 1.0489, `cf = cr = 20.898…`; steering `[-0.91, 0.91]` rad, speed `[-13.9, 45.8]` m/s,
    /// acceleration `[-11.5, 11.5]` m/s² (the power limit above `v_switch` is not modelled).
    #[must_use]
    pub const fn ford_escort() -> Self {
        Self::commonroad(
            [0.88392, 1.50876],
            1_225.887_846_725_334_4,
            1_538.853_371_356_139_4,
            0.59436,
            [0.91, -13.9, 45.8],
        )
    }

    /// `CommonRoad` vehicle 2 (BMW 320i): steering `[-1.066, 1.066]` rad, speed
    /// `[-13.9, 50.8]` m/s, acceleration `[-11.5, 11.5]` m/s²; otherwise as
    /// [`SingleTrackDynamicsParams::ford_escort`].
    #[must_use]
    pub const fn bmw_320i() -> Self {
        Self::commonroad(
            [1.156_195_706_4, 1.422_717_093_6],
            1_093.295_233_467_404_6,
            1_791.599_530_012_285_6,
            0.613_730_04,
            [1.066, -13.9, 50.8],
        )
    }

    /// `CommonRoad` vehicle 3 (VW Vanagon): steering `[-1.023, 1.023]` rad, speed
    /// `[-11.2, 41.7]` m/s, acceleration `[-11.5, 11.5]` m/s².
    #[must_use]
    pub const fn vw_vanagon() -> Self {
        Self::commonroad(
            [1.150_791_602_4, 1.321_136_397_600_000_1],
            1_478.897_963_776_799_8,
            2_473.117_691_556_444_2,
            0.804_490_644,
            [1.023, -11.2, 41.7],
        )
    }

    kinetics2d_integrate::commonroad_vehicle_by_id!();

    const fn commonroad(
        [lf, lr]: [f64; 2],
        mass: f64,
        i_z: f64,
        h_s: f64,
        [steer, v_min, v_max]: [f64; 3],
    ) -> Self {
        Self {
            mu: COMMONROAD_MU,
            i_z,
            cf: COMMONROAD_CORNERING_STIFFNESS,
            cr: COMMONROAD_CORNERING_STIFFNESS,
            steer_range: RangeSpec::Pair(-steer, steer),
            speed_range: RangeSpec::Pair(v_min, v_max),
            accel_range: RangeSpec::Pair(-11.5, 11.5),
            ..Self::tactics2d_defaults(lf, lr, mass, h_s)
        }
    }

    /// The wheel base `lf + lr`, m.
    #[must_use]
    pub fn wheel_base(&self) -> f64 {
        self.lf + self.lr
    }
}

/// The defaults of the optional fields when deserializing, read from
/// [`SingleTrackDynamicsParams::tactics2d_defaults`] (where they are written).
#[cfg(feature = "serde")]
mod serde_defaults {
    use super::SingleTrackDynamicsParams as P;

    const D: P = P::tactics2d_defaults(1.0, 1.0, 1.0, 0.0);

    pub(super) fn mu() -> f64 {
        D.mu
    }
    pub(super) fn i_z() -> f64 {
        D.i_z
    }
    pub(super) fn cf() -> f64 {
        D.cf
    }
    pub(super) fn cr() -> f64 {
        D.cr
    }
}
