"""Shared helpers of the kinetics2d Python tests: the repository's reference vectors and errors."""

import json
import math
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]
CRATES = ROOT / "crates"


def load(path):
    """The JSON file at ``path`` (relative to ``crates/``)."""
    with open(CRATES / path) as f:
        return json.load(f)


def files(folder):
    """The JSON scenario files of ``folder`` (relative to ``crates/``), manifest excluded."""
    return sorted(p.name for p in (CRATES / folder).glob("*.json") if p.name != "manifest.json")


def four_models():
    """One model of each class with non-default parameters and backends (for the tests of
    ``repr`` and pickling)."""
    import kinetics2d as k

    return [
        k.PointMass(speed_range=2.5, accel_range=(0, 1.5), backend="euler"),
        k.SingleTrackKinematics(1.2, 1.6, steer_range=0.5, speed_range=(-3, 30), accel_range=(-8, 3), delta_t=2),
        k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, mu=0.9, I_z=1538.85, steer_range=(-0.4, 0.5)),
        k.SingleTrackDrift(1.2, 1.4, 1100, 0.6, radius=0.3, I_yw=1.5, accel_range=4.0, backend="euler"),
    ]


def rel_err(a, b):
    """``|a - b| / max(1, |b|)``, the Rust tests' error."""
    return abs(a - b) / max(1.0, abs(b))


def heading_err(a, b):
    """The difference of two headings folded onto ``[0, π]``."""
    d = (a - b) % math.tau
    return min(d, math.tau - d)


@pytest.fixture
def tactics2d_state():
    """tactics2d's ``State`` class, or a skip when tactics2d is not installed."""
    module = pytest.importorskip("tactics2d.participant.trajectory")
    return module.State


def pytest_configure(config):
    """tactics2d's dependencies warn on import (matplotlib, scikit-learn, gymnasium, pygame) and
    its renderer about unbound sensors: not ours to act on."""
    for module in ("matplotlib", "sklearn", "gymnasium", "pygame", "tactics2d", "shapely"):
        config.addinivalue_line("filterwarnings", f"ignore:::{module}(\\..*)?")
