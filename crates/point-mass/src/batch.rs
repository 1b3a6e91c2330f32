//! The structure-of-arrays batch step of the point mass: many agents, one interval, states
//! updated in place.
//!
//! Each agent runs the kernel the scalar step runs (`PointMass::motion`), so its result is bit
//! for bit that of stepping it alone. The point mass's step is a handful of operations with
//! data-dependent branches (the speed-limit root finding, the norm, `atan2`), so the agents are
//! stepped one after the other (about 10 ns each) rather than in vector lanes; the batch still
//! saves the per-call validation and `State` traffic, and `step_batch_par` splits it across
//! threads.

use kinetics2d_integrate::{Columns, Schedule};
use kinetics2d_state::{
    DVec2, Result, check_finite_columns, check_lengths, check_output_columns, resolve_interval,
    wrap_to_two_pi,
};

use crate::PointMass;

/// The states of a batch of point masses, one column per field (agent `i` is position
/// `(x[i], y[i])`, velocity `(vx[i], vy[i])`, `heading[i]`), updated in place by
/// [`PointMass::step_batch`]; plain `f64` slices a caller hands over from its own buffers. After
/// a step the heading is wrapped to `[0, 2π)`; the speed is the norm of `(vx, vy)`.
#[derive(Debug)]
pub struct PointMassBatch<'a> {
    /// Position x, m.
    pub x: &'a mut [f64],
    /// Position y, m.
    pub y: &'a mut [f64],
    /// Velocity x, m/s.
    pub vx: &'a mut [f64],
    /// Velocity y, m/s.
    pub vy: &'a mut [f64],
    /// Heading, rad.
    pub heading: &'a mut [f64],
}

impl<'a> PointMassBatch<'a> {
    /// The batch of the five columns (of equal length, checked when stepping).
    #[must_use]
    pub fn new(
        x: &'a mut [f64],
        y: &'a mut [f64],
        vx: &'a mut [f64],
        vy: &'a mut [f64],
        heading: &'a mut [f64],
    ) -> Self {
        Self {
            x,
            y,
            vx,
            vy,
            heading,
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
    fn columns(&self) -> [(&'static str, &[f64]); 5] {
        [
            ("x", &*self.x),
            ("y", &*self.y),
            ("heading", &*self.heading),
            ("vx", &*self.vx),
            ("vy", &*self.vy),
        ]
    }

    fn reborrow(&mut self) -> PointMassBatch<'_> {
        PointMassBatch {
            x: &mut *self.x,
            y: &mut *self.y,
            vx: &mut *self.vx,
            vy: &mut *self.vy,
            heading: &mut *self.heading,
        }
    }
}

/// A chunk of agents: their states and their accelerations.
struct Work<'a> {
    states: PointMassBatch<'a>,
    ax: &'a [f64],
    ay: &'a [f64],
}

impl Columns for Work<'_> {
    fn len(&self) -> usize {
        self.states.len()
    }

    fn split_at(self, mid: usize) -> (Self, Self) {
        let s = self.states;
        let (x0, x1) = s.x.split_at_mut(mid);
        let (y0, y1) = s.y.split_at_mut(mid);
        let (vx0, vx1) = s.vx.split_at_mut(mid);
        let (vy0, vy1) = s.vy.split_at_mut(mid);
        let (h0, h1) = s.heading.split_at_mut(mid);
        let (ax0, ax1) = self.ax.split_at(mid);
        let (ay0, ay1) = self.ay.split_at(mid);
        (
            Work {
                states: PointMassBatch::new(x0, y0, vx0, vy0, h0),
                ax: ax0,
                ay: ay0,
            },
            Work {
                states: PointMassBatch::new(x1, y1, vx1, vy1, h1),
                ax: ax1,
                ay: ay1,
            },
        )
    }
}

impl PointMass {
    /// Steps every agent of `batch` by one interval (`None`: the model's) under its
    /// acceleration `(ax[i], ay[i])`, in place; each agent's result is bit for bit what
    /// [`PhysicsModel::step`](kinetics2d_state::PhysicsModel::step) returns for it alone.
    ///
    /// ```
    /// use kinetics2d_point_mass::{PointMass, PointMassBatch, PointMassParams};
    /// let model = PointMass::new(PointMassParams::default()).unwrap();
    /// let (mut x, mut y, mut vx, mut vy, mut heading) = ([0.0; 2], [0.0; 2], [1.0, 0.0], [0.0; 2], [0.0; 2]);
    /// let mut batch = PointMassBatch::new(&mut x, &mut y, &mut vx, &mut vy, &mut heading);
    /// model.step_batch(&mut batch, &[0.0, 0.0], &[0.0, 2.0], None).unwrap();
    /// assert_eq!((x[0], vy[1]), (0.1, 0.2));
    /// ```
    ///
    /// # Errors
    /// Before stepping, with every state unchanged: `Error::BatchLength` for columns of
    /// different lengths; `Error::Agent` naming the lowest agent index with a non-finite number
    /// and the field; `Error::InvalidMilliseconds` for an interval of 0. After stepping:
    /// `Error::Agent` with `Error::Overflow` for an agent whose finite input overflowed (the
    /// columns then hold every agent's stepped state).
    pub fn step_batch(
        &self,
        batch: &mut PointMassBatch<'_>,
        ax: &[f64],
        ay: &[f64],
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = self.prepare(batch, ax, ay, interval)?;
        self.step_chunk(
            Work {
                states: batch.reborrow(),
                ax,
                ay,
            },
            schedule,
        );
        check_output_columns(&batch.columns())
    }

    /// [`PointMass::step_batch`] split into chunks of agents across the threads of the current
    /// rayon pool; bit for bit the same results on any number of threads.
    ///
    /// # Errors
    /// As [`PointMass::step_batch`].
    #[cfg(feature = "parallel")]
    pub fn step_batch_par(
        &self,
        batch: &mut PointMassBatch<'_>,
        ax: &[f64],
        ay: &[f64],
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = self.prepare(batch, ax, ay, interval)?;
        kinetics2d_integrate::par_for_each_chunk(
            Work {
                states: batch.reborrow(),
                ax,
                ay,
            },
            kinetics2d_integrate::PARALLEL_CHUNK,
            &|work: Work<'_>| self.step_chunk(work, schedule),
        );
        check_output_columns(&batch.columns())
    }

    fn prepare(
        &self,
        batch: &PointMassBatch<'_>,
        ax: &[f64],
        ay: &[f64],
        interval: Option<u32>,
    ) -> Result<Schedule> {
        check_lengths(
            batch.len(),
            &[
                ("y", batch.y.len()),
                ("vx", batch.vx.len()),
                ("vy", batch.vy.len()),
                ("heading", batch.heading.len()),
                ("ax", ax.len()),
                ("ay", ay.len()),
            ],
        )?;
        let [x, y, heading, vx, vy] = batch.columns();
        check_finite_columns(&[x, y, heading, vx, vy, ("ax", ax), ("ay", ay)])?;
        let interval = resolve_interval(interval, self.interval)?;
        Schedule::with_delta_t(interval, self.delta_t)
    }

    fn step_chunk(&self, work: Work<'_>, schedule: Schedule) {
        let Work { states, ax, ay } = work;
        for i in 0..states.len() {
            let accel = self.clip_accel(DVec2::new(ax[i], ay[i]));
            let (p, v, heading) = self.motion(
                DVec2::new(states.x[i], states.y[i]),
                DVec2::new(states.vx[i], states.vy[i]),
                states.heading[i],
                accel,
                schedule,
            );
            (states.x[i], states.y[i]) = (p.x, p.y);
            (states.vx[i], states.vy[i]) = (v.x, v.y);
            states.heading[i] = wrap_to_two_pi(heading);
        }
    }
}
