"""Extracts CommonRoad's tire-function reference vectors (not run by the tests).

    python3 extract.py /work/shared/reference/commonroad-3.0.2

writes tire_checks.json here: the `tire[]` list of rhs_checks.json ({fn, args, result}, 1800
evaluations of formula_longitudinal, formula_lateral, formula_longitudinal_comb and
formula_lateral_comb with the parameter set of parameters_tire.yaml) and that parameter set
(from params_vehicles.json, vehicle 1; all vehicles share it). Floats are copied unchanged.
"""
import json
import os
import sys

src = sys.argv[1]
here = os.path.dirname(os.path.abspath(__file__))
checks = json.load(open(os.path.join(src, "rhs_checks.json")))
params = json.load(open(os.path.join(src, "params_vehicles.json")))
out = {
    "source": "commonroad-vehicle-models 3.0.2, rhs_checks.json tire[] (extract.py)",
    "versions": checks["versions"],
    "params": params["vehicles"]["1"]["params"]["tire"],
    "cases": checks["tire"],
}
with open(os.path.join(here, "tire_checks.json"), "w") as f:
    json.dump(out, f, separators=(",", ":"))
