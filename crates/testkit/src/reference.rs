//! The reference files copied into each crate's `tests/data`, read as typed values.
//!
//! - tactics2d scenarios (`tactics2d-0.1.9/*.json`, `tactics2d-master/*.json`: constructor
//!   arguments, class attributes, an initial state and the recorded steps), their
//!   `manifest.json` (stability flags) and the one-sub-step grids (`single_substep_grid.json`);
//! - `CommonRoad` 3.0.2 vehicle parameters (`commonroad_params_vehicles.json`), and a
//!   model's presets checked against them ([`assert_commonroad_preset`]).
//!
//! The numbers are the reference files' own (written with Python's round-trip repr). Every
//! loader panics naming the file when it is missing or malformed. Fields a model's files do
//! not have are `None` (the kinematic scenarios have no mass, yaw rate or slip angle).

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use kinetics2d_state::{PhysicsModel, RangeSpec, State, VehicleAction};
use serde::Deserialize;
use serde::de::DeserializeOwned;

use crate::measure::{heading_err, rel_err};

/// The calling crate's `tests/data` folder (`data!()`), or a path in it
/// (`data!("tactics2d-0.1.9/reverse.json")`).
#[macro_export]
macro_rules! data {
    () => {
        ::std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data"))
    };
    ($relative:expr) => {
        ::std::path::PathBuf::from(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/data/",
            $relative
        ))
    };
}

/// A JSON file as `T`.
pub fn read_json<T: DeserializeOwned>(path: impl AsRef<Path>) -> T {
    let path = path.as_ref();
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The `.json` files of `folder`, in name order.
#[must_use]
pub fn json_files(folder: impl AsRef<Path>) -> Vec<PathBuf> {
    let folder = folder.as_ref();
    let mut files: Vec<PathBuf> = std::fs::read_dir(folder)
        .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
        .map(|entry| entry.unwrap_or_else(|e| panic!("{e}")).path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    files
}

/// The file name of `path` without its extension, for messages (`brake_to_stop`).
#[must_use]
pub fn name(path: &Path) -> String {
    path.file_stem().map_or_else(
        || path.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// A reference range: `None` is no constraint.
#[must_use]
pub fn range(r: Option<[f64; 2]>) -> RangeSpec {
    r.map_or(RangeSpec::Unbounded, |[lo, hi]| RangeSpec::Pair(lo, hi))
}

/// The constructor arguments of a reference scenario.
#[derive(Debug, Clone, Deserialize)]
pub struct Kwargs {
    /// Front axle to centre of gravity, m.
    pub lf: f64,
    /// Rear axle to centre of gravity, m.
    pub lr: f64,
    /// Mass, kg (dynamic models).
    pub mass: Option<f64>,
    /// Height of the centre of gravity, m (dynamic models).
    pub mass_height: Option<f64>,
    /// Steering range, rad.
    pub steer_range: Option<[f64; 2]>,
    /// Speed range, m/s.
    pub speed_range: Option<[f64; 2]>,
    /// Acceleration range, m/s².
    pub accel_range: Option<[f64; 2]>,
    /// Default step interval, ms.
    pub interval: u32,
    /// Sub-step, ms (`None`: tactics2d's default).
    pub delta_t: Option<i64>,
    /// tactics2d 0.1.9's grip limit of the kinematic model (`None`: no cap).
    #[serde(default)]
    pub mu: Option<f64>,
    /// tactics2d 0.1.9's friction ellipse of the dynamic model.
    #[serde(default)]
    pub friction_ellipse: bool,
}

impl Kwargs {
    /// The steering, speed and acceleration ranges, in that order.
    #[must_use]
    pub fn ranges(&self) -> [RangeSpec; 3] {
        [self.steer_range, self.speed_range, self.accel_range].map(range)
    }

    /// Whether a reference speed after a step sits on an end of the speed range (then
    /// tactics2d clipped it inside that step).
    #[must_use]
    pub fn clipped(&self, speed: f64) -> bool {
        self.speed_range
            .is_some_and(|[lo, hi]| speed <= lo || speed >= hi)
    }

    /// The mass, kg, of a dynamic model's scenario.
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass.expect("a dynamic model's scenario has a mass")
    }

    /// The height of the centre of gravity, m, of a dynamic model's scenario.
    #[must_use]
    pub fn mass_height(&self) -> f64 {
        self.mass_height
            .expect("a dynamic model's scenario has a mass_height")
    }
}

/// The class attributes of the reference model (the defaults tactics2d applied).
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Attributes {
    /// Friction coefficient.
    pub mu: f64,
    /// Yaw inertia, kg m².
    #[serde(rename = "I_z")]
    pub i_z: f64,
    /// Front cornering stiffness coefficient, 1/rad.
    pub cf: f64,
    /// Rear cornering stiffness coefficient, 1/rad.
    pub cr: f64,
}

/// The dynamic model's class attributes where a file's `model_attributes` are those (the
/// kinematic files record other attributes there).
fn dynamic_attributes<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Option<Attributes>, D::Error> {
    let value = serde_json::Value::deserialize(deserializer)?;
    Ok(serde_json::from_value(value).ok())
}

/// A reference state.
#[derive(Debug, Clone, Deserialize)]
pub struct RefState {
    /// Frame, ms.
    pub frame: i64,
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// Heading, rad.
    pub heading: f64,
    /// Speed, m/s.
    pub speed: f64,
    /// Yaw rate, rad/s (dynamic models).
    pub yaw_rate: Option<f64>,
    /// Slip angle, rad (dynamic models).
    pub slip_angle: Option<f64>,
}

impl RefState {
    /// As a kinetics2d state, carrying the yaw rate and slip angle where the reference has
    /// them.
    #[must_use]
    pub fn to_state(&self) -> State {
        let mut s = State::new(self.frame, self.x, self.y, self.heading, self.speed);
        s.yaw_rate = self.yaw_rate;
        s.slip_angle = self.slip_angle;
        s
    }

    /// The reference of a kinetics2d state (its yaw rate and slip angle included).
    #[must_use]
    pub fn of(s: &State) -> Self {
        Self {
            frame: s.frame,
            x: s.x(),
            y: s.y(),
            heading: s.heading,
            speed: s.speed,
            yaw_rate: s.yaw_rate,
            slip_angle: s.slip_angle,
        }
    }
}

/// One recorded step.
#[derive(Debug, Clone, Deserialize)]
pub struct RefStep {
    /// The commanded `[accel, steer]`.
    pub action: [f64; 2],
    /// The step's interval, ms.
    pub interval: u32,
    /// The acceleration tactics2d applied (after clipping), m/s².
    pub applied_accel: f64,
    /// The steering angle tactics2d applied (after clipping), rad.
    pub applied_delta: f64,
    /// The state after the step.
    pub state: RefState,
}

impl RefStep {
    /// The commanded action.
    #[must_use]
    pub fn action(&self) -> VehicleAction {
        VehicleAction::new(self.action[0], self.action[1])
    }

    /// The action tactics2d applied.
    #[must_use]
    pub fn applied(&self) -> VehicleAction {
        VehicleAction::new(self.applied_accel, self.applied_delta)
    }
}

/// A reference scenario file.
#[derive(Debug, Clone, Deserialize)]
pub struct Scenario {
    /// The constructor arguments.
    pub constructor_kwargs: Kwargs,
    /// The class attributes (dynamic models; `None` where they are not the dynamic model's).
    #[serde(default, deserialize_with = "dynamic_attributes")]
    pub model_attributes: Option<Attributes>,
    /// The state before the first step.
    pub initial_state: RefState,
    /// The recorded steps.
    pub steps: Vec<RefStep>,
}

impl Scenario {
    /// The class attributes of a dynamic model's scenario.
    #[must_use]
    pub fn attributes(&self) -> Attributes {
        self.model_attributes
            .expect("a dynamic model's scenario has model_attributes")
    }
}

/// The scenario file at `path`.
#[must_use]
pub fn scenario(path: impl AsRef<Path>) -> Scenario {
    read_json(path)
}

/// The manifest's figures for one scenario file.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Flags {
    /// Whether tactics2d's run blew up (yaw rates far beyond physics).
    pub numerically_unstable: bool,
    /// The largest |yaw rate| in tactics2d's states, rad/s.
    pub max_abs_yaw_rate: f64,
    /// The largest heading change of one step in tactics2d's states, rad.
    pub max_heading_jump_per_step: f64,
}

/// The flags of the scenario file at `path`, from the `manifest.json` beside it.
#[must_use]
pub fn flags(path: impl AsRef<Path>) -> Flags {
    let path = path.as_ref();
    let manifest: PathBuf = path.with_file_name("manifest.json");
    let mut all: HashMap<String, Flags> = read_json(&manifest);
    let key = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    all.remove(&key)
        .unwrap_or_else(|| panic!("{}: no entry {key}", manifest.display()))
}

/// One case of a one-sub-step grid.
#[derive(Debug, Clone, Deserialize)]
pub struct GridCase {
    /// The step's interval, ms.
    pub interval: u32,
    /// The state before the step.
    pub initial_state: RefState,
    /// The commanded `[accel, steer]`.
    pub action: [f64; 2],
    /// The state after the step.
    pub state: RefState,
}

/// A one-sub-step grid (`single_substep_grid.json`): random states, one step each.
#[derive(Debug, Clone, Deserialize)]
pub struct Grid {
    /// The constructor arguments.
    pub constructor_kwargs: Kwargs,
    /// The class attributes (dynamic models; `None` where they are not the dynamic model's).
    #[serde(default, deserialize_with = "dynamic_attributes")]
    pub model_attributes: Option<Attributes>,
    /// The cases.
    pub cases: Vec<GridCase>,
}

/// The largest error of `ours` against `reference` (asserting the same frame): [`rel_err`] on
/// x, y, speed, and on the yaw rate and slip angle where the reference has them (then ours
/// must have them too), [`heading_err`] on the heading.
#[must_use]
pub fn state_error(ours: &State, reference: &RefState) -> f64 {
    assert_eq!(ours.frame, reference.frame, "frame");
    let carried = |name: &str, ours: Option<f64>, theirs: Option<f64>| {
        theirs.map_or(0.0, |t| {
            rel_err(ours.unwrap_or_else(|| panic!("no {name} in {ours:?}")), t)
        })
    };
    rel_err(ours.x(), reference.x)
        .max(rel_err(ours.y(), reference.y))
        .max(heading_err(ours.heading, reference.heading))
        .max(rel_err(ours.speed, reference.speed))
        .max(carried("yaw_rate", ours.yaw_rate, reference.yaw_rate))
        .max(carried("slip_angle", ours.slip_angle, reference.slip_angle))
}

/// A steering or speed bound of a `CommonRoad` vehicle.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Steering {
    /// Smallest steering angle, rad.
    pub min: f64,
    /// Largest steering angle, rad.
    pub max: f64,
}

/// The longitudinal limits of a `CommonRoad` vehicle.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Longitudinal {
    /// Smallest speed, m/s.
    pub v_min: f64,
    /// Largest speed, m/s.
    pub v_max: f64,
    /// Largest acceleration, m/s².
    pub a_max: f64,
}

/// A `CommonRoad` vehicle's parameters (`params`), as `parameters_vehicle<id>` gives them.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct VehicleParams {
    /// Front axle to centre of gravity, m.
    pub a: f64,
    /// Rear axle to centre of gravity, m.
    pub b: f64,
    /// Mass, kg.
    pub m: f64,
    /// Yaw inertia, kg m².
    #[serde(rename = "I_z")]
    pub i_z: f64,
    /// Height of the centre of gravity, m.
    pub h_s: f64,
    /// Steering limits.
    pub steering: Steering,
    /// Longitudinal limits.
    pub longitudinal: Longitudinal,
}

/// What the extraction derived from a vehicle's tire parameters for the ST model.
#[derive(Debug, Clone, Copy, Deserialize)]
pub struct Derived {
    /// The ST friction coefficient, `p_dy1`.
    #[serde(rename = "mu_ST=p_dy1")]
    pub mu: f64,
    /// The ST cornering stiffness coefficient, `−p_ky1 / p_dy1`, 1/rad.
    #[serde(rename = "C_S_ST=-p_ky1/p_dy1")]
    pub c_s: f64,
}

/// One vehicle of `commonroad_params_vehicles.json`.
#[derive(Debug, Clone, Deserialize)]
pub struct Vehicle {
    /// The vehicle's name.
    pub name: String,
    /// Its parameters.
    pub params: VehicleParams,
    /// The ST model's derived values.
    pub derived: Derived,
}

impl Vehicle {
    /// The ranges the presets take from the vehicle: steering `[min, max]`, speed
    /// `[v_min, v_max]`, acceleration `[−a_max, a_max]`.
    #[must_use]
    pub fn ranges(&self) -> [RangeSpec; 3] {
        let (s, l) = (self.params.steering, self.params.longitudinal);
        [
            RangeSpec::Pair(s.min, s.max),
            RangeSpec::Pair(l.v_min, l.v_max),
            RangeSpec::Pair(-l.a_max, l.a_max),
        ]
    }
}

/// Vehicle `id` (1 to 3) of the `CommonRoad` parameter file at `path`.
#[must_use]
pub fn commonroad_vehicle(path: impl AsRef<Path>, id: u8) -> Vehicle {
    let path = path.as_ref();
    let mut all: HashMap<String, Vehicle> = read_json(path);
    all.remove(&id.to_string())
        .unwrap_or_else(|| panic!("{}: no vehicle {id}", path.display()))
}

/// Vehicle `id` (1 to 3) of the `CommonRoad` parameter file at `path` and the model's preset
/// `preset(id)`: the preset's ranges (as `ranges` reads them) are the vehicle's, it builds with
/// the strict rule, and there is no preset 0 or 4. Returns both for the model's own checks.
pub fn assert_commonroad_preset<M>(
    path: impl AsRef<Path>,
    id: u8,
    preset: impl Fn(u8) -> Option<M::Params>,
    ranges: impl Fn(&M::Params) -> [RangeSpec; 3],
) -> (Vehicle, M::Params)
where
    M: PhysicsModel,
    M::Params: Clone,
{
    let v = commonroad_vehicle(path, id);
    let p = preset(id).unwrap_or_else(|| panic!("no preset {id}"));
    assert_eq!(ranges(&p), v.ranges(), "vehicle {id}");
    if let Err(e) = M::new_strict(p.clone()) {
        panic!("vehicle {id}: {e}");
    }
    assert!(preset(0).is_none() && preset(4).is_none());
    (v, p)
}

/// Declares the test `commonroad_presets_match_params_vehicles` of a single-track model: for
/// the Ford Escort (1), the BMW 320i (2) and the VW Vanagon (3) of the calling crate's
/// `tests/data/commonroad_params_vehicles.json`, [`assert_commonroad_preset`] of the model
/// `$model` and its params' `commonroad_vehicle` (the ranges, the strict constructor, no preset
/// 0 or 4), then `check` with the vehicle and the preset bound to the names given. A macro, as
/// the cases are rstest attributes and the path is the caller's.
#[macro_export]
macro_rules! commonroad_presets_test {
    ($model:ty, $params:ty, |$vehicle:ident, $preset:ident| $check:block) => {
        #[::rstest::rstest]
        #[case::ford_escort(1)]
        #[case::bmw_320i(2)]
        #[case::vw_vanagon(3)]
        fn commonroad_presets_match_params_vehicles(#[case] id: u8) {
            let ($vehicle, $preset) = $crate::reference::assert_commonroad_preset::<$model>(
                $crate::data!("commonroad_params_vehicles.json"),
                id,
                <$params>::commonroad_vehicle,
                |p| [p.steer_range, p.speed_range, p.accel_range],
            );
            $check
        }
    };
}
