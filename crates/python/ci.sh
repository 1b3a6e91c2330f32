#!/usr/bin/env bash
# The Python bindings' checks (crates/python is a workspace of its own, out of the Rust checks):
# rustfmt and clippy on the bindings, a maturin build into a venv, and the pytest suite.
# `cargo xtask ci` runs this last.
#
# The venv also gets the test-only dependencies: tactics2d 0.1.9 (the program our users run,
# not a library we ship with: tests/test_tactics2d_*.py drive its vehicles and environments on
# our physics and compare every call with its own models) and mypy (tests/test_typing.py:
# stubtest, `mypy --strict` on the package and on the README's Python example). Installing
# tactics2d into a fresh venv took 2 min 41 s on the 2-core development machine under load
# (59 s of CPU, about 1.2 GB with geopandas, scipy, scikit-learn, polars, pygame; pip's cache
# empty); the venv is kept between runs (KINETICS2D_VENV, default .venv-ci), where the same
# install is 3 s. The environments render off screen (SDL's dummy drivers).
#
# ray[data] and pyarrow are test-only too: tests/test_ray.py runs the Ray Data pipeline of
# kinetics2d.dataset on the local machine (ray.init(num_cpus=2)) over Parquet written with
# pyarrow. Their install took 16-27 s (13.5-16 s of CPU; ray 246 MB, pyarrow 170 MB) on the
# same machine with tactics2d's dependencies already in the venv; tests/test_ray.py about 22 s
# (9 s Ray's start in one module-scoped fixture, 10 s the pipeline on 2 local CPUs).
set -euo pipefail
cd "$(dirname "$0")/../.."
PY_VENV="${KINETICS2D_VENV:-$PWD/.venv-ci}"
python3 -m venv "$PY_VENV"
"$PY_VENV/bin/python" -m pip install --quiet --upgrade pip
"$PY_VENV/bin/python" -m pip install --quiet maturin pytest numpy mypy "tactics2d==0.1.9" \
    "ray[data]>=2.9,<3" "pyarrow>=14"
export VIRTUAL_ENV="$PY_VENV" PATH="$PY_VENV/bin:$PATH"
export PYO3_PYTHON="$PY_VENV/bin/python"
export SDL_VIDEODRIVER=dummy SDL_AUDIODRIVER=dummy
cargo fmt --manifest-path crates/python/Cargo.toml --check
cargo clippy --manifest-path crates/python/Cargo.toml --all-targets -- -D warnings
maturin develop --release -m crates/python/Cargo.toml
pytest crates/python/tests -q
