//! The lane kernel of the kinematic batch: a block of at most [`LANES`] agents in local arrays,
//! the sub-step loop outside and the lanes inside, so LLVM vectorizes the lane loop. Every lane
//! runs the scalar step's kernel ([`Kernel::rotor_substep`], the rotor re-evaluated at the same
//! sub-steps), without checks when every lane is plain ([`plain_input`]); otherwise a lane off
//! the rotor path in a sub-step is recomputed by the scalar [`substep`].

use kinetics2d_integrate::{LANES, Schedule, crosses};
use kinetics2d_math::Rotor;
use kinetics2d_state::{PhysicsModel, VehicleAction, clamp_opt, wrap_to_two_pi};

use super::{Kernel, plain_input, substep};
use crate::SingleTrackKinematics;
use crate::rhs::{HEADING, KinematicInput, SPEED, X, Y};

impl SingleTrackKinematics {
    /// One block of at most [`LANES`] agents.
    // The lane loops index several lane arrays by the lane on purpose (that is what LLVM
    // vectorizes), and the block's columns are borrowed slices taken by value.
    #[allow(clippy::needless_range_loop, clippy::needless_pass_by_value)]
    #[inline(never)]
    pub(crate) fn step_lanes<I: Kernel>(
        &self,
        states: [&mut [f64]; 4],
        [accels, steers]: [&[f64]; 2],
        schedule: Schedule,
    ) {
        let n = states[X].len();
        debug_assert!(n <= LANES);
        let range = self.limits().speed;
        let (mut x, mut y, mut phi, mut v) =
            ([0.0; LANES], [0.0; LANES], [0.0; LANES], [0.0; LANES]);
        x[..n].copy_from_slice(states[X]);
        y[..n].copy_from_slice(states[Y]);
        phi[..n].copy_from_slice(states[HEADING]);
        v[..n].copy_from_slice(states[SPEED]);
        // An initial speed outside the range is clamped onto it first, as in the scalar step.
        for v in &mut v[..n] {
            *v = clamp_opt(range, *v);
        }
        // The step constants of each lane, as the scalar step computes them.
        let (mut accel, mut beta, mut yps) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        let mut grip = f64::INFINITY;
        for i in 0..n {
            let input = self.input(self.limits().clip(VehicleAction::new(accels[i], steers[i])));
            (accel[i], beta[i], yps[i]) = (input.accel, input.beta, input.yaw_per_speed);
            grip = input.grip;
        }
        // Whether every lane runs the rotor kernel at every sub-step (decided for the step, as
        // the scalar step decides it): then the sub-steps need no per-lane checks.
        // A plain lane riding a limit runs the held input (a = 0): `plain_accel` is the lane's
        // acceleration on the plain path.
        let mut plain = true;
        let mut plain_accel = accel;
        for i in 0..n {
            let input = KinematicInput {
                accel: accel[i],
                beta: beta[i],
                yaw_per_speed: yps[i],
                grip,
            };
            match plain_input::<I>(v[i], &input, schedule, range) {
                Some(input) => plain_accel[i] = input.accel,
                None => plain = false,
            }
        }
        if plain {
            accel = plain_accel;
        }
        let lane_input = |i: usize| KinematicInput {
            accel: accel[i],
            beta: beta[i],
            yaw_per_speed: yps[i],
            grip,
        };
        let (mut rs, mut rc) = ([0.0; LANES], [0.0; LANES]);
        let mut fixed = [([0.0; 4], Rotor { sin: 0.0, cos: 1.0 }); LANES];
        let mut flagged = [0usize; LANES];
        for (step, h) in schedule.into_iter().enumerate() {
            if step == 0 || Rotor::resyncs(step) {
                for i in 0..n {
                    let r = Rotor::new(phi[i] + beta[i]);
                    (rs[i], rc[i]) = (r.sin, r.cos);
                }
            }
            // Lanes off the rotor path (their speed reaches a limit inside this sub-step, or
            // their increments are large) take the scalar sub-step, computed from their state
            // before the sub-step.
            let off_path = |i: usize| {
                range.is_some_and(|b| crosses(v[i], accel[i], h, b))
                    | !I::rotor_fits(v[i], &lane_input(i), h)
            };
            let mut count = 0;
            if !plain && (0..n).fold(false, |any, i| any | off_path(i)) {
                for i in 0..n {
                    if off_path(i) {
                        let input = lane_input(i);
                        let mut s = [x[i], y[i], phi[i], v[i]];
                        let mut r = Rotor {
                            sin: rs[i],
                            cos: rc[i],
                        };
                        substep::<I>(&mut s, &mut r, &input, &input.with_accel(0.0), h, range);
                        fixed[count] = (s, r);
                        flagged[count] = i;
                        count += 1;
                    }
                }
            }
            for i in 0..n {
                let mut s = [x[i], y[i], phi[i], v[i]];
                let mut r = Rotor {
                    sin: rs[i],
                    cos: rc[i],
                };
                I::rotor_substep(&mut s, &mut r, &lane_input(i), h);
                [x[i], y[i], phi[i], v[i]] = s;
                (rs[i], rc[i]) = (r.sin, r.cos);
            }
            if !plain {
                for i in 0..n {
                    v[i] = clamp_opt(range, v[i]);
                }
            }
            for (&i, (s, r)) in flagged[..count].iter().zip(&fixed) {
                [x[i], y[i], phi[i], v[i]] = *s;
                (rs[i], rc[i]) = (r.sin, r.cos);
            }
        }
        let [xs, ys, headings, speeds] = states;
        xs.copy_from_slice(&x[..n]);
        ys.copy_from_slice(&y[..n]);
        for (out, &p) in headings.iter_mut().zip(&phi[..n]) {
            *out = wrap_to_two_pi(p);
        }
        speeds.copy_from_slice(&v[..n]);
    }
}
