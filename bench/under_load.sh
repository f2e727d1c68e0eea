#!/usr/bin/env bash
# bench/under_load.sh OLD_SPH NEW_SPH [ROUNDS] [STEPS]: the paper's drop (cases/drop_impact.toml,
# STEPS steps, default 3000) on 1 and 2 threads as the README runs it (no OMP_WAIT_POLICY or
# GOMP_SPINCOUNT set), with OMP_WAIT_POLICY=passive and =active beside it, for two sph builds.
#   1. Under load: a busy loop pinned to core 1 (taskset) holds that core for the whole part.
#   2. Without it: the two builds' defaults, interleaved, as a ratio.
# Each round runs every configuration once, in an order that alternates between rounds (default
# 3 rounds); the tables give medians of the process's wall time (start-up included) and each
# run. SPIN_COUNTS="300 1000" adds 2-thread runs of NEW with GOMP_SPINCOUNT set to each.
# /proc/loadavg is printed before and after each part: the machine may be shared.
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2"); rounds=${3:-3}; steps=${4:-3000}
case_file=$(dirname "$(realpath "$0")")/../cases/drop_impact.toml
work=$(mktemp -d)
hog=
cleanup() { [ -n "$hog" ] && kill "$hog" 2> /dev/null; rm -rf "$work"; }
trap cleanup EXIT

# config: label|binary|threads|environment (none, or NAME=value)
configs_under_load=("before, 1 thread|$old|1|none" "before, 2 threads|$old|2|none"
                    "after, 1 thread|$new|1|none" "after, 2 threads|$new|2|none"
                    "2 threads, OMP_WAIT_POLICY=passive|$new|2|OMP_WAIT_POLICY=passive"
                    "2 threads, OMP_WAIT_POLICY=active|$new|2|OMP_WAIT_POLICY=active")
configs_quiet=("before, 1 thread|$old|1|none" "after, 1 thread|$new|1|none"
               "before, 2 threads|$old|2|none" "after, 2 threads|$new|2|none")
for n in ${SPIN_COUNTS:-}; do
  configs_under_load+=("2 threads, GOMP_SPINCOUNT=$n|$new|2|GOMP_SPINCOUNT=$n")
  configs_quiet+=("2 threads, GOMP_SPINCOUNT=$n|$new|2|GOMP_SPINCOUNT=$n")
done

run_part() {  # part name, then its configs; appends "part|label|seconds" to $work/times
  local part=$1; shift
  local configs=("$@") r k order
  for r in $(seq 1 "$rounds"); do
    order=$(seq 0 $((${#configs[@]} - 1)))
    [ $((r % 2)) -eq 0 ] && order=$(echo "$order" | tac)
    for k in $order; do
      IFS='|' read -r label bin threads environment <<< "${configs[$k]}"
      local envs=(-u OMP_WAIT_POLICY -u GOMP_SPINCOUNT)
      [ "$environment" != none ] && envs+=("$environment")
      local start end
      start=$(date +%s.%N)
      env "${envs[@]}" "$bin" run "$case_file" --threads "$threads" --max-steps "$steps" \
        --out "$work/run" --force --quiet > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
      end=$(date +%s.%N)
      echo "$part|$label|$(echo "$end - $start" | bc)" >> "$work/times"
    done
  done
}

echo "load before part 1: $(cut -d' ' -f1-3 /proc/loadavg)"
taskset -c 1 sh -c 'while :; do :; done' &
hog=$!
run_part "under load" "${configs_under_load[@]}"
kill "$hog"; hog=
echo "load after part 1: $(cut -d' ' -f1-3 /proc/loadavg)"
run_part "no competing process" "${configs_quiet[@]}"
echo "load after part 2: $(cut -d' ' -f1-3 /proc/loadavg)"

/usr/bin/python3 - "$work/times" "$steps" "$rounds" <<'PY'
import statistics, sys
path, steps, rounds = sys.argv[1], sys.argv[2], sys.argv[3]
parts = {}
for line in open(path):
    part, label, seconds = line.strip().split("|")
    parts.setdefault(part, {}).setdefault(label, []).append(float(seconds))
for part, runs in parts.items():
    print(f"\n{part}: {steps} steps of cases/drop_impact.toml (9579 particles), wall time in s, median of {rounds}\n")
    print("| configuration | median (s) | runs (s) |")
    print("|---|---|---|")
    for label, v in runs.items():
        print(f"| {label} | {statistics.median(v):.2f} | {' '.join(f'{x:.2f}' for x in v)} |")
    med = {k: statistics.median(v) for k, v in runs.items()}
    for t in ("1 thread", "2 threads"):
        b, a = runs.get(f"before, {t}"), runs.get(f"after, {t}")
        if b and a:
            ratios = [y / x for x, y in zip(b, a)]  # same round: interleaved pairs
            print(f"\n{t}: after/before {med[f'after, {t}'] / med[f'before, {t}']:.3f} (ratio of medians), "
                  f"per round {' '.join(f'{r:.3f}' for r in ratios)}")
    for who in ("before", "after"):
        if f"{who}, 1 thread" in med and f"{who}, 2 threads" in med:
            print(f"{who}: 2 threads / 1 thread = {med[f'{who}, 2 threads'] / med[f'{who}, 1 thread']:.3f}")
PY
