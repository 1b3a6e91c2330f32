//! The reference step of the kinematic model, the oracle of the tests (`tests/fast_path.rs`):
//! the schedule's sub-steps, each one step of the integrator over [`rhs`] (a full `sin_cos` per
//! stage); a speed limit reached inside a sub-step is reached exactly there ([`crossing_time`])
//! and ridden with `a = 0`. `crate::fast` is this step optimized.
//!
//! [`crossing_time`]: kinetics2d_integrate::crossing_time

use kinetics2d_integrate::{Integrator, ReferenceSubstep, ride_backend};
use kinetics2d_state::{PhysicsModel, Result, State, Step, VehicleAction};

use crate::SingleTrackKinematics;
use crate::rhs::{KinematicInput, SPEED, rhs};

impl SingleTrackKinematics {
    /// [`PhysicsModel::step`] with the reference integration in place of the fast one (the same
    /// validation, clipping and output): what the tests compare the model's step with.
    #[doc(hidden)]
    pub fn step_reference(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        let (backend, range) = (self.params().backend, self.limits().speed);
        self.step_with(state, action, interval, |x, schedule, input| {
            ride_backend(backend, x, SPEED, input.accel, range, schedule, input);
        })
    }
}

/// The reference sub-step (`substep` above) under the step's input.
impl ReferenceSubstep<4> for KinematicInput {
    #[inline]
    fn substep<I: Integrator>(&self, x: &mut [f64; 4], h: f64, crossing: Option<(f64, f64)>) {
        substep::<I>(x, self, h, crossing);
    }
}

/// One sub-step of `h` seconds whose speed reaches a limit after `t` seconds (`crossing`
/// `Some((t, limit))`, [`crossing_time`]) or never (`None`): the integrator's step of [`rhs`]
/// up to the crossing, the speed set to the limit, the rest ridden with `a = 0`. The caller
/// clamps the speed onto the range after it. The fast sub-step falls back to it.
///
/// [`crossing_time`]: kinetics2d_integrate::crossing_time
#[inline]
pub(crate) fn substep<I: Integrator>(
    x: &mut [f64; 4],
    input: &KinematicInput,
    h: f64,
    crossing: Option<(f64, f64)>,
) {
    let run = |x: &mut [f64; 4], input: &KinematicInput, t: f64| {
        if t > 0.0 {
            *x = I::step(|s: &[f64; 4]| rhs(s, input), x, t);
        }
    };
    let Some((t, limit)) = crossing else {
        return run(x, input, h);
    };
    run(x, input, t);
    x[SPEED] = limit;
    run(x, &input.with_accel(0.0), h - t);
}
