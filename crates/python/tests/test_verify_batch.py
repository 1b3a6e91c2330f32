"""``verify_batch`` over numpy columns sorted by track: the verdicts of ``verify_state`` row by
row, the codes, noise, errors naming the row, the GIL released, the models pickled, and the
committed CommonRoad vehicles at the recommended noise."""

import json
import pickle
import threading
import time

import numpy as np
import pytest

import kinetics2d as k
from conftest import CRATES, four_models

CAR = dict(steer_range=0.6, speed_range=(0, 50), accel_range=(-9, 4))
RECOMMENDED = {"position": 0.1, "heading": 0.05, "speed": 0.5}


def own_tracks(model, n, steps, rng, noise=0.0):
    """Columns of ``n`` tracks of the kinematic ``model``'s own motion (100 ms), positions,
    headings and speeds perturbed by up to ``noise`` (m, rad, m/s)."""
    cols = {key: [] for key in ("track_id", "frame", "x", "y", "heading", "speed")}
    for t in range(n):
        s = k.State(0, x=rng.uniform(-100, 100), y=rng.uniform(-100, 100), heading=rng.uniform(0, 6.28), speed=rng.uniform(2, 25))
        states = [s]
        for _ in range(steps):
            s, _, _ = model.step(s, rng.uniform(-3, 2), rng.uniform(-0.3, 0.3))
            states.append(s)
        for s in states:
            r, a = rng.uniform(0, noise), rng.uniform(0, 6.28)
            cols["track_id"].append(1000 + t)
            cols["frame"].append(s.frame)
            cols["x"].append(s.x + r * np.cos(a))
            cols["y"].append(s.y + r * np.sin(a))
            cols["heading"].append(s.heading + rng.uniform(-noise, noise) / 2)
            cols["speed"].append(max(0.0, s.speed + rng.uniform(-noise, noise)))
    return {key: np.asarray(v, dtype=np.int64 if key in ("track_id", "frame") else np.float64) for key, v in cols.items()}


def columns(c):
    return c["track_id"], c["frame"], c["x"], c["y"], c["heading"], c["speed"]


def test_verdicts_are_verify_states_row_by_row():
    rng = np.random.default_rng(3)
    m = k.SingleTrackKinematics(1.3, 1.5, **CAR)
    c = own_tracks(m, 20, 15, rng, noise=0.05)
    c["y"][40:45] += 3.0  # a jump in track 2 (rows 32..47)
    out = m.verify_batch(*columns(c), noise=(0.05, 0.05, 0.05))
    assert set(out) == {"valid", "decided_by", "check", "value", "limit", "inferred_accel", "inferred_steer", "residual"}
    assert all(len(v) == len(c["x"]) for v in out.values())
    assert out["valid"].dtype == np.bool_ and out["decided_by"].dtype == np.int8 and out["check"].dtype == np.int8
    first = np.r_[True, c["track_id"][1:] != c["track_id"][:-1]]
    assert (out["decided_by"][first] == -1).all() and out["valid"][first].all()
    assert np.isnan(out["value"][first]).all()
    # The same verdict as verify_state on each pair.
    for i in np.flatnonzero(~first):
        s = k.State(int(c["frame"][i]), x=c["x"][i], y=c["y"][i], heading=c["heading"][i], speed=c["speed"][i])
        last = k.State(int(c["frame"][i - 1]), x=c["x"][i - 1], y=c["y"][i - 1], heading=c["heading"][i - 1], speed=c["speed"][i - 1])
        assert m.verify_state(s, last, noise={"position": 0.05, "heading": 0.05, "speed": 0.05}) == out["valid"][i], i
    rejected = np.flatnonzero(~out["valid"])
    assert list(rejected) == [40, 45], rejected
    assert (out["decided_by"][rejected] == k.DECISIONS.index("rejected")).all()
    for i in rejected:
        check = k.CHECKS[out["check"][i]]
        assert check in ("displacement", "direction", "heading"), check
        assert out["value"][i] != out["limit"][i]
    ok = out["valid"] & ~first
    assert (out["decided_by"][ok] >= 0).all() and (out["check"][ok] == -1).all()
    reproduced = out["decided_by"] == 0
    assert reproduced.sum() > 0.95 * ok.sum()
    assert (out["residual"][reproduced] <= 1).all()
    assert (np.abs(out["inferred_steer"][reproduced]) <= 0.6 + 1e-9).all()


def test_noise_matters_and_its_forms_agree():
    rng = np.random.default_rng(4)
    m = k.SingleTrackKinematics(1.3, 1.5, **CAR)
    c = own_tracks(m, 10, 10, rng, noise=0.1)
    exact = m.verify_batch(*columns(c))
    noisy = m.verify_batch(*columns(c), noise=(0.1, 0.1, 0.1))
    assert noisy["valid"].all() and not exact["valid"].all()
    as_dict = m.verify_batch(*columns(c), noise={"position": 0.1, "heading": 0.1, "speed": 0.1})
    for key in noisy:
        np.testing.assert_array_equal(noisy[key], as_dict[key])
    with pytest.raises(ValueError, match="noise.position"):
        m.verify_batch(*columns(c), noise={"position": -1})
    with pytest.raises(ValueError, match="unknown field"):
        m.verify_batch(*columns(c), noise={"positon": 0.1})
    with pytest.raises(TypeError, match="noise"):
        m.verify_batch(*columns(c), noise="loud")
    assert m.verify_states([k.State(0, speed=5), k.State(100, x=0.6, speed=5)], noise=(0.1, 0, 0))
    assert not m.verify_states([k.State(0, speed=5), k.State(100, x=0.6, speed=5)])


def test_the_codes_are_the_documented_ones():
    # The tables of kinetics2d/_kinetics2d.pyi and docs/verification.md.
    assert k.DECISIONS == ["reproduced", "outer_bounds", "rejected"]
    assert k.CHECKS == ["frame", "speed", "accel", "steer", "heading", "yaw_rate", "displacement",
                        "velocity_change", "reproduction", "direction"]
    # A speed jump of 1 m/s in 100 ms under 1 m/s²: the point mass's velocity change check
    # (m/s), value against limit.
    m = k.PointMass(speed_range=3, accel_range=1)
    ids, frame, zeros = np.zeros(2), np.array([0, 100]), np.zeros(2)
    out = m.verify_batch(ids, frame, np.array([0.0, 0.1]), zeros, zeros, np.array([1.0, 2.0]))
    assert k.DECISIONS[out["decided_by"][1]] == "rejected" and k.CHECKS[out["check"][1]] == "velocity_change"
    assert out["value"][1] == pytest.approx(1.0, abs=1e-4) and 0.1 <= out["limit"][1] < 0.2


def test_point_mass_columns_and_optional_velocity():
    m = k.PointMass(speed_range=3, accel_range=3, interval=400)
    ids = np.array(["a", "a", "a", "b", "b"], dtype=object)
    frame = np.array([0, 400, 800, 0, 400])
    x = np.array([0.0, 0.4, 0.8, 5.0, 5.4])
    zeros = np.zeros(5)
    speed = np.full(5, 1.0)
    out = m.verify_batch(ids, frame, x, zeros, zeros, speed, vx=speed, vy=zeros)
    assert "inferred_ax" in out and "inferred_ay" in out
    assert list(out["decided_by"]) == [-1, 0, 0, -1, 0]
    # NaN in an optional column: not recorded (the velocity is speed along heading).
    vy = zeros.copy()
    vy[1] = np.nan
    assert m.verify_batch(ids, frame, x, zeros, zeros, speed, vx=speed, vy=vy)["valid"].all()


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda c: c.update(track_id=np.array([1, 2, 1, 1])), "track_id: row 2: track 1 comes back after other tracks"),
        (lambda c: c.update(track_id=np.array(["a", "b", "b", "a"])), "track_id: row 3: track a comes back"),
        (lambda c: c.update(track_id=np.array([1.0, np.nan, np.nan, 2.0])), "track_id: row 1: nan is not a finite id"),
        (lambda c: c["x"].__setitem__(1, np.inf), "row 1 \\(track 1\\): x must be a finite number"),
        (lambda c: c.update(heading=np.zeros(5)), "heading has length 5, expected 4 \\(the length of x\\)"),
        (lambda c: c["frame"].__setitem__(2, 100), "row 2 \\(track 1\\): frame 100 does not increase"),
        (lambda c: c["speed"].__setitem__(3, np.nan), "row 3 \\(track 1\\): speed must be a finite number"),
        (lambda c: c.update(frame=np.array([0.0, 100.0, 200.5, 300.0])), "frame: row 2"),
        (lambda c: c.update(x=np.zeros(3)), "length"),
        (lambda c: c.update(track_id=np.zeros((2, 2))), "one-dimensional"),
    ],
)
def test_bad_columns_name_the_row(change, message):
    m = k.PointMass(speed_range=3, accel_range=3)
    c = {"track_id": np.ones(4, dtype=np.int64), "frame": np.array([0, 100, 200, 300]), "x": np.zeros(4), "y": np.zeros(4), "heading": np.zeros(4), "speed": np.zeros(4)}
    change(c)
    with pytest.raises((ValueError, TypeError), match=message):
        m.verify_batch(*columns(c))
    fine = {"track_id": np.ones(4), "frame": np.arange(4) * 100, "x": np.zeros(4), "y": np.zeros(4), "heading": np.zeros(4), "speed": np.zeros(4)}
    with pytest.raises(TypeError, match="vx and vy"):
        m.verify_batch(*columns(fine), vx=np.zeros(4))


def test_the_gil_is_released():
    rng = np.random.default_rng(5)
    m = k.SingleTrackKinematics(1.3, 1.5, **CAR)
    c = own_tracks(m, 60, 50, rng, noise=0.1)
    big = {key: np.tile(v, 40) if key != "track_id" else np.repeat(np.arange(2400), 51) for key, v in c.items()}
    big["frame"] = np.tile(c["frame"][:51], 2400)
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1

    thread = threading.Thread(target=count)
    thread.start()
    time.sleep(0.05)
    before = ticks[0]
    start = time.perf_counter()
    m.verify_batch(*columns(big), noise=(0.1, 0.1, 0.1))
    elapsed = time.perf_counter() - start
    during = ticks[0] - before
    stop.set()
    thread.join()
    # The counting thread ran while Rust verified (with the GIL held it would stand still).
    assert elapsed > 0.05 and during > 1000, (elapsed, during)


@pytest.mark.parametrize("model", four_models())
def test_models_pickle(model):
    again = pickle.loads(pickle.dumps(model))
    assert type(again) is type(model) and repr(again) == repr(model)
    s = k.State(0, speed=5.0)
    if isinstance(model, k.PointMass):
        assert again.step(s, (0.5, 0.1)) == model.step(s, (0.5, 0.1))
    elif isinstance(model, k.SingleTrackDrift):
        assert again.step(s, None, None, 0.5, 0.1) == model.step(s, None, None, 0.5, 0.1)
    else:
        assert again.step(s, 0.5, 0.1) == model.step(s, 0.5, 0.1)


def test_the_commonroad_vehicles_at_the_recommended_noise():
    cols = {key: [] for key in ("track_id", "frame", "x", "y", "heading", "speed")}
    with open(CRATES / "single-track-kinematics/tests/data/real/commonroad_vehicles.jsonl") as f:
        for n, line in enumerate(f):
            for s in json.loads(line)["states"]:
                cols["track_id"].append(n)
                for key in ("frame", "x", "y", "heading", "speed"):
                    cols[key].append(s[key])
    c = {key: np.asarray(v) for key, v in cols.items()}
    m = k.SingleTrackKinematics(1.3, 1.5, **CAR)
    out = m.verify_batch(*columns(c), noise=RECOMMENDED)
    transitions = (out["decided_by"] >= 0).sum()
    assert transitions == 1286
    accepted = (out["valid"] & (out["decided_by"] >= 0)).sum()
    assert accepted == 1254  # as the command line and docs/verification.md count them


def test_the_dynamic_models_note_is_true():
    """The words the dynamic model warns with (the command line prints the same note): headings
    and steering checked above the regime speed with a bounded start, only speeds,
    accelerations and travel elsewhere, nothing of headings without an acceleration range."""
    import re
    import warnings

    m = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, mu=0.9, I_z=1538.85, steer_range=0.5, speed_range=(0, 50), accel_range=(-9, 4))
    start = k.State(0, speed=10.0)
    jump = k.State(100, x=1.0, heading=1.2, speed=10.0)
    with pytest.warns(k.RangeWarning) as record:
        assert m.verify_state(jump, start, noise=RECOMMENDED) is False  # above the regime: rejected
    (note,) = [str(w.message) for w in record]
    regime = float(re.search(r"speeds stay above ([0-9.]+) m/s", note).group(1))
    assert 1.2 <= regime < 10.0 and "yaw rate and slip angle are bounded" in note and "infinite" in note
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", k.RangeWarning)
        # Below the regime speed: only speeds, accelerations and travel.
        slow = regime / 2
        assert m.verify_state(k.State(100, x=slow / 10, heading=1.2, speed=slow), k.State(0, speed=slow)) is True
        # A recorded start of infinite yaw-rate noise: no heading bound; of finite noise: rejected.
        recorded = k.State(0, speed=10.0, yaw_rate=0.0, slip_angle=0.0)
        assert m.verify_state(jump, recorded, noise=RECOMMENDED) is False
        assert m.verify_state(jump, recorded, noise=dict(RECOMMENDED, yaw_rate=float("inf"))) is True
    free = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, steer_range=0.5, speed_range=(0, 50))
    with pytest.warns(k.RangeWarning, match="no accel_range: accelerations, steering angles and headings are not checked"):
        assert free.verify_state(jump, start) is True
