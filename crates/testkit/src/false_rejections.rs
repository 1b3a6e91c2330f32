//! tactics2d master's false rejections (research report §4), for any single-track model: its
//! `verify_state` rejects the model's own output for rest to rest, straight driving at
//! constant speed, headings near π and turns above about 55 % of the steering range. Each
//! function steps the model through one of these and asserts that every transition is
//! accepted ([`crate::verify::assert_accepted`]).

use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_verify::{Transition, Verifier};

use crate::verify::assert_accepted;

/// The reference scenarios' ranges: steering ±0.5 rad, speed [0, 30] m/s, acceleration
/// [−8, 3] m/s² (in the order steer, speed, accel).
pub const REFERENCE_RANGES: [RangeSpec; 3] = [
    RangeSpec::Pair(-0.5, 0.5),
    RangeSpec::Pair(0.0, 30.0),
    RangeSpec::Pair(-8.0, 3.0),
];

/// From rest at (12, −3) heading 1 rad, one step under a coast with steer 0.3 and one under
/// full braking with steer −0.5 (master: its y interval is reversed): both stay at speed 0 and
/// are accepted, as is a hand-built copy of the rest state 100 ms later. Returns the rest state
/// and the two stepped states.
pub fn rest_to_rest<M>(model: &M) -> (State, [State; 2])
where
    M: PhysicsModel<Action = VehicleAction> + Verifier,
{
    let rest = State::new(0, 12.0, -3.0, 1.0, 0.0);
    let next = [VehicleAction::new(0.0, 0.3), VehicleAction::new(-8.0, -0.5)].map(|action| {
        let next = model
            .step(&rest, action, None)
            .unwrap_or_else(|e| panic!("{e}"))
            .state;
        assert_eq!(next.speed, 0.0, "{action:?}");
        assert_accepted(model, &next, &rest);
        next
    });
    let mut same = rest;
    same.frame = 100;
    assert_accepted(model, &same, &rest);
    (rest, next)
}

/// Straight at 10 m/s: `steps` steps of the model under no input, each accepted, and the
/// hand-built transition from (0, 0) to (1, 0) in 100 ms at 10 m/s (master: x = 1.0 exceeds
/// its bound 0.9995, multiplied by `cos β_max < 1`). Returns the first stepped state and the
/// verdict on the hand-built transition.
pub fn straight_at_constant_speed<M>(
    model: &M,
    steps: usize,
) -> (State, Transition<<M as Verifier>::Action>)
where
    M: PhysicsModel<Action = VehicleAction> + Verifier,
{
    let start = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let mut last = start;
    let mut first = None;
    for _ in 0..steps {
        let next = model
            .step(&last, VehicleAction::new(0.0, 0.0), None)
            .unwrap_or_else(|e| panic!("{e}"))
            .state;
        assert_accepted(model, &next, &last);
        first.get_or_insert(next);
        last = next;
    }
    let verdict = assert_accepted(model, &State::new(100, 1.0, 0.0, 0.0, 10.0), &start);
    (first.expect("at least one step"), verdict)
}

/// One step from heading `heading` (near π) at 8 m/s under accel 0.5 and `steer`, accepted
/// (master: the x interval is reversed for headings near π).
pub fn heading_near_pi<M>(model: &M, heading: f64, steer: f64)
where
    M: PhysicsModel<Action = VehicleAction> + Verifier,
{
    let last = State::new(0, 50.0, 20.0, heading, 8.0);
    let next = model
        .step(&last, VehicleAction::new(0.5, steer), None)
        .unwrap_or_else(|e| panic!("{e}"))
        .state;
    assert_accepted(model, &next, &last);
}

/// `steps` steps at `speed` turning at `fraction` of the reference steering range (0.5 rad),
/// left and right, each accepted (master's yaw bound `v/L · sin(atan(lr/L · δ))` is below the
/// model's `v cos β tan δ / L` from about 55 % of the range on; a fraction above 1 is clipped
/// to the maximum). Several steps let a carried yaw rate build up.
pub fn turn_above_half_steer<M>(model: &M, fraction: f64, speed: f64, steps: usize)
where
    M: PhysicsModel<Action = VehicleAction> + Verifier,
{
    for steer in [0.5 * fraction, -0.5 * fraction] {
        let mut last = State::new(0, 0.0, 0.0, 1.0, speed);
        for _ in 0..steps {
            let next = model
                .step(&last, VehicleAction::new(0.0, steer), None)
                .unwrap_or_else(|e| panic!("{e}"))
                .state;
            assert_accepted(model, &next, &last);
            last = next;
        }
    }
}

/// The case grids of [`heading_near_pi`] and [`turn_above_half_steer`] as `rstest` tests, each
/// case reported on its own, for the model `$model` (an expression, evaluated once per case):
/// `heading_near_pi` for headings π − 0.01, π and π + 0.01 (π plus an offset of −0.01, 0 or
/// 0.01: the same numbers, as `a − b` is `a + (−b)` in f64) times steers −0.2, 0 and 0.2;
/// `turn_above_half_steer` for fractions 0.6, 0.75, 0.9, 1.0 and 1.4 of the steering range
/// times speeds 2, 8 and 25 m/s, ten steps each (so that the carried yaw rate builds up).
///
/// A macro because the grid is the test functions' own `#[values]` attributes: a function
/// cannot hand them to `rstest`. The calling crate has `rstest` as a dev-dependency.
#[macro_export]
macro_rules! heading_and_turn_false_rejection_tests {
    ($model:expr) => {
        /// One step from a heading near π is accepted (the heading π plus `offset`).
        #[::rstest::rstest]
        fn heading_near_pi(
            #[values(-0.01, 0.0, 0.01)] offset: f64,
            #[values(-0.2, 0.0, 0.2)] steer: f64,
        ) {
            let heading = ::core::f64::consts::PI + offset;
            $crate::false_rejections::heading_near_pi(&$model, heading, steer);
        }

        /// Ten steps, so that the carried yaw rate builds up.
        #[::rstest::rstest]
        fn turn_above_half_steer(
            #[values(0.6, 0.75, 0.9, 1.0, 1.4)] fraction: f64,
            #[values(2.0, 8.0, 25.0)] speed: f64,
        ) {
            $crate::false_rejections::turn_above_half_steer(&$model, fraction, speed, 10);
        }
    };
}
