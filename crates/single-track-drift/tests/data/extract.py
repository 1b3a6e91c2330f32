"""Extracts the STD part of CommonRoad's reference vectors (not run by the tests).

    python3 extract.py /work/shared/reference/commonroad-3.0.2

writes std_rhs_checks.json here: for vehicles 1, 2, 3 the full parameter set from
params_vehicles.json and every `models.std.<vehicle>.cases[]` entry of rhs_checks.json, plus the
`constraints[]` evaluations (so the tests can check their own copy of CommonRoad's constraint
functions). Floats are copied unchanged (Python repr, round-trip exact).
"""
import json
import os
import sys

src = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
checks = json.load(open(os.path.join(src, "rhs_checks.json")))
params = json.load(open(os.path.join(src, "params_vehicles.json")))
out = {
    "source": "commonroad-vehicle-models 3.0.2, rhs_checks.json models.std and constraints; "
    "params_vehicles.json vehicles 1-3 (extract.py)",
    "versions": checks["versions"],
    "vehicles": {},
    "constraints": checks["constraints"],
}
for vid in ("1", "2", "3"):
    out["vehicles"][vid] = {
        "name": params["vehicles"][vid]["name"],
        "params": params["vehicles"][vid]["params"],
        "cases": checks["models"]["std"][vid]["cases"],
    }
with open(os.path.join(here, "std_rhs_checks.json"), "w") as f:
    json.dump(out, f, separators=(",", ":"))
