//! The batch step against the scalar step: bit-for-bit equal for every agent (cruising,
//! launching from rest, braking to a stop, spinning wheels, out-of-range speeds), both backends.

use kinetics2d_integrate::ActionColumns;
use kinetics2d_integrate::SingleTrackBackend;
use kinetics2d_single_track_drift::BatchStep as _;
use kinetics2d_single_track_drift::{DriftBatch, SingleTrackDrift, SingleTrackDriftParams};
use kinetics2d_state::{PhysicsModel, State, VehicleAction};
use rstest::rstest;

/// Columns `x, y, heading, speed, yaw, slip, omega_f, omega_r` and `accel, steer`.
fn agents(n: usize) -> ([Vec<f64>; 8], [Vec<f64>; 2]) {
    let mut cols: [Vec<f64>; 8] = Default::default();
    let mut act: [Vec<f64>; 2] = Default::default();
    for i in 0..n {
        let t = i as f64;
        let (v, a) = match i % 5 {
            0 => (8.0 + (t * 0.7).sin() * 6.0, (t * 1.3).cos() * 2.0),
            1 => (0.0, 2.5),
            2 => (0.4, -6.0),
            3 => (25.0, 1.0),
            _ => (60.0 * (t * 0.3).sin(), (t * 0.9).cos() * 8.0),
        };
        let row = [
            t,
            -t,
            (t * 0.11).sin() * 3.0,
            v,
            (t * 0.5).sin() * 0.3,
            (t * 0.4).cos() * 0.05,
            v.abs() / 0.3 * (1.0 + 0.05 * (t * 0.2).sin()),
            v.abs() / 0.3 * (1.0 + 0.1 * (t * 0.6).cos()),
        ];
        for (c, x) in cols.iter_mut().zip(row) {
            c.push(x);
        }
        act[0].push(a);
        act[1].push((t * 0.37).sin() * 0.4);
    }
    (cols, act)
}

#[rstest]
#[case::rk4(SingleTrackBackend::Rk4, None, 100)]
#[case::euler(SingleTrackBackend::Euler, None, 100)]
#[case::rk4_remainder(SingleTrackBackend::Rk4, Some(7), 33)]
fn batch_equals_scalar_bit_for_bit(
    #[case] backend: SingleTrackBackend,
    #[case] delta_t: Option<i64>,
    #[case] interval: u32,
) {
    let model = SingleTrackDrift::new(SingleTrackDriftParams {
        backend,
        delta_t,
        ..SingleTrackDriftParams::bmw_320i()
    })
    .unwrap();
    let n = 40;
    let (mut cols, [accel, steer]) = agents(n);
    let before: Vec<State> = (0..n)
        .map(|i| {
            State::new(0, cols[0][i], cols[1][i], cols[2][i], cols[3][i])
                .with_yaw_rate(cols[4][i])
                .with_slip_angle(cols[5][i])
                .with_wheel_speeds(cols[6][i], cols[7][i])
        })
        .collect();
    for _ in 0..3 {
        let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
        model
            .step_batch(
                &mut batch,
                ActionColumns::new(&accel, &steer),
                Some(interval),
            )
            .unwrap();
    }
    for (i, start) in before.iter().enumerate() {
        let mut s = *start;
        for _ in 0..3 {
            s = model
                .step(&s, VehicleAction::new(accel[i], steer[i]), Some(interval))
                .unwrap()
                .state;
        }
        let want = [
            s.position.x,
            s.position.y,
            s.heading,
            s.speed,
            s.yaw_rate.unwrap(),
            s.slip_angle.unwrap(),
            s.omega_front.unwrap(),
            s.omega_rear.unwrap(),
        ]
        .map(f64::to_bits);
        let got: [u64; 8] = core::array::from_fn(|k| cols[k][i].to_bits());
        assert_eq!(got, want, "agent {i}");
    }
}

#[test]
fn bad_agent_is_named() {
    let model = SingleTrackDrift::new(SingleTrackDriftParams::bmw_320i()).unwrap();
    let (mut cols, [accel, steer]) = agents(10);
    cols[7][6] = f64::NAN;
    let copy = cols.clone();
    let mut batch = DriftBatch::new(cols.each_mut().map(|c| &mut c[..]));
    assert!(!batch.is_empty());
    let err = model
        .step_batch(&mut batch, ActionColumns::new(&accel, &steer), None)
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "agent 6: omega_rear must be a finite number, got NaN"
    );
    assert_eq!(
        cols.map(|c| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>()),
        copy.map(|c| c.iter().map(|v| v.to_bits()).collect::<Vec<_>>())
    );
}
