//! The right-hand side of the kinematic single-track model (Kong et al. 2015), as a pure
//! function over `[x, y, φ, v]`.
//!
//! The trigonometry is `kinetics2d-math`'s (within 2 ulp of std, vectorizable), so the same
//! functions serve the scalar step and the structure-of-arrays batch with identical bits.

use kinetics2d_math::{atan, cos, sin_cos, tan};

/// Index of x (m) in the state array.
pub const X: usize = 0;
/// Index of y (m) in the state array.
pub const Y: usize = 1;
/// Index of the heading φ (rad) in the state array.
pub const HEADING: usize = 2;
/// Index of the signed speed v (m/s) in the state array.
pub const SPEED: usize = 3;

/// The slip angle of the reference point, `β = atan(lr / (lf + lr) · tan δ)`, rad.
#[must_use]
#[inline]
pub fn slip_angle(lf: f64, lr: f64, steer: f64) -> f64 {
    atan(lr / (lf + lr) * tan(steer))
}

/// The quantities of the right-hand side that are constant over a step (the action is held):
/// the acceleration, `β`, the yaw rate per unit speed `cos β · tan δ / (lf + lr)` and the grip
/// cap of the yaw rate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KinematicInput {
    /// Longitudinal acceleration `v̇`, m/s².
    pub accel: f64,
    /// Slip angle β, rad.
    pub beta: f64,
    /// Yaw rate per unit speed, `cos β · tan δ / L`, 1/m.
    pub yaw_per_speed: f64,
    /// The lateral-acceleration cap `μ g` of the yaw rate, m/s² (tactics2d 0.1.9's `mu`):
    /// forward, `|φ̇| ≤ μ g / v`; `+∞` without a cap.
    pub grip: f64,
}

impl KinematicInput {
    /// The step constants for axle distances `lf`, `lr` (m), acceleration `accel` (m/s²) and
    /// steering angle `steer` (rad). β and the trigonometry of δ are computed here, once.
    #[must_use]
    #[inline(always)]
    pub fn new(lf: f64, lr: f64, accel: f64, steer: f64) -> Self {
        let wheel_base = lf + lr;
        let tan_steer = tan(steer);
        let beta = atan(lr / wheel_base * tan_steer);
        Self {
            accel,
            beta,
            yaw_per_speed: tan_steer * cos(beta) / wheel_base,
            grip: f64::INFINITY,
        }
    }

    /// The same constants with the yaw rate capped at `|φ̇| ≤ grip / v` forward (`grip = μ g`,
    /// m/s²; `+∞`: no cap).
    #[must_use]
    #[inline]
    pub fn with_grip(self, grip: f64) -> Self {
        Self { grip, ..self }
    }

    /// The yaw rate at speed `v`, rad/s: `v cos β tan δ / L`, clipped forward to `±grip / v`
    /// (tactics2d 0.1.9's grip limit; reversing and standing are not capped). Without a cap
    /// exactly `v · yaw_per_speed`.
    #[must_use]
    #[inline(always)]
    pub fn yaw_rate(&self, v: f64) -> f64 {
        let w = v * self.yaw_per_speed;
        if v > 0.0 {
            // Comparisons, not `f64::clamp` (which panics on a NaN bound: an overflowing input
            // makes `grip / v` NaN, and the step then reports the overflow).
            let cap = self.grip / v;
            if w > cap {
                cap
            } else if w < -cap {
                -cap
            } else {
                w
            }
        } else {
            w
        }
    }

    /// Whether the grip cap leaves the yaw rate alone at every speed of magnitude at most
    /// `v_max`: `v_max² |cos β tan δ / L| ≤ μ g`, with room for the rounding of the cap's
    /// division (so [`KinematicInput::yaw_rate`] is then `v · yaw_per_speed` exactly).
    #[must_use]
    #[inline(always)]
    pub fn grip_idle(&self, v_max: f64) -> bool {
        v_max * v_max * self.yaw_per_speed.abs() * (1.0 + 1e-12) <= self.grip
    }

    /// The same constants with another acceleration (e.g. 0 while the speed is held at a
    /// limit).
    #[must_use]
    #[inline]
    pub fn with_accel(self, accel: f64) -> Self {
        Self { accel, ..self }
    }
}

/// `d/dt [x, y, φ, v] = [v cos(φ+β), v sin(φ+β), v cos β tan δ / L, a]`, the yaw rate capped
/// by the grip ([`KinematicInput::yaw_rate`]).
///
/// ```
/// use kinetics2d_single_track_kinematics::{KinematicInput, rhs};
/// let input = KinematicInput::new(1.4, 1.4, 1.0, 0.0);
/// assert_eq!(rhs(&[0.0, 0.0, 0.0, 2.0], &input), [2.0, 0.0, 0.0, 1.0]);
/// ```
#[must_use]
#[inline(always)]
pub fn rhs(state: &[f64; 4], input: &KinematicInput) -> [f64; 4] {
    let v = state[SPEED];
    let (sin, cos) = sin_cos(state[HEADING] + input.beta);
    [v * cos, v * sin, input.yaw_rate(v), input.accel]
}
