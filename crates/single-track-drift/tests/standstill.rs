//! Regression (issue 15, item 4): a car that brakes to the bottom of its speed range at 0 m/s
//! and keeps braking stops and stays.
//!
//! Before the fix, the speed was held at the limit but the body kept integrating the yaw
//! acceleration of the kinematic part with the commanded acceleration (`a cos β tan δ / L`), and
//! `CommonRoad`'s blend weight is 3.4e-4 at 0 m/s, not 0. `CommonRoad` vehicle 2 braking at
//! −6 m/s² with δ = 0.4 from 3 m/s stopped within 0.6 s; six minutes of braking later its yaw
//! rate was −344 rad/s and its heading had moved 4.4 rad, and pulling away with 2 m/s² after
//! the stop turned it 1.7 rad further than the same car pulling away from rest; braking
//! straight, the heading still moved by 2.5e-4 rad. Now a limit is ridden with the held steering
//! and no acceleration (as the dynamic model does), and a car held at 0 m/s by its range is at
//! rest: its body does not move while the wheels settle.

use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_testkit::columns::row;

fn model(backend: SingleTrackBackend) -> SingleTrackDrift {
    SingleTrackDrift::new(SingleTrackDriftParams {
        backend,
        speed_range: (0.0, 50.8).into(),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .expect("model")
}

fn run(m: &SingleTrackDrift, mut s: State, accel: f64, steer: f64, steps: usize) -> State {
    for _ in 0..steps {
        s = m
            .step(&s, VehicleAction::new(accel, steer), None)
            .expect("step")
            .state;
    }
    s
}

#[test]
fn stopped_and_still_braking_with_steered_wheels_does_not_spin_up_the_yaw_rate() {
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let m = model(backend);
        for steer in [0.4, -0.2, 0.0] {
            let tag = format!("{backend} steer {steer}");
            let mut s = State::new(0, 0.0, 0.0, 0.0, 3.0);
            let mut steps = 0;
            while s.speed > 0.0 {
                s = run(&m, s, -6.0, steer, 1);
                steps += 1;
                assert!(steps <= 10, "{tag}: not stopped after 1 s");
            }
            let stop = s;
            // 20 s more of braking at rest (before the fix the yaw rate grew by about 1 rad/s
            // per second): nothing of the body moves, not by a bit.
            s = run(&m, s, -6.0, steer, 200);
            let body = ["x", "y", "heading", "speed", "yaw_rate", "slip_angle"];
            let bits = |s: &State| row(body, s).map(f64::to_bits);
            assert_eq!(bits(&s), bits(&stop), "{tag}");
            assert_eq!(s.speed, 0.0);
            // The yaw rate it stopped with is what the kinematic blend left: small.
            assert!(s.yaw_rate.expect("yaw").abs() < 1e-3, "{tag}: {s:?}");
            assert!(s.omega_front.expect("wf") < 0.01 && s.omega_rear.expect("wr") < 0.01);
            // Pulling away (2 s of 2 m/s² after 3 s stopped) as a car that starts from rest
            // does (measured: 7e-6 rad apart after turning 0.58 rad, the yaw rate it stopped
            // with; was 1.7 rad apart).
            let parked = run(&m, stop, -6.0, steer, 30);
            let away = run(&m, parked, 2.0, steer, 20);
            let fresh = run(
                &m,
                State::new(0, stop.position.x, stop.position.y, stop.heading, 0.0),
                2.0,
                steer,
                20,
            );
            let turned = fresh.heading - stop.heading;
            let apart = (away.heading - fresh.heading).abs();
            assert!(
                apart < 1e-4,
                "{tag}: {apart} rad apart after turning {turned}"
            );
            assert!((away.position - fresh.position).length() < 1e-3, "{tag}");
        }
    }
}

#[test]
fn riding_the_top_speed_keeps_turning() {
    // The top of the range is ridden, not rested at: a car at its top speed that keeps
    // accelerating with the wheels steered holds the speed and keeps cornering.
    let m = SingleTrackDrift::new(SingleTrackDriftParams {
        speed_range: (0.0, 20.0).into(),
        ..SingleTrackDriftParams::bmw_320i()
    })
    .expect("model");
    let s = run(&m, State::new(0, 0.0, 0.0, 0.0, 19.0), 3.0, 0.02, 20);
    assert_eq!(s.speed, 20.0);
    let later = run(&m, s, 3.0, 0.02, 10);
    assert_eq!(later.speed, 20.0);
    let yaw = later.yaw_rate.expect("yaw");
    // Steady cornering: about v tan δ / L (understeer makes it a little less).
    let kinematic = 20.0 * 0.02f64.tan() / (m.params().lf + m.params().lr);
    assert!(
        yaw > 0.5 * kinematic && yaw < 1.1 * kinematic,
        "{yaw} vs {kinematic}"
    );
    assert!((later.heading - s.heading - yaw * 1.0).abs() < 0.05 * yaw);
}
