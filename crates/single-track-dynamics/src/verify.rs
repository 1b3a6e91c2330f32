//! Sound outer bounds of one dynamic single-track transition.
//!
//! The speed of the dynamic model follows `v̇ = a` exactly (the held, clipped command; the
//! speed limit is reached inside a sub-step and ridden, as in the kinematic model), and the
//! centre of gravity moves at `|v|` along `φ + β` in every integrator stage. So:
//! - speed and acceleration: [`kinetics2d_verify::held_accel`];
//! - displacement: `|p₁ − p₀| ≤` [`kinetics2d_verify::SpeedEnvelope::abs_speed_sum_bound`]
//!   with the sub-step `delta_t` (the stiffness split only shortens the sub-steps).
//!
//! No heading bound: the yaw rate is carried state (any recorded value is a legal start) and
//! the linear tire of `CommonRoad` ST does not saturate, so no finite yaw rate follows from the
//! steering and friction limits alone; a bound through the (r, β) dynamics' growth rate is
//! exponential in `1/v` and so uninformative exactly where it is needed. A pass is
//! [`kinetics2d_verify::Decision::OuterBounds`]: not proven feasible, only not proven impossible.

use kinetics2d_integrate::Backend;
use kinetics2d_state::{Result, State, VehicleAction};
use kinetics2d_verify::{
    Noise, Transition, Verifier, Violation, displacement_violation, held_accel,
};

use crate::SingleTrackDynamics;

impl SingleTrackDynamics {
    /// The verdict on `last_state → state` over `interval` ms (by default the frame difference):
    /// the violated outer bounds; [`kinetics2d_verify::Decision::OuterBounds`] on a pass.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms
    /// (frames that do not increase).
    pub fn check_transition(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<Transition<VehicleAction>> {
        let interval = kinetics2d_verify::transition_interval(state, last_state, interval)?;
        Verifier::check_transition(self, state, last_state, interval)
    }
}

impl Verifier for SingleTrackDynamics {
    type Action = VehicleAction;

    fn check_bounds_with(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        noise: &Noise,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        noise.validate()?;
        let tol = self.tolerance();
        let dt = f64::from(interval) / 1000.0;
        let Some(speed) = held_accel(
            last.speed,
            state.speed,
            dt,
            self.speed_range(),
            self.accel_range(),
            noise.speed,
            &tol,
            out,
        ) else {
            return Ok(());
        };
        let delta_t = self.delta_t().min(interval);
        let h = f64::from(delta_t) / 1000.0;
        // Sub-steps, each split into at most MAX_PIECES pieces (rounding only).
        let n = (interval / delta_t + 1).saturating_mul(crate::MAX_PIECES);
        let travel = speed.abs_speed_sum_bound(h, self.params().backend == Backend::Euler);
        out.extend(displacement_violation(
            last.position,
            state.position,
            travel,
            n,
            tol.position + 2.0 * noise.position,
        ));
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use kinetics2d_verify::Decision;

    #[test]
    fn a_pass_is_an_outer_bound() {
        use kinetics2d_state::PhysicsModel;
        let m = SingleTrackDynamics::new(crate::SingleTrackDynamicsParams::default()).unwrap();
        let last = State::new(0, 0.0, 0.0, 0.0, 10.0);
        let next = m
            .step(&last, VehicleAction::new(0.0, 0.1), None)
            .unwrap()
            .state;
        let t = m.check_transition(&next, &last, None).unwrap();
        assert!(t.valid && t.inferred.is_none());
        assert_eq!(t.decided_by, Decision::OuterBounds);
    }
}
