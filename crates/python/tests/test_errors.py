"""Bad arguments raise TypeError or ValueError naming the parameter; nothing crashes."""

import math

import numpy as np
import pytest

import kinetics2d as k

NAN = float("nan")


def kin(**kw):
    return k.SingleTrackKinematics(lf=1.4, lr=1.4, **kw)


@pytest.mark.parametrize(
    "make,error,field",
    [
        (lambda: kin(steer_range="wide"), TypeError, "steer_range"),
        (lambda: kin(speed_range=(1, 2, 3)), TypeError, "speed_range"),
        (lambda: kin(accel_range=(0, "x")), TypeError, "accel_range"),
        (lambda: kin(speed_range=(0, NAN)), ValueError, "speed_range"),
        (lambda: kin(interval=0), ValueError, "interval"),
        (lambda: kin(interval=-5), ValueError, "interval"),
        (lambda: kin(interval=2.5), TypeError, "interval"),
        (lambda: kin(delta_t=1.5), TypeError, "delta_t"),
        (lambda: kin(backend="newton"), ValueError, "backend"),
        (lambda: k.SingleTrackKinematics(lf="a", lr=1.4), TypeError, "lf"),
        (lambda: k.SingleTrackKinematics(lf=1.4, lr=-1.0), ValueError, "lr"),
        (lambda: k.SingleTrackKinematics(lf=math.inf, lr=1.0), ValueError, "lf"),
        (lambda: k.PointMass(backend="rk4"), ValueError, "backend"),
        (lambda: k.PointMass(speed_range=[1.0]), TypeError, "speed_range"),
        (lambda: k.SingleTrackDynamics(1.4, 1.4, mass=-1500, mass_height=0.6), ValueError, "mass"),
        (lambda: k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, I_z="big"), TypeError, "I_z"),
        (lambda: k.SingleTrackDrift(1.2, 1.4, 1100, 0.6, radius=0.0), ValueError, "radius"),
        (lambda: k.SingleTrackDrift(1.2, 1.4, 1100, 0.6, tire="pacejka"), TypeError, "tire"),
        (lambda: k.SingleTrackDrift(1.2, 1.4, 1100, 0.6, tire={"p_cx1": "x"}), TypeError, "p_cx1"),
        (lambda: k.State(frame=1.5), TypeError, "frame"),
        (lambda: k.State(x="a"), TypeError, "x"),
    ],
)
def test_constructor_errors_name_the_field(make, error, field):
    with pytest.raises(error, match=field):
        make()


def test_missing_required_argument_is_a_type_error():
    with pytest.raises(TypeError, match="lr"):
        k.SingleTrackKinematics(lf=1.4)


@pytest.mark.parametrize(
    "call,error,field",
    [
        (lambda m: m.step(k.State(speed=1.0), "fast", 0.1), TypeError, "accel"),
        (lambda m: m.step(k.State(speed=1.0), 1.0, None), TypeError, "delta"),
        (lambda m: m.step(k.State(speed=1.0), 1.0, NAN), ValueError, "steer"),
        (lambda m: m.step(k.State(x=NAN), 1.0, 0.1), ValueError, "x"),
        (lambda m: m.step(k.State(speed=1.0, yaw_rate=math.inf), 1.0, 0.1), ValueError, "yaw_rate"),
        (lambda m: m.step(k.State(), 1.0, 0.1, interval=0), ValueError, "interval"),
        (lambda m: m.step(k.State(), 1.0, 0.1, interval=3.0), TypeError, "interval"),
        (lambda m: m.step(42, 1.0, 0.1), TypeError, "state"),
        (lambda m: m.verify_state(k.State(0), k.State(0)), ValueError, "interval"),
        (lambda m: m.verify_state(k.State(100), "last"), TypeError, "last_state"),
        (lambda m: m.verify_states([k.State(100), k.State(0)]), ValueError, "frame"),
        (lambda m: m.verify_states(7), TypeError, "trajectory"),
    ],
)
def test_step_errors_name_the_field(call, error, field):
    with pytest.raises(error, match=field):
        call(kin())


def test_point_mass_action_errors():
    m = k.PointMass()
    with pytest.raises(TypeError, match="accel"):
        m.step(k.State(), 1.0)
    with pytest.raises(TypeError, match="accel"):
        m.step(k.State(), (1.0, 2.0, 3.0))
    with pytest.raises(ValueError, match="ay"):
        m.step(k.State(), (1.0, NAN))


def test_drift_wheel_speeds_both_or_neither():
    m = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6)
    with pytest.raises(TypeError, match="omega_wf and omega_wr"):
        m.step(k.State(speed=5.0), 10.0, None, 0.0, 0.0)
    with pytest.raises(ValueError, match="omega_wr"):
        m.step(k.State(speed=5.0), 10.0, NAN, 0.0, 0.0)


def test_huge_inputs_are_errors_not_crashes():
    with pytest.raises(ValueError, match="overflow"):
        kin().step(k.State(speed=1e308), 1e308, 0.1)


def test_batch_errors():
    m = kin()
    cols = [np.zeros(4) for _ in range(4)]
    acc, steer = np.zeros(4), np.zeros(4)
    with pytest.raises(TypeError, match="speed"):
        m.step_batch(cols[0], cols[1], cols[2], [0.0] * 4, acc, steer)
    with pytest.raises(TypeError, match="heading"):
        m.step_batch(cols[0], cols[1], np.zeros(4, dtype=np.float32), cols[3], acc, steer)
    with pytest.raises(ValueError, match="steer has length 3"):
        m.step_batch(*cols, acc, np.zeros(3))
    with pytest.raises(ValueError, match="y"):
        m.step_batch(cols[0], cols[0], cols[2], cols[3], acc, steer)
    frozen = np.zeros(4)
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match="x"):
        m.step_batch(frozen, cols[1], cols[2], cols[3], acc, steer)
    with pytest.raises(ValueError, match="contiguous"):
        m.step_batch(np.zeros(8)[::2], cols[1], cols[2], cols[3], acc, steer)
    bad = np.array([0.0, 0.0, NAN, 0.0])
    before = [c.copy() for c in cols]
    with pytest.raises(ValueError, match="agent 2: accel"):
        m.step_batch(*cols, bad, steer)
    for c, b in zip(cols, before):
        assert np.array_equal(c, b)


STEP_CALLS = [
    (lambda: k.PointMass().step(k.State()), "missing 1 required positional argument: 'accel'"),
    (lambda: k.PointMass().step(), "missing 2 required positional arguments: 'state' and 'accel'"),
    (lambda: k.PointMass().step(k.State(), (0.0, 0.0), 100, 5), "takes from 2 to 3 positional arguments but 4 were given"),
    (lambda: k.PointMass().step(k.State(), (0.0, 0.0), speed=1), "unexpected keyword argument 'speed'"),
    (lambda: k.PointMass().step(k.State(), (0.0, 0.0), 100, interval=100), "multiple values for argument 'interval'"),
    (lambda: k.PointMass().step(k.State(), (0.0, 0.0), state=k.State()), "multiple values for argument 'state'"),
    (lambda: kin().step(k.State(), 1.0), "missing 1 required positional argument: 'delta'"),
    (lambda: kin().step(k.State(), 1.0, 0.1, **{"interval": 10, "bad": 1}), "unexpected keyword argument 'bad'"),
    (lambda: k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6).step(), "missing 3 required positional arguments: 'state', 'accel', and 'delta'"),
    (lambda: k.SingleTrackDrift(1.2, 1.4, 1100, 0.6).step(k.State(), None, None, 1.0), "missing 1 required positional argument: 'delta'"),
]


@pytest.mark.parametrize("call,message", STEP_CALLS)
def test_step_argument_errors_are_cpythons(call, message):
    with pytest.raises(TypeError, match=message):
        call()


def test_step_takes_every_argument_by_keyword():
    s = k.State(0, speed=5.0)
    m = kin()
    assert m.step(s, 1.0, 0.1, 50) == m.step(state=s, accel=1.0, delta=0.1, interval=50)
    assert m.step(s, 1.0, 0.1) == m.step(s, delta=0.1, accel=1.0, interval=None)
    name = "".join(["inter", "val"])  # a keyword that is not an interned string
    assert m.step(s, 1.0, 0.1, **{name: 50}) == m.step(s, 1.0, 0.1, 50)
    pm = k.PointMass()
    assert pm.step(s, [1.0, 2.0]) == pm.step(accel=(1.0, 2.0), state=s)
    assert pm.step(s, (1, 2), interval=100) == pm.step(s, (1.0, 2.0))
    drift = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6)
    assert drift.step(s, None, None, 1.0, 0.0, 40)[0] == drift.step(
        s, omega_wf=None, omega_wr=None, delta=0.0, accel=1.0, interval=40)[0]
    import inspect
    assert str(inspect.signature(k.PointMass.step)) == "(self, /, state, accel, interval=None)"
    assert str(inspect.signature(k.SingleTrackDrift.step)) == (
        "(self, /, state, omega_wf, omega_wr, accel, delta, interval=None)")  # as before


def test_point_mass_batch_errors():
    m = k.PointMass()
    cols = [np.zeros(5) for _ in range(5)]
    ax, ay = np.zeros(5), np.zeros(5)
    with pytest.raises(ValueError, match="ay has length 4"):
        m.step_batch(*cols, ax, np.zeros(4))
    with pytest.raises(TypeError, match="vx"):
        m.step_batch(cols[0], cols[1], cols[2], [0.0] * 5, cols[4], ax, ay)
    cols[3][3] = NAN
    ay[1] = math.inf
    before = [c.copy() for c in cols]
    with pytest.raises(ValueError, match="agent 1: ay"):
        m.step_batch(*cols, ax, ay)
    ay[1] = 0.0
    with pytest.raises(ValueError, match="agent 3: vx"):
        m.step_batch(*cols, ax, ay)
    with pytest.raises(ValueError, match="interval"):
        m.step_batch(*cols, ax, ay, interval=0)
    for c, b in zip(cols, before):
        assert np.array_equal(c, b, equal_nan=True)


def test_drift_batch_errors():
    m = k.SingleTrackDrift(1.2, 1.4, 1100, 0.6)
    cols = [np.zeros(3) for _ in range(8)]
    a, d = np.zeros(3), np.zeros(3)
    with pytest.raises(ValueError, match="omega_wr has length 2"):
        m.step_batch(*cols[:7], np.zeros(2), a, d)
    cols[6][2] = NAN
    before = [c.copy() for c in cols]
    with pytest.raises(ValueError, match="agent 2: omega_wf"):
        m.step_batch(*cols, a, d)
    cols[6][2] = 0.0
    cols[7][0] = math.inf
    with pytest.raises(ValueError, match="agent 0: omega_wr"):
        m.step_batch(*cols, a, d)
    cols[7][0] = 0.0
    d[1] = NAN
    with pytest.raises(ValueError, match="agent 1: steer"):
        m.step_batch(*cols, a, d)
    before[6][2] = before[7][0] = 0.0
    for c, b in zip(cols, before):
        assert np.array_equal(c, b)


@pytest.mark.parametrize(
    "make,dropped,words",
    [
        (lambda: kin(speed_range=(30, 0)), "speed_range", "speed_range [30, 0] means no constraint (min not below max)"),
        (lambda: kin(steer_range=-1), "steer_range", "steer_range -1 means no constraint (negative number)"),
        (
            lambda: k.PointMass(speed_range=(-2, -1)),
            "speed_range",
            "speed_range [-2, -1] means no constraint (min not below max once negative ends are raised to 0)",
        ),
    ],
)
def test_dropped_ranges_warn_with_the_command_lines_words(make, dropped, words):
    with pytest.warns(k.RangeWarning) as record:
        model = make()
    assert [str(w.message) for w in record] == [words]
    assert getattr(model, dropped) is None


def test_a_kept_range_does_not_warn(recwarn):
    kin(speed_range=(0, 30), steer_range=0.5)
    assert not [w for w in recwarn if issubclass(w.category, k.RangeWarning)]


def test_repr_lists_every_parameter_with_its_default():
    text = repr(k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, speed_range=(0, 30)))
    assert text.startswith("SingleTrackDynamics(lf=1.4, lr=1.4, mass=1500.0, mass_height=0.6")
    assert "mu=0.7" in text and "I_z=1500.0" in text and "speed_range=(0.0, 30.0)" in text
    assert "backend='rk4'" in text and "interval=100" in text
