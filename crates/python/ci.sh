#!/usr/bin/env bash
# The Python bindings' checks (crates/python is a workspace of its own, out of the Rust checks):
# rustfmt and clippy on the bindings, a maturin build into a fresh venv, and the pytest suite.
# `cargo xtask ci` runs this last; tactics2d is not installed, so the comparison tests skip.
set -euo pipefail
cd "$(dirname "$0")/../.."
PY_VENV="${KINETICS2D_VENV:-$PWD/.venv-ci}"
python3 -m venv "$PY_VENV"
"$PY_VENV/bin/python" -m pip install --quiet --upgrade pip
"$PY_VENV/bin/python" -m pip install --quiet maturin pytest numpy
export VIRTUAL_ENV="$PY_VENV" PATH="$PY_VENV/bin:$PATH"
export PYO3_PYTHON="$PY_VENV/bin/python"
cargo fmt --manifest-path crates/python/Cargo.toml --check
cargo clippy --manifest-path crates/python/Cargo.toml --all-targets -- -D warnings
maturin develop --release -m crates/python/Cargo.toml
pytest crates/python/tests -q
