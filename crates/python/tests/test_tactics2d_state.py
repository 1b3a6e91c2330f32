"""Type in, type out: a step given a tactics2d ``State`` returns a tactics2d ``State`` with every
field tactics2d reads; given a ``kinetics2d.State`` (or a look-alike object), a
``kinetics2d.State``. ``verify_state`` and ``verify_states`` take tactics2d states and
trajectories. The tests that need tactics2d skip without it; tactics2d is never imported by
kinetics2d itself.
"""

import math
import subprocess
import sys
import types

import pytest

import kinetics2d as k

# The fields tactics2d's State.__init__ puts in the instance dictionary, in its order.
TACTICS2D_FIELDS = ["frame", "x", "y", "heading", "vx", "vy", "_speed", "ax", "ay", "_accel", "yaw_rate",
                    "slip_angle", "_cached_speed", "_cached_velocity", "_cached_accel", "_cached_acceleration"]


def models():
    """One model of each class with ranges, and a step function taking (model, state, i)."""
    return {
        "PointMass": (k.PointMass(speed_range=8.0, accel_range=2.0),
                      lambda m, s, i: m.step(s, (0.8 * math.cos(i / 4), 0.5 * math.sin(i / 3)))),
        "SingleTrackKinematics": (
            k.SingleTrackKinematics(1.3, 1.5, steer_range=0.5, speed_range=(-5, 30), accel_range=(-8, 3)),
            lambda m, s, i: m.step(s, 2.0 * math.sin(i / 5), 0.4 * math.sin(i / 7))[0]),
        "SingleTrackDynamics": (
            k.SingleTrackDynamics(1.3, 1.5, 1500, 0.6, steer_range=0.5, speed_range=(0, 30), accel_range=(-8, 3)),
            lambda m, s, i: m.step(s, 1.5 * math.sin(i / 5), 0.2 * math.sin(i / 7))[0]),
        "SingleTrackDrift": (
            k.SingleTrackDrift(1.2, 1.4, 1100, 0.6, steer_range=0.5, speed_range=(0, 40), accel_range=(-8, 3)),
            lambda m, s, i: m.step(s, None, None, 1.0, 0.1 * math.sin(i / 7))[0]),
    }


START = dict(x=1.0, y=-2.0, heading=0.3, speed=6.0)


@pytest.mark.parametrize("name", list(models()))
def test_step_returns_the_type_it_was_given(tactics2d_state, name):
    model, step = models()[name]
    ours, theirs = k.State(0, **START), tactics2d_state(0, **START)
    for i in range(30):
        ours, theirs = step(model, ours, i), step(model, theirs, i)
        assert type(ours) is k.State
        assert type(theirs) is tactics2d_state
        # The same numbers, bit for bit, over a chain of steps (the conversion loses nothing).
        assert k.State.from_tactics2d(theirs) == ours, (name, i)


@pytest.mark.parametrize("name", list(models()))
def test_returned_tactics2d_state_has_every_field(tactics2d_state, name):
    from tactics2d.participant.trajectory import Trajectory

    model, step = models()[name]
    ours = step(model, step(model, k.State(0, **START), 0), 1)
    theirs = step(model, step(model, tactics2d_state(0, **START), 0), 1)
    fields = vars(theirs)
    assert list(fields)[:len(TACTICS2D_FIELDS)] == TACTICS2D_FIELDS
    assert type(fields["frame"]) is int and fields["frame"] == 200
    for key in ["x", "y", "heading", "vx", "vy", "_speed", "ax", "ay", "_accel"]:
        assert type(fields[key]) is float, key
    assert all(fields[key] is None for key in TACTICS2D_FIELDS[-4:])
    # tactics2d's own properties read our values.
    assert theirs.location == (ours.x, ours.y)
    assert theirs.speed == ours.speed
    assert theirs.velocity == (ours.vx, ours.vy)
    assert theirs.acceleration == (ours.ax, ours.ay)
    assert theirs._accel == ours.accel  # signed; tactics2d's `accel` property is the norm (Y3)
    assert theirs.accel == pytest.approx(abs(ours.accel), rel=1e-12, abs=1e-15)
    assert (theirs.yaw_rate, theirs.slip_angle) == (ours.yaw_rate, ours.slip_angle)
    if name in ("SingleTrackDynamics", "SingleTrackDrift", "SingleTrackKinematics"):
        assert theirs.yaw_rate is not None and theirs.slip_angle is not None
    if name == "SingleTrackDrift":
        # The wheel speeds ride along as extra attributes and are read back.
        assert (theirs.omega_front, theirs.omega_rear) == (ours.omega_front, ours.omega_rear)
        assert ours.omega_front is not None
    else:
        assert "omega_front" not in fields
    # tactics2d's trajectory accepts it (it refuses anything but its own State).
    traj = Trajectory(0)
    traj.add_state(tactics2d_state(0, **START))
    traj.add_state(theirs)
    assert traj.last_state is theirs


def test_tactics2d_fields_are_read_as_tactics2d_means_them(tactics2d_state):
    # Velocity only: the speed is its norm; the signed raw `_accel`, not the `accel` norm.
    s = k.State.from_tactics2d(tactics2d_state(5, x=1.0, vx=3.0, vy=4.0, accel=-2.0))
    assert (s.frame, s.x, s.speed, s.velocity, s.accel) == (5, 1.0, 5.0, (3.0, 4.0), -2.0)
    # Yaw rate and slip angle are carried into the dynamic model.
    m = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6)
    given = dict(heading=0.1, speed=8.0, yaw_rate=0.3, slip_angle=-0.02)
    a = m.step(tactics2d_state(0, **given), 0.5, 0.1)[0]
    b = m.step(k.State(0, **given), 0.5, 0.1)[0]
    assert k.State.from_tactics2d(a) == b
    c = m.step(k.State(0, heading=0.1, speed=8.0), 0.5, 0.1)[0]  # None: the kinematic start
    assert c != b
    # A value tactics2d would have coerced, set behind its back, is a TypeError naming it.
    bad = tactics2d_state(0)
    object.__setattr__(bad, "x", "far")
    with pytest.raises(TypeError, match=r"state\.x must be a number"):
        m.step(bad, 0.0, 0.0)
    with pytest.raises(TypeError, match=r"last_state\.heading must be a number"):
        worse = tactics2d_state(0)
        object.__setattr__(worse, "heading", [1.0])
        m.verify_state(tactics2d_state(100), worse)


def test_to_tactics2d_matches_what_a_step_returns(tactics2d_state):
    m = k.SingleTrackKinematics(1.4, 1.4)
    ours = m.step(k.State(0, **START), 1.0, 0.1)[0]
    theirs = m.step(tactics2d_state(0, **START), 1.0, 0.1)[0]
    assert vars(ours.to_tactics2d()) == vars(theirs)
    assert type(ours.to_tactics2d()) is tactics2d_state


def test_a_subclass_of_tactics2d_state_gets_a_tactics2d_state(tactics2d_state):
    class Tagged(tactics2d_state):
        pass

    m = k.SingleTrackKinematics(1.4, 1.4)
    out = m.step(Tagged(0, **START), 1.0, 0.1)[0]
    assert type(out) is tactics2d_state
    assert k.State.from_tactics2d(out) == m.step(k.State(0, **START), 1.0, 0.1)[0]


def test_the_kind_of_one_call_does_not_leak_into_the_next(tactics2d_state):
    m = k.SingleTrackKinematics(1.4, 1.4)
    theirs, ours = tactics2d_state(0, **START), k.State(0, **START)
    assert type(m.step(theirs, 1.0, 0.1)[0]) is tactics2d_state
    assert type(m.step(ours, 1.0, 0.1)[0]) is k.State
    # verify_state reads two tactics2d states and returns a bool; the next step gets ours.
    m.verify_state(m.step(theirs, 1.0, 0.1)[0], theirs)
    assert type(m.step(ours, 1.0, 0.1)[0]) is k.State
    # A failed step after reading a tactics2d state: the next one with ours returns ours.
    with pytest.raises(TypeError):
        m.step(theirs, "fast", 0.1)
    assert type(m.step(ours, 1.0, 0.1)[0]) is k.State
    assert type(k.PointMass().step(ours, (0.0, 0.0))) is k.State
    # A look-alike (not a tactics2d State) gets ours, even right after a tactics2d step.
    m.step(theirs, 1.0, 0.1)
    look = types.SimpleNamespace(frame=0, x=1.0, y=-2.0, heading=0.3, speed=6.0)
    assert type(m.step(look, 1.0, 0.1)[0]) is k.State


@pytest.mark.parametrize("name", list(models()))
def test_verify_takes_tactics2d_states_and_trajectories(tactics2d_state, name):
    from tactics2d.participant.trajectory import Trajectory

    model, step = models()[name]
    states, ours = [tactics2d_state(0, **START)], [k.State(0, **START)]
    for i in range(20):
        states.append(step(model, states[-1], i))
        ours.append(step(model, ours[-1], i))
    assert model.verify_state(states[5], states[4]) is model.verify_state(ours[5], ours[4]) is True
    traj = Trajectory(0, fps=10)
    for s in states:
        traj.add_state(s)
    assert model.verify_states(traj) is True
    assert model.verify_states(states) is True
    # A teleport is refused in tactics2d's types as in ours.
    jump = tactics2d_state(states[6].frame, x=states[6].x + 40.0, y=states[6].y, heading=states[6].heading,
                           speed=states[6].speed)
    assert model.verify_state(jump, states[5]) is False
    bad = Trajectory(1, fps=10)
    for s in states[:6] + [jump]:
        bad.add_state(s)
    assert model.verify_states(bad) is False


def test_look_alikes_work_without_tactics2d_and_nothing_imports_it():
    code = """
import sys, types, kinetics2d as k
m = k.SingleTrackKinematics(1.4, 1.4)
look = types.SimpleNamespace(frame=0, x=1.0, y=2.0, heading=0.3, speed=4.0)
out = m.step(look, 1.0, 0.1)[0]
assert type(out) is k.State and out.frame == 100
assert m.verify_state(out, look) in (True, False)
print('tactics2d' in sys.modules)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
