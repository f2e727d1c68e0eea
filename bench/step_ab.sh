#!/usr/bin/env bash
# bench/step_ab.sh OLD_SPH_BENCH NEW_SPH_BENCH [ROUNDS] [FILTER]: interleaved A/B of whole steps.
# Runs the benchmarks FILTER (default BM_Step_Drop and BM_Step_DamBreak2D/N:100000, 1 and 2
# threads) of the two builds in turn, the order alternating each round (default 5 rounds), and
# prints each benchmark's median ms/step of both, their ratio and every run. The machine's state
# drifts within minutes; only ratios of interleaved runs mean much.
# WAIT=passive (default) runs with OMP_WAIT_POLICY=passive; WAIT=N with GOMP_SPINCOUNT=N (sph's own
# choice is 300: io/cli/omp_waiting.cpp); WAIT=libgomp with neither (libgomp's long default spin).
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2"); rounds=${3:-5}
filter=${4:-'BM_Step_Drop/threads|BM_Step_DamBreak2D/N:100000/'}
unset OMP_WAIT_POLICY GOMP_SPINCOUNT
case "${WAIT:-passive}" in
  passive) export OMP_WAIT_POLICY=passive ;;
  libgomp) ;;
  *) export GOMP_SPINCOUNT="$WAIT" ;;
esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for r in $(seq 1 "$rounds"); do
  if [ $((r % 2)) -eq 1 ]; then order="old new"; else order="new old"; fi
  for v in $order; do
    bin=$old; [ "$v" = new ] && bin=$new
    "$bin" --benchmark_filter="$filter" --benchmark_format=json > "$work/${v}_$r.json" 2> /dev/null
  done
done
/usr/bin/python3 - "$work" "$rounds" <<'PY'
import json, statistics, sys
work, rounds = sys.argv[1], int(sys.argv[2])
res = {}
for v in ("old", "new"):
    for r in range(1, rounds + 1):
        for b in json.load(open(f"{work}/{v}_{r}.json"))["benchmarks"]:
            res.setdefault(b["name"].split("/min_time")[0], {}).setdefault(v, []).append(b["real_time"])
print(f"| benchmark | before (ms/step, median of {rounds}) | after | after/before | runs before | runs after |")
print("|---|---|---|---|---|---|")
for name, d in res.items():
    o, n = statistics.median(d["old"]), statistics.median(d["new"])
    print(f"| {name} | {o:.3f} | {n:.3f} | {n / o:.3f} | {' '.join(f'{x:.2f}' for x in d['old'])} | "
          f"{' '.join(f'{x:.2f}' for x in d['new'])} |")
PY
