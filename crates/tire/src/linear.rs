//! A linear tire: forces proportional to the slip, the slip angle and the load.

use kinetics2d_state::{Result, check_finite, check_non_negative};

use crate::{SlipResponse, TireForces, TireModel};

/// The simple alternative to the Magic Formula: `F_x = −c_x F_z s`, `F_y = −c_y F_z α`, with no
/// saturation and no camber effect (a load that is not positive gives no force).
///
/// `Default` takes the slopes of [`crate::MagicFormula`] with `CommonRoad`'s parameters at zero
/// slip (`c_x = p_kx1 = 22.303`, `c_y = −p_ky1 = 21.92` 1/rad), so that both tires agree for
/// small slips. This is the tire behind `CommonRoad`'s single-track model ST (its
/// `μ C_S = 21.92`).
///
/// ```
/// use kinetics2d_tire::{LinearTire, TireModel};
/// let f = LinearTire::default().forces(-0.01, 0.02, 0.0, 1000.0);
/// assert!((f.fx - 223.03).abs() < 1e-9);
/// assert!((f.fy + 438.4).abs() < 1e-9);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(default, deny_unknown_fields))]
pub struct LinearTire {
    /// Longitudinal slip stiffness per unit load, N per N per unit slip; default 22.303.
    pub c_x: f64,
    /// Cornering stiffness per unit load, N per N per rad; default 21.92.
    pub c_y: f64,
}

impl Default for LinearTire {
    fn default() -> Self {
        Self {
            c_x: 22.303,
            c_y: 21.92,
        }
    }
}

impl LinearTire {
    /// A linear tire with the given stiffnesses per unit load (`c_x` per unit slip, `c_y` per
    /// rad), validated.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] or [`kinetics2d_state::Error::Negative`] naming
    /// `tire.c_x` or `tire.c_y`.
    pub fn new(c_x: f64, c_y: f64) -> Result<Self> {
        let tire = Self { c_x, c_y };
        tire.validate()?;
        Ok(tire)
    }

    /// Checks that both stiffnesses are finite and not negative.
    ///
    /// # Errors
    /// As [`LinearTire::new`].
    pub fn validate(&self) -> Result<()> {
        check_finite("tire.c_x", self.c_x)?;
        check_finite("tire.c_y", self.c_y)?;
        check_non_negative("tire.c_x", self.c_x)?;
        check_non_negative("tire.c_y", self.c_y)?;
        Ok(())
    }
}

impl TireModel for LinearTire {
    fn validate(&self) -> Result<()> {
        LinearTire::validate(self)
    }

    #[inline]
    fn forces(&self, slip: f64, slip_angle: f64, _camber: f64, load: f64) -> TireForces {
        if load <= 0.0 {
            return TireForces::default();
        }
        TireForces {
            fx: -self.c_x * load * slip,
            fy: -self.c_y * load * slip_angle,
        }
    }

    /// The exact slopes: `∂F_x/∂s = −c_x F_z`, `∂F_y/∂s = 0`.
    #[inline]
    fn slip_response(&self, slip: f64, slip_angle: f64, camber: f64, load: f64) -> SlipResponse {
        let slope = if load <= 0.0 { 0.0 } else { -self.c_x * load };
        SlipResponse {
            forces: self.forces(slip, slip_angle, camber, load),
            slip_slopes: TireForces { fx: slope, fy: 0.0 },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::MagicFormula;

    #[test]
    fn agrees_with_the_magic_formula_for_small_slip() {
        let linear = LinearTire::default();
        let pacejka = MagicFormula::default();
        let load = 4000.0;
        // Slopes around the origin (the Magic Formula has small shifts, so take differences).
        let h = 1e-4;
        let dfy = (pacejka.forces(0.0, h, 0.0, load).fy - pacejka.forces(0.0, -h, 0.0, load).fy)
            / (2.0 * h);
        let dfx = (pacejka.forces(h, 0.0, 0.0, load).fx - pacejka.forces(-h, 0.0, 0.0, load).fx)
            / (2.0 * h);
        let lfy = linear.forces(0.0, 1.0, 0.0, load).fy;
        let lfx = linear.forces(1.0, 0.0, 0.0, load).fx;
        assert!((dfy / lfy - 1.0).abs() < 0.02, "{dfy} vs {lfy}");
        assert!((dfx / lfx - 1.0).abs() < 0.05, "{dfx} vs {lfx}");
    }

    #[test]
    fn validation_and_zero_load() {
        assert!(LinearTire::new(-1.0, 1.0).is_err());
        assert!(LinearTire::new(1.0, f64::NAN).is_err());
        let t = LinearTire::new(10.0, 5.0).unwrap();
        assert_eq!(t.forces(0.1, 0.1, 0.0, 0.0), TireForces::default());
        let r = t.slip_response(0.1, 0.0, 0.0, 100.0);
        assert_eq!((r.forces.fx, r.slip_slopes.fx), (-100.0, -1000.0));
    }
}
