//! `DynamicInput::fast_speed` is sound: at every speed at or above it the blend weight is 1 and
//! `pieces` is 1, so skipping the spectral radius there never changes a result.

use kinetics2d_single_track_dynamics::{
    DYNAMIC_SPEED, DynamicInput, SingleTrackDynamics, SingleTrackDynamicsParams, blend_weight,
};
use proptest::prelude::*;

fn params(
    lf: f64,
    lr: f64,
    mass: f64,
    h: f64,
    mu: f64,
    i_z: f64,
    c: f64,
) -> SingleTrackDynamicsParams {
    SingleTrackDynamicsParams {
        mu,
        i_z,
        cf: c,
        cr: c * 0.9,
        ..SingleTrackDynamicsParams::tactics2d_defaults(lf, lr, mass, h)
    }
}

#[test]
fn tactics2d_defaults_are_fast_above_a_few_metres_per_second() {
    let p = SingleTrackDynamicsParams::default();
    for (accel, steer) in [(0.0, 0.0), (-8.0, 0.3), (3.0, -0.5)] {
        let input = DynamicInput::new(&p, accel, steer);
        let v = input.fast_speed(0.005);
        assert!((DYNAMIC_SPEED..4.0).contains(&v), "fast from {v} m/s");
        assert_eq!(SingleTrackDynamics::pieces(&input, v, 0.005), 1);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]
    #[test]
    fn one_piece_and_no_blend_at_and_above_the_fast_speed(
        lf in 0.5f64..3.0, lr in 0.5f64..3.0, mass in 200.0f64..40_000.0, hcg in 0.0f64..2.0,
        mu in 0.0f64..1.5, gyration in 0.3f64..3.0, c in 0.0f64..40.0,
        accel in -15.0f64..15.0, steer in -1.2f64..1.2, dt_ms in 1u32..=100,
        above in 0.0f64..1.0, scale in 0.0f64..3.0,
    ) {
        let p = params(lf, lr, mass, hcg, mu, mass * gyration, c);
        let input = DynamicInput::new(&p, accel, steer);
        let h = f64::from(dt_ms) / 1000.0;
        let v_fast = input.fast_speed(h);
        prop_assume!(v_fast.is_finite());
        // At the threshold itself, just above it and far above it, and for any shorter step.
        let mut checked = 0;
        for v in [v_fast, v_fast * (1.0 + above * 1e-3), v_fast * (1.0 + above * 10f64.powf(scale))] {
            for hh in [h, h * above, h * 0.5] {
                // Start high enough that the sub-step ends at or above the threshold too (the
                // condition the step checks, `min(v, v + a h) >= fast_speed`).
                let v0 = v - (accel * hh).min(0.0);
                if v0.min(v0 + accel * hh) >= v_fast {
                    checked += 1;
                    prop_assert_eq!(blend_weight(v0), 1.0);
                    prop_assert_eq!(blend_weight(v0 + accel * hh), 1.0);
                    prop_assert_eq!(SingleTrackDynamics::pieces(&input, v0, hh), 1, "v {} h {}", v0, hh);
                }
            }
        }
        prop_assert!(checked > 0);
    }
}
