#!/usr/bin/env bash
# bench/build_time.sh [TREE]: CPU seconds (user + sys) to compile each engine/*.cpp of TREE (default:
# this checkout) alone, with the Release flags of CMakeLists.txt; the sum is the engine's build time.
# CPU time, not wall time, so a second job on the other core disturbs it less (it still does: run
# the trees to compare one after the other, twice or more). Results: bench/results/build_time.md.
set -euo pipefail
tree=${1:-$(cd "$(dirname "$0")/.." && pwd)}
times=$(mktemp)
trap 'rm -f "$times"' EXIT
for f in "$tree"/engine/*.cpp; do
  /usr/bin/time -f "%U %S" -o "$times" c++ -DFMT_SHARED -I"$tree" -isystem /usr/include/eigen3 -O3 -DNDEBUG -Wall \
    -Wextra -ffp-contract=off -fno-math-errno -march=native -fopenmp -std=c++20 -c "$f" -o /dev/null 2> /dev/null
  awk -v f="$(basename "$f")" '{printf "%s %.2f\n", f, $1 + $2}' "$times"
done | awk '{print; total += $2} END {printf "total %.2f\n", total}'
