//! The structure-of-arrays batch step of the drift model: many agents, one interval, states
//! updated in place.
//!
//! Agents are stepped in groups side by side through the integrator's own stage text on vector
//! lanes (`fast/lanes.rs`); a lane that needs what the lane kernel does not do (a stage's
//! bracketed wheel solve, a split sub-step at walking pace, a speed-range crossing) is stepped
//! again by the scalar sub-step, so every agent's result is bit for bit that of stepping it
//! alone. `step_batch_par` splits the batch across threads.

use kinetics2d_integrate::{Batch, BatchStep, Schedule, SingleTrackBackend};
use kinetics2d_state::PhysicsModel;
use kinetics2d_tire::TireModel;

use crate::SingleTrackDrift;
use crate::scheme::{ARK4, IMEX_EULER};

/// The states of a batch of drift agents, one column per field, in the order `[x, y,
/// heading, speed, yaw_rate, slip_angle, omega_front, omega_rear]` (m, m, rad, m/s, rad/s, rad,
/// rad/s, rad/s), updated in place by [`BatchStep::step_batch`]. Every field is carried: where
/// a scalar [`State`](kinetics2d_state::State) would have none, fill in the values the scalar
/// step starts from (the kinematic slip angle and yaw rate,
/// [`rolling_wheel_speeds`](crate::rolling_wheel_speeds)). After a step the heading is
/// wrapped to `[0, 2π)`.
///
/// ```
/// use kinetics2d_single_track_drift::{
///     ActionColumns, BatchStep, DriftBatch, PhysicsModel, SingleTrackDrift, SingleTrackDriftParams,
/// };
/// let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).unwrap();
/// let mut cols = [[0.0; 2], [0.0; 2], [0.0; 2], [12.0; 2], [0.0; 2], [0.0; 2], [38.0; 2], [38.0; 2]];
/// let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
/// model.step_batch(&mut batch, ActionColumns::new(&[1.0, -1.0], &[0.05, 0.0]), None).unwrap();
/// assert!(cols[0][0] > 1.0 && cols[3][0] > cols[3][1]);
/// ```
pub type DriftBatch<'a> = Batch<'a, 8>;

impl<T: TireModel + Copy + Sync> BatchStep<8> for SingleTrackDrift<T> {
    const STATE_COLUMNS: [&'static str; 8] = [
        "x",
        "y",
        "heading",
        "speed",
        "yaw_rate",
        "slip_angle",
        "omega_front",
        "omega_rear",
    ];
    const ACTION_COLUMNS: [&'static str; 2] = ["accel", "steer"];
    // A drift step costs about 50 kinematic ones: smaller chunks keep both threads busy.
    const PARALLEL_CHUNK: usize = kinetics2d_integrate::PARALLEL_CHUNK / 16;

    fn step_block(&self, states: [&mut [f64]; 8], actions: [&[f64]; 2], schedule: Schedule) {
        match self.params().backend {
            SingleTrackBackend::Euler => self.step_lanes(&IMEX_EULER, states, actions, schedule),
            SingleTrackBackend::Rk4 => self.step_lanes(&ARK4, states, actions, schedule),
        }
    }
}
