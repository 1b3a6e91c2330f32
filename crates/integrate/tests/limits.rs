//! Crossing a bound inside a sub-step.

use kinetics2d_integrate::{crosses, crossing_time};
use kinetics2d_state::Bounds;
use proptest::prelude::*;

fn speed() -> Bounds {
    Bounds::new("speed_range", 0.0, 30.0).unwrap()
}

#[test]
fn braking_stops_inside_the_sub_step() {
    let (t, v) = crossing_time(0.02, -8.0, 0.005, speed()).unwrap();
    assert_eq!(v, 0.0);
    assert!((t - 0.0025).abs() < 1e-18);
    assert_eq!(crossing_time(0.0, -8.0, 0.005, speed()), Some((0.0, 0.0)));
    assert_eq!(crossing_time(0.0, 3.0, 0.005, speed()), None);
}

#[test]
fn accelerating_rides_the_top() {
    let (t, v) = crossing_time(29.99, 3.0, 0.005, speed()).unwrap();
    assert_eq!(v, 30.0);
    assert!((t - 0.01 / 3.0).abs() < 1e-12);
    assert_eq!(crossing_time(31.0, -1.0, 0.005, speed()), Some((0.0, 30.0)));
}

proptest! {
    #[test]
    fn crossing_lands_on_the_bound(v in 0.0f64..30.0, a in -10.0f64..10.0, h in 1e-3f64..0.1) {
        match crossing_time(v, a, h, speed()) {
            None => prop_assert!(speed().contains(v + a * h)),
            Some((t, limit)) => {
                prop_assert!((0.0..=h).contains(&t));
                prop_assert!((v + a * t - limit).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn crosses_is_crossing_time_is_some(v in -40.0f64..40.0, a in -10.0f64..10.0, h in 0.0f64..0.1) {
        prop_assert_eq!(crosses(v, a, h, speed()), crossing_time(v, a, h, speed()).is_some());
    }
}
