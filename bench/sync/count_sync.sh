#!/usr/bin/env bash
# bench/sync/count_sync.sh SPH [CASE] [THREADS]: parallel regions and barriers per step of CASE
# (default cases/drop_impact.toml) on THREADS threads (default 2), counted by an LD_PRELOAD shim
# around libgomp's GOMP_parallel and GOMP_barrier (count_sync.c): the difference between a run of
# 400 steps and one of 200, over 200, so the set-up's regions drop out.
set -euo pipefail
here=$(dirname "$(realpath "$0")")
sph=$(realpath "$1"); case_file=$(realpath "${2:-$here/../../cases/drop_impact.toml}"); threads=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 -shared -fPIC -fopenmp "$here/count_sync.c" -o "$work/count_sync.so" -ldl
for n in 200 400; do
  COUNT_SYNC_OUT="$work/$n.txt" OMP_WAIT_POLICY=passive LD_PRELOAD="$work/count_sync.so" \
    "$sph" run "$case_file" --threads "$threads" --max-steps "$n" --out "$work/run" --force --quiet > /dev/null
done
echo "per step of $(basename "$case_file") on $threads threads:"
paste "$work/200.txt" "$work/400.txt" | awk '{ printf "  %-15s %g\n", $1, ($4 - $2) / 200 }'
