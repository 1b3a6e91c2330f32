//! The drive every model example runs and the table it prints: the time, position, speed and
//! heading of every `every`-th state, then the example's own columns.

use std::fmt::Write as _;

use kinetics2d::prelude::{Error, PhysicsModel, State};

/// Steps `model` `steps` times from `state` under `action(k, state)` (step `k`, from 0),
/// printing a header (`t [s]`, `x [m]`, `y [m]`, `v [m/s]`, `h [rad]`, then `columns`) and
/// every `every`-th state's row with the values `extra(state)` of `columns`.
///
/// # Errors
/// The first error of a step.
pub fn drive<M: PhysicsModel>(
    model: &M,
    mut state: State,
    (steps, every): (u32, u32),
    columns: &[&str],
    action: impl Fn(u32, &State) -> M::Action,
    extra: impl Fn(&State) -> Vec<f64>,
) -> Result<State, Error> {
    let mut header = format!(
        "{:>6} {:>8} {:>8} {:>8} {:>8}",
        "t [s]", "x [m]", "y [m]", "v [m/s]", "h [rad]"
    );
    for name in columns {
        let _ = write!(header, " {name:>9}");
    }
    println!("{header}");
    for k in 0..steps {
        state = model.step(&state, action(k, &state), None)?.state;
        if k % every == every - 1 {
            let mut row = format!(
                "{:>6.1} {:>8.3} {:>8.3} {:>8.3} {:>8.4}",
                state.frame as f64 / 1000.0,
                state.x(),
                state.y(),
                state.speed,
                state.heading
            );
            for value in extra(&state) {
                let _ = write!(row, " {value:>9.4}");
            }
            println!("{row}");
        }
    }
    Ok(state)
}
