//! The structure-of-arrays batch step of the drift model: many agents, one interval, states
//! updated in place.
//!
//! Each agent runs the kernel the scalar step runs (`SingleTrackDrift::motion`: the wheel solve,
//! the stiffness-aware body sub-steps), so its result is bit for bit that of stepping it alone.
//! The drift step branches per agent at every sub-step (the backward-Euler wheel solve, the
//! split count of the body step), so agents are stepped one after the other rather than in
//! vector lanes; `step_batch_par` splits the batch across threads.

use kinetics2d_integrate::{Batch, BatchStep, Schedule};
use kinetics2d_state::{PhysicsModel, VehicleAction, clamp_opt, wrap_to_two_pi};
use kinetics2d_tire::TireModel;

use crate::SingleTrackDrift;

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

    fn step_block(
        &self,
        states: [&mut [f64]; 8],
        [accels, steers]: [&[f64]; 2],
        schedule: Schedule,
    ) {
        let [xs, ys, headings, speeds, yaw_rates, slips, fronts, rears] = states;
        for i in 0..xs.len() {
            let action = self.limits().clip(VehicleAction::new(accels[i], steers[i]));
            let held = self.held(action.accel, action.steer);
            let x = [
                xs[i],
                ys[i],
                headings[i],
                clamp_opt(self.limits().speed, speeds[i]),
                yaw_rates[i],
                slips[i],
                fronts[i].max(0.0),
                rears[i].max(0.0),
            ];
            let [px, py, psi, v, psi_dot, beta, omega_f, omega_r] = self.motion(x, &held, schedule);
            (xs[i], ys[i], headings[i]) = (px, py, wrap_to_two_pi(psi));
            (speeds[i], yaw_rates[i], slips[i]) = (v, psi_dot, beta);
            (fronts[i], rears[i]) = (omega_f, omega_r);
        }
    }
}
