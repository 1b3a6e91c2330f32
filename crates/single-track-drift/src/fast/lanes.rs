//! The drift batch's lane kernel: groups of [`WIDTH`] vehicles stepped side by side through the
//! integrator's stage text ([`ark_step`]) on [`Lanes`], so that the vehicles' tire evaluations
//! share vector instructions. Per sub-step, a lane whose stage solves were not all accepted,
//! whose sub-step the scalar step would split (the body stiff, at walking pace) or whose speed
//! leaves its range is stepped again from its saved start by the scalar sub-step
//! ([`crate::scheme::Scalar::substep`]); every other lane did exactly the scalar sub-step's operations. So
//! every vehicle ends bit for bit where the scalar step takes it (`fast/mod.rs` names the
//! tests).

use kinetics2d_integrate::Schedule;
use kinetics2d_math::{Lanes, Rotor, Two};
use kinetics2d_state::{PhysicsModel, VehicleAction, clamp_opt, wrap_to_two_pi};
use kinetics2d_tire::TireModel;

use crate::SingleTrackDrift;
use crate::rhs::Held;
use crate::scheme::{Inputs, Mode, Motion, Tableau, ark_step, pieces};

/// Vehicles per lane group: one vector per axle quantity (2 with SSE2, the default x86-64
/// target; 4 with AVX). Measured on SSE2 (callgrind, batch of 4096 in the bench's mix): 219,000
/// instructions per vehicle and step with 2, 245,000 with 4, 242,000 with 8 (the wider, the more
/// often a lane leaves a kernel's uniform short path), against 233,000 for the scalar step per
/// vehicle. Every width gives the same bits.
pub(crate) const WIDTH: usize = if cfg!(target_feature = "avx") { 4 } else { 2 };

impl<const K: usize> Motion<Lanes<K>> {
    /// The lanes `f(0), f(1), ...` side by side.
    fn gather(f: impl Fn(usize) -> Motion<f64>) -> Self {
        let lanes: [Motion<f64>; K] = core::array::from_fn(f);
        let pick = |g: &dyn Fn(&Motion<f64>) -> f64| Lanes(lanes.each_ref().map(g));
        Self {
            x: pick(&|m| m.x),
            y: pick(&|m| m.y),
            heading: pick(&|m| m.heading),
            speed: pick(&|m| m.speed),
            yaw_rate: pick(&|m| m.yaw_rate),
            slip: pick(&|m| m.slip),
            omega: Two(pick(&|m| m.omega.0[0]), pick(&|m| m.omega.0[1])),
            rotor: (pick(&|m| m.rotor.0), pick(&|m| m.rotor.1)),
        }
    }

    /// Lane `j`.
    fn lane(&self, j: usize) -> Motion<f64> {
        Motion {
            x: self.x.0[j],
            y: self.y.0[j],
            heading: self.heading.0[j],
            speed: self.speed.0[j],
            yaw_rate: self.yaw_rate.0[j],
            slip: self.slip.0[j],
            omega: Lanes([self.omega.0.0[j], self.omega.1.0[j]]),
            rotor: (self.rotor.0.0[j], self.rotor.1.0[j]),
        }
    }

    /// Sets lane `j`.
    fn set_lane(&mut self, j: usize, m: &Motion<f64>) {
        self.x.0[j] = m.x;
        self.y.0[j] = m.y;
        self.heading.0[j] = m.heading;
        self.speed.0[j] = m.speed;
        self.yaw_rate.0[j] = m.yaw_rate;
        self.slip.0[j] = m.slip;
        (self.omega.0.0[j], self.omega.1.0[j]) = (m.omega.0[0], m.omega.0[1]);
        (self.rotor.0.0[j], self.rotor.1.0[j]) = m.rotor;
    }

    /// Re-evaluates every lane's rotor from its angle, as [`Motion::resync`] does.
    fn resync(&mut self) {
        for j in 0..K {
            let r = Rotor::new(self.heading.0[j] + self.slip.0[j]);
            (self.rotor.0.0[j], self.rotor.1.0[j]) = (r.sin, r.cos);
        }
    }
}

impl<T: TireModel + Copy> SingleTrackDrift<T> {
    /// Steps a block of agents (columns as [`crate::DriftBatch`]) in groups of [`WIDTH`]; a last
    /// group that is not full is padded with copies of its first agent, whose results are
    /// dropped.
    pub(crate) fn step_lanes<const S: usize>(
        &self,
        t: &Tableau<S>,
        mut states: [&mut [f64]; 8],
        actions: [&[f64]; 2],
        schedule: Schedule,
    ) {
        let n = states[0].len();
        let mut start = 0;
        while start < n {
            let end = (start + WIDTH).min(n);
            self.group::<S, WIDTH>(t, &mut states, start, end, actions, schedule);
            start = end;
        }
    }

    /// Agents `start..end` (at most `K`) side by side.
    #[allow(clippy::needless_range_loop)]
    fn group<const S: usize, const K: usize>(
        &self,
        t: &Tableau<S>,
        states: &mut [&mut [f64]; 8],
        start: usize,
        end: usize,
        [accels, steers]: [&[f64]; 2],
        schedule: Schedule,
    ) {
        let range = self.limits().speed;
        let agent = |j: usize| if start + j < end { start + j } else { start };
        let held: [Held; K] = core::array::from_fn(|j| {
            let i = agent(j);
            let a = self.limits().clip(VehicleAction::new(accels[i], steers[i]));
            self.held(a.accel, a.steer)
        });
        let lanes_held = Held::<Lanes<K>>::gather(|j| held[j]);
        let mut m = Motion::<Lanes<K>>::gather(|j| {
            let i = agent(j);
            Motion::new([
                states[0][i],
                states[1][i],
                states[2][i],
                clamp_opt(range, states[3][i]),
                states[4][i],
                states[5][i],
                states[6][i].max(0.0),
                states[7][i].max(0.0),
            ])
        });
        let inputs = Inputs {
            c: &self.consts,
            tire: &self.params().tire,
            held: &lanes_held,
        };
        let mut rides: [Option<Held>; K] = [None; K];
        for (step, h) in schedule.into_iter().enumerate() {
            if step > 0 && Rotor::resyncs(step) {
                m.resync();
            }
            let before = m;
            let (next, accepted) = ark_step(&inputs, t, Mode::Free, &before, h, &mut |_| None);
            m = next;
            for j in 0..K {
                let redo = !accepted.0[j]
                    || pieces(t, self.body_stiffness, before.speed.0[j], h) > 1
                    || range.is_some_and(|r| !r.contains(next.speed.0[j]));
                if redo {
                    let mut lane = before.lane(j);
                    self.scalar(&held[j], &mut rides[j])
                        .substep(t, &mut lane, h);
                    m.set_lane(j, &lane);
                }
            }
        }
        for j in 0..end - start {
            let i = start + j;
            let x = m.lane(j).to_array();
            states[0][i] = x[0];
            states[1][i] = x[1];
            states[2][i] = wrap_to_two_pi(x[2]);
            for k in 3..8 {
                states[k][i] = x[k];
            }
        }
    }
}
