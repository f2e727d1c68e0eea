#!/usr/bin/env bash
# One command: our engine (A) and PySPH (B) on the same drop-impact case, interleaved A B A B A B,
# 2 threads, OMP_WAIT_POLICY=passive, solve loop only; prints each run's particle-steps/s, the
# medians and their ratio A/B.
# The case: cases/drop_impact.toml at the paper's resolution (dx = 0.2 mm, 9579 particles) with
# h/dx = 1.3 (the performance floor's setting), a fixed dt = 2e-6 s (below both engines' viscous
# limit 0.125 h^2/nu = 2.1e-6 s), and the drop lowered onto the wall (centre y = 10.3 mm) so the
# wall boundary is at work in both. PySPH starts from our engine's first frame: the same particles.
# Our figure is the `sph run` wall time of the step loop; PySPH's is solver.solve() (its setup and
# Cython compilation excluded; the first run compiles, ~20 s, and is not timed).
# Usage: bash bench/peers/compare.sh [steps=400] [repeats=3]
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-400}; repeats=${2:-3}
[ -x build/sph ] || bash scripts/setup.sh
if ! /usr/bin/python3 -c "import pysph" 2>/dev/null; then
  apt-get -o DPkg::Lock::Timeout=600 install -y -qq python3-pysph > /dev/null
fi
export OMP_WAIT_POLICY=passive OMP_NUM_THREADS=2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dx=2e-4; hdx=1.3; c0=20; dt=2e-6
case_args=(cases/drop_impact.toml --threads 2 --quiet --force --set numerics.smoothing_ratio=$hdx
           --set 'fluid.0.centre=[0.0,0.0103]' --set time.dt=$dt --set output.interval=0.12)
./build/sph run "${case_args[@]}" --max-steps 1 --out "$work/init" > /dev/null
frame=$(ls "$work"/init/frames/*_000000.vtu)
peer=(/usr/bin/python3 bench/peers/pysph_drop.py "$frame" --dx $dx --hdx $hdx --c0 $c0 --dt $dt
      --eta 4.0 --alpha 0.05 --gy -9.81)
"${peer[@]}" --steps 2 > /dev/null  # compile PySPH's kernels once, untimed

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "drop, dx = $dx m, h/dx = $hdx, c0 = $c0 m/s, dt = $dt s, $steps steps, 2 threads; PySPH $(/usr/bin/python3 -c 'import pysph; print(pysph.__version__)') AdamiHuAdamsScheme"
ours=(); theirs=()
for r in $(seq 1 "$repeats"); do
  a=$(./build/sph run "${case_args[@]}" --max-steps "$steps" --out "$work/ours" | sed -n 's/.*s, \([0-9.e+]*\) particle-steps\/s.*/\1/p')
  echo "A sph    run $r: $a particle-steps/s"
  b=$("${peer[@]}" --steps "$steps" | sed -n 's/.*s, \([0-9.e+]*\) particle-steps\/s.*/\1/p')
  echo "B PySPH  run $r: $b particle-steps/s"
  ours+=("$a"); theirs+=("$b")
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }
ma=$(median "${ours[@]}"); mb=$(median "${theirs[@]}")
echo "median: sph $(awk -v x="$ma" 'BEGIN{printf "%.3g", x}') particle-steps/s, PySPH $(awk -v x="$mb" 'BEGIN{printf "%.3g", x}') particle-steps/s"
echo "ratio sph / PySPH: $(awk -v a="$ma" -v b="$mb" 'BEGIN{printf "%.2f", a/b}')"
