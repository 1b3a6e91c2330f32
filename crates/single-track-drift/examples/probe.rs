//! temporary probe
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_integrate::Backend;
fn main() {
    for backend in [Backend::Rk4, Backend::Euler] {
    let m = SingleTrackDrift::new(SingleTrackDriftParams { backend, ..SingleTrackDriftParams::bmw_320i() }).unwrap();
    let mut s = State::new(0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..60 {
        s = m.step(&s, VehicleAction::new(2.5, 0.0), None).unwrap().state;
        if k % 10 == 9 || k < 5 { println!("{backend} t={} v={:.6} wf={:.4} wr={:.4} Rwr/v={:.5} y={:.5} psi={:.5}", s.frame, s.speed, s.omega_front.unwrap(), s.omega_rear.unwrap(), s.omega_rear.unwrap()*0.344/s.speed, s.y(), s.heading); }
    }
    for v0 in [0.3, 1.0, 5.0, 10.0, 20.0, 40.0] {
        let mut s = State::new(0, 0.0, 0.0, 0.0, v0);
        let mut maxdev = 0.0f64;
        for _ in 0..50 { s = m.step(&s, VehicleAction::new(0.0, 0.0), None).unwrap().state;
            let roll = s.speed / 0.344; maxdev = maxdev.max((s.omega_front.unwrap()/roll - 1.0).abs()).max((s.omega_rear.unwrap()/roll-1.0).abs()); }
        println!("{backend} cruise {v0}: v={:.6} wf/roll={:.6} wr/roll={:.6} maxdev={maxdev:.2e}", s.speed, s.omega_front.unwrap()*0.344/s.speed, s.omega_rear.unwrap()*0.344/s.speed);
    }
    let mb = SingleTrackDrift::new(SingleTrackDriftParams { backend, speed_range: (0.0, 50.8).into(), ..SingleTrackDriftParams::bmw_320i() }).unwrap();
    let mut s = State::new(0, 0.0, 0.0, 0.0, 20.0);
    let mut minw = f64::INFINITY;
    for k in 0..50 { s = mb.step(&s, VehicleAction::new(-8.0, 0.0), None).unwrap().state; minw = minw.min(s.omega_front.unwrap()).min(s.omega_rear.unwrap());
      if k > 20 && k < 32 { println!("brake t={} v={:.5} x={:.4} wf={:.4} wr={:.4}", s.frame, s.speed, s.x(), s.omega_front.unwrap(), s.omega_rear.unwrap()); } }
    println!("{backend} brake end v={} wf={} wr={} minw={minw}", s.speed, s.omega_front.unwrap(), s.omega_rear.unwrap());
    }
}
