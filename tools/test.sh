#!/usr/bin/env bash
# The whole test suite, Rust and Python, on a fresh machine. A fast tier comes first and needs
# nothing installed, so a broken commit fails in a minute or two instead of after the installs:
# rustfmt, clippy on the libraries and binaries (the function-length limit of clippy.toml as an
# error), the file-length limit (tools/check-layout.sh) and the core crate's tests. Then it
# installs what the rest needs: Debian's libclang-dev (bindgen, for the fmi crate the Rust
# tests use), libtbb12 (for ecospy), valgrind, qemu-user (to run the aarch64-linux binaries)
# and wine (to run the win64 binaries); the cross-build tools (tools/install-cross.sh); a wine
# prefix with a Windows CPython and fmpy (tools/wine-prefix.sh, tools/wine-python.sh); a Python venv with fmpy, scipy and the other
# importers; and fmi-sim from crates.io. Then it builds every FMU into fmu/ (FMI 3.0 editions
# into fmu/fmi3/) and runs both suites against the packaged FMUs.
set -euo pipefail
cd "$(dirname "$0")/.."

# -D warnings makes the too_many_lines warning an error; the release profile lets the later
# builds reuse what clippy and the core tests compiled.
lints=(-D warnings -W clippy::too_many_lines)

echo "== fast tier: rustfmt, clippy (libraries and binaries), file lengths, core tests"
cargo fmt --version >/dev/null 2>&1 || rustup component add rustfmt
cargo clippy --version >/dev/null 2>&1 || rustup component add clippy
cargo fmt --check
# Without the dev-dependencies: fmi-sys runs bindgen, which needs libclang, installed below.
cargo clippy --release --workspace --lib --bins -- "${lints[@]}"
tools/check-layout.sh
cargo test --release -p ridefmu-core

missing=()
for package in libclang-dev libtbb12 valgrind; do
    dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "== installing ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
# Without their recommends: wine's would pull in a desktop, qemu-user's registers binfmt handlers.
lean=()
for package in wine wine64 qemu-user; do
    dpkg -s "$package" >/dev/null 2>&1 || lean+=("$package")
done
if [ ${#lean[@]} -gt 0 ]; then
    echo "== installing ${lean[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${lean[@]}" >/dev/null
fi
tools/install-cross.sh
tools/wine-prefix.sh
tools/wine-python.sh

if [ ! -x .venv/bin/python ]; then
    echo "== creating .venv"
    python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r tools/requirements.txt

if [ ! -x target/tools/bin/fmi-sim ]; then
    echo "== installing fmi-sim (an independent Rust FMI importer) into target/tools"
    # Unoptimized: 110 s to build instead of 710 s on 2 cores, for runs of a few seconds.
    CARGO_PROFILE_RELEASE_OPT_LEVEL=0 cargo install --quiet --locked --root target/tools fmi-sim --version 0.7.0
fi

echo "== clippy on every target (tests, benches, examples)"
cargo clippy --release --workspace --all-targets -- "${lints[@]}"

echo "== building the FMUs"
cargo run --release

echo "== Rust tests (the core crate's ran in the fast tier)"
cargo test --release --workspace --exclude ridefmu-core

echo "== Python tests"
RIDEFMU_FMU_DIR="$PWD/fmu" RIDEFMU_FMI_SIM="$PWD/target/tools/bin/fmi-sim" \
    .venv/bin/python -m pytest -q -n auto tests/python
