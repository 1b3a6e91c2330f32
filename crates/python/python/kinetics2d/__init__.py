"""kinetics2d: fast physics models of traffic participants, shaped like ``tactics2d.physics``.

Switching from tactics2d is a change of import::

    # from tactics2d.physics import SingleTrackKinematics
    from kinetics2d import SingleTrackKinematics

or, for a whole tactics2d installation (its vehicles and environments), one call::

    import kinetics2d.tactics2d
    kinetics2d.tactics2d.install()

The models take tactics2d 0.1.9's constructor keywords and return what its ``step`` returns
(a ``State`` for ``PointMass``; ``(state, accel, delta)`` for the kinematic and dynamic
single-track models; ``(state, omega_wf, omega_wr, accel, delta)`` for ``SingleTrackDrift``).
A step given a tactics2d ``State`` returns a tactics2d ``State``; given a ``kinetics2d.State``
(or any object with tactics2d's ``State`` attributes), a ``kinetics2d.State``. Every model has
``step_batch`` over float64 numpy arrays, updated in place with the GIL released. Bad
arguments raise ``TypeError`` or ``ValueError`` naming the parameter. Units: ms, m, rad, m/s,
m/s², rad/s.
"""

from typing import Any, Tuple

from ._kinetics2d import (
    PARALLEL,
    PointMass,
    SingleTrackDrift,
    SingleTrackDynamics,
    SingleTrackKinematics,
    State,
    __version__,
)

__all__ = [
    "PARALLEL",
    "PointMass",
    "SingleTrackDrift",
    "SingleTrackDynamics",
    "SingleTrackKinematics",
    "State",
    "__version__",
]

# The parameters each model's repr() shows, in its constructor's order (the getters' names).
_PARAMETERS = {
    PointMass: ("speed_range", "accel_range", "interval", "delta_t", "backend"),
    SingleTrackKinematics: ("lf", "lr", "steer_range", "speed_range", "accel_range", "interval", "delta_t",
                            "backend"),
    SingleTrackDynamics: ("lf", "lr", "mass", "mass_height", "mu", "I_z", "cf", "cr", "steer_range", "speed_range",
                          "accel_range", "interval", "delta_t", "backend"),
    SingleTrackDrift: ("lf", "lr", "mass", "mass_height", "radius", "T_sb", "T_se", "I_z", "I_yw", "steer_range",
                       "speed_range", "accel_range", "interval", "backend"),
}


def _model_repr(model: Any) -> str:
    """``SingleTrackKinematics(lf=1.4, lr=1.4, steer_range=(-0.5, 0.5), ...)``: the model's
    parameters as built (ranges normalised, defaults filled), units as in ``help()``."""
    names: Tuple[str, ...] = _PARAMETERS[type(model)]
    args = ", ".join(f"{name}={getattr(model, name)!r}" for name in names if hasattr(model, name))
    return f"{type(model).__name__}({args})"


for _cls in _PARAMETERS:
    if getattr(_cls, "__repr__") is object.__repr__:  # none in the extension yet (issue 16 rewrites it)
        setattr(_cls, "__repr__", _model_repr)
del _cls
