#!/usr/bin/env bash
# End to end through the command line: a coarse drop run writes frames, a .pvd and
# timeseries.csv that VTK's Python reader loads; an existing run folder is not overwritten
# without --force; bad input exits non-zero with a message naming the key.
set -euo pipefail
sph=$1; src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "end_to_end: FAIL: $*"; exit 1; }

"$sph" run "$src/cases/drop_impact.toml" --set numerics.spacing=0.001 --set time.end=0.04 \
  --set output.interval=0.01 --out "$out/run" --quiet > "$out/log" 2>&1 || { cat "$out/log"; fail "run failed"; }
grep -q "finished at t = 0.04" "$out/log" || fail "no 'finished' line"
[ -f "$out/run/timeseries.csv" ] || fail "no timeseries.csv"
head -1 "$out/run/timeseries.csv" | grep -q "^time,T,width" || fail "timeseries header"
[ "$(ls "$out/run/frames" | wc -l)" -eq 5 ] || fail "expected 5 frames (t = 0, 0.01, ..., 0.04)"
ls -a "$out/run" "$out/run/frames" | grep -q '\.tmp$' && fail "temporary file left behind"
/usr/bin/python3 "$src/tests/validation/read_frames.py" "$out/run" --expect-energy || fail "frames do not read back"

# An earlier run is kept unless --force.
before=$(md5sum "$out/run/timeseries.csv")
if "$sph" run "$src/cases/drop_impact.toml" --set numerics.spacing=0.001 --out "$out/run" > "$out/log2" 2>&1; then
  fail "overwrote an earlier run without --force"
fi
grep -q -- "--force" "$out/log2" || fail "message does not mention --force"
[ "$before" = "$(md5sum "$out/run/timeseries.csv")" ] || fail "earlier results changed"

# Bad input: non-zero exit, message names key and value.
set +e
"$sph" info "$src/cases/drop_impact.toml" --set numerics.spacing=-1 > "$out/log3" 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || fail "bad spacing: exit $rc, expected 2"
grep -q "numerics.spacing" "$out/log3" || fail "bad spacing: key not named"
set +e
"$sph" run "$src/cases/drop_impact.toml" --set 'time.dt=1e-4' --out "$out/unstable" > "$out/log4" 2>&1; rc=$?
set -e
[ $rc -eq 2 ] || fail "unstable dt: exit $rc, expected 2"
grep -q "exceeds the stability limit" "$out/log4" || fail "unstable dt: no reason given"
[ ! -e "$out/unstable/timeseries.csv" ] || fail "unstable dt: output written"
"$sph" info "$src/cases/drop_impact.toml" > "$out/info" || fail "info failed"
grep -q "7957 fluid" "$out/info" || fail "info: the paper case should have 7957 fluid particles"
# A Weissenberg number above the stability map's range for the chosen form is warned of, naming the
# limit; one within it is not. The case file has the log-conformation form (its range: Wi = 1).
case_ob="$src/cases/drop_impact_oldroydb.toml"
info_err() {  # sph info's stderr in $out/wi.err
  "$sph" info "$case_ob" "$@" > /dev/null 2> "$out/wi.err" || fail "info $* failed: $(cat "$out/wi.err")"
}
plain=(--set 'physics.polymer_form="stress"')
info_err "${plain[@]}"
grep -q "warning: Wi = 1 is above 0.1, .* with the plain stress form" "$out/wi.err" \
  || fail "info: no warning for the plain form at Wi = 1"
info_err "${plain[@]}" --set physics.relaxation_time=0.002
! grep -q "warning" "$out/wi.err" || fail "info: a warning for the plain form at Wi = 0.1, within its range"
info_err
! grep -q "warning" "$out/wi.err" || fail "info: a warning for the log form at Wi = 1, within its range"
info_err --set physics.relaxation_time=0.06
grep -q "warning: Wi = 3 is above 1, .* with the log-conformation form" "$out/wi.err" \
  || fail "info: no warning for the log form at Wi = 3"
# With surface tension a drop radius under 5 spacings is warned of; the Laplace disc (R/20) is not.
"$sph" info "$src/cases/laplace_disc.toml" > /dev/null 2> "$out/st.err" || fail "info laplace_disc failed"
! grep -q "warning" "$out/st.err" || fail "info: a warning for the Laplace disc at R/20"
"$sph" info "$src/cases/laplace_disc.toml" --set numerics.spacing=2.5e-4 > /dev/null 2> "$out/st.err" \
  || fail "info laplace_disc at R/4 failed"
grep -q "warning: fluid\[0\] radius = 0.001 m is 4 spacings, under 5: its surface curvature is not resolved" "$out/st.err" \
  || fail "info: no warning for a disc of 4 spacings with surface tension"
echo "end_to_end: OK"
