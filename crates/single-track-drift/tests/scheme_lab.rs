//! The prototype integrators of issue 15 (`kinetics2d_single_track_drift::scheme_lab`, research
//! only) against the DOP853 references (`tests/data/std_dop853_reference.json`): the largest
//! error per quantity and class (cruise; launch and braking) at `delta_t` 2, 4 and 5 ms, the
//! ratio of the cruise errors at 4 and 2 ms, and the tire evaluations per 100 ms step in the
//! benchmark's scenario (BMW 320i at 12 m/s), and the prototypes' stability at 5 ms.
//! Research, not run by CI (each test is ignored: a debug build takes minutes): `cargo test
//! --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture`
//! prints the tables of docs/models.md.

mod dop853;

use dop853::{Errors, TARGET_CRUISE, TARGET_LAUNCH_BRAKING, preset, run, scenarios};
use kinetics2d_single_track_drift::{PhysicsModel, SingleTrackDrift};
use kinetics2d_single_track_drift::scheme_lab::{Counting, Lab, Scheme, counts, reset_counts};
use kinetics2d_tire::MagicFormula;

const SCHEMES: [Scheme; 16] = [
    Scheme::Current,
    Scheme::Ros2,
    Scheme::Ros34pw2,
    Scheme::Ros2Coupled,
    Scheme::Ros34pw2Coupled,
    Scheme::Ros34pw2Full,
    Scheme::Ark324 { accept_log10: -9 },
    Scheme::Ark324 { accept_log10: -6 },
    Scheme::Ark324 { accept_log10: -4 },
    Scheme::Ark324OneNewton { fallback_log10: -2 },
    Scheme::Ark324OneNewton { fallback_log10: -3 },
    Scheme::Ark324OneNewton { fallback_log10: -4 },
    Scheme::Ars222,
    Scheme::Ark436,
    Scheme::Rk4Split { max_pieces: 4 },
    Scheme::Rk4Split { max_pieces: 16 },
];

fn lab(vehicle: u64) -> Lab<Counting<MagicFormula>> {
    let p = preset(vehicle);
    let p = p.map_tire(Counting(p.tire));
    Lab::new(SingleTrackDrift::new(p).expect("model"))
}

/// Worst errors per class `[cruise, launch and braking]` of a scheme at `delta_t` ms, and the
/// ratio of the cruise errors at 4 and 2 ms (position, speed, wheels; worst scenario). `run`
/// asserts every state finite and every wheel speed non-negative.
struct Measured {
    errors: [[Errors; 2]; 3],
    order_ratio: (f64, f64, f64),
}

fn measure(scheme: Scheme) -> Measured {
    let all = scenarios();
    let labs = [lab(1), lab(2)];
    let mut errors = [[Errors::default(); 2]; 3];
    let mut ratio = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for s in &all {
        let l = &labs[usize::try_from(s.vehicle).expect("id") - 1];
        let mut by_dt = [Errors::default(); 3];
        for (k, dt) in [2u32, 4, 5].into_iter().enumerate() {
            let got = run(s, |x, a, d| {
                l.step(scheme, *x, a, d, 100, dt).expect("step")
            });
            let e = Errors::of(&got, &s.states);
            by_dt[k] = e;
            let class = usize::from(!s.is_cruise());
            errors[k][class] = errors[k][class].max(e);
        }
        if s.is_cruise() {
            // Only where the 2 ms error is above rounding of the reference.
            let r = |a: f64, b: f64, floor: f64| if b > floor { a / b } else { f64::INFINITY };
            ratio.0 = ratio.0.min(r(by_dt[1].position, by_dt[0].position, 1e-9));
            ratio.1 = ratio.1.min(r(by_dt[1].speed, by_dt[0].speed, 1e-9));
            ratio.2 = ratio.2.min(r(by_dt[1].wheels, by_dt[0].wheels, 1e-7));
        }
    }
    Measured {
        errors,
        order_ratio: ratio,
    }
}

/// Tire evaluations per 100 ms step (5 ms sub-steps) in the benchmark's scenario: BMW 320i at
/// 12 m/s, action (1.5, 0.08) after a warm-up step with (1.0, 0.05).
fn cost(scheme: Scheme) -> [f64; 3] {
    let l = lab(2);
    let x0 = [0.0, 0.0, 0.3, 12.0, 0.0, 0.0, 12.0 / 0.344, 12.0 / 0.344];
    let x0 = l
        .step(Scheme::Current, x0, 1.0, 0.05, 100, 5)
        .expect("warm");
    let mut x = x0;
    reset_counts();
    let n = 20;
    for _ in 0..n {
        x = l.step(scheme, x, 1.5, 0.08, 100, 5).expect("step");
    }
    assert!(x.iter().all(|v| v.is_finite()));
    let c = counts();
    [
        c[0] as f64 / f64::from(n),
        c[1] as f64 / f64::from(n),
        c[3] as f64 / f64::from(n),
    ]
}

#[test]
#[ignore = "research: cargo test --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture"]
fn scheme_table() {
    println!(
        "| scheme | dt | cruise pos (m) | cruise v (m/s) | cruise ω (rad/s) | launch/braking pos (m) | launch/braking v (m/s) | launch/braking ω (rad/s) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for scheme in SCHEMES {
        let m = measure(scheme);
        for (k, dt) in [2, 4, 5].into_iter().enumerate() {
            let [c, lb] = m.errors[k];
            println!(
                "| {} | {dt} ms | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {:.1e} |",
                scheme.name(),
                c.position,
                c.speed,
                c.wheels,
                lb.position,
                lb.speed,
                lb.wheels
            );
        }
        rows.push((scheme, m));
    }
    println!();
    println!(
        "| scheme | cruise ratio 4 ms / 2 ms (pos, v, ω) | force evaluations per 100 ms | wheel (F_x, slope) evaluations per 100 ms | fallback stages per 100 ms | 5 ms meets the targets |"
    );
    println!("|---|---|---|---|---|---|");
    for (scheme, m) in &rows {
        let [forces, slopes, fallbacks] = cost(*scheme);
        let [c, lb] = m.errors[2];
        let ok = c.position <= TARGET_CRUISE.0
            && c.speed <= TARGET_CRUISE.1
            && c.wheels <= TARGET_CRUISE.2
            && lb.position <= TARGET_LAUNCH_BRAKING.0
            && lb.wheels <= TARGET_LAUNCH_BRAKING.2;
        println!(
            "| {} | {:.1}, {:.1}, {:.1} | {forces:.0} | {slopes:.0} | {fallbacks:.1} | {} |",
            scheme.name(),
            m.order_ratio.0,
            m.order_ratio.1,
            m.order_ratio.2,
            if ok { "yes" } else { "no" }
        );
        match scheme {
            Scheme::Ark324 { accept_log10 } if *accept_log10 <= -6 => assert!(ok),
            Scheme::Ark324OneNewton { .. } | Scheme::Ark436 => assert!(ok),
            Scheme::Current => assert!(!ok),
            _ => {}
        }
    }
}

/// Each run's errors at 1, 2, 4, 5 ms for the ARK prototypes (which meet the targets at 5 ms
/// in every run) and ROS34PW2.
#[test]
#[ignore = "research: cargo test --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture"]
fn ark_per_scenario() {
    let labs = [lab(1), lab(2)];
    for scheme in [
        Scheme::Ark324 { accept_log10: -6 },
        Scheme::Ark324OneNewton { fallback_log10: -3 },
        Scheme::Ark436,
        Scheme::Ros34pw2,
        Scheme::Ros34pw2Full,
    ] {
        for s in &scenarios() {
            let l = &labs[usize::try_from(s.vehicle).expect("id") - 1];
            let e: Vec<Errors> = [1u32, 2, 4, 5]
                .iter()
                .map(|&dt| {
                    let got = run(s, |x, a, d| {
                        l.step(scheme, *x, a, d, 100, dt).expect("step")
                    });
                    Errors::of(&got, &s.states)
                })
                .collect();
            println!(
                "{} {}: pos {:.1e} {:.1e} {:.1e} {:.1e} | v {:.1e} {:.1e} {:.1e} {:.1e} | w {:.1e} {:.1e} {:.1e} {:.1e}",
                scheme.name(),
                s.tag(),
                e[0].position,
                e[1].position,
                e[2].position,
                e[3].position,
                e[0].speed,
                e[1].speed,
                e[2].speed,
                e[3].speed,
                e[0].wheels,
                e[1].wheels,
                e[2].wheels,
                e[3].wheels
            );
            if matches!(
                scheme,
                Scheme::Ark324 { .. } | Scheme::Ark324OneNewton { .. } | Scheme::Ark436
            ) {
                let t = if s.is_cruise() {
                    TARGET_CRUISE
                } else {
                    TARGET_LAUNCH_BRAKING
                };
                let e5 = e[3];
                assert!(
                    e5.position <= t.0 && e5.speed <= t.1 && e5.wheels <= t.2,
                    "{} {}",
                    scheme.name(),
                    s.tag()
                );
            }
        }
    }
}

/// The stability checks of `tests/stiff_wheels.rs`, for the ARK prototypes at 5 ms: finite,
/// wheel speeds never negative, no ringing of the wheel speeds in cruise, and 5 ms within the
/// model's own 5-vs-1 ms tolerances of 1 ms sub-steps from 0 to 45 m/s.
#[test]
#[ignore = "research: cargo test --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture"]
fn ark_stability() {
    let l = lab(2);
    let r = preset(2).radius;
    for scheme in [
        Scheme::Ark324 { accept_log10: -6 },
        Scheme::Ark324OneNewton { fallback_log10: -3 },
        Scheme::Ark436,
        Scheme::Current,
    ] {
        // Cruise at 5, 10, 20 m/s in 5 ms intervals, from rolling without slip: the wheel
        // deviation settles on the tire's zero-force slip. The ARK pair's implicit stability
        // function is negative for h λ < −2.75 (below about 16 m/s at 5 ms), so the settling
        // overshoots and rings for a few sub-steps (the current backward-Euler wheels do not);
        // measured here: where the reversals stop, and the first overshoot.
        for v0 in [5.0, 10.0, 20.0] {
            let mut x = [0.0, 0.0, 0.0, v0, 0.0, 0.0, v0 / r, v0 / r];
            let mut dev = Vec::new();
            for _ in 0..400 {
                x = l.step(scheme, x, 0.0, 0.0, 5, 5).expect("step");
                dev.push(r * x[7] / (x[3] * x[5].cos()) - 1.0);
            }
            let last = dev
                .windows(3)
                .enumerate()
                .filter(|(_, w)| {
                    let (a, b) = (w[1] - w[0], w[2] - w[1]);
                    a * b < 0.0 && a.abs().min(b.abs()) > 1e-9
                })
                .map(|(k, _)| k + 1)
                .max();
            let settled = dev[399];
            let overshoot = (dev[0] - settled) / settled;
            println!(
                "{} cruise {v0} m/s: wheel-deviation reversals up to sub-step {last:?}, first \
                 overshoot {overshoot:.2e} of the settled slip {settled:.3e}",
                scheme.name()
            );
            assert!(
                last.unwrap_or(0) <= 6,
                "{} cruise {v0}: rings past 6 sub-steps",
                scheme.name()
            );
        }
        // Hard braking from 20 m/s (a_max locks the rear wheels of the BMW): finite, wheels
        // never negative, until the car stops.
        for accel in [-3.0, -8.0, -11.5] {
            let mut x = [0.0, 0.0, 0.0, 20.0, 0.0, 0.0, 20.0 / r, 20.0 / r];
            for k in 0..400 {
                if x[3] <= 0.05 {
                    break;
                }
                x = l.step(scheme, x, accel, 0.0, 5, 5).expect("step");
                assert!(
                    x.iter().all(|v| v.is_finite()),
                    "{} a {accel} step {k}",
                    scheme.name()
                );
                assert!(
                    x[6] >= 0.0 && x[7] >= 0.0,
                    "{} a {accel} step {k}",
                    scheme.name()
                );
            }
        }
        // 0 to 45 m/s: 5 ms against 1 ms sub-steps over 1 s.
        let mut worst = 0.0f64;
        for v0 in [
            0.0, 0.05, 0.1, 0.15, 0.2, 0.3, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 30.0, 45.0,
        ] {
            for (accel, steer) in [
                (0.0, 0.0f64),
                (2.5, 0.0),
                (-4.0, 0.0),
                (0.0, 0.05),
                (1.0, -0.1),
                (-2.0, 0.3),
            ] {
                let (wf, wr) = (v0 * steer.cos() / r, v0 / r);
                let x0 = [0.0, 0.0, 0.0, v0, 0.0, 0.0, wf, wr];
                let (mut c, mut f) = (x0, x0);
                for _ in 0..10 {
                    c = l.step(scheme, c, accel, steer, 100, 5).expect("step");
                    f = l.step(scheme, f, accel, steer, 100, 1).expect("step");
                }
                let tag = format!("{} v0 {v0} a {accel} d {steer}", scheme.name());
                assert!(c.iter().chain(&f).all(|v| v.is_finite()), "{tag}");
                assert!(c[6] >= 0.0 && c[7] >= 0.0, "{tag}");
                let dv = (c[3] - f[3]).abs();
                assert!(
                    dv <= 0.005 * f[3].abs() + 0.01,
                    "{tag}: v {} vs {}",
                    c[3],
                    f[3]
                );
                let dw = r * (c[7] - f[7]).abs();
                assert!(dw <= 0.01 * f[3].abs() + 0.02, "{tag}: rear wheel {dw}");
                worst = worst.max((c[0] - f[0]).hypot(c[1] - f[1]));
            }
        }
        println!(
            "{}: worst 5 ms vs 1 ms position difference over 1 s {worst:e} m",
            scheme.name()
        );
    }
}

/// The wheel transient from rolling without slip at 5 and 10 m/s, sub-step by sub-step
/// (`docs/drift-integrators.md`, Stability).
#[test]
#[ignore = "research: cargo test --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture"]
fn ringing_probe() {
    let l = lab(2);
    let r = preset(2).radius;
    for scheme in [
        Scheme::Ark436,
        Scheme::Ark324 { accept_log10: -6 },
        Scheme::Current,
    ] {
        for v0 in [5.0, 10.0] {
            let mut x = [0.0, 0.0, 0.0, v0, 0.0, 0.0, v0 / r, v0 / r];
            let mut dev = Vec::new();
            for _ in 0..12 {
                x = l.step(scheme, x, 0.0, 0.0, 5, 5).expect("step");
                dev.push(r * x[7] / (x[3] * x[5].cos()) - 1.0);
            }
            let d: Vec<String> = dev.iter().map(|d| format!("{d:.9e}")).collect();
            println!("{} {v0}: {}", scheme.name(), d.join(" "));
            // The same at 0.25 ms resolution (ARK436 at 1 ms sub-steps, sampled... every 1 ms).
            let mut x = [0.0, 0.0, 0.0, v0, 0.0, 0.0, v0 / r, v0 / r];
            let mut fine = Vec::new();
            for _ in 0..60 {
                x = l.step(Scheme::Ark436, x, 0.0, 0.0, 1, 1).expect("step");
                fine.push(r * x[7] / (x[3] * x[5].cos()) - 1.0);
            }
            let d: Vec<String> = fine
                .iter()
                .skip(4)
                .step_by(5)
                .map(|d| format!("{d:.9e}"))
                .collect();
            println!("  fine (ARK436, 1 ms) at 5 ms points {v0}: {}", d.join(" "));
            // From rolling, the deviation rises to the settled slip: ARK3 overshoots it on the
            // first sub-step, ARK4 and the current scheme (and the fine solution) do not.
            let settled = fine[59];
            assert!(fine.iter().all(|d| *d <= settled + 1e-12));
            match scheme {
                Scheme::Ark324 { .. } => assert!(dev[0] > settled * 1.05),
                _ => assert!(dev.iter().all(|d| *d <= settled + 1e-8)),
            }
        }
    }
}

/// Beyond the friction limit (both vehicles): a power-oversteer drift, a locked-wheel brake
/// with steer, and a step steer at 20 m/s, 3 s each: every scheme finite with non-negative
/// wheel speeds, and each scheme's 5 ms run against its own 1 ms run (printed).
#[test]
#[ignore = "research: cargo test --release -p kinetics2d-single-track-drift --test scheme_lab -- --ignored --nocapture"]
fn beyond_the_limit() {
    for vehicle in [1, 2] {
        let l = lab(vehicle);
        let r = preset(vehicle).radius;
        for (name, v0, accel, steer) in [
            ("power oversteer", 10.0, 6.0, 0.2),
            ("locked brake + steer", 20.0, -11.5, 0.1),
            ("step steer", 20.0, 0.0, 0.15),
        ] {
            for scheme in [
                Scheme::Current,
                Scheme::Ark324 { accept_log10: -6 },
                Scheme::Ark436,
            ] {
                let x0 = [0.0, 0.0, 0.0, v0, 0.0, 0.0, v0 / r, v0 / r];
                let (mut c, mut f) = (x0, x0);
                let mut max_beta = 0.0f64;
                for _ in 0..30 {
                    c = l.step(scheme, c, accel, steer, 100, 5).expect("step");
                    f = l.step(scheme, f, accel, steer, 100, 1).expect("step");
                    for x in [&c, &f] {
                        assert!(x.iter().all(|v| v.is_finite()), "{} {name}", scheme.name());
                        assert!(x[6] >= 0.0 && x[7] >= 0.0, "{} {name}", scheme.name());
                    }
                    max_beta = max_beta.max(f[5].abs());
                }
                println!(
                    "veh{vehicle} {name:22} {:32}: 5 vs 1 ms after 3 s: pos {:.2e} m, v {:.2e} m/s, \
                     heading {:.2e} rad; max |beta| {max_beta:.2}",
                    scheme.name(),
                    (c[0] - f[0]).hypot(c[1] - f[1]),
                    (c[3] - f[3]).abs(),
                    (c[2] - f[2]).abs()
                );
            }
        }
    }
}
