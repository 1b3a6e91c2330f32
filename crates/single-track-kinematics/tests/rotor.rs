//! The rotor sub-step (the sine and cosine of `φ + β` advanced by angle addition across the RK4
//! stages, see `docs/models.md`) against the same RK4 with a full `sin_cos` of every stage's
//! rounded angle: random agents, one 100 ms step and one 20 s step of 1 ms sub-steps (20 000
//! sub-steps, where the rotor is re-evaluated every 16), for both backends. Requirement: they
//! agree to 1e-12 relative on position, heading and speed (the difference is rounding, about
//! an ulp per sub-step, not truncation). Measured: see `--nocapture`.

use kinetics2d_integrate::{Euler, Integrator, Rk4, Schedule, SingleTrackBackend};
use kinetics2d_single_track_kinematics::{
    KinematicInput, SingleTrackKinematics, SingleTrackKinematicsParams, rhs,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction, wrap_to_two_pi};
use rstest::rstest;

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn full_trig<I: Integrator>(x: [f64; 4], input: &KinematicInput, schedule: Schedule) -> [f64; 4] {
    schedule
        .into_iter()
        .fold(x, |x, h| I::step(|s: &[f64; 4]| rhs(s, input), &x, h))
}

#[rstest]
#[case::rk4_step(SingleTrackBackend::Rk4, 100, None)]
#[case::rk4_20_s(SingleTrackBackend::Rk4, 20_000, Some(1))]
#[case::euler_step(SingleTrackBackend::Euler, 100, None)]
#[case::euler_20_s(SingleTrackBackend::Euler, 20_000, Some(1))]
fn rotor_agrees_with_a_full_sin_cos_per_stage(
    #[case] backend: SingleTrackBackend,
    #[case] interval: u32,
    #[case] delta_t: Option<i64>,
) {
    let params = SingleTrackKinematicsParams {
        speed_range: RangeSpec::Unbounded,
        steer_range: RangeSpec::Pair(-0.9, 0.9),
        accel_range: RangeSpec::Unbounded,
        delta_t,
        backend,
        ..SingleTrackKinematicsParams::bmw_320i()
    };
    let model = SingleTrackKinematics::new(params).unwrap();
    let schedule = Schedule::new(interval, delta_t).unwrap();
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let mut worst: f64 = 0.0;
    for _ in 0..200 {
        let s = State::new(
            0,
            rng.range(-50.0, 50.0),
            rng.range(-50.0, 50.0),
            rng.range(0.0, 6.3),
            rng.range(-15.0, 35.0),
        );
        let action = VehicleAction::new(rng.range(-2.0, 2.0), rng.range(-0.9, 0.9));
        let ours = model.step(&s, action, Some(interval)).unwrap().state;
        let input = model.input(action);
        let start = [s.x(), s.y(), s.heading, s.speed];
        let theirs = match backend {
            SingleTrackBackend::Euler => full_trig::<Euler>(start, &input, schedule),
            SingleTrackBackend::Rk4 => full_trig::<Rk4>(start, &input, schedule),
        };
        let scale = theirs[0].abs().max(theirs[1].abs()).max(1.0);
        let errs = [
            (ours.x() - theirs[0]).abs() / scale,
            (ours.y() - theirs[1]).abs() / scale,
            (ours.heading - wrap_to_two_pi(theirs[2])).abs() / theirs[2].abs().max(1.0),
            (ours.speed - theirs[3]).abs() / theirs[3].abs().max(1.0),
        ];
        worst = errs.into_iter().fold(worst, f64::max);
    }
    eprintln!("{backend}, {interval} ms: largest relative difference {worst:.2e}");
    assert!(worst <= 1e-12, "{worst:e}");
}
