//! The structure-of-arrays batch step of the point mass: many agents, one interval, states
//! updated in place.
//!
//! Each agent runs the kernel the scalar step runs (`PointMass::motion`), so its result is bit
//! for bit that of stepping it alone. The point mass's step is a handful of operations with
//! data-dependent branches (the speed-limit root finding, the norm, `atan2`), so the agents are
//! stepped one after the other (about 10 ns each) rather than in vector lanes; the batch still
//! saves the per-call validation and `State` traffic, and `step_batch_par` splits it across
//! threads.

use kinetics2d_integrate::{Batch, BatchStep, Schedule};
use kinetics2d_state::{DVec2, wrap_to_two_pi};

use crate::PointMass;

/// The states of a batch of point masses, one column per field, in the order `[x, y, vx, vy,
/// heading]` (position m, velocity m/s, heading rad), updated in place by
/// [`BatchStep::step_batch`]. After a step the heading is wrapped to `[0, 2π)`; the speed is the
/// norm of `(vx, vy)`. The action columns are the acceleration `(ax, ay)`, m/s².
///
/// ```
/// use kinetics2d_point_mass::{ActionColumns, BatchStep, PhysicsModel, PointMass, PointMassBatch, PointMassParams};
/// let model = PointMass::new(PointMassParams::default()).unwrap();
/// let (mut x, mut y, mut vx, mut vy, mut heading) = ([0.0; 2], [0.0; 2], [1.0, 0.0], [0.0; 2], [0.0; 2]);
/// let mut batch = PointMassBatch::new([&mut x, &mut y, &mut vx, &mut vy, &mut heading]);
/// model.step_batch(&mut batch, ActionColumns::new(&[0.0, 0.0], &[0.0, 2.0]), None).unwrap();
/// assert_eq!((x[0], vy[1]), (0.1, 0.2));
/// ```
pub type PointMassBatch<'a> = Batch<'a, 5>;

impl BatchStep<5> for PointMass {
    const STATE_COLUMNS: [&'static str; 5] = ["x", "y", "vx", "vy", "heading"];
    const ACTION_COLUMNS: [&'static str; 2] = ["ax", "ay"];
    // As `State::validate`: position, heading, velocity.
    const CHECK_ORDER: [usize; 5] = [0, 1, 4, 2, 3];

    fn step_block(&self, states: [&mut [f64]; 5], [ax, ay]: [&[f64]; 2], schedule: Schedule) {
        let [xs, ys, vxs, vys, headings] = states;
        for i in 0..xs.len() {
            let accel = self.clip_accel(DVec2::new(ax[i], ay[i]));
            let (p, v, heading) = self.motion(
                DVec2::new(xs[i], ys[i]),
                DVec2::new(vxs[i], vys[i]),
                headings[i],
                accel,
                schedule,
            );
            (xs[i], ys[i]) = (p.x, p.y);
            (vxs[i], vys[i]) = (v.x, v.y);
            headings[i] = wrap_to_two_pi(heading);
        }
    }
}
