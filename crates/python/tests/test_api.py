"""The tactics2d-shaped API: signatures, return shapes, State, and tactics2d interoperation."""

import copy
import inspect
import math

import pytest

import kinetics2d as k
from kinetics2d import physics


def test_physics_module_mirrors_tactics2d():
    assert physics.SingleTrackKinematics is k.SingleTrackKinematics
    assert physics.PointMass is k.PointMass


def test_constructor_defaults_are_the_seeds():
    pm = k.PointMass()
    assert (pm.speed_range, pm.accel_range, pm.interval, pm.delta_t, pm.backend) == (None, None, 100, 5, "newton")
    stk = k.SingleTrackKinematics(1.2, 1.6)
    assert (stk.lf, stk.lr, stk.wheel_base, stk.steer_range, stk.interval, stk.delta_t, stk.backend) == (
        1.2, 1.6, 1.2 + 1.6, None, 100, 5, "rk4")
    std = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6)
    assert (std.mu, std.I_z, std.cf, std.cr) == (0.7, 1500.0, 20.89, 20.89)
    drift = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6)
    assert (drift.radius, drift.T_sb, drift.T_se, drift.I_z, drift.I_yw) == (0.344, 0.76, 1.0, 1500.0, 1.7)
    assert "interval=100" in inspect.signature(k.SingleTrackKinematics).__str__()


def test_constructors_take_0_1_9s_positional_order():
    # tactics2d 0.1.9: SingleTrackKinematics(lf, lr, mu, steer_range, ...), and
    # SingleTrackDynamics(lf, lr, mass, mass_height, mu, friction_ellipse, I_z, cf, cr, ...).
    stk = k.SingleTrackKinematics(2.0, 2.0, None, 0.5)
    assert (stk.mu, stk.steer_range, stk.speed_range) == (None, (-0.5, 0.5), None)
    assert k.SingleTrackKinematics(2.0, 2.0, 0.85).mu == 0.85
    std = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.5, 0.6, True, 1600.0)
    assert (std.mu, std.friction_ellipse, std.I_z) == (0.6, True, 1600.0)
    assert k.SingleTrackDynamics(1.4, 1.4, 1500, 0.5).friction_ellipse is False
    with pytest.raises(ValueError, match="mu"):
        k.SingleTrackKinematics(2.0, 2.0, -0.5)
    with pytest.raises(TypeError, match="friction_ellipse"):
        k.SingleTrackDynamics(1.4, 1.4, 1500, 0.5, friction_ellipse="yes")


def test_grip_limit_caps_the_yaw_rate():
    # 15 m/s at a 0.4 rad steer wants about 2.2 rad/s; mu g / v = 0.85 * 9.81 / 15 = 0.556.
    capped = k.SingleTrackKinematics(1.4, 1.4, 0.85, steer_range=0.5)
    free = k.SingleTrackKinematics(1.4, 1.4, steer_range=0.5)
    s = k.State(0, speed=15.0)
    a, b = capped.step(s, 0.0, 0.4)[0], free.step(s, 0.0, 0.4)[0]
    assert abs(a.heading - 0.85 * 9.81 / 15.0 * 0.1) < 1e-12
    assert b.heading > 3 * a.heading


def test_ranges_follow_the_lenient_rule():
    assert k.PointMass(speed_range=5).speed_range == (0.0, 5.0)  # an int is a number here
    assert k.PointMass(speed_range=(-5, 5)).speed_range == (0.0, 5.0)
    assert k.PointMass(speed_range=(5, 2)).speed_range is None
    assert k.SingleTrackKinematics(1, 1, steer_range=0.5).steer_range == (-0.5, 0.5)
    assert k.SingleTrackKinematics(1, 1, speed_range=[-3, 20]).speed_range == (-3.0, 20.0)
    assert k.SingleTrackKinematics(1, 1, accel_range=-1.0).accel_range is None
    assert k.SingleTrackKinematics(1, 1, delta_t=0).delta_t == 1
    assert k.SingleTrackKinematics(1, 1, interval=3, delta_t=200).delta_t == 3


def test_step_return_shapes():
    s = k.State(0, speed=5.0)
    out = k.PointMass(accel_range=1.0).step(s, (3.0, 4.0))
    assert isinstance(out, k.State) and out.frame == 100
    assert math.isclose(math.hypot(out.ax, out.ay), 1.0)
    state, accel, delta = k.SingleTrackKinematics(1.4, 1.4, steer_range=0.2).step(s, 1.0, 0.5)
    assert (state.frame, accel, delta) == (100, 1.0, 0.2)
    state, accel, delta = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6).step(s, 1.0, 0.1, interval=33)
    assert state.frame == 33 and state.yaw_rate is not None and state.slip_angle is not None
    state, wf, wr, accel, delta = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6).step(s, 5 / 0.344, 5 / 0.344, 1.0, 0.0)
    assert state.frame == 100 and wf > 0 and wr > 0 and (accel, delta) == (1.0, 0.0)
    assert (state.omega_front, state.omega_rear) == (wf, wr)
    state2 = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6).step(s, None, None, 1.0, 0.0)[0]
    assert state2.frame == 100 and state2.speed > 5.0


def test_verify_own_trajectory():
    m = k.SingleTrackKinematics(1.4, 1.4, steer_range=0.5, speed_range=(0, 30), accel_range=(-8, 3))
    states = [k.State(0, speed=10.0)]
    for i in range(20):
        states.append(m.step(states[-1], 2.0, 0.4 * math.sin(i / 3))[0])
    assert m.verify_states(states) is True
    assert m.verify_state(states[5], states[4]) is True
    teleport = k.State(states[5].frame, x=states[5].x + 50, y=states[5].y, heading=states[5].heading, speed=states[5].speed)
    assert m.verify_state(teleport, states[4]) is False
    assert m.verify_states(states[:5] + [teleport]) is False


def test_state_fields_and_defaults():
    s = k.State(10, x=1, y=2, heading=math.pi / 2, speed=3)
    assert (s.frame, s.x, s.y, s.location) == (10, 1.0, 2.0, (1.0, 2.0))
    assert math.isclose(s.vy, 3.0) and abs(s.vx) < 1e-15
    assert (s.accel, s.yaw_rate, s.slip_angle) == (0.0, None, None)
    v = k.State(0, vx=3, vy=4)
    assert v.speed == 5.0 and v.velocity == (3.0, 4.0)
    a = k.State(0, accel=-2.0)
    assert a.accel == -2.0 and a.acceleration == (-2.0, 0.0)
    s.yaw_rate = 0.1
    s.x = 7.0
    assert (s.yaw_rate, s.x) == (0.1, 7.0)
    c = copy.copy(s)
    assert c == s and c is not s
    assert "yaw_rate=0.1" in repr(s)


def test_tactics2d_state_round_trip(tactics2d_state):
    t = tactics2d_state(40, x=1.0, y=2.0, heading=0.3, speed=4.0, accel=-1.5, yaw_rate=0.2, slip_angle=0.01)
    s = k.State.from_tactics2d(t)
    assert (s.frame, s.x, s.y, s.heading, s.speed, s.accel, s.yaw_rate, s.slip_angle) == (
        40, 1.0, 2.0, 0.3, 4.0, -1.5, 0.2, 0.01)
    back = s.to_tactics2d()
    assert isinstance(back, tactics2d_state)
    assert (back.frame, back.x, back.y, back.heading, back.speed, back.yaw_rate) == (40, 1.0, 2.0, 0.3, 4.0, 0.2)


def test_models_take_tactics2d_states(tactics2d_state):
    m = k.SingleTrackKinematics(1.4, 1.4)
    ours = m.step(k.State(0, heading=0.2, speed=8.0), 1.0, 0.1)[0]
    theirs = m.step(tactics2d_state(0, heading=0.2, speed=8.0), 1.0, 0.1)[0]
    assert type(theirs) is tactics2d_state  # type in, type out (test_tactics2d_state.py)
    assert k.State.from_tactics2d(theirs) == ours
    pm = k.PointMass()
    out = pm.step(tactics2d_state(0, vx=1.0, vy=0.5), (0.1, 0.0))
    assert type(out) is tactics2d_state
    assert k.State.from_tactics2d(out) == pm.step(k.State(0, vx=1.0, vy=0.5), (0.1, 0.0))


def test_verify_states_takes_a_tactics2d_trajectory(tactics2d_state):
    from tactics2d.participant.trajectory import Trajectory

    m = k.SingleTrackKinematics(1.4, 1.4, steer_range=0.5, speed_range=(0, 30), accel_range=(-8, 3))
    traj = Trajectory(0, fps=10)
    s = k.State(0, speed=5.0)
    for _ in range(10):
        traj.add_state(s.to_tactics2d())
        s = m.step(s, 1.0, 0.2)[0]
    assert m.verify_states(traj) is True


def test_tactics2d_is_not_imported_by_kinetics2d():
    import subprocess
    import sys

    code = "import sys, kinetics2d; kinetics2d.State(0); print('tactics2d' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_bench_runs_and_times_every_model(capsys):
    from kinetics2d import bench

    results = bench.main(["--quick"])
    assert set(results) == {"PointMass", "SingleTrackKinematics", "SingleTrackDynamics", "SingleTrackDrift"}
    # The bench runs and reports positive, finite times (its speed is measured by the bench
    # itself, not asserted here: the machine and the build vary).
    for ours, batch, _ in results.values():
        assert 0 < ours < math.inf and 0 < batch < math.inf
    assert "SingleTrackDrift" in capsys.readouterr().out
