//! The structure-of-arrays batch step of the kinematic single-track model: many agents of one
//! model, one interval, states updated in place.
//!
//! Agents are processed in blocks of [`LANES`] held in local arrays; the sub-step loop runs
//! outside and the lanes inside, so LLVM vectorizes the lane loop (the trigonometry is
//! `kinetics2d-math`'s, which has no calls and no branches). Every lane runs the very kernel the
//! scalar [`PhysicsModel::step`](kinetics2d_state::PhysicsModel::step) runs (the rotor sub-step,
//! `Kernel::rotor_substep`, with each lane's rotor of `φ + β` re-evaluated at the same sub-steps);
//! when every lane of a block is plain for the step (`plain_input`) the sub-steps run without
//! checks, otherwise a lane whose speed reaches a limit inside a sub-step, or whose increments are
//! too large for the rotor, is recomputed for that sub-step by the scalar sub-step (`substep`, the
//! same function the scalar step calls), so every agent's result is bit-for-bit that of stepping
//! it alone.

use kinetics2d_integrate::{
    Batch, BatchStep, Euler, LANES, Rk4, Schedule, SingleTrackBackend, crosses,
};
use kinetics2d_math::Rotor;
use kinetics2d_state::{PhysicsModel, VehicleAction, clamp_opt, wrap_to_two_pi};

use crate::SingleTrackKinematics;
use crate::model::{Kernel, plain_input, substep};
use crate::rhs::{HEADING, KinematicInput, SPEED, X, Y};

/// The states of a batch of kinematic single-track agents, one column per field, in the
/// order `[x, y, heading, speed]` (m, m, rad, signed m/s; the indices [`X`], [`Y`],
/// [`HEADING`], [`SPEED`]), updated in place by [`BatchStep::step_batch`].
///
/// After a step the heading is wrapped to `[0, 2π)` and the speed is signed, as in the scalar
/// [`State`](kinetics2d_state::State). The derived quantities of the scalar output follow from
/// the columns and the action: `slip_angle = β`, velocity `v (cos(φ+β), sin(φ+β))`,
/// `yaw_rate = v cos β tan δ / L` ([`KinematicInput`]).
///
/// ```
/// use kinetics2d_single_track_kinematics::{
///     ActionColumns, BatchStep, KinematicBatch, PhysicsModel, SingleTrackKinematics,
///     SingleTrackKinematicsParams, State, VehicleAction,
/// };
///
/// let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i()).unwrap();
/// let (mut x, mut y, mut heading, mut speed) = (vec![0.0; 3], vec![0.0; 3], vec![0.0; 3], vec![5.0, 10.0, 0.0]);
/// let (accel, steer) = ([0.5, -2.0, 1.0], [0.1, 0.0, -0.3]);
/// let mut batch = KinematicBatch::new([&mut x, &mut y, &mut heading, &mut speed]);
/// model.step_batch(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
///
/// let alone = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(-2.0, 0.0), None).unwrap();
/// assert_eq!((x[1], speed[1]), (alone.state.position.x, alone.state.speed));
/// ```
pub type KinematicBatch<'a> = Batch<'a, 4>;

impl BatchStep<4> for SingleTrackKinematics {
    const STATE_COLUMNS: [&'static str; 4] = ["x", "y", "heading", "speed"];
    const ACTION_COLUMNS: [&'static str; 2] = ["accel", "steer"];

    fn step_block(&self, states: [&mut [f64]; 4], actions: [&[f64]; 2], schedule: Schedule) {
        match self.params().backend {
            SingleTrackBackend::Euler => self.step_lanes::<Euler>(states, actions, schedule),
            SingleTrackBackend::Rk4 => self.step_lanes::<Rk4>(states, actions, schedule),
        }
    }
}

impl SingleTrackKinematics {
    /// One block of at most [`LANES`] agents.
    // The lane loops index several lane arrays by the lane on purpose (that is what LLVM
    // vectorizes), and the block's columns are borrowed slices taken by value.
    #[allow(clippy::needless_range_loop, clippy::needless_pass_by_value)]
    #[inline(never)]
    fn step_lanes<I: Kernel>(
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
        for i in 0..n {
            let input = self.input(self.limits().clip(VehicleAction::new(accels[i], steers[i])));
            (accel[i], beta[i], yps[i]) = (input.accel, input.beta, input.yaw_per_speed);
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
