//! Window checks under measurement noise, for any model with a window verifier: random windows
//! of the model's own trajectories, recorded with noise ([`for_each_window`]), every one of them
//! accepted ([`assert_noisy_own_windows_accepted`]); a model's test spoils them beyond its
//! reach and asserts [`Recorded::rejects`]. [`LEVELS`]: the noise levels of these tests.

use kinetics2d_state::{State, Trajectory};
use kinetics2d_verify::{Noise, Violation, WindowVerifier, report_windows_with};

use crate::Rng;
use crate::noise::Perturb;

/// The noise levels of the window tests: none, and position / heading / speed of
/// 1 cm / 0.01 rad / 0.05 m/s, 10 cm / 0.05 rad / 0.5 m/s and 30 cm / 0.2 rad / 0.3 m/s.
pub const LEVELS: [Noise; 4] = [
    Noise::NONE,
    Noise::new(0.01, 0.01, 0.05),
    Noise::new(0.1, 0.05, 0.5),
    Noise::new(0.3, 0.2, 0.3),
];

/// One drawn window: the model, the noise level, the interval and the recorded states.
#[derive(Clone, Debug)]
pub struct Recorded<M> {
    /// The model that produced the window.
    pub model: M,
    /// The noise level the states are recorded with.
    pub noise: Noise,
    /// The interval between the states, ms.
    pub interval: u32,
    /// The recorded states (3 to 30).
    pub states: Vec<State>,
}

impl<M: WindowVerifier> Recorded<M> {
    /// The conditions `states` (a window recorded like this one) breaks under the noise.
    pub fn violations(&self, states: &[State]) -> Vec<Violation> {
        let mut out = Vec::new();
        self.model
            .check_window_with(states, &self.noise, &mut out)
            .unwrap_or_else(|e| panic!("{e}"));
        out
    }

    /// Whether the window check rejects `states` under the noise.
    pub fn rejects(&self, states: &[State]) -> bool {
        !self.violations(states).is_empty()
    }

    /// The span of the window, s: `(n − 1)` intervals.
    #[must_use]
    pub fn span(&self) -> f64 {
        let steps = u32::try_from(self.states.len() - 1).unwrap_or(u32::MAX);
        f64::from(steps) * f64::from(self.interval) / 1000.0
    }
}

/// `count` windows seeded by `seed`, each handed to `check` with its case number: a model from
/// `model`, a noise level of [`LEVELS`], 3 to 30 states one of 20, 40, 100 and 200 ms apart, the
/// model's own trajectory from `own(rng, model, states, interval)`, each state recorded by
/// `perturb`.
pub fn for_each_window<M>(
    (seed, count): (u64, usize),
    mut model: impl FnMut(&mut Rng) -> M,
    mut own: impl FnMut(&mut Rng, &M, usize, u32) -> Vec<State>,
    perturb: Perturb,
    mut check: impl FnMut(usize, &mut Rng, Recorded<M>),
) {
    let mut rng = Rng::new(seed);
    for case in 0..count {
        let m = model(&mut rng);
        let noise = rng.pick(&LEVELS);
        let n = 3 + rng.index(28);
        let interval = rng.pick(&[20, 40, 100, 200]);
        let truth = own(&mut rng, &m, n, interval);
        let states = truth.iter().map(|s| perturb(&mut rng, s, &noise)).collect();
        let recorded = Recorded {
            model: m,
            noise,
            interval,
            states,
        };
        check(case, &mut rng, recorded);
    }
}

/// Every window of [`for_each_window`] accepted by the window check; a rejection panics naming
/// the case, the model, the noise and the states. Returns how many transitions the windows
/// held.
pub fn assert_noisy_own_windows_accepted<M: WindowVerifier + core::fmt::Debug>(
    cases: (u64, usize),
    model: impl FnMut(&mut Rng) -> M,
    own: impl FnMut(&mut Rng, &M, usize, u32) -> Vec<State>,
    perturb: Perturb,
) -> usize {
    let mut transitions = 0;
    for_each_window(cases, model, own, perturb, |case, _, w| {
        let out = w.violations(&w.states);
        assert!(
            out.is_empty(),
            "case {case}: {:?} {:?} {} ms\n{out:?}\n{:?}",
            w.model,
            w.noise,
            w.interval,
            w.states
        );
        transitions += w.states.len() - 1;
    });
    transitions
}

/// How many of the windows of `window` states of `trajectory` the model rejects under `noise`,
/// and how many windows there are.
pub fn rejected_windows<M: WindowVerifier>(
    model: &M,
    trajectory: &Trajectory,
    window: usize,
    noise: &Noise,
) -> (usize, usize) {
    let windows =
        report_windows_with(model, trajectory, window, noise).unwrap_or_else(|e| panic!("{e}"));
    (windows.iter().filter(|w| !w.valid).count(), windows.len())
}
