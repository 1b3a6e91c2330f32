"""The Rust tests' reference vectors through the Python API, with the Rust tests' tolerances.

- PointMass (both backends) against tactics2d 0.1.9: each step from the reference state before
  it, to 1e-12 relative, except where a documented deviation applies (docs/deviations.md
  P1–P4: action norm or input speed outside the range, speed leaving the range only inside
  the interval), as ``crates/point-mass/tests/reference.rs``.
- SingleTrackKinematics ``rk4`` against tactics2d 0.1.9 and ``euler`` against tactics2d master:
  each step in which tactics2d did not clip the speed, to 1e-9, with the applied action
  (``tactics2d_replay.rs``).
- SingleTrackDynamics against tactics2d 0.1.9 in the well-conditioned regime (speeds ≥ 2 m/s,
  not clipped, from the second reference state on), to 1e-12 (``tactics2d_replay.rs``).
- SingleTrackDrift launch from rest against CommonRoad's tight reference: speed within 1 % of
  the final speed all along (``stiff_wheels.rs``).
"""

import math

import pytest

import kinetics2d as k
from conftest import files, heading_err, load, rel_err


def pm_state(v):
    if v.get("vx") is not None and v.get("vy") is not None:
        return k.State(v["frame"], x=v["x"], y=v["y"], heading=v["heading"], vx=v["vx"], vy=v["vy"])
    return k.State(v["frame"], x=v["x"], y=v["y"], heading=v["heading"], speed=v["speed"])


def pm_model(kw):
    return k.PointMass(
        speed_range=kw["speed_range"],
        accel_range=kw["accel_range"],
        interval=kw["interval"],
        delta_t=kw["delta_t"],
        backend=kw["backend"],
    )


def pm_deviation(model, state, act, interval):
    """Whether a documented deviation (P1–P3) applies to this step."""
    ar, sr = model.accel_range, model.speed_range
    if ar is not None and not ar[0] <= math.hypot(*act) <= ar[1]:
        return True
    if sr is not None:
        if not sr[0] <= state.speed <= sr[1]:
            return True
        t = interval / 1000.0
        vx, vy = state.vx, state.vy
        end = math.hypot(vx + act[0] * t, vy + act[1] * t)
        dips = any(
            not sr[0] <= math.hypot(vx + act[0] * t * i / 1000, vy + act[1] * t * i / 1000) <= sr[1]
            for i in range(1, 1000)
        )
        if dips and sr[0] <= end <= sr[1]:
            return True
    return False


def pm_compare(ours, ref, what):
    vx, vy = ref["velocity"]
    for name, a, b in [("x", ours.x, ref["x"]), ("y", ours.y, ref["y"]), ("vx", ours.vx, vx),
                       ("vy", ours.vy, vy), ("speed", ours.speed, ref["speed"])]:
        assert rel_err(a, b) <= 1e-12, f"{what}: {name} {a} vs {b}"
    assert ours.frame == ref["frame"]
    if math.hypot(ours.vx, ours.vy) > 0:
        assert heading_err(ours.heading, ref["heading"]) <= 1e-12, what
    assert 0 <= ours.heading < math.tau


@pytest.mark.parametrize("backend", ["newton", "euler"])
def test_point_mass_matches_tactics2d_0_1_9(backend):
    folder = f"point-mass/tests/data/PointMass_{backend}"
    total = compared = 0
    for name in files(folder):
        data = load(f"{folder}/{name}")
        if "cases" in data:
            pairs = [(pm_model(c["constructor_kwargs"]), c["initial_state"], c["action"], c["interval"], c["state"])
                     for c in data["cases"]]
        else:
            model = pm_model(data["constructor_kwargs"])
            prev = [data["initial_state"]] + [s["state"] for s in data["steps"][:-1]]
            pairs = [(model, p, s["action"], s["interval"], s["state"]) for p, s in zip(prev, data["steps"])]
        for i, (model, before, act, interval, after) in enumerate(pairs):
            total += 1
            start = pm_state(before)
            if pm_deviation(model, start, act, interval):
                continue
            pm_compare(model.step(start, tuple(act), interval), after, f"{name}[{i}]")
            compared += 1
    assert compared >= 100 and compared > total // 2, (compared, total)


def st_state(v):
    return k.State(v["frame"], x=v["x"], y=v["y"], heading=v["heading"], speed=v["speed"])


def st_kwargs(kw):
    keys = ("lf", "lr", "mu", "steer_range", "speed_range", "accel_range", "interval", "delta_t")
    return {key: kw[key] for key in keys if key in kw}


def clipped(kw, speed):
    sr = kw["speed_range"]
    return sr is not None and (speed <= sr[0] or speed >= sr[1])


KINEMATIC_SCENARIOS = [
    (implementation, backend, name)
    for implementation, backend in [("tactics2d-0.1.9", "rk4"), ("tactics2d-master", "euler")]
    # master has no grip limit: its files are the scenarios both releases share.
    for name in files(f"single-track-kinematics/tests/data/{implementation}")
]


@pytest.mark.parametrize("implementation,backend,name", KINEMATIC_SCENARIOS)
def test_kinematics_matches_tactics2d(implementation, backend, name):
    data = load(f"single-track-kinematics/tests/data/{implementation}/{name}")
    kw = data["constructor_kwargs"]
    model = k.SingleTrackKinematics(**st_kwargs(kw), backend=backend)
    if "cases" in data:
        pairs = [(c["initial_state"], c["action"], c["interval"], c["state"], None) for c in data["cases"]]
    else:
        prev = [data["initial_state"]] + [s["state"] for s in data["steps"][:-1]]
        pairs = [(p, s["action"], s["interval"], s["state"], (s["applied_accel"], s["applied_delta"]))
                 for p, s in zip(prev, data["steps"])]
    compared = 0
    for before, act, interval, after, applied in pairs:
        if "cases" not in data and clipped(kw, after["speed"]):
            continue
        out, accel, delta = model.step(st_state(before), act[0], act[1], interval)
        if applied is not None:
            assert (accel, delta) == applied
        err = max(rel_err(out.x, after["x"]), rel_err(out.y, after["y"]),
                  heading_err(out.heading, after["heading"]), rel_err(out.speed, after["speed"]))
        assert out.frame == after["frame"]
        assert err <= 1e-9, (name, after["frame"], err)
        compared += 1
    assert compared >= 10


DYNAMIC_SCENARIOS = [
    "accel_steer_sinusoid", "const_accel_straight", "const_steer_turn", "const_steer_turn_right",
    "dt1_accel_from_5ms", "dt1_accel_steer_sinusoid", "dt1_brake_to_stop", "dt1_const_steer_turn",
    "interval33_dt5", "interval4_default_dt", "interval50_dt3", "interval9_dt5", "no_ranges",
    "test_suite_vehicle",
]


@pytest.mark.parametrize("name", DYNAMIC_SCENARIOS)
def test_dynamics_matches_tactics2d_0_1_9_at_speed(name):
    data = load(f"single-track-dynamics/tests/data/tactics2d-0.1.9/{name}.json")
    kw, attrs = data["constructor_kwargs"], data["model_attributes"]
    model = k.SingleTrackDynamics(
        **st_kwargs(kw), mass=kw["mass"], mass_height=kw["mass_height"],
        mu=attrs["mu"], I_z=attrs["I_z"], cf=attrs["cf"], cr=attrs["cr"],
    )
    sr = kw["speed_range"]
    compared = 0
    for last, step in zip(data["steps"], data["steps"][1:]):
        before, after = last["state"], step["state"]
        inside = sr is None or sr[0] < after["speed"] < sr[1]
        if before["speed"] < 2.0 or after["speed"] < 2.0 or not inside:
            continue
        start = k.State(before["frame"], x=before["x"], y=before["y"], heading=before["heading"],
                        speed=before["speed"], yaw_rate=before["yaw_rate"], slip_angle=before["slip_angle"])
        out, accel, delta = model.step(start, step["action"][0], step["action"][1], step["interval"])
        assert (accel, delta) == (step["applied_accel"], step["applied_delta"])
        err = max(rel_err(out.x, after["x"]), rel_err(out.y, after["y"]),
                  heading_err(out.heading, after["heading"]), rel_err(out.speed, after["speed"]),
                  rel_err(out.yaw_rate, after["yaw_rate"]), rel_err(out.slip_angle, after["slip_angle"]))
        assert err <= 1e-12, (name, after["frame"], err)
        compared += 1
    assert compared >= 10


# CommonRoad vehicle 2 (BMW 320i) as SingleTrackDriftParams::bmw_320i.
BMW_320I = dict(lf=1.1561957064, lr=1.4227170936, mass=1093.2952334674046, mass_height=0.61373004,
                I_z=1791.5995300122856, T_sb=0.66, T_se=0.0, steer_range=1.066, speed_range=(-13.9, 50.8),
                accel_range=11.5)


@pytest.mark.parametrize("backend", ["rk4", "euler"])
def test_drift_launch_from_rest_matches_commonroad(backend):
    data = load("single-track-drift/tests/data/launch_reference.json")
    assert int(data["vehicle_id"]) == 2
    model = k.SingleTrackDrift(**BMW_320I, backend=backend)
    accel = float(data["accel"])
    reference = data["states"]
    v_end = reference[60][3]
    state = k.State(0, speed=0.0)
    wf = wr = None
    for i in range(1, 61):
        state, wf, wr, a, d = model.step(state, wf, wr, accel, 0.0)
        assert (a, d) == (accel, 0.0)
        assert wf >= 0 and wr >= 0
        assert abs(state.speed - reference[i][3]) <= 0.01 * v_end, (i, state.speed, reference[i][3])
    assert abs(state.speed - v_end) / v_end < 0.01
