//! Error measures of the replays and of a model's step against its reference step, and the
//! hash of pinned results.

use std::f64::consts::TAU;

use kinetics2d_state::{PhysicsModel, Result, State, Step};

/// `|a − b| / max(1, |b|)`: relative to the reference `b`, absolute below 1.
#[must_use]
pub fn rel_err(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// The distance of two angles (rad) on the circle, in `[0, π]`.
#[must_use]
pub fn heading_err(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// A model's plain reference step (its `step_reference`, the oracle of its fast path), taking
/// what [`PhysicsModel::step`] takes.
pub type ReferenceStep<M> = fn(
    &M,
    &State,
    <M as PhysicsModel>::Action,
    Option<u32>,
) -> Result<Step<<M as PhysicsModel>::Action>>;

/// `model`'s step and its reference step `reference` from `state` under `action` over
/// `interval` ms: both succeed with the same clipped action. Returns their end states, for the
/// model's own comparison.
pub fn against_reference<M>(
    model: &M,
    reference: ReferenceStep<M>,
    state: &State,
    action: M::Action,
    interval: u32,
) -> (State, State)
where
    M: PhysicsModel,
    M::Action: PartialEq,
{
    let ours = model
        .step(state, action, Some(interval))
        .unwrap_or_else(|e| panic!("step: {e}"));
    let reference = reference(model, state, action, Some(interval))
        .unwrap_or_else(|e| panic!("reference step: {e}"));
    assert_eq!(ours.action, reference.action);
    (ours.state, reference.state)
}

/// The largest difference of the positions of `p` and the reference `q`, relative to
/// `max(|x|, |y|, 1)` of `q`.
#[must_use]
pub fn position_err(p: &State, q: &State) -> f64 {
    (p.position - q.position).abs().max_element() / q.position.abs().max_element().max(1.0)
}

/// FNV-1a (64 bit) over the little-endian bytes of the bit patterns of `columns`, column after
/// column: any change of any bit changes it.
#[must_use]
pub fn fnv1a<C: AsRef<[f64]>>(columns: &[C]) -> u64 {
    let mut h = 0xcbf2_9ce4_8422_2325_u64;
    for column in columns {
        for v in column.as_ref() {
            for b in v.to_bits().to_le_bytes() {
                h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn measures() {
        assert_eq!(rel_err(101.0, 100.0), 0.01);
        assert_eq!(rel_err(0.5, 0.25), 0.25);
        assert!((heading_err(0.1, TAU - 0.1) - 0.2).abs() < 1e-15);
        assert_eq!(heading_err(1.0, 1.0 + TAU), 0.0);
        assert!(
            (heading_err(0.0, 3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-15
        );
        // The FNV-1a offset basis for no bytes; one bit flipped changes the hash.
        assert_eq!(fnv1a::<&[f64]>(&[]), 0xcbf2_9ce4_8422_2325);
        assert_ne!(
            fnv1a(&[[1.0]]),
            fnv1a(&[[f64::from_bits(1.0f64.to_bits() ^ 1)]])
        );
        assert_ne!(fnv1a(&[[1.0, 2.0]]), fnv1a(&[[2.0, 1.0]]));
    }
}
