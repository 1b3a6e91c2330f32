//! temporary probe
use kinetics2d_single_track_drift::{SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use kinetics2d_integrate::Backend;
fn main() {
    let r: serde_json::Value = serde_json::from_str(include_str!("../tests/data/launch_reference.json")).unwrap();
    let st = r["states"].as_array().unwrap();
    for backend in [Backend::Rk4, Backend::Euler] {
    let m = SingleTrackDrift::new(SingleTrackDriftParams { backend, delta_t: Some(5), ..SingleTrackDriftParams::bmw_320i() }).unwrap();
    let mut s = State::new(0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..60 {
        s = m.step(&s, VehicleAction::new(2.5, 0.0), Some(100)).unwrap().state;
        let re = &st[k+1];
        if k < 12 || k % 10 == 9 { println!("{backend} t={} v={:.5} ref={:.5} wf={:.4} ref={:.4} wr={:.4} ref={:.4}", s.frame, s.speed, re[3], s.omega_front.unwrap(), re[7], s.omega_rear.unwrap(), re[8]); }
    }
    }
}
