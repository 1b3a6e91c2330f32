"""Times tactics2d's `step()` on the scenarios of kinetics2d's single-agent benchmarks.

Run by `cargo xtask bench --compare-tactics2d` with a Python that has tactics2d 0.1.9
(`.venv-tactics2d`, created by `--install-tactics2d`). Each scenario is timed in 5 repeats of
N calls of one 100 ms step (5 ms sub-steps) from the same state; the median repeat is printed
as `name<TAB>ns per step`, one line per scenario, for xtask to set against its own figures.
The parameters and states are those of `crates/kinetics2d/benches/main.rs`.
"""
import statistics
import sys
import time

import tactics2d
from tactics2d.participant.trajectory import State
from tactics2d.physics import PointMass, SingleTrackDrift, SingleTrackDynamics, SingleTrackKinematics


def timed(name, call, n):
    call()  # warm-up
    runs = []
    for _ in range(5):
        start = time.perf_counter_ns()
        for _ in range(n):
            call()
        runs.append((time.perf_counter_ns() - start) / n)
    print(f"{name}\t{statistics.median(runs):.1f}", flush=True)


def main():
    quick = "--quick" in sys.argv
    n = 200 if quick else 2000
    print(f"# tactics2d {tactics2d.__version__}, Python {sys.version.split()[0]}", flush=True)

    state = State(0, x=0.0, y=0.0, heading=0.3, vx=1.5 * 0.955336489125606, vy=1.5 * 0.29552020666133955)
    for backend in ["newton", "euler"]:
        model = PointMass(
            speed_range=(0.0, 10.0), accel_range=(0.0, 2.0), interval=100, delta_t=5, backend=backend
        )
        timed(f"point_mass_{backend}", lambda: model.step(state, (0.8, -0.4)), n * 5)

    car = State(0, x=0.0, y=0.0, heading=0.3, speed=8.0)
    kin = SingleTrackKinematics(
        lf=1.4, lr=1.4, steer_range=(-0.5, 0.5), speed_range=(0.0, 30.0), accel_range=(-8.0, 3.0)
    )
    timed("kinematics_rk4", lambda: kin.step(car, 0.5, 0.1), n)

    carried = State(0, x=0.0, y=0.0, heading=0.3, speed=8.0, yaw_rate=0.28, slip_angle=0.05)
    dyn = SingleTrackDynamics(
        lf=1.4, lr=1.4, mass=1500.0, mass_height=0.6, mu=0.7, I_z=1500.0, cf=20.89, cr=20.89,
        steer_range=(-0.5, 0.5), speed_range=(0.0, 30.0), accel_range=(-8.0, 3.0),
    )
    timed("dynamics_rk4", lambda: dyn.step(carried, 0.5, 0.1), n)

    drift = SingleTrackDrift(
        lf=1.1561957064, lr=1.4227170936, mass=1093.2952334674046, mass_height=0.61373004,
        I_z=1791.5995300122856, T_sb=0.66, T_se=0.0, steer_range=(-1.066, 1.066),
        speed_range=(-13.9, 50.8),
    )
    start = State(0, x=0.0, y=0.0, heading=0.3, speed=12.0, yaw_rate=0.0, slip_angle=0.0)
    warm, omega_f, omega_r = drift.step(start, 12.0 / 0.344, 12.0 / 0.344, 1.0, 0.05)[:3]
    timed("drift_rk4", lambda: drift.step(warm, omega_f, omega_r, 1.5, 0.08), max(n // 10, 20))


if __name__ == "__main__":
    main()
