//! Verification of the dynamic model: each clearly infeasible transition is rejected by its
//! own outer bound; a pass says which check decided (the outer bounds).

use kinetics2d_single_track_dynamics::{Check, SingleTrackDynamics, SingleTrackDynamicsParams};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};

fn model() -> SingleTrackDynamics {
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(-5.0, 45.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap()
}

// The legal transition at 10 m/s under a = 1 m/s², δ = 0.2 rad; the gaps' trajectory spoiled
// by 1 m/s more after its third step.
kinetics2d_testkit::legal_transition_tests! {
    model: model(),
    action: VehicleAction::new(1.0, 0.2);
    legal_transition_passes_the_outer_bounds within 1e-4;
    rejects: Check {
        #[case::speed_outside_speed_range(|s: &mut State| s.speed = 46.0, Check::Speed)]
        // −1 m/s in 0.1 s is −10 m/s²; the range allows −8.
        #[case::braking_beyond_accel_range(|s: &mut State| s.speed = 9.0, Check::Accel)]
        // +5 m/s² > 3.
        #[case::accelerating_beyond_accel_range(|s: &mut State| s.speed = 10.5, Check::Accel)]
        #[case::displacement_beyond_maximum_travel(|s: &mut State| s.position.y += 0.5, Check::Displacement)]
    }
    gaps: 3, |s: &mut State| s.speed += 1.0, Check::Accel;
}
