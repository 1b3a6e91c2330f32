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
/// the acceleration, `β` and the yaw rate per unit speed `cos β · tan δ / (lf + lr)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KinematicInput {
    /// Longitudinal acceleration `v̇`, m/s².
    pub accel: f64,
    /// Slip angle β, rad.
    pub beta: f64,
    /// Yaw rate per unit speed, `cos β · tan δ / L`, 1/m.
    pub yaw_per_speed: f64,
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
        }
    }

    /// The same constants with another acceleration (e.g. 0 while the speed is held at a
    /// limit).
    #[must_use]
    #[inline]
    pub fn with_accel(self, accel: f64) -> Self {
        Self { accel, ..self }
    }
}

/// `d/dt [x, y, φ, v] = [v cos(φ+β), v sin(φ+β), v cos β tan δ / L, a]`.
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
    [v * cos, v * sin, v * input.yaw_per_speed, input.accel]
}
