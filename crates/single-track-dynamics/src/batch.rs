//! The structure-of-arrays batch step of the dynamic single-track model: many agents of one
//! model, one interval, states updated in place, every agent bit for bit its scalar step. The
//! block kernel is `crate::fast`'s lane kernel (`fast/lanes.rs`).

use kinetics2d_integrate::{Batch, BatchStep, Euler, Rk4, Schedule, SingleTrackBackend};
use kinetics2d_state::PhysicsModel;

use crate::SingleTrackDynamics;

/// The states of a batch of dynamic single-track agents, one column per field, in the order
/// `[x, y, heading, speed, yaw_rate, slip_angle]` (m, m, rad, signed m/s, rad/s, rad; the
/// indices [`X`](crate::X) to [`SLIP`](crate::SLIP)), updated in place by [`BatchStep::step_batch`].
///
/// The yaw rate and slip angle are always carried: where a scalar
/// [`State`](kinetics2d_state::State) would have none, fill in the kinematic values
/// ([`DynamicInput::beta_k`](crate::DynamicInput::beta_k),
/// [`DynamicInput::kinematic_yaw_rate`](crate::DynamicInput::kinematic_yaw_rate)), as the scalar step does.
/// After a step the heading is wrapped to `[0, 2π)`.
///
/// ```
/// use kinetics2d_single_track_dynamics::{
///     ActionColumns, BatchStep, DynamicBatch, PhysicsModel, SingleTrackDynamics,
///     SingleTrackDynamicsParams, State, VehicleAction,
/// };
///
/// let model = SingleTrackDynamics::new(SingleTrackDynamicsParams::bmw_320i()).unwrap();
/// let mut cols = [vec![0.0; 2], vec![0.0; 2], vec![0.0; 2], vec![15.0, 0.5], vec![0.0; 2], vec![0.0; 2]];
/// let mut batch = DynamicBatch::new(cols.each_mut().map(|c| c.as_mut_slice()));
/// model.step_batch(&mut batch, ActionColumns::new(&[0.0, 1.0], &[0.05, 0.3]), None).unwrap();
///
/// let start = State::new(0, 0.0, 0.0, 0.0, 15.0).with_yaw_rate(0.0).with_slip_angle(0.0);
/// let alone = model.step(&start, VehicleAction::new(0.0, 0.05), None).unwrap().state;
/// assert_eq!((cols[0][0], cols[4][0]), (alone.position.x, alone.yaw_rate.unwrap()));
/// ```
pub type DynamicBatch<'a> = Batch<'a, 6>;

impl BatchStep<6> for SingleTrackDynamics {
    const STATE_COLUMNS: [&'static str; 6] =
        ["x", "y", "heading", "speed", "yaw_rate", "slip_angle"];
    const ACTION_COLUMNS: [&'static str; 2] = ["accel", "steer"];

    fn step_block(&self, states: [&mut [f64]; 6], actions: [&[f64]; 2], schedule: Schedule) {
        match self.params().backend {
            SingleTrackBackend::Euler => self.step_lanes::<Euler>(states, actions, schedule),
            SingleTrackBackend::Rk4 => self.step_lanes::<Rk4>(states, actions, schedule),
        }
    }
}
