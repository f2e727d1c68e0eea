#!/usr/bin/env bash
# One command: measure what each switched-off term saves (BM_Step variants, 1 and 2 threads,
# medians of 5, repetitions of all variants randomly interleaved so drift in the machine's load
# hits every variant alike) and write bench/results/skip.md. About 3 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph_bench ] || bash scripts/setup.sh
mkdir -p bench/results
OMP_WAIT_POLICY=passive ./build/sph_bench --benchmark_filter='^BM_Step_(Drop|EllipticalDrop)' --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_out=bench/results/skip.json --benchmark_out_format=json
/usr/bin/python3 bench/skip_report.py bench/results/skip.json > bench/results/skip.md
cat bench/results/skip.md
