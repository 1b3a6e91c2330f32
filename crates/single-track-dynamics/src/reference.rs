//! The reference step of the dynamic model, the oracle of the tests (`tests/fast_path.rs`):
//! the schedule's sub-steps, split into equal pieces where the system is stiff
//! ([`SingleTrackDynamics::pieces`]), each piece one step of the integrator over the blended
//! [`rhs`]; a speed limit reached inside a sub-step is reached exactly there
//! ([`crossing_time`]) and ridden with `a = 0`. `crate::fast` is this step optimized.
//!
//! [`crossing_time`]: kinetics2d_integrate::crossing_time

use kinetics2d_integrate::{Integrator, ReferenceSubstep, ride_backend};
use kinetics2d_state::{PhysicsModel, Result, State, Step, VehicleAction};

use crate::rhs::{DynamicInput, SPEED, rhs};
use crate::{SingleTrackDynamics, SingleTrackDynamicsParams};

/// A sub-step is split into `k` equal pieces when the spectral radius ρ of the Jacobian times
/// the sub-step exceeds this (`k = ⌈ρ h / MAX_RHO_H⌉`). RK4 is stable up to ρ h ≈ 2.8 on the
/// negative real axis; 1 keeps the low-speed transient accurate as well.
pub const MAX_RHO_H: f64 = 1.0;

/// The most pieces a sub-step is split into (reached only by unphysical parameters, e.g. a
/// yaw inertia of a few kg·m²).
pub const MAX_PIECES: u32 = 1024;

impl SingleTrackDynamics {
    /// Into how many equal pieces a sub-step of `h` seconds from speed `v` is split
    /// (1 wherever the system is not stiff, so that the model is plain RK4 per sub-step there).
    #[must_use]
    pub fn pieces(input: &DynamicInput, v: f64, h: f64) -> u32 {
        let v_end = v + input.accel * h;
        let rho = input
            .spectral_radius(v)
            .max(input.spectral_radius(v_end))
            .max(input.spectral_radius(0.5 * (v + v_end)));
        let ratio = rho * h / MAX_RHO_H;
        // A non-finite estimate comes from input magnitudes that overflow anyway (the step then
        // returns `Error::Overflow`): do not spend MAX_PIECES on it.
        if ratio <= 1.0 || !ratio.is_finite() {
            1
        } else if ratio >= f64::from(MAX_PIECES) {
            MAX_PIECES
        } else {
            // 1 < ratio < MAX_PIECES, so the ceiling fits in u32.
            #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
            let k = ratio.ceil() as u32;
            k
        }
    }

    /// [`PhysicsModel::step`] with the reference integration in place of the fast one (the same
    /// validation, clipping and output): what the tests compare the model's step with.
    #[doc(hidden)]
    pub fn step_reference(
        &self,
        state: &State,
        action: VehicleAction,
        interval: Option<u32>,
    ) -> Result<Step<VehicleAction>> {
        let (params, range) = (self.params(), self.limits().speed);
        self.step_with(state, action, interval, |x, schedule, input| {
            let reference = Reference { params, input };
            ride_backend(
                params.backend,
                x,
                SPEED,
                input.accel,
                range,
                schedule,
                &reference,
            );
        })
    }
}

/// The reference sub-step under a step's input, a speed limit ridden under the held input
/// (`a = 0`) of the model's parameters.
struct Reference<'a> {
    params: &'a SingleTrackDynamicsParams,
    input: &'a DynamicInput,
}

impl ReferenceSubstep<6> for Reference<'_> {
    #[inline]
    fn substep<I: Integrator>(&self, x: &mut [f64; 6], h: f64, crossing: Option<(f64, f64)>) {
        let held = || DynamicInput::new(self.params, 0.0, self.input.steer);
        substep::<I>(x, self.input, held, h, crossing);
    }
}

/// One sub-step of `h` seconds whose speed reaches a limit after `t` seconds (`crossing`
/// `Some((t, limit))`, [`crossing_time`]) or never (`None`): [`advance`] up to the crossing,
/// the speed set to the limit, the rest ridden under the `held` input (`a = 0`). The caller
/// clamps the speed onto the range after it. The fast sub-step falls back to it.
///
/// [`crossing_time`]: kinetics2d_integrate::crossing_time
#[inline]
pub(crate) fn substep<I: Integrator>(
    x: &mut [f64; 6],
    input: &DynamicInput,
    held: impl FnOnce() -> DynamicInput,
    h: f64,
    crossing: Option<(f64, f64)>,
) {
    let Some((t, limit)) = crossing else {
        return advance::<I>(x, input, h);
    };
    if t > 0.0 {
        advance::<I>(x, input, t);
    }
    x[SPEED] = limit;
    if h - t > 0.0 {
        advance::<I>(x, &held(), h - t);
    }
}

/// Advances `x` by `h` seconds of [`rhs`] under `input`, in
/// [`SingleTrackDynamics::pieces`] equal pieces.
#[inline]
fn advance<I: Integrator>(x: &mut [f64; 6], input: &DynamicInput, h: f64) {
    let k = SingleTrackDynamics::pieces(input, x[SPEED], h);
    if k == 1 {
        *x = I::step(|s: &[f64; 6]| rhs(s, input), x, h);
        return;
    }
    let piece = h / f64::from(k);
    for _ in 0..k {
        *x = I::step(|s: &[f64; 6]| rhs(s, input), x, piece);
    }
}
