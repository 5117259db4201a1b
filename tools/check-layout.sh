#!/usr/bin/env bash
# No source file over 700 lines (issue 23): a file that long holds more than one concern.
# Prints each offender with its length; fails if there is any.
set -euo pipefail
cd "$(dirname "$0")/.."

limit=700
status=0
while IFS= read -r -d '' file; do
    lines=$(wc -l <"$file")
    if [ "$lines" -gt "$limit" ]; then
        echo "$file: $lines lines (limit $limit)"
        status=1
    fi
done < <(git ls-files -z -- src crates tests tools benches examples | grep -zE '\.(rs|py|sh|c)$')
exit "$status"
