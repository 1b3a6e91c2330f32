"""Type stubs of the extension module ``kinetics2d._kinetics2d`` (PyO3, ``crates/python/src``).

Units: frames and intervals in integer milliseconds, positions in m, angles in rad, speeds in
m/s, accelerations in m/s², wheel speeds in rad/s. A *state* argument is a ``State``, a
tactics2d ``State`` or any object with tactics2d's ``State`` attributes; ``step`` returns a
tactics2d ``State`` when given one (typed ``Any`` here: tactics2d is not a dependency) and a
``State`` otherwise.
"""

from typing import Any, Iterable, Optional, Sequence, SupportsFloat, SupportsIndex, Tuple, Union, final, overload

import numpy as np
from numpy.typing import NDArray
from typing_extensions import Self, TypeAlias

__all__ = ["State", "PointMass", "SingleTrackKinematics", "SingleTrackDynamics", "SingleTrackDrift", "__version__", "PARALLEL"]
__version__: str
PARALLEL: bool

#: A range: None (no limit), a number ``f`` (``[0, f]`` for the point mass, ``[-f, f]`` for the
#: single-track models) or a pair ``(min, max)``.
_Range: TypeAlias = Union[None, SupportsFloat, Tuple[SupportsFloat, SupportsFloat], Sequence[SupportsFloat]]
#: A float64 numpy column of ``step_batch``.
_Column: TypeAlias = NDArray[np.float64]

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

@final
class PointMass:
    """A point mass (pedestrians); backends ``"newton"`` (closed form) and ``"euler"``."""

    def verify_state(self, state: Any, last_state: Any, interval: Optional[SupportsIndex] = None) -> bool:
        """Whether ``state`` is reachable from ``last_state`` in ``interval`` ms (default: the
        frame difference)."""
    def verify_states(self, trajectory: Union[Iterable[Any], Any]) -> bool:
        """Each state of a list (or a tactics2d ``Trajectory``) against its predecessor."""
    @property
    def speed_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def accel_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def interval(self) -> int: ...
    @property
    def backend(self) -> str: ...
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
    @property
    def delta_t(self) -> int: ...

@final
class SingleTrackKinematics:
    """The kinematic single-track bicycle (Kong et al.), backends ``"rk4"`` and ``"euler"``."""

    def verify_state(self, state: Any, last_state: Any, interval: Optional[SupportsIndex] = None) -> bool:
        """Whether ``state`` is reachable from ``last_state`` in ``interval`` ms (default: the
        frame difference)."""
    def verify_states(self, trajectory: Union[Iterable[Any], Any]) -> bool:
        """Each state of a list (or a tactics2d ``Trajectory``) against its predecessor."""
    @property
    def speed_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def accel_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def interval(self) -> int: ...
    @property
    def backend(self) -> str: ...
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
    @overload
    def step(
        self, state: State, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[State, float, float]: ...
    @overload
    def step(
        self, state: Any, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[Any, float, float]: ...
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
    def lf(self) -> float: ...
    @property
    def lr(self) -> float: ...
    @property
    def wheel_base(self) -> float: ...
    @property
    def mu(self) -> Optional[float]: ...
    @property
    def steer_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def delta_t(self) -> int: ...

@final
class SingleTrackDynamics:
    """The dynamic single-track model (CommonRoad ST), backends ``"rk4"`` and ``"euler"``."""

    def verify_state(self, state: Any, last_state: Any, interval: Optional[SupportsIndex] = None) -> bool:
        """Whether ``state`` is reachable from ``last_state`` in ``interval`` ms (default: the
        frame difference)."""
    def verify_states(self, trajectory: Union[Iterable[Any], Any]) -> bool:
        """Each state of a list (or a tactics2d ``Trajectory``) against its predecessor."""
    @property
    def speed_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def accel_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def interval(self) -> int: ...
    @property
    def backend(self) -> str: ...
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
    @overload
    def step(
        self, state: State, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[State, float, float]: ...
    @overload
    def step(
        self, state: Any, accel: SupportsFloat, delta: SupportsFloat, interval: Optional[SupportsIndex] = None
    ) -> Tuple[Any, float, float]: ...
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
    def lf(self) -> float: ...
    @property
    def lr(self) -> float: ...
    @property
    def mass(self) -> float: ...
    @property
    def mass_height(self) -> float: ...
    @property
    def mu(self) -> float: ...
    @property
    def friction_ellipse(self) -> bool: ...
    @property
    def I_z(self) -> float: ...
    @property
    def cf(self) -> float: ...
    @property
    def cr(self) -> float: ...
    @property
    def steer_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def delta_t(self) -> int: ...

@final
class SingleTrackDrift:
    """The single-track drift model (CommonRoad STD, Pacejka tires, wheel dynamics)."""

    def verify_state(self, state: Any, last_state: Any, interval: Optional[SupportsIndex] = None) -> bool:
        """Whether ``state`` is reachable from ``last_state`` in ``interval`` ms (default: the
        frame difference)."""
    def verify_states(self, trajectory: Union[Iterable[Any], Any]) -> bool:
        """Each state of a list (or a tactics2d ``Trajectory``) against its predecessor."""
    @property
    def speed_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def accel_range(self) -> Optional[Tuple[float, float]]: ...
    @property
    def interval(self) -> int: ...
    @property
    def backend(self) -> str: ...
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
    def lf(self) -> float: ...
    @property
    def lr(self) -> float: ...
    @property
    def mass(self) -> float: ...
    @property
    def mass_height(self) -> float: ...
    @property
    def radius(self) -> float: ...
    @property
    def T_sb(self) -> float: ...
    @property
    def T_se(self) -> float: ...
    @property
    def I_z(self) -> float: ...
    @property
    def I_yw(self) -> float: ...
    @property
    def steer_range(self) -> Optional[Tuple[float, float]]: ...
