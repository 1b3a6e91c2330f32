//! Criterion benchmarks of kinetics2d, one group per area; run them with `cargo xtask bench`.
//!
//! - `point_mass_step`, `single_track_step`: one 100 ms step of one agent per model and backend
//!   (20 sub-steps of 5 ms where the backend sub-steps).
//! - `batch_<model>_<backend>`: `step_batch` (serial) and, with the `parallel` feature,
//!   `step_batch_par` on the current rayon pool, for 1, 64, 4096 and 65536 agents of a
//!   traffic-like mix (speeds 5 to 25 m/s, accelerations ±1 m/s², steering ±0.3 rad). Each
//!   iteration first copies the initial columns back (a memcpy, under 1 % of the time) so every
//!   iteration steps the same states. Throughput is counted in agent-sub-steps (also in the
//!   single-agent groups: 20 per step, 1 for the point mass's closed form).
//! - `single_track_drift_step`, `batch_drift_rk4`: the drift model alone and in batches.
//! - `verify`: trajectory verification (transitions per second).
//! - `verify_noisy`: noisy recorded-like tracks verified under their noise with
//!   `report_tracks_with` on a rayon pool of 1 and of 2 threads: point-mass pedestrians
//!   (3 m/s, 3 m/s², 400 ms, positions within 5 cm) and kinematic cars (100 ms, the
//!   recommended noise 0.1 m / 0.05 rad / 0.5 m/s, perturbations inside it), counted in
//!   transitions (targets: point mass ≥ 1 000 000 and kinematic ≥ 200 000 per second per core).

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use kinetics2d::integrate::{Batch, SingleTrackParams};
use kinetics2d::prelude::*;

mod cars;
mod traffic;
use traffic::traffic;

/// One 100 ms point-mass step (newton: closed form; euler: 20 sub-steps of 5 ms).
fn point_mass(c: &mut Criterion) {
    let mut group = c.benchmark_group("point_mass_step");
    for backend in [PointMassBackend::Newton, PointMassBackend::Euler] {
        group.throughput(Throughput::Elements(
            if backend == PointMassBackend::Newton {
                1
            } else {
                SUB_STEPS
            },
        ));
        let model = point_mass_model(backend, 10.0);
        let state = State::new(0, 0.0, 0.0, 0.3, 1.5);
        let action = DVec2::new(0.8, -0.4);
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    group.finish();
}

/// A point mass of the benchmarks: speeds within 0 to `max_speed` m/s, accelerations within 0
/// to 2 m/s², `backend`, the rest the defaults.
fn point_mass_model(backend: PointMassBackend, max_speed: f64) -> PointMass {
    PointMass::new(PointMassParams {
        speed_range: (0.0, max_speed).into(),
        accel_range: (0.0, 2.0).into(),
        backend,
        ..PointMassParams::default()
    })
    .expect("valid parameters")
}

/// A single-track model of the benchmarks (kinematic or dynamic): steering within ±0.5 rad,
/// speeds within 0 to 30 m/s, accelerations within −8 to 3 m/s², `backend`, the rest its
/// parameters' defaults.
fn single_track_model<M>(backend: SingleTrackBackend) -> M
where
    M: PhysicsModel,
    M::Params: SingleTrackParams + Default,
{
    let ranges = [(-0.5, 0.5).into(), (0.0, 30.0).into(), (-8.0, 3.0).into()];
    let params = M::Params::default().with_ranges(ranges);
    M::new(params.with_integration(backend, None)).expect("valid parameters")
}

fn kinematics(backend: SingleTrackBackend) -> SingleTrackKinematics {
    single_track_model(backend)
}

fn dynamics(backend: SingleTrackBackend) -> SingleTrackDynamics {
    single_track_model(backend)
}

/// One 100 ms single-track step (20 sub-steps of 5 ms), kinematic and dynamic, per backend;
/// the dynamic one also at 0.3 m/s, where the blend and the stiff split work.
fn single_track(c: &mut Criterion) {
    let mut group = c.benchmark_group("single_track_step");
    group.throughput(Throughput::Elements(SUB_STEPS));
    let state = State::new(0, 0.0, 0.0, 0.3, 8.0);
    let action = VehicleAction::new(0.5, 0.1);
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let kinematics = kinematics(backend);
        group.bench_function(format!("kinematics_{}", backend.name()), |b| {
            b.iter(|| kinematics.step(black_box(&state), black_box(action), None));
        });
        let dynamics = dynamics(backend);
        let carried = state.with_yaw_rate(0.28).with_slip_angle(0.05);
        group.bench_function(format!("dynamics_{}", backend.name()), |b| {
            b.iter(|| dynamics.step(black_box(&carried), black_box(action), None));
        });
        if backend == SingleTrackBackend::Rk4 {
            let slow = State::new(0, 0.0, 0.0, 0.3, 0.3)
                .with_yaw_rate(0.01)
                .with_slip_angle(0.05);
            let gentle = VehicleAction::new(0.0, 0.1);
            group.bench_function("dynamics_rk4_0.3mps", |b| {
                b.iter(|| dynamics.step(black_box(&slow), black_box(gentle), None));
            });
        }
    }
    group.finish();
}

/// Batch sizes of the batch groups.
const SIZES: [usize; 4] = [1, 64, 4096, 65536];
/// Sub-steps per 100 ms step.
const SUB_STEPS: u64 = 20;

/// A batch step: `(parallel, the state columns, the traffic columns)`.
type StepFn<'a, const K: usize> = dyn Fn(bool, &mut [Vec<f64>; K], &[Vec<f64>; 8]) + 'a;

/// Runs `step` (serial or parallel) on a copy of `init`'s first `k` columns per iteration.
fn bench_sizes<const K: usize>(
    c: &mut Criterion,
    name: &str,
    (sizes, sub_steps): (&[usize], u64),
    step: &StepFn<'_, K>,
) {
    let mut group = c.benchmark_group(name);
    if sizes
        .last()
        .is_some_and(|&n| n as u64 * sub_steps > 1_000_000)
    {
        group.sample_size(10);
    }
    for &n in sizes {
        let init = traffic(n);
        let mut work: [Vec<f64>; K] = core::array::from_fn(|k| init[k].clone());
        group.throughput(Throughput::Elements(n as u64 * sub_steps));
        let modes: &[bool] = if cfg!(feature = "parallel") {
            &[false, true]
        } else {
            &[false]
        };
        for &parallel in modes {
            let mode = if parallel { "parallel" } else { "serial" };
            group.bench_with_input(BenchmarkId::new(mode, n), &n, |b, _| {
                b.iter(|| {
                    for (w, i) in work.iter_mut().zip(&init) {
                        w.copy_from_slice(i);
                    }
                    step(parallel, &mut work, &init);
                    black_box(&work);
                });
            });
        }
    }
    group.finish();
}

fn batch_kinematics(c: &mut Criterion) {
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let name = format!("batch_kinematics_{}", backend.name());
        bench_batch(c, &name, &kinematics(backend), (&SIZES, SUB_STEPS));
    }
}

fn batch_dynamics(c: &mut Criterion) {
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let name = format!("batch_dynamics_{}", backend.name());
        bench_batch(c, &name, &dynamics(backend), (&SIZES, SUB_STEPS));
    }
}

/// `step_batch` (or `step_batch_par`) of `model` on its first `K` traffic columns, the traffic's
/// accel and steer columns (6, 7) as the actions, through [`bench_sizes`].
fn bench_batch<M: BatchStep<K>, const K: usize>(
    c: &mut Criterion,
    name: &str,
    model: &M,
    sizes: (&[usize], u64),
) {
    let step = |parallel: bool, w: &mut [Vec<f64>; K], init: &[Vec<f64>; 8]| {
        step_columns(model, parallel, w, init);
    };
    bench_sizes(c, name, sizes, &step);
}

/// One batch step of `model` on the columns `w` under the actions `init[6]`, `init[7]`, in
/// parallel or serially.
fn step_columns<M: BatchStep<K>, const K: usize>(
    model: &M,
    parallel: bool,
    w: &mut [Vec<f64>; K],
    init: &[Vec<f64>; 8],
) {
    let mut batch = Batch::new(w.each_mut().map(|c| &mut c[..]));
    let actions = ActionColumns::new(&init[6], &init[7]);
    if parallel {
        #[cfg(feature = "parallel")]
        model
            .step_batch_par(&mut batch, actions, None)
            .expect("valid batch");
    } else {
        model
            .step_batch(&mut batch, actions, None)
            .expect("valid batch");
    }
}

fn batch_point_mass(c: &mut Criterion) {
    for backend in [PointMassBackend::Newton, PointMassBackend::Euler] {
        let model = point_mass_model(backend, 30.0);
        // Columns x, y, vx (the heading column, up to 2π m/s), vy (the speed column, 5 to
        // 25 m/s), heading (the yaw-rate column); actions ax, ay.
        let sub_steps = if backend == PointMassBackend::Newton {
            1
        } else {
            SUB_STEPS
        };
        let name = format!("batch_point_mass_{}", backend.name());
        bench_batch::<_, 5>(c, &name, &model, (&SIZES, sub_steps));
    }
}

/// Verification of a one-million-state kinematic trajectory (RK4, 100 ms steps of 20 sub-steps,
/// built once outside the timing loop): `verify_states` (bounds, then action inference per
/// transition), the bound checks alone, and stepping the model over the same trajectory's
/// actions, for the ratio.
fn verify(c: &mut Criterion) {
    const STATES: usize = 1_000_000;
    let model = kinematics(SingleTrackBackend::Rk4);
    let mut actions = Vec::with_capacity(STATES - 1);
    let mut states = Vec::with_capacity(STATES);
    let mut state = State::new(0, 0.0, 0.0, 0.3, 10.0);
    states.push(state);
    for k in 0..STATES - 1 {
        let t = k as f64;
        let action = VehicleAction::new(2.0 * (t / 53.0).sin(), 0.4 * (t / 37.0).sin());
        state = model.step(&state, action, None).expect("finite").state;
        actions.push(action);
        states.push(state);
    }
    let trajectory = Trajectory::from_states(states).expect("increasing frames");
    // Every transition is the model's own: both checks walk the whole trajectory.
    assert_eq!(model.verify_states(&trajectory).ok(), Some(true));
    assert_eq!(
        kinetics2d::verify::bounds_only(&model, &trajectory).ok(),
        Some(true)
    );
    let mut group = c.benchmark_group("verify");
    group.sample_size(10);
    group.throughput(Throughput::Elements((STATES - 1) as u64));
    group.bench_function("verify_states_1m", |b| {
        b.iter(|| model.verify_states(black_box(&trajectory)));
    });
    group.bench_function("bounds_only_1m", |b| {
        b.iter(|| kinetics2d::verify::bounds_only(&model, black_box(&trajectory)));
    });
    group.bench_function("step_1m", |b| {
        b.iter(|| {
            let mut last = 0.0;
            for (s, a) in trajectory.states().iter().zip(&actions) {
                last = model
                    .step(black_box(s), *a, None)
                    .expect("finite")
                    .state
                    .x();
            }
            last
        });
    });
    group.finish();
}

/// A small deterministic generator for the noisy tracks (xorshift*).
struct Noisy(u64);

impl Noisy {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    /// `s` with its position moved by up to `dp` (m), its heading by up to `dh` (rad) and its
    /// speed by up to `dv` (m/s), the velocity kept along the heading.
    fn perturb(&mut self, mut s: State, dp: f64, dh: f64, dv: f64) -> State {
        let (r, a) = (
            self.uniform(0.0, dp),
            self.uniform(0.0, core::f64::consts::TAU),
        );
        s.position += DVec2::new(a.cos(), a.sin()) * r;
        s.heading += self.uniform(-dh, dh);
        s.speed = (s.speed + self.uniform(-dv, dv)).max(0.0);
        s.velocity = DVec2::new(s.heading.cos(), s.heading.sin()) * s.speed;
        s
    }
}

/// Noisy tracks of the model's own motion: `tracks` of `steps` transitions.
fn noisy_tracks<M: PhysicsModel>(
    model: &M,
    tracks: usize,
    steps: usize,
    start: impl Fn(&mut Noisy) -> State,
    action: impl Fn(&mut Noisy) -> M::Action,
    perturb: impl Fn(&mut Noisy, State) -> State,
) -> Vec<kinetics2d::verify::Track<usize>> {
    let mut rng = Noisy(0x9e37_79b9_7f4a_7c15);
    (0..tracks)
        .map(|id| {
            let mut s = start(&mut rng);
            let mut states = vec![perturb(&mut rng, s)];
            for _ in 0..steps {
                let a = action(&mut rng);
                s = model.step(&s, a, None).expect("finite").state;
                states.push(perturb(&mut rng, s));
            }
            kinetics2d::verify::Track::new(
                id,
                Trajectory::from_states(states).expect("increasing frames"),
            )
        })
        .collect()
}

/// `report_tracks_with` of `tracks` under `noise` on pools of 1 and 2 threads.
fn bench_noisy<V>(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    model: &V,
    tracks: &[kinetics2d::verify::Track<usize>],
    noise: &Noise,
) where
    V: kinetics2d::verify::Verifier + Sync,
    V::Action: Send,
{
    let transitions: usize = tracks.iter().map(|t| t.trajectory.len() - 1).sum();
    let report = kinetics2d::verify::report_tracks_with(model, tracks, noise).expect("valid");
    // Noise inside the bounds: every transition is accepted (docs/verification.md).
    assert_eq!(report.summary.accepted, transitions as u64, "{name}");
    group.throughput(Throughput::Elements(transitions as u64));
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        let label = if threads == 1 { "thread" } else { "threads" };
        group.bench_function(format!("{name}_{threads}_{label}"), |b| {
            b.iter(|| {
                pool.install(|| {
                    kinetics2d::verify::report_tracks_with(model, black_box(tracks), noise)
                })
            });
        });
    }
}

/// Verification of noisy tracks under their noise, per model, on 1 and 2 threads.
fn verify_noisy(c: &mut Criterion) {
    let mut group = c.benchmark_group("verify_noisy");
    group.sample_size(10);
    let walker = PointMass::new(PointMassParams {
        speed_range: 3.0.into(),
        accel_range: 3.0.into(),
        interval: 400,
        ..PointMassParams::default()
    })
    .expect("valid parameters");
    let walks = noisy_tracks(
        &walker,
        2_000,
        50,
        |r| {
            let h = r.uniform(0.0, core::f64::consts::TAU);
            State::new(
                0,
                r.uniform(-50.0, 50.0),
                r.uniform(-50.0, 50.0),
                h,
                r.uniform(0.5, 2.0),
            )
        },
        |r| DVec2::new(r.uniform(-1.5, 1.5), r.uniform(-1.5, 1.5)),
        |r, s| {
            // The point mass's heading is its velocity's direction: perturb the velocity.
            let mut p = r.perturb(s, 0.05, 0.0, 0.0);
            let dir = p.velocity.y.atan2(p.velocity.x) + r.uniform(-0.05, 0.05);
            let v = (p.velocity.length() + r.uniform(-0.05, 0.05)).max(0.0);
            p.velocity = DVec2::new(dir.cos(), dir.sin()) * v;
            p.speed = v;
            p.heading = dir.rem_euclid(core::f64::consts::TAU);
            p
        },
    );
    bench_noisy(
        &mut group,
        "point_mass",
        &walker,
        &walks,
        &Noise::new(0.05, 0.05, 0.05),
    );
    let car = cars::noisy_track_car();
    let cars = noisy_tracks(
        &car,
        1_000,
        50,
        |r| {
            State::new(
                0,
                r.uniform(-500.0, 500.0),
                r.uniform(-500.0, 500.0),
                r.uniform(0.0, core::f64::consts::TAU),
                r.uniform(3.0, 25.0),
            )
        },
        |r| VehicleAction::new(r.uniform(-3.0, 2.0), r.uniform(-0.2, 0.2)),
        |r, s| r.perturb(s, 0.07, 0.04, 0.4),
    );
    bench_noisy(
        &mut group,
        "kinematics",
        &car,
        &cars,
        &Noise::new(0.1, 0.05, 0.5),
    );
    group.finish();
}

/// One 100 ms drift step (`CommonRoad` BMW 320i, 20 sub-steps of 5 ms, rk4 and euler), with the
/// kinematic model's rk4 step measured in the same group as the baseline of the ratio
/// (issue 4: a drift step should cost no more than about 30 kinematic steps).
fn single_track_drift(c: &mut Criterion) {
    let mut group = c.benchmark_group("single_track_drift_step");
    group.throughput(Throughput::Elements(SUB_STEPS));
    let start = State::new(0, 0.0, 0.0, 0.3, 12.0);
    let action = VehicleAction::new(1.5, 0.08);
    for backend in [SingleTrackBackend::Rk4, SingleTrackBackend::Euler] {
        let model = SingleTrackDrift::new(SingleTrackDriftParams {
            backend,
            ..SingleTrackDriftParams::bmw_320i()
        })
        .expect("valid parameters");
        // A state that carries yaw rate, slip angle and wheel speeds, as in a running simulation.
        let state = model
            .step(&start, VehicleAction::new(1.0, 0.05), None)
            .expect("warm-up step")
            .state;
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    // Launch from rest: the low-speed blend zone, where the body sub-step is split.
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).expect("valid");
    let rest = State::new(0, 0.0, 0.0, 0.0, 0.0);
    let launch = VehicleAction::new(2.5, 0.0);
    group.bench_function("rk4_from_rest", |b| {
        b.iter(|| model.step(black_box(&rest), black_box(launch), None));
    });
    let p = SingleTrackDriftParams::bmw_320i();
    let kinematics = SingleTrackKinematics::new(SingleTrackKinematicsParams {
        lf: p.lf,
        lr: p.lr,
        steer_range: p.steer_range,
        speed_range: p.speed_range,
        accel_range: p.accel_range,
        ..SingleTrackKinematicsParams::default()
    })
    .expect("valid parameters");
    group.bench_function("kinematics_rk4_baseline", |b| {
        b.iter(|| kinematics.step(black_box(&start), black_box(action), None));
    });
    group.finish();
}

fn batch_drift(c: &mut Criterion) {
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).expect("valid");
    // Columns x, y, heading, speed, yaw rate, slip, and the rolling wheel speeds.
    let step = |parallel: bool, w: &mut [Vec<f64>; 8], init: &[Vec<f64>; 8]| {
        let [.., speed, _, _, front, rear] = w;
        for ((f, r), v) in front.iter_mut().zip(rear.iter_mut()).zip(speed.iter()) {
            (*f, *r) = (v / 0.344, v / 0.344);
        }
        step_columns(&model, parallel, w, init);
    };
    // 65536 drift agents take seconds per iteration: up to 4096 here.
    bench_sizes(c, "batch_drift_rk4", (&SIZES[..3], SUB_STEPS), &step);
}

criterion_group!(
    benches,
    point_mass,
    single_track,
    single_track_drift,
    verify,
    verify_noisy,
    batch_kinematics,
    batch_dynamics,
    batch_point_mass,
    batch_drift
);
criterion_main!(benches);
