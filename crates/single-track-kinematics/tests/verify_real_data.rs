//! Real recorded vehicles (36 NGSIM vehicles of two CommonRoad scenarios, `tests/data/real`):
//! at the noise docs/verification.md recommends for such data (10 cm, 0.05 rad, 0.5 m/s), at
//! least 97 % of their transitions are accepted by the kinematic model, and every injected
//! impossibility is rejected: teleports, speed jumps and heading jumps beyond the reach plus
//! twice the noise, the same at a fixed size a tracker would produce (2 m sideways, 5 m/s,
//! 1.2 rad in 100 ms), and identity switches (one track continued by another).

use kinetics2d_single_track_kinematics::PhysicsModel as _;
use kinetics2d_single_track_kinematics::Verifier as _;
use kinetics2d_single_track_kinematics::{
    Decision, Noise, SingleTrackKinematics, SingleTrackKinematicsParams,
};
use kinetics2d_state::{DVec2, RangeSpec, State, Trajectory};
use kinetics2d_verify::{Summary, report_with};

/// The noise docs/verification.md recommends for these tracks.
const RECOMMENDED: Noise = Noise::new(0.1, 0.05, 0.5);

struct Track {
    source: String,
    states: Vec<State>,
}

fn tracks() -> Vec<Track> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/real/commonroad_vehicles.jsonl"
    );
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .map(|line| {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            let num = |s: &serde_json::Value, k: &str| s[k].as_f64().unwrap();
            let states = v["states"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| {
                    State::new(
                        s["frame"].as_i64().unwrap(),
                        num(s, "x"),
                        num(s, "y"),
                        num(s, "heading"),
                        num(s, "speed"),
                    )
                })
                .collect();
            Track {
                source: v["source"].as_str().unwrap().to_owned(),
                states,
            }
        })
        .collect()
}

/// A passenger car (the limits of ../shared/research/real-data.md).
fn model() -> SingleTrackKinematics {
    SingleTrackKinematics::new(SingleTrackKinematicsParams {
        steer_range: RangeSpec::Pair(-0.6, 0.6),
        speed_range: RangeSpec::Pair(0.0, 50.0),
        accel_range: RangeSpec::Pair(-9.0, 4.0),
        ..SingleTrackKinematicsParams::tactics2d_defaults(1.3, 1.5)
    })
    .unwrap()
}

#[test]
fn at_the_recommended_noise_at_least_97_percent_are_accepted() {
    let m = model();
    let tracks = tracks();
    let mut exact = Summary::default();
    let mut noisy = Summary::default();
    for t in &tracks {
        let trajectory = Trajectory::from_states(t.states.clone()).unwrap();
        exact.add_report(&report_with(&m, &trajectory, &Noise::NONE).unwrap());
        noisy.add_report(&report_with(&m, &trajectory, &RECOMMENDED).unwrap());
    }
    assert_eq!(noisy.transitions, 1_286);
    eprintln!(
        "exact {:.1} %, recommended noise {:.2} % ({} reproduced, {} outer bounds)",
        100.0 * exact.accepted_share(),
        100.0 * noisy.accepted_share(),
        noisy.decided(Decision::Reproduced),
        noisy.decided(Decision::OuterBounds),
    );
    // Recorded positions and speeds disagree by centimetres: without noise almost nothing is
    // consistent, with the recommended noise at least 97 %, nearly all by reproduction.
    assert!(exact.accepted_share() < 0.1, "{exact:?}");
    assert!(noisy.accepted_share() >= 0.97, "{noisy:?}");
    assert!(noisy.decided(Decision::Reproduced) as f64 >= 0.99 * noisy.accepted as f64);
}

#[test]
fn every_injected_impossibility_is_rejected() {
    let m = model();
    let n = RECOMMENDED;
    let tracks = tracks();
    let rejected = |b: &State, a: &State| !m.check_transition_with(b, a, None, &n).unwrap().valid;
    let mut injected = 0;
    for track in &tracks {
        for (k, pair) in track.states.windows(2).enumerate() {
            let (a, b) = (pair[0], pair[1]);
            let t = f64::from(u32::try_from(b.frame - a.frame).unwrap()) / 1000.0;
            let side = DVec2::new(-a.heading.sin(), a.heading.cos());
            let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
            // Beyond the reach plus twice the noise (1 % margin): the largest travel from the
            // recorded speed and its noise at the largest acceleration, the largest speed change,
            // the largest turn over the largest travel.
            let travel = ((a.speed + n.speed) * t + 0.5 * 9.0 * t * t).min(50.0 * t);
            let far = (travel + 2.0 * n.position) * 1.01;
            let dir = a.heading + 0.7 * sign;
            let teleport = State {
                position: a.position + DVec2::new(dir.cos(), dir.sin()) * far,
                ..b
            };
            let jump = (9.0 * t + 2.0 * n.speed) * 1.01;
            let faster = State::new(b.frame, b.x(), b.y(), b.heading, a.speed + jump);
            let turn = (m.max_yaw_per_speed() * travel + 2.0 * n.heading) * 1.01;
            let turned = State::new(b.frame, b.x(), b.y(), a.heading + sign * turn, b.speed);
            // The same at the sizes a tracker produces.
            let sideways = State {
                position: b.position + side * (2.0 * sign),
                ..b
            };
            let slower = (b.speed - 5.0).max(0.0);
            let speed_glitch = State::new(
                b.frame,
                b.x(),
                b.y(),
                b.heading,
                if slower > 0.0 { slower } else { b.speed + 5.0 },
            );
            let spun = State::new(b.frame, b.x(), b.y(), b.heading + 1.2 * sign, b.speed);
            for (what, bad) in [
                ("teleport", teleport),
                ("speed jump", faster),
                ("heading jump", turned),
                ("2 m sideways", sideways),
                ("5 m/s", speed_glitch),
                ("1.2 rad", spun),
            ] {
                assert!(
                    rejected(&bad, &a),
                    "{what} at frame {} of {}: {bad:?} after {a:?}",
                    b.frame,
                    track.source
                );
                injected += 1;
            }
        }
    }
    // Identity switches: a track continued by another vehicle of the same scenario 100 ms later
    // (where the two are more than 1 m apart, i.e. distinct vehicles).
    let mut switches = 0;
    for (i, p) in tracks.iter().enumerate() {
        for q in tracks.iter().skip(i + 1).filter(|q| q.source == p.source) {
            for a in &p.states {
                let own = p.states.iter().find(|s| s.frame == a.frame + 100);
                let other = q.states.iter().find(|s| s.frame == a.frame + 100);
                if let (Some(own), Some(other)) = (own, other) {
                    if (other.position - own.position).length() > 1.0 {
                        assert!(rejected(other, a), "switch {a:?} -> {other:?}");
                        switches += 1;
                    }
                }
            }
        }
    }
    eprintln!("{injected} injected impossibilities and {switches} identity switches rejected");
    assert!(
        injected >= 6 * 1_286 && switches > 1_000,
        "{injected} {switches}"
    );
}
