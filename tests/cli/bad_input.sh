#!/usr/bin/env bash
# Bad input never costs a result: every case below is run with --force onto the folder of an
# earlier, finished run. Each must exit with its code (2 bad input, 5 output cannot be written),
# print its own message, and leave the earlier run's files byte for byte as they were (bad input
# is found before --force clears anything). The messages' wording for the case-file errors is
# checked in detail by tests/unit/test_case_file.cpp; here it is the command line's behaviour.
set -euo pipefail
sph=$1; src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
fail() { echo "bad_input: FAIL: $*"; exit 1; }
drop=$src/cases/drop_impact.toml
quick=(--set numerics.spacing=0.001 --set time.end=0.004 --set output.interval=0.002 --quiet --threads 1)

"$sph" run "$drop" "${quick[@]}" --out "$out/earlier" --checkpoint-every 100 > /dev/null 2>&1 || fail "earlier run"
snapshot() { (cd "$out/earlier" && find . -type f | sort | xargs md5sum); }
before=$(snapshot)

# $1 = label, $2 = expected exit code, $3 = message pattern; then the sph arguments.
expect() {
  local label=$1 code=$2 pattern=$3; shift 3
  set +e; "$@" > "$out/$label.log" 2>&1; local rc=$?; set -e
  [ $rc -eq "$code" ] || { cat "$out/$label.log"; fail "$label: exit $rc, expected $code"; }
  grep -q -- "$pattern" "$out/$label.log" || { cat "$out/$label.log"; fail "$label: message lacks '$pattern'"; }
  [ "$before" = "$(snapshot)" ] || fail "$label: the earlier run's files changed"
  echo "$label: exit $rc, $(grep -m1 -- "$pattern" "$out/$label.log" | cut -c1-150)"
}
onto=(--out "$out/earlier" --force)

printf '[case]\nname = "x"\ndimension = = 2\n' > "$out/malformed.toml"
expect malformed_toml 2 "line 3, column .*TOML syntax error" "$sph" run "$out/malformed.toml" "${onto[@]}"
expect unknown_key 2 "physics.viscosty: unknown key" "$sph" run "$drop" --set physics.viscosty=1 "${onto[@]}"
expect wrong_type 2 'numerics.spacing = "big": must be a number' "$sph" run "$drop" --set 'numerics.spacing="big"' "${onto[@]}"
grep -v '^density' "$drop" > "$out/no_density.toml"
expect missing_key 2 "physics.density: required key is missing" "$sph" run "$out/no_density.toml" "${onto[@]}"
expect zero_spacing 2 "numerics.spacing = 0 m: must be > 0" "$sph" run "$drop" --set numerics.spacing=0 "${onto[@]}"
expect negative_spacing 2 "numerics.spacing = -0.001 m: must be > 0" "$sph" run "$drop" --set numerics.spacing=-0.001 "${onto[@]}"
expect fluid_in_wall 2 "fluid\[0\] overlaps a wall" "$sph" run "$drop" --set 'fluid.0.centre=[0.0,0.0095]' "${onto[@]}"
expect no_particles 2 "no particles" "$sph" run "$drop" --set fluid.0.radius=5e-5 "${onto[@]}"
expect dt_above_limit 2 "exceeds the stability limit" "$sph" run "$drop" --set time.dt=1e-4 "${onto[@]}"
# Started as MPI ranks (the launcher's environment, as mpirun sets it): refused until a case is split over
# ranks, so that N copies do not write the same folder; rank 0 alone says so. One rank is a plain run.
expect mpi_ranks 2 "started as 2 MPI ranks (OMPI_COMM_WORLD_SIZE = 2)" env OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 "$sph" run "$drop" "${onto[@]}"
expect mpi_ranks_resume 2 "started as 4 MPI ranks (PMI_SIZE = 4)" env PMI_SIZE=4 PMI_RANK=0 "$sph" resume "$out/earlier"
set +e; env OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=1 "$sph" run "$drop" "${onto[@]}" > "$out/rank1.log" 2>&1; rc=$?; set -e
[ $rc -eq 2 ] && [ ! -s "$out/rank1.log" ] || { cat "$out/rank1.log"; fail "mpi rank 1: exit $rc, expected 2 and no output"; }
env OMPI_COMM_WORLD_SIZE=1 "$sph" info "$drop" > /dev/null 2>&1 || fail "one MPI rank: sph info failed"
expect dt_above_capillary_limit 2 "time.dt = 5e-06 s: exceeds the stability limit 2.413e-06 s (capillary limit, dt <= 0.25 sqrt(rho0 h^3 / (2 pi sigma))" \
  "$sph" run "$src/cases/laplace_disc.toml" --set numerics.spacing=1e-4 --set physics.surface_tension=7 --set time.dt=5e-6 "${onto[@]}"
expect lonely_polymer_form 2 'physics.polymer_form = "log_conformation": only applies with physics.polymer_viscosity > 0' \
  "$sph" run "$drop" --set 'physics.polymer_form="log_conformation"' "${onto[@]}"
expect unknown_polymer_form 2 'physics.polymer_form = "log": must be one of "stress", "log_conformation"' \
  "$sph" run "$src/cases/oldroyd_b_poiseuille.toml" --set 'physics.polymer_form="log"' "${onto[@]}"
expect negative_surface_tension 2 "physics.surface_tension = -0.07 N/m: must be >= 0" \
  "$sph" run "$drop" --set physics.surface_tension=-0.07 "${onto[@]}"
expect unknown_surface_tension_model 2 'physics.surface_tension_model = "pairwise": must be one of "csf", "cohesion"' \
  "$sph" run "$drop" --set physics.surface_tension=0.07 --set 'physics.surface_tension_model="pairwise"' "${onto[@]}"
sessile=$src/cases/sessile_drop.toml
expect contact_angle_zero 2 "boundary.contact_angle = 0 degrees: must be in (0, 180)" \
  "$sph" run "$sessile" --set boundary.contact_angle=0 "${onto[@]}"
expect contact_angle_180 2 "boundary.contact_angle = 180 degrees: must be in (0, 180)" \
  "$sph" run "$sessile" --set boundary.contact_angle=180 "${onto[@]}"
expect contact_angle_no_wall 2 "boundary.contact_angle = 60 degrees: the case has no \[\[wall\]\] for the fluid to meet" \
  "$sph" run "$src/cases/laplace_disc.toml" --set boundary.contact_angle=60 "${onto[@]}"
expect contact_angle_with_cohesion 2 'boundary.contact_angle = 60 degrees: needs physics.surface_tension_model = "csf"' \
  "$sph" run "$sessile" --set boundary.contact_angle=60 --set 'physics.surface_tension_model="cohesion"' "${onto[@]}"
expect contact_angle_no_surface_tension 2 "boundary.contact_angle = 60 degrees: needs physics.surface_tension > 0" \
  "$sph" run "$sessile" --set boundary.contact_angle=60 --set physics.surface_tension=0 "${onto[@]}"
expect existing_folder 2 "pass --force to overwrite" "$sph" run "$drop" "${quick[@]}" --out "$out/earlier"

# A place nobody can create a folder in, root included (procfs).
expect unwritable_folder 5 "cannot create the run folder" "$sph" run "$drop" "${quick[@]}" --out /proc/sph_no_such_dir/run
[ ! -e /proc/sph_no_such_dir ] || fail "unwritable: something was created"

# A full disk, also for root: a file size limit of 64 KiB (SIGXFSZ ignored, so writes fail with
# EFBIG) lets the frames (~40 KiB) through but not the checkpoint (~110 KiB). The run folder of
# the earlier run is resumed under the limit: its next checkpoint cannot be written, the run stops
# with exit 5, and the checkpoint it had stays as it was (the writes are atomic), as do its frames.
cp -r "$out/earlier" "$out/full"
ck=$(md5sum < "$out/full/checkpoint.bin")
set +e
( trap '' XFSZ; ulimit -f 64; exec "$sph" resume "$out/full" --quiet --threads 1 --checkpoint-every 50 ) > "$out/full.log" 2>&1
rc=$?
set -e
[ $rc -eq 5 ] || { cat "$out/full.log"; fail "full disk: exit $rc, expected 5"; }
grep -q "error: output: cannot write .*checkpoint.bin.*File too large" "$out/full.log" || { cat "$out/full.log"; fail "full disk: no reason"; }
[ "$ck" = "$(md5sum < "$out/full/checkpoint.bin")" ] || fail "full disk: the earlier checkpoint changed"
ls -a "$out/full" | grep -q '\.tmp$' && fail "full disk: temporary file left behind"
/usr/bin/python3 "$src/tests/validation/read_frames.py" "$out/full" > /dev/null || fail "full disk: frames unreadable"
"$sph" resume "$out/full" --quiet --threads 1 > /dev/null 2>&1 || fail "full disk: the kept checkpoint does not resume"
echo "full_disk: exit 5, $(grep -m1 'error: output' "$out/full.log" | cut -c1-150)"
echo "bad_input: OK"
