//! The kinematic models of the reference scenarios: from a tactics2d reference file's
//! constructor arguments, or with the scenarios' ranges (the loaders and error measures are the
//! test kit's, `kinetics2d_testkit::reference`).

#![allow(dead_code, reason = "each test file uses a part of this module")]

use kinetics2d_single_track_kinematics::{
    PhysicsModel as _, SingleTrackBackend, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_testkit::false_rejections::REFERENCE_RANGES;
use kinetics2d_testkit::reference::Kwargs;

/// The model of `k` with `backend`.
pub fn model(k: &Kwargs, backend: SingleTrackBackend) -> SingleTrackKinematics {
    let [steer_range, speed_range, accel_range] = k.ranges();
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        lf: k.lf,
        lr: k.lr,
        mu: k.mu,
        steer_range,
        speed_range,
        accel_range,
        interval: k.interval,
        delta_t: k.delta_t,
        backend,
    })
    .unwrap()
}

/// The reference scenarios' model with `backend`: lf = lr = 1.4, steer ±0.5 rad, speed
/// [0, 30] m/s, accel [−8, 3] m/s², the default 100 ms interval and 5 ms sub-step.
pub fn reference_model(backend: SingleTrackBackend) -> SingleTrackKinematics {
    let [steer_range, speed_range, accel_range] = REFERENCE_RANGES;
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range,
        speed_range,
        accel_range,
        backend,
        ..SingleTrackKinematicsParams::default()
    })
    .unwrap()
}
