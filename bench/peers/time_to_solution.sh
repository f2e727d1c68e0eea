#!/usr/bin/env bash
# The PySPH point of bench/results/time_to_solution.png: PySPH (bench/peers/pysph_drop.py) on the
# paper's drop as shipped (cases/drop_impact.toml: 0.2 mm, h = 1.5 dx, c0 = 20 m/s, alpha = 0.05,
# from its first frame) to T = 6, 2 threads, with a fixed dt equal to our engine's automatic one
# (the viscous limit 0.125 h^2/nu = 2.8125e-6 s). Times the whole second process (the first one
# compiles PySPH's kernels and is not timed): what a user waits for once PySPH is warm. The W/D
# error is scripts/accuracy's RMS against the same VOF reference over T in [1, 6].
# Writes bench/results/peers_time_to_solution.json (bench/time_to_solution reads it).
# Usage: bash bench/peers/time_to_solution.sh   (about 6-8 minutes)
set -euo pipefail
cd "$(dirname "$0")/../.."
[ -x build/sph ] || bash scripts/setup.sh
if ! /usr/bin/python3 -c "import pysph" 2>/dev/null; then
  apt-get -o DPkg::Lock::Timeout=600 install -y -qq python3-pysph > /dev/null
fi
export OMP_NUM_THREADS=2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dx=2e-4; hdx=1.5; c0=20; dt=2.8125e-6; steps=42667
./build/sph run cases/drop_impact.toml --threads 2 --quiet --force --max-steps 1 --out "$work/init" > /dev/null
frame=$(ls "$work"/init/frames/*_000000.vtu)
peer=(/usr/bin/python3 bench/peers/pysph_drop.py "$frame" --dx $dx --hdx $hdx --c0 $c0 --dt $dt
      --eta 4.0 --alpha 0.05 --gy -9.81)
"${peer[@]}" --steps 2 > /dev/null  # compile PySPH's kernels once, untimed
start=$(date +%s.%N)
"${peer[@]}" --steps $steps --widths "$work/widths.csv" | tee "$work/pysph.txt"
end=$(date +%s.%N)
/usr/bin/python3 - "$work/widths.csv" "$start" "$end" "$(cat "$work/pysph.txt")" <<'PY'
import json, math, sys
from pathlib import Path
import numpy as np
sys.path.insert(0, "scripts/accuracy")
import analytic
T, W = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1, unpack=True)
Tr, Wr = analytic.drop_width()
sel = (Tr >= 1.0) & (Tr <= min(6.0, T[-1]) + 1e-9)
rel = (np.interp(Tr[sel], T, W) - Wr[sel]) / Wr[sel]
at = {f"T{k}": float(np.interp(k, T, W)) for k in (2, 3, 4, 5, 6)}
out = {"what": "Debian python3-pysph 1.0b1, AdamiHuAdamsScheme, 0.2 mm, h = 1.5 dx, 2 threads",
       "process_s": float(sys.argv[3]) - float(sys.argv[2]), "width_rms": float(math.sqrt(np.mean(rel**2))), "T_end": float(T[-1]),
       "width_at": at, "solve_line": sys.argv[4].strip(),
       "note": "whole process after a first, compiling run; fixed dt = our automatic dt"}
Path("bench/results/peers_time_to_solution.json").write_text(json.dumps(out, indent=1) + "\n")
print(json.dumps(out, indent=1))
PY
