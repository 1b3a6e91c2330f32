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
arguments raise ``TypeError`` or ``ValueError`` naming the parameter. A range that the lenient
rule reads as "no constraint" (a negative number, an empty pair) is a ``RangeWarning``, with
the words the command line prints. ``verify_state``, ``verify_states`` and ``verify_batch`` (numpy
columns sorted by track, the GIL released) take the measurement noise of recorded data
(``noise={"position": m, "heading": rad, "speed": m/s}``); ``kinetics2d.dataset`` runs
``verify_batch`` over Parquet on Ray Data (or Dask, Spark). Units: ms, m, rad, m/s, m/s², rad/s.
"""

from ._kinetics2d import (
    CHECKS,
    DECISIONS,
    PARALLEL,
    PointMass,
    SingleTrackDrift,
    SingleTrackDynamics,
    SingleTrackKinematics,
    State,
    __version__,
)


class RangeWarning(UserWarning):
    """A range given to a model that the lenient rule reads as no constraint (e.g.
    ``speed_range=(30, 0)``: min not below max). Use a pair ``(min, max)`` with ``min < max``."""


__all__ = [
    "CHECKS",
    "DECISIONS",
    "PARALLEL",
    "RangeWarning",
    "PointMass",
    "SingleTrackDrift",
    "SingleTrackDynamics",
    "SingleTrackKinematics",
    "State",
    "__version__",
]
