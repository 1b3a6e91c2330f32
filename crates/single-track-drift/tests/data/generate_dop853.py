"""Tight-tolerance references of CommonRoad 3.0.2 STD for the drift model's accuracy tests
(issue 15). Not run by the tests: they read only the JSON this script writes.

Usage (any Python >= 3.9 with pip; nothing is installed by this script):

    python -m venv /path/to/venv
    /path/to/venv/bin/pip install commonroad-vehicle-models==3.0.2 scipy
    /path/to/venv/bin/python generate_dop853.py            # writes std_dop853_reference.json here

(about 10 minutes on one core of the development machine; `--quick` integrates only the check
solution, for trying changes to the scenarios.)

What is integrated
------------------
`vehiclemodels.vehicle_dynamics_std` (the CommonRoad 3.0.2 right-hand side, called on a copy of
the state, since it writes max(0, omega) back into its argument) with the package's own
parameter sets `parameters_vehicle1()` (Ford Escort, front-wheel drive) and
`parameters_vehicle2()` (BMW 320i, rear-wheel drive), by scipy's DOP853 at rtol = atol = 1e-12.

How the held action maps onto CommonRoad's input
------------------------------------------------
kinetics2d holds an action (a_k, delta_k) over each 100 ms interval k = 0..59; CommonRoad's
steering angle is a state x[2] driven by a steering rate u[0]. Each interval is integrated as a
separate initial value problem over [0, 0.1 s] (the right-hand side jumps at the boundaries),
starting from the end state of the previous interval with

    x[2] := delta_k          (the held steering angle is set into CommonRoad's state)
    u     = [0.0, a_k]       (steering rate 0, so x[2] stays delta_k over the interval)

which is exactly `derivatives(params, x, delta_k, a_k, 0.0)` of the drift crate (the test
`tests/commonroad_rhs.rs` checks that equivalence case by case). CommonRoad applies its input
constraints inside the right-hand side; the scenarios are chosen so that they are inactive
(steering_constraints(delta, 0) is always 0; acceleration_constraints(v, a_k) == a_k, i.e. no
power limit above v_switch and |a_k| < a_max), and this script asserts that at every
evaluation, so the reference is the model with the action held (the model's own ranges of the
presets are inactive too).

Scenarios (6 s each, both vehicles)
-----------------------------------
- cruise_8, cruise_15, cruise_25: v0 = 8, 15, 25 m/s, beta = yaw rate = 0, wheels rolling
  (omega = v0/R_w), a smooth steer delta(t) = A sin(2 pi t / 4 s) with A = 3 m/s^2 * L / v0^2
  (about 3 m/s^2 of lateral acceleration at the peaks) and a gentle throttle/brake
  a(t) = 0.3 sin(2 pi t / 3 s) m/s^2, both sampled at the interval midpoints;
- launch: from rest (omega = 0), a = 2.5 m/s^2, straight for 2 s, then
  delta(t) = 0.03 sin(2 pi (t - 2 s) / 4 s);
- braking: from 20 m/s (wheels rolling), a = -3.3 m/s^2 for 6 s (to about 0.6 m/s),
  delta(t) = 0.01 sin(2 pi t / 4 s).

Output (`std_dop853_reference.json`, compact, floats as Python repr, round-trip exact):
    {"description", "versions", "generator", "rtol", "atol", "interval_s", "state_names",
     "vehicles": {"1"|"2": {"name", "params": {a, b, m, h_s, I_z, R_w, I_y_w, T_sb, T_se}}},
     "scenarios": [{"name", "vehicle", "actions": [[a_k, delta_k]] * 60,
                    "states": [[x, y, psi, v, psi_dot, beta, omega_f, omega_r]] * 61,
                    "nfev", "check_max_abs_diff": [8 numbers]}]}
`states[k]` is the state at t = 0.1 k s, in the drift crate's order (not CommonRoad's, which has
delta third and psi fifth). `check_max_abs_diff` is the largest difference per state over the
61 samples between this solution and one at rtol = atol = 1e-10: an upper estimate of the
reference's own error.
"""
import argparse
import json
import math
import os
import sys
import time

import numpy as np
import scipy
from scipy.integrate import solve_ivp

import vehiclemodels  # noqa: F401  (the package under test; its version is recorded)
from vehiclemodels.parameters_vehicle1 import parameters_vehicle1
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.utils.acceleration_constraints import acceleration_constraints
from vehiclemodels.vehicle_dynamics_std import vehicle_dynamics_std

INTERVAL = 0.1
STEPS = 60
RTOL = ATOL = 1e-12
CHECK_TOL = 1e-10
VEHICLES = {1: ("Ford Escort", parameters_vehicle1), 2: ("BMW 320i", parameters_vehicle2)}
PARAM_KEYS = ["a", "b", "m", "h_s", "I_z", "R_w", "I_y_w", "T_sb", "T_se"]


def scenarios(p):
    """(name, kinetics2d initial state, actions) of one vehicle."""
    L = p.a + p.b
    mid = [(k + 0.5) * INTERVAL for k in range(STEPS)]
    out = []
    for v0 in (8.0, 15.0, 25.0):
        amp = 3.0 * L / (v0 * v0)
        actions = [
            [0.3 * math.sin(2.0 * math.pi * t / 3.0), amp * math.sin(2.0 * math.pi * t / 4.0)]
            for t in mid
        ]
        roll = v0 / p.R_w
        out.append((f"cruise_{int(v0)}", [0.0, 0.0, 0.0, v0, 0.0, 0.0, roll, roll], actions))
    launch = [
        [2.5, 0.0 if t < 2.0 else 0.03 * math.sin(2.0 * math.pi * (t - 2.0) / 4.0)] for t in mid
    ]
    out.append(("launch", [0.0] * 8, launch))
    roll = 20.0 / p.R_w
    braking = [[-3.3, 0.01 * math.sin(2.0 * math.pi * t / 4.0)] for t in mid]
    out.append(("braking", [0.0, 0.0, 0.0, 20.0, 0.0, 0.0, roll, roll], braking))
    return out


def to_cr(s, delta):
    """kinetics2d [x, y, psi, v, psi_dot, beta, wf, wr] -> CommonRoad's 9-state with delta."""
    return [s[0], s[1], delta, s[3], s[2], s[4], s[5], s[6], s[7]]


def from_cr(x):
    return [x[0], x[1], x[4], x[3], x[5], x[6], x[7], x[8]]


def integrate(p, x0, actions, tol):
    """The 61 states and the number of right-hand-side evaluations."""
    states = [list(x0)]
    nfev = 0
    s = list(x0)
    for a, delta in actions:
        u = [0.0, a]

        def rhs(_t, x):
            # The acceleration constraint CommonRoad applies inside the RHS must not change the
            # input (steering_constraints(delta, 0) is 0 for any delta).
            if acceleration_constraints(x[3], a, p.longitudinal) != a:
                raise RuntimeError(f"acceleration constraint active at v = {x[3]}, a = {a}")
            return vehicle_dynamics_std(list(x), u, p)

        sol = solve_ivp(rhs, (0.0, INTERVAL), to_cr(s, delta), method="DOP853", rtol=tol, atol=tol)
        if not sol.success:
            raise RuntimeError(sol.message)
        nfev += int(sol.nfev)
        s = from_cr([float(v) for v in sol.y[:, -1]])
        states.append(s)
    return states, nfev


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="only the 1e-10 solution, to stdout")
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(__file__))
    out = {
        "description": "CommonRoad 3.0.2 STD (vehicle_dynamics_std) with the action held per "
        "100 ms interval (steering angle set into x[2], steering rate 0), scipy DOP853 "
        "rtol = atol = 1e-12, each interval a separate IVP; made by generate_dop853.py",
        "versions": {
            "commonroad-vehicle-models": "3.0.2",
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "python": sys.version.split()[0],
        },
        "generator": "crates/single-track-drift/tests/data/generate_dop853.py",
        "rtol": RTOL,
        "atol": ATOL,
        "interval_s": INTERVAL,
        "state_names": ["x", "y", "psi", "v", "psi_dot", "beta", "omega_f", "omega_r"],
        "vehicles": {},
        "scenarios": [],
    }
    for vid, (name, make) in VEHICLES.items():
        p = make()
        out["vehicles"][str(vid)] = {"name": name, "params": {k: getattr(p, k) for k in PARAM_KEYS}}
        for sname, x0, actions in scenarios(p):
            t0 = time.perf_counter()
            check, nfev_check = integrate(p, x0, actions, CHECK_TOL)
            if args.quick:
                print(vid, sname, "nfev", nfev_check, "final", check[-1], file=sys.stderr)
                continue
            states, nfev = integrate(p, x0, actions, RTOL)
            diff = [max(abs(a[i] - b[i]) for a, b in zip(states, check)) for i in range(8)]
            min_omega = min(min(s[6], s[7]) for s in states)
            print(
                f"vehicle {vid} {sname}: nfev {nfev} (check {nfev_check}), "
                f"{time.perf_counter() - t0:.1f} s, final {states[-1]}, "
                f"check diff {diff}, min omega {min_omega}",
                file=sys.stderr,
            )
            out["scenarios"].append(
                {
                    "name": sname,
                    "vehicle": vid,
                    "actions": actions,
                    "states": states,
                    "nfev": nfev,
                    "check_max_abs_diff": diff,
                }
            )
    if args.quick:
        return
    with open(os.path.join(here, "std_dop853_reference.json"), "w") as f:
        json.dump(out, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
