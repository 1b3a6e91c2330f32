//! What a model's verification cannot check: the pieces of the words the command line prints
//! on stderr (and Python warns) when a range is missing, so that "valid" is never read as
//! "checked".
//!
//! Each model says what its own checks need in its `verify.rs`, by overriding
//! [`crate::Verifier::unchecked_notes`] (the notes live next to the checks they describe);
//! this module holds the sentences every model shares and the default for a model that does
//! not override: [`generic_notes`].

use core::f64::consts::FRAC_PI_2;

use kinetics2d_state::{Bounds, VehicleLimits};

/// Every model checks speeds against `speed_range` alone.
pub const NO_SPEED_RANGE: &str = "no speed_range: speeds are not checked";

/// Whether the largest `|δ|` of a steering range lies inside ±π/2 (only then does it bound
/// `tan δ`).
#[must_use]
pub fn inside_quarter_turn(steer: Bounds) -> bool {
    steer.min().abs().max(steer.max().abs()) < FRAC_PI_2
}

/// The notes of a model that does not say more: no speed, acceleration or steering check
/// without its range.
///
/// ```
/// use kinetics2d_state::{Bounds, VehicleLimits};
/// use kinetics2d_verify::coverage::generic_notes;
///
/// let limits = VehicleLimits { steer: None, speed: Bounds::new("speed", 0.0, 30.0).ok(), accel: None };
/// assert_eq!(
///     generic_notes(&limits),
///     [
///         "no accel_range: accelerations are not checked",
///         "no steer_range: steering angles are not checked",
///     ]
/// );
/// ```
#[must_use]
pub fn generic_notes(limits: &VehicleLimits) -> Vec<String> {
    RangeNotes {
        no_accel: "no accel_range: accelerations are not checked",
        no_steer: Some("no steer_range: steering angles are not checked"),
        wide_steer: None,
    }
    .notes(limits)
}

/// What a model's checks lose without each of its ranges, in the words of its notes:
/// [`NO_SPEED_RANGE`] for every model, then the model's own sentences.
#[derive(Debug, Clone, Copy)]
pub struct RangeNotes {
    /// The note without `accel_range`.
    pub no_accel: &'static str,
    /// The note without `steer_range` (`None`: a model without steering).
    pub no_steer: Option<&'static str>,
    /// The note for a steering range reaching ±π/2 ([`inside_quarter_turn`] false; `None`:
    /// such a range costs the checks nothing).
    pub wide_steer: Option<&'static str>,
}

impl RangeNotes {
    /// The notes for `limits`, in the order speed, acceleration, steering.
    #[must_use]
    pub fn notes(&self, limits: &VehicleLimits) -> Vec<String> {
        let mut notes = Vec::new();
        if limits.speed.is_none() {
            notes.push(NO_SPEED_RANGE);
        }
        if limits.accel.is_none() {
            notes.push(self.no_accel);
        }
        match limits.steer {
            None => notes.extend(self.no_steer),
            Some(r) if !inside_quarter_turn(r) => notes.extend(self.wide_steer),
            Some(_) => {}
        }
        notes.into_iter().map(str::to_owned).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_missing_range_is_named() {
        let b = |lo, hi| Bounds::new("range", lo, hi).ok();
        let none = VehicleLimits {
            steer: None,
            speed: None,
            accel: None,
        };
        let notes = generic_notes(&none);
        assert_eq!(notes.len(), 3);
        assert!(notes[0].starts_with("no speed_range: "));
        let all = VehicleLimits {
            steer: b(-0.5, 0.5),
            speed: b(0.0, 30.0),
            accel: b(-8.0, 3.0),
        };
        assert!(generic_notes(&all).is_empty());
        assert!(inside_quarter_turn(b(-1.5, 0.5).unwrap()));
        assert!(!inside_quarter_turn(b(-2.0, 0.5).unwrap()));
    }
}
