//! The structure-of-arrays batch step of the dynamic single-track model: many agents of one
//! model, one interval, states updated in place.
//!
//! Agents are processed in blocks of [`LANES`] held in local arrays, the sub-step loop outside
//! and the lanes inside. A sub-step of a lane is *fast* when its speed stays at or above the
//! lane's [`DynamicInput::fast_speed`] and no speed limit is reached inside it (or it rides one
//! with a fast held input): then the scalar step runs the fast kernel (`crate::fast`: the core
//! with stage reciprocals, the positions along a rotor of `φ + β`), and the lane loops run that
//! same kernel, the RK4 stages of the core one loop across the lanes each. Lanes that are not fast
//! in a sub-step (low speed, stiff, reaching a limit) are recomputed for that sub-step by the
//! scalar sub-step (`substep`, the function the scalar step calls). Every agent's result is
//! therefore bit for bit that of stepping it alone.

use kinetics2d_integrate::{Backend, Columns, Euler, Rk4, Schedule, crosses};
use kinetics2d_math::Rotor;
use kinetics2d_state::{
    ActionColumns, Result, VehicleAction, check_finite_columns, check_lengths,
    check_output_columns, clamp_opt, resolve_interval, wrap_to_two_pi,
};

use crate::fast::{
    FAST_FIELDS, FastInput, Kernel, Path, rates, rk4_finish, rk4_speeds, stage_point,
};
use crate::model::{is_fast, plain_input, substep};
use crate::rhs::INPUT_FIELDS;
use crate::{DynamicInput, SingleTrackDynamics};

/// Agents per block of the batch step (the width of the lane loop).
pub const LANES: usize = 64;

/// The states of a batch of dynamic single-track agents, one column per field (agent `i` is
/// `(x[i], y[i], heading[i], speed[i], yaw_rate[i], slip_angle[i])`), updated in place by
/// [`SingleTrackDynamics::step_batch`].
///
/// The columns are plain `f64` slices a caller hands over from its own buffers (numpy arrays,
/// `Vec`s) without copying. The yaw rate and slip angle are always carried: where a scalar
/// [`State`](kinetics2d_state::State) would have none, fill in the kinematic values
/// ([`DynamicInput::beta_k`], [`DynamicInput::kinematic_yaw_rate`]), as the scalar step does.
/// After a step the heading is wrapped to `[0, 2π)`.
#[derive(Debug)]
pub struct DynamicBatch<'a> {
    /// Centre-of-gravity x, m.
    pub x: &'a mut [f64],
    /// Centre-of-gravity y, m.
    pub y: &'a mut [f64],
    /// Heading φ, rad.
    pub heading: &'a mut [f64],
    /// Signed speed v, m/s.
    pub speed: &'a mut [f64],
    /// Yaw rate φ̇, rad/s.
    pub yaw_rate: &'a mut [f64],
    /// Slip angle β, rad.
    pub slip_angle: &'a mut [f64],
}

impl<'a> DynamicBatch<'a> {
    /// The batch of the six columns (of equal length, checked when stepping).
    #[must_use]
    pub fn new(
        x: &'a mut [f64],
        y: &'a mut [f64],
        heading: &'a mut [f64],
        speed: &'a mut [f64],
        yaw_rate: &'a mut [f64],
        slip_angle: &'a mut [f64],
    ) -> Self {
        Self {
            x,
            y,
            heading,
            speed,
            yaw_rate,
            slip_angle,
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
    fn columns(&self) -> [(&'static str, &[f64]); 6] {
        [
            ("x", &*self.x),
            ("y", &*self.y),
            ("heading", &*self.heading),
            ("speed", &*self.speed),
            ("yaw_rate", &*self.yaw_rate),
            ("slip_angle", &*self.slip_angle),
        ]
    }

    fn reborrow(&mut self) -> DynamicBatch<'_> {
        DynamicBatch {
            x: &mut *self.x,
            y: &mut *self.y,
            heading: &mut *self.heading,
            speed: &mut *self.speed,
            yaw_rate: &mut *self.yaw_rate,
            slip_angle: &mut *self.slip_angle,
        }
    }

    fn split(self, mid: usize) -> (Self, Self) {
        let (x0, x1) = self.x.split_at_mut(mid);
        let (y0, y1) = self.y.split_at_mut(mid);
        let (h0, h1) = self.heading.split_at_mut(mid);
        let (v0, v1) = self.speed.split_at_mut(mid);
        let (r0, r1) = self.yaw_rate.split_at_mut(mid);
        let (b0, b1) = self.slip_angle.split_at_mut(mid);
        (
            DynamicBatch::new(x0, y0, h0, v0, r0, b0),
            DynamicBatch::new(x1, y1, h1, v1, r1, b1),
        )
    }
}

/// A chunk of agents: their states and their actions.
struct Work<'a> {
    states: DynamicBatch<'a>,
    actions: ActionColumns<'a>,
}

impl Columns for Work<'_> {
    fn len(&self) -> usize {
        self.states.len()
    }

    fn split_at(self, mid: usize) -> (Self, Self) {
        let (s0, s1) = self.states.split(mid);
        let (a0, a1) = self.actions.accel.split_at(mid);
        let (d0, d1) = self.actions.steer.split_at(mid);
        (
            Work {
                states: s0,
                actions: ActionColumns::new(a0, d0),
            },
            Work {
                states: s1,
                actions: ActionColumns::new(a1, d1),
            },
        )
    }
}

impl SingleTrackDynamics {
    /// Steps every agent of `batch` by one interval (`None`: the model's) under its action
    /// `(actions.accel[i], actions.steer[i])`, in place.
    ///
    /// Each agent's new state is bit for bit what [`PhysicsModel::step`] returns for it alone
    /// (with its yaw rate and slip angle set), on one thread or many
    /// (`SingleTrackDynamics::step_batch_par` with the `parallel` feature).
    ///
    /// ```
    /// use kinetics2d_single_track_dynamics::{DynamicBatch, SingleTrackDynamics, SingleTrackDynamicsParams};
    /// use kinetics2d_state::{ActionColumns, PhysicsModel, State, VehicleAction};
    ///
    /// let model = SingleTrackDynamics::new(SingleTrackDynamicsParams::bmw_320i()).unwrap();
    /// let mut cols = [vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![15.0, 0.5], vec![0.0; 2], vec![0.0; 2]];
    /// let [x, y, heading, speed, yaw_rate, slip] = &mut cols;
    /// let mut batch = DynamicBatch::new(x, y, heading, speed, yaw_rate, slip);
    /// model.step_batch(&mut batch, ActionColumns::new(&[0.0, 1.0], &[0.05, 0.3]), None).unwrap();
    ///
    /// let start = State::new(0, 0.0, 0.0, 0.0, 15.0).with_yaw_rate(0.0).with_slip_angle(0.0);
    /// let alone = model.step(&start, VehicleAction::new(0.0, 0.05), None).unwrap().state;
    /// assert_eq!((cols[0][0], cols[4][0]), (alone.position.x, alone.yaw_rate.unwrap()));
    /// ```
    ///
    /// # Errors
    /// Before stepping, with every state unchanged: [`Error::BatchLength`] when a column's
    /// length differs from `x`'s; [`Error::Agent`] naming the lowest agent index with a
    /// non-finite number and the field (as [`PhysicsModel::step`] names it);
    /// [`Error::InvalidMilliseconds`] for an interval of 0. After stepping: [`Error::Agent`]
    /// with [`Error::Overflow`] when an agent's finite input overflowed; the columns then hold
    /// every agent's stepped state, the overflowing agent's non-finite.
    ///
    /// [`PhysicsModel::step`]: kinetics2d_state::PhysicsModel::step
    /// [`Error::BatchLength`]: kinetics2d_state::Error::BatchLength
    /// [`Error::Agent`]: kinetics2d_state::Error::Agent
    /// [`Error::InvalidMilliseconds`]: kinetics2d_state::Error::InvalidMilliseconds
    /// [`Error::Overflow`]: kinetics2d_state::Error::Overflow
    pub fn step_batch(
        &self,
        batch: &mut DynamicBatch<'_>,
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

    /// [`SingleTrackDynamics::step_batch`] with the agents split into chunks of
    /// [`PARALLEL_CHUNK`](kinetics2d_integrate::PARALLEL_CHUNK) across the threads of the
    /// current rayon pool; bit for bit the results of `step_batch` on any number of threads.
    ///
    /// # Errors
    /// As [`SingleTrackDynamics::step_batch`].
    #[cfg(feature = "parallel")]
    pub fn step_batch_par(
        &self,
        batch: &mut DynamicBatch<'_>,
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

    fn prepare(
        &self,
        batch: &DynamicBatch<'_>,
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
                ("yaw_rate", batch.yaw_rate.len()),
                ("slip_angle", batch.slip_angle.len()),
                ("accel", actions.accel.len()),
                ("steer", actions.steer.len()),
            ],
        )?;
        let [x, y, heading, speed, yaw_rate, slip] = batch.columns();
        let [accel, steer] = actions.columns();
        check_finite_columns(&[x, y, heading, speed, yaw_rate, slip, accel, steer])?;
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
        let Work {
            mut states,
            mut actions,
        } = work;
        while !states.is_empty() {
            let n = states.len().min(LANES);
            let (block, rest) = states.split(n);
            let (accel, accel_rest) = actions.accel.split_at(n);
            let (steer, steer_rest) = actions.steer.split_at(n);
            self.step_block::<I>(block, ActionColumns::new(accel, steer), schedule);
            states = rest;
            actions = ActionColumns::new(accel_rest, steer_rest);
        }
    }

    /// One block of at most [`LANES`] agents.
    // The lane loops index several lane arrays by the lane on purpose (that is what LLVM
    // vectorizes), and the block's columns are borrowed slices taken by value.
    #[allow(
        clippy::needless_range_loop,
        clippy::needless_pass_by_value,
        clippy::too_many_lines
    )]
    #[inline(never)]
    fn step_block<I: Kernel>(
        &self,
        states: DynamicBatch<'_>,
        actions: ActionColumns<'_>,
        schedule: Schedule,
    ) {
        let n = states.len();
        debug_assert!(n <= LANES);
        let range = self.speed_range();
        let mut s = [[0.0; LANES]; 6];
        for (lane, col) in s.iter_mut().zip([
            &*states.x,
            &*states.y,
            &*states.heading,
            &*states.speed,
            &*states.yaw_rate,
            &*states.slip_angle,
        ]) {
            lane[..n].copy_from_slice(col);
        }
        // An initial speed outside the range is clamped onto it first, as in the scalar step.
        for v in &mut s[3][..n] {
            *v = clamp_opt(range, *v);
        }
        // The step constants of each lane, one column per field, as the scalar step computes
        // them, and the lane's fast speed.
        let h_max = schedule.max_h();
        let mut inputs = [[0.0; LANES]; INPUT_FIELDS];
        let mut fast = [[0.0; LANES]; FAST_FIELDS];
        let mut v_fast = [0.0; LANES];
        for i in 0..n {
            let input = self
                .input(self.clip_action(VehicleAction::new(actions.accel[i], actions.steer[i])));
            for (col, v) in inputs.iter_mut().zip(input.to_array()) {
                col[i] = v;
            }
            for (col, v) in fast.iter_mut().zip(FastInput::new(&input).to_array()) {
                col[i] = v;
            }
            v_fast[i] = input.fast_speed(h_max);
        }
        let lane_input =
            |i: usize| DynamicInput::from_array(core::array::from_fn(|k| inputs[k][i]));
        let lane_state =
            |s: &[[f64; LANES]; 6], i: usize| -> [f64; 6] { core::array::from_fn(|k| s[k][i]) };
        let accel = inputs[0];
        // Whether every lane is fast at every sub-step and reaches no speed limit (decided for
        // the step, as the scalar step decides it): then the sub-steps need no per-lane checks.
        // A plain lane riding a limit runs the held input: its fast columns become the held
        // input's.
        let mut plain = true;
        let mut plain_fast = fast;
        for i in 0..n {
            let plain_lane = plain_input(
                self.params(),
                s[3][i],
                &lane_input(i),
                schedule,
                v_fast[i],
                range,
                &mut None,
            );
            match plain_lane {
                Some(input) => {
                    for (col, v) in plain_fast.iter_mut().zip(FastInput::new(&input).to_array()) {
                        col[i] = v;
                    }
                }
                None => plain = false,
            }
        }
        if plain {
            fast = plain_fast;
        }
        let (mut rs, mut rc) = ([0.0; LANES], [0.0; LANES]);
        let mut scratch = Scratch::default();
        let mut fixed = [([0.0; 6], Rotor { sin: 0.0, cos: 1.0 }); LANES];
        let mut flagged = [0usize; LANES];
        for (step, h) in schedule.into_iter().enumerate() {
            if step == 0 || Rotor::resyncs(step) {
                for i in 0..n {
                    let r = Rotor::new(s[2][i] + s[5][i]);
                    (rs[i], rc[i]) = (r.sin, r.cos);
                }
            }
            // Lanes that are not fast take the scalar sub-step, from their state before it.
            let slow = |i: usize| {
                !is_fast(s[3][i], accel[i], h, v_fast[i])
                    | range.is_some_and(|b| crosses(s[3][i], accel[i], h, b))
            };
            let mut count = 0;
            if !plain && (0..n).fold(false, |any, i| any | slow(i)) {
                for i in 0..n {
                    if slow(i) {
                        let mut x = lane_state(&s, i);
                        let mut r = Rotor {
                            sin: rs[i],
                            cos: rc[i],
                        };
                        substep::<I>(
                            self.params(),
                            range,
                            &mut x,
                            &mut r,
                            &lane_input(i),
                            &mut None,
                            v_fast[i],
                            h_max,
                            h,
                        );
                        fixed[count] = (x, r);
                        flagged[count] = i;
                        count += 1;
                    }
                }
            }
            fast_lanes::<I>(n, &mut s, &mut rs, &mut rc, &fast, h, &mut scratch);
            if !plain {
                for v in &mut s[3][..n] {
                    *v = clamp_opt(range, *v);
                }
            }
            for (&i, (x, r)) in flagged[..count].iter().zip(&fixed) {
                for (col, &v) in s.iter_mut().zip(x) {
                    col[i] = v;
                }
                (rs[i], rc[i]) = (r.sin, r.cos);
            }
        }
        states.x.copy_from_slice(&s[0][..n]);
        states.y.copy_from_slice(&s[1][..n]);
        for (out, &p) in states.heading.iter_mut().zip(&s[2][..n]) {
            *out = wrap_to_two_pi(p);
        }
        states.speed.copy_from_slice(&s[3][..n]);
        states.yaw_rate.copy_from_slice(&s[4][..n]);
        states.slip_angle.copy_from_slice(&s[5][..n]);
    }
}

/// The fast kernel on the first `n` lanes of a block (states `s`, rotors `rs`, `rc`, step
/// constants `inputs`, one column per field), one lane after the other: the cores and paths,
/// then [`positions`].
// The lane loops index several lane arrays by the lane on purpose (that is what LLVM
// vectorizes).
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn per_lane<I: Kernel>(
    n: usize,
    s: &mut [[f64; LANES]; 6],
    rs: &mut [f64; LANES],
    rc: &mut [f64; LANES],
    inputs: &[[f64; LANES]; FAST_FIELDS],
    h: f64,
    scratch: &mut Scratch,
) {
    for i in 0..n {
        let input = FastInput::from_array(core::array::from_fn(|k| inputs[k][i]));
        let mut core = [s[2][i], s[3][i], s[4][i], s[5][i]];
        let path = I::core(&mut core, &input, h);
        [s[2][i], s[3][i], s[4][i], s[5][i]] = core;
        scratch.theta[i] = path.theta;
        for k in 0..3 {
            scratch.speeds[k][i] = path.speeds[k];
        }
        for k in 0..4 {
            scratch.d[k][i] = path.d[k];
        }
    }
    positions::<I>(n, s, rs, rc, h, scratch);
}

/// The positions and rotors of the first `n` lanes after their cores advanced, from the paths
/// in `scratch`: `positions_small` on every lane (a loop without selects, which vectorizes
/// well also on SSE2, where a select costs three instructions), then, on the rare lanes whose
/// increments do not fit, `positions_full` from the start kept before; bit for bit the branch
/// of `Kernel::substep`.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn positions<I: Kernel>(
    n: usize,
    s: &mut [[f64; LANES]; 6],
    rs: &mut [f64; LANES],
    rc: &mut [f64; LANES],
    h: f64,
    scratch: &mut Scratch,
) {
    let Scratch {
        theta,
        speeds,
        d,
        fits,
        keep,
        ..
    } = scratch;
    let path = |i: usize| Path {
        theta: theta[i],
        speeds: [speeds[0][i], speeds[1][i], speeds[2][i]],
        d: [d[0][i], d[1][i], d[2][i], d[3][i]],
        h,
    };
    for i in 0..n {
        fits[i] = I::fits(&path(i));
    }
    let all_fit = fits[..n].iter().all(|&ok| ok);
    if !all_fit {
        // Rare (a vehicle spinning at hundreds of rad/s): keep the start of every lane, for
        // the lanes that take the full path after the small kernel overwrote it.
        for i in 0..n {
            keep[0][i] = s[0][i];
            keep[1][i] = s[1][i];
            keep[2][i] = rs[i];
            keep[3][i] = rc[i];
        }
    }
    for i in 0..n {
        let mut xy = [s[0][i], s[1][i]];
        let mut r = Rotor {
            sin: rs[i],
            cos: rc[i],
        };
        I::positions_small(&mut xy, &mut r, &path(i));
        [s[0][i], s[1][i]] = xy;
        (rs[i], rc[i]) = (r.sin, r.cos);
    }
    if !all_fit {
        for i in 0..n {
            if !fits[i] {
                let mut xy = [keep[0][i], keep[1][i]];
                let mut r = Rotor {
                    sin: keep[2][i],
                    cos: keep[3][i],
                };
                I::positions_full(&mut xy, &mut r, &path(i), s[2][i] + s[5][i]);
                [s[0][i], s[1][i]] = xy;
                (rs[i], rc[i]) = (r.sin, r.cos);
            }
        }
    }
}

/// The fast sub-step of `h` seconds on the first `n` lanes, bit for bit `Kernel::substep` on
/// each: RK4 stage by stage across the lanes ([`rk4_lanes`]), other integrators one lane after
/// the other ([`per_lane`]).
#[inline(always)]
fn fast_lanes<I: Kernel>(
    n: usize,
    s: &mut [[f64; LANES]; 6],
    rs: &mut [f64; LANES],
    rc: &mut [f64; LANES],
    inputs: &[[f64; LANES]; FAST_FIELDS],
    h: f64,
    scratch: &mut Scratch,
) {
    if I::BACKEND == Backend::Rk4 {
        rk4_lanes::<I>(n, s, rs, rc, inputs, h, scratch);
    } else {
        per_lane::<I>(n, s, rs, rc, inputs, h, scratch);
    }
}

/// RK4 (only: `I` is `Rk4`) stage by stage across the lanes: each RK4 stage of the core is one
/// loop over the lanes (short dependency chains, independent iterations, so the vector loop
/// pipelines), with the very helpers `Rk4::core` is written with ([`rk4_speeds`], [`rates`],
/// [`stage_point`], [`rk4_finish`]), then [`positions`].
// The lane loops index several lane arrays by the lane on purpose.
#[allow(clippy::needless_range_loop)]
#[inline(always)]
fn rk4_lanes<I: Kernel>(
    n: usize,
    s: &mut [[f64; LANES]; 6],
    rs: &mut [f64; LANES],
    rc: &mut [f64; LANES],
    inputs: &[[f64; LANES]; FAST_FIELDS],
    h: f64,
    scratch: &mut Scratch,
) {
    let input = |i: usize| FastInput::from_array(core::array::from_fn(|k| inputs[k][i]));
    let half = 0.5 * h;
    let Scratch {
        theta,
        speeds,
        d,
        i2,
        i4,
        yaw,
        slip,
        acc,
        rate,
        ..
    } = scratch;
    let [v1, v2, v4] = speeds;
    for i in 0..n {
        let inp = input(i);
        let (a2, a4, j1, j2, j4) = rk4_speeds(s[3][i], inp.accel, h);
        (v2[i], v4[i], i2[i], i4[i]) = (a2, a4, j2, j4);
        let (ra, sr) = rates(&inp, j1, s[4][i], s[5][i]);
        (acc[0][i], rate[0][i]) = (ra, sr);
        (yaw[0][i], slip[0][i]) = stage_point(s[4][i], s[5][i], half, ra, sr);
    }
    for i in 0..n {
        let (ra, sr) = rates(&input(i), i2[i], yaw[0][i], slip[0][i]);
        (acc[1][i], rate[1][i]) = (ra, sr);
        (yaw[1][i], slip[1][i]) = stage_point(s[4][i], s[5][i], half, ra, sr);
    }
    for i in 0..n {
        let (ra, sr) = rates(&input(i), i2[i], yaw[1][i], slip[1][i]);
        (acc[2][i], rate[2][i]) = (ra, sr);
        (yaw[2][i], slip[2][i]) = stage_point(s[4][i], s[5][i], h, ra, sr);
    }
    for i in 0..n {
        let inp = input(i);
        let (ra, sr) = rates(&inp, i4[i], yaw[2][i], slip[2][i]);
        let mut c = [s[2][i], s[3][i], s[4][i], s[5][i]];
        v1[i] = s[3][i];
        let path = rk4_finish(
            &mut c,
            inp.accel,
            h,
            [s[3][i], v2[i], v4[i]],
            [s[4][i], yaw[0][i], yaw[1][i], yaw[2][i]],
            [acc[0][i], acc[1][i], acc[2][i], ra],
            [rate[0][i], rate[1][i], rate[2][i], sr],
        );
        [s[2][i], s[3][i], s[4][i], s[5][i]] = c;
        theta[i] = path.theta;
        for k in 0..4 {
            d[k][i] = path.d[k];
        }
    }
    positions::<I>(n, s, rs, rc, h, scratch);
}

/// The work arrays of the fast kernel in a block, one per field and lane, made once per block
/// (zeroing them at every sub-step cost more than some of the arithmetic).
#[derive(Debug)]
pub(crate) struct Scratch {
    theta: [f64; LANES],
    speeds: [[f64; LANES]; 3],
    d: [[f64; LANES]; 4],
    fits: [bool; LANES],
    /// The positions and rotor `(x, y, sin, cos)` at the sub-step's start, kept for the lanes
    /// whose increments are too large for the small kernel.
    keep: [[f64; LANES]; 4],
    i2: [f64; LANES],
    i4: [f64; LANES],
    yaw: [[f64; LANES]; 3],
    slip: [[f64; LANES]; 3],
    acc: [[f64; LANES]; 4],
    rate: [[f64; LANES]; 4],
}

impl Default for Scratch {
    fn default() -> Self {
        Self {
            theta: [0.0; LANES],
            speeds: [[0.0; LANES]; 3],
            d: [[0.0; LANES]; 4],
            fits: [false; LANES],
            keep: [[0.0; LANES]; 4],
            i2: [0.0; LANES],
            i4: [0.0; LANES],
            yaw: [[0.0; LANES]; 3],
            slip: [[0.0; LANES]; 3],
            acc: [[0.0; LANES]; 4],
            rate: [[0.0; LANES]; 4],
        }
    }
}
