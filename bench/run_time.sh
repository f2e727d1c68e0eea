#!/usr/bin/env bash
# One command, the whole-run figure: the drop-impact case at the paper's resolution
# (cases/drop_impact.toml, dx = 0.2 mm, 9579 particles) for a fixed number of steps, on 1 and 2
# threads, repeated and interleaved (1 2 1 2 ...) so the machine's load drifts over both alike;
# prints wall time, particle-steps/s and peak RSS per run, and the medians. Then memory: peak RSS
# per particle of the 2D dam break and the 3D block of ~1e6 fluid particles (2 steps), and the
# marginal bytes per particle between ~1e5 and ~1e6 (which leaves out the fixed ~20 MB of code and
# libraries). Usage: bash bench/run_time.sh [steps=1000] [repeats=3] [extra --set for the drop...]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph ] || bash scripts/setup.sh
steps=${1:-1000}; repeats=${2:-3}; shift $(( $# > 2 ? 2 : $# ))
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive

run() {  # case threads steps extra... -> "wall_s psteps_per_s rss_kB particles"
  local case=$1 threads=$2 n=$3; shift 3
  /usr/bin/time -f "RSS %M" ./build/sph run "$case" --threads "$threads" --max-steps "$n" --quiet --force \
    --out "$work/run" --set time.end=1.0 --set output.interval=1.0 "$@" > "$work/log" 2>&1 \
    || { cat "$work/log" >&2; echo "run failed: $case" >&2; exit 1; }
  local wall ps rss np
  wall=$(sed -n 's/^wall time \([0-9.]*\) s.*/\1/p' "$work/log")
  ps=$(sed -n 's/.*s, \([0-9.e+]*\) particle-steps\/s.*/\1/p' "$work/log")
  rss=$(sed -n 's/^RSS \([0-9]*\)/\1/p' "$work/log")
  np=$(sed -n 's/.*= \([0-9]*\) particles$/\1/p' "$work/log")
  [ -n "$wall" ] && [ -n "$np" ] || { cat "$work/log" >&2; exit 1; }
  echo "$wall $ps $rss $np"
}
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "drop: cases/drop_impact.toml $*, $steps steps, time.end and output.interval = 1 s (one frame at the end only), $repeats repeats interleaved"
printf "%-8s %-7s %10s %18s %12s %16s\n" threads repeat "wall (s)" "particle-steps/s" "peak RSS" "RSS/particle"
declare -A walls rates
for r in $(seq 1 "$repeats"); do
  for t in 1 2; do
    out=$(run cases/drop_impact.toml "$t" "$steps" "$@") || exit 1
    read -r wall ps rss np <<< "$out"
    walls[$t]+="$wall "; rates[$t]+="$ps "
    printf "%-8s %-7s %10s %18s %9s kB %13s B\n" "$t" "$r" "$wall" "$ps" "$rss" "$(( rss * 1024 / np ))"
  done
done
for t in 1 2; do
  mw=$(echo "${walls[$t]}" | tr ' ' '\n' | grep . | median); mr=$(echo "${rates[$t]}" | tr ' ' '\n' | grep . | median)
  echo "median, $t thread(s): wall $mw s, $(awk -v r="$mr" 'BEGIN{printf "%.3g", r}') particle-steps/s"
done
r1=$(echo "${rates[1]}" | tr ' ' '\n' | grep . | median); r2=$(echo "${rates[2]}" | tr ' ' '\n' | grep . | median)
echo "speedup 1 -> 2 threads (medians): $(awk -v a="$r1" -v b="$r2" 'BEGIN{printf "%.2f", b/a}')"

echo
echo "memory (2 threads, 2 steps): peak RSS / particles, and marginal (RSS_1e6 - RSS_1e5) / (N_1e6 - N_1e5)"
for spec in "2D bench/cases/dam_break_2d.toml 4.47227e-4 1.41443e-4" "3D bench/cases/block_3d.toml 2.7027027e-3 1.26582278e-3"; do
  read -r dim case small big <<< "$spec"
  out=$(run "$case" 2 2 --set numerics.spacing="$small") || exit 1
  read -r _ _ rss1 np1 <<< "$out"
  out=$(run "$case" 2 2 --set numerics.spacing="$big") || exit 1
  read -r _ _ rss2 np2 <<< "$out"
  echo "$dim $case: $np1 particles $rss1 kB ($(( rss1 * 1024 / np1 )) B/particle); $np2 particles $rss2 kB ($(( rss2 * 1024 / np2 )) B/particle); marginal $(( (rss2 - rss1) * 1024 / (np2 - np1) )) B/particle"
done
