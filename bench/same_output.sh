#!/usr/bin/env bash
# bench/same_output.sh OLD_SPH NEW_SPH [OUT]: a refactor changes no result. Runs the same set of
# cases with two sph binaries (drop; drop with shifting + density diffusion + slip + gradient
# correction; Taylor-Green with transport velocity; dam break; Poiseuille; the Oldroyd-B channel;
# the Oldroyd-B drop lowered onto the wall; the 3D drop started 2 dx
# above the wall, so that it spreads within the run; each on 1 and 2 threads, a few hundred to 3000
# steps) and compares timeseries.csv, every frame and the .pvd byte for byte.
# Prints each file that differs and the count; exit 1 if any differs. ~3 minutes per binary.
set -euo pipefail
old=$(realpath "$1"); new=$(realpath "$2"); out=${3:-$(mktemp -d)}
cd "$(dirname "$0")/.."
export OMP_WAIT_POLICY=passive
run_set() {  # binary folder
  local bin=$1 dir=$2 t
  mkdir -p "$dir"
  for t in 1 2; do
    "$bin" run cases/drop_impact.toml --threads $t --quiet --force --max-steps 3000 --set output.interval=0.001 \
      --out "$dir/drop_t$t" > /dev/null
    "$bin" run cases/drop_impact.toml --threads $t --quiet --force --max-steps 3000 --set output.interval=0.001 \
      --set numerics.particle_shifting=4.0 --set physics.density_diffusion=0.1 --set boundary.slip_length=0.0016 \
      --set numerics.gradient_correction=true --out "$dir/drop_options_t$t" > /dev/null
    "$bin" run cases/taylor_green.toml --threads $t --quiet --force --max-steps 300 --out "$dir/taylor_green_t$t" > /dev/null
    "$bin" run cases/dam_break.toml --threads $t --quiet --force --max-steps 500 --out "$dir/dam_break_t$t" > /dev/null
    "$bin" run cases/poiseuille.toml --threads $t --quiet --force --max-steps 500 --out "$dir/poiseuille_t$t" > /dev/null
    "$bin" run cases/oldroyd_b_poiseuille.toml --threads $t --quiet --force --max-steps 1000 --set output.interval=0.005 \
      --out "$dir/oldroyd_b_channel_t$t" > /dev/null
    "$bin" run cases/drop_impact_oldroydb.toml --threads $t --quiet --force --max-steps 1500 --set output.interval=0.001 \
      --set 'fluid.0.centre=[0.0,0.0106]' --out "$dir/oldroyd_b_drop_t$t" > /dev/null
    "$bin" run cases/drop_impact_3d.toml --threads $t --quiet --force --set time.end=0.004 --set output.interval=0.001 \
      --set 'fluid.0.centre=[0.0,0.0,0.0116]' --out "$dir/drop_3d_t$t" > /dev/null
  done
}
run_set "$old" "$out/old"
run_set "$new" "$out/new"
n=0; differ=0
for run in "$out"/old/*/; do
  for f in "$run"timeseries.csv "$run"frames/*.vtu "$run"*.pvd; do
    [ -e "$f" ] || continue
    rel=${f#"$out"/old/}
    n=$((n + 1))
    cmp -s "$f" "$out/new/$rel" || { echo "differs: $rel"; differ=$((differ + 1)); }
  done
done
echo "compared $n files: $differ differ ($out)"
[ "$differ" -eq 0 ]
