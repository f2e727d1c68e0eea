#!/usr/bin/env bash
# bench/sync/sync_costs.sh SPH_BENCH [REPETITIONS] [POLICY ...]: BM_OpenMpRegion and
# BM_OpenMpBarrier (bench/bm_sync.cpp) under each wait policy, the policies interleaved in each
# repetition (default 3). A policy is passive, active, default (neither variable set) or a
# GOMP_SPINCOUNT value; default list: passive default active 300 1000 10000. Prints the median
# and the smallest sync_us (time per region or barrier beyond the gap) of each.
set -euo pipefail
bench=$(realpath "$1"); reps=${2:-3}; shift 2 || shift $#
policies=("$@"); [ ${#policies[@]} -eq 0 ] && policies=(passive default active 300 1000 10000)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)"
for r in $(seq 1 "$reps"); do
  for p in "${policies[@]}"; do
    envs=(-u OMP_WAIT_POLICY -u GOMP_SPINCOUNT)
    case $p in default) ;; passive|active) envs+=(OMP_WAIT_POLICY=$p) ;; *) envs+=(GOMP_SPINCOUNT=$p) ;; esac
    env "${envs[@]}" "$bench" --benchmark_filter='^BM_OpenMp(Region|Barrier)/' --benchmark_format=json \
      > "$work/${p}_$r.json" 2> /dev/null
  done
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$work" "$reps" "${policies[@]}" <<'PY'
import json, statistics, sys
work, reps, policies = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
res = {}
for p in policies:
    for r in range(1, reps + 1):
        for b in json.load(open(f"{work}/{p}_{r}.json"))["benchmarks"]:
            name = b["name"].split("/min_time")[0]
            res.setdefault(name, {}).setdefault(p, []).append(b["sync_us"])
label = {"passive": "passive", "active": "active", "default": "unset (libgomp 300000)"}
cols = [label.get(p, f"GOMP_SPINCOUNT={p}") for p in policies]
print(f"sync_us: microseconds per region or barrier beyond the gap, median (smallest) of {reps}\n")
print("| benchmark | " + " | ".join(cols) + " |")
print("|---|" + "---|" * len(cols))
for name, d in res.items():
    print(f"| {name} | " + " | ".join(f"{statistics.median(d[p]):.1f} ({min(d[p]):.1f})" for p in policies) + " |")
PY
