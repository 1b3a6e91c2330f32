"""The models under tactics2d's module name: ``from kinetics2d.physics import PointMass``."""

from ._kinetics2d import PointMass, SingleTrackDrift, SingleTrackDynamics, SingleTrackKinematics

__all__ = ["PointMass", "SingleTrackDrift", "SingleTrackDynamics", "SingleTrackKinematics"]
