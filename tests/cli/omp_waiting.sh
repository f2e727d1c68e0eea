#!/usr/bin/env bash
# How sph's OpenMP threads wait (io/cli/omp_waiting.cpp), checked against what libgomp itself
# reports (OMP_DISPLAY_ENV=verbose prints its settings when it loads, once per process image):
#  a. neither OMP_WAIT_POLICY nor GOMP_SPINCOUNT set: sph re-executes itself, libgomp's second
#     report has sph's spin count, and `sph info` names it as set by sph;
#  b. a user's OMP_WAIT_POLICY or GOMP_SPINCOUNT: no re-execution, libgomp has the user's
#     value and `sph info` names it as from the environment;
#  c. a run with sph's count gives the same timeseries as one with the user's passive policy.
set -euo pipefail
sph=$1; src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "omp_waiting: FAIL: $*"; exit 1; }
case_file=$src/cases/drop_impact.toml
info() { env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose "$@" "$sph" info "$case_file" > "$out/info.log" 2>&1; }
reports() { grep -c 'OPENMP DISPLAY ENVIRONMENT BEGIN' "$out/info.log"; }
last_report() { grep "$1 = " "$out/info.log" | tail -1 | sed "s/.*= '\(.*\)'/\1/"; }

info
header=$(grep '^threads: ' "$out/info.log") || fail "a: no threads line in sph info"
count=$(echo "$header" | sed -n 's/.*OpenMP waiting: GOMP_SPINCOUNT=\([0-9]*\) (set by sph.*/\1/p')
[ -n "$count" ] || fail "a: sph info does not name its own spin count: $header"
[ "$(reports)" = 2 ] || fail "a: expected 2 libgomp reports (before and after re-execution), got $(reports)"
[ "$(last_report GOMP_SPINCOUNT)" = "$count" ] || fail "a: libgomp runs with $(last_report GOMP_SPINCOUNT), sph says $count"

info OMP_WAIT_POLICY=active
[ "$(reports)" = 1 ] || fail "b: re-executed although OMP_WAIT_POLICY was set"
[ "$(last_report OMP_WAIT_POLICY)" = ACTIVE ] || fail "b: libgomp has $(last_report OMP_WAIT_POLICY), not ACTIVE"
grep -q '^threads: .*OpenMP waiting: OMP_WAIT_POLICY=active (from the environment)' "$out/info.log" \
  || fail "b: sph info does not name the user's policy: $(grep '^threads' "$out/info.log")"
info GOMP_SPINCOUNT=77
[ "$(reports)" = 1 ] || fail "b: re-executed although GOMP_SPINCOUNT was set"
[ "$(last_report GOMP_SPINCOUNT)" = 77 ] || fail "b: libgomp has GOMP_SPINCOUNT $(last_report GOMP_SPINCOUNT), not 77"
grep -q '^threads: .*OpenMP waiting: GOMP_SPINCOUNT=77 (from the environment)' "$out/info.log" \
  || fail "b: sph info does not name the user's spin count"

quick=(--set numerics.spacing=0.001 --set time.end=0.004 --set output.interval=0.002 --quiet --threads 2)
env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT "$sph" run "$case_file" "${quick[@]}" --out "$out/sph" > /dev/null
env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=passive "$sph" run "$case_file" "${quick[@]}" --out "$out/passive" > /dev/null
cmp -s "$out/sph/timeseries.csv" "$out/passive/timeseries.csv" || fail "c: the timeseries differ"
echo "omp_waiting: OK"
