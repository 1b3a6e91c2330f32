//! The dynamic model of a tactics2d 0.1.9 reference scenario, and tactics2d's own step written
//! out for comparison (the loaders and error measures are the test kit's,
//! `kinetics2d_testkit::reference`).

#![allow(dead_code, reason = "each test file uses a part of this module")]

use kinetics2d_single_track_dynamics::{
    PhysicsModel as _, SingleTrackBackend, SingleTrackDynamics, SingleTrackDynamicsParams,
};
use kinetics2d_testkit::false_rejections::REFERENCE_RANGES;
use kinetics2d_testkit::reference::{Attributes, Kwargs, RefState, Scenario};

/// The model with the reference scenarios' ranges (steer ±0.5 rad, speed [0, 30] m/s, accel
/// [−8, 3] m/s²) and the defaults otherwise, with `backend`.
pub fn reference_model(backend: SingleTrackBackend) -> SingleTrackDynamics {
    let [steer_range, speed_range, accel_range] = REFERENCE_RANGES;
    SingleTrackDynamics::new(SingleTrackDynamicsParams {
        steer_range,
        speed_range,
        accel_range,
        backend,
        ..SingleTrackDynamicsParams::default()
    })
    .unwrap()
}

/// The parameters of a reference file's constructor arguments and class attributes.
pub fn params(
    kwargs: &Kwargs,
    attributes: &Attributes,
    backend: SingleTrackBackend,
) -> SingleTrackDynamicsParams {
    let [steer_range, speed_range, accel_range] = kwargs.ranges();
    SingleTrackDynamicsParams {
        lf: kwargs.lf,
        lr: kwargs.lr,
        mass: kwargs.mass(),
        mass_height: kwargs.mass_height(),
        mu: attributes.mu,
        friction_ellipse: kwargs.friction_ellipse,
        i_z: attributes.i_z,
        cf: attributes.cf,
        cr: attributes.cr,
        steer_range,
        speed_range,
        accel_range,
        interval: kwargs.interval,
        delta_t: kwargs.delta_t,
        backend,
    }
}

/// The RK4 model of a reference scenario.
pub fn model(scenario: &Scenario) -> SingleTrackDynamics {
    SingleTrackDynamics::new(params(
        &scenario.constructor_kwargs,
        &scenario.attributes(),
        SingleTrackBackend::Rk4,
    ))
    .unwrap()
}

/// The kinematic heading after `t` s at constant speed `v` and steering `delta` from heading 0:
/// `v t cos β tan δ / L` (exact for the kinematic model).
pub fn kinematic_heading(lf: f64, lr: f64, v: f64, delta: f64, t: f64) -> f64 {
    let l = lf + lr;
    let beta = (lr / l * delta.tan()).atan();
    v * t * beta.cos() * delta.tan() / l
}

/// tactics2d 0.1.9's `SingleTrackDynamics.step`, written from the behaviour described in the
/// project's research report (§5): RK4 on `(x, y, φ, v, φ̇, β)` per sub-step with a hard switch
/// at `|v| = 0.1` evaluated at every stage, its low-speed branch, the speed clipped after every
/// sub-step, and `β = atan(lr/lf · tan δ)`, `φ̇ = v tan δ / L` when the state has none. Used only
/// to show, next to kinetics2d, what tactics2d does where it blows up; checked against the
/// reference files in `tests/low_speed.rs`.
pub fn tactics2d_step(
    p: &kinetics2d_single_track_dynamics::SingleTrackDynamicsParams,
    speed_range: Option<[f64; 2]>,
    state: &RefState,
    accel: f64,
    delta: f64,
    interval: u32,
    delta_t: u32,
) -> RefState {
    let g = 9.81;
    let (lf, lr, h) = (p.lf, p.lr, p.mass_height);
    let l = lf + lr;
    let ff = (g * lr - accel * h) / l;
    let fr = (g * lf + accel * h) / l;
    // 0.1.9's friction ellipse: the lateral friction coefficient at the held acceleration.
    let mu = if p.friction_ellipse && p.mu > 0.0 {
        p.mu * (1.0 - (accel / (p.mu * g)).powi(2)).max(0.0).sqrt()
    } else {
        p.mu
    };
    let f = |s: &[f64; 6]| -> [f64; 6] {
        let (v, yaw, beta) = (s[3], s[4], s[5]);
        let vs = if v.abs() > 1e-6 {
            v
        } else if v >= 0.0 {
            1e-6
        } else {
            -1e-6
        };
        let (yaw_acc, slip_rate) = if v.abs() >= 0.1 {
            (
                mu * p.mass / p.i_z
                    * (lf * p.cf * ff * delta + (lr * p.cr * fr - lf * p.cf * ff) * beta
                        - (lf * lf * p.cf * ff + lr * lr * p.cr * fr) * yaw / vs),
                mu / vs
                    * (p.cf * ff * delta - (p.cr * fr + p.cf * ff) * beta
                        + (lr * p.cr * fr - lf * p.cf * ff) * yaw / vs)
                    - yaw,
            )
        } else {
            let c2 = delta.cos().powi(2);
            let t = delta.tan();
            let slip_rate = lr / (1.0 + t * lr / l).powi(2) / l / c2 * delta;
            let yaw_acc = 1.0 / l
                * (accel * beta.cos() * t - v * beta.sin() * t * slip_rate
                    + v * beta.cos() / c2 * delta);
            (yaw_acc, slip_rate)
        };
        [
            v * (s[2] + beta).cos(),
            v * (s[2] + beta).sin(),
            yaw,
            accel,
            yaw_acc,
            slip_rate,
        ]
    };
    let yaw0 = state.yaw_rate.unwrap_or(state.speed / l * delta.tan());
    let beta0 = state.slip_angle.unwrap_or((lr / lf * delta.tan()).atan());
    let mut x = [state.x, state.y, state.heading, state.speed, yaw0, beta0];
    let mut steps = vec![f64::from(delta_t) / 1000.0; (interval / delta_t) as usize];
    if interval % delta_t > 0 {
        steps.push(f64::from(interval % delta_t) / 1000.0);
    }
    for hs in steps {
        let k1 = f(&x);
        let x2: [f64; 6] = core::array::from_fn(|i| x[i] + 0.5 * hs * k1[i]);
        let k2 = f(&x2);
        let x3: [f64; 6] = core::array::from_fn(|i| x[i] + 0.5 * hs * k2[i]);
        let k3 = f(&x3);
        let x4: [f64; 6] = core::array::from_fn(|i| x[i] + hs * k3[i]);
        let k4 = f(&x4);
        x = core::array::from_fn(|i| x[i] + hs / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        if let Some([lo, hi]) = speed_range {
            x[3] = x[3].clamp(lo, hi);
        }
    }
    RefState {
        frame: state.frame + i64::from(interval),
        x: x[0],
        y: x[1],
        heading: x[2].rem_euclid(std::f64::consts::TAU),
        speed: x[3],
        yaw_rate: Some(x[4]),
        slip_angle: Some(x[5]),
    }
}

/// The largest kinematic yaw rate per unit speed over steering angles up to `steer_max`, 1/m.
pub fn max_yaw_per_speed(lf: f64, lr: f64, steer_max: f64) -> f64 {
    let l = lf + lr;
    let beta = (lr / l * steer_max.tan()).atan();
    steer_max.tan() * beta.cos() / l
}
