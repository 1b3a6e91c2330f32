"""Tight-tolerance reference for the launch-from-rest test (not run by the tests).

Usage (any Python >= 3.9 with pip):
    python -m venv /tmp/crvenv
    /tmp/crvenv/bin/pip install commonroad-vehicle-models==3.0.2 scipy
    /tmp/crvenv/bin/python make_launch_reference.py > launch_reference.json

CommonRoad vehicle 2 (BMW 320i), x0 = init_std of a standstill, constant input
u = [steering rate 0, acceleration 2.5 m/s^2] for 6 s, integrated with scipy's DOP853
(rtol 1e-10, atol 1e-12) on vehicle_dynamics_std. The right-hand side is called on a copy of
the state, because vehicle_dynamics_std writes max(0, omega) back into its argument. The
acceleration constraint of vehicle 2 is inactive along the whole run (2.5 < a_max v_switch / v
for v < 33 m/s), and the steering stays 0, so the run is the model with the action held.
"""
import json
import sys

import numpy as np
import scipy
from scipy.integrate import solve_ivp

import vehiclemodels
from vehiclemodels.init_std import init_std
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.vehicle_dynamics_std import vehicle_dynamics_std

p = parameters_vehicle2()
x0 = init_std([0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], p)
u = [0.0, 2.5]
t_end = 6.0
t_eval = np.linspace(0.0, t_end, 61)


def rhs(_t, x):
    return vehicle_dynamics_std(list(x), u, p)


sol = solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", rtol=1e-10, atol=1e-12, t_eval=t_eval)
assert sol.success, sol.message
json.dump(
    {
        "description": "CommonRoad 3.0.2 STD, vehicle 2, launch from rest, u = [0, 2.5] for 6 s, "
        "DOP853 rtol 1e-10 atol 1e-12 (make_launch_reference.py)",
        "versions": {
            "commonroad-vehicle-models": "3.0.2",
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "python": sys.version.split()[0],
        },
        "vehicle_id": 2,
        "accel": u[1],
        "state_names": ["sx", "sy", "delta", "v", "psi", "psi_dot", "beta", "omega_f", "omega_r"],
        "t": sol.t.tolist(),
        "states": sol.y.T.tolist(),
        "nfev": int(sol.nfev),
    },
    sys.stdout,
    indent=1,
)
