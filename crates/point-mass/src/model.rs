//! The point mass: construction and `step` (the motion: `motion.rs`; the reference step:
//! `reference.rs`; verification: `verify.rs`).

use kinetics2d_integrate::{Schedule, begin_step};
use kinetics2d_state::{
    DVec2, ModelCore, PhysicsModel, RangeKind, RangeRule, RangeSpec, Result, State, Step,
    wrap_to_two_pi,
};
use kinetics2d_verify::Tolerance;

use crate::PointMassParams;
use crate::motion::norm;

/// A point mass (pedestrian) model. Build it with [`PhysicsModel::new`] or
/// [`PhysicsModel::new_strict`]; its speed and acceleration ranges bound magnitudes
/// ([`crate::VehicleLimits::speed`], [`crate::VehicleLimits::accel`]; it has no steering range).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    core: ModelCore<PointMassParams>,
    pub(crate) tolerance: Tolerance,
}

impl PointMass {
    /// The same model with other verification tolerances.
    #[must_use]
    pub fn with_tolerance(mut self, tolerance: Tolerance) -> Self {
        self.tolerance = tolerance;
        self
    }

    /// The acceleration clipped to `accel_range` by its norm, keeping its direction. A zero
    /// vector has no direction and stays zero.
    #[must_use]
    pub fn clip_accel(&self, accel: DVec2) -> DVec2 {
        let Some(range) = self.limits().accel else {
            return accel;
        };
        let norm = norm(accel);
        if norm == 0.0 || range.contains(norm) {
            return accel;
        }
        accel / norm * range.clamp(norm)
    }

    /// The velocity with its speed clamped onto `speed_range`, along its own direction (or along
    /// `heading` when it is zero and the range's minimum is positive).
    #[must_use]
    pub fn clamp_velocity(&self, velocity: DVec2, heading: f64) -> DVec2 {
        let Some(range) = self.limits().speed else {
            return velocity;
        };
        let speed = norm(velocity);
        if range.contains(speed) {
            return velocity;
        }
        let limit = range.clamp(speed);
        if speed == 0.0 {
            DVec2::new(limit * heading.cos(), limit * heading.sin())
        } else {
            velocity / speed * limit
        }
    }

    /// The step around the motion of `(position, velocity, heading)` under the clipped
    /// acceleration over the schedule: validation, clipping, the schedule and the output state,
    /// written once for [`PhysicsModel::step`] and the reference step (`crate::reference`).
    pub(crate) fn step_with(
        &self,
        state: &State,
        action: DVec2,
        interval: Option<u32>,
        motion: impl FnOnce(DVec2, DVec2, f64, DVec2, Schedule) -> (DVec2, DVec2, f64),
    ) -> Result<Step<DVec2>> {
        let (frame, schedule) = begin_step(self, state, &action, interval)?;
        let accel = self.clip_accel(action);
        let (position, velocity, heading) = motion(
            state.position,
            state.velocity,
            state.heading,
            accel,
            schedule,
        );
        let out = State {
            frame,
            position,
            heading: wrap_to_two_pi(heading),
            velocity,
            speed: norm(velocity),
            accel: norm(accel),
            acceleration: accel,
            yaw_rate: None,
            slip_angle: None,
            omega_front: None,
            omega_rear: None,
        };
        Ok(Step {
            state: out.validate_output()?,
            action: accel,
        })
    }
}

impl PhysicsModel for PointMass {
    type Action = DVec2;
    type Params = PointMassParams;

    const NAME: &'static str = "point_mass";

    /// # Errors
    /// [`Error::NonFinite`](crate::Error::NonFinite) for a non-finite range end,
    /// [`Error::InvalidMilliseconds`](crate::Error::InvalidMilliseconds) for an interval of 0, and
    /// with [`RangeRule::Strict`] [`Error::InvalidRange`](crate::Error::InvalidRange) wherever
    /// the lenient rule would drop or change a range (a negative number, a negative end, an empty
    /// pair).
    fn build(params: PointMassParams, rule: RangeRule) -> Result<Self> {
        let ranges = [RangeSpec::Unbounded, params.speed_range, params.accel_range];
        Ok(Self {
            core: ModelCore::new(
                params,
                (RangeKind::Magnitude, rule),
                ranges,
                params.interval,
                params.delta_t,
            )?,
            tolerance: Tolerance::default(),
        })
    }

    fn core(&self) -> &ModelCore<PointMassParams> {
        &self.core
    }

    fn step(&self, state: &State, action: DVec2, interval: Option<u32>) -> Result<Step<DVec2>> {
        self.step_with(state, action, interval, |p, v, heading, a, steps| {
            self.motion(p, v, heading, a, steps)
        })
    }
}
