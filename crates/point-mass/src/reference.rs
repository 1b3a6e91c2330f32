//! The reference step of the point mass, the oracle of the tests: the newton backend's closed
//! form (the model's own: it has no faster form) and the euler backend's sub-steps with the
//! "was the speed clipped" test on the norm of the new velocity, where the model's step
//! compares squared speeds. `tests/fast_path.rs` holds the model's step to it.

use kinetics2d_state::{DVec2, PhysicsModel, Result, State, Step};

use crate::motion::{clip_thresholds, norm};
use crate::{PointMass, PointMassBackend};

impl PointMass {
    /// [`PhysicsModel::step`] with the reference motion in place of the model's (the same
    /// validation, clipping and output): what the tests compare the model's step with.
    #[doc(hidden)]
    pub fn step_reference(
        &self,
        state: &State,
        action: DVec2,
        interval: Option<u32>,
    ) -> Result<Step<DVec2>> {
        let (lo, hi) = self.limits().speed.map_or((0.0, 0.0), clip_thresholds);
        self.step_with(state, action, interval, |p, v, heading, a, steps| {
            if self.params().backend == PointMassBackend::Newton {
                return self.motion(p, v, heading, a, steps);
            }
            let clipped = |v: DVec2| {
                let speed = norm(v);
                speed > hi || speed < lo
            };
            let v0 = self.clamp_velocity(v, heading);
            self.euler(p, v0, heading, a, steps, clipped)
        })
    }
}
