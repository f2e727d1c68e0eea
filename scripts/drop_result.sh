#!/usr/bin/env bash
# Reproduces the drop-impact table and plot of docs/validation.md with one command: runs the case at
# dx = 1, 0.5 and 0.2 mm (the paper's) to T = 6 with 2 threads (about 8 minutes on 2 cores),
# then writes bench/results/drop_width.md (table) and bench/results/drop_width.png (plot).
# usage: [RESULT=name] bash scripts/drop_result.sh [extra sph options]
#   e.g. RESULT=drop_width_h13 bash scripts/drop_result.sh --set numerics.smoothing_ratio=1.3
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph ] || bash scripts/setup.sh
export OMP_WAIT_POLICY=passive
result=${RESULT:-drop_width}
runs=()
for dx in 0.001 0.0005 0.0002; do
  out="runs/${result}_dx${dx}"
  ./build/sph run cases/drop_impact.toml --set numerics.spacing=$dx --threads 2 --out "$out" --force --quiet "$@" \
    | tee "$out.log" | grep -E "^(case|  dx|  dt|finished|wall time)"
  runs+=("$out")
done
mkdir -p bench/results
/usr/bin/python3 scripts/drop_report.py "${runs[@]}" --label "dx=1mm" "dx=0.5mm" "dx=0.2mm" \
  --png "bench/results/$result.png" | tee "bench/results/$result.md"
