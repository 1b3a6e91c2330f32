//! A [`State`] as the row of a structure-of-arrays batch, and an action as its two action
//! columns.
//!
//! The batch types name their columns (`BatchStep::STATE_COLUMNS`, the names the scalar step's
//! errors use); this module maps each name to its field of [`State`], so that every harness
//! works for every model from the names alone. A model with a state column no model has yet
//! adds it to [`FIELDS`].

use kinetics2d_state::{DVec2, State, VehicleAction, VehicleLimits};

use crate::Rng;

/// The state columns the batches use, each with its field of [`State`]: position `x`, `y`,
/// `heading`, `speed`, velocity `vx`, `vy`, and the optional `yaw_rate`, `slip_angle`,
/// `omega_front`, `omega_rear`.
pub const FIELDS: [&str; 10] = [
    "x",
    "y",
    "heading",
    "speed",
    "vx",
    "vy",
    "yaw_rate",
    "slip_angle",
    "omega_front",
    "omega_rear",
];

fn known(name: &str) {
    assert!(
        FIELDS.contains(&name),
        "state column `{name}` is not in kinetics2d_testkit::columns::FIELDS: add its State field"
    );
}

/// The value of column `name` of `state`.
///
/// # Panics
/// For an unknown column, or an optional field the state does not carry.
#[must_use]
pub fn field(state: &State, name: &str) -> f64 {
    let optional =
        |v: Option<f64>| v.unwrap_or_else(|| panic!("the state has no {name}: {state:?}"));
    match name {
        "x" => state.position.x,
        "y" => state.position.y,
        "heading" => state.heading,
        "speed" => state.speed,
        "vx" => state.velocity.x,
        "vy" => state.velocity.y,
        "yaw_rate" => optional(state.yaw_rate),
        "slip_angle" => optional(state.slip_angle),
        "omega_front" => optional(state.omega_front),
        "omega_rear" => optional(state.omega_rear),
        _ => {
            known(name);
            unreachable!()
        }
    }
}

/// The row of `state` in a batch whose columns are `names`.
#[must_use]
pub fn row<const N: usize>(names: [&str; N], state: &State) -> [f64; N] {
    names.map(|name| field(state, name))
}

/// The state a batch row stands for, at frame 0: position, heading and speed from their
/// columns (0 where a batch has no such column), the velocity from `vx`, `vy` when the batch
/// has them (the speed then its norm, as [`State::with_velocity`]), otherwise along the
/// heading, and the optional fields set exactly when the batch has their column.
#[must_use]
pub fn state<const N: usize>(names: [&str; N], row: &[f64; N]) -> State {
    for name in names {
        known(name);
    }
    let get = |name: &str| names.iter().position(|&n| n == name).map(|k| row[k]);
    let at = |name: &str| get(name).unwrap_or(0.0);
    let mut s = State::new(0, at("x"), at("y"), at("heading"), at("speed"));
    if let (Some(vx), Some(vy)) = (get("vx"), get("vy")) {
        s = s.with_velocity(DVec2::new(vx, vy));
    }
    s.yaw_rate = get("yaw_rate");
    s.slip_angle = get("slip_angle");
    s.omega_front = get("omega_front");
    s.omega_rear = get("omega_rear");
    s
}

/// The columns of `rows`: column `k` holds every row's `k`-th value.
#[must_use]
pub fn transpose<const N: usize>(rows: &[[f64; N]]) -> [Vec<f64>; N] {
    core::array::from_fn(|k| rows.iter().map(|r| r[k]).collect())
}

/// A model's action as the two action columns of a batch, and drawn at random for the
/// verification harness.
pub trait ActionRow: Copy {
    /// The two column values.
    fn row(&self) -> [f64; 2];

    /// A random action over `limits`, reaching half a range beyond them on both sides (so that
    /// the model's clipping is exercised), and exactly zero one time in eight.
    fn random(limits: &VehicleLimits, rng: &mut Rng) -> Self;
}

/// `[accel, steer]`.
impl ActionRow for VehicleAction {
    fn row(&self) -> [f64; 2] {
        [self.accel, self.steer]
    }

    fn random(limits: &VehicleLimits, rng: &mut Rng) -> Self {
        let mut beyond = |bounds: Option<kinetics2d_state::Bounds>, unbounded: f64| {
            if rng.below(8) == 0 {
                return 0.0;
            }
            let (lo, hi) = bounds.map_or((-unbounded, unbounded), |b| (b.min(), b.max()));
            let half = 0.5 * (hi - lo);
            rng.uniform(lo - half, hi + half)
        };
        let accel = beyond(limits.accel, 15.0);
        let steer = beyond(limits.steer, 1.6);
        Self::new(accel, steer)
    }
}

/// `[ax, ay]`.
impl ActionRow for DVec2 {
    fn row(&self) -> [f64; 2] {
        [self.x, self.y]
    }

    fn random(limits: &VehicleLimits, rng: &mut Rng) -> Self {
        if rng.below(8) == 0 {
            return Self::ZERO;
        }
        let top = limits.accel.map_or(6.0, |b| 1.5 * b.max());
        let norm = rng.uniform(0.0, top);
        let direction = rng.uniform(-std::f64::consts::PI, std::f64::consts::PI);
        Self::new(norm * direction.cos(), norm * direction.sin())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_round_trip() {
        let names = ["x", "y", "heading", "speed", "yaw_rate", "slip_angle"];
        let s = State::new(0, 1.0, -2.0, 0.5, 3.0)
            .with_yaw_rate(0.1)
            .with_slip_angle(-0.02);
        let r = row(names, &s);
        assert_eq!(r, [1.0, -2.0, 0.5, 3.0, 0.1, -0.02]);
        assert_eq!(state(names, &r), s);
        let point = ["x", "y", "vx", "vy", "heading"];
        let p = state(point, &[1.0, 2.0, 3.0, 4.0, 0.25]);
        assert_eq!((p.speed, p.heading, p.yaw_rate), (5.0, 0.25, None));
        assert_eq!(row(point, &p), [1.0, 2.0, 3.0, 4.0, 0.25]);
        assert_eq!(
            transpose(&[[1.0, 2.0], [3.0, 4.0]]),
            [vec![1.0, 3.0], vec![2.0, 4.0]]
        );
    }

    #[test]
    #[should_panic(expected = "not in kinetics2d_testkit::columns::FIELDS")]
    fn unknown_column_is_named() {
        let _ = state(["x", "trailer_angle"], &[0.0, 0.0]);
    }
}
