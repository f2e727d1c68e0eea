#!/usr/bin/env bash
# One validation case, coarse: run the case file with the given overrides, then measure its error
# against the analytic solution / reference data and fail if a metric is above its tolerance.
# usage: accuracy_case.sh SPH SOURCE_DIR CASE "CHECK ..." [--set key=value ...]
set -euo pipefail
sph=$1; src=$2; case=$3; checks=$4; shift 4
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$sph" run "$src/cases/$case.toml" --out "$out/run" --threads 1 --quiet "$@" > "$out/log" 2>&1 \
  || { cat "$out/log"; echo "accuracy_case: FAIL: $case did not run"; exit 1; }
args=()
for c in $checks; do args+=(--check "$c"); done
/usr/bin/python3 "$src/scripts/accuracy/measure.py" "$case" "$out/run" "${args[@]}"
