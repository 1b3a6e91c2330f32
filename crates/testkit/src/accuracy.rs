//! The accuracy tests' manoeuvre and fine reference: a model's steps against its own
//! right-hand side integrated with RK4 at a step a hundred times finer.

use kinetics2d_integrate::{Integrator, Rk4};
use kinetics2d_state::{State, VehicleAction};

/// The smooth manoeuvre at step `k` of 100 ms (`t = 0.1 k` s): acceleration
/// `0.5 sin(2πt/4)` m/s², steering `steer · sin(2πt/3)` rad.
#[must_use]
pub fn smooth_manoeuvre(k: usize, steer: f64) -> VehicleAction {
    #[allow(clippy::cast_precision_loss, reason = "k counts steps of a 10 s run")]
    let t = 0.1 * k as f64;
    VehicleAction::new(
        0.5 * (core::f64::consts::TAU * t / 4.0).sin(),
        steer * (core::f64::consts::TAU * t / 3.0).sin(),
    )
}

/// `x` advanced 100 ms under `x' = rates(x)` by RK4 in 2 000 steps of 0.05 ms.
pub fn fine_rk4_100ms<const N: usize>(
    x: [f64; N],
    rates: impl Fn(&[f64; N]) -> [f64; N],
) -> [f64; N] {
    let mut x = x;
    for _ in 0..2000 {
        x = Rk4::step(&rates, &x, 0.05e-3);
    }
    x
}

/// The distance from `state`'s position to the fine reference's `(x[0], x[1])`, m.
#[must_use]
pub fn position_error(state: &State, fine: &[f64]) -> f64 {
    ((state.x() - fine[0]).powi(2) + (state.y() - fine[1]).powi(2)).sqrt()
}
