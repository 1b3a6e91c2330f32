//! The harnesses accept a sound model and fail a flawed one: a toy model (a car on a line,
//! state columns `[x, y, heading, speed]`) with one deliberate flaw at a time — a batch that
//! differs from the scalar step in one bit of one agent, a batch that depends on the thread
//! count, a batch that checks nothing, a verifier that rejects the model's own output, a step
//! that returns NaN.
//! A harness that cannot fail would pass all of them.

use std::panic::{AssertUnwindSafe, catch_unwind};

use kinetics2d_integrate::{ActionColumns, Batch, BatchStep, Schedule};
use kinetics2d_state::{
    ModelCore, PhysicsModel, RangeKind, RangeRule, RangeSpec, Result, State, Step, VehicleAction,
    advance_frame, clamp_opt, resolve_interval,
};
use kinetics2d_testkit::{Rng, batch, parallel, properties, verify};
use kinetics2d_verify::{Check, Recorded, Verifier, Violation};

/// The flaw the toy model has, if any (its parameters).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Flaw {
    None,
    /// The batch step's x of this agent (of every block) is one ulp off.
    BatchBit(usize),
    /// The batch step's x moves by 1e-9 m per thread of the current pool.
    ThreadCount,
    /// The verifier rejects every change of speed.
    Rejects,
    /// The scalar step returns NaN for speeds above 1e299 m/s instead of an overflow error.
    Nan,
}

type A = VehicleAction;
type Out = Vec<Violation>;

#[derive(Debug)]
struct Toy {
    core: ModelCore<Flaw>,
}

impl Toy {
    fn flawed(flaw: Flaw) -> Self {
        Self::new(flaw).unwrap()
    }

    /// Position and speed after `dt` s from `x`, `v` under `accel`.
    fn advance(&self, x: f64, v: f64, accel: f64, dt: f64) -> (f64, f64) {
        let a = clamp_opt(self.limits().accel, accel);
        (x + v * dt, clamp_opt(self.limits().speed, v + a * dt))
    }
}

impl PhysicsModel for Toy {
    type Action = A;
    type Params = Flaw;
    const NAME: &'static str = "toy";

    fn build(params: Flaw, rule: RangeRule) -> Result<Self> {
        let ranges = [
            RangeSpec::Unbounded,
            RangeSpec::Pair(0.0, 30.0),
            RangeSpec::Pair(-3.0, 3.0),
        ];
        Ok(Self {
            core: ModelCore::new(params, (RangeKind::Symmetric, rule), ranges, 100, None)?,
        })
    }

    fn core(&self) -> &ModelCore<Flaw> {
        &self.core
    }

    fn step(&self, s: &State, a: A, ms: Option<u32>) -> Result<Step<A>> {
        let ms = resolve_interval(ms, self.interval())?;
        s.validate()
            .and_then(|()| kinetics2d_state::Action::validate(&a))?;
        let dt = Schedule::with_delta_t(ms, self.delta_t())?.seconds();
        let (x, v) = self.advance(s.x(), s.speed, a.accel, dt);
        let x = if *self.params() == Flaw::Nan && s.speed.abs() > 1e299 {
            f64::NAN
        } else {
            x
        };
        let state = State::new(advance_frame(s.frame, ms)?, x, s.y(), s.heading, v);
        let action = A::new(clamp_opt(self.limits().accel, a.accel), 0.0);
        Ok(Step { state, action })
    }
}

impl BatchStep<4> for Toy {
    const STATE_COLUMNS: [&'static str; 4] = ["x", "y", "heading", "speed"];
    const ACTION_COLUMNS: [&'static str; 2] = ["accel", "steer"];

    fn step_block(&self, states: [&mut [f64]; 4], actions: [&[f64]; 2], schedule: Schedule) {
        let [xs, _, _, vs] = states;
        let dt = schedule.seconds();
        for i in 0..xs.len() {
            let (mut x, v) = self.advance(xs[i], vs[i], actions[0][i], dt);
            match *self.params() {
                Flaw::BatchBit(k) if i == k => x = f64::from_bits(x.to_bits() ^ 1),
                #[allow(clippy::cast_precision_loss, reason = "a small count")]
                Flaw::ThreadCount => x += 1e-9 * rayon::current_num_threads() as f64,
                _ => {}
            }
            (xs[i], vs[i]) = (x, v);
        }
    }
}

/// The toy with a batch step that checks nothing (it overrides the provided `step_batch`).
#[derive(Debug)]
struct Unchecked(Toy);

impl PhysicsModel for Unchecked {
    type Action = A;
    type Params = Flaw;
    const NAME: &'static str = "toy";

    fn build(params: Flaw, rule: RangeRule) -> Result<Self> {
        Toy::build(params, rule).map(Self)
    }

    fn core(&self) -> &ModelCore<Flaw> {
        self.0.core()
    }

    fn step(&self, s: &State, a: A, ms: Option<u32>) -> Result<Step<A>> {
        self.0.step(s, a, ms)
    }
}

impl BatchStep<4> for Unchecked {
    const STATE_COLUMNS: [&'static str; 4] = Toy::STATE_COLUMNS;
    const ACTION_COLUMNS: [&'static str; 2] = Toy::ACTION_COLUMNS;

    fn step_block(&self, states: [&mut [f64]; 4], actions: [&[f64]; 2], schedule: Schedule) {
        self.0.step_block(states, actions, schedule);
    }

    fn step_batch(
        &self,
        batch: &mut Batch<'_, 4>,
        actions: ActionColumns<'_>,
        interval: Option<u32>,
    ) -> Result<()> {
        let schedule = Schedule::with_delta_t(interval.unwrap_or(100).max(1), 5)?;
        let n = batch.len().min(actions.columns()[0].len());
        let states = batch.columns_mut().map(|c| &mut c[..n]);
        self.step_block(states, actions.range(0, n).columns(), schedule);
        Ok(())
    }
}

impl Verifier for Toy {
    type Action = A;
    type Found = ();

    fn bounds(&self, t: Recorded<'_>, v: &mut Out) -> Option<()> {
        let (s, l, ms) = (t.state, t.last, t.interval);
        // The reachable speeds: the last speed moved by at most 3 m/s² over the interval,
        // clipped to the range (none but the last speed itself for the flawed verifier).
        let flawed = *self.params() == Flaw::Rejects;
        let reach = if flawed { 0.0 } else { 3e-3 * f64::from(ms) };
        let range = self.limits().speed;
        let (lo, hi) = (
            clamp_opt(range, l.speed - reach),
            clamp_opt(range, l.speed + reach),
        );
        let slack = 1e-12 * (1.0 + l.speed.abs());
        if !(lo - slack..=hi + slack).contains(&s.speed) {
            let limit = if s.speed < lo { lo } else { hi };
            let (check, value) = (Check::Speed, s.speed);
            v.push(Violation {
                check,
                value,
                limit,
            });
            return None;
        }
        Some(())
    }
}

fn agent(i: usize, rng: &mut Rng) -> (State, VehicleAction) {
    let speed = if i % 3 == 0 {
        0.0
    } else {
        rng.uniform(0.0, 32.0)
    };
    let start = State::new(0, rng.uniform(-10.0, 10.0), 1.0, 0.5, speed);
    (start, VehicleAction::new(rng.uniform(-5.0, 5.0), 0.0))
}

fn fails(check: impl FnOnce()) -> bool {
    catch_unwind(AssertUnwindSafe(check)).is_err()
}

#[test]
fn batch_harness() {
    let sound = Toy::flawed(Flaw::None);
    batch::assert_matches_scalar(&sound, None, agent);
    batch::assert_refuses_bad_input(&sound, agent);
    // Agent 62 of a block: only the batches of 63 agents or more have it.
    let one_bit = Toy::flawed(Flaw::BatchBit(62));
    assert!(fails(|| batch::assert_matches_scalar(
        &one_bit, None, agent
    )));
    // The refusals are checked for what they say, and that they happen at all.
    let agents = batch::agents(10, agent);
    let bad = [("x", 4, f64::NAN), ("speed", 4, f64::NAN)];
    batch::assert_refused(&sound, &agents, &bad, (4, "x"));
    let refused = |expected| fails(|| batch::assert_refused(&sound, &agents, &bad, expected));
    assert!(refused((4, "speed")) && refused((5, "x")));
    let unchecked = Unchecked(Toy::flawed(Flaw::None));
    batch::assert_matches_scalar(&unchecked, None, agent);
    assert!(fails(|| batch::assert_refuses_bad_input(&unchecked, agent)));
}

/// A serial batch run inside each pool stands for the parallel step (the kit has no `parallel`
/// feature): equal for a sound model, not for one that reads the thread count.
fn serial_in_pool(m: &Toy, b: &mut Batch<'_, 4>, a: ActionColumns<'_>) -> Result<()> {
    m.step_batch(b, a, None)
}

#[test]
fn parallel_harness() {
    let agents = batch::agents(500, agent);
    let (states, actions) = batch::agent_columns::<Toy, 4>(&agents);
    let out = parallel::assert_matches_serial(
        &Toy::flawed(Flaw::None),
        &states,
        &actions,
        3,
        serial_in_pool,
    );
    assert_eq!(out[3].len(), 500);
    let flawed = Toy::flawed(Flaw::ThreadCount);
    assert!(fails(|| {
        parallel::assert_matches_serial(&flawed, &states, &actions, 3, serial_in_pool);
    }));
}

#[test]
fn verification_harness() {
    verify::assert_own_trajectories_accepted(&Toy::flawed(Flaw::None), 20, 10, 1);
    assert!(fails(|| verify::assert_own_trajectories_accepted(
        &Toy::flawed(Flaw::Rejects),
        20,
        10,
        1
    )));
}

#[test]
fn property_harness() {
    properties::assert_finite_or_overflow(&Toy::flawed(Flaw::None), 256);
    assert!(fails(|| properties::assert_finite_or_overflow(
        &Toy::flawed(Flaw::Nan),
        256
    )));
}
