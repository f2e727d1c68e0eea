#!/usr/bin/env bash
# Renders one frame of a small drop run through ParaView (scripts/pvbatch, io/paraview/drop_figures.py)
# and checks the PNGs with check_png.py.
# usage: render.sh MODE SOURCE_DIR RUN_DIR OUT_DIR
#   frame   both figures at T = 3: each PNG 640x400 with at least 5% coloured pixels (the 1 mm drop
#           gives 20%; the scalar bar alone, 0.9%)
#   blank   the same with no fluid drawn (--fluid-kind 9 --allow-empty): the check must call it blank
#   refuse  no fluid without --allow-empty: drop_figures.py must stop with exit 2 and say why
set -uo pipefail
mode=$1 src=$2 run=$3 out=$4
size=640x400
rm -rf "$out"
render() {
  bash "$src/scripts/pvbatch" "$src/io/paraview/drop_figures.py" "$run" --times 3 \
    --width "${size%x*}" --height "${size#*x}" --out "$out" "$@"
}
check() { /usr/bin/python3 "$src/tests/paraview/check_png.py" "$1" --size "$size" --min-coloured 0.05; }

case "$mode" in
  frame)
    render || { echo "FAIL: drop_figures.py exited $?"; exit 1; }
    for fig in velocity_x pressure; do check "$out/$fig.png" || { echo "FAIL: $fig.png"; exit 1; }; done
    [ -s "$out/drop_figures.pvsm" ] || { echo "FAIL: no drop_figures.pvsm"; exit 1; } ;;
  blank)
    render --fluid-kind 9 --allow-empty || { echo "FAIL: drop_figures.py exited $?"; exit 1; }
    for fig in velocity_x pressure; do
      msg=$(check "$out/$fig.png" 2>&1) && { echo "$msg"; echo "FAIL: an empty render of $fig passed the check"; exit 1; }
      echo "$msg"
      grep -q "blank" <<<"$msg" || { echo "FAIL: $fig.png rejected, but not as blank"; exit 1; }
    done ;;
  refuse)
    msg=$(render --fluid-kind 9 2>&1); rc=$?
    echo "$msg" | grep "drop_figures"
    [ "$rc" -eq 2 ] || { echo "FAIL: exit $rc, expected 2"; exit 1; }
    grep -q "has no particles of kind 9" <<<"$msg" || { echo "FAIL: no reason given"; exit 1; } ;;
  *) echo "render.sh: unknown mode '$mode'"; exit 2 ;;
esac
echo "PASS: $mode"
