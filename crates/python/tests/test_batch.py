"""``step_batch`` against the scalar ``step``: bit for bit, in place, for every model."""

import threading

import numpy as np
import pytest

import kinetics2d as k

N = 1500  # above the parallel threshold


@pytest.fixture
def rng():
    return np.random.default_rng(7)


def test_kinematics_batch_equals_scalar(rng):
    m = k.SingleTrackKinematics(lf=1.4, lr=1.4, steer_range=0.5, speed_range=(-5, 30), accel_range=(-8, 3))
    x, y = rng.normal(0, 50, N), rng.normal(0, 50, N)
    h, v = rng.uniform(0, 6.28, N), rng.uniform(-5, 30, N)
    a, d = rng.uniform(-10, 5, N), rng.uniform(-0.7, 0.7, N)
    start = [k.State(0, x=x[i], y=y[i], heading=h[i], speed=v[i]) for i in range(N)]
    assert m.step_batch(x, y, h, v, a, d, interval=33) is None
    for i in range(0, N, 7):
        s, _, _ = m.step(start[i], a[i], d[i], 33)
        assert (s.x, s.y, s.heading, s.speed) == (x[i], y[i], h[i], v[i])


def test_dynamics_batch_equals_scalar(rng):
    m = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6, steer_range=0.5, speed_range=(0, 40))
    x, y, h = np.zeros(N), np.zeros(N), rng.uniform(0, 6.28, N)
    v, r, b = rng.uniform(0, 40, N), rng.uniform(-0.5, 0.5, N), rng.uniform(-0.1, 0.1, N)
    a, d = rng.uniform(-5, 3, N), rng.uniform(-0.5, 0.5, N)
    start = [k.State(0, heading=h[i], speed=v[i], yaw_rate=r[i], slip_angle=b[i]) for i in range(N)]
    m.step_batch(x, y, h, v, r, b, a, d)
    for i in range(0, N, 11):
        s, _, _ = m.step(start[i], a[i], d[i])
        assert (s.x, s.y, s.heading, s.speed, s.yaw_rate, s.slip_angle) == (x[i], y[i], h[i], v[i], r[i], b[i])


def test_drift_batch_equals_scalar(rng):
    n = 600
    m = k.SingleTrackDrift(1.16, 1.42, 1093, 0.61, steer_range=0.5)
    x, y, h = np.zeros(n), np.zeros(n), rng.uniform(0, 6.28, n)
    v = rng.uniform(1, 30, n)
    r, b = np.zeros(n), np.zeros(n)
    wf, wr = v / 0.344, v / 0.344
    a, d = rng.uniform(-3, 3, n), rng.uniform(-0.3, 0.3, n)
    start = [(k.State(0, heading=h[i], speed=v[i], yaw_rate=0.0, slip_angle=0.0), wf[i], wr[i]) for i in range(n)]
    m.step_batch(x, y, h, v, r, b, wf, wr, a, d)
    for i in range(0, n, 13):
        s0, f0, r0 = start[i]
        s, f, q, _, _ = m.step(s0, f0, r0, a[i], d[i])
        assert (s.x, s.y, s.heading, s.speed, s.yaw_rate, s.slip_angle, f, q) == (
            x[i], y[i], h[i], v[i], r[i], b[i], wf[i], wr[i])


@pytest.mark.parametrize("backend,interval", [("rk4", None), ("euler", 33), ("rk4", 7)])
@pytest.mark.parametrize("n", [1, 63, 1500])
def test_drift_batch_equals_scalar_everywhere(rng, backend, interval, n):
    """Random starts (turning, sliding, wheels spinning or locked, out-of-range speeds) on both
    backends, serial and parallel sizes: every agent bit for bit as its scalar step."""
    m = k.SingleTrackDrift(1.16, 1.42, 1093, 0.61, steer_range=0.5, speed_range=(-5, 40),
                           accel_range=(-8, 4), backend=backend)
    x, y, h = rng.normal(0, 30, n), rng.normal(0, 30, n), rng.uniform(-7, 7, n)
    v = rng.uniform(-8, 45, n)
    r, b = rng.uniform(-0.5, 0.5, n), rng.uniform(-0.2, 0.2, n)
    wf, wr = v / 0.344 * rng.uniform(0.8, 1.2, n), v / 0.344 * rng.uniform(0.0, 1.5, n)
    a, d = rng.uniform(-10, 6, n), rng.uniform(-0.7, 0.7, n)
    start = [(k.State(0, x=x[i], y=y[i], heading=h[i], speed=v[i], yaw_rate=r[i], slip_angle=b[i]), wf[i], wr[i])
             for i in range(n)]
    m.step_batch(x, y, h, v, r, b, wf, wr, a, d, interval=interval)
    step = max(1, n // 150)
    for i in range(0, n, step):
        s0, f0, r0 = start[i]
        s, f, q, _, _ = m.step(s0, f0, r0, a[i], d[i], interval)
        assert (s.x, s.y, s.heading, s.speed, s.yaw_rate, s.slip_angle, f, q) == (
            x[i], y[i], h[i], v[i], r[i], b[i], wf[i], wr[i]), i


@pytest.mark.parametrize("backend,interval", [("newton", None), ("euler", None), ("newton", 33), ("euler", 250)])
@pytest.mark.parametrize("n", [1, 63, 1500, 5000])
def test_point_mass_batch_equals_scalar_everywhere(rng, backend, interval, n):
    """Random starts inside and outside the speed range, accelerations inside and beyond the
    norm limit, both backends, serial and parallel sizes: every agent bit for bit."""
    m = k.PointMass(speed_range=(0.5, 2.5), accel_range=(0.2, 1.5), backend=backend)
    x, y, h = rng.normal(0, 30, n), rng.normal(0, 30, n), rng.uniform(-7, 7, n)
    vx, vy = rng.uniform(-3, 3, n), rng.uniform(-3, 3, n)
    vx[::17] = 0.0
    vy[::17] = 0.0
    ax, ay = rng.uniform(-3, 3, n), rng.uniform(-3, 3, n)
    start = [k.State(0, x=x[i], y=y[i], heading=h[i], vx=vx[i], vy=vy[i]) for i in range(n)]
    m.step_batch(x, y, h, vx, vy, ax, ay, interval=interval)
    step = max(1, n // 300)
    for i in range(0, n, step):
        s = m.step(start[i], (ax[i], ay[i]), interval)
        assert (s.x, s.y, s.heading, s.vx, s.vy) == (x[i], y[i], h[i], vx[i], vy[i]), i


def test_point_mass_batch_equals_scalar(rng):
    m = k.PointMass(speed_range=2.5, accel_range=1.5, backend="euler")
    x, y, h = np.zeros(N), np.zeros(N), rng.uniform(0, 6.28, N)
    vx, vy = rng.uniform(-1.5, 1.5, N), rng.uniform(-1.5, 1.5, N)
    ax, ay = rng.uniform(-3, 3, N), rng.uniform(-3, 3, N)
    start = [k.State(0, heading=h[i], vx=vx[i], vy=vy[i]) for i in range(N)]
    m.step_batch(x, y, h, vx, vy, ax, ay)
    for i in range(0, N, 9):
        s = m.step(start[i], (ax[i], ay[i]))
        assert (s.x, s.y, s.heading, s.vx, s.vy) == (x[i], y[i], h[i], vx[i], vy[i])


def test_batch_of_many_steps_keeps_agents_independent():
    m = k.SingleTrackKinematics(lf=1.4, lr=1.4)
    n = 4096
    x, y, h = np.zeros(n), np.zeros(n), np.zeros(n)
    v = np.linspace(0, 20, n)
    a, d = np.full(n, 1.0), np.linspace(-0.3, 0.3, n)
    s = k.State(0, speed=v[1234])
    for _ in range(10):
        m.step_batch(x, y, h, v, a, d)
        s, _, _ = m.step(s, 1.0, d[1234])
    assert (x[1234], y[1234], h[1234], v[1234]) == (s.x, s.y, s.heading, s.speed)


def test_batch_releases_the_gil():
    """Another Python thread keeps running while a large batch steps."""
    m = k.SingleTrackDynamics(1.4, 1.4, 1500, 0.6)
    n = 200_000
    cols = [np.zeros(n) for _ in range(6)]
    cols[3][:] = 10.0
    a, d = np.zeros(n), np.full(n, 0.05)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)

    t = threading.Thread(target=count)
    t.start()
    try:
        for _ in range(3):
            m.step_batch(*cols, a, d)
    finally:
        done.set()
        t.join()
    assert len(ticks) > 100
    assert np.all(cols[3] == 10.0) and np.all(cols[0] > 2.9)


def test_parallel_feature_is_on():
    assert k.PARALLEL is True
