//! The generic verification machinery on a toy model whose feasibility is known exactly.

use kinetics2d_state::{State, Trajectory};
use kinetics2d_verify::infer::{Options, solve};
use kinetics2d_verify::{
    Check, Decision, Inferred, Noise, Recorded, Summary, Verifier, Violation, bound_violation,
    bounds_only, bounds_only_with, report, report_with,
};
use proptest::prelude::*;

/// A toy model: moves along x at a speed in [0, 10] m/s, y fixed; it infers its speed.
struct Toy;

impl Verifier for Toy {
    type Action = f64;
    type Found = f64;

    fn bounds(&self, t: Recorded<'_>, out: &mut Vec<Violation>) -> Option<f64> {
        let (state, last, interval, noise) = (t.state, t.last, t.interval, t.noise);
        let dt = f64::from(interval) / 1000.0;
        let speed = (state.x() - last.x()) / dt;
        out.extend(bound_violation(
            Check::Displacement,
            speed,
            0.0,
            10.0,
            1e-9 + 2.0 * noise.position / dt,
        ));
        let off = (state.y() - last.y()).abs();
        if off > 2.0 * noise.position {
            out.push(Violation {
                check: Check::Reproduction,
                value: off,
                limit: 2.0 * noise.position,
            });
        }
        out.is_empty().then_some(speed)
    }

    fn reproduce(&self, _: Recorded<'_>, &speed: &f64) -> Option<Inferred<f64>> {
        Some(Inferred {
            action: speed.clamp(0.0, 10.0),
            residual: 0.0,
        })
    }
}

fn at(frame: i64, x: f64, y: f64) -> State {
    State::new(frame, x, y, 0.0, 0.0)
}

#[test]
fn report_lists_each_transition_with_gaps() {
    let t = Trajectory::from_states(vec![
        at(0, 0.0, 0.0),
        at(100, 0.5, 0.0),
        at(300, 2.0, 0.0),
        at(350, 3.0, 0.0),
    ])
    .unwrap();
    let r = report(&Toy, &t).unwrap();
    assert_eq!(r.transitions.len(), 3);
    assert_eq!(
        r.transitions.iter().map(|t| t.interval).collect::<Vec<_>>(),
        [100, 200, 50]
    );
    // 1 m in 50 ms is 20 m/s: the last transition alone is infeasible.
    assert!(!r.valid);
    let bad = r.first_invalid().unwrap();
    assert_eq!(bad.frame, 350);
    assert_eq!(bad.violations[0].check, Check::Displacement);
    assert!((bad.violations[0].value - 20.0).abs() < 1e-9);
    assert!(r.transitions[0].valid && r.transitions[1].valid);
    assert!(!Toy.verify_states(&t).unwrap());
    assert!(!bounds_only(&Toy, &t).unwrap());
    assert_eq!(bad.decided_by, Decision::Rejected);
    assert_eq!(
        bad.rejected_by().map(|v| v.check),
        Some(Check::Displacement)
    );
    assert_eq!(r.transitions[0].decided_by, Decision::Reproduced);
    let mut summary = Summary::default();
    summary.add_report(&r);
    assert_eq!(
        (summary.transitions, summary.accepted, summary.rejected),
        (3, 2, 1)
    );
    assert_eq!(summary.rejected_by(Check::Displacement), 1);
    assert_eq!(summary.decided(Decision::Reproduced), 2);
}

#[test]
fn noise_widens_the_checks_and_is_validated() {
    // 1 m in 50 ms is 20 m/s; 0.3 m of noise on each end allows 1.2 m more over 50 ms.
    let t = Trajectory::from_states(vec![at(0, 0.0, 0.0), at(50, 1.0, 0.1)]).unwrap();
    assert!(!report(&Toy, &t).unwrap().valid);
    let noise = Noise::new(0.3, 0.0, 0.0);
    assert!(report_with(&Toy, &t, &noise).unwrap().valid);
    assert!(bounds_only_with(&Toy, &t, &noise).unwrap());
    let bad = Noise::new(f64::NAN, 0.0, 0.0);
    assert!(report_with(&Toy, &t, &bad).is_err());
    assert!(report_with(&Toy, &t, &Noise::new(0.0, -1.0, 0.0)).is_err());
}

#[test]
fn bounds_only_skips_inference() {
    // The verdict is the necessary conditions' (the search only says how an acceptance was
    // reached): bounds_only gives the same verdict without the search.
    let ok = Trajectory::from_states(vec![at(0, 0.0, 0.0), at(100, 0.5, 0.0)]).unwrap();
    assert!(bounds_only(&Toy, &ok).unwrap());
    let r = report(&Toy, &ok).unwrap();
    assert_eq!(r.transitions[0].decided_by, Decision::Reproduced);
    assert_eq!(r.transitions[0].inferred.map(|i| i.action), Some(5.0));
    let off = Trajectory::from_states(vec![at(0, 0.0, 0.0), at(100, 0.5, 1.0)]).unwrap();
    assert!(!bounds_only(&Toy, &off).unwrap());
    assert!(!Toy.verify_states(&off).unwrap());
    let r = report(&Toy, &off).unwrap();
    assert_eq!(r.transitions[0].violations[0].check, Check::Reproduction);
    assert_eq!(r.transitions[0].inferred, None);
}

#[test]
fn solver_stays_in_the_box() {
    // The unconstrained optimum (2, −3) lies outside [−1, 1]²: the box corner is returned.
    let f = |x: [f64; 2]| Some([x[0] - 2.0, x[1] + 3.0]);
    let s = solve(f, [0.0, 0.0], [-1.0, -1.0], [1.0, 1.0], Options::default());
    assert_eq!(s.x, [1.0, -1.0]);
    assert!((s.residual - 2.0).abs() < 1e-9);
    // A model that cannot be evaluated gives an infinite residual, not a panic.
    let s = solve(
        |_: [f64; 2]| None::<[f64; 1]>,
        [0.0, 0.0],
        [-1.0, -1.0],
        [1.0, 1.0],
        Options::default(),
    );
    assert!(s.residual.is_infinite());
}

proptest! {
    /// A smooth nonlinear two-parameter map is inverted from a rough start.
    #[test]
    fn solver_inverts_a_smooth_map(a in -0.5f64..0.5, b in -0.5f64..0.5) {
        let target = [a.sin() + b, (a - b).tanh(), a * b];
        let f = |x: [f64; 2]| Some([
            (x[0].sin() + x[1] - target[0]) * 1e6,
            ((x[0] - x[1]).tanh() - target[1]) * 1e6,
            (x[0] * x[1] - target[2]) * 1e6,
        ]);
        let s = solve(f, [0.0, 0.0], [-1.0, -1.0], [1.0, 1.0], Options::default());
        prop_assert!(s.residual < 1.0, "{s:?}");
        prop_assert!((s.x[0] - a).abs() < 1e-5 && (s.x[1] - b).abs() < 1e-5);
    }
}
