#!/usr/bin/env bash
# One command: regenerate bench/results/performance.md and its plots (PNG). Runs sph_bench
# (medians of 3 repetitions, randomly interleaved so the shared machine's drift hits every
# benchmark alike), bench/run_time.sh and bench/peers/compare.sh, then
# bench/performance_report.py. About 5 minutes on 2 cores (measured 4m45s on the shared machine).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph_bench ] || bash scripts/setup.sh
export OMP_WAIT_POLICY=passive
out=bench/results/performance
mkdir -p "$out"
common=(--benchmark_repetitions=3 --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
        --benchmark_out_format=json)
# Every pass and neighbour benchmark, 2D and 3D, N = 1e4 and 1e5, 1 and 2 threads; at N = 1e6 (2D)
# the neighbour search and the two fluid sweeps. (The 3D 1e6 cases are in sph_bench too, ~2-5 s a
# sweep each; left out here to keep this under ~15 minutes on the shared machine.)
fams='CellListBuild|NeighbourListBuild|NeighbourSum|NeighbourSum_Shuffled|EquationOfState|WallPressure|VelocityGradient|VelocityGradient_CellScan|Continuity|Momentum|Energy|Hydro|Hydro_CellScan|Hydro_Dynamic|Momentum_Shuffled|Momentum_NaiveAoS'
./build/sph_bench "${common[@]}" --benchmark_out=$out/passes.json \
  --benchmark_filter="^BM_($fams)/[23]d/N:(10000|100000)/|^BM_(CellListBuild|NeighbourListBuild|NeighbourSum|VelocityGradient|Hydro|Hydro_CellScan|Momentum|Momentum_NaiveAoS)/2d/N:1000000/|^BM_WriteVtu/" > $out/passes.txt
# Brute force against the cell list in the same run; O(N^2) at 1e5 costs ~10 s a sweep, so there on 2 threads only.
./build/sph_bench "${common[@]}" --benchmark_out=$out/brute.json \
  --benchmark_filter='^BM_NeighbourSum(_BruteForce)?/2d/N:10000/|^BM_NeighbourSum/2d/N:100000/|^BM_NeighbourSum_BruteForce/2d/N:100000/threads:2' > $out/brute.txt
# Whole steps: the paper's drop (h/dx = 1.3, lowered onto the wall), the 3D drop (D/25, lowered too)
# and the dam break, N = 1e4..1e6.
# Five repetitions here: the speedup and 1e6/1e4 floors are ratios of these medians, and on the
# shared machine one disturbed repetition of three moves a median by 5-10%.
./build/sph_bench "${common[@]}" --benchmark_repetitions=5 --benchmark_out=$out/step.json \
  --benchmark_filter='^BM_Step_Drop/|^BM_Step_Drop3D/|^BM_Step_DamBreak2D/' > $out/step.txt
bash bench/run_time.sh 1000 3 > $out/run_time.txt
bash bench/peers/compare.sh 400 3 > $out/peers.txt
/usr/bin/python3 bench/performance_report.py $out > bench/results/performance.md
cat bench/results/performance.md
