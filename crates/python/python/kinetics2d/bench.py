"""Times kinetics2d against tactics2d 0.1.9 on the same scenario, in the same process.

Run ``python -m kinetics2d.bench`` (``--quick`` for a short run). For each model it times one
``step()`` call (100 ms interval, 5 ms sub-steps, from Python, the State object included; also
with ``interval=100`` as a keyword) and a ``step_batch`` of 4096 agents, and, if ``import
tactics2d`` works, tactics2d's ``step()`` on the same scenario and the ratio. A ``step()`` call
is timed as the statement ``model.step(state, a0, a1, ...)`` with every name a local of the
timing loop (``timeit``), for both libraries: the figure is the call itself, not a lambda or
argument unpacking around it. The figures are medians of several repetitions, and the two
libraries' repetitions alternate (ours, theirs, ours, ...) so that a change of the machine's speed
during the run affects both alike; the ratio is that of the medians, and the range after it is
the lowest and highest ratio of one round.
"""

import argparse
import statistics
import time
import timeit

import numpy as np

import kinetics2d as k

BATCH = 4096

# One scenario per model: constructor keywords, initial state keywords, the step's action.
SCENARIOS = {
    "PointMass": (dict(speed_range=2.5, accel_range=1.5, interval=100, delta_t=5), dict(vx=1.0, vy=0.2), ((0.5, 0.3),)),
    "SingleTrackKinematics": (
        dict(lf=1.4, lr=1.4, steer_range=0.5, speed_range=(0.0, 30.0), accel_range=(-8.0, 3.0), interval=100, delta_t=5),
        dict(speed=10.0), (1.0, 0.1)),
    "SingleTrackDynamics": (
        dict(lf=1.4, lr=1.4, mass=1500.0, mass_height=0.6, steer_range=0.5, speed_range=(0.0, 30.0),
             accel_range=(-8.0, 3.0), interval=100, delta_t=5),
        dict(speed=10.0, yaw_rate=0.0, slip_angle=0.0), (1.0, 0.1)),
    "SingleTrackDrift": (
        dict(lf=1.16, lr=1.42, mass=1093.0, mass_height=0.61, steer_range=0.5, speed_range=(0.0, 30.0),
             accel_range=(-8.0, 3.0), interval=100, delta_t=5),
        dict(speed=10.0, yaw_rate=0.0, slip_angle=0.0), (10.0 / 0.344, 10.0 / 0.344, 1.0, 0.1)),
}


def per_call(fn, calls, repeats):
    """Median seconds per call of ``fn`` over ``repeats`` runs of ``calls`` calls."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - t0) / calls)
    return statistics.median(times)


def step_call(model, state, action, keyword=False):
    """Median seconds per call of ``model.step(state, *action)`` written out, timed by ``timeit``
    with the model, state and action as locals of its loop (``keyword``: plus ``interval=100``)."""
    names = [f"a{i}" for i in range(len(action))]
    setup = "; ".join([f"{n} = _action[{i}]" for i, n in enumerate(names)] + ["m = _model", "s = _state"])
    stmt = f"m.step(s, {', '.join(names)}{', interval=100' if keyword else ''})"
    return timeit.Timer(stmt, setup, globals={"_model": model, "_state": state, "_action": action})


def timed(timer, calls, repeats):
    """Median seconds per call of a ``timeit.Timer`` over ``repeats`` runs of ``calls`` calls."""
    timer.timeit(max(1, calls // 10))  # warm-up
    return statistics.median(t / calls for t in timer.repeat(repeats, calls))


def alternated(ours, theirs, calls, their_calls, repeats):
    """Seconds per call of two ``timeit.Timer`` s, their rounds alternating: ``(median ours,
    median theirs, [per-round ratio theirs / ours])``."""
    ours.timeit(max(1, calls // 10))
    theirs.timeit(max(1, their_calls // 10))
    a, b = [], []
    for _ in range(repeats):
        a.append(ours.timeit(calls) / calls)
        b.append(theirs.timeit(their_calls) / their_calls)
    return statistics.median(a), statistics.median(b), [y / x for x, y in zip(a, b)]


def batch_call(name, model):
    """A closure stepping a batch of ``BATCH`` agents of ``model`` in place."""
    n = BATCH
    z = lambda: np.zeros(n)  # noqa: E731
    h, v = np.linspace(0, 6, n), np.full(n, 10.0)
    a, d = np.full(n, 1.0), np.full(n, 0.1)
    if name == "PointMass":
        x, y, vx, vy = z(), z(), np.full(n, 1.0), np.full(n, 0.2)
        return lambda: model.step_batch(x, y, h, vx, vy, np.full(n, 0.5), np.full(n, 0.3))
    if name == "SingleTrackKinematics":
        x, y = z(), z()
        return lambda: model.step_batch(x, y, h, v, a, d)
    if name == "SingleTrackDynamics":
        x, y, r, b = z(), z(), z(), z()
        return lambda: model.step_batch(x, y, h, v, r, b, a, d)
    x, y, r, b = z(), z(), z(), z()
    wf, wr = np.full(n, 10 / 0.344), np.full(n, 10 / 0.344)
    return lambda: model.step_batch(x, y, h, v, r, b, wf, wr, a, d)


def tactics2d_call(name, kwargs, state_kwargs, action):
    """A timer of tactics2d's ``step`` on the same scenario, or None without tactics2d."""
    try:
        import tactics2d.physics as physics
        from tactics2d.participant.trajectory import State
    except ImportError:
        return None
    model = getattr(physics, name)(**kwargs)
    state = State(0, x=0.0, y=0.0, heading=0.0, **state_kwargs)
    return step_call(model, state, action)


def main(argv=None):
    """Prints the table; returns ``{model: (kinetics2d s, batch s, tactics2d s or None)}``
    (``step()`` seconds per call, ``step_batch`` seconds per batch of 4096)."""
    parser = argparse.ArgumentParser(prog="python -m kinetics2d.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    args = parser.parse_args(argv)
    calls, repeats, t2d_calls = (200, 3, 3) if args.quick else (20000, 7, 200)
    results = {}
    print(f"kinetics2d {k.__version__} (parallel: {k.PARALLEL}); one step = 100 ms in 5 ms sub-steps")
    print(f"{'model':<22} {'step() µs':>10} {'interval= µs':>13} {'tactics2d µs':>13} {'ratio':>14} {'batch 4096 µs':>14} {'µs/agent':>9} {'batch ratio':>12}")
    for name, (kwargs, state_kwargs, action) in SCENARIOS.items():
        model = getattr(k, name)(**kwargs)
        state = k.State(0, x=0.0, y=0.0, heading=0.0, **state_kwargs)
        n = calls if name == "PointMass" else max(1, calls // 10)
        theirs_timer = tactics2d_call(name, kwargs, state_kwargs, action)
        t2d_n = t2d_calls * 5 if name == "PointMass" else max(1, t2d_calls // (10 if name == "SingleTrackDrift" else 1))
        if theirs_timer:
            ours, theirs, rounds = alternated(step_call(model, state, action), theirs_timer, n, t2d_n, repeats)
        else:
            ours, theirs, rounds = timed(step_call(model, state, action), n, repeats), None, []
        keyword = timed(step_call(model, state, action, keyword=True), n, repeats)
        batch = per_call(batch_call(name, model), max(3, calls // 1000), repeats)
        results[name] = (ours, batch, theirs)
        if theirs:
            ratio = f"{theirs / ours:.0f}x ({min(rounds):.0f}-{max(rounds):.0f})"
            bratio, t2d = f"{theirs * BATCH / batch:.0f}x", f"{theirs * 1e6:.1f}"
        else:
            ratio = bratio = t2d = "-"
        print(f"{name:<22} {ours * 1e6:>10.3f} {keyword * 1e6:>13.3f} {t2d:>13} {ratio:>14} {batch * 1e6:>14.0f} {batch / BATCH * 1e6:>9.3f} {bratio:>12}")
    if all(r[2] is None for r in results.values()):
        print("tactics2d is not installed: pip install tactics2d==0.1.9 to compare")
    return results


if __name__ == "__main__":
    main()
