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

use kinetics2d_integrate::{Backend, Columns, Euler, Rk4, Schedule, crosses};
use kinetics2d_math::Rotor;
use kinetics2d_state::{
    ActionColumns, Result, VehicleAction, check_finite_columns, check_lengths,
    check_output_columns, clamp_opt, resolve_interval, wrap_to_two_pi,
};

use crate::model::{Kernel, plain_input, substep};
use crate::{KinematicInput, SingleTrackKinematics};

/// Agents per block of the batch step (the width of the lane loop).
pub const LANES: usize = 64;

/// The states of a batch of kinematic single-track agents, one column per field (agent `i` is
/// `(x[i], y[i], heading[i], speed[i])`), updated in place by
/// [`SingleTrackKinematics::step_batch`].
///
/// The columns are plain `f64` slices: a caller with its own buffers (numpy arrays, a
/// structure of `Vec`s, rows of a larger table) hands them over without copying. After a step
/// the heading is wrapped to `[0, 2π)` and the speed is signed, as in the scalar
/// [`State`](kinetics2d_state::State). The derived quantities of the scalar output follow from
/// the columns and the action: `slip_angle = β`, velocity `v (cos(φ+β), sin(φ+β))`,
/// `yaw_rate = v cos β tan δ / L` ([`KinematicInput`]).
#[derive(Debug)]
pub struct KinematicBatch<'a> {
    /// Reference-point x, m.
    pub x: &'a mut [f64],
    /// Reference-point y, m.
    pub y: &'a mut [f64],
    /// Heading φ, rad.
    pub heading: &'a mut [f64],
    /// Signed speed v, m/s.
    pub speed: &'a mut [f64],
}

impl<'a> KinematicBatch<'a> {
    /// The batch of the four columns (of equal length, checked when stepping).
    #[must_use]
    pub fn new(
        x: &'a mut [f64],
        y: &'a mut [f64],
        heading: &'a mut [f64],
        speed: &'a mut [f64],
    ) -> Self {
        Self {
            x,
            y,
            heading,
            speed,
        }
    }

    /// The number of agents (the length of `x`).
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether the batch has no agent.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The columns in the order [`State::validate`](kinetics2d_state::State::validate) checks
    /// them.
    fn columns(&self) -> [(&'static str, &[f64]); 4] {
        [
            ("x", &*self.x),
            ("y", &*self.y),
            ("heading", &*self.heading),
            ("speed", &*self.speed),
        ]
    }

    fn reborrow(&mut self) -> KinematicBatch<'_> {
        KinematicBatch {
            x: &mut *self.x,
            y: &mut *self.y,
            heading: &mut *self.heading,
            speed: &mut *self.speed,
        }
    }
}

/// A chunk of agents: their states and their actions.
struct Work<'a> {
    states: KinematicBatch<'a>,
    actions: ActionColumns<'a>,
}

impl Columns for Work<'_> {
    fn len(&self) -> usize {
        self.states.len()
    }

    fn split_at(self, mid: usize) -> (Self, Self) {
        let s = self.states;
        let (x0, x1) = s.x.split_at_mut(mid);
        let (y0, y1) = s.y.split_at_mut(mid);
        let (h0, h1) = s.heading.split_at_mut(mid);
        let (v0, v1) = s.speed.split_at_mut(mid);
        let (a0, a1) = self.actions.accel.split_at(mid);
        let (d0, d1) = self.actions.steer.split_at(mid);
        (
            Work {
                states: KinematicBatch::new(x0, y0, h0, v0),
                actions: ActionColumns::new(a0, d0),
            },
            Work {
                states: KinematicBatch::new(x1, y1, h1, v1),
                actions: ActionColumns::new(a1, d1),
            },
        )
    }
}

impl SingleTrackKinematics {
    /// Steps every agent of `batch` by one interval (`None`: the model's) under its action
    /// `(actions.accel[i], actions.steer[i])`, in place.
    ///
    /// Each agent's new state is bit for bit the state [`PhysicsModel::step`] returns for it
    /// alone (`x`, `y`, `heading`, `speed`), on one thread or many
    /// (`SingleTrackKinematics::step_batch_par` with the `parallel` feature).
    ///
    /// ```
    /// use kinetics2d_single_track_kinematics::{KinematicBatch, SingleTrackKinematics, SingleTrackKinematicsParams};
    /// use kinetics2d_state::{ActionColumns, PhysicsModel, State, VehicleAction};
    ///
    /// let model = SingleTrackKinematics::new(SingleTrackKinematicsParams::bmw_320i()).unwrap();
    /// let (mut x, mut y, mut heading, mut speed) = (vec![0.0; 3], vec![0.0; 3], vec![0.0; 3], vec![5.0, 10.0, 0.0]);
    /// let (accel, steer) = ([0.5, -2.0, 1.0], [0.1, 0.0, -0.3]);
    /// let mut batch = KinematicBatch::new(&mut x, &mut y, &mut heading, &mut speed);
    /// model.step_batch(&mut batch, ActionColumns::new(&accel, &steer), None).unwrap();
    ///
    /// let alone = model.step(&State::new(0, 0.0, 0.0, 0.0, 10.0), VehicleAction::new(-2.0, 0.0), None).unwrap();
    /// assert_eq!((x[1], speed[1]), (alone.state.position.x, alone.state.speed));
    /// ```
    ///
    /// # Errors
    /// Before stepping, with every state unchanged: [`Error::BatchLength`] when a column's
    /// length differs from `x`'s; [`Error::Agent`] naming the lowest agent index with a
    /// non-finite number and the field (as [`PhysicsModel::step`] names it);
    /// [`Error::InvalidMilliseconds`] for an interval of 0. After stepping: [`Error::Agent`]
    /// with [`Error::Overflow`] when an agent's finite input overflowed (magnitudes near
    /// `f64::MAX`); the columns then hold every agent's stepped state, the overflowing
    /// agent's non-finite.
    ///
    /// [`PhysicsModel::step`]: kinetics2d_state::PhysicsModel::step
    /// [`Error::BatchLength`]: kinetics2d_state::Error::BatchLength
    /// [`Error::Agent`]: kinetics2d_state::Error::Agent
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::Overflow`]: kinetics2d_state::Error::Overflow
    pub fn step_batch(
        &self,
        batch: &mut KinematicBatch<'_>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = self.prepare(batch, actions, interval)?;
        self.step_chunk(
            Work {
                states: batch.reborrow(),
                actions,
            },
            schedule,
        );
        check_output_columns(&batch.columns())
    }

    /// [`SingleTrackKinematics::step_batch`] with the agents split into chunks of
    /// [`PARALLEL_CHUNK`](kinetics2d_integrate::PARALLEL_CHUNK) across the threads of the
    /// current rayon pool. The results are bit for bit those of `step_batch` on any number of
    /// threads.
    ///
    /// # Errors
    /// As [`SingleTrackKinematics::step_batch`].
    #[cfg(feature = "parallel")]
    pub fn step_batch_par(
        &self,
        batch: &mut KinematicBatch<'_>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = self.prepare(batch, actions, interval)?;
        kinetics2d_integrate::par_for_each_chunk(
            Work {
                states: batch.reborrow(),
                actions,
            },
            kinetics2d_integrate::PARALLEL_CHUNK,
            &|work: Work<'_>| self.step_chunk(work, schedule),
        );
        check_output_columns(&batch.columns())
    }

    /// Validation before stepping: lengths, finiteness, the schedule.
    fn prepare(
        &self,
        batch: &KinematicBatch<'_>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<Schedule> {
        let n = batch.len();
        check_lengths(
            n,
            &[
                ("y", batch.y.len()),
                ("heading", batch.heading.len()),
                ("speed", batch.speed.len()),
                ("accel", actions.accel.len()),
                ("steer", actions.steer.len()),
            ],
        )?;
        let [x, y, heading, speed] = batch.columns();
        let [accel, steer] = actions.columns();
        check_finite_columns(&[x, y, heading, speed, accel, steer])?;
        let interval = resolve_interval(interval, self.params().interval)?;
        Schedule::with_delta_t(interval, self.delta_t())
    }

    fn step_chunk(&self, work: Work<'_>, schedule: Schedule) {
        match self.params().backend {
            Backend::Euler => self.step_blocks::<Euler>(work, schedule),
            _ => self.step_blocks::<Rk4>(work, schedule),
        }
    }

    fn step_blocks<I: Kernel>(&self, work: Work<'_>, schedule: Schedule) {
        let Work { states, actions } = work;
        let blocks = states
            .x
            .chunks_mut(LANES)
            .zip(states.y.chunks_mut(LANES))
            .zip(states.heading.chunks_mut(LANES))
            .zip(states.speed.chunks_mut(LANES))
            .zip(actions.accel.chunks(LANES))
            .zip(actions.steer.chunks(LANES));
        for (((((x, y), heading), speed), accel), steer) in blocks {
            self.step_block::<I>(
                KinematicBatch::new(x, y, heading, speed),
                ActionColumns::new(accel, steer),
                schedule,
            );
        }
    }

    /// One block of at most [`LANES`] agents.
    // The lane loops index several lane arrays by the lane on purpose (that is what LLVM
    // vectorizes), and the block's columns are borrowed slices taken by value.
    #[allow(clippy::needless_range_loop, clippy::needless_pass_by_value)]
    #[inline(never)]
    fn step_block<I: Kernel>(
        &self,
        states: KinematicBatch<'_>,
        actions: ActionColumns<'_>,
        schedule: Schedule,
    ) {
        let n = states.len();
        debug_assert!(n <= LANES);
        let range = self.speed_range();
        let (mut x, mut y, mut phi, mut v) =
            ([0.0; LANES], [0.0; LANES], [0.0; LANES], [0.0; LANES]);
        x[..n].copy_from_slice(states.x);
        y[..n].copy_from_slice(states.y);
        phi[..n].copy_from_slice(states.heading);
        v[..n].copy_from_slice(states.speed);
        // An initial speed outside the range is clamped onto it first, as in the scalar step.
        for v in &mut v[..n] {
            *v = clamp_opt(range, *v);
        }
        // The step constants of each lane, as the scalar step computes them.
        let (mut accel, mut beta, mut yps) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
        for i in 0..n {
            let input = self
                .input(self.clip_action(VehicleAction::new(actions.accel[i], actions.steer[i])));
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
        states.x.copy_from_slice(&x[..n]);
        states.y.copy_from_slice(&y[..n]);
        for (out, &p) in states.heading.iter_mut().zip(&phi[..n]) {
            *out = wrap_to_two_pi(p);
        }
        states.speed.copy_from_slice(&v[..n]);
    }
}
