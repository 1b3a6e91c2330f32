//! One sample of a traffic participant.

use glam::DVec2;

use crate::error::{Result, check_finite};

/// The state of a traffic participant at one frame.
///
/// Units: `frame` in integer milliseconds, positions in m, angles in rad, speeds in m/s,
/// accelerations in m/s², wheel speeds in rad/s.
///
/// `velocity` and `speed` are both stored: the point mass reads the velocity vector, the
/// single-track models read the (signed) speed and report `velocity` along the direction of
/// motion `heading + slip_angle`. [`State::new`] keeps the two consistent.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
pub struct State {
    /// Time stamp, ms.
    pub frame: i64,
    /// Position of the reference point, m.
    pub position: DVec2,
    /// Heading (yaw angle) of the body, rad; models report it in `[0, 2π)`.
    pub heading: f64,
    /// Velocity of the reference point, m/s.
    pub velocity: DVec2,
    /// Speed, m/s. Signed for the single-track models (negative when reversing); the
    /// norm of `velocity` for the point mass.
    pub speed: f64,
    /// Longitudinal acceleration applied over the step that produced this state, m/s²
    /// (signed; for the point mass the norm of `acceleration`). 0 for an initial state.
    pub accel: f64,
    /// Acceleration vector applied over the step that produced this state, m/s²
    /// (`accel` along the heading for the single-track models). Zero for an initial state.
    pub acceleration: DVec2,
    /// Yaw rate, rad/s. Carried by the dynamic and drift models; `None` lets them start from
    /// the kinematic value.
    pub yaw_rate: Option<f64>,
    /// Slip angle β of the velocity against the heading, rad. `None` lets the dynamic models
    /// start from the kinematic value.
    pub slip_angle: Option<f64>,
    /// Front wheel angular speed, rad/s (drift model). `None`: rolling without slip.
    pub omega_front: Option<f64>,
    /// Rear wheel angular speed, rad/s (drift model). `None`: rolling without slip.
    pub omega_rear: Option<f64>,
}

impl State {
    /// A state at `frame` (ms), position `(x, y)` (m), `heading` (rad) and `speed` (m/s),
    /// with the velocity along the heading and everything optional unset.
    #[must_use]
    pub fn new(frame: i64, x: f64, y: f64, heading: f64, speed: f64) -> Self {
        Self {
            frame,
            position: DVec2::new(x, y),
            heading,
            velocity: DVec2::new(speed * heading.cos(), speed * heading.sin()),
            speed,
            accel: 0.0,
            acceleration: DVec2::ZERO,
            yaw_rate: None,
            slip_angle: None,
            omega_front: None,
            omega_rear: None,
        }
    }

    /// Sets the velocity vector (m/s) and the speed to its norm.
    #[must_use]
    pub fn with_velocity(mut self, velocity: DVec2) -> Self {
        self.velocity = velocity;
        self.speed = velocity.length();
        self
    }

    /// Sets the yaw rate, rad/s.
    #[must_use]
    pub fn with_yaw_rate(mut self, yaw_rate: f64) -> Self {
        self.yaw_rate = Some(yaw_rate);
        self
    }

    /// Sets the slip angle, rad.
    #[must_use]
    pub fn with_slip_angle(mut self, slip_angle: f64) -> Self {
        self.slip_angle = Some(slip_angle);
        self
    }

    /// Sets the front and rear wheel speeds, rad/s.
    #[must_use]
    pub fn with_wheel_speeds(mut self, omega_front: f64, omega_rear: f64) -> Self {
        self.omega_front = Some(omega_front);
        self.omega_rear = Some(omega_rear);
        self
    }

    /// x coordinate, m.
    #[must_use]
    #[inline]
    pub fn x(&self) -> f64 {
        self.position.x
    }

    /// y coordinate, m.
    #[must_use]
    #[inline]
    pub fn y(&self) -> f64 {
        self.position.y
    }

    /// Checks that every number is finite.
    ///
    /// # Errors
    /// [`crate::Error::NonFinite`] naming the first non-finite field (`x`, `y`, `heading`,
    /// `vx`, `vy`, `speed`, `accel`, `ax`, `ay`, `yaw_rate`, `slip_angle`, `omega_front`,
    /// `omega_rear`).
    pub fn validate(&self) -> Result<()> {
        // `v · 0` is ±0 for every finite `v` and NaN for ±∞ and NaN, so the sum is zero exactly
        // when every number is finite: one branch on the common path, the field named below.
        let opt = |v: Option<f64>| v.unwrap_or(0.0) * 0.0;
        let probe = self.position.x * 0.0
            + self.position.y * 0.0
            + self.heading * 0.0
            + self.velocity.x * 0.0
            + self.velocity.y * 0.0
            + self.speed * 0.0
            + self.accel * 0.0
            + self.acceleration.x * 0.0
            + self.acceleration.y * 0.0
            + opt(self.yaw_rate)
            + opt(self.slip_angle)
            + opt(self.omega_front)
            + opt(self.omega_rear);
        if probe == 0.0 {
            return Ok(());
        }
        check_finite("x", self.position.x)?;
        check_finite("y", self.position.y)?;
        check_finite("heading", self.heading)?;
        check_finite("vx", self.velocity.x)?;
        check_finite("vy", self.velocity.y)?;
        check_finite("speed", self.speed)?;
        check_finite("accel", self.accel)?;
        check_finite("ax", self.acceleration.x)?;
        check_finite("ay", self.acceleration.y)?;
        for (field, value) in [
            ("yaw_rate", self.yaw_rate),
            ("slip_angle", self.slip_angle),
            ("omega_front", self.omega_front),
            ("omega_rear", self.omega_rear),
        ] {
            if let Some(v) = value {
                check_finite(field, v)?;
            }
        }
        Ok(())
    }
}

impl State {
    /// Checks a model's output: every number finite, or [`crate::Error::Overflow`] naming the
    /// first field that is not (a finite input so large that the arithmetic overflowed).
    ///
    /// # Errors
    /// [`crate::Error::Overflow`].
    pub fn validate_output(self) -> Result<Self> {
        self.validate().map(|()| self).map_err(|e| match e {
            crate::Error::NonFinite { field, .. } => crate::Error::Overflow { field },
            other => other,
        })
    }

    /// A single-track model's output at `frame` from `[x, y, φ, v]`: the heading wrapped to
    /// `[0, 2π)`, the signed speed `v` with the velocity `v (cos θ, sin θ)` along the direction
    /// of motion θ (`motion` = `(sin θ, cos θ)`), the acceleration `accel` along the heading
    /// (`along` = `(sin φ, cos φ)`; the models compute both with their own trigonometry), and
    /// the yaw rate and slip angle `[φ̇, β]`, checked by [`State::validate_output`].
    ///
    /// # Errors
    /// [`crate::Error::Overflow`].
    #[inline]
    pub fn single_track(
        frame: i64,
        [x, y, heading, v]: [f64; 4],
        (sin_m, cos_m): (f64, f64),
        (sin_h, cos_h): (f64, f64),
        accel: f64,
        [yaw_rate, slip_angle]: [f64; 2],
    ) -> Result<Self> {
        State {
            frame,
            position: DVec2::new(x, y),
            heading: crate::wrap_to_two_pi(heading),
            velocity: DVec2::new(v * cos_m, v * sin_m),
            speed: v,
            accel,
            acceleration: DVec2::new(accel * cos_h, accel * sin_h),
            yaw_rate: Some(yaw_rate),
            slip_angle: Some(slip_angle),
            omega_front: None,
            omega_rear: None,
        }
        .validate_output()
    }

    /// The same (already checked) state with the wheel speeds `front` and `rear` (rad/s): a
    /// drift model's output. Only the two new values are checked, as
    /// [`State::validate_output`] would check them (the rest was checked when `self` was built).
    ///
    /// # Errors
    /// [`crate::Error::Overflow`] naming `omega_front` or `omega_rear`.
    #[inline]
    pub fn with_wheels(self, front: f64, rear: f64) -> Result<Self> {
        for (field, value) in [("omega_front", front), ("omega_rear", rear)] {
            if !value.is_finite() {
                return Err(crate::Error::Overflow { field });
            }
        }
        Ok(State {
            omega_front: Some(front),
            omega_rear: Some(rear),
            ..self
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Error;

    #[test]
    fn new_keeps_velocity_along_heading() {
        let s = State::new(0, 1.0, 2.0, core::f64::consts::FRAC_PI_2, 3.0);
        assert!(s.velocity.abs_diff_eq(DVec2::new(0.0, 3.0), 1e-15));
        assert_eq!((s.x(), s.y()), (1.0, 2.0));
        assert_eq!(s.yaw_rate, None);
    }

    #[test]
    fn with_velocity_sets_speed() {
        let s = State::new(0, 0.0, 0.0, 0.0, 0.0).with_velocity(DVec2::new(3.0, 4.0));
        assert_eq!(s.speed, 5.0);
    }

    #[test]
    fn validate_names_the_field() {
        let s = State::new(0, 0.0, 0.0, 0.0, 1.0).with_yaw_rate(f64::NAN);
        assert!(matches!(
            s.validate(),
            Err(Error::NonFinite {
                field: "yaw_rate",
                ..
            })
        ));
        let mut s = State::new(0, 0.0, 0.0, 0.0, 1.0);
        s.position.y = f64::INFINITY;
        assert!(matches!(
            s.validate(),
            Err(Error::NonFinite { field: "y", .. })
        ));
        assert!(
            State::new(0, 0.0, 0.0, 0.0, 1.0)
                .with_wheel_speeds(1.0, 2.0)
                .validate()
                .is_ok()
        );
    }
}
