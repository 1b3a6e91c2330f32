//! What the single-track models' params share, written once: the fields every struct ends with
//! (the three ranges, `interval`, `delta_t`, `backend`), their docs, defaults and serde attributes
//! ([`single_track_params!`](crate::single_track_params)), the checks of the geometry and the
//! body the models' own fields share ([`check_axles`], [`check_mass`]), and the `CommonRoad`
//! preset by id ([`commonroad_vehicle_by_id!`](crate::commonroad_vehicle_by_id)).

use kinetics2d_state::{Result, check_non_negative, check_positive};

/// The check every single-track model's `build` starts with, in this order: `lf` and `lr`
/// (the distances from the centre of gravity to the front and the rear axle, m) finite and
/// positive.
///
/// # Errors
/// [`Error::NonFinite`](kinetics2d_state::Error::NonFinite) or
/// [`Error::NotPositive`](kinetics2d_state::Error::NotPositive) naming the first field that fails.
pub fn check_axles(lf: f64, lr: f64) -> Result<()> {
    check_positive("lf", lf)?;
    check_positive("lr", lr)?;
    Ok(())
}

/// The check of the body the dynamic single-track models share (after [`check_axles`]), in
/// this order: `mass` (kg) finite and positive, `mass_height` (the centre of gravity's height
/// above the ground, m) finite and not negative.
///
/// # Errors
/// [`Error::NonFinite`](kinetics2d_state::Error::NonFinite),
/// [`Error::NotPositive`](kinetics2d_state::Error::NotPositive) or
/// [`Error::Negative`](kinetics2d_state::Error::Negative) naming the first field that fails.
pub fn check_mass(mass: f64, mass_height: f64) -> Result<()> {
    check_positive("mass", mass)?;
    check_non_negative("mass_height", mass_height)?;
    Ok(())
}

/// Declares a single-track model's params struct: the model's own fields as written, then the
/// fields every single-track model shares, in this order, by the seed's names:
/// `steer_range`, `speed_range`, `accel_range` ([`RangeSpec`](kinetics2d_state::RangeSpec),
/// default none), `interval` (ms, default 100, via `kinetics2d_state::serde_fields`),
/// `delta_t` (ms, default `None`) and `backend` ([`SingleTrackBackend`](crate::SingleTrackBackend),
/// default RK4), whose doc the caller gives (`backend_doc`: what the two backends are for that
/// model). After the struct comes its defaults constructor, a `const fn` whose body lists the
/// model's own fields (each followed by a comma); the shared fields get their defaults there
/// (no ranges, 100 ms, `delta_t` `None`, RK4). The `serde` and `schemars` attributes are those
/// of the calling crate's features; it must depend on `kinetics2d-state` and
/// `kinetics2d-integrate` directly.
#[macro_export]
macro_rules! single_track_params {
    (
        backend_doc: [$($backend_doc:literal),+ $(,)?];
        $(#[$meta:meta])*
        $vis:vis struct $name:ident $(<$t:ident = $default_t:ty>)? {
            $($fields:tt)*
        }
        $(#[$ctor_meta:meta])*
        $ctor_vis:vis const fn $ctor:ident($($args:tt)*) -> Self {
            $($own:tt)*
        }
    ) => {
        $(#[$meta])*
        $vis struct $name $(<$t = $default_t>)? {
            $($fields)*
            /// Front-wheel steering range δ, rad (a number `f` means `[-f, f]`). Seed
            /// `steer_range`; default none (unconstrained).
            #[cfg_attr(feature = "serde", serde(default))]
            pub steer_range: ::kinetics2d_state::RangeSpec,
            /// Speed range, m/s (signed: a negative lower end allows reversing; a number `f`
            /// means `[-f, f]`). Seed `speed_range`; default none.
            #[cfg_attr(feature = "serde", serde(default))]
            pub speed_range: ::kinetics2d_state::RangeSpec,
            /// Longitudinal acceleration range, m/s² (a number `f` means `[-f, f]`). Seed
            /// `accel_range`; default none.
            #[cfg_attr(feature = "serde", serde(default))]
            pub accel_range: ::kinetics2d_state::RangeSpec,
            /// Default step interval, ms (whole number ≥ 1). Seed `interval`; default 100.
            #[cfg_attr(
                feature = "serde",
                serde(
                    default = "kinetics2d_state::serde_fields::default_interval",
                    deserialize_with = "kinetics2d_state::serde_fields::interval"
                )
            )]
            pub interval: u32,
            /// Requested integration sub-step, ms: `None` is 5 ms; otherwise `max(delta_t, 1)`
            /// then `min(·, interval)`. Seed `delta_t`; default `None`.
            #[cfg_attr(
                feature = "serde",
                serde(default, deserialize_with = "kinetics2d_state::serde_fields::delta_t")
            )]
            pub delta_t: Option<i64>,
            $(#[doc = $backend_doc])+
            #[cfg_attr(feature = "serde", serde(default))]
            pub backend: $crate::SingleTrackBackend,
        }

        impl $(<$t>)? $name $(<$t>)? {
            $(#[$ctor_meta])*
            $ctor_vis const fn $ctor($($args)*) -> Self {
                Self {
                    $($own)*
                    steer_range: ::kinetics2d_state::RangeSpec::Unbounded,
                    speed_range: ::kinetics2d_state::RangeSpec::Unbounded,
                    accel_range: ::kinetics2d_state::RangeSpec::Unbounded,
                    interval: $crate::DEFAULT_INTERVAL_MS,
                    delta_t: None,
                    backend: $crate::SingleTrackBackend::Rk4,
                }
            }

            /// The core a model of these parameters holds: the ranges read by the single-track
            /// rule ([`RangeKind::Symmetric`](::kinetics2d_state::RangeKind::Symmetric)) and
            /// `rule`, the interval and the normalised `delta_t`.
            ///
            /// # Errors
            /// As [`ModelCore::new`](::kinetics2d_state::ModelCore::new).
            pub fn model_core(
                self,
                rule: ::kinetics2d_state::RangeRule,
            ) -> ::kinetics2d_state::Result<::kinetics2d_state::ModelCore<Self>> {
                let ranges = [self.steer_range, self.speed_range, self.accel_range];
                let (interval, delta_t) = (self.interval, self.delta_t);
                ::kinetics2d_state::ModelCore::new(
                    self,
                    (::kinetics2d_state::RangeKind::Symmetric, rule),
                    ranges,
                    interval,
                    delta_t,
                )
            }
        }

        impl $(<$t>)? $crate::SingleTrackParams for $name $(<$t>)? {
            fn with_ranges(
                mut self,
                [steer, speed, accel]: [::kinetics2d_state::RangeSpec; 3],
            ) -> Self {
                (self.steer_range, self.speed_range, self.accel_range) = (steer, speed, accel);
                self
            }

            fn with_integration(
                mut self,
                backend: $crate::SingleTrackBackend,
                delta_t: Option<i64>,
            ) -> Self {
                (self.backend, self.delta_t) = (backend, delta_t);
                self
            }
        }
    };
}

/// The fields every single-track model's params share ([`single_track_params!`](crate::single_track_params)
/// implements it), for code that sets them on any of the models' params (a test building
/// every model with given ranges, say).
pub trait SingleTrackParams: Sized {
    /// These params with the ranges `[steer_range, speed_range, accel_range]` (rad, m/s, m/s²).
    #[must_use]
    fn with_ranges(self, ranges: [kinetics2d_state::RangeSpec; 3]) -> Self;

    /// These params with `backend` and the requested sub-step `delta_t` (ms; `None` is 5 ms).
    #[must_use]
    fn with_integration(self, backend: crate::SingleTrackBackend, delta_t: Option<i64>) -> Self;
}

/// Declares, inside a params struct's `impl` block, `commonroad_vehicle(id)`: the `CommonRoad`
/// preset of vehicle `id` (1, 2 or 3) from the struct's `const fn`s `ford_escort`, `bmw_320i`
/// and `vw_vanagon`, or `None`.
#[macro_export]
macro_rules! commonroad_vehicle_by_id {
    () => {
        /// `CommonRoad` vehicle `id` (1, 2 or 3), or `None`.
        #[must_use]
        pub const fn commonroad_vehicle(id: u8) -> Option<Self> {
            match id {
                1 => Some(Self::ford_escort()),
                2 => Some(Self::bmw_320i()),
                3 => Some(Self::vw_vanagon()),
                _ => None,
            }
        }
    };
}

#[cfg(test)]
mod tests {
    use kinetics2d_state::Error;

    use super::*;

    #[test]
    fn checks_name_the_first_field_that_fails_in_order() {
        assert_eq!(check_axles(1.2, 1.6), Ok(()));
        let lf = check_axles(f64::NAN, -1.0).unwrap_err();
        assert!(matches!(lf, Error::NonFinite { field: "lf", .. }), "{lf:?}");
        let lr = check_axles(1.2, 0.0).unwrap_err();
        assert!(
            matches!(lr, Error::NotPositive { field: "lr", .. }),
            "{lr:?}"
        );
        assert_eq!(check_mass(1200.0, 0.0), Ok(()));
        let mass = check_mass(0.0, -1.0).unwrap_err();
        assert!(
            matches!(mass, Error::NotPositive { field: "mass", .. }),
            "{mass:?}"
        );
        let height = check_mass(1200.0, -0.5).unwrap_err();
        assert!(
            matches!(
                height,
                Error::Negative {
                    field: "mass_height",
                    ..
                }
            ),
            "{height:?}"
        );
    }
}
