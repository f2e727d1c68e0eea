#!/usr/bin/env bash
# The health monitor through the command line (coarse drop, 333 fluid particles): a failing run
# exits 3 with a plain reason (what, which ids, step and time, likely cause), and leaves the last
# good frame and a frame whose health_flag array marks exactly the particles named.
#  a. density deviation above health.max_density_deviation (set to 0.5%, the impact exceeds it);
#  b. a drop thrown sideways out of the domain box;
#  c. a fixed dt 4 x above the CFL limit (allowed by time.allow_unstable): the cause names the limit;
#  d. surface tension on (We = 1, Re = 100; rho U_max^2 dx / sigma < 1: the capillary stress rules at
#     the particle scale): particles clustered below 0.3 dx; the reason names the pair, the cause
#     surface tension;
#  e. the same at We = 1000 (the flow's inertia rules): the impact clusters as it does with no surface
#     tension, which the monitor does not stop either: a warning that names the flow, and the run ends.
# The triggers one by one (NaN/Inf in each field, inside a wall, dt collapse) are in
# tests/unit/test_health.cpp.
set -euo pipefail
sph=$1; src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "health: FAIL: $*"; exit 1; }
common=(--set numerics.spacing=0.001 --set time.end=0.04 --set output.interval=0.01 --quiet --threads 1)

# $1 = folder, $2 = expected reason (grep pattern), $3 = expected cause; the rest: the sph run arguments.
expect_failure() {
  local dir=$1 reason=$2 cause=$3; shift 3
  set +e; "$sph" run "$@" "${common[@]}" --out "$dir" > "$dir.log" 2>&1; local rc=$?; set -e
  [ $rc -eq 3 ] || { cat "$dir.log"; fail "$dir: exit $rc, expected 3"; }
  grep -q "failed its health check at step [0-9]*, t = " "$dir.log" || fail "$dir: no step/time"
  grep -q "$reason" "$dir.log" || { cat "$dir.log"; fail "$dir: reason '$reason' not given"; }
  grep -q "likely cause: .*$cause" "$dir.log" || { cat "$dir.log"; fail "$dir: cause '$cause' not given"; }
  # The named ids are the flagged particles of the last frame; the frame before it has no flags.
  ids=$(grep -o '(ids [0-9, ]*' "$dir.log" | head -1 | tr -dc '0-9,' )
  /usr/bin/python3 - "$dir" "$ids" <<'PY' || fail "$dir: frames do not mark the particles named"
import sys, xml.etree.ElementTree as ET, os
import vtk
from vtk.util.numpy_support import vtk_to_numpy
run, ids = sys.argv[1], [int(i) for i in sys.argv[2].split(',') if i]
pvd = [d.get('file') for d in ET.parse([os.path.join(run, f) for f in os.listdir(run) if f.endswith('.pvd')][0]).iter('DataSet')]
def read(f):
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(os.path.join(run, f)); r.Update()
    return r.GetOutput().GetPointData()
bad, good = read(pvd[-1]), read(pvd[-2])
flag = vtk_to_numpy(bad.GetArray('health_flag'))
pid = vtk_to_numpy(bad.GetArray('id'))
flagged = set(pid[flag == 1].tolist())
assert good.GetArray('health_flag') is None, 'last good frame is flagged'
assert flagged and set(ids) <= flagged, (ids, sorted(flagged)[:20])
print(f'{run}: {len(flagged)} particle(s) flagged in {pvd[-1]}, last good frame {pvd[-2]}')
PY
}

expect_failure "$out/a" "density more than 0.5% from rho0" "compression" \
  "$src/cases/drop_impact.toml" --set health.max_density_deviation=0.005
sed -e 's/velocity = \[0.0, -1.0\]/velocity = [5.0, 0.0]/' -e 's/max = \[0.05, 0.06\]/max = [0.02, 0.06]/' \
  "$src/cases/drop_impact.toml" > "$out/sideways.toml"
expect_failure "$out/b" "outside the domain box" "enlarge the domain box" "$out/sideways.toml"
expect_failure "$out/c" "fluid particle(s)" "above the cfl limit" \
  "$src/cases/drop_impact.toml" --set time.dt=7e-5 --set time.allow_unstable=true
expect_failure "$out/d" "dx apart, closer than 0.3 dx (particle clustering)" "surface tension (physics.surface_tension = 20 N/m)" \
  "$src/cases/drop_impact.toml" --set physics.viscosity=0.2 --set physics.surface_tension=20
"$sph" run "$src/cases/drop_impact.toml" --set physics.viscosity=0.2 --set physics.surface_tension=0.02 "${common[@]}" \
  --out "$out/e" > "$out/e.log" 2>&1 || { cat "$out/e.log"; fail "e: exit $?, expected 0"; }
grep -q "^warning: step [0-9]*, .*(particle clustering).*; not stopped: the flow compressed the lattice" "$out/e.log" ||
  { cat "$out/e.log"; fail "e: no warning naming the flow"; }
[ "$(grep -c '(particle clustering)' "$out/e.log")" -eq 1 ] || fail "e: the warning is not given once"
echo "health: OK"
