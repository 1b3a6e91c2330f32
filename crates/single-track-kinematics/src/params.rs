//! The parameters of the kinematic single-track model, with the seed's names and defaults and
//! the `CommonRoad` vehicles as presets.

use kinetics2d_state::RangeSpec;

kinetics2d_integrate::single_track_params! {
    backend_doc: [
        " Integrator per sub-step: [`Rk4`](kinetics2d_integrate::SingleTrackBackend::Rk4)",
        " (default, as tactics2d 0.1.9) or",
        " [`Euler`](kinetics2d_integrate::SingleTrackBackend::Euler) (as tactics2d master).",
    ];
    /// Parameters of [`crate::SingleTrackKinematics`], named as tactics2d 0.1.9's constructor
    /// `SingleTrackKinematics(lf, lr, mu=None, steer_range=None, speed_range=None,
    /// accel_range=None, interval=100, delta_t=None)`.
    ///
    /// Ranges follow the single-track rule of docs/semantics.md §1 ([`kinetics2d_state::RangeKind::Symmetric`]):
    /// a number `f` means `[-f, f]`, a pair is kept, a negative number or an empty pair means no
    /// constraint ([`kinetics2d_state::PhysicsModel::new`]) or an error
    /// ([`kinetics2d_state::PhysicsModel::new_strict`]).
    #[derive(Debug, Clone, Copy, PartialEq)]
    #[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
    #[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
    #[cfg_attr(feature = "schemars", derive(schemars::JsonSchema))]
    pub struct SingleTrackKinematicsParams {
        /// Distance from the reference point (the geometry centre) to the front axle, m, > 0.
        /// The seed has no default; [`Default`] uses 1.4 m (the tactics2d reference scenarios).
        pub lf: f64,
        /// Distance from the reference point to the rear axle, m, > 0. The seed has no default;
        /// [`Default`] uses 1.4 m.
        pub lr: f64,
        /// Friction coefficient μ of tactics2d 0.1.9's grip limit, ≥ 0: forward, the yaw rate is
        /// capped to `|φ̇| ≤ μ g / v` in every integration stage (a lateral acceleration of at most
        /// μ g; reversing and standing are not capped). Default: `None` (no cap).
        #[cfg_attr(feature = "serde", serde(default))]
        pub mu: Option<f64>,
    }
    /// The seed's defaults for a vehicle with axle distances `lf` and `lr` (m): no ranges,
    /// interval 100 ms, `delta_t` 5 ms, RK4.
    #[must_use]
    pub const fn tactics2d_defaults(lf: f64, lr: f64) -> Self {
        lf,
        lr,
        mu: None,
    }
}

impl Default for SingleTrackKinematicsParams {
    fn default() -> Self {
        Self::tactics2d_defaults(1.4, 1.4)
    }
}

impl SingleTrackKinematicsParams {
    /// `CommonRoad` vehicle 1 (Ford Escort, parameters of `commonroad-vehicle-models` 3.0.2):
    /// `lf = a`, `lr = b`, steering `[-0.91, 0.91]` rad, speed `[-13.9, 45.8]` m/s,
    /// acceleration `[-11.5, 11.5]` m/s² (`CommonRoad`'s power limit above `v_switch` is not
    /// modelled).
    #[must_use]
    pub const fn ford_escort() -> Self {
        Self::commonroad(0.88392, 1.50876, 0.91, -13.9, 45.8, 11.5)
    }

    /// `CommonRoad` vehicle 2 (BMW 320i): `lf = 1.1561957064`, `lr = 1.4227170936` m,
    /// steering `[-1.066, 1.066]` rad, speed `[-13.9, 50.8]` m/s, acceleration `[-11.5, 11.5]`.
    #[must_use]
    pub const fn bmw_320i() -> Self {
        Self::commonroad(1.156_195_706_4, 1.422_717_093_6, 1.066, -13.9, 50.8, 11.5)
    }

    /// `CommonRoad` vehicle 3 (VW Vanagon): `lf = 1.1507916024`, `lr = 1.3211363976` m,
    /// steering `[-1.023, 1.023]` rad, speed `[-11.2, 41.7]` m/s, acceleration `[-11.5, 11.5]`.
    #[must_use]
    pub const fn vw_vanagon() -> Self {
        Self::commonroad(
            1.150_791_602_4,
            1.321_136_397_600_000_1,
            1.023,
            -11.2,
            41.7,
            11.5,
        )
    }

    kinetics2d_integrate::commonroad_vehicle_by_id!();

    const fn commonroad(lf: f64, lr: f64, steer: f64, v_min: f64, v_max: f64, a_max: f64) -> Self {
        Self {
            steer_range: RangeSpec::Pair(-steer, steer),
            speed_range: RangeSpec::Pair(v_min, v_max),
            accel_range: RangeSpec::Pair(-a_max, a_max),
            ..Self::tactics2d_defaults(lf, lr)
        }
    }

    /// The wheel base `lf + lr`, m.
    #[must_use]
    pub fn wheel_base(&self) -> f64 {
        self.lf + self.lr
    }
}
