//! Criterion benchmarks of kinetics2d, one group per area; run them with `cargo xtask bench`.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use kinetics2d::prelude::*;

/// One 100 ms point-mass step (newton: closed form; euler: 20 sub-steps of 5 ms).
fn point_mass(c: &mut Criterion) {
    let mut group = c.benchmark_group("point_mass_step");
    for backend in [Backend::Newton, Backend::Euler] {
        let model = PointMass::new(PointMassParams {
            speed_range: (0.0, 10.0).into(),
            accel_range: (0.0, 2.0).into(),
            backend,
            ..PointMassParams::default()
        })
        .expect("valid parameters");
        let state = State::new(0, 0.0, 0.0, 0.3, 1.5);
        let action = DVec2::new(0.8, -0.4);
        group.bench_function(backend.name(), |b| {
            b.iter(|| model.step(black_box(&state), black_box(action), None));
        });
    }
    group.finish();
}

criterion_group!(benches, point_mass);
criterion_main!(benches);
