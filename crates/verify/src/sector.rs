//! Annular sectors: the velocities within a speed and a direction noise of a recorded velocity.
//!
//! A recorded velocity `v` with speed noise `δv` and direction noise `δφ` stands for every true
//! velocity `r (cos θ, sin θ)` with `|r − |v|| ≤ δv`, `r ≥ 0` and `θ` within `δφ` of the
//! direction of `v`: an annular sector. The point mass's checks need the distances between such
//! sets and points, computed exactly here (closest points on arcs or on the radial edges).

use core::f64::consts::{FRAC_PI_2, PI, TAU};

use kinetics2d_state::{Bounds, DVec2};

/// The angle `a` folded onto `[0, π]` (the unsigned angular distance to 0).
#[must_use]
#[inline]
pub fn fold_angle(a: f64) -> f64 {
    let d = a.rem_euclid(TAU);
    if d > PI { TAU - d } else { d }
}

/// The velocities `r (cos θ, sin θ)` with `r ∈ [r_lo, r_hi]` and `θ` within `half` of `dir`
/// (`half ≥ π`: every direction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sector {
    /// Smallest speed, m/s (≥ 0).
    pub r_lo: f64,
    /// Largest speed, m/s.
    pub r_hi: f64,
    /// Direction of the bisector, rad.
    pub dir: f64,
    /// Half the opening angle, rad (≥ π: the whole annulus).
    pub half: f64,
}

impl Sector {
    /// The sector around `velocity` (its direction, or `heading` when it is zero) with speed
    /// noise `speed_noise` and direction noise `dir_noise`, intersected with the speed range
    /// `range` (the true speed is a model speed). `None` when no speed of the range is within
    /// the noise.
    #[must_use]
    pub fn around(
        velocity: DVec2,
        heading: f64,
        speed_noise: f64,
        dir_noise: f64,
        range: Option<Bounds>,
    ) -> Option<Self> {
        let speed = velocity.length();
        let dir = if speed > 0.0 {
            velocity.y.atan2(velocity.x)
        } else {
            heading
        };
        let (mut r_lo, mut r_hi) = ((speed - speed_noise).max(0.0), speed + speed_noise);
        if let Some(r) = range {
            r_lo = r_lo.max(r.min());
            r_hi = r_hi.min(r.max());
        }
        (r_lo <= r_hi).then_some(Self {
            r_lo,
            r_hi,
            dir,
            half: dir_noise,
        })
    }

    /// Whether every direction is in the sector.
    #[must_use]
    #[inline]
    pub fn is_annulus(&self) -> bool {
        self.half >= PI
    }

    /// The point of the bisector at speed `r`.
    #[must_use]
    pub fn on_bisector(&self, r: f64) -> DVec2 {
        DVec2::new(r * self.dir.cos(), r * self.dir.sin())
    }

    /// The Euclidean distance from `p` to the sector (0 inside).
    #[must_use]
    pub fn distance_to_point(&self, p: DVec2) -> f64 {
        let rho = p.length();
        let off = if rho > 0.0 {
            fold_angle(p.y.atan2(p.x) - self.dir)
        } else {
            0.0
        };
        if self.is_annulus() || off <= self.half {
            return (self.r_lo - rho).max(rho - self.r_hi).max(0.0);
        }
        // Outside the opening: the closest point is on the nearer radial edge.
        segment_on_ray_distance(rho, off - self.half, self.r_lo, self.r_hi)
    }

    /// The smallest distance between a point of `self` and a point of `other`.
    #[must_use]
    pub fn distance_to(&self, other: &Self) -> f64 {
        let radial = (other.r_lo - self.r_hi)
            .max(self.r_lo - other.r_hi)
            .max(0.0);
        if self.is_annulus() || other.is_annulus() {
            return radial;
        }
        let gap = fold_angle(other.dir - self.dir) - self.half - other.half;
        if gap <= 0.0 {
            return radial;
        }
        // The nearest radial edges are rays `gap` apart: the distance between a segment on each.
        [
            segment_on_ray_distance(other.r_lo, gap, self.r_lo, self.r_hi),
            segment_on_ray_distance(other.r_hi, gap, self.r_lo, self.r_hi),
            segment_on_ray_distance(self.r_lo, gap, other.r_lo, other.r_hi),
            segment_on_ray_distance(self.r_hi, gap, other.r_lo, other.r_hi),
        ]
        .into_iter()
        .fold(f64::INFINITY, f64::min)
    }

    /// The largest distance from the bisector point at speed `r` (inside the sector's speeds)
    /// to a point of the sector: at one of its corners (the distance from a point of the
    /// bisector grows with the angle off it and with the distance in speed).
    #[must_use]
    pub fn farthest_from_bisector(&self, r: f64) -> f64 {
        let half = self.half.min(PI);
        let c = half.cos();
        let d = |q: f64| (r * r + q * q - 2.0 * r * q * c).max(0.0).sqrt();
        d(self.r_lo).max(d(self.r_hi))
    }

    /// The radius of the largest disc around the bisector point at speed `r` that lies inside
    /// the sector.
    #[must_use]
    pub fn inscribed_radius(&self, r: f64) -> f64 {
        let radial = (r - self.r_lo).min(self.r_hi - r).max(0.0);
        if self.is_annulus() {
            return radial;
        }
        let edge = if self.half < FRAC_PI_2 {
            r * self.half.sin()
        } else {
            r
        };
        radial.min(edge)
    }
}

/// The distance from the point at radius `rho` on a ray to the segment `[lo, hi]` of a ray
/// `angle` (≥ 0) away from it.
#[must_use]
fn segment_on_ray_distance(rho: f64, angle: f64, lo: f64, hi: f64) -> f64 {
    let c = angle.cos();
    let t = (rho * c).clamp(lo, hi);
    (rho * rho + t * t - 2.0 * rho * t * c).max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sector(r_lo: f64, r_hi: f64, dir: f64, half: f64) -> Sector {
        Sector {
            r_lo,
            r_hi,
            dir,
            half,
        }
    }

    /// Dense sampling of a sector's points.
    fn points(s: &Sector) -> Vec<DVec2> {
        let n = 30;
        let mut out = Vec::new();
        let half = s.half.min(PI);
        for i in 0..=n {
            for j in 0..=n {
                let r = s.r_lo + (s.r_hi - s.r_lo) * f64::from(i) / f64::from(n);
                let a = s.dir - half + 2.0 * half * f64::from(j) / f64::from(n);
                out.push(DVec2::new(r * a.cos(), r * a.sin()));
            }
        }
        out
    }

    /// The largest gap between neighbouring sample points of [`points`].
    fn spacing(s: &Sector) -> f64 {
        (s.r_hi * 2.0 * s.half.min(PI) + (s.r_hi - s.r_lo)) / 30.0
    }

    #[test]
    fn point_distance_matches_sampling() {
        let cases = [
            sector(1.0, 2.0, 0.3, 0.2),
            sector(0.0, 0.5, -2.0, 1.0),
            sector(3.0, 3.5, 3.0, 2.5),
            sector(1.0, 1.2, 0.0, 4.0),
        ];
        for s in cases {
            let pts = points(&s);
            for k in 0..200 {
                let a = f64::from(k) * 0.731;
                let r = 0.1 + f64::from(k % 17) * 0.25;
                let p = DVec2::new(r * a.cos(), r * a.sin());
                let exact = s.distance_to_point(p);
                let sampled = pts
                    .iter()
                    .map(|q| (*q - p).length())
                    .fold(f64::INFINITY, f64::min);
                assert!(exact <= sampled + 1e-12, "{s:?} {p} {exact} {sampled}");
                assert!(sampled - exact < spacing(&s), "{s:?} {p} {exact} {sampled}");
            }
        }
    }

    #[test]
    fn sector_distance_matches_sampling() {
        let a = sector(1.0, 1.5, 0.0, 0.1);
        for k in 0..60 {
            let dir = f64::from(k) * 0.11;
            let b = sector(0.5 + f64::from(k % 5) * 0.3, 2.0, dir, 0.05);
            let exact = a.distance_to(&b);
            let pa = points(&a);
            let pb = points(&b);
            let sampled = pa
                .iter()
                .flat_map(|p| pb.iter().map(move |q| (*q - *p).length()))
                .fold(f64::INFINITY, f64::min);
            assert!(exact <= sampled + 1e-12, "{b:?} {exact} {sampled}");
            assert!(
                sampled - exact < spacing(&a) + spacing(&b),
                "{b:?} {exact} {sampled}"
            );
        }
    }

    #[test]
    fn farthest_and_inscribed() {
        let s = sector(0.9, 1.1, 0.4, 0.05);
        let c = s.on_bisector(1.0);
        let far = points(&s)
            .iter()
            .map(|q| (*q - c).length())
            .fold(0.0, f64::max);
        assert!((s.farthest_from_bisector(1.0) - far).abs() < 1e-9);
        let ins = s.inscribed_radius(1.0);
        assert!((ins - 0.05f64.sin()).abs() < 1e-12);
        assert!(s.distance_to_point(c + DVec2::new(0.0, 0.999 * ins).rotate(DVec2::X)) == 0.0);
    }

    #[test]
    fn around_intersects_the_range() {
        let r = Bounds::new("r", 0.0, 3.0).ok();
        let s = Sector::around(DVec2::new(3.2, 0.0), 0.0, 0.5, 0.1, r).unwrap();
        assert_eq!((s.r_lo, s.r_hi), (2.7, 3.0));
        assert!(Sector::around(DVec2::new(3.6, 0.0), 0.0, 0.5, 0.1, r).is_none());
        let still = Sector::around(DVec2::ZERO, 1.0, 0.2, 0.1, None).unwrap();
        assert_eq!((still.r_lo, still.dir), (0.0, 1.0));
    }
}
