//! Issue 15's "no oscillation", measured. After a step change of the input (a start from
//! rolling without slip, a change of throttle or brake), a 5 ms sub-step does not resolve the
//! wheel's own transient (its time constant is 0.1 to 5 ms): the question is whether the scheme
//! lands on the new quasi-static slip without ringing around it.
//!
//! The criterion, per wheel, on the numerical transient `ε_k = d_k − d̂_k`: the deviation from
//! rolling `d = R ω / u − 1` after sub-step `k` of the 5 ms run minus that of a 1 ms run of the
//! same model from the same state (which shares whatever the body and the slower coupled modes
//! do: the deviation itself is not monotone at low speed, where a slow mode of the wheel and the
//! body follows the fast one; `ε` is the 5 ms scheme's own part):
//! - from the first sub-step on, the increments `ε_{k+1} − ε_k` change sign at most once (one
//!   overshoot, no ringing). Increments below 1e-5 of the largest one (or below 1e-12) do not
//!   count: they are the tails of the slower coupled modes (the Ford's rear wheel braking at
//!   2 m/s overshoots by 1.2e-9 after a transient of 2.5e-4, 5e-6 of it), where ringing, an
//!   explicit step's or that of a pair whose stability function is negative on part of the
//!   axis such as `ARK3(2)4L[2]SA`'s, alternates with increments of about 10 % of the
//!   transient;
//! - the transient dies down: in the last 10 of the phase's 30 sub-steps, the second
//!   differences `ε_{k+1} − 2 ε_k + ε_{k−1}` are below 1 % of the largest (at 40 m/s the wheel
//!   mode decays by only about half per sub-step). A transient or an oscillation
//!   has large second differences; what is left after the transient is the smooth drift of the
//!   scheme's truncation error as the body speeds up or slows down. A sustained or growing
//!   oscillation fails.
//!
//! The default backend (`rk4`, `ARK4(3)6L[2]SA`, the scheme of issue 15) meets it for both
//! vehicles (front- and rear-wheel drive) from 2 to 40 m/s, straight ahead. Explicit RK4 and
//! Euler at 5 ms on the same right-hand side fail it at 10 m/s, so it can fail.
//!
//! The `euler` backend is not judged here: its first-order truncation error is large and
//! drifts with the speed (by 1e-3 to 1e-1 of the transient per sub-step), which swamps the
//! shape of the transient. Its wheel update is backward Euler, whose stability function
//! `1/(1 − hλ)` lies in (0, 1) for every `hλ < 0` (no overshoot of the wheel mode at any step);
//! `tests/stiff_wheels.rs` checks its wheels in cruise without a single reversal.

use kinetics2d_integrate::{Euler, Integrator, Rk4, SingleTrackBackend};
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams, derivatives};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};

/// Increments below this are rounding.
const ROUNDING: f64 = 1e-12;
/// Increments below this times the largest are the tails of slower coupled modes.
const TAIL: f64 = 1e-5;

/// The verdict on one phase `ε_0, ε_1, ...` (`ε_0` the value before the change): `Err` naming
/// what failed.
fn verdict(e: &[f64]) -> Result<(), String> {
    let inc = |w: &[f64]| w[1] - w[0];
    let largest = e[1..].windows(2).fold(0.0f64, |m, w| m.max(inc(w).abs()));
    let floor = ROUNDING.max(TAIL * largest);
    let mut reversals = 0;
    let mut last_sign = 0.0;
    for w in e[1..].windows(2) {
        let inc = inc(w);
        if inc.abs() <= floor {
            continue;
        }
        if last_sign != 0.0 && inc.signum() != last_sign {
            reversals += 1;
        }
        last_sign = inc.signum();
    }
    if reversals > 1 {
        return Err(format!("{reversals} reversals"));
    }
    let second = |w: &[f64]| (w[2] - 2.0 * w[1] + w[0]).abs();
    let largest2 = e[1..].windows(3).fold(0.0f64, |m, w| m.max(second(w)));
    let late = e[e.len() - 11..]
        .windows(3)
        .fold(0.0f64, |m, w| m.max(second(w)));
    if late > 0.01 * largest2 && late > ROUNDING {
        return Err(format!(
            "not decayed: second differences of {late:e} at the end, largest {largest2:e}"
        ));
    }
    Ok(())
}

/// The deviation from rolling of both wheels, `R ω / u − 1`, with the wheel-centre speeds of
/// `docs/models.md` at the steering angle `steer`.
fn deviation(s: &State, params: &SingleTrackDriftParams, steer: f64) -> [f64; 2] {
    let (v, beta, yaw) = (
        s.speed,
        s.slip_angle.expect("beta"),
        s.yaw_rate.expect("yaw"),
    );
    let u_f = v * beta.cos() * steer.cos() + (v * beta.sin() + params.lf * yaw) * steer.sin();
    let u_r = v * beta.cos();
    [
        params.radius * s.omega_front.expect("wf") / u_f - 1.0,
        params.radius * s.omega_rear.expect("wr") / u_r - 1.0,
    ]
}

/// One model per sub-step: 5 ms (the one judged) and 1 ms (the comparison).
fn pair(params: &SingleTrackDriftParams) -> [SingleTrackDrift; 2] {
    [5, 1].map(|dt| {
        SingleTrackDrift::new(SingleTrackDriftParams {
            delta_t: Some(dt),
            ..*params
        })
        .expect("preset")
    })
}

#[test]
fn wheels_settle_without_oscillation_after_every_input_change() {
    let mut checked = 0;
    for (name, preset) in [
        ("ford_escort", SingleTrackDriftParams::ford_escort()),
        ("bmw_320i", SingleTrackDriftParams::bmw_320i()),
    ] {
        let params = SingleTrackDriftParams {
            backend: SingleTrackBackend::Rk4,
            ..preset
        };
        let models = pair(&params);
        for v0 in [2.0, 5.0, 10.0, 20.0, 30.0, 40.0] {
            // Start rolling without slip, then throttle, brake, coast; straight ahead, where
            // the input steps the wheels' torque (a steer step moves the slip through the
            // body's much slower lateral response).
            let mut states = [State::new(0, 0.0, 0.0, 0.0, v0); 2];
            let phases = [(0.0, 0.0), (2.0, 0.0), (-3.0, 0.0), (0.0, 0.0)];
            for (accel, steer) in phases {
                let mut eps = [vec![], vec![]];
                for k in 0..=30 {
                    if k > 0 {
                        for (s, m) in states.iter_mut().zip(&models) {
                            *s = m
                                .step(s, VehicleAction::new(accel, steer), Some(5))
                                .expect("step")
                                .state;
                        }
                    }
                    let d = if states[0].omega_front.is_none() {
                        [[0.0; 2]; 2] // rolling without slip
                    } else {
                        states.map(|s| deviation(&s, &params, steer))
                    };
                    for (wheel, e) in eps.iter_mut().enumerate() {
                        e.push(d[0][wheel] - d[1][wheel]);
                    }
                }
                for (wheel, e) in eps.iter().enumerate() {
                    if (e[1] - e[e.len() - 1]).abs() < 1e-9 {
                        continue; // no transient to speak of (an undriven wheel)
                    }
                    let tag = format!("{name} rk4 {v0} m/s a {accel} steer {steer} wheel {wheel}");
                    verdict(e).unwrap_or_else(|err| panic!("{tag}: {err}: {e:?}"));
                    checked += 1;
                }
            }
        }
    }
    println!("{checked} wheel transients checked");
    assert!(checked >= 70, "{checked}");
}

/// The criterion is not empty: explicit RK4 and explicit Euler on all eight states, 5 ms
/// steps, from rolling at 10 m/s (where `|h λ| ≈ 4.5`, beyond both methods' monotone range),
/// ring and fail it; explicit RK4 at 40 m/s (`|h λ| ≈ 1.1`) passes. (The comparison is the
/// model's own 1 ms run, as above.)
#[test]
fn explicit_steps_fail_the_criterion_where_they_ring() {
    let p = SingleTrackDriftParams::bmw_320i();
    let [_, fine] = pair(&p);
    let transient = |v0: f64, rk4: bool| {
        let roll = v0 / p.radius;
        let mut x = [0.0, 0.0, 0.0, v0, 0.0, 0.0, roll, roll];
        let mut s = State::new(0, 0.0, 0.0, 0.0, v0);
        let f = |s: &[f64; 8]| derivatives(&p, s, 0.0, 0.0, 0.0);
        let mut e = vec![0.0];
        for _ in 0..30 {
            x = if rk4 {
                Rk4::step(f, &x, 0.005)
            } else {
                Euler::step(f, &x, 0.005)
            };
            s = fine
                .step(&s, VehicleAction::new(0.0, 0.0), Some(5))
                .expect("step")
                .state;
            e.push((p.radius * x[7] / x[3] - 1.0) - deviation(&s, &p, 0.0)[1]);
        }
        e
    };
    assert!(verdict(&transient(10.0, true)).is_err());
    assert!(verdict(&transient(10.0, false)).is_err());
    let fast = transient(40.0, true);
    assert_eq!(verdict(&fast), Ok(()), "{fast:?}");
}
