"""tactics2d 0.1.9 itself on kinetics2d's physics (``kinetics2d.tactics2d.install()``): its
vehicles, its trajectories, its ``ParkingEnv`` and ``RacingEnv``. Skipped without tactics2d
(the Python CI venv installs ``tactics2d==0.1.9``, a test-only dependency).

Every physics call an environment makes is recorded and replayed, one call at a time from the
same input state, through tactics2d 0.1.9's own model built with the environment's keywords:
the two agree to 1e-9 relative (x, y, heading, speed; measured: at most 2.2e-16) except in the
calls where tactics2d clips the speed, row K1 of docs/deviations.md: ParkingEnv's ±0.5 m/s
limit. There tactics2d's RK4 stages run past the limit by up to ``|a|·h`` before the clip, so it
travels up to ``|a|·h·T/2`` further per call (5e-4 m at 2 m/s², h = 5 ms, T = 100 ms; measured
5.0e-4 m, 74 and 90 such calls of 200 in two runs) and turns up to 1.0e-4 rad more; the speeds
are equal. The environments' actions
are ``np.float32`` (``action_space.sample()``, float32 policies): tactics2d 0.1.9 then computes
part of its step in float32 (numpy 2 promotion, NEP 50; up to 4.9e-6 relative measured, row Y5), so
its model is replayed with the same action values as Python floats, and kinetics2d is shown to
read a float32 action exactly.

The environments are not reproducible from run to run (their map generators), so calls are
compared, not episodes.
"""

import math
import os

import numpy as np
import pytest

import kinetics2d as k

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")  # pygame renders off screen
os.environ.setdefault("SDL_AUDIODRIVER", "dummy")

physics = pytest.importorskip("tactics2d.physics")
import tactics2d  # noqa: E402
from tactics2d.participant.element import Vehicle  # noqa: E402
from tactics2d.participant.element.participant_base import ParticipantBase  # noqa: E402
from tactics2d.participant.trajectory import State, Trajectory  # noqa: E402

import kinetics2d.tactics2d as kt  # noqa: E402
from conftest import heading_err, rel_err  # noqa: E402

THEIRS = kt.originals()


@pytest.fixture
def installed():
    with kt.installed():
        yield


def medium_car(**kwargs):
    vehicle = Vehicle(0, "medium_car", **kwargs)
    vehicle.load_from_template("medium_car")
    return vehicle


def test_verified_add_state_of_0_1_9_fails_whatever_the_physics():
    """0.1.9's ``Vehicle.add_state`` with ``verify=True`` calls ``Trajectory.current_state`` and
    ``Trajectory.append_state``, which do not exist: an ``AttributeError`` with tactics2d's own
    model as with ours. The vehicle test below therefore verifies through tactics2d's
    ``ParticipantBase._verify_state`` (what that branch means to call) and
    ``bind_trajectory``, and adds through ``ParticipantBase.add_state``."""
    if tactics2d.__version__ != "0.1.9":
        pytest.skip("a tactics2d other than 0.1.9")
    for model_class in (THEIRS["SingleTrackKinematics"], k.SingleTrackKinematics):
        vehicle = medium_car()
        vehicle.physics_model, vehicle.verify = vehicle.build_physics_model(model_class), True
        vehicle.reset(State(0, speed=5.0))
        state = vehicle.physics_model.step(vehicle.current_state, 1.0, 0.1)[0]
        with pytest.raises(AttributeError, match="current_state"):
            vehicle.add_state(state)


def vehicle_action(i):
    """A smooth drive: accelerating, braking and steering both ways, inside medium_car's ranges."""
    return 1.5 * math.sin(i / 9), 0.35 * math.sin(i / 13)


@pytest.mark.parametrize("name", ["SingleTrackKinematics", "SingleTrackDynamics", "SingleTrackDrift"])
def test_vehicle_drives_200_steps_through_add_state_with_verification(name):
    vehicle = medium_car()
    extra = dict(I_z=1538.85) if name != "SingleTrackKinematics" else {}  # 0.1.9's default (D9)
    # tactics2d 0.1.9's own model, built by the same vehicle method from the same template
    # before installing (while installed, build_physics_model's issubclass tests see ours).
    reference = vehicle.build_physics_model(THEIRS[name], **extra) if name != "SingleTrackDrift" else None
    with kt.installed():
        drive_vehicle(vehicle, name, extra, reference)


def drive_vehicle(vehicle, name, extra, reference):
    # The installed class, as tactics2d's own code sees it; kinematics also by default.
    model_class = getattr(physics, name)
    assert model_class is getattr(k, name)
    model = vehicle.build_physics_model(model_class, **extra)
    if name == "SingleTrackKinematics":
        assert type(vehicle.build_physics_model()) is k.SingleTrackKinematics
    assert type(model) is model_class and isinstance(model, physics.PhysicsModelBase)
    vehicle.physics_model, vehicle.verify = model, True
    vehicle.reset(State(0, x=3.0, y=-1.0, heading=0.2, speed=6.0, yaw_rate=0.0, slip_angle=0.0))
    worst = 0.0
    for i in range(200):
        accel, steer = vehicle_action(i)
        current = vehicle.current_state
        if name == "SingleTrackDrift":
            state = model.step(current, None, None, accel, steer)[0]
        else:
            state, applied_accel, applied_steer = model.step(current, accel, steer)
        assert type(state) is State and state.frame == 100 * (i + 1)
        assert vehicle._verify_state(state) is True  # tactics2d's per-state check, on our model
        ParticipantBase.add_state(vehicle, state)  # Trajectory.add_state: only a tactics2d State passes
        if reference is not None:
            theirs, t_accel, t_steer = reference.step(current, accel, steer)
            assert (float(t_accel), float(t_steer)) == (applied_accel, applied_steer)
            err = max(rel_err(state.x, theirs.x), rel_err(state.y, theirs.y),
                      heading_err(state.heading, theirs.heading), rel_err(state.speed, theirs.speed))
            if name == "SingleTrackDynamics":
                err = max(err, rel_err(state.yaw_rate, theirs.yaw_rate), rel_err(state.slip_angle, theirs.slip_angle))
            assert err <= 1e-9, (i, err)
            worst = max(worst, err)
    assert len(vehicle.trajectory) == 201 and vehicle.current_state.frame == 20000
    assert min(s.speed for s in vehicle.get_states()) > 2.0  # the well-conditioned regime
    # tactics2d's trajectory check: binding with verify=True keeps a valid trajectory ...
    trajectory = vehicle.trajectory
    vehicle.bind_trajectory(trajectory)
    assert vehicle.trajectory is trajectory
    # ... and replaces an infeasible one (a 30 m jump) by an empty one.
    bad = Trajectory(1)
    for frame in trajectory.frames[:50]:
        bad.add_state(trajectory.get_state(frame))
    last = trajectory.get_state(trajectory.frames[50])
    bad.add_state(State(last.frame, x=last.x + 30.0, y=last.y, heading=last.heading, speed=last.speed))
    vehicle.bind_trajectory(bad)
    assert len(vehicle.trajectory) == 0


def test_vehicle_kinematics_with_mu():
    vehicle = medium_car()
    theirs = vehicle.build_physics_model(THEIRS["SingleTrackKinematics"], mu=0.3)
    with kt.installed():
        ours = vehicle.build_physics_model(physics.SingleTrackKinematics, mu=0.3)
    state = State(0, speed=15.0)
    for i in range(50):  # 15 m/s at 0.35 rad wants about 31 m/s² of lateral acceleration: mu g is 2.9
        a, b = ours.step(state, 0.0, 0.35)[0], theirs.step(state, 0.0, 0.35)[0]
        assert max(rel_err(a.x, b.x), rel_err(a.y, b.y), heading_err(a.heading, b.heading)) <= 1e-9
        state = b


def test_vehicle_dynamics_with_friction_ellipse():
    vehicle = medium_car()
    theirs = vehicle.build_physics_model(THEIRS["SingleTrackDynamics"], I_z=1538.85, friction_ellipse=True)
    with kt.installed():
        ours = vehicle.build_physics_model(physics.SingleTrackDynamics, I_z=1538.85, friction_ellipse=True)
    state = State(0, speed=15.0, yaw_rate=0.0, slip_angle=0.0)
    for i in range(50):
        a, b = ours.step(state, 2.5, 0.15)[0], theirs.step(state, 2.5, 0.15)[0]
        assert max(rel_err(a.x, b.x), rel_err(a.y, b.y), rel_err(a.yaw_rate, b.yaw_rate)) <= 1e-9
        state = b


def test_0_1_9_positional_order():
    theirs = THEIRS["SingleTrackKinematics"](2.0, 2.0, None, 0.5)  # lf, lr, mu, steer_range
    ours = k.SingleTrackKinematics(2.0, 2.0, None, 0.5)
    assert (ours.steer_range, ours.speed_range) == (tuple(theirs.steer_range), None)
    theirs = THEIRS["SingleTrackDynamics"](1.4, 1.4, 1500, 0.5, 0.6, False, 1600.0)  # mu, friction_ellipse, I_z
    ours = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.5, 0.6, False, 1600.0)
    assert (ours.mu, ours.I_z) == (theirs.mu, theirs.I_z) == (0.6, 1600.0)


class Recorder:
    """Stands in for an environment's physics model: records each ``step`` call (arguments and
    result) and passes it on."""

    def __init__(self, model):
        self.model, self.calls = model, []

    def step(self, state, accel, delta, interval=None):
        out = self.model.step(state, accel, delta, interval)
        self.calls.append((state, accel, delta, interval, out))
        return out

    def __getattr__(self, name):
        return getattr(self.model, name)


def drive(env, steps, seed):
    """``steps`` environment steps: sampled actions, then blocks of full throttle and full brake
    (which ride the speed limits); a finished episode is reset. Returns the recorder."""
    env.reset(seed=seed)
    env.action_space.seed(seed)
    agent = env.scenario_manager.agent
    recorder = Recorder(agent.physics_model)
    agent.physics_model = recorder
    low, high = env.action_space.low, env.action_space.high
    for i in range(steps):
        if i < steps // 2:
            action = env.action_space.sample()
        else:
            accel = high[1] if (i // 12) % 2 == 0 else low[1]
            action = np.array([env.action_space.sample()[0], accel], dtype=np.float32)
        observation, reward, terminated, truncated, info = env.step(action)
        assert type(info["state"]) is State and info["state"] is agent.current_state
        assert np.asarray(observation).size > 0 and math.isfinite(reward)
        if terminated or truncated:
            env.reset(seed=seed + i)
    return recorder


def replay(recorder, kwargs):
    """Each recorded call through tactics2d 0.1.9's model built with ``kwargs``: ``(the worst
    relative error over the calls tactics2d does not clip, their count, the clipped calls'
    (position m, heading rad, speed) differences, each checked against its bound, and the
    largest relative difference in x, y of tactics2d's step given the float32 action itself
    against its step given the same value as a float)``."""
    theirs = THEIRS["SingleTrackKinematics"](**kwargs)
    ours = recorder.model
    lo, hi = ours.speed_range
    h, wheel_base = ours.delta_t / 1000, ours.lf + ours.lr
    worst, n, clipped, float32 = 0.0, 0, [], 0.0
    for state, accel, delta, interval, (out, applied_accel, applied_delta) in recorder.calls:
        assert type(state) is State and type(out) is State
        assert type(accel) is np.float32  # what the environments pass
        # kinetics2d reads a float32 exactly: the same result as the value given as a float.
        again = ours.step(state, float(accel), float(delta), interval)
        assert vars(again[0]) == vars(out) and again[1:] == (applied_accel, applied_delta)
        t_out, t_accel, t_delta = theirs.step(state, float(accel), float(delta), interval)
        t32 = theirs.step(state, accel, delta, interval)[0]  # tactics2d given the float32 itself (Y5)
        float32 = max(float32, rel_err(t32.x, t_out.x), rel_err(t32.y, t_out.y))
        assert out.frame == t_out.frame and (applied_accel, applied_delta) == (float(t_accel), float(t_delta))
        period = (interval or ours.interval) / 1000
        end = state.speed + applied_accel * period
        if lo <= end <= hi:
            err = max(rel_err(out.x, t_out.x), rel_err(out.y, t_out.y),
                      heading_err(out.heading, t_out.heading), rel_err(out.speed, t_out.speed))
            assert err <= 1e-9, (state.frame, err)
            worst, n = max(worst, err), n + 1
        else:  # K1: tactics2d's RK4 overshoots the limit inside each sub-step, then clips
            travel = abs(applied_accel) * h * period / 2
            beta = math.atan(ours.lr / wheel_base * math.tan(applied_delta))
            turn = travel * abs(math.tan(applied_delta) * math.cos(beta) / wheel_base)
            diff = (math.hypot(out.x - t_out.x, out.y - t_out.y), heading_err(out.heading, t_out.heading),
                    abs(out.speed - t_out.speed))
            assert diff[0] <= travel * 1.01 + 1e-12 and diff[1] <= turn * 1.01 + 1e-12 and diff[2] <= 1e-12, (
                state.frame, diff, travel, turn)
            clipped.append(diff)
    return worst, n, clipped, float32


def build_env(env_class, module):
    """An environment built with kinetics2d installed, and the keywords it gave the model
    (recorded by the class the environment module looks up while the environment is built)."""
    recorded = {}
    ours = module.SingleTrackKinematics
    assert ours is k.SingleTrackKinematics

    def recording(**kwargs):
        recorded.update(kwargs)
        return ours(**kwargs)

    module.SingleTrackKinematics = recording
    try:
        env = env_class(render_mode="none")
    finally:
        module.SingleTrackKinematics = ours
    assert type(env.scenario_manager.agent.physics_model) is k.SingleTrackKinematics
    return env, recorded


def drive_200_and_replay(env_class, module, seed):
    """200 steps of the environment built by ``build_env`` (closed after), then every physics
    call replayed: ``(kwargs, replay(...))``."""
    env, kwargs = build_env(env_class, module)
    try:
        recorder = drive(env, 200, seed=seed)
    finally:
        env.close()
    assert len(recorder.calls) == 200
    return kwargs, replay(recorder, kwargs)


@pytest.mark.filterwarnings("ignore")
def test_parking_env_200_steps_and_every_physics_call_replayed(installed):
    from tactics2d.envs import ParkingEnv, parking

    kwargs, (worst, n, clipped, float32) = drive_200_and_replay(ParkingEnv, parking, seed=7)
    assert kwargs["speed_range"] == (-0.5, 0.5)
    assert n >= 50 and worst <= 1e-9
    assert clipped, "the full-throttle blocks ride the ±0.5 m/s limit"
    assert 1e-9 < float32 < 1e-4  # Y5: tactics2d computes in float32 given a float32 (4.9e-6 measured)


@pytest.mark.filterwarnings("ignore")
def test_racing_env_200_steps_and_every_physics_call_replayed(installed):
    from tactics2d.envs import RacingEnv, racing

    _, (worst, n, clipped, float32) = drive_200_and_replay(RacingEnv, racing, seed=11)
    assert n == 200 - len(clipped) and n >= 150 and worst <= 1e-9
    assert 1e-9 < float32 < 1e-4  # Y5 (1.9e-6 measured)


@pytest.mark.filterwarnings("ignore")
def test_env_bench_times_both_physics(capsys):
    from kinetics2d import bench

    results = bench.main(["--tactics2d-env", "--steps", "5", "--rounds", "1"])
    assert set(results) == {"ParkingEnv", "RacingEnv"}
    for rows in results.values():
        assert set(rows) == {"tactics2d", "kinetics2d"}
        for parts in rows.values():
            assert 0 < parts["physics call"] <= parts["physics"] * 5 + 1e-9
            assert 0 < sum(parts[p] for p in bench.ENV_PARTS) < parts["step"]
    assert "with kinetics2d: env steps" in capsys.readouterr().out
    assert not kt.is_installed()


def test_state_bench_times_both_kinds(capsys):
    from kinetics2d import bench

    results = bench.main(["--tactics2d-state", "--quick"])
    assert set(bench.SCENARIOS) <= set(results)
    # Positive, finite times for both kinds of state (the figures are the bench's output, not
    # something a test asserts: the machine and the build vary).
    assert all(0 < ours < math.inf and 0 < theirs < math.inf for ours, theirs in results.values())
    assert "State.from_tactics2d(t)" in capsys.readouterr().out
