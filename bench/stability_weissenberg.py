#!/usr/bin/python3
"""The Weissenberg axis of the stability map (issue 18): `bench/stability --weissenberg`.

The visco-elastic drop (cases/drop_impact_oldroydb.toml: beta = 0.1, eta_0 = 4 Pa s, Re = 5) at
Wi = lambda U / D in {0.1, 0.3, 1, 3, 10} (lambda = Wi x 20 ms), for each polymer-stress form the
engine has (physics.polymer_form: stress, log_conformation) and two cures for the tensile instability: the case file's
particle shifting (A = 4) and Monaghan's artificial stress (epsilon = 0.2, no shifting). At the
case file's spacing (D/50) and --spacing values, to T = 6 (--end), 1 thread a run.

Per run: finished or the health monitor's reason and the T it stopped at; finished runs are
"sound" when the smallest pair distance stays above 0.5 dx and no particle is inside the wall in
any sample (bench/stability.py's criteria); the largest W/D (T in [1, 3.2]) and the smallest
after it (scripts/accuracy/measure.py drop_impact_oldroydb), and the wall time.
Writes bench/results/stability_weissenberg.csv and .md.
usage: bench/stability --weissenberg [--jobs N] [--spacing DX ...] [--end T] [--forms F ...]
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "scripts", "accuracy"))
import measure  # noqa: E402
from stability import MIN_PAIR, classify, run_sweep, write_csv  # noqa: E402

CASE = os.path.join(ROOT, "cases", "drop_impact_oldroydb.toml")
REFERENCE_TIME_S = 0.02  # the case's D / U
WEISSENBERG = [0.1, 0.3, 1.0, 3.0, 10.0]
FORMS = ["stress", "log_conformation"]
CURES = {"shifting 4": ["numerics.particle_shifting=4"],
         "artificial stress 0.2": ["numerics.particle_shifting=0", "numerics.artificial_stress=0.2"]}
FIELDS = ["form", "cure", "spacing_m", "Wi", "outcome", "reason", "T_reached", "min_pair_over_dx",
          "inside_walls", "peak", "T_peak", "recoil", "wall_s"]


def run_one(sph, work, job):
    form, cure, dx, wi, end_T = job
    name = f"{form}_{cure.replace(' ', '_')}_{dx}_{wi}"
    out = os.path.join(work, name)
    sets = [f"physics.relaxation_time={wi * REFERENCE_TIME_S!r}", f"numerics.spacing={dx!r}",
            f"time.end={end_T * REFERENCE_TIME_S!r}"] + CURES[cure]
    if form != FORMS[0]:  # the default form needs no key
        sets.append(f"physics.polymer_form=\"{form}\"")
    cmd = [sph, "run", CASE, "--threads", "1", "--quiet", "--out", out] + [a for s in sets for a in ("--set", s)]
    t0 = time.time()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    row = {"form": form, "cure": cure, "spacing_m": dx, "Wi": wi, "wall_s": round(time.time() - t0, 1)}
    if proc.returncode not in (0, 3) or not os.path.exists(os.path.join(out, "timeseries.csv")):
        # 3: stopped by the health monitor (its frames and timeseries are kept); anything else is
        # an input error, which the sweep must not hide.
        if proc.returncode != 3:
            sys.exit(f"{' '.join(cmd)}: exit {proc.returncode}\n{proc.stderr}")
    ts = measure.timeseries(out)
    row["T_reached"] = round(float(ts["T"][-1]), 3)
    row["min_pair_over_dx"] = round(float(min(ts["min_pair_distance_over_dx"])), 3)
    row["inside_walls"] = int(max(ts["inside_walls"]))
    if proc.returncode == 0:
        sound = row["min_pair_over_dx"] > MIN_PAIR and row["inside_walls"] == 0
        row["outcome"], row["reason"] = ("sound" if sound else "unsound"), ""
    else:
        row["outcome"], row["reason"] = "failed", classify(proc.stderr)
    metrics = measure.drop_impact_oldroydb(out)
    for k in ("peak", "T_peak", "recoil"):
        row[k] = round(metrics[k], 3) if k in metrics else ""
    shutil.rmtree(out, ignore_errors=True)
    return row


def write_md(rows, path, wall_s, jobs):
    lines = ["# Stability map: the Weissenberg axis (the visco-elastic drop)", "",
             f"Reproduce: `bench/stability --weissenberg` (bench/stability_weissenberg.py; grid and criteria in its "
             f"docstring). {len(rows)} runs, {wall_s:.0f} s wall on {jobs} parallel runs x 1 thread (the project's "
             "2-core VM, shared). The reference's drop is Wi = 1: W/D peaks at 2.21 (T = 2.25) and recoils to 1.60.", "",
             "Outcome: **sound** = reached T_end with the smallest pair distance > 0.5 dx and no particle in the "
             "wall; **unsound** = reached it without that; **failed** = stopped by the health monitor (reason, T).", "",
             "| form | cure | dx (mm) | " + " | ".join(f"Wi = {w:g}" for w in sorted({r["Wi"] for r in rows})) + " |",
             "|---|---|---|" + "---|" * len({r["Wi"] for r in rows})]
    keys = sorted({(r["form"], r["cure"], r["spacing_m"]) for r in rows}, key=lambda k: (k[0], k[1], -k[2]))
    for form, cure, dx in keys:
        cells = []
        for wi in sorted({r["Wi"] for r in rows}):
            sel = [r for r in rows if (r["form"], r["cure"], r["spacing_m"], r["Wi"]) == (form, cure, dx, wi)]
            if not sel:
                cells.append("")
                continue
            r = sel[0]
            shape = f"peak {r['peak']}, then {r['recoil']}" if r["recoil"] != "" else (f"peak {r['peak']}" if r["peak"] != "" else "")
            if r["outcome"] == "failed":
                cells.append(f"failed: {r['reason']} at T = {r['T_reached']}" + (f" ({shape})" if shape else ""))
            else:
                cells.append(f"{r['outcome']} ({shape}; min pair {r['min_pair_over_dx']} dx)")
        lines.append(f"| {form} | {cure} | {dx * 1e3:g} | " + " | ".join(cells) + " |")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--weissenberg", action="store_true", help="(the mode bench/stability dispatches on)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--spacing", type=float, nargs="+", default=[4e-4])
    ap.add_argument("--end", type=float, default=6.0, help="T = t U / D to run to")
    ap.add_argument("--forms", nargs="+", default=FORMS)
    a = ap.parse_args()
    jobs = [(form, cure, dx, wi, a.end) for form in a.forms for cure in CURES for dx in a.spacing for wi in WEISSENBERG]
    rows, wall_s = run_sweep(jobs, run_one, a.jobs, "sph_stability_wi_")
    results = os.path.join(HERE, "results")
    write_csv(rows, os.path.join(results, "stability_weissenberg.csv"), FIELDS)
    write_md(rows, os.path.join(results, "stability_weissenberg.md"), wall_s, a.jobs)
    print(open(os.path.join(results, "stability_weissenberg.md")).read())


if __name__ == "__main__":
    main()
