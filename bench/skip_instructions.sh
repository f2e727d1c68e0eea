#!/usr/bin/env bash
# Noise-free companion of bench/skip.sh: instructions per time step (valgrind callgrind, 1 thread)
# of the drop scheme with each term switched off. Per step = (Ir of a 40-step run - Ir of a
# 20-step run) / 20, so set-up and output cancel. Also the per-step instructions of each pass
# (inclusive, from callgrind_annotate). Writes bench/results/skip_instructions.md. ~3 min.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/sph ] || bash scripts/setup.sh
command -v valgrind >/dev/null || apt-get -o DPkg::Lock::Timeout=600 install -y -qq valgrind
# valgrind 3.19 cannot run AVX-512, so this uses a generic x86-64 build of its own.
cmake -S . -B build-generic -DCMAKE_BUILD_TYPE=Release -DSPH_NATIVE=OFF > /dev/null
cmake --build build-generic -j"$(nproc)" --target sph > /dev/null
# Chosen here, so that sph does not re-execute itself to set its spin count (io/cli/omp_waiting.cpp):
# valgrind cannot follow that exec ("You cannot run ... directly"). One thread never waits.
export OMP_WAIT_POLICY=passive
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The drop lowered onto the wall, so every pass has work, at the paper's spacing.
common=(--threads 1 --quiet --force --set 'fluid.0.centre=[0.0,0.0103]' --set output.interval=0.12)
declare -A variants=(
  [full]=""
  [no_energy]="physics.energy=false"
  [no_artificial_viscosity]="physics.av_alpha=0.0"
  [no_viscosity]="physics.viscosity=0.0"
  [no_gravity]="physics.gravity=[0.0,0.0]"
)
order=(full no_energy no_artificial_viscosity no_viscosity no_gravity)
measure() {  # variant steps -> total Ir, and the callgrind file
  local name=$1 steps=$2 extra=()
  [ -n "${variants[$name]}" ] && extra=(--set "${variants[$name]}")
  valgrind --tool=callgrind --callgrind-out-file="$work/$name.$steps.out" \
    ./build-generic/sph run cases/drop_impact.toml "${common[@]}" "${extra[@]}" --max-steps "$steps" \
    --out "$work/run_$name" > /dev/null 2> "$work/$name.$steps.log"
  grep -E "^summary:" "$work/$name.$steps.out" | awk '{print $2}'
}
pass_ir() {  # callgrind file, function pattern -> inclusive Ir
  callgrind_annotate --inclusive=yes --threshold=100 "$1" 2>/dev/null | grep -E "$2" | head -1 | awk '{gsub(",","",$1); print $1}'
}
out=bench/results/skip_instructions.md
{
  echo "# Skipping what a scene does not need: instructions per step"
  echo
  echo "\`bash bench/skip_instructions.sh\`: valgrind $(valgrind --version | sed 's/valgrind-//') callgrind, 1 thread, generic x86-64 build, the drop at"
  echo "dx = 0.2 mm (cases/drop_impact.toml, h = 1.5 dx, lowered onto the wall). Instructions per step ="
  echo "(Ir of 40 steps - Ir of 20 steps) / 20: deterministic, unlike wall time on a shared machine."
  echo
  echo "| switched off | instructions/step (M) | saved (M) | vs full | velocity_gradient | wall_stress | hydro sweep |"
  echo "|---|---|---|---|---|---|---|"
} > "$out"
full=""
for name in "${order[@]}"; do
  a=$(measure "$name" 20); b=$(measure "$name" 40)
  per=$(( (b - a) / 20 ))
  [ -z "$full" ] && full=$per
  cols=()
  for pat in "velocityGradientPass" "wallStressPass" "hydroPass"; do
    ia=$(pass_ir "$work/$name.20.out" "$pat" || true); ib=$(pass_ir "$work/$name.40.out" "$pat" || true)
    if [ -n "$ia" ] && [ -n "$ib" ]; then cols+=("$(awk -v a="$ia" -v b="$ib" 'BEGIN{printf "%.2f M", (b-a)/20/1e6}')"); else cols+=("0 (not run)"); fi
  done
  echo "| ${name//_/ } | $(awk -v p=$per 'BEGIN{printf "%.2f", p/1e6}') | $(awk -v p=$per -v f=$full 'BEGIN{printf "%.2f", (f-p)/1e6}') | $(awk -v p=$per -v f=$full 'BEGIN{printf "%.3f", p/f}') | ${cols[0]} | ${cols[1]} | ${cols[2]} |" >> "$out"
done
cat >> "$out" <<'NOTE'

Reading it: a switched-off pass shows 0 (not run); the step saves that pass's whole cost plus the
term's share of the hydro sweep (e.g. no viscosity: the velocity-gradient and wall-stress passes
and the tau terms), and a switched-off term inside the sweep saves what the sweep loses.
NOTE
cat "$out"
