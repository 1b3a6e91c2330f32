//! Speeds and headings derived from positions, with the noise they carry into the checks.
//!
//! Datasets that record positions alone (most pedestrian sets, `LiDAR` and camera tracks) have no
//! heading or speed to verify. [`derive_states`] makes them from the positions by central
//! differences, `d_k = (p[k+1] − p[k−1]) / (t[k+1] − t[k−1])` (one-sided at a track's ends),
//! speed `|d_k|`, heading the direction of `d_k`, held at the previous heading below a speed
//! (at a track's start: the first heading above it). It also returns, per state, the noise the
//! derived values carry, so that a check of derived states stays sound
//! (docs/verification.md, "Verifying a recorded dataset"):
//!
//! - **velocity**: with `h₋`, `h₊` the intervals to the neighbours used (0 at an end),
//!   `H = h₋ + h₊`, position noise `δp` and a bound `A` on the true `|p''|`,
//!   `|d_k − v(t_k)| ≤ e_k = 2δp/H + A (h₋² + h₊²)/(2H)` (Taylor: `p(t_k ± h) = p(t_k) ± v h + R`,
//!   `|R| ≤ A h²/2`; each recorded position moves the difference by at most `δp`);
//! - **speed**: `||d_k| − |v(t_k)|| ≤ e_k`;
//! - **heading**: the direction of `d_k` is within `asin(e_k/|d_k|)` of the direction of travel
//!   (where `|d_k| > e_k`), and the direction of travel within the model's
//!   [`MotionBounds::direction_offset`] of the heading (0 for the point mass, the largest slip
//!   angle for the kinematic model); a held heading, or one where `|d_k| ≤ e_k`, is not
//!   measured (`+∞`).
//!
//! The derived values assume forward motion (a derived speed is never negative). The bound `A`
//! is the model's own ([`MotionBounds::accel`], which every motion of the model obeys: the
//! point mass's acceleration limit) or a bound the caller states about the participant.

use kinetics2d_state::{DVec2, State};

use crate::noise::Noise;

/// What every motion of a model allows of its reference point's path, for deriving speeds and
/// headings from positions ([`crate::Verifier::motion_bounds`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionBounds {
    /// The largest `|p''|`, m/s², of the reference point on any motion of the model, where the
    /// model bounds it (the point mass: its acceleration limit; a single-track model: the
    /// largest `hypot(a, v² g)` over its ranges, loose at high speeds). `None`: unbounded.
    pub accel: Option<f64>,
    /// The largest angle, rad, between the heading and the direction of travel of a forward
    /// motion (the point mass: 0; the kinematic model: its largest slip angle). `None`: not
    /// bounded (a heading derived from the direction of travel is then not a measurement).
    pub direction_offset: Option<f64>,
}

impl MotionBounds {
    /// Nothing known: derived speeds and headings carry unbounded noise.
    pub const UNKNOWN: Self = Self {
        accel: None,
        direction_offset: None,
    };
}

/// How [`derive_states`] works.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DeriveOptions {
    /// Below this derived speed, m/s, the heading is held (the previous one). Default: 0.2.
    pub hold_speed: f64,
    /// The bound `A` on the true `|p''|`, m/s², used for the noise of the derived values.
    /// `f64::INFINITY`: unknown (derived speeds and headings are then not measurements).
    pub accel: f64,
    /// The largest angle between heading and direction of travel, rad
    /// ([`MotionBounds::direction_offset`]); `f64::INFINITY` when not bounded.
    pub direction_offset: f64,
    /// The position noise of the recorded positions, m (`Noise::position`).
    pub position_noise: f64,
}

impl Default for DeriveOptions {
    fn default() -> Self {
        Self {
            hold_speed: 0.2,
            accel: f64::INFINITY,
            direction_offset: f64::INFINITY,
            position_noise: 0.0,
        }
    }
}

impl DeriveOptions {
    /// The options for a model's [`MotionBounds`], position noise `position_noise` (m) and the
    /// default hold speed; `accel` replaces the model's bound on `|p''|` when given.
    #[must_use]
    pub fn for_model(bounds: MotionBounds, position_noise: f64, accel: Option<f64>) -> Self {
        Self {
            accel: accel.or(bounds.accel).unwrap_or(f64::INFINITY),
            direction_offset: bounds.direction_offset.unwrap_or(f64::INFINITY),
            position_noise,
            ..Self::default()
        }
    }
}

/// Replaces the velocity, speed and heading of every state of one track (frames increasing)
/// by those derived from the positions, and returns per state the noise they carry (only
/// `speed` and `heading` are set; add it to the dataset's noise with [`Noise::plus`]).
///
/// A track of one state gets zero velocity and unmeasured speed and heading.
///
/// ```
/// use kinetics2d_state::State;
/// use kinetics2d_verify::derive::{DeriveOptions, derive_states};
/// // Walking east at 1 m/s, positions every 400 ms.
/// let mut states: Vec<State> =
///     (0..4).map(|k| State::new(400 * k, 0.4 * k as f64, 0.0, 0.0, 0.0)).collect();
/// let options = DeriveOptions { accel: 3.0, direction_offset: 0.0, position_noise: 0.05, ..DeriveOptions::default() };
/// let noise = derive_states(&mut states, &options);
/// assert!((states[1].speed - 1.0).abs() < 1e-12 && states[1].heading == 0.0);
/// // Inside: 2·0.05/0.8 + 3·(0.16 + 0.16)/1.6 = 0.725 m/s; at the ends 0.25 + 0.6 = 0.85 m/s.
/// assert!((noise[1].speed - 0.725).abs() < 1e-12 && (noise[0].speed - 0.85).abs() < 1e-12);
/// assert!((noise[1].heading - (0.725f64).asin()).abs() < 1e-12);
/// ```
#[must_use]
pub fn derive_states(states: &mut [State], options: &DeriveOptions) -> Vec<Noise> {
    let n = states.len();
    let unknown = Noise {
        speed: f64::INFINITY,
        heading: f64::INFINITY,
        ..Noise::NONE
    };
    if n < 2 {
        for s in states.iter_mut() {
            s.velocity = DVec2::ZERO;
            s.speed = 0.0;
        }
        return vec![unknown; n];
    }
    let sec = |a: &State, b: &State| (b.frame - a.frame) as f64 / 1000.0;
    let mut velocities = Vec::with_capacity(n);
    let mut noise = Vec::with_capacity(n);
    for k in 0..n {
        let (lo, hi) = (k.saturating_sub(1), (k + 1).min(n - 1));
        let h_minus = if k > 0 {
            sec(&states[k - 1], &states[k])
        } else {
            0.0
        };
        let h_plus = if k + 1 < n {
            sec(&states[k], &states[k + 1])
        } else {
            0.0
        };
        let span = h_minus + h_plus;
        if span.is_nan() || span <= 0.0 {
            // Frames that do not increase (refused by every reader before): nothing derived.
            velocities.push(DVec2::ZERO);
            noise.push(unknown);
            continue;
        }
        let d = (states[hi].position - states[lo].position) / span;
        let motion = if options.accel.is_finite() {
            options.accel * (h_minus * h_minus + h_plus * h_plus) / (2.0 * span)
        } else {
            f64::INFINITY
        };
        let e = 2.0 * options.position_noise / span + motion;
        velocities.push(d);
        noise.push(Noise {
            speed: e,
            heading: f64::INFINITY,
            ..Noise::NONE
        });
    }
    // Headings: the direction of the derived velocity, held below the hold speed (at the start
    // of the track, the first heading above it).
    let first_fast = velocities
        .iter()
        .find(|d| d.length() >= options.hold_speed && d.length() > 0.0)
        .map_or(0.0, |d| d.y.atan2(d.x).rem_euclid(core::f64::consts::TAU));
    let mut heading = first_fast;
    for ((s, d), e) in states.iter_mut().zip(&velocities).zip(&mut noise) {
        let speed = d.length();
        if speed >= options.hold_speed && speed > 0.0 {
            heading = d.y.atan2(d.x).rem_euclid(core::f64::consts::TAU);
            if e.speed < speed {
                e.heading = (e.speed / speed).asin() + options.direction_offset;
            }
        }
        s.velocity = *d;
        s.speed = speed;
        s.heading = heading;
    }
    noise
}

#[cfg(test)]
#[allow(clippy::cast_possible_truncation, clippy::cast_possible_wrap)]
mod tests {
    use super::*;

    #[test]
    fn a_curved_walk_is_within_the_derived_bounds() {
        // p(t) = (R sin ωt, R (1 − cos ωt)) with |p''| = R ω²: the derived velocity must lie
        // within e_k of the true one, at uneven intervals.
        let (r, w): (f64, f64) = (5.0, 0.6);
        let times = [0.0, 0.3, 0.7, 0.8, 1.3, 1.5, 2.4];
        let mut states: Vec<State> = times
            .iter()
            .map(|&t| {
                State::new(
                    (t * 1000.0) as i64,
                    r * (w * t).sin(),
                    r * (1.0 - (w * t).cos()),
                    0.0,
                    0.0,
                )
            })
            .collect();
        let options = DeriveOptions {
            accel: r * w * w,
            direction_offset: 0.0,
            ..DeriveOptions::default()
        };
        let noise = derive_states(&mut states, &options);
        for ((s, e), &t) in states.iter().zip(&noise).zip(&times) {
            let v = DVec2::new(r * w * (w * t).cos(), r * w * (w * t).sin());
            assert!((s.velocity - v).length() <= e.speed, "{t}: {s:?} {e:?}");
            let off = crate::heading_change(s.heading, v.y.atan2(v.x)).abs();
            assert!(off <= e.heading, "{t}: {off} {e:?}");
        }
    }

    #[test]
    fn slow_states_hold_the_heading_and_measure_none() {
        let xs = [0.0, 0.0, 0.01, 1.0, 2.0, 2.01];
        let mut states: Vec<State> = xs
            .iter()
            .enumerate()
            .map(|(k, &x)| State::new(1000 * k as i64, x, x, 0.0, 0.0))
            .collect();
        let noise = derive_states(
            &mut states,
            &DeriveOptions {
                accel: 1.0,
                direction_offset: 0.1,
                ..DeriveOptions::default()
            },
        );
        // Held at the first fast heading (π/4) from the start.
        assert!(
            states
                .iter()
                .all(|s| (s.heading - core::f64::consts::FRAC_PI_4).abs() < 1e-12)
        );
        assert!(noise[0].heading.is_infinite() && noise[1].heading.is_infinite());
        assert!(noise[3].heading.is_finite());
        let mut one = [State::new(0, 1.0, 2.0, 0.5, 3.0)];
        let noise = derive_states(&mut one, &DeriveOptions::default());
        assert_eq!(one[0].speed, 0.0);
        assert!(noise[0].speed.is_infinite());
    }
}
