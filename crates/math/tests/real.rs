//! The lane-generic arithmetic (`Real`): every operation of `Lanes<N>`, `Two<_>` and their
//! nesting gives, lane by lane, exactly the bits of the `f64` operation, on inputs that take
//! the kernels' short paths for every lane, for some lanes and for none (the uniform fast paths
//! of `Lanes`), with edge cases.

mod common;

use common::XorShift;
use kinetics2d_math::{LaneAccess, Lanes, Mask, Real, Two};

/// Groups of four inputs: all small, all large, mixed, and with edge cases.
fn groups(seed: u64) -> Vec<[f64; 4]> {
    let mut rng = XorShift::new(seed);
    let mut out = Vec::new();
    for _ in 0..4000 {
        let scale = [0.3, 0.7, 3.0, 60.0][(rng.next_u64() % 4) as usize];
        out.push(core::array::from_fn(|_| rng.uniform(-scale, scale)));
        out.push(core::array::from_fn(|_| rng.log_uniform(-30.0, 12.0)));
    }
    out.push([0.0, -0.0, f64::NAN, 0.1]);
    out.push([f64::INFINITY, f64::NEG_INFINITY, 5e-324, -1e-300]);
    out.push([0.4375, -0.4375, 0.78, -0.78]);
    out.push([0.437_499_999_999_999_9, 0.780_000_000_000_000_1, 1e20, -3e6]);
    out
}

fn bits<const N: usize>(x: [f64; N]) -> [u64; N] {
    x.map(f64::to_bits)
}

fn two(x: [f64; 4]) -> Two<Lanes<2>> {
    Two(Lanes([x[0], x[1]]), Lanes([x[2], x[3]]))
}

fn from<L: LaneAccess>(x: L) -> [f64; 4] {
    core::array::from_fn(|i| x.lane(i))
}

/// Checks a unary function generic over `Real` on `Lanes<4>`, `Two<Lanes<2>>` and
/// `Two<Two<f64>>` against `f64`, bit for bit.
macro_rules! unary {
    ($name:literal, $f:ident) => {{
        for x in groups(7) {
            let want = bits(x.map(|v: f64| $f(v)));
            let lanes: Lanes<4> = $f(Lanes(x));
            assert_eq!(bits(lanes.0), want, "{} Lanes at {x:?}", $name);
            assert_eq!(bits(from($f(two(x)))), want, "{} Two at {x:?}", $name);
            let nested = Two(Two(x[0], x[1]), Two(x[2], x[3]));
            assert_eq!(bits(from($f(nested))), want, "{} Two<Two> at {x:?}", $name);
        }
    }};
}

#[test]
fn unary_operations_are_the_scalar_ones_lane_by_lane() {
    fn atan<R: Real>(x: R) -> R {
        x.atan()
    }
    fn sin<R: Real>(x: R) -> R {
        x.sin()
    }
    fn cos<R: Real>(x: R) -> R {
        x.cos()
    }
    fn sin_of_pair<R: Real>(x: R) -> R {
        x.sin_cos().0
    }
    fn cos_of_pair<R: Real>(x: R) -> R {
        x.sin_cos().1
    }
    fn tanh<R: Real>(x: R) -> R {
        x.tanh()
    }
    fn sqrt<R: Real>(x: R) -> R {
        x.abs().sqrt()
    }
    fn neg<R: Real>(x: R) -> R {
        -x
    }
    fn arith<R: Real>(x: R) -> R {
        (x * 1.5 - 0.25) / (x * x + 1.0) + R::splat(2.0) / (x + 3.0)
    }
    unary!("atan", atan);
    unary!("sin", sin);
    unary!("cos", cos);
    unary!("sin_cos.0", sin_of_pair);
    unary!("sin_cos.1", cos_of_pair);
    unary!("tanh", tanh);
    unary!("sqrt", sqrt);
    unary!("neg", neg);
    unary!("arith", arith);
}

#[test]
fn comparisons_selects_and_extrema_are_per_lane() {
    fn pick<R: Real>(x: R) -> R {
        let a = x.max(R::splat(0.1)).min(R::splat(40.0));
        let m = x.gt(R::splat(0.5)).or(x.le(R::splat(-2.0)));
        let lazy = R::choose(x.lt(R::splat(0.0)), || x.atan(), || x * 2.0);
        R::select(m, a, -a) + lazy + R::select(x.ge(R::splat(1.0)).not(), x, R::splat(0.0))
    }
    unary!("pick", pick);
    assert!(Lanes([1.0, 2.0]).gt(Lanes::splat(0.5)).all());
    assert!(!Lanes([1.0, 0.0]).gt(Lanes::splat(0.5)).all());
    assert!(Lanes([1.0, 0.0]).gt(Lanes::splat(0.5)).any());
    assert!(!Two(0.0, f64::NAN).gt(Two::splat(0.5)).any());
}

#[test]
fn lanes_are_built_and_read_in_order() {
    let t: Two<Lanes<3>> = LaneAccess::from_fn(|i| i as f64);
    assert_eq!(<Two<Lanes<3>> as LaneAccess>::LANES, 6);
    assert_eq!(
        (0..6).map(|i| t.lane(i)).collect::<Vec<_>>(),
        [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    );
    assert_eq!(
        <f64 as LaneAccess>::from_fn(|i| i as f64 + 7.0).lane(0),
        7.0
    );
}
