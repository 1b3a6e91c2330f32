//! Convergence order of the explicit integrators on smooth ODEs with known solutions.

#![allow(
    clippy::cast_possible_truncation,
    clippy::cast_sign_loss,
    reason = "step counts are small and positive"
)]

use kinetics2d_integrate::{Euler, Integrator, Rk4};

/// Harmonic oscillator x'' = -x from (1, 0): exact solution (cos t, -sin t).
fn oscillator_error<I: Integrator>(h: f64, t_end: f64) -> f64 {
    let n = (t_end / h).round() as usize;
    let mut x = [1.0, 0.0];
    for _ in 0..n {
        x = I::step(|s: &[f64; 2]| [s[1], -s[0]], &x, h);
    }
    let t = n as f64 * h;
    ((x[0] - t.cos()).powi(2) + (x[1] + t.sin()).powi(2)).sqrt()
}

/// Logistic growth y' = y (1 - y) from 0.1: exact y = 1 / (1 + 9 e^{-t}).
fn logistic_error<I: Integrator>(h: f64, t_end: f64) -> f64 {
    let n = (t_end / h).round() as usize;
    let mut y = [0.1];
    for _ in 0..n {
        y = I::step(|s: &[f64; 1]| [s[0] * (1.0 - s[0])], &y, h);
    }
    let t = n as f64 * h;
    (y[0] - 1.0 / (1.0 + 9.0 * (-t).exp())).abs()
}

fn observed_orders(error: impl Fn(f64) -> f64) -> Vec<f64> {
    let hs = [0.1, 0.05, 0.025, 0.0125];
    hs.windows(2)
        .map(|w| (error(w[0]) / error(w[1])).log2())
        .collect()
}

/// The observed orders of `I` on the oscillator and the logistic equation are within
/// `tolerance` of `expected`.
fn assert_order<I: Integrator>(expected: f64, tolerance: f64) {
    for order in observed_orders(|h| oscillator_error::<I>(h, 2.0)) {
        assert!(
            (order - expected).abs() < tolerance,
            "{} oscillator order {order}",
            I::NAME
        );
    }
    for order in observed_orders(|h| logistic_error::<I>(h, 3.0)) {
        assert!(
            (order - expected).abs() < tolerance,
            "{} logistic order {order}",
            I::NAME
        );
    }
}

#[test]
fn euler_is_first_order() {
    assert_order::<Euler>(1.0, 0.1);
}

#[test]
fn rk4_is_fourth_order() {
    assert_order::<Rk4>(4.0, 0.15);
    // Halving h divides the error by about 16.
    let ratio = oscillator_error::<Rk4>(0.05, 2.0) / oscillator_error::<Rk4>(0.025, 2.0);
    assert!((14.0..18.0).contains(&ratio), "ratio {ratio}");
}

#[test]
fn declared_orders() {
    assert_eq!(Euler::ORDER, 1);
    assert_eq!(Rk4::ORDER, 4);
}
