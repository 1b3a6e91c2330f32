//! The test every standalone crate runs, included by each one's `src/lib.rs`, which names its
//! model crate: everything the test uses comes from that one crate. The four cases (each model's
//! names, start columns and action) are the arms of `depend_on_one_crate!`.

/// Builds the model from its crate alone, steps it with both of its backends, verifies the
/// model's own trajectory and refuses a teleport, and steps a one-agent batch (`$columns`: the
/// start state as the batch's columns, under the action `(0.5, 0)`). Called with a model
/// crate's name, it runs that crate's case.
macro_rules! depend_on_one_crate {
    (kinetics2d_point_mass) => {
        depend_on_one_crate!(@case kinetics2d_point_mass, PointMass, PointMassParams,
            PointMassBackend { Newton, Euler }, PointMassBatch,
            kinetics2d_point_mass::DVec2::new(0.5, 0.0),
            [0.0, 0.0, 5.0, 0.0, 0.0].map(|v| vec![v]));
    };
    (kinetics2d_single_track_kinematics) => {
        depend_on_one_crate!(@case kinetics2d_single_track_kinematics, SingleTrackKinematics,
            SingleTrackKinematicsParams, SingleTrackBackend { Rk4, Euler }, KinematicBatch,
            kinetics2d_single_track_kinematics::VehicleAction::new(0.5, 0.0),
            [0.0, 0.0, 0.0, 5.0].map(|v| vec![v]));
    };
    (kinetics2d_single_track_dynamics) => {
        depend_on_one_crate!(@case kinetics2d_single_track_dynamics, SingleTrackDynamics,
            SingleTrackDynamicsParams, SingleTrackBackend { Rk4, Euler }, DynamicBatch,
            kinetics2d_single_track_dynamics::VehicleAction::new(0.5, 0.0),
            [0.0, 0.0, 0.0, 5.0, 0.0, 0.0].map(|v| vec![v]));
    };
    // Rolling without slip at 5 m/s on the default 0.344 m wheels, as the scalar step starts.
    (kinetics2d_single_track_drift) => {
        depend_on_one_crate!(@case kinetics2d_single_track_drift, SingleTrackDrift,
            SingleTrackDriftParams, SingleTrackBackend { Rk4, Euler }, DriftBatch,
            kinetics2d_single_track_drift::VehicleAction::new(0.5, 0.0),
            [0.0, 0.0, 0.0, 5.0, 0.0, 0.0, 5.0 / 0.344, 5.0 / 0.344].map(|v| vec![v]));
    };
    (@case $krate:ident, $Model:ident, $Params:ident,
     $Backend:ident { $first:ident, $second:ident }, $Batch:ident, $action:expr, $columns:expr) => {
        #[cfg(test)]
        mod tests {
            use $krate::{
                ActionColumns, BatchStep, Error, PhysicsModel, RangeSpec, State, Trajectory,
                Verifier, $Backend, $Batch, $Model, $Params,
            };

            fn model(backend: $Backend) -> Result<$Model, Error> {
                $Model::new($Params {
                    speed_range: RangeSpec::Pair(0.0, 30.0),
                    accel_range: RangeSpec::Scalar(3.0),
                    backend,
                    ..$Params::default()
                })
            }

            #[test]
            fn steps_swaps_its_backend_verifies_and_batches() -> Result<(), Error> {
                let start = State::new(0, 0.0, 0.0, 0.0, 5.0);
                let mut ends = Vec::new();
                for backend in [$Backend::$first, $Backend::$second] {
                    let model = model(backend)?;
                    assert_eq!(model.params().backend, backend);
                    let one = model.step(&start, $action, None)?.state;
                    let two = model.step(&one, $action, None)?.state;
                    assert_eq!(two.frame, 200);
                    assert!(two.position.x > 0.9, "{backend}: {two:?}");
                    let trajectory = Trajectory::from_states(vec![start, one, two])?;
                    assert!(model.verify_states(&trajectory)?, "{backend}");
                    let mut far = two;
                    far.frame = 300;
                    far.position.x += 50.0;
                    assert!(!model.verify_state(&far, &two, None)?, "{backend}");
                    ends.push(two.position.x);
                }
                // The two backends are different integrators (close answers, other bits).
                assert_ne!(ends[0], ends[1]);
                assert!((ends[0] - ends[1]).abs() < 0.05, "{ends:?}");

                let model = model($Backend::$first)?;
                let alone = model.step(&start, $action, None)?.state;
                let mut columns = $columns;
                let [a, b] = [vec![0.5], vec![0.0]];
                let mut batch = $Batch::new(columns.each_mut().map(|c| c.as_mut_slice()));
                model.step_batch(&mut batch, ActionColumns::new(&a, &b), None)?;
                assert_eq!(
                    (columns[0][0], columns[1][0]),
                    (alone.position.x, alone.position.y)
                );
                Ok(())
            }
        }
    };
}
