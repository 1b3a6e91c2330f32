//! Low speed and stability at the default 5 ms sub-step (docs/semantics.md §4): the dynamic model turns
//! into the kinematic one continuously as the speed falls, follows it at walking pace, stops
//! without a heading jump and reverses without diverging, where tactics2d 0.1.9 blows up.
//!
//! tactics2d's figures come from its reference files and from `common::tactics2d_step`, a
//! re-statement of its documented scheme that `emulation_reproduces_tactics2d_reference` checks
//! against every one of those files first.

mod common;

use common::{kinematic_heading, max_yaw_per_speed, tactics2d_step};
use kinetics2d_single_track_dynamics::{
    BLEND_SPEED, DYNAMIC_SPEED, DynamicInput, SingleTrackDynamics, SingleTrackDynamicsParams,
    blend_weight, rhs,
};
use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use kinetics2d_testkit::data;
use kinetics2d_testkit::measure::heading_err;
use kinetics2d_testkit::reference::{self, RefState};
use rstest::rstest;

/// The seed defaults with the reference scenarios' ranges (tactics2d 0.1.9 used `I_z` 1538.85).
fn params() -> SingleTrackDynamicsParams {
    SingleTrackDynamicsParams {
        i_z: 1538.85,
        steer_range: RangeSpec::Pair(-0.5, 0.5),
        speed_range: RangeSpec::Pair(0.0, 30.0),
        accel_range: RangeSpec::Pair(-8.0, 3.0),
        ..SingleTrackDynamicsParams::default()
    }
}

/// The largest jump of the blend weight and of the right-hand side between `n` neighbouring
/// speeds over [-0.5, 2] m/s.
fn max_jump(n: u32) -> (f64, f64) {
    let dv = 2.5 / f64::from(n);
    let input = DynamicInput::new(&params(), -2.0, 0.3);
    let (mut jw, mut jf) = (0.0f64, 0.0f64);
    for i in 0..n {
        let v = -0.5 + dv * f64::from(i);
        let x = [0.0, 0.0, 0.3, v, 0.05, 0.08];
        let y = [0.0, 0.0, 0.3, v + dv, 0.05, 0.08];
        jw = jw.max((blend_weight(v + dv) - blend_weight(v)).abs());
        let (a, b) = (rhs(&x, &input), rhs(&y, &input));
        for k in 0..6 {
            jf = jf.max((a[k] - b[k]).abs());
        }
    }
    (jw, jf)
}

#[test]
fn blend_is_continuous_no_hard_switch() {
    // A jump would not shrink with the spacing; a continuous function's differences do.
    let (w4, f4) = max_jump(25_000);
    let (w6, f6) = max_jump(2_500_000);
    eprintln!("max jumps: weight {w4:e} -> {w6:e}, rhs {f4:e} -> {f6:e}");
    assert!(w6 <= w4 / 50.0 && f6 <= f4 / 50.0);
    assert!(w4 < 5e-3, "weight jumps by {w4}");
    // Monotone, 0 at standstill and reversing, exactly 1 above DYNAMIC_SPEED.
    let mut last = 0.0;
    for i in 0..=2000 {
        let w = blend_weight(-0.5 + 0.001 * f64::from(i));
        assert!(w >= last && (0.0..=1.0).contains(&w));
        last = w;
    }
    assert_eq!(blend_weight(DYNAMIC_SPEED), 1.0);
    assert_eq!(blend_weight(BLEND_SPEED), 0.5);
    assert_eq!(blend_weight(0.0), 0.0);
}

/// One step from each of the first six reference states of every scenario file (found by
/// glob), loose where tactics2d's own blow-up amplifies rounding (the low-speed steps of the
/// flagged scenarios grow by 1e10 a step).
#[rstest]
fn emulation_reproduces_tactics2d_reference(
    #[files("tests/data/tactics2d-0.1.9/*.json")]
    #[exclude("manifest|single_substep_grid")]
    path: std::path::PathBuf,
) {
    let name = reference::name(&path);
    let s = reference::scenario(&path);
    let p = common::params(
        &s.constructor_kwargs,
        &s.attributes(),
        kinetics2d_integrate::SingleTrackBackend::Rk4,
    );
    // tactics2d's sub-step: the file's `delta_t`, 5 ms by default.
    let delta_t = s
        .constructor_kwargs
        .delta_t
        .map_or(5, |d| u32::try_from(d).unwrap());
    let mut compared = 0;
    let mut last = s.initial_state.clone();
    for step in s.steps.iter().take(6) {
        let out = tactics2d_step(
            &p,
            s.constructor_kwargs.speed_range,
            &last,
            step.applied_accel,
            step.applied_delta,
            step.interval,
            delta_t,
        );
        let scale = 1.0 + step.state.yaw_rate.unwrap().abs();
        assert!(
            (out.yaw_rate.unwrap() - step.state.yaw_rate.unwrap()).abs() <= 1e-6 * scale,
            "{name}: {out:?} vs {:?}",
            step.state
        );
        assert!(
            heading_err(out.heading, step.state.heading) <= 1e-6,
            "{name}: {out:?} vs {:?}",
            step.state
        );
        last = step.state.clone();
        compared += 1;
    }
    assert_eq!(compared, 6, "{name}");
}

/// Constant speed, steer 0.2 for 3 s: heading against the kinematic model's
/// `v t cos β tan δ / L`, within 1 % or 1e-3 rad, whichever is larger.
#[rstest]
#[case::v0_15(0.15)]
#[case::v0_30(0.3)]
#[case::v0_45(0.45)]
fn walking_pace_follows_the_kinematic_model(#[case] v: f64) {
    let model = SingleTrackDynamics::new(params()).unwrap();
    let p = model.params();
    let action = VehicleAction::new(0.0, 0.2);
    let mut ours = State::new(0, 0.0, 0.0, 0.0, v);
    let mut theirs = RefState::of(&ours);
    let mut theirs_max_yaw = 0.0f64;
    for _ in 0..30 {
        ours = model.step(&ours, action, None).unwrap().state;
        theirs = tactics2d_step(p, Some([0.0, 30.0]), &theirs, 0.0, 0.2, 100, 5);
        assert!(ours.validate().is_ok());
        theirs_max_yaw = theirs_max_yaw.max(theirs.yaw_rate.unwrap().abs());
    }
    let kin = kinematic_heading(p.lf, p.lr, v, 0.2, 3.0);
    let err = heading_err(ours.heading, kin);
    let tactics2d_err = heading_err(theirs.heading, kin);
    eprintln!(
        "v = {v}: kinematic heading {kin:.6}, kinetics2d {:.6} (error {err:.2e}), tactics2d {:.6} (error {tactics2d_err:.2e}, max |yaw rate| {theirs_max_yaw:.2e})",
        ours.heading, theirs.heading
    );
    assert!(err <= (0.01 * kin).max(1e-3), "error {err}");
    assert!(ours.yaw_rate.unwrap().abs() <= 1.1 * v * max_yaw_per_speed(p.lf, p.lr, 0.2));
    // tactics2d 0.1.9 blows up here.
    assert!(
        tactics2d_err > 0.1 || !theirs.heading.is_finite() || theirs_max_yaw > 1e3,
        "tactics2d error {tactics2d_err}"
    );
}

/// Braking from 10 m/s at −6 m/s² with steer 0.3 to a stop: the heading grows smoothly (each
/// step's change within 1.25 times the kinematic one of that step: the load transfer makes the
/// braking ST oversteers, turning 7 % more than the kinematic model in total), the final heading
/// is that of the same model integrated with 1 ms sub-steps within 1e-3 rad, and after the stop
/// nothing moves.
#[test]
fn braking_to_a_stop_has_no_heading_jump() {
    let model = SingleTrackDynamics::new(params()).unwrap();
    let p = *model.params();
    let gain = max_yaw_per_speed(p.lf, p.lr, 0.3);
    let action = VehicleAction::new(-6.0, 0.3);
    let mut ours = State::new(0, 0.0, 0.0, 0.0, 10.0);
    let mut theirs = RefState::of(&ours);
    let (mut turned, mut max_jump, mut their_max_jump) = (0.0f64, 0.0f64, 0.0f64);
    for _ in 0..25 {
        let next = model.step(&ours, action, None).unwrap().state;
        let dh = heading_err(next.heading, ours.heading);
        assert!(
            dh <= 1.25 * ours.speed * 0.1 * gain + 1e-9,
            "jump {dh} from {}",
            ours.speed
        );
        turned += dh;
        max_jump = max_jump.max(dh);
        ours = next;
        let t_next = tactics2d_step(&p, Some([0.0, 30.0]), &theirs, -6.0, 0.3, 100, 5);
        their_max_jump = their_max_jump.max(heading_err(t_next.heading, theirs.heading));
        theirs = t_next;
    }
    let kin = 10.0 * 10.0 / 12.0 * gain;
    let fine = SingleTrackDynamics::new(SingleTrackDynamicsParams {
        delta_t: Some(1),
        ..p
    })
    .unwrap();
    let mut reference = State::new(0, 0.0, 0.0, 0.0, 10.0);
    for _ in 0..25 {
        reference = fine.step(&reference, action, None).unwrap().state;
    }
    let err = heading_err(ours.heading, reference.heading);
    eprintln!(
        "brake to stop: kinetics2d turned {turned:.5} rad (1 ms: {:.5}, error {err:.1e}; kinematic {kin:.5}), max step {max_jump:.4}; tactics2d max step {their_max_jump:.3}",
        reference.heading
    );
    assert_eq!(ours.speed, 0.0);
    assert!(err <= 1e-3);
    let still = model.step(&ours, action, None).unwrap().state;
    assert_eq!(
        (still.position, still.heading, still.speed),
        (ours.position, ours.heading, 0.0)
    );
    assert!(
        their_max_jump > 0.5,
        "tactics2d's heading jumped by only {their_max_jump}"
    );
}

/// Reversing (speed range (−5, 30), from rest at −1.5 m/s² with steer 0.2, the reference
/// `reverse` scenario): bounded, and the kinematic model's heading to 1 % or 1e-3 rad.
#[test]
fn reversing_does_not_diverge() {
    let s = reference::scenario(data!("tactics2d-0.1.9/reverse.json"));
    let model = common::model(&s);
    let p = *model.params();
    let mut ours = s.initial_state.to_state();
    let mut v_prev = ours.speed;
    let mut kin = 0.0;
    let gain = max_yaw_per_speed(p.lf, p.lr, 0.2);
    for step in &s.steps {
        ours = model
            .step(
                &ours,
                VehicleAction::new(step.action[0], step.action[1]),
                None,
            )
            .unwrap()
            .state;
        assert!(ours.validate().is_ok());
        assert!(ours.yaw_rate.unwrap().abs() <= 5.0 * gain + 1e-9);
        kin += 0.5 * (v_prev + ours.speed) * 0.1 * gain;
        v_prev = ours.speed;
    }
    let err = heading_err(ours.heading, kin);
    let theirs = s
        .steps
        .iter()
        .map(|st| st.state.yaw_rate.unwrap().abs())
        .fold(0.0, f64::max);
    eprintln!(
        "reverse: kinetics2d heading {:.5} vs kinematic {kin:.5} (error {err:.1e}); tactics2d max |yaw rate| {theirs:e}",
        ours.heading
    );
    assert!(ours.speed == -5.0 && err <= (0.01 * kin.abs()).max(1e-3));
    assert!(theirs > 1e100);
}

/// Sub-steps are split only where the system is stiff: one plain RK4 step per 5 ms sub-step
/// above 1.6 m/s (any admissible acceleration), a few pieces at walking pace.
#[test]
fn substeps_split_only_where_stiff() {
    let mut most = (0, 0.0);
    for accel in [-8.0, -4.0, 0.0, 3.0] {
        let input = DynamicInput::new(&params(), accel, 0.3);
        for i in 0..=4000 {
            let v = 0.001 * f64::from(i);
            let k = SingleTrackDynamics::pieces(&input, v, 0.005);
            if k > most.0 {
                most = (k, v);
            }
            if v >= 1.6 {
                assert_eq!(k, 1, "v = {v}, a = {accel}");
            }
        }
        let split_below = (0..=4000)
            .rev()
            .map(|i| 0.001 * f64::from(i))
            .find(|&v| SingleTrackDynamics::pieces(&input, v, 0.005) > 1);
        eprintln!("a = {accel}: split below {split_below:?} m/s");
    }
    eprintln!("at most {} pieces (at {} m/s)", most.0, most.1);
    assert!(most.0 > 1 && most.0 <= 8);
    assert_eq!(
        SingleTrackDynamics::pieces(&DynamicInput::new(&params(), 0.0, 0.3), 0.0, 0.005),
        1
    );
}
