#!/usr/bin/env bash
# The long run of issue 6: the drop case at the paper's resolution (dx = 0.2 mm, 9579 particles)
# to T = t U / D = 20, i.e. time.end = 20 x case.reference_time (0.02 s) = 0.4 s, with 2 threads
# (142223 steps: about 11 minutes on 2 idle cores at the 212 steps/s of the T = 6 figure; it took
# 53 on the shared machine), checkpointed every
# 20000 steps (an interrupted run goes on with `build/sph resume runs/long_run`). Then
# scripts/long_run_report.py checks it stayed sound (no NaN, no penetration, density deviation
# under 3%, min pair distance / dx above 0.5, over every timeseries sample) and writes
# bench/results/long_run.md.
# usage: [RESULT=name] bash scripts/long_run.sh [extra sph options]
#   e.g. RESULT=long_run_dd_T6 bash scripts/long_run.sh --set time.end=0.12 --set physics.density_diffusion=0.1
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph ] || bash scripts/setup.sh
export OMP_WAIT_POLICY=passive
result=${RESULT:-long_run}
out=runs/$result
set +e
./build/sph run cases/drop_impact.toml --set time.end=0.4 --threads 2 --out "$out" --force --quiet \
  --checkpoint-every 20000 "$@" > "$out.log" 2>&1
rc=$?
set -e
mkdir -p bench/results
REPRODUCE="${RESULT:+RESULT=$RESULT }bash scripts/long_run.sh $*" /usr/bin/python3 scripts/long_run_report.py "$out" --exit-code $rc --log "$out.log" | tee "bench/results/$result.md"
