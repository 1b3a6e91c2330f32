//! The structure-of-arrays batch step of the drift model: many agents, one interval, states
//! updated in place.
//!
//! Each agent runs the kernel the scalar step runs (`SingleTrackDrift::motion`: the wheel solve,
//! the stiffness-aware body sub-steps), so its result is bit for bit that of stepping it alone.
//! The drift step branches per agent at every sub-step (the backward-Euler wheel solve, the
//! split count of the body step), so agents are stepped one after the other rather than in
//! vector lanes; `step_batch_par` splits the batch across threads.

use kinetics2d_integrate::{Columns, Schedule};
use kinetics2d_state::{
    ActionColumns, Result, check_finite_columns, check_lengths, check_output_columns, clamp_opt,
    resolve_interval, wrap_to_two_pi,
};
use kinetics2d_tire::TireModel;

use crate::SingleTrackDrift;

/// The states of a batch of drift agents, one column per field (agent `i` is `x[i]`, `y[i]`,
/// `heading[i]`, `speed[i]`, `yaw_rate[i]`, `slip_angle[i]`, `omega_front[i]`,
/// `omega_rear[i]`), updated in place by [`SingleTrackDrift::step_batch`]; plain `f64` slices a
/// caller hands over from its own buffers. Every field is carried: where a scalar
/// [`State`](kinetics2d_state::State) would have none, fill in the values the scalar step
/// starts from (the kinematic slip angle and yaw rate,
/// [`rolling_wheel_speeds`](crate::rolling_wheel_speeds)). After a step the heading is
/// wrapped to `[0, 2π)`.
#[derive(Debug)]
pub struct DriftBatch<'a> {
    /// Centre-of-gravity x, m.
    pub x: &'a mut [f64],
    /// Centre-of-gravity y, m.
    pub y: &'a mut [f64],
    /// Heading, rad.
    pub heading: &'a mut [f64],
    /// Speed, m/s.
    pub speed: &'a mut [f64],
    /// Yaw rate, rad/s.
    pub yaw_rate: &'a mut [f64],
    /// Slip angle, rad.
    pub slip_angle: &'a mut [f64],
    /// Front wheel speed, rad/s.
    pub omega_front: &'a mut [f64],
    /// Rear wheel speed, rad/s.
    pub omega_rear: &'a mut [f64],
}

impl<'a> DriftBatch<'a> {
    /// The batch of the eight columns, in the order of the fields (of equal length, checked
    /// when stepping).
    #[must_use]
    pub fn new(columns: [&'a mut [f64]; 8]) -> Self {
        let [
            x,
            y,
            heading,
            speed,
            yaw_rate,
            slip_angle,
            omega_front,
            omega_rear,
        ] = columns;
        Self {
            x,
            y,
            heading,
            speed,
            yaw_rate,
            slip_angle,
            omega_front,
            omega_rear,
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
    fn columns(&self) -> [(&'static str, &[f64]); 8] {
        [
            ("x", &*self.x),
            ("y", &*self.y),
            ("heading", &*self.heading),
            ("speed", &*self.speed),
            ("yaw_rate", &*self.yaw_rate),
            ("slip_angle", &*self.slip_angle),
            ("omega_front", &*self.omega_front),
            ("omega_rear", &*self.omega_rear),
        ]
    }

    fn reborrow(&mut self) -> DriftBatch<'_> {
        DriftBatch::new([
            &mut *self.x,
            &mut *self.y,
            &mut *self.heading,
            &mut *self.speed,
            &mut *self.yaw_rate,
            &mut *self.slip_angle,
            &mut *self.omega_front,
            &mut *self.omega_rear,
        ])
    }
}

/// A chunk of agents: their states and their actions.
struct Work<'a> {
    states: DriftBatch<'a>,
    actions: ActionColumns<'a>,
}

impl Columns for Work<'_> {
    fn len(&self) -> usize {
        self.states.len()
    }

    fn split_at(self, mid: usize) -> (Self, Self) {
        let s = self.states;
        let cols = [
            s.x,
            s.y,
            s.heading,
            s.speed,
            s.yaw_rate,
            s.slip_angle,
            s.omega_front,
            s.omega_rear,
        ];
        let mut left: [&mut [f64]; 8] = Default::default();
        let mut right: [&mut [f64]; 8] = Default::default();
        for ((c, l), r) in cols.into_iter().zip(&mut left).zip(&mut right) {
            (*l, *r) = c.split_at_mut(mid);
        }
        let (a0, a1) = self.actions.accel.split_at(mid);
        let (d0, d1) = self.actions.steer.split_at(mid);
        (
            Work {
                states: DriftBatch::new(left),
                actions: ActionColumns::new(a0, d0),
            },
            Work {
                states: DriftBatch::new(right),
                actions: ActionColumns::new(a1, d1),
            },
        )
    }
}

impl<T: TireModel + Copy + Sync> SingleTrackDrift<T> {
    /// Steps every agent of `batch` by one interval (`None`: the model's) under its action
    /// `(actions.accel[i], actions.steer[i])`, in place; each agent's result is bit for bit
    /// what [`PhysicsModel::step`](kinetics2d_state::PhysicsModel::step) returns for it alone
    /// (with every optional field of its state set).
    ///
    /// ```
    /// use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
    /// use kinetics2d_state::ActionColumns;
    /// let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).unwrap();
    /// let mut cols = [[0.0; 2], [0.0; 2], [0.0; 2], [12.0; 2], [0.0; 2], [0.0; 2], [38.0; 2], [38.0; 2]];
    /// let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
    /// model.step_batch(&mut batch, ActionColumns::new(&[1.0, -1.0], &[0.05, 0.0]), None).unwrap();
    /// assert!(cols[0][0] > 1.0 && cols[3][0] > cols[3][1]);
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
        batch: &mut DriftBatch<'_>,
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

    /// [`SingleTrackDrift::step_batch`] split into chunks of agents across the threads of the
    /// current rayon pool; bit for bit the same results on any number of threads.
    ///
    /// # Errors
    /// As [`SingleTrackDrift::step_batch`].
    #[cfg(feature = "parallel")]
    pub fn step_batch_par(
        &self,
        batch: &mut DriftBatch<'_>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = self.prepare(batch, actions, interval)?;
        // A drift step costs about 50 kinematic ones: smaller chunks keep both threads busy.
        kinetics2d_integrate::par_for_each_chunk(
            Work {
                states: batch.reborrow(),
                actions,
            },
            kinetics2d_integrate::PARALLEL_CHUNK / 16,
            &|work: Work<'_>| self.step_chunk(work, schedule),
        );
        check_output_columns(&batch.columns())
    }

    fn prepare(
        &self,
        batch: &DriftBatch<'_>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<Schedule> {
        let columns = batch.columns();
        let mut lengths: Vec<(&'static str, usize)> =
            columns[1..].iter().map(|(f, c)| (*f, c.len())).collect();
        lengths.extend(actions.columns().map(|(f, c)| (f, c.len())));
        check_lengths(batch.len(), &lengths)?;
        let mut all = columns.to_vec();
        all.extend(actions.columns());
        check_finite_columns(&all)?;
        let interval = resolve_interval(interval, self.params().interval)?;
        Schedule::new(interval, self.params().delta_t)
    }

    fn step_chunk(&self, work: Work<'_>, schedule: Schedule) {
        let Work { states: s, actions } = work;
        for i in 0..s.len() {
            let accel = clamp_opt(self.accel_range(), actions.accel[i]);
            let delta = clamp_opt(self.steer_range(), actions.steer[i]);
            let held = self.held(accel, delta);
            let x = [
                s.x[i],
                s.y[i],
                s.heading[i],
                clamp_opt(self.speed_range(), s.speed[i]),
                s.yaw_rate[i],
                s.slip_angle[i],
                s.omega_front[i].max(0.0),
                s.omega_rear[i].max(0.0),
            ];
            let [px, py, psi, v, psi_dot, beta, omega_f, omega_r] = self.motion(x, &held, schedule);
            (s.x[i], s.y[i], s.heading[i]) = (px, py, wrap_to_two_pi(psi));
            (s.speed[i], s.yaw_rate[i], s.slip_angle[i]) = (v, psi_dot, beta);
            (s.omega_front[i], s.omega_rear[i]) = (omega_f, omega_r);
        }
    }
}
