//! What a model's verification cannot check: the words the command line prints on stderr
//! (and Python warns) when a range is missing, so that "valid" is never read as "checked".
//!
//! Each model's checks need ranges (the model crates' `verify.rs`):
//! - the speed check of every model needs `speed_range`;
//! - the point mass checks the acceleration and the velocity change against `accel_range`;
//!   without it any acceleration that reproduces the state is accepted;
//! - the kinematic and dynamic single-track models check the implied acceleration against
//!   `accel_range`; the drift model, without it, only against the tires' friction limit plus
//!   each state's recorded `accel`;
//! - the kinematic model bounds the heading change by the largest steering angle of
//!   `steer_range` (without one, or with one reaching ±π/2, by the geometric limit `1/lr`);
//!   the drift model checks headings only with a steering range inside ±π/2; the dynamic
//!   model has no heading bound at all (its linear tires do not saturate), so steering and
//!   headings are never checked.
//!
//! The table is keyed by the model's name ([`kinetics2d_state::PhysicsModel::NAME`]) and
//! reached through [`crate::Verifier::unchecked_notes`]; a model of another name gets the
//! generic words (no speed, acceleration or steering check without its range).

use core::f64::consts::FRAC_PI_2;

use kinetics2d_state::{Bounds, VehicleLimits};

/// Whether the largest `|δ|` of a steering range lies inside ±π/2 (only then does it bound
/// `tan δ`).
fn inside_quarter_turn(steer: Bounds) -> bool {
    steer.min().abs().max(steer.max().abs()) < FRAC_PI_2
}

/// The notes for the model called `model` with `limits`: one sentence per check that cannot
/// fire, starting with the missing range's name (`no accel_range: accelerations are not
/// checked`).
///
/// ```
/// use kinetics2d_state::{Bounds, VehicleLimits};
/// use kinetics2d_verify::unchecked_notes;
///
/// let limits = VehicleLimits { steer: None, speed: Bounds::new("speed", 0.0, 30.0).ok(), accel: None };
/// assert_eq!(
///     unchecked_notes("single_track_kinematics", &limits),
///     [
///         "no accel_range: accelerations are not checked",
///         "no steer_range: steering angles are not checked (headings only against the \
///          kinematic limit of a ±90° steer)",
///     ]
/// );
/// ```
#[must_use]
pub fn unchecked_notes(model: &str, limits: &VehicleLimits) -> Vec<String> {
    let mut notes = Vec::new();
    if limits.speed.is_none() {
        notes.push("no speed_range: speeds are not checked");
    }
    let steer_bounded = limits.steer.is_some_and(inside_quarter_turn);
    match model {
        "point_mass" => {
            if limits.accel.is_none() {
                notes.push(
                    "no accel_range: accelerations and velocity changes are not checked (any \
                     acceleration that reproduces the state is accepted)",
                );
            }
        }
        "single_track_kinematics" => {
            if limits.accel.is_none() {
                notes.push("no accel_range: accelerations are not checked");
            }
            match limits.steer {
                None => notes.push(
                    "no steer_range: steering angles are not checked (headings only against \
                     the kinematic limit of a ±90° steer)",
                ),
                Some(_) if !steer_bounded => notes.push(
                    "steer_range reaches ±π/2: headings are checked only against the \
                     kinematic limit of a ±90° steer",
                ),
                Some(_) => {}
            }
        }
        "single_track_dynamics" => {
            if limits.accel.is_none() {
                notes.push("no accel_range: accelerations are not checked");
            }
            notes.push(
                "single_track_dynamics: steering angles and headings are not checked (its \
                 verification has no heading bound; steer_range only clips actions)",
            );
        }
        "single_track_drift" => {
            if limits.accel.is_none() {
                notes.push(
                    "no accel_range: accelerations are checked only against the tires' \
                     friction limit plus each state's recorded accel",
                );
            }
            match limits.steer {
                None => notes.push("no steer_range: headings are not checked"),
                Some(_) if !steer_bounded => {
                    notes.push("steer_range reaches ±π/2: headings are not checked");
                }
                Some(_) => {}
            }
        }
        _ => {
            if limits.accel.is_none() {
                notes.push("no accel_range: accelerations are not checked");
            }
            if limits.steer.is_none() {
                notes.push("no steer_range: steering angles are not checked");
            }
        }
    }
    notes.into_iter().map(str::to_owned).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(steer: Option<(f64, f64)>, speed: bool, accel: bool) -> VehicleLimits {
        let b = |lo, hi| Bounds::new("range", lo, hi).ok();
        VehicleLimits {
            steer: steer.and_then(|(lo, hi)| b(lo, hi)),
            speed: if speed { b(0.0, 30.0) } else { None },
            accel: if accel { b(-8.0, 3.0) } else { None },
        }
    }

    #[test]
    fn full_ranges_leave_nothing_unchecked_but_the_dynamic_heading() {
        let all = limits(Some((-0.5, 0.5)), true, true);
        for model in [
            "point_mass",
            "single_track_kinematics",
            "single_track_drift",
            "other",
        ] {
            assert!(unchecked_notes(model, &all).is_empty(), "{model}");
        }
        let notes = unchecked_notes("single_track_dynamics", &all);
        assert_eq!(notes.len(), 1);
        assert!(notes[0].contains("headings are not checked"));
    }

    #[test]
    fn each_missing_range_is_named() {
        let none = limits(None, false, false);
        for model in [
            "point_mass",
            "single_track_kinematics",
            "single_track_dynamics",
            "single_track_drift",
            "other",
        ] {
            let notes = unchecked_notes(model, &none);
            assert!(
                notes[0].starts_with("no speed_range: "),
                "{model}: {notes:?}"
            );
            assert!(
                notes[1].starts_with("no accel_range: "),
                "{model}: {notes:?}"
            );
            let steer = notes.iter().any(|n| n.contains("steer"));
            assert_eq!(steer, model != "point_mass", "{model}: {notes:?}");
        }
        let wide = limits(Some((-2.0, 2.0)), true, true);
        assert_eq!(
            unchecked_notes("single_track_drift", &wide),
            ["steer_range reaches ±π/2: headings are not checked"]
        );
    }
}
