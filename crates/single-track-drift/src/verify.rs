//! Sound outer bounds of one drift-model transition, bounded by the tire's friction limit.
//!
//! With `μ̂ = 1.5 ×` (the tire's largest force per unit load over a grid of slips, slip angles
//! and loads, sampled at construction) `+ 0.1`:
//! - **speed**: the end speed lies in `speed_range`;
//! - **accel**: the dynamic part's `v̇` is a sum of tire forces over `m`, at most
//!   `μ̂ (F_zf + F_zr)/m = μ̂ g` in magnitude (load transfer moves load between the axles, the sum
//!   stays `m g`); the kinematic part's `v̇` is the command `a`; the blend is a convex
//!   combination. So `|v̇| ≤ A = a_max + μ̂ g` with `a_max` the largest `|a|` of `accel_range`
//!   (without a range, the applied `|accel|` the model records in the new state), and
//!   `|v₁ − clamp(v₀)| ≤ A T` (clipping onto the range is a contraction);
//! - **displacement**: `|Δp| ≤ V T`, `V = max(|v₀|, |v₁|) + A T`, capped by the speed range's
//!   largest `|v|` plus `A h` (an RK4 stage inside a sub-step `h` may exceed the range by that);
//! - **heading** (with a steering range inside ±π/2; beyond, `tan δ` is unbounded and no
//!   heading bound is checked): `|Δφ| ≤ (max(|φ̇₀|, V tan δ_max / L) + B T) T`,
//!   `B = μ̂ m g (2 lf + lr)/I_z + a_max tan δ_max / L`: the yaw acceleration of the dynamic
//!   part is at most the largest tire moment over `I_z`, the kinematic part's yaw rate is
//!   `v tan δ / L`-bounded (`φ̇₀` the recorded yaw rate, the kinematic value when missing).
//!
//! A pass is [`kinetics2d_verify::Decision::OuterBounds`]: not proven feasible, only not proven
//! impossible.

use core::f64::consts::FRAC_PI_2;

use kinetics2d_integrate::normalize_delta_t;
use kinetics2d_state::{G, Result, State, VehicleAction};
use kinetics2d_tire::TireModel;
use kinetics2d_verify::{
    Check, Noise, Transition, Verifier, Violation, bound_violation, displacement_violation,
    heading_violation,
};

use crate::SingleTrackDrift;

/// Relative widening of the travel and heading bounds (rounding of the integrated values).
const RELATIVE_SLACK: f64 = 1e-9;

impl<T: TireModel + Copy> SingleTrackDrift<T> {
    /// The verdict on `last_state → state` over `interval` ms (by default the frame difference):
    /// the violated outer bounds; [`kinetics2d_verify::Decision::OuterBounds`] on a pass.
    ///
    /// # Errors
    /// [`kinetics2d_state::Error::NonFinite`] for a non-finite state,
    /// [`kinetics2d_state::Error::InvalidMilliseconds`] when the interval is not at least 1 ms
    /// (frames that do not increase).
    pub fn check_transition(
        &self,
        state: &State,
        last_state: &State,
        interval: Option<u32>,
    ) -> Result<Transition<VehicleAction>> {
        let interval = kinetics2d_verify::transition_interval(state, last_state, interval)?;
        Verifier::check_transition(self, state, last_state, interval)
    }

    /// The friction bound `μ̂` (dimensionless) of the verification: 1.5 × the tire's largest
    /// sampled force per unit load, plus 0.1.
    #[must_use]
    pub fn friction_bound(&self) -> f64 {
        1.5 * self.force_ratio + 0.1
    }
}

impl<T: TireModel + Copy> Verifier for SingleTrackDrift<T> {
    type Action = VehicleAction;

    fn check_bounds_with(
        &self,
        state: &State,
        last: &State,
        interval: u32,
        noise: &Noise,
        out: &mut Vec<Violation>,
    ) -> Result<()> {
        noise.validate()?;
        let tol = self.tolerance();
        let t = f64::from(interval) / 1000.0;
        let c = &self.consts;
        if let Some(r) = self.speed_range() {
            out.extend(bound_violation(
                Check::Speed,
                state.speed,
                r.min(),
                r.max(),
                tol.speed,
            ));
        }
        let mu = self.friction_bound();
        let a_cmd = self
            .accel_range()
            .map_or(state.accel.abs(), |r| r.min().abs().max(r.max().abs()));
        let a_max = a_cmd + mu * G;
        let v0 = self
            .speed_range()
            .map_or(last.speed, |r| r.clamp(last.speed));
        out.extend(bound_violation(
            Check::Accel,
            (state.speed - v0) / t,
            -a_max,
            a_max,
            (tol.speed + kinetics2d_verify::ROUNDING * (1.0 + v0.abs())) / t + tol.accel,
        ));
        let reach = last.speed.abs().max(state.speed.abs()) + a_max * t;
        // The speed range caps the speed after every sub-step, but an RK4 stage inside a
        // sub-step of h may run up to A h beyond it (found by the no-false-rejection test).
        let h =
            f64::from(normalize_delta_t(self.params().delta_t, interval).min(interval)) / 1000.0;
        let v_max = match self.speed_range() {
            Some(r) => reach.min(r.min().abs().max(r.max().abs()) + a_max * h),
            None => reach,
        };
        let substeps = interval.saturating_mul(64);
        out.extend(displacement_violation(
            last.position,
            state.position,
            v_max * t * (1.0 + RELATIVE_SLACK),
            substeps,
            tol.position,
        ));
        // Beyond ±π/2 a steering range holds angles of any |tan δ| (the kinematic part's ψ̈
        // grows with it): no heading bound then.
        let steer_max = self
            .steer_range()
            .map(|r| r.min().abs().max(r.max().abs()))
            .filter(|&d| d < FRAC_PI_2);
        if let Some(steer_max) = steer_max {
            let tan_max = steer_max.tan();
            let yaw_kin = v_max * tan_max / c.l;
            let yaw0 = last.yaw_rate.map_or(yaw_kin, f64::abs);
            let yaw_acc = mu * c.m * G * (2.0 * c.lf + c.lr) / c.i_z + a_cmd * tan_max / c.l;
            let yaw_max = (yaw0 + yaw_acc * t).max(yaw_kin);
            out.extend(heading_violation(
                last.heading,
                state.heading,
                yaw_max * t * (1.0 + RELATIVE_SLACK),
                substeps,
                tol.heading,
            ));
        }
        Ok(())
    }
}
