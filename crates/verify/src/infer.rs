//! Action search: a box-constrained least-squares solve over a few unknowns.
//!
//! The model is run forward from a candidate true start with a candidate action; the residual
//! is the difference to the recorded state, each component divided by what the noise and the
//! floor allow, so that "reproduced" means a largest scaled residual ≤ 1. Levenberg–Marquardt
//! with a forward-difference Jacobian and projection onto the admissible box ([`solve`] over
//! two unknowns, [`solve_n`] over up to a handful: the action and the start's speed and heading
//! offsets within the noise). A good initial guess (models give a closed-form one) makes one or
//! two iterations the rule.
//!
//! A failure (a residual above 1) proves nothing: the search is local. Models reject a
//! transition only by their necessary conditions, and report a failed search as
//! [`crate::Decision::OuterBounds`].

/// The result of [`solve`] (two unknowns).
pub type Solution = SolutionN<2>;

/// The result of [`solve_n`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolutionN<const N: usize> {
    /// The best admissible unknowns found.
    pub x: [f64; N],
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
pub fn solve<const M: usize, F>(
    f: F,
    x0: [f64; 2],
    lo: [f64; 2],
    hi: [f64; 2],
    options: Options,
) -> Solution
where
    F: FnMut([f64; 2]) -> Option<[f64; M]>,
{
    solve_n(f, x0, lo, hi, options)
}

/// [`solve`] over `N` unknowns (an unknown with `lo == hi` is held fixed). Each iteration costs
/// `N + 1` evaluations of `f` (forward differences) and an `N × N` solve.
///
/// ```
/// use kinetics2d_verify::infer::{Options, solve_n};
/// // Four unknowns, the last held at 0.5 by its box.
/// let f = |x: [f64; 4]| Some([
///     (x[0] + x[1] - 1.0) * 1e3,
///     (x[1] - 2.0 * x[2]) * 1e3,
///     (x[2] * x[3] - 0.1) * 1e3,
///     (x[0] - 0.6) * 1e3,
/// ]);
/// let s = solve_n(f, [0.0; 4], [-1.0, -1.0, -1.0, 0.5], [1.0, 1.0, 1.0, 0.5], Options::default());
/// assert!(s.residual < 1.0, "{s:?}");
/// assert!((s.x[2] - 0.2).abs() < 1e-5 && s.x[3] == 0.5);
/// ```
#[must_use]
pub fn solve_n<const N: usize, const M: usize, F>(
    mut f: F,
    x0: [f64; N],
    lo: [f64; N],
    hi: [f64; N],
    options: Options,
) -> SolutionN<N>
where
    F: FnMut([f64; N]) -> Option<[f64; M]>,
{
    let clamp = |x: [f64; N]| -> [f64; N] { core::array::from_fn(|j| x[j].clamp(lo[j], hi[j])) };
    let mut x = clamp(x0);
    let Some(mut r) = f(x) else {
        return SolutionN {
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
        // Forward-difference Jacobian, stepping inward at an upper bound; fixed unknowns have a
        // zero column.
        let mut jac = [[0.0; N]; M];
        for j in 0..N {
            if lo[j] >= hi[j] {
                continue;
            }
            let mut h = options.fd_step * x[j].abs().max(1.0);
            if x[j] + h > hi[j] {
                h = -h;
            }
            let mut xp = x;
            xp[j] += h;
            let Some(rp) = f(xp) else {
                return SolutionN {
                    x,
                    residual: max_abs(&r),
                    iterations,
                };
            };
            for i in 0..M {
                jac[i][j] = (rp[i] - r[i]) / h;
            }
        }
        // Normal equations JᵀJ δ = −Jᵀr with Marquardt's diagonal damping.
        let mut a = [[0.0; N]; N];
        let mut g = [0.0; N];
        for i in 0..M {
            for j in 0..N {
                g[j] += jac[i][j] * r[i];
                for k in 0..N {
                    a[j][k] += jac[i][j] * jac[i][k];
                }
            }
        }
        let mut improved = false;
        for _ in 0..12 {
            let mut d = a;
            for j in 0..N {
                d[j][j] += lambda * a[j][j].max(1e-12);
            }
            let Some(step) = solve_linear(d, g.map(|v| -v)) else {
                lambda *= 10.0;
                continue;
            };
            let candidate = clamp(core::array::from_fn(|j| x[j] + step[j]));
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
    SolutionN {
        x,
        residual: max_abs(&r),
        iterations,
    }
}

/// Solves `a x = b` by Gaussian elimination with partial pivoting; `None` when singular or not
/// finite.
fn solve_linear<const N: usize>(mut a: [[f64; N]; N], mut b: [f64; N]) -> Option<[f64; N]> {
    for col in 0..N {
        let pivot = (col..N).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        let p = a[pivot][col];
        if p == 0.0 || !p.is_finite() {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let top = a[col];
        for row in col + 1..N {
            let factor = a[row][col] / top[col];
            for (x, t) in a[row].iter_mut().zip(top.iter()).skip(col) {
                *x -= factor * t;
            }
            b[row] -= factor * b[col];
        }
    }
    let mut x = [0.0; N];
    for row in (0..N).rev() {
        let mut s = b[row];
        for k in row + 1..N {
            s -= a[row][k] * x[k];
        }
        x[row] = s / a[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
