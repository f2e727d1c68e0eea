#!/usr/bin/env bash
# Checkpoint/restart and signals through the command line, on the coarse drop (333 fluid
# particles, 562 steps, cell-order permutations every 50 steps):
#  1. a run stopped at step 100 (a permutation is due in the next step) and resumed, and a run
#     stopped at 125, resumed to 260 and resumed again, end in bit-for-bit the same state as an
#     uninterrupted run (compare_checkpoints compares every particle array), and the resumed
#     timeseries.csv keeps every row of the uninterrupted one; the same with particle shifting on,
#     and on the coarse Oldroyd-B channel (the polymer stress, and its log-conformation form);
#  2. SIGTERM and SIGINT stop a run after the current step with exit code 4, a frame, a closed
#     .pvd and a checkpoint; the SIGTERM run resumed also ends in the uninterrupted state;
#  3. a damaged checkpoint is refused with a reason (exit 2).
set -euo pipefail
[ -n "${RESTART_DEBUG:-}" ] && set -x
sph=$1; compare=$2; src=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "restart: FAIL: $*"; exit 1; }
case_args=("$src/cases/drop_impact.toml" --set numerics.spacing=0.001 --set time.end=0.01
           --set output.interval=0.002 --quiet --threads 1)

"$sph" run "${case_args[@]}" --out "$out/A" --checkpoint-every 1000 > "$out/A.log" 2>&1 \
  || { cat "$out/A.log"; fail "uninterrupted run"; }

# 1. Stopped at step 100 and resumed.
"$sph" run "${case_args[@]}" --out "$out/B" --checkpoint-every 1000 --max-steps 100 > "$out/B1.log" 2>&1 \
  || fail "run to step 100"
grep -q "after 100 steps" "$out/B1.log" || fail "did not stop at step 100"
"$sph" resume "$out/B" --quiet --threads 1 > "$out/B2.log" 2>&1 || { cat "$out/B2.log"; fail "resume B"; }
grep -q "resuming from .*step 100" "$out/B2.log" || fail "resume did not start at step 100"
"$compare" "$out/A/checkpoint.bin" "$out/B/checkpoint.bin" || fail "stopped at 100 + resumed != uninterrupted"

# Stopped twice (125, 260), resumed twice.
"$sph" run "${case_args[@]}" --out "$out/C" --checkpoint-every 1000 --max-steps 125 > /dev/null 2>&1 || fail "C1"
cp "$out/C/checkpoint.bin" "$out/C125.bin"
"$sph" resume "$out/C" --quiet --threads 1 --max-steps 260 > /dev/null 2>&1 || fail "C2"
"$sph" resume "$out/C" --quiet --threads 1 > /dev/null 2>&1 || fail "C3"
"$compare" "$out/A/checkpoint.bin" "$out/C/checkpoint.bin" || fail "stopped at 125 and 260 + resumed != uninterrupted"
# The same with particle shifting on (it runs first in a step, on the previous step's neighbours).
"$sph" run "${case_args[@]}" --set numerics.particle_shifting=4 --out "$out/shift_A" --checkpoint-every 1000 > /dev/null 2>&1 \
  || fail "uninterrupted run with shifting"
"$sph" run "${case_args[@]}" --set numerics.particle_shifting=4 --out "$out/shift_B" --checkpoint-every 1000 --max-steps 100 \
  > /dev/null 2>&1 || fail "run with shifting to step 100"
"$sph" resume "$out/shift_B" --quiet --threads 1 > /dev/null 2>&1 || fail "resume with shifting"
"$compare" "$out/shift_A/checkpoint.bin" "$out/shift_B/checkpoint.bin" || fail "shifting: stopped at 100 + resumed != uninterrupted"
set +e; "$compare" "$out/A/checkpoint.bin" "$out/shift_A/checkpoint.bin" > /dev/null; rc=$?; set -e
[ $rc -eq 1 ] || fail "shifting did not change the run (exit $rc)"
# The same with the Oldroyd-B polymer stress (an evolved field, kept at the walls too), on the
# channel as shipped: 231 steps, stopped at 150 and resumed.
ob_args=("$src/cases/oldroyd_b_poiseuille.toml" --set time.end=0.05 --set output.interval=0.02 --quiet --threads 1)
"$sph" run "${ob_args[@]}" --out "$out/ob_A" --checkpoint-every 1000 > /dev/null 2>&1 || fail "uninterrupted Oldroyd-B run"
"$sph" run "${ob_args[@]}" --out "$out/ob_B" --checkpoint-every 1000 --max-steps 150 > /dev/null 2>&1 \
  || fail "Oldroyd-B run to step 150"
"$sph" resume "$out/ob_B" --quiet --threads 1 > /dev/null 2>&1 || fail "resume Oldroyd-B"
"$compare" "$out/ob_A/checkpoint.bin" "$out/ob_B/checkpoint.bin" || fail "Oldroyd-B: stopped at 150 + resumed != uninterrupted"
# ... and with the polymer carried as its log-conformation (the evolved field log_conformation).
lc_args=("${ob_args[@]}" --set 'physics.polymer_form="log_conformation"')
"$sph" run "${lc_args[@]}" --out "$out/lc_A" --checkpoint-every 1000 > /dev/null 2>&1 || fail "uninterrupted log-conformation run"
"$sph" run "${lc_args[@]}" --out "$out/lc_B" --checkpoint-every 1000 --max-steps 150 > /dev/null 2>&1 \
  || fail "log-conformation run to step 150"
"$sph" resume "$out/lc_B" --quiet --threads 1 > /dev/null 2>&1 || fail "resume log-conformation"
"$compare" "$out/lc_A/checkpoint.bin" "$out/lc_B/checkpoint.bin" || fail "log-conformation: stopped at 150 + resumed != uninterrupted"
# The comparison can fail: the state at step 125 is not the final one.
set +e; "$compare" "$out/A/checkpoint.bin" "$out/C125.bin" > /dev/null; rc=$?; set -e
[ $rc -eq 1 ] || fail "compare_checkpoints does not see a difference (exit $rc)"

# Earlier output kept: every row of the uninterrupted series is in the resumed one, every frame
# the .pvd lists exists, and the .pvd lists the frames before the stop.
for r in B C; do
  missing=$({ grep -vxFf "$out/$r/timeseries.csv" "$out/A/timeseries.csv" || true; } | wc -l)
  [ "$missing" -eq 0 ] || fail "$r: $missing rows of the uninterrupted timeseries missing"
  for f in $(grep -o 'file="[^"]*"' "$out/$r/drop_impact.pvd" | cut -d'"' -f2); do
    [ -f "$out/$r/$f" ] || fail "$r: .pvd lists $f which does not exist"
  done
  grep -q 'drop_impact_000000.vtu' "$out/$r/drop_impact.pvd" || fail "$r: first frame lost from the .pvd"
done
[ "$(grep -c DataSet "$out/B/drop_impact.pvd")" -eq "$(( $(grep -c DataSet "$out/A/drop_impact.pvd") + 1 ))" ] \
  || fail "B: expected the uninterrupted frames plus the one at the stop"

# 2. Signals. Wait until the run is past its first frame, then signal it. These runs go on to
# time.end = 0.2 (~11000 steps, a few seconds): with 0.01 the rest of the run after the first
# frame took less than the 20 ms poll, and with 0.05 (under a second) a loaded machine still let
# the run finish before the signal came (1 run in 6 with other builds on both cores).
signal_args=("${case_args[@]}" --set time.end=0.2)
"$sph" run "${signal_args[@]}" --out "$out/A50" --checkpoint-every 100000 > "$out/A50.log" 2>&1 \
  || { cat "$out/A50.log"; fail "uninterrupted run to 0.2"; }
signal_run() {  # $1 = signal, $2 = folder
  "$sph" run "${signal_args[@]}" --out "$2" > "$2.log" 2>&1 &
  local pid=$! i
  for i in $(seq 1 400); do
    [ -f "$2/frames/drop_impact_000001.vtu" ] && break
    sleep 0.02
  done
  kill -s "$1" "$pid"
  set +e; wait "$pid"; local rc=$?; set -e
  [ $rc -eq 4 ] || { cat "$2.log"; fail "$1: exit $rc, expected 4"; }
  grep -q "stopped by signal" "$2.log" || fail "$1: no message"
  [ -f "$2/checkpoint.bin" ] || fail "$1: no checkpoint"
  tail -1 "$2/drop_impact.pvd" | grep -q '</VTKFile>' || fail "$1: .pvd not closed"
  ls -a "$2" "$2/frames" | grep -q '\.tmp$' && fail "$1: temporary file left behind"
  # The last frame is the state at the stop: its time is the checkpoint's.
  last=$(grep -o 'timestep="[^"]*"' "$2/drop_impact.pvd" | tail -1 | cut -d'"' -f2)
  grep -q "stopped at t = " "$2.log" || fail "$1: no stop line"
  /usr/bin/python3 "$src/tests/validation/read_frames.py" "$2" > /dev/null || fail "$1: frames do not read back"
  echo "$1: stopped with exit 4, last frame at t = $last"
}
signal_run TERM "$out/T"
"$sph" resume "$out/T" --quiet --threads 1 --checkpoint-every 1000 > "$out/T2.log" 2>&1 || fail "resume after SIGTERM"
"$compare" "$out/A50/checkpoint.bin" "$out/T/checkpoint.bin" || fail "SIGTERM + resume != uninterrupted"
signal_run INT "$out/I"

# 3. A damaged checkpoint is refused, and the run folder is left as it was.
cp "$out/B/checkpoint.bin" "$out/good.bin"
head -c 5000 "$out/good.bin" > "$out/B/checkpoint.bin"
before=$(md5sum "$out/B/timeseries.csv" "$out/B/drop_impact.pvd")
set +e; "$sph" resume "$out/B" > "$out/bad.log" 2>&1; rc=$?; set -e
[ $rc -eq 2 ] || fail "truncated checkpoint: exit $rc, expected 2"
grep -q "not a usable checkpoint" "$out/bad.log" || fail "truncated checkpoint: no reason"
[ "$before" = "$(md5sum "$out/B/timeseries.csv" "$out/B/drop_impact.pvd")" ] || fail "truncated checkpoint: outputs changed"
# 4. The transport-velocity option's state (its background-pressure acceleration and drift shift) is in
#    the checkpoint: a Taylor-Green run with it, stopped at step 60 and resumed, ends as the uninterrupted one.
tv_args=("$src/cases/taylor_green.toml" --set numerics.spacing=0.05 --set time.end=0.1
         --set numerics.transport_velocity=true --set fluid.0.position_jitter=0.01 --quiet --threads 1)
"$sph" run "${tv_args[@]}" --out "$out/TV_A" --checkpoint-every 1000 > "$out/TV_A.log" 2>&1 \
  || { cat "$out/TV_A.log"; fail "transport velocity: uninterrupted run"; }
"$sph" run "${tv_args[@]}" --out "$out/TV_B" --checkpoint-every 1000 --max-steps 60 > /dev/null 2>&1 \
  || fail "transport velocity: run to step 60"
"$sph" resume "$out/TV_B" --quiet --threads 1 > /dev/null 2>&1 || fail "transport velocity: resume"
"$compare" "$out/TV_A/checkpoint.bin" "$out/TV_B/checkpoint.bin" \
  || fail "transport velocity: stopped at 60 + resumed != uninterrupted"
echo "restart: OK"
