//! Action inference: a box-constrained least-squares solve over two unknowns.
//!
//! The model is run forward from `last_state` with a candidate action; the residual is the
//! difference to the recorded state, each component divided by its tolerance, so that "within
//! tolerance" means a largest scaled residual ≤ 1. Levenberg–Marquardt with a forward-difference
//! Jacobian and projection onto the admissible box: two unknowns keep each iteration to two
//! extra model evaluations and a 2×2 solve. A good initial guess (models give a closed-form
//! one) makes one or two iterations the rule.
//!
//! It fails — returns a residual above 1 — when no admissible action reproduces the state, or
//! when the residual is flat in some direction and the guess is far off (a recorded state that
//! the model reaches only through a clipped limit, say); models then report the residual and
//! the transition as infeasible only if their bounds or a second start agree.

/// The result of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// The best admissible unknowns found.
    pub x: [f64; 2],
    /// The largest absolute scaled residual at `x` (∞ when the model failed everywhere).
    pub residual: f64,
    /// Iterations used.
    pub iterations: u32,
}

/// Options of [`solve`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// Largest number of iterations. Default: 20.
    pub max_iterations: u32,
    /// Stop once the largest scaled residual is below this. Default: 1e-3.
    pub target: f64,
    /// Relative forward-difference step of the Jacobian. Default: 1e-7.
    pub fd_step: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            max_iterations: 20,
            target: 1e-3,
            fd_step: 1e-7,
        }
    }
}

fn max_abs<const N: usize>(r: &[f64; N]) -> f64 {
    r.iter().fold(0.0f64, |m, v| {
        if v.is_nan() {
            f64::INFINITY
        } else {
            m.max(v.abs())
        }
    })
}

fn sum_sq<const N: usize>(r: &[f64; N]) -> f64 {
    r.iter().map(|v| v * v).sum()
}

/// Minimises `|f(x)|²` over the box `lo ≤ x ≤ hi`, starting from `x0` (clamped into the box).
///
/// `f` returns the scaled residuals, or `None` where the model cannot be evaluated.
///
/// ```
/// use kinetics2d_verify::infer::{Options, solve};
/// // Recover (a, b) = (0.3, -0.2) from r = [a + b - 0.1, a - b - 0.5, a b + 0.06].
/// let f = |x: [f64; 2]| Some([
///     (x[0] + x[1] - 0.1) * 1e6,
///     (x[0] - x[1] - 0.5) * 1e6,
///     (x[0] * x[1] + 0.06) * 1e6,
/// ]);
/// let s = solve(f, [0.0, 0.0], [-1.0, -1.0], [1.0, 1.0], Options::default());
/// assert!(s.residual < 1.0, "{s:?}");
/// assert!((s.x[0] - 0.3).abs() < 1e-6 && (s.x[1] + 0.2).abs() < 1e-6);
/// ```
#[must_use]
pub fn solve<const N: usize, F>(
    mut f: F,
    x0: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    options: Options,
) -> Solution
where
    F: FnMut([f64; 2]) -> Option<[f64; N]>,
{
    let clamp = |x: [f64; 2]| [x[0].clamp(lo[0], hi[0]), x[1].clamp(lo[1], hi[1])];
    let mut x = clamp(x0);
    let Some(mut r) = f(x) else {
        return Solution {
            x,
            residual: f64::INFINITY,
            iterations: 0,
        };
    };
    let mut cost = sum_sq(&r);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    while iterations < options.max_iterations && max_abs(&r) > options.target {
        iterations += 1;
        // Forward-difference Jacobian, stepping inward at an upper bound.
        let mut jac = [[0.0; 2]; N];
        for j in 0..2 {
            let mut h = options.fd_step * x[j].abs().max(1.0);
            if x[j] + h > hi[j] {
                h = -h;
            }
            let mut xp = x;
            xp[j] += h;
            let Some(rp) = f(xp) else {
                return Solution {
                    x,
                    residual: max_abs(&r),
                    iterations,
                };
            };
            for i in 0..N {
                jac[i][j] = (rp[i] - r[i]) / h;
            }
        }
        // Normal equations JᵀJ δ = −Jᵀr with Marquardt's diagonal damping.
        let (mut a00, mut a01, mut a11, mut g0, mut g1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..N {
            a00 += jac[i][0] * jac[i][0];
            a01 += jac[i][0] * jac[i][1];
            a11 += jac[i][1] * jac[i][1];
            g0 += jac[i][0] * r[i];
            g1 += jac[i][1] * r[i];
        }
        let mut improved = false;
        for _ in 0..12 {
            let d00 = a00 + lambda * a00.max(1e-12);
            let d11 = a11 + lambda * a11.max(1e-12);
            let det = d00 * d11 - a01 * a01;
            if !det.is_finite() || det == 0.0 {
                lambda *= 10.0;
                continue;
            }
            let step = [(-g0 * d11 + g1 * a01) / det, (-g1 * d00 + g0 * a01) / det];
            let candidate = clamp([x[0] + step[0], x[1] + step[1]]);
            if let Some(rc) = f(candidate) {
                let c = sum_sq(&rc);
                if c < cost {
                    x = candidate;
                    r = rc;
                    cost = c;
                    lambda = (lambda / 3.0).max(1e-12);
                    improved = true;
                    break;
                }
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    Solution {
        x,
        residual: max_abs(&r),
        iterations,
    }
}
