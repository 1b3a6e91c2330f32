//! Verification under measurement noise, sound in both directions, for any model with a
//! verifier (issue 13's two soundness tests, docs/verification.md):
//!
//! - [`assert_noisy_own_transitions_accepted`]: the model's own transitions, both states moved by
//!   a random error inside the noise bounds, are all accepted (no false rejection), most of them
//!   reproduced by an admissible action;
//! - [`assert_impossible_rejected`]: recorded transitions spoiled beyond what any admissible motion
//!   within the noise explains (a teleport, a speed jump, a heading jump: the model's test says
//!   how far) are all rejected (no false acceptance); [`assert_three_kinds_rejected`]: these
//!   over the usual [`INTERVALS`], each kind checked often enough;
//! - [`assert_tighter_never_accepts_more`]: a model with tighter limits never accepts a transition
//!   the looser one rejects.
//!
//! A model's test file supplies its random models, starts and actions, and its reach; the
//! recorded errors come from [`perturb`] (heading and speed) or [`perturb_velocity`] (the
//! direction and length of the velocity, for the point mass), or none ([`exact`], with
//! [`Noise::NONE`]: the model's own output as it is).

use core::f64::consts::TAU;

use kinetics2d_state::{DVec2, PhysicsModel, State};
use kinetics2d_verify::{Decision, Noise, Transition, Verifier};

use crate::Rng;

/// Noise levels of the position, heading and speed: none, and 1 cm to 50 cm.
pub const LEVELS: [Noise; 6] = [
    Noise::NONE,
    Noise::new(0.01, 0.01, 0.05),
    Noise::new(0.05, 0.02, 0.2),
    Noise::new(0.1, 0.05, 0.5),
    Noise::new(0.2, 0.1, 1.0),
    Noise::new(0.5, 0.3, 0.3),
];

/// Noise on the position (m), heading (rad) and speed (m/s) `[position, heading, speed]`,
/// the yaw rate (rad/s) and slip angle (rad) `[yaw_rate, slip_angle]` and the wheel speeds
/// (rad/s) `wheel_speed`: a level of the models whose states carry these.
#[must_use]
pub const fn level(
    [position, heading, speed]: [f64; 3],
    [yaw_rate, slip_angle]: [f64; 2],
    wheel_speed: f64,
) -> Noise {
    Noise {
        yaw_rate,
        slip_angle,
        wheel_speed,
        ..Noise::new(position, heading, speed)
    }
}

/// One drawn case: the true start, the action held from it and the interval, ms; with
/// `rates_recorded` false the recorded end state has no yaw rate, slip angle and wheel speeds
/// (data that do not carry them).
#[derive(Clone, Copy, Debug)]
pub struct Draw<A> {
    /// The true start state.
    pub start: State,
    /// The action held over the interval.
    pub action: A,
    /// The interval, ms.
    pub interval: u32,
    /// Whether the recorded end state keeps its yaw rate, slip angle and wheel speeds.
    pub rates_recorded: bool,
}

impl<A> Draw<A> {
    /// A draw from `start` under `action` over `interval` ms, the rates recorded
    /// (`rates_recorded` true).
    pub const fn new(start: State, action: A, interval: u32) -> Self {
        Self {
            start,
            action,
            interval,
            rates_recorded: true,
        }
    }

    /// The same draw, the end state's rates recorded when `recorded` is true.
    #[must_use]
    pub fn with_rates_recorded(mut self, recorded: bool) -> Self {
        self.rates_recorded = recorded;
        self
    }
}

/// A random recorded interval: one of 20, 40, 100, 200 and 400 ms, or 1 to 20 ms, or 20 to
/// 400 ms.
pub fn interval(rng: &mut Rng) -> u32 {
    match rng.below(5) {
        0 => rng.pick(&[20, 40, 100, 200, 400]),
        1 => 1 + rng.below(20),
        _ => 20 + rng.below(381),
    }
}

/// A random true start at speed `speed` in frame `frame`: position within 1 km, heading within
/// ±7 rad.
pub fn start(rng: &mut Rng, frame: i64, speed: f64) -> State {
    State::new(
        frame,
        rng.uniform(-1e3, 1e3),
        rng.uniform(-1e3, 1e3),
        rng.uniform(-7.0, 7.0),
        speed,
    )
}

/// The position moved by a random error inside the noise disc.
fn shifted(rng: &mut Rng, state: &State, noise: &Noise) -> DVec2 {
    let r = noise.position * rng.unit().sqrt();
    let a = rng.uniform(0.0, TAU);
    state.position + DVec2::new(r * a.cos(), r * a.sin())
}

/// `state` as recorded with a random error inside `noise`: the position within the disc, the
/// heading and the speed within theirs, and the yaw rate, slip angle and wheel speeds (where the
/// state has them) within theirs.
pub fn perturb(rng: &mut Rng, state: &State, noise: &Noise) -> State {
    let position = shifted(rng, state, noise);
    let mut s = State::new(
        state.frame,
        position.x,
        position.y,
        state.heading + rng.uniform(-noise.heading, noise.heading),
        state.speed + rng.uniform(-noise.speed, noise.speed),
    );
    let mut jitter = |v: Option<f64>, n: f64| v.map(|v| v + rng.uniform(-n, n));
    s.yaw_rate = jitter(state.yaw_rate, noise.yaw_rate);
    s.slip_angle = jitter(state.slip_angle, noise.slip_angle);
    s.omega_front = jitter(state.omega_front, noise.wheel_speed);
    s.omega_rear = jitter(state.omega_rear, noise.wheel_speed);
    s
}

/// `state` as recorded with a random error inside `noise`, for a model whose state is its
/// velocity: the position within the disc, the length of the velocity within the speed noise
/// (not below zero), its direction within the heading noise (the heading follows it).
pub fn perturb_velocity(rng: &mut Rng, state: &State, noise: &Noise) -> State {
    let position = shifted(rng, state, noise);
    let speed = (state.velocity.length() + rng.uniform(-noise.speed, noise.speed)).max(0.0);
    let dir = if state.velocity == DVec2::ZERO {
        state.heading
    } else {
        state.velocity.y.atan2(state.velocity.x)
    } + rng.uniform(-noise.heading, noise.heading);
    State {
        position,
        heading: dir,
        ..*state
    }
    .with_velocity(DVec2::new(speed * dir.cos(), speed * dir.sin()))
}

/// The state as it is: the recorded states of noise-free data.
#[must_use]
pub fn exact(_: &mut Rng, state: &State, _: &Noise) -> State {
    *state
}

/// How a recorded state is made from a true one.
pub type Perturb = fn(&mut Rng, &State, &Noise) -> State;

/// What every harness of this module draws its cases with.
#[derive(Clone, Copy, Debug)]
pub struct Cases<'a> {
    /// The seed of the cases.
    pub seed: u64,
    /// How many cases.
    pub count: usize,
    /// The noise levels, one picked per case.
    pub levels: &'a [Noise],
    /// How the true states are recorded: [`perturb`] or [`perturb_velocity`].
    pub perturb: Perturb,
}

impl<'a> Cases<'a> {
    /// `count` cases seeded by `seed`, a level of `levels` each, recorded by `perturb`.
    #[must_use]
    pub const fn new(seed: u64, count: usize, levels: &'a [Noise], perturb: Perturb) -> Self {
        Self {
            seed,
            count,
            levels,
            perturb,
        }
    }
}

impl Cases<'static> {
    /// `count` cases seeded by `seed` without noise: the recorded states are the model's own
    /// ([`exact`], [`Noise::NONE`]).
    #[must_use]
    pub const fn exact(seed: u64, count: usize) -> Self {
        const NONE: &[Noise] = &[Noise::NONE];
        Self::new(seed, count, NONE, exact)
    }
}

/// The true transition of `draw` under `model`, recorded under `noise` by `perturb`.
fn recorded<M>(
    rng: &mut Rng,
    model: &M,
    draw: &Draw<<M as PhysicsModel>::Action>,
    noise: &Noise,
    perturb: Perturb,
) -> (State, State, State)
where
    M: PhysicsModel,
{
    let next = model
        .step(&draw.start, draw.action, Some(draw.interval))
        .unwrap_or_else(|e| panic!("{e}"))
        .state;
    let a = perturb(rng, &draw.start, noise);
    let mut b = perturb(rng, &next, noise);
    if !draw.rates_recorded {
        (b.yaw_rate, b.slip_angle, b.omega_front, b.omega_rear) = (None, None, None, None);
    }
    (next, a, b)
}

/// The [`Cases`]: a model from `model`, a noise level, a true transition from `draw`, both
/// states recorded; every one passes the necessary conditions (which decide the verdict), and
/// every `full_every`-th the full check with the search too, more than `min_reproduced` of
/// those reproduced by an action. A rejection panics naming the case, the true and the
/// recorded states and the violations.
pub fn assert_noisy_own_transitions_accepted<M>(
    cases: Cases<'_>,
    mut model: impl FnMut(&mut Rng) -> M,
    mut draw: impl FnMut(&mut Rng, &M) -> Draw<<M as PhysicsModel>::Action>,
    full_every: usize,
    min_reproduced: usize,
) where
    M: PhysicsModel + Verifier<Action = <M as PhysicsModel>::Action> + core::fmt::Debug,
{
    let mut rng = Rng::new(cases.seed);
    let mut reproduced = 0;
    for case in 0..cases.count {
        let m = model(&mut rng);
        let noise = rng.pick(cases.levels);
        let d = draw(&mut rng, &m);
        let (next, a, b) = recorded(&mut rng, &m, &d, &noise, cases.perturb);
        let why = || {
            format!(
                "case {case}: {m:?} noise {noise:?}\naction {:?} over {} ms\ntrue {:?} -> \
                 {next:?}\nrecorded {a:?} -> {b:?}",
                d.action, d.interval, d.start
            )
        };
        if case % full_every == 0 {
            let t = Verifier::check_transition_with(&m, &b, &a, d.interval, &noise)
                .unwrap_or_else(|e| panic!("case {case}: {e}"));
            assert!(t.valid, "{}\n{t:?}", why());
            if noise == Noise::NONE {
                assert_eq!(
                    m.verify_state(&b, &a, Some(d.interval)),
                    Ok(true),
                    "{}",
                    why()
                );
            }
            if t.decided_by == Decision::Reproduced {
                reproduced += 1;
            }
        } else {
            let mut out = Vec::new();
            m.check_bounds_with(&b, &a, d.interval, &noise, &mut out)
                .unwrap_or_else(|e| panic!("case {case}: {e}"));
            assert!(out.is_empty(), "{}\n{out:?}", why());
        }
    }
    let full = cases.count.div_ceil(full_every);
    eprintln!("reproduced {reproduced} of {full}");
    assert!(
        reproduced > min_reproduced,
        "reproduced {reproduced} of {full}"
    );
}

/// A recorded transition spoiled beyond the model's reach, for [`assert_impossible_rejected`].
#[derive(Clone, Copy, Debug)]
pub struct Spoiled {
    /// What was spoiled, for the counts and the message ("teleport", "speed jump", ...).
    pub what: &'static str,
    /// By how much (m, m/s or rad), for the message.
    pub by: f64,
    /// The spoiled end state.
    pub state: State,
}

/// How far a spoiled quantity is moved: beyond `reach` plus twice its `noise`, with a margin of
/// 0.1 % and 1e-6 (`(reach + 2 noise) · 1.001 + 1e-6`).
#[must_use]
pub fn beyond(reach: f64, noise: f64) -> f64 {
    (reach + 2.0 * noise) * 1.001 + 1e-6
}

impl Spoiled {
    /// A spoiled end state `state` of the kind `what`, a change of `by`.
    #[must_use]
    pub const fn new(what: &'static str, by: f64, state: State) -> Self {
        Self { what, by, state }
    }

    /// A "teleport": the end state `b` moved to [`beyond`] `travel` plus twice the position
    /// noise from the start `a`, in a random direction.
    pub fn teleport(rng: &mut Rng, a: &State, b: &State, travel: f64, noise: &Noise) -> Self {
        let dir = rng.uniform(-core::f64::consts::PI, core::f64::consts::PI);
        let far = beyond(travel, noise.position);
        Self {
            what: "teleport",
            by: far,
            state: State {
                position: a.position + DVec2::new(far * dir.cos(), far * dir.sin()),
                ..*b
            },
        }
    }

    /// A "speed jump": the end state `b` with the speed `speed`, a change of `by`.
    #[must_use]
    pub fn speed_jump(b: &State, speed: f64, by: f64) -> Self {
        Self {
            what: "speed jump",
            by,
            state: State { speed, ..*b },
        }
    }

    /// A "turn": the end state `b` with the heading `heading`, a change of `by`.
    #[must_use]
    pub fn turn(b: &State, heading: f64, by: f64) -> Self {
        Self {
            what: "turn",
            by,
            state: State { heading, ..*b },
        }
    }
}

/// The recorded intervals of most models' [`assert_impossible_rejected`], ms.
pub const INTERVALS: [u32; 5] = [20, 40, 100, 200, 400];

/// [`assert_impossible_rejected`] over [`INTERVALS`]; the kinds checked are exactly three (a
/// teleport, a speed jump and a turn), each more than `more_than` times. Returns the counts.
pub fn assert_three_kinds_rejected<M>(
    cases: Cases<'_>,
    model: impl FnMut(&mut Rng) -> M,
    draw: impl FnMut(&mut Rng, &M) -> Draw<<M as PhysicsModel>::Action>,
    spoil: &mut Spoil<'_, M>,
    more_than: usize,
) -> Vec<(&'static str, usize)>
where
    M: PhysicsModel + Verifier<Action = <M as PhysicsModel>::Action> + core::fmt::Debug,
{
    let counts = assert_impossible_rejected(cases, &INTERVALS, model, draw, spoil);
    assert_eq!(counts.len(), 3, "{counts:?}");
    assert!(counts.iter().all(|&(_, n)| n > more_than), "{counts:?}");
    counts
}

/// How many of `counts` (as [`assert_impossible_rejected`] returns them) were of kind `what`.
#[must_use]
pub fn count_of(counts: &[(&'static str, usize)], what: &str) -> usize {
    counts.iter().find(|c| c.0 == what).map_or(0, |c| c.1)
}

/// A recorded transition as [`assert_impossible_rejected`] hands it to a [`Spoil`].
#[derive(Clone, Copy, Debug)]
pub struct RecordedTransition {
    /// The recorded start state.
    pub start: State,
    /// The recorded end state.
    pub end: State,
    /// The noise both are recorded with.
    pub noise: Noise,
    /// The interval, ms.
    pub interval: u32,
}

/// What a model's test gives [`assert_impossible_rejected`] to spoil a recorded transition:
/// `(model, recorded transition, rng)` to the spoiled end states.
pub type Spoil<'a, M> = dyn FnMut(&M, &RecordedTransition, &mut Rng) -> Vec<Spoiled> + 'a;

/// The [`Cases`] as in [`assert_noisy_own_transitions_accepted`], the interval one of
/// `intervals`; each recorded end state spoiled by `spoil` (the model's test puts each change
/// beyond the reach plus twice the noise), and every spoiled transition rejected. Returns how
/// many of each kind were checked, in the order first seen.
pub fn assert_impossible_rejected<M>(
    cases: Cases<'_>,
    intervals: &[u32],
    mut model: impl FnMut(&mut Rng) -> M,
    mut draw: impl FnMut(&mut Rng, &M) -> Draw<<M as PhysicsModel>::Action>,
    spoil: &mut Spoil<'_, M>,
) -> Vec<(&'static str, usize)>
where
    M: PhysicsModel + Verifier<Action = <M as PhysicsModel>::Action> + core::fmt::Debug,
{
    let mut rng = Rng::new(cases.seed);
    let mut counts: Vec<(&'static str, usize)> = Vec::new();
    for case in 0..cases.count {
        let m = model(&mut rng);
        let noise = rng.pick(cases.levels);
        let mut d = draw(&mut rng, &m);
        d.interval = rng.pick(intervals);
        let (_, a, b) = recorded(&mut rng, &m, &d, &noise, cases.perturb);
        let r = RecordedTransition {
            start: a,
            end: b,
            noise,
            interval: d.interval,
        };
        for s in spoil(&m, &r, &mut rng) {
            let t: Transition<_> =
                Verifier::check_transition_with(&m, &s.state, &a, d.interval, &noise)
                    .unwrap_or_else(|e| panic!("case {case}: {e}"));
            assert!(
                !t.valid,
                "case {case}: {} of {} over {} ms accepted\n{m:?} noise {noise:?}\n{a:?} -> {:?}\n{t:?}",
                s.what, s.by, d.interval, s.state
            );
            match counts.iter_mut().find(|(w, _)| *w == s.what) {
                Some((_, n)) => *n += 1,
                None => counts.push((s.what, 1)),
            }
        }
    }
    eprintln!("rejected {counts:?}");
    counts
}

/// The [`Cases`]: a noise level, a producer (`tight` or `loose`) and its true transition from
/// `draw`, recorded and now and then moved further by `nudge`; whenever `tight` accepts, `loose` accepts (the verdict of the necessary conditions,
/// which decide; on every tenth case the full check is asserted to agree with them). More than
/// `min_each` cases must be accepted by both and by the loose model only, so that the test
/// sees both sides.
pub fn assert_tighter_never_accepts_more<M>(
    cases: Cases<'_>,
    [tight, loose]: [&M; 2],
    mut draw: impl FnMut(&mut Rng, &M) -> Draw<<M as PhysicsModel>::Action>,
    mut nudge: impl FnMut(&mut Rng, &mut State),
    min_each: usize,
) where
    M: PhysicsModel + Verifier<Action = <M as PhysicsModel>::Action> + core::fmt::Debug,
{
    let mut rng = Rng::new(cases.seed);
    let (mut only_loose, mut both) = (0, 0);
    for case in 0..cases.count {
        let noise = rng.pick(cases.levels);
        let producer = if rng.chance(0.5) { loose } else { tight };
        let d = draw(&mut rng, producer);
        let (_, a, mut b) = recorded(&mut rng, producer, &d, &noise, cases.perturb);
        nudge(&mut rng, &mut b);
        let violations = |m: &M| {
            let mut out = Vec::new();
            m.check_bounds_with(&b, &a, d.interval, &noise, &mut out)
                .unwrap_or_else(|e| panic!("case {case}: {e}"));
            if case % 10 == 0 {
                let full = Verifier::check_transition_with(m, &b, &a, d.interval, &noise)
                    .unwrap_or_else(|e| panic!("case {case}: {e}"));
                assert_eq!(full.valid, out.is_empty(), "case {case}: {full:?} {out:?}");
            }
            out
        };
        let t = violations(tight).is_empty();
        let loose_violations = violations(loose);
        let l = loose_violations.is_empty();
        assert!(
            !t || l,
            "case {case}: the tight model accepts, the loose one rejects ({loose_violations:?})\n\
             noise {noise:?} over {} ms\n{tight:?}\n{loose:?}\n{a:?} -> {b:?}",
            d.interval
        );
        match (t, l) {
            (true, true) => both += 1,
            (false, true) => only_loose += 1,
            _ => {}
        }
    }
    eprintln!("accepted by both {both}, by the loose only {only_loose}");
    assert!(
        only_loose > min_each && both > min_each,
        "accepted by both {both}, by the loose only {only_loose}"
    );
}

/// A nudge for [`assert_tighter_never_accepts_more`]: one time in four each, the end position
/// by up to 0.3 m per axis, the heading by up to 0.2 rad, the speed by up to 1 m/s, or nothing.
pub fn nudge_pose(rng: &mut Rng, b: &mut State) {
    match rng.below(4) {
        0 => b.position += DVec2::new(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)),
        1 => b.heading += rng.uniform(-0.2, 0.2),
        2 => b.speed += rng.uniform(-1.0, 1.0),
        _ => {}
    }
}
