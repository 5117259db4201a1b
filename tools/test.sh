#!/usr/bin/env bash
# The whole test suite, Rust and Python, on a fresh machine: installs what it needs (libclang
# for the fmi crate's bindings, a Python venv with fmpy, numpy, scipy and pytest), builds every
# FMU into fmu/, and runs both suites against the packaged FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! dpkg -s libclang-dev >/dev/null 2>&1; then
    echo "== installing libclang-dev (bindgen, for the fmi crate used in the tests)"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev >/dev/null
fi

if [ ! -x .venv/bin/python ]; then
    echo "== creating .venv"
    python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r tools/requirements.txt

echo "== building the FMUs"
cargo run --release

echo "== Rust tests"
cargo test --release

echo "== Python tests"
RIDEFMU_FMU_DIR="$PWD/fmu" .venv/bin/python -m pytest -q tests/python
