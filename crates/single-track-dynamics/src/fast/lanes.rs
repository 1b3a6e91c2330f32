//! The lane kernels of the dynamic batch: a block of at most [`LANES`] agents in local arrays,
//! the sub-step loop outside and the lanes inside. A lane's sub-step is fast when it stays at or
//! above the lane's [`DynamicInput::fast_speed`] and reaches no speed limit (or rides one with a
//! fast held input): there the lanes run the scalar step's fast kernel ([`Kernel`]), RK4 one loop
//! across the lanes per stage ([`Block::rk4`]); a lane that is not fast is recomputed by the
//! scalar [`substep`].

use kinetics2d_integrate::{LANES, Schedule, crosses};
use kinetics2d_math::Rotor;
use kinetics2d_state::{PhysicsModel, VehicleAction, clamp_opt, wrap_to_two_pi};

use super::kernel::{Path, rates, rk4_finish, rk4_speeds, stage_point};
use super::{FAST_FIELDS, FastInput, Kernel, is_fast, plain_input, substep};
use crate::SingleTrackDynamics;
use crate::rhs::{DynamicInput, HEADING, SPEED};

impl SingleTrackDynamics {
    /// One block of at most [`LANES`] agents.
    // The lane loops index several lane arrays by the lane on purpose (that is what LLVM
    // vectorizes), and the block's columns are borrowed slices taken by value.
    #[allow(
        clippy::needless_range_loop,
        clippy::needless_pass_by_value,
        clippy::too_many_lines
    )]
    #[inline(never)]
    pub(crate) fn step_lanes<I: Kernel>(
        &self,
        mut states: [&mut [f64]; 6],
        [accels, steers]: [&[f64]; 2],
        schedule: Schedule,
    ) {
        let n = states[SPEED].len();
        debug_assert!(n <= LANES);
        let range = self.limits().speed;
        let mut s = [[0.0; LANES]; 6];
        for (lane, col) in s.iter_mut().zip(&states) {
            lane[..n].copy_from_slice(col);
        }
        // An initial speed outside the range is clamped onto it first, as in the scalar step.
        for v in &mut s[SPEED][..n] {
            *v = clamp_opt(range, *v);
        }
        // The step constants of each lane, one column per field, as the scalar step computes
        // them, and the lane's fast speed.
        let h_max = schedule.max_h();
        // Built in place (not a default array overwritten: the inputs are large).
        let inputs: [DynamicInput; LANES] = core::array::from_fn(|i| {
            if i < n {
                self.input(self.limits().clip(VehicleAction::new(accels[i], steers[i])))
            } else {
                DynamicInput::default()
            }
        });
        let mut fast = [[0.0; LANES]; FAST_FIELDS];
        let (mut accel, mut v_fast) = ([0.0; LANES], [0.0; LANES]);
        for (i, input) in inputs[..n].iter().enumerate() {
            for (col, v) in fast.iter_mut().zip(FastInput::new(input).to_array()) {
                col[i] = v;
            }
            (accel[i], v_fast[i]) = (input.accel, input.fast_speed(h_max));
        }
        let lane_state =
            |s: &[[f64; LANES]; 6], i: usize| -> [f64; 6] { core::array::from_fn(|k| s[k][i]) };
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
                &inputs[i],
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
                            &inputs[i],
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
            let mut block = Block {
                n,
                s: &mut s,
                rs: &mut rs,
                rc: &mut rc,
                scratch: &mut scratch,
            };
            block.fast::<I>(&fast, h);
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
        for lane in &mut s[HEADING][..n] {
            *lane = wrap_to_two_pi(*lane);
        }
        for (col, lane) in states.iter_mut().zip(&s) {
            col.copy_from_slice(&lane[..n]);
        }
    }
}

/// The first `n` lanes of a block while the fast kernel advances them by a sub-step: their
/// states `s` (one column per state field), the rotors `rs`, `rc` of `heading + slip`, and the
/// kernel's work arrays.
struct Block<'a> {
    n: usize,
    s: &'a mut [[f64; LANES]; 6],
    rs: &'a mut [f64; LANES],
    rc: &'a mut [f64; LANES],
    scratch: &'a mut Scratch,
}

// The lane loops index several lane arrays by the lane on purpose (that is what LLVM
// vectorizes).
#[allow(clippy::needless_range_loop)]
impl Block<'_> {
    /// The fast sub-step of `h` seconds under the step constants `inputs` (one column per field),
    /// bit for bit `Kernel::substep` on each lane: RK4 stage by stage across the lanes
    /// ([`Block::rk4`]), other integrators one lane after the other ([`Block::per_lane`]).
    #[inline(always)]
    fn fast<I: Kernel>(&mut self, inputs: &[[f64; LANES]; FAST_FIELDS], h: f64) {
        if I::STAGE_LANES {
            self.rk4::<I>(inputs, h);
        } else {
            self.per_lane::<I>(inputs, h);
        }
    }

    /// The fast kernel one lane after the other: the cores and paths, then [`Block::positions`].
    #[inline(always)]
    fn per_lane<I: Kernel>(&mut self, inputs: &[[f64; LANES]; FAST_FIELDS], h: f64) {
        let (n, s, scratch) = (self.n, &mut *self.s, &mut *self.scratch);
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
        self.positions::<I>(h);
    }

    /// The positions and rotors after the cores advanced, from the paths in the work arrays:
    /// `positions_small` on every lane (a loop without selects, which vectorizes well also on
    /// SSE2, where a select costs three instructions), then, on the rare lanes whose increments
    /// do not fit, `positions_full` from the start kept before; bit for bit the branch of
    /// `Kernel::substep`.
    #[inline(always)]
    fn positions<I: Kernel>(&mut self, h: f64) {
        let (n, s, rs, rc) = (self.n, &mut *self.s, &mut *self.rs, &mut *self.rc);
        let Scratch {
            theta,
            speeds,
            d,
            fits,
            keep,
            ..
        } = &mut *self.scratch;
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

    /// RK4 (only: `I` is `Rk4`) stage by stage across the lanes: each RK4 stage of the core is one
    /// loop over the lanes (short dependency chains, independent iterations, so the vector loop
    /// pipelines), with the very helpers `Rk4::core` is written with ([`rk4_speeds`], [`rates`],
    /// [`stage_point`], [`rk4_finish`]), then [`Block::positions`].
    #[inline(always)]
    fn rk4<I: Kernel>(&mut self, inputs: &[[f64; LANES]; FAST_FIELDS], h: f64) {
        let (n, s) = (self.n, &mut *self.s);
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
        } = &mut *self.scratch;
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
        self.positions::<I>(h);
    }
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
