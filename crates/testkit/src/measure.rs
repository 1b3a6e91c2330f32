//! Error measures of the replays and the hash of pinned results.

use std::f64::consts::TAU;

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
