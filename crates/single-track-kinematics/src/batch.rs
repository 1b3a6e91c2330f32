//! The structure-of-arrays batch step of the kinematic single-track model: many agents of one
//! model, one interval, states updated in place, every agent bit for bit its scalar step. The
//! block kernel is `crate::fast`'s lane kernel (`fast/lanes.rs`).

use kinetics2d_integrate::{Batch, BatchStep, Euler, Rk4, Schedule, SingleTrackBackend};
use kinetics2d_state::PhysicsModel;

use crate::SingleTrackKinematics;

/// The states of a batch of kinematic single-track agents, one column per field, in the
/// order `[x, y, heading, speed]` (m, m, rad, signed m/s; the indices [`X`](crate::X),
/// [`Y`](crate::Y), [`HEADING`](crate::HEADING), [`SPEED`](crate::SPEED)), updated in place by [`BatchStep::step_batch`].
///
/// After a step the heading is wrapped to `[0, 2π)` and the speed is signed, as in the scalar
/// [`State`](kinetics2d_state::State). The derived quantities of the scalar output follow from
/// the columns and the action: `slip_angle = β`, velocity `v (cos(φ+β), sin(φ+β))`,
/// `yaw_rate = v cos β tan δ / L` ([`KinematicInput`](crate::KinematicInput)).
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
