"""Type stubs of the extension module ``kinetics2d._kinetics2d`` (PyO3, ``crates/python/src``).

Units: frames and intervals in integer milliseconds, positions in m, angles in rad, speeds in
m/s, accelerations in m/s², wheel speeds in rad/s. A *state* argument is a ``State``, a
tactics2d ``State`` or any object with tactics2d's ``State`` attributes; ``step`` returns a
tactics2d ``State`` when given one (typed ``Any`` here: tactics2d is not a dependency) and a
``State`` otherwise.
"""

from typing import Any, Dict, Iterable, Mapping, Optional, Sequence, SupportsFloat, SupportsIndex, Tuple, Union, final, overload

import numpy as np
from numpy.typing import NDArray
from typing_extensions import Self, TypeAlias

__all__ = ["State", "PointMass", "SingleTrackKinematics", "SingleTrackDynamics", "SingleTrackDrift", "__version__", "PARALLEL", "CHECKS", "DECISIONS", "_model_from_params"]
__version__: str
PARALLEL: bool
#: The names of ``verify_batch``'s ``decided_by`` codes, in code order (``DECISIONS[code]``):
#: -1 a track's first row (no transition into it), 0 ``"reproduced"`` (valid, proven: the model's
#: own step under the inferred admissible action, from a start within the noise, ends within the
#: noise of the recorded state), 1 ``"outer_bounds"`` (valid, not proven: every necessary
#: condition holds but no reproducing action was found), 2 ``"rejected"`` (invalid, proven: the
#: necessary condition ``check`` fails by ``value`` against ``limit``).
DECISIONS: list[str]
#: The names of ``verify_batch``'s ``check`` codes, in code order (``CHECKS[code]``; -1 none):
#: 0 ``"frame"`` (frames must increase), 1 ``"speed"`` (the speed range), 2 ``"accel"`` (the
#: implied acceleration, m/s²), 3 ``"steer"`` (the implied steering angle, rad), 4 ``"heading"``
#: (the heading change, rad), 5 ``"yaw_rate"`` (rad/s), 6 ``"displacement"`` (m), 7
#: ``"velocity_change"`` (m/s), 8 ``"reproduction"`` (positions and velocities disagree beyond
#: any admissible motion within the noise), 9 ``"direction"`` (the direction of travel off the
#: heading beyond any admissible slip, rad). docs/verification.md has the same tables.
CHECKS: list[str]

def _model_from_params(class_name: str, json: str) -> Any:
    """A pickled model, rebuilt from its class name and parameters (``__reduce__``)."""

#: A range: None (no limit), a number ``f`` (``[0, f]`` for the point mass, ``[-f, f]`` for the
#: single-track models) or a pair ``(min, max)``.
_Range: TypeAlias = Union[None, SupportsFloat, Tuple[SupportsFloat, SupportsFloat], Sequence[SupportsFloat]]
#: A float64 numpy column of ``step_batch``.
_Column: TypeAlias = NDArray[np.float64]
#: Measurement noise: None, ``{"position": m, "heading": rad, "speed": m/s, "yaw_rate": rad/s,
#: "slip_angle": rad, "wheel_speed": rad/s}`` (any subset) or ``(position, heading, speed)``.
_Noise: TypeAlias = Union[None, Mapping[str, SupportsFloat], Tuple[SupportsFloat, SupportsFloat, SupportsFloat], Sequence[SupportsFloat]]
#: Any one-dimensional numpy array (track ids of any dtype; frames as integers or whole floats).
_AnyColumn: TypeAlias = NDArray[Any]

@final
class State:
    """One sample of a traffic participant (tactics2d's ``State`` fields, plus the drift
    model's wheel speeds)."""

    def __new__(
        cls,
        frame: Optional[SupportsIndex] = 0,
        x: Optional[SupportsFloat] = 0,
        y: Optional[SupportsFloat] = 0,
        heading: Optional[SupportsFloat] = 0,
        vx: Optional[SupportsFloat] = None,
        vy: Optional[SupportsFloat] = None,
        speed: Optional[SupportsFloat] = None,
        ax: Optional[SupportsFloat] = None,
        ay: Optional[SupportsFloat] = None,
        accel: Optional[SupportsFloat] = None,
        yaw_rate: Optional[SupportsFloat] = None,
        slip_angle: Optional[SupportsFloat] = None,
        omega_front: Optional[SupportsFloat] = None,
        omega_rear: Optional[SupportsFloat] = None,
    ) -> Self: ...
    @staticmethod
    def from_tactics2d(state: Any) -> State:
        """A ``State`` from a tactics2d ``State`` (or any object with its attributes)."""
    def to_tactics2d(self) -> Any:
        """This state as a ``tactics2d.participant.trajectory.State`` (imports tactics2d)."""
    frame: int
    x: float
    y: float
    heading: float
    vx: float
    vy: float
    speed: float
    ax: float
    ay: float
    accel: float
    yaw_rate: Optional[float]
    slip_angle: Optional[float]
    omega_front: Optional[float]
    omega_rear: Optional[float]
    @property
    def location(self) -> Tuple[float, float]: ...
    @property
    def velocity(self) -> Tuple[float, float]: ...
    @property
    def acceleration(self) -> Tuple[float, float]: ...
    def __copy__(self) -> State: ...
    def __deepcopy__(self, memo: Any) -> State: ...

class _Model:
    """What every model class has (not a runtime class: each model class has these itself)."""

    def verify_state(
        self, state: Any, last_state: Any, interval: Optional[SupportsIndex] = None, noise: _Noise = None
    ) -> bool:
        """Whether ``state`` is reachable from ``last_state`` in ``interval`` ms (default: the
        frame difference), within the measurement noise ``noise``."""
    def verify_states(self, trajectory: Union[Iterable[Any], Any], noise: _Noise = None) -> bool:
        """Each state of a list (or a tactics2d ``Trajectory``) against its predecessor."""
    def verify_batch(
        self,
        track_id: _AnyColumn,
        frame: _AnyColumn,
        x: _Column,
        y: _Column,
        heading: _Column,
        speed: _Column,
        *,
        vx: Optional[_Column] = None,
        vy: Optional[_Column] = None,
        accel: Optional[_Column] = None,
        yaw_rate: Optional[_Column] = None,
        slip_angle: Optional[_Column] = None,
        omega_front: Optional[_Column] = None,
        omega_rear: Optional[_Column] = None,
        noise: _Noise = None,
    ) -> Dict[str, NDArray[Any]]:
        """Every row's transition from the previous row of its track (rows sorted by track,
        then frame; ``frame`` in integer or whole ms), verified with the GIL released, tracks in
        parallel. NaN in an optional column means "not recorded"; ``vx`` and ``vy`` go together.

        Returns float64/bool/int8 numpy arrays aligned with the rows: ``valid``, ``decided_by``
        (``DECISIONS`` codes, -1 on a track's first row), ``check`` (``CHECKS`` code of the
        deciding check, -1 for none), ``value`` and ``limit`` (of the deciding check, NaN for
        none), the inferred action (``inferred_ax``/``inferred_ay`` for the point mass,
        ``inferred_accel``/``inferred_steer`` otherwise: the reproducing action, or on
        ``outer_bounds`` the best found, NaN for none) and ``residual`` (≤ 1 when reproduced).

        Raises ``ValueError`` naming the column and row: unequal lengths, a non-finite value,
        a track whose rows are not consecutive, frames that do not increase within a track;
        ``TypeError`` for a column that is not a one-dimensional array."""
    def __reduce__(self) -> Tuple[Any, Tuple[str, str]]: ...
    @property
    def speed_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def accel_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def interval(self) -> int: ...
    @property
    def backend(self) -> str: ...
    @property
    def delta_t(self) -> int: ...

class _Vehicle(_Model):
    """What every single-track model class has besides (not a runtime class)."""

    @property
    def steer_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def lf(self) -> float: ...
    @property
    def lr(self) -> float: ...

class _Chassis(_Vehicle):
    """What the single-track models with a mass (dynamic, drift) have besides (not a runtime
    class)."""

    @property
    def mass(self) -> float: ...
    @property
    def mass_height(self) -> float: ...
    @property
    def I_z(self) -> float: ...

class _Bicycle(_Vehicle):
    """The ``step`` of the single-track models whose action is ``(accel, delta)``: kinematic,
    dynamic (not a runtime class)."""

    @overload
    def step(
        self, state: State, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[State, float, float]: ...
    @overload
    def step(
        self, state: Any, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[Any, float, float]: ...

@final
class PointMass(_Model):
    """A point mass (pedestrians); backends ``"newton"`` (closed form) and ``"euler"``."""

    def __new__(
        cls,
        speed_range: _Range = None,
        accel_range: _Range = None,
        interval: Optional[SupportsIndex] = 100,
        delta_t: Optional[SupportsIndex] = None,
        backend: str = "newton",
    ) -> Self: ...
    @overload
    def step(
        self, state: State, accel: Sequence[SupportsFloat], interval: Optional[SupportsIndex] = None
    ) -> State: ...
    @overload
    def step(self, state: Any, accel: Sequence[SupportsFloat], interval: Optional[SupportsIndex] = None) -> Any: ...
    def step_batch(
        self,
        x: _Column,
        y: _Column,
        heading: _Column,
        vx: _Column,
        vy: _Column,
        ax: _Column,
        ay: _Column,
        interval: Optional[SupportsIndex] = None,
    ) -> None: ...

@final
class SingleTrackKinematics(_Bicycle):
    """The kinematic single-track bicycle (Kong et al.), backends ``"rk4"`` and ``"euler"``."""

    def __new__(
        cls,
        lf: SupportsFloat,
        lr: SupportsFloat,
        mu: Optional[SupportsFloat] = None,
        steer_range: _Range = None,
        speed_range: _Range = None,
        accel_range: _Range = None,
        interval: Optional[SupportsIndex] = 100,
        delta_t: Optional[SupportsIndex] = None,
        backend: str = "rk4",
    ) -> Self: ...
    def step_batch(
        self,
        x: _Column,
        y: _Column,
        heading: _Column,
        speed: _Column,
        accel: _Column,
        steer: _Column,
        interval: Optional[SupportsIndex] = None,
    ) -> None: ...
    @property
    def wheel_base(self) -> float: ...
    @property
    def mu(self) -> Optional[float]: ...

@final
class SingleTrackDynamics(_Chassis, _Bicycle):
    """The dynamic single-track model (CommonRoad ST), backends ``"rk4"`` and ``"euler"``."""

    def __new__(
        cls,
        lf: SupportsFloat,
        lr: SupportsFloat,
        mass: SupportsFloat,
        mass_height: SupportsFloat,
        mu: Optional[SupportsFloat] = 0.7,
        friction_ellipse: Optional[bool] = False,
        I_z: Optional[SupportsFloat] = 1500,
        cf: Optional[SupportsFloat] = 20.89,
        cr: Optional[SupportsFloat] = 20.89,
        steer_range: _Range = None,
        speed_range: _Range = None,
        accel_range: _Range = None,
        interval: Optional[SupportsIndex] = 100,
        delta_t: Optional[SupportsIndex] = None,
        backend: str = "rk4",
    ) -> Self: ...
    def step_batch(
        self,
        x: _Column,
        y: _Column,
        heading: _Column,
        speed: _Column,
        yaw_rate: _Column,
        slip_angle: _Column,
        accel: _Column,
        steer: _Column,
        interval: Optional[SupportsIndex] = None,
    ) -> None: ...
    @property
    def mu(self) -> float: ...
    @property
    def friction_ellipse(self) -> bool: ...
    @property
    def cf(self) -> float: ...
    @property
    def cr(self) -> float: ...

@final
class SingleTrackDrift(_Chassis):
    """The single-track drift model (CommonRoad STD, Pacejka tires, wheel dynamics)."""

    def __new__(
        cls,
        lf: SupportsFloat,
        lr: SupportsFloat,
        mass: SupportsFloat,
        mass_height: SupportsFloat,
        radius: Optional[SupportsFloat] = 0.344,
        T_sb: Optional[SupportsFloat] = 0.76,
        T_se: Optional[SupportsFloat] = 1,
        tire: Any = None,
        I_z: Optional[SupportsFloat] = 1500,
        I_yw: Optional[SupportsFloat] = 1.7,
        steer_range: _Range = None,
        speed_range: _Range = None,
        accel_range: _Range = None,
        interval: Optional[SupportsIndex] = 100,
        delta_t: Optional[SupportsIndex] = None,
        backend: str = "rk4",
    ) -> Self: ...
    @overload
    def step(
        self,
        state: State,
        omega_wf: Optional[SupportsFloat],
        omega_wr: Optional[SupportsFloat],
        accel: SupportsFloat,
        delta: SupportsFloat,
        interval: Optional[SupportsIndex] = None,
    ) -> Tuple[State, float, float, float, float]: ...
    @overload
    def step(
        self,
        state: Any,
        omega_wf: Optional[SupportsFloat],
        omega_wr: Optional[SupportsFloat],
        accel: SupportsFloat,
        delta: SupportsFloat,
        interval: Optional[SupportsIndex] = None,
    ) -> Tuple[Any, float, float, float, float]: ...
    def step_batch(
        self,
        x: _Column,
        y: _Column,
        heading: _Column,
        speed: _Column,
        yaw_rate: _Column,
        slip_angle: _Column,
        omega_wf: _Column,
        omega_wr: _Column,
        accel: _Column,
        steer: _Column,
        interval: Optional[SupportsIndex] = None,
    ) -> None: ...
    @property
    def radius(self) -> float: ...
    @property
    def T_sb(self) -> float: ...
    @property
    def T_se(self) -> float: ...
    @property
    def I_yw(self) -> float: ...
