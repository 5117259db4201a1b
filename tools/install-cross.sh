#!/usr/bin/env bash
# Installs what the win64, darwin64 and aarch64-linux builds need, and only what is missing; says
# nothing when everything is there. `cargo run --release` runs it before building, and so does
# tools/test.sh.
#   tools/install-cross.sh [win64] [darwin64] [aarch64-linux]      (default: all three)
# win64: the Rust target and Debian's mingw-w64 (the linker). aarch64-linux: the Rust target and
# Debian's aarch64 cross gcc with its C library (the linker). darwin64: both Mac Rust targets,
# and zig with cargo-zigbuild, from PyPI (ziglang, and cargo-zigbuild's release binary, which
# saves compiling it from crates.io) into a venv in RIDEFMU_TOOLS (default target/tools), so a
# clean clone starts afresh. No Apple SDK is needed.
set -euo pipefail
cd "$(dirname "$0")/.."

ZIGLANG=0.16.0
CARGO_ZIGBUILD=0.24.1
tools="${RIDEFMU_TOOLS:-target/tools}"

platforms=("$@")
[ ${#platforms[@]} -gt 0 ] || platforms=(win64 darwin64 aarch64-linux)
targets=()
for platform in "${platforms[@]}"; do
    case "$platform" in
        win64) targets+=(x86_64-pc-windows-gnu) ;;
        darwin64) targets+=(x86_64-apple-darwin aarch64-apple-darwin) ;;
        aarch64-linux) targets+=(aarch64-unknown-linux-gnu) ;;
        *) echo "install-cross.sh: unknown platform $platform (win64, darwin64, aarch64-linux)" >&2; exit 2 ;;
    esac
done
wants() { [[ " ${platforms[*]} " == *" $1 "* ]]; }

sysroot="$(rustc --print sysroot)"
missing=()
for target in "${targets[@]}"; do
    [ -d "$sysroot/lib/rustlib/$target/lib" ] || missing+=("$target")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "== rustup target add ${missing[*]}"
    rustup target add "${missing[@]}" 2>&1 | grep -v '^info:' || true
    for target in "${missing[@]}"; do
        [ -d "$sysroot/lib/rustlib/$target/lib" ] || { echo "install-cross.sh: Rust target $target is missing: rustup target add $target" >&2; exit 1; }
    done
fi

packages=()
if wants win64 && ! command -v x86_64-w64-mingw32-gcc >/dev/null; then
    packages+=(gcc-mingw-w64-x86-64)
fi
if wants aarch64-linux && ! { command -v aarch64-linux-gnu-gcc >/dev/null && dpkg -s libc6-dev-arm64-cross >/dev/null 2>&1; }; then
    packages+=(gcc-aarch64-linux-gnu libc6-dev-arm64-cross)
fi
if [ ${#packages[@]} -gt 0 ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "install-cross.sh: a cross linker is missing: sudo apt-get install ${packages[*]}" >&2
        exit 1
    fi
    echo "== apt-get install ${packages[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${packages[@]}" >/dev/null
fi

zig="$tools/zig"
if wants darwin64 && { [ "$("$zig/bin/python3" -m ziglang version 2>/dev/null)" != "$ZIGLANG" ] ||
    [ "$("$zig/bin/cargo-zigbuild" --version 2>/dev/null)" != "cargo-zigbuild $CARGO_ZIGBUILD" ]; }; then
    echo "== zig $ZIGLANG and cargo-zigbuild $CARGO_ZIGBUILD into $zig"
    python3 -m venv "$zig"
    "$zig/bin/python3" -m pip install -q --disable-pip-version-check "ziglang==$ZIGLANG" "cargo-zigbuild==$CARGO_ZIGBUILD"
fi
