#!/usr/bin/env bash
# The win64 linker: mingw-w64's gcc, run in the output folder with the paths under it made
# relative. GNU ld lays out the import tables (.idata) in the order of its input archives'
# names, and with link-time optimization rustc hands it the standard library's archives from a
# temporary folder beside the output: as absolute paths they sorted before or after the
# system's import libraries (/usr/...) depending on where the checkout was (/tmp before, /work
# after), which moved every call to an imported function. Relative, they sort after them
# wherever the checkout is. src/platform.rs names this script as the win64 linker.
set -euo pipefail
out=""
previous=""
for arg in "$@"; do
    [ "$previous" = "-o" ] && out="$arg"
    previous="$arg"
done
[ -n "$out" ] || { echo "link-win64.sh: no -o output among the arguments" >&2; exit 2; }
dir="$(dirname "$out")"
cd "$dir"
exec x86_64-w64-mingw32-gcc "${@//"$dir/"/}"
