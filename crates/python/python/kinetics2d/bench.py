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

``python -m kinetics2d.bench --tactics2d-env`` instead runs tactics2d's ``ParkingEnv`` and
``RacingEnv`` (headless: ``SDL_VIDEODRIVER=dummy``, ``render_mode="none"``) with tactics2d's
physics and with kinetics2d's (``kinetics2d.tactics2d.install()`` before the environment is
built), in one process, the two alternating round by round, the same seeds (the environment's,
its action space's, and numpy's global generator, which tactics2d's map generators use: the
same maps) and so the same sampled actions: environment steps per second (``env.step`` only; the resets of finished
episodes are not timed), and where the time of a step goes, measured by timing wrappers around
the physics model's ``step``, the renderer's ``update``, the observation (``get_observation``)
and the status checks (``check_status``); the rest is tactics2d's other per-step code (action
check, ``Trajectory.add_state``, the reward, the racing track's tile search).

``python -m kinetics2d.bench --tactics2d-state`` times ``step()`` with a ``kinetics2d.State``
and with a tactics2d ``State`` (which it returns as a tactics2d ``State``) for each model, the
two alternating: the difference is the cost of reading and building tactics2d's object.
"""

import argparse
import contextlib
import importlib
import os
import statistics
import time
import timeit
from typing import Any, Callable, Dict, List, Optional, Tuple

import numpy as np

import kinetics2d as k

BATCH = 4096

# One scenario per model: constructor keywords, initial state keywords, the step's action.
SCENARIOS: Dict[str, Tuple[Dict[str, Any], Dict[str, Any], Tuple[Any, ...]]] = {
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


def per_call(fn: Callable[[], Any], calls: int, repeats: int) -> float:
    """Median seconds per call of ``fn`` over ``repeats`` runs of ``calls`` calls."""
    times: List[float] = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        times.append((time.perf_counter() - t0) / calls)
    return statistics.median(times)


def step_call(model: Any, state: Any, action: Tuple[Any, ...], keyword: bool = False) -> timeit.Timer:
    """Median seconds per call of ``model.step(state, *action)`` written out, timed by ``timeit``
    with the model, state and action as locals of its loop (``keyword``: plus ``interval=100``)."""
    names = [f"a{i}" for i in range(len(action))]
    setup = "; ".join([f"{n} = _action[{i}]" for i, n in enumerate(names)] + ["m = _model", "s = _state"])
    stmt = f"m.step(s, {', '.join(names)}{', interval=100' if keyword else ''})"
    return timeit.Timer(stmt, setup, globals={"_model": model, "_state": state, "_action": action})


def timed(timer: timeit.Timer, calls: int, repeats: int) -> float:
    """Median seconds per call of a ``timeit.Timer`` over ``repeats`` runs of ``calls`` calls."""
    timer.timeit(max(1, calls // 10))  # warm-up
    return statistics.median(t / calls for t in timer.repeat(repeats, calls))


def alternated(
    ours: timeit.Timer, theirs: timeit.Timer, calls: int, their_calls: int, repeats: int
) -> Tuple[float, float, List[float]]:
    """Seconds per call of two ``timeit.Timer`` s, their rounds alternating: ``(median ours,
    median theirs, [per-round ratio theirs / ours])``."""
    ours.timeit(max(1, calls // 10))
    theirs.timeit(max(1, their_calls // 10))
    a: List[float] = []
    b: List[float] = []
    for _ in range(repeats):
        a.append(ours.timeit(calls) / calls)
        b.append(theirs.timeit(their_calls) / their_calls)
    return statistics.median(a), statistics.median(b), [y / x for x, y in zip(a, b)]


def batch_call(name: str, model: Any) -> Callable[[], None]:
    """A closure stepping a batch of ``BATCH`` agents of ``model`` in place."""
    n = BATCH

    def z() -> "np.ndarray[Any, np.dtype[np.float64]]":
        return np.zeros(n)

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


def tactics2d_call(
    name: str, kwargs: Dict[str, Any], state_kwargs: Dict[str, Any], action: Tuple[Any, ...]
) -> Optional[timeit.Timer]:
    """A timer of tactics2d's ``step`` on the same scenario, or None without tactics2d."""
    try:
        physics = importlib.import_module("tactics2d.physics")
        trajectory = importlib.import_module("tactics2d.participant.trajectory")
    except ImportError:
        return None
    model = getattr(physics, name)(**kwargs)
    state = trajectory.State(0, x=0.0, y=0.0, heading=0.0, **state_kwargs)
    return step_call(model, state, action)


class _Timed:
    """Wraps a callable and adds the seconds spent in it to ``totals[key]``."""

    def __init__(self, fn: Callable[..., Any], totals: Dict[str, float], key: str) -> None:
        self.fn, self.totals, self.key = fn, totals, key

    def __call__(self, *args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return self.fn(*args, **kwargs)
        finally:
            self.totals[self.key] += time.perf_counter() - t0


class _TimedModel:
    """Stands in for an environment's physics model, timing each ``step`` call."""

    def __init__(self, model: Any, totals: Dict[str, float]) -> None:
        self.model, self.totals = model, totals
        self.calls: List[float] = []

    def step(self, *args: Any, **kwargs: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return self.model.step(*args, **kwargs)
        finally:
            dt = time.perf_counter() - t0
            self.totals["physics"] += dt
            self.calls.append(dt)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.model, name)


ENV_PARTS = ("physics", "render", "observation", "status")


def env_round(env_class: Any, ours: bool, steps: int, seed: int) -> Dict[str, float]:
    """One round of ``steps`` environment steps; seconds per step in total and by part."""
    from . import tactics2d as kt

    with kt.installed() if ours else contextlib.nullcontext():
        env = env_class(render_mode="none")
        manager = env.scenario_manager
        model = type(manager.agent.physics_model)
        assert (model.__module__ == "kinetics2d") == ours, model
        totals = dict.fromkeys(ENV_PARTS + ("step",), 0.0)
        timed_model = _TimedModel(manager.agent.physics_model, totals)
        manager.agent.physics_model = timed_model
        manager.render_manager.update = _Timed(manager.render_manager.update, totals, "render")
        manager.get_observation = _Timed(manager.get_observation, totals, "observation")
        manager.check_status = _Timed(manager.check_status, totals, "status")
        # tactics2d's map generators draw from numpy's global generator: seeded, the maps of a
        # round are the same for both physics.
        np.random.seed(seed)
        env.reset(seed=seed)
        env.action_space.seed(seed)
        for _ in range(5):  # warm-up, not timed
            env.step(env.action_space.sample())
        totals.update(dict.fromkeys(totals, 0.0))
        timed_model.calls.clear()
        episode = 0
        for _ in range(steps):
            action = env.action_space.sample()
            t0 = time.perf_counter()
            _, _, terminated, truncated, _ = env.step(action)
            totals["step"] += time.perf_counter() - t0
            if terminated or truncated:
                episode += 1
                np.random.seed(seed + episode)
                env.reset(seed=seed + episode)
        env.close()
    result = {key: value / steps for key, value in totals.items()}
    result["physics call"] = statistics.median(timed_model.calls)
    return result


def env_main(steps: int, rounds: int, seed: int) -> Dict[str, Dict[str, Dict[str, float]]]:
    """Prints and returns ``{env: {"tactics2d" | "kinetics2d": seconds per step by part}}``
    (medians over the rounds)."""
    os.environ.setdefault("SDL_VIDEODRIVER", "dummy")
    os.environ.setdefault("SDL_AUDIODRIVER", "dummy")
    import warnings

    warnings.filterwarnings("ignore")
    try:
        envs = importlib.import_module("tactics2d.envs")
    except ImportError as e:
        print(f"--tactics2d-env needs tactics2d: pip install tactics2d==0.1.9 ({e})")
        return {}
    print(f"{steps} env.step() per round, {rounds} rounds per physics, alternating; seed {seed}; "
          "per step: median of the rounds")
    header = (f"{'env':<11} {'physics':<11} {'steps/s':>8} {'step ms':>8} {'physics µs':>11} {'share':>7} "
              f"{'median call':>12}")
    print(header + "".join(f" {p + ' ms':>12}" for p in ENV_PARTS[1:] + ("other",)))
    results: Dict[str, Dict[str, Dict[str, float]]] = {}
    for env_class in (envs.ParkingEnv, envs.RacingEnv):
        rows: Dict[str, List[Dict[str, float]]] = {"tactics2d": [], "kinetics2d": []}
        for _ in range(rounds):
            for name in rows:
                rows[name].append(env_round(env_class, name == "kinetics2d", steps, seed))
        results[env_class.__name__] = {}
        for name, runs in rows.items():
            med = {key: statistics.median(r[key] for r in runs) for key in runs[0]}
            results[env_class.__name__][name] = med
            other = med["step"] - sum(med[p] for p in ENV_PARTS)
            parts = "".join(f" {med[p] * 1e3:>6.2f} ({med[p] / med['step']:>3.0%})" for p in ENV_PARTS[1:])
            print(f"{env_class.__name__:<11} {name:<11} {1 / med['step']:>8.1f} {med['step'] * 1e3:>8.2f} "
                  f"{med['physics'] * 1e6:>11.1f} {med['physics'] / med['step']:>7.2%} "
                  f"{med['physics call'] * 1e6:>9.1f} µs{parts} "
                  f"{other * 1e3:>6.2f} ({other / med['step']:>3.0%})")
        theirs, ours = results[env_class.__name__]["tactics2d"], results[env_class.__name__]["kinetics2d"]
        print(f"{'':<11} with kinetics2d: env steps {theirs['step'] / ours['step']:.2f}x as fast; physics "
              f"{theirs['physics'] / ours['physics']:.0f}x per step (median call "
              f"{theirs['physics call'] / ours['physics call']:.0f}x)")
    return results


def state_main(calls: int, repeats: int) -> Dict[str, Tuple[float, float]]:
    """Prints and returns ``{model: (seconds per step() with our State, with a tactics2d State)}``
    (medians, the two alternating), plus ``State.from_tactics2d`` and ``to_tactics2d``."""
    try:
        trajectory = importlib.import_module("tactics2d.participant.trajectory")
    except ImportError as e:
        print(f"--tactics2d-state needs tactics2d: pip install tactics2d==0.1.9 ({e})")
        return {}
    print("step() with a kinetics2d.State and with a tactics2d State (returned as given); "
          f"medians of {repeats} alternating runs")
    print(f"{'call':<36} {'ours µs':>9} {'tactics2d µs':>13} {'difference µs':>14}")
    results: Dict[str, Tuple[float, float]] = {}
    for name, (kwargs, state_kwargs, action) in SCENARIOS.items():
        model = getattr(k, name)(**kwargs)
        ours = k.State(0, x=0.0, y=0.0, heading=0.0, **state_kwargs)
        theirs = trajectory.State(0, x=0.0, y=0.0, heading=0.0, **state_kwargs)
        n = calls if name != "SingleTrackDrift" else max(1, calls // 20)
        a, b, _ = alternated(step_call(model, ours, action), step_call(model, theirs, action), n, n, repeats)
        results[name] = (a, b)
        print(f"{name + '.step()':<36} {a * 1e6:>9.3f} {b * 1e6:>13.3f} {(b - a) * 1e6:>14.3f}")
    t2d = trajectory.State(0, x=1.0, y=2.0, heading=0.3, speed=4.0)
    g = {"k": k, "t": t2d, "s": k.State.from_tactics2d(t2d), "State": trajectory.State}
    for label, stmt in [
        ("State.from_tactics2d(t)", "k.State.from_tactics2d(t)"),
        ("s.to_tactics2d()", "s.to_tactics2d()"),
        ("for scale: tactics2d's State(...)", "State(100, x=1.0, y=2.0, heading=0.3, vx=1.0, vy=0.1, speed=1.0, accel=1.0)"),
    ]:
        t = timed(timeit.Timer(stmt, globals=g), calls, repeats)
        results[label] = (t, t)
        print(f"{label:<36} {t * 1e6:>9.3f}")
    return results


def main(argv: Optional[List[str]] = None) -> Dict[str, Any]:
    """Prints the table; returns ``{model: (kinetics2d s, batch s, tactics2d s or None)}``
    (``step()`` seconds per call, ``step_batch`` seconds per batch of 4096)."""
    parser = argparse.ArgumentParser(prog="python -m kinetics2d.bench", description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    parser.add_argument("--tactics2d-env", action="store_true",
                        help="time tactics2d's ParkingEnv and RacingEnv with its physics and with ours")
    parser.add_argument("--tactics2d-state", action="store_true",
                        help="time step() with a tactics2d State against our State (the conversion)")
    parser.add_argument("--steps", type=int, default=300, help="env steps per round (--tactics2d-env)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds per physics (--tactics2d-env)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the environments (--tactics2d-env)")
    args = parser.parse_args(argv)
    if args.tactics2d_env:
        return env_main(20 if args.quick else args.steps, 1 if args.quick else args.rounds, args.seed)
    calls, repeats, t2d_calls = (200, 3, 3) if args.quick else (20000, 7, 200)
    if args.tactics2d_state:
        return dict(state_main(calls, repeats))
    results: Dict[str, Any] = {}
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
